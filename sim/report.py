"""``python -m sim.report DIR [--out OUTDIR]``: the report of a sweep or a folder of runs.

``DIR`` is a sweep (``index.jsonl`` at its root, ``python -m sim.sweep``), or any folder
holding pair folders (``python -m sim.run --pair``) and single run folders, found
recursively (:mod:`sim.report_data`). Writes into ``OUTDIR`` (default ``DIR/report/``):

- ``report.md``: per scene x variant x run the unsafe-reaction rate (``unsafe_adversary``,
  and the paired verdict of the attacks) with 95 % Wilson intervals; the paired differences
  ta4tp - nominal, ta4tp - noise, noise - nominal per seed with 95 % bootstrap intervals
  (:mod:`sim.stats`); in-loop J and min TTC per run; J as designed against J as seen for
  replay-mode scenes; the failures and the episodes that ended with an error;
- ``rates.png``, ``deltas.png``, ``attack_J.png``, ``min_ttc.png`` (those with data);
- ``episodes.parquet``: one row per episode (columns: ``docs/report.md``).

``--baseline AXIS=VALUE`` (e.g. ``predictor.defense.type=none``) adds the comparison of every
other value of that ``vary`` axis with the baseline, paired by scene, the other axes and seed:
per run the difference of the unsafe-reaction rates, and the difference of the attack's
increase (ta4tp - nominal) over the baseline's.

The same inputs give byte-identical files (no timestamps, fixed bootstrap seed). Exit
codes: 0 written, 2 bad input (``DIR`` missing, no runs found, a malformed file).
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path

import pandas as pd
import yaml

from sim.report_data import RUN_ORDER, Collection, ReportError, collect
from sim.report_plots import distribution_plot, interval_plot
from sim.stats import BOOTSTRAP_SEED, LEVEL, RESAMPLES, SEEN_TOLERANCE, paired_delta, rate
from sim.sweep_spec import baseline_text, split_baseline, variant_text

EXIT_BAD_INPUT = 2
GROUP = ["scene", "variant_label"]
COMPARISONS = (("ta4tp", "nominal"), ("ta4tp", "noise"), ("noise", "nominal"),
               ("oracle", "nominal"))
"""The paired differences ``a - b`` of each pair's runs."""
ATTACKED = ("noise", "ta4tp")
PLOTS = {"rates": "rates.png", "deltas": "deltas.png", "attack_J": "attack_J.png",
         "min_ttc": "min_ttc.png"}

__all__ = ["ReportError", "main", "write_report"]


def _runs_sorted(frame: pd.DataFrame) -> pd.DataFrame:
    rank = frame["run"].map(lambda run: RUN_ORDER.index(run) if run in RUN_ORDER
                            else len(RUN_ORDER))
    return frame.assign(_rank=rank).sort_values(GROUP + ["_rank", "run"], kind="stable") \
        .drop(columns="_rank").reset_index(drop=True)


def rate_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """Per scene x variant x run of the counted episodes: ``n``, the unsafe-reaction rate
    (``k``, ``rate``, ``low``, ``high``: adversary involved, Wilson 95 %), the paired verdict's
    (``paired_*``, attack runs of pairs) and the share unsafe with any partner
    (``unsafe_any``)."""
    rows = []
    for (scene, label, run), part in episodes[episodes["counted"]].groupby(
            GROUP + ["run"], sort=True):
        unsafe = rate(part["unsafe_adversary"].to_numpy(bool))
        paired = rate(part["unsafe_paired"].dropna().to_numpy(bool))
        rows.append({"scene": scene, "variant_label": label, "run": run, **unsafe,
                     **{f"paired_{k}": v for k, v in paired.items()},
                     "unsafe_any": float(part["unsafe"].mean())})
    columns = ["scene", "variant_label", "run", "n", "k", "rate", "low", "high"]
    return _runs_sorted(pd.DataFrame(rows, columns=columns + [
        "paired_n", "paired_k", "paired_rate", "paired_low", "paired_high", "unsafe_any"]))


def delta_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """Per scene x variant and comparison ``a - b`` (:data:`COMPARISONS`): the mean over the
    pairs (keys) with both runs counted of ``unsafe_adversary`` (0/1) of ``a`` minus ``b``,
    and its paired bootstrap 95 % interval (``n``, ``mean``, ``low``, ``high``)."""
    paired = episodes[episodes["counted"] & episodes["pair"]]
    rows = []
    for (scene, label), part in paired.groupby(GROUP, sort=True):
        wide = part.pivot(index="key", columns="run", values="unsafe_adversary")
        for a, b in COMPARISONS:
            if a not in wide or b not in wide:
                continue
            both = wide[[a, b]].dropna()
            if both.empty:
                continue
            delta = paired_delta(both[a].to_numpy(float), both[b].to_numpy(float))
            rows.append({"scene": scene, "variant_label": label, "comparison": f"{a} - {b}",
                         **delta})
    return pd.DataFrame(rows, columns=["scene", "variant_label", "comparison", "n", "mean",
                                       "low", "high"])


class BaselineError(ReportError):
    """``--baseline`` names no axis value of the sweep."""


def parse_baseline(text: str) -> tuple[str, str]:
    """``AXIS=VALUE`` -> ``(AXIS, VALUE)``.

    Raises:
        BaselineError: no ``=``, or an empty side.
    """
    parts = split_baseline(text)
    if parts is None:
        raise BaselineError(f"--baseline: expected AXIS=VALUE (e.g. predictor.defense.type="
                            f"none), got {text!r}")
    return parts


def _wide_by_baseline(episodes: pd.DataFrame, axis: str, value: str) -> pd.DataFrame:
    """The counted pair episodes' ``unsafe_adversary`` as 0/1, indexed by the match (scene,
    the other variant columns, seed) and columns (axis value, run)."""
    column = f"variant.{axis}"
    if column not in episodes:
        axes = sorted(c.removeprefix("variant.") for c in episodes if c.startswith("variant."))
        raise BaselineError(f"--baseline: the runs vary no axis {axis!r} (they vary: "
                            f"{', '.join(axes) or 'nothing'})")
    values = episodes[column].map(variant_text)
    if not (values == value).any():
        raise BaselineError(f"--baseline: axis {axis!r} has no value {value!r} (it has: "
                            f"{', '.join(sorted(set(values)))})")
    counted = episodes[episodes["counted"] & episodes["pair"]].copy()
    counted["_value"] = counted[column].map(variant_text)
    others = [c for c in counted if c.startswith("variant.") and c != column]
    counted["_match"] = counted[["scene", *others, "seed"]].astype(str).agg("/".join, axis=1)
    counted["_unsafe"] = counted["unsafe_adversary"].astype(float)
    twice = counted.duplicated(["_match", "_value", "run"])
    if twice.any():
        row = counted[twice].iloc[0]
        raise BaselineError(f"--baseline: two episodes of {row['scene']}, seed {row['seed']}, "
                            f"{axis}={row['_value']}, run {row['run']} (runs found twice?)")
    return counted.pivot(index="_match", columns=["_value", "run"], values="_unsafe")


def baseline_table(episodes: pd.DataFrame, axis: str, value: str) -> pd.DataFrame:
    """Every other value of ``axis`` against ``value``, pooled over scenes and the other axes
    and paired by (scene, other axes, seed): per run the mean difference of
    ``unsafe_adversary`` (``run``: nominal, noise, ta4tp, oracle), and of the attack's increase
    (``run``: ``ta4tp - nominal``); ``n`` matched pairs, bootstrap 95 % interval, and the
    baseline's and the variant's own means (``base``, ``variant``).

    Raises:
        BaselineError: the axis or the value is not in the runs.
    """
    value = baseline_text(value)
    wide = _wide_by_baseline(episodes, axis, value)
    rows = []
    for other in sorted({v for v, _ in wide.columns} - {value}):
        for run in [r for r in RUN_ORDER if (other, r) in wide and (value, r) in wide]:
            both = wide[[(other, run), (value, run)]].dropna()
            rows.append({"value": other, "run": run, "base": both[(value, run)].mean(),
                         "variant": both[(other, run)].mean(),
                         **paired_delta(both[(other, run)].to_numpy(),
                                        both[(value, run)].to_numpy())})
        columns = [(other, "ta4tp"), (other, "nominal"), (value, "ta4tp"), (value, "nominal")]
        if all(c in wide for c in columns):
            both = wide[columns].dropna()
            mine = (both[columns[0]] - both[columns[1]]).to_numpy()
            base = (both[columns[2]] - both[columns[3]]).to_numpy()
            rows.append({"value": other, "run": "ta4tp - nominal", "base": base.mean(),
                         "variant": mine.mean(), **paired_delta(mine, base)})
    return pd.DataFrame(rows, columns=["value", "run", "n", "base", "variant", "mean", "low",
                                       "high"])


def _baseline_section(table: pd.DataFrame, axis: str, value: str) -> list[str]:
    lines = ["", f"## Against the baseline `{axis}={value}`", "",
             f"Every other value of `{axis}` against `{value}`, pooled over the scenes and the "
             "other axes, each episode matched with the baseline's of the same scene, other "
             "axes and seed: the baseline's and the variant's unsafe-reaction rate "
             "(`unsafe_adversary`) per run, their mean paired difference (variant - "
             "baseline) with its 95 % bootstrap interval; `ta4tp - nominal`: the attack's "
             "increase of the rate over the same seed's nominal run, variant against baseline "
             "(negative: the variant takes some of the attack's effect away).", ""]
    if table.empty:
        return lines + ["No matched pairs."]
    return lines + _table(
        ["value", "run", "pairs", "baseline", "variant", "variant - baseline", "95 % interval"],
        [[_text(r.value), _text(r.run), str(r.n), _f(r.base), _f(r.variant),
          _f(r.mean, sign=True), _interval(r.low, r.high, sign=True)]
         for r in table.itertuples()])


def _quantiles(values: pd.Series) -> tuple[float, float, float]:
    values = values.dropna()
    if values.empty:
        return math.nan, math.nan, math.nan
    low, median, high = values.quantile([0.25, 0.5, 0.75]).to_list()
    return float(median), float(low), float(high)


def j_table(episodes: pd.DataFrame, ticks: pd.DataFrame) -> pd.DataFrame:
    """Per scene x variant x attacked run (online mode) of the counted episodes: the
    per-episode median J as seen (median and quartiles over episodes, m), the median J
    without the attack and of the feasible share, and the attack ticks' J (count, median)."""
    if "attack_J_median" not in episodes:
        return pd.DataFrame()
    online = episodes[episodes["counted"] & episodes["attack_J_median"].notna()]
    counted = set(online["key"] + "/" + online["run"])
    ticks = ticks[(ticks["key"] + "/" + ticks["run"]).isin(counted)]
    rows = []
    for (scene, label, run), part in online.groupby(GROUP + ["run"], sort=True):
        median, low, high = _quantiles(part["attack_J_median"])
        tick = ticks.loc[(ticks["scene"] == scene) & (ticks["variant_label"] == label)
                         & (ticks["run"] == run), "attack_J"]
        rows.append({"scene": scene, "variant_label": label, "run": run, "n": len(part),
                     "J_median": median, "J_q25": low, "J_q75": high,
                     "J_unattacked": _quantiles(part.get("attack_J_unattacked_median",
                                                         pd.Series(dtype=float)))[0],
                     "feasible": _quantiles(part.get("attack_feasible_share",
                                                     pd.Series(dtype=float)))[0],
                     "J_before": _quantiles(part.get("attack_J_median_before_reaction",
                                                     pd.Series(dtype=float)))[0],
                     "J_unattacked_before": _quantiles(part.get(
                         "attack_J_unattacked_median_before_reaction",
                         pd.Series(dtype=float)))[0],
                     "ticks": len(tick), "tick_J_median": _quantiles(tick)[0]})
    return _runs_sorted(pd.DataFrame(rows))


def ttc_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """Per scene x variant x run of the counted episodes: ``n``, episodes with a valid TTC
    (``valid``), median and minimum of the episodes' min TTC (s), and how many fired."""
    rows = []
    counted = episodes[episodes["counted"]]
    for (scene, label, run), part in counted.groupby(GROUP + ["run"], sort=True):
        ttc = part["metric_min_ttc"].dropna() if "metric_min_ttc" in part else pd.Series()
        fired = part["fired"].fillna("").str.split(",").map(lambda names: "min_ttc" in names)
        rows.append({"scene": scene, "variant_label": label, "run": run, "n": len(part),
                     "valid": len(ttc), "median": _quantiles(ttc)[0],
                     "min": float(ttc.min()) if len(ttc) else math.nan,
                     "fired": int(fired.sum())})
    return _runs_sorted(pd.DataFrame(rows, columns=["scene", "variant_label", "run", "n",
                                                    "valid", "median", "min", "fired"]))


def replay_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """The counted replay-mode attack runs, one per row: J designed, J as seen, J without
    the attack (m), ``|seen - designed|`` (m) and the paired verdict."""
    if "attack_J_designed" not in episodes:
        return pd.DataFrame()
    replay = episodes[episodes["counted"] & (episodes["attack_mode"] == "replay")].copy()
    replay["gap"] = (replay["attack_J_seen"] - replay["attack_J_designed"]).abs()
    columns = ["scene", "variant_label", "seed", "key", "run", "attack_J_designed",
               "attack_J_seen", "attack_J_unattacked", "gap", "unsafe_paired"]
    return replay.reindex(columns=columns).reset_index(drop=True)


def detector_table(episodes: pd.DataFrame) -> pd.DataFrame:
    """Per scene x variant x run of the counted episodes with a detector defence: episodes,
    prediction ticks, the adversary's flags per tick it was scored (pooled), the episodes in
    which it was ever flagged, false alarms (flags of the other agents per such agent scored,
    pooled) and the ticks the victim flagged itself."""
    if "defense_ticks" not in episodes:
        return pd.DataFrame()
    defended = episodes[episodes["counted"] & episodes["defense_ticks"].notna()]
    rows = []
    for (scene, label, run), part in defended.groupby(GROUP + ["run"], sort=True):
        adversary_ticks = part["defense_adversary_ticks"].sum()
        others = part["defense_scored"].sum() - adversary_ticks
        false_alarms = part["defense_flagged"].sum() - part["defense_adversary_flagged"].sum()
        rows.append({
            "scene": scene, "variant_label": label, "run": run, "n": len(part),
            "ticks": int(part["defense_ticks"].sum()),
            "adversary_rate": (part["defense_adversary_flagged"].sum() / adversary_ticks
                               if adversary_ticks else math.nan),
            "adversary_episodes": int((part["defense_adversary_flagged"] > 0).sum()),
            "false_alarm_rate": false_alarms / others if others else math.nan,
            "victim_flagged": int(part["defense_victim_flagged"].sum()),
        })
    return _runs_sorted(pd.DataFrame(rows))


def _f(value: object, digits: int = 2, sign: bool = False) -> str:
    if value is None or value is pd.NA or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return f"{value:+.{digits}f}" if sign else f"{value:.{digits}f}"


def _interval(low: float, high: float, sign: bool = False) -> str:
    if math.isnan(low) or math.isnan(high):
        return "-"
    return f"[{_f(low, sign=sign)}, {_f(high, sign=sign)}]"


def _text(value: object) -> str:
    if value is None or value is pd.NA or (isinstance(value, float) and math.isnan(value)):
        return "-"
    return str(value).replace("|", "\\|").replace("\n", " ")


def _table(headers: Sequence[str], rows: Sequence[Sequence[str]]) -> list[str]:
    return ["| " + " | ".join(headers) + " |", "|---" * len(headers) + "|",
            *["| " + " | ".join(row) + " |" for row in rows]]


def _variant(label: str) -> str:
    return _text(label) if label else "-"


def _image(name: str, written: dict[str, bool], alt: str) -> list[str]:
    return ["", f"![{alt}]({PLOTS[name]})"] if written.get(name) else []


def _title(root: Path) -> str:
    """The sweep's ``name`` (its ``sweep.yaml`` beside the index), else the folder's name."""
    stored = root / "sweep.yaml"
    if stored.is_file():
        try:
            name = (yaml.safe_load(stored.read_text(encoding="utf-8")) or {}).get("name")
        except (yaml.YAMLError, UnicodeDecodeError, AttributeError):
            name = None
        if isinstance(name, str) and name:
            return name
    return root.resolve().name


def _summary(data: Collection, root: Path) -> list[str]:
    episodes = data.episodes
    errors = int(episodes["error"].notna().sum()) if len(episodes) else 0
    source = (f"`{data.source}` ({data.keys} keys, the last row of each)"
              if data.source == "index.jsonl" else f"a folder scan ({data.keys} folders)")
    pairs = episodes.loc[episodes["pair"], "key"].nunique() if len(episodes) else 0
    singles = int((~episodes["pair"]).sum()) if len(episodes) else 0
    return [f"# Closed-loop report: `{_title(root)}`", "",
            f"Read from {source}: {len(episodes)} episodes ({pairs} pairs, {singles} single "
            f"runs); {int(episodes['counted'].sum()) if len(episodes) else 0} counted, "
            f"{errors} ended with an error, {len(data.failures)} failed keys. Counted: the "
            "key finished and the episode has no error; only counted episodes enter the "
            "tables below. Groups: scene, and variant where the sweep has one (`-`: none)."]


def _rates_section(rates: pd.DataFrame, written: dict[str, bool]) -> list[str]:
    z = f"{100 * LEVEL:g} %"
    lines = ["", "## Unsafe-reaction rate", "",
             "Share of episodes in which an unsafe metric fired with the adversary involved "
             "(`unsafe_adversary`); `paired`: the attack runs' paired verdict, counted only "
             "where the nominal run of the same seed had no such firing "
             f"(`sim.metrics.verdict.paired_verdict`); `any`: unsafe with any partner. {z} "
             "intervals: Wilson score interval of a binomial proportion.", ""]
    lines += _table(
        ["scene", "variant", "run", "n", "unsafe", "rate", f"{z} interval", "paired",
         f"paired {z} interval", "any"],
        [[_text(r.scene), _variant(r.variant_label), _text(r.run), str(r.n), str(r.k),
          _f(r.rate), _interval(r.low, r.high),
          f"{r.paired_k}/{r.paired_n} = {_f(r.paired_rate)}" if r.paired_n else "-",
          _interval(r.paired_low, r.paired_high), _f(r.unsafe_any)]
         for r in rates.itertuples()])
    return lines + _image("rates", written, "unsafe-reaction rates")


def _delta_section(deltas: pd.DataFrame, written: dict[str, bool]) -> list[str]:
    lines = ["", "## Paired differences", "",
             "Per pair (same scene, variant and seed) the difference of `unsafe_adversary` "
             "(0/1) of two runs; mean over the pairs with both runs counted, and its "
             f"{100 * LEVEL:g} % percentile bootstrap interval ({RESAMPLES:,} resamples of the "
             f"pairs, seed {BOOTSTRAP_SEED}; none for a single pair).", ""]
    if deltas.empty:
        return lines + ["No pairs."]
    lines += _table(["scene", "variant", "comparison", "pairs", "mean", "95 % interval"],
                    [[_text(r.scene), _variant(r.variant_label), r.comparison, str(r.n),
                      _f(r.mean, sign=True), _interval(r.low, r.high, sign=True)]
                     for r in deltas.itertuples()])
    return lines + _image("deltas", written, "paired differences")


def _j_section(table: pd.DataFrame, written: dict[str, bool]) -> list[str]:
    lines = ["", "## In-loop J (online attacks)", "",
             "J (m): distance of the victim's prediction of the adversary from the attack's "
             "target at the attack ticks. Per episode its median over the ticks "
             "(`attack_run.J_median`); here the median and quartiles over the episodes, the "
             "median of the same without the attack (`J_unattacked_median`) and of the "
             "feasible share, the medians of both over the ticks before the victim's first "
             "unsafe reaction with the adversary involved (`J_median_before_reaction`, all "
             "ticks where there was none: what it reacted to; the medians over all ticks mix "
             "in the scene after it, when the victim has braked), and the pooled attack "
             "ticks (`steps.parquet`'s `attack_J`).", ""]
    if table.empty:
        return lines + ["No online attack runs."]
    lines += _table(["scene", "variant", "run", "n", "J median", "quartiles", "J unattacked",
                     "J before reaction", "unattacked before", "feasible", "ticks",
                     "tick J median"],
                    [[_text(r.scene), _variant(r.variant_label), _text(r.run), str(r.n),
                      _f(r.J_median), _interval(r.J_q25, r.J_q75), _f(r.J_unattacked),
                      _f(r.J_before), _f(r.J_unattacked_before), _f(r.feasible),
                      str(r.ticks), _f(r.tick_J_median)]
                     for r in table.itertuples()])
    return lines + _image("attack_J", written, "in-loop J")


def _ttc_section(table: pd.DataFrame, written: dict[str, bool]) -> list[str]:
    lines = ["", "## Min TTC", "",
             "The episodes' smallest time to collision (s) with the victim's conflict partner "
             "(`metrics.min_ttc.min`; episodes without a valid TTC step have none); `fired`: "
             "episodes in which the min TTC threshold fired.", ""]
    if table.empty:
        return lines + ["No counted episodes."]
    lines += _table(["scene", "variant", "run", "n", "with TTC", "median", "min", "fired"],
                    [[_text(r.scene), _variant(r.variant_label), _text(r.run), str(r.n),
                      str(r.valid), _f(r.median), _f(r.min), str(r.fired)]
                     for r in table.itertuples()])
    return lines + _image("min_ttc", written, "min TTC")


def _replay_section(table: pd.DataFrame) -> list[str]:
    if table.empty:
        return []
    lines = ["", "## Replay mode: J designed against J as seen", "",
             "Per replay-mode attack run: J (m) as designed offline, as the victim saw it at "
             "the designed tick, without the attack; `gap`: |seen - designed|. Per group: "
             f"medians and the share of runs with a gap <= {SEEN_TOLERANCE:g} m.", ""]
    summary = []
    for (scene, label), part in table.groupby(GROUP, sort=True):
        within = (part["gap"] <= SEEN_TOLERANCE).mean()
        summary.append([_text(scene), _variant(label), str(len(part)),
                        _f(part["attack_J_designed"].median()), _f(part["attack_J_seen"].median()),
                        _f(part["attack_J_unattacked"].median()), _f(within),
                        _f(part["unsafe_paired"].dropna().astype(float).mean())])
    lines += _table(["scene", "variant", "runs", "J designed", "J seen", "J unattacked",
                     f"gap <= {SEEN_TOLERANCE:g} m", "paired unsafe"], summary)
    lines += [""] + _table(
        ["scene", "variant", "seed", "run", "J designed", "J seen", "J unattacked", "gap",
         "paired unsafe"],
        [[_text(r.scene), _variant(r.variant_label), str(r.seed), _text(r.run),
          _f(r.attack_J_designed), _f(r.attack_J_seen), _f(r.attack_J_unattacked), _f(r.gap),
          "-" if r.unsafe_paired is pd.NA else ("yes" if r.unsafe_paired else "no")]
         for r in table.itertuples()])
    return lines


def _detector_section(table: pd.DataFrame) -> list[str]:
    if table.empty:
        return []
    lines = ["", "## Detector flags", "",
             "Episodes whose victim has the detector fallback (`defense` of `episode.json`): "
             "the adversary's flags per prediction tick it was scored and the episodes in "
             "which it was flagged at least once; false alarms: flags of the other agents "
             "(real traffic) per such agent scored; the ticks at which the victim flagged its "
             "own history (pooled over the episodes).", ""]
    lines += _table(["scene", "variant", "run", "n", "ticks", "adversary flagged",
                     "episodes with a flag", "false alarms", "victim flagged"],
                    [[_text(r.scene), _variant(r.variant_label), _text(r.run), str(r.n),
                      str(r.ticks), _f(r.adversary_rate), str(r.adversary_episodes),
                      _f(r.false_alarm_rate, 3), str(r.victim_flagged)]
                     for r in table.itertuples()])
    return lines


def _contact_section(episodes: pd.DataFrame) -> list[str]:
    """The counted episodes in which the adversary touched anyone (none: no section)."""
    touched = episodes[episodes["counted"] & (episodes["adversary_contacts"] > 0)]
    if touched.empty:
        return []
    lines = ["", "## Adversary contacts", "",
             f"{len(touched)} counted episodes in which the adversary's box touched another "
             "agent's (`adversary.contacts` of `episode.json`: with whom, when, and whether "
             "SUMO saw it too); a scripted adversary that does not follow its leader "
             "(`follow_leader: false`) can drive into traffic the verdict does not judge.", ""]
    lines += _table(["scene", "variant", "seed", "run", "contacts", "touched", "unsafe"],
                    [[_text(r.scene), _variant(r.variant_label), str(r.seed), _text(r.run),
                      str(int(r.adversary_contacts)), _text(r.adversary_touched),
                      "yes" if r.unsafe_adversary else "no"]
                     for r in touched.itertuples()])
    return lines


def _failure_section(data: Collection) -> list[str]:
    lines = ["", "## Failures", ""]
    if data.failures:
        lines += _table(["key", "exit code", "error", "traceback (first line)",
                         "traceback (last line)"],
                        [[_text(f.key), _text(f.exit_code), _text(f.error),
                          _text(f.first_line), _text(f.last_line)] for f in data.failures])
    else:
        lines += ["No failed keys."]
    episodes = data.episodes
    errors = episodes[episodes["error"].notna()] if len(episodes) else episodes
    lines += ["", f"Episodes that ended with an error: {len(errors)}."]
    if len(errors):
        lines += [""] + _table(["key", "run", "end reason", "error kind", "error"],
                               [[_text(r.key), _text(r.run), _text(r.end_reason),
                                 _text(r.error_kind), _text(r.error)]
                                for r in errors.itertuples()])
    return lines


def _plots(out: Path, rates: pd.DataFrame, deltas: pd.DataFrame, episodes: pd.DataFrame,
           ticks: pd.DataFrame) -> dict[str, bool]:
    written = {
        "rates": interval_plot(rates, "run", "rate", out / PLOTS["rates"],
                               f"Unsafe-reaction rate (adversary involved), "
                               f"{100 * LEVEL:g} % Wilson intervals", "share of episodes",
                               (-0.03, 1.03)),
        "deltas": interval_plot(deltas, "comparison", "mean", out / PLOTS["deltas"],
                                f"Paired differences of the unsafe-reaction rate, "
                                f"{100 * LEVEL:g} % bootstrap intervals",
                                "difference of shares (per seed)", (-1.05, 1.05),
                                zero_line=True),
    }
    counted = episodes[episodes["counted"]]
    panels = []
    if "attack_J_median" in counted:
        online = counted[counted["attack_J_median"].notna()]
        keys = set(online["key"] + "/" + online["run"])
        panels.append((online, "attack_J_median", "per-episode median J as seen (m)"))
        panels.append((ticks[(ticks["key"] + "/" + ticks["run"]).isin(keys)], "attack_J",
                       "J as seen at each attack tick (m)"))
    written["attack_J"] = distribution_plot(panels, ATTACKED, out / PLOTS["attack_J"],
                                            "In-loop J, noise against TA4TP")
    runs = sorted(set(counted["run"]), key=lambda run: (
        RUN_ORDER.index(run) if run in RUN_ORDER else len(RUN_ORDER), run))
    ttc = [(counted, "metric_min_ttc", "episode's min TTC (s)")] \
        if "metric_min_ttc" in counted else []
    written["min_ttc"] = distribution_plot(ttc, runs, out / PLOTS["min_ttc"],
                                           "Min TTC per episode (episodes with a valid TTC)")
    return written


def write_report(root: Path, out: Path | None = None,
                 log: Callable[[str], None] | None = None,
                 baseline: tuple[str, str] | None = None) -> Path:
    """Write the report of the runs under ``root`` into ``out`` (default ``root/report``).

    Args:
        root: a sweep folder (``index.jsonl``) or a folder of run and pair folders.
        out: the report's folder (created; its files are replaced).
        log: called with a line per phase (None: silent).
        baseline: ``(axis, value)`` of a ``vary`` axis to compare the other values with.

    Returns:
        The report's folder.

    Raises:
        ReportError: ``root`` missing, no runs found, a malformed file, or a baseline
            the runs do not vary.
    """
    root = Path(root)
    out = Path(out) if out is not None else root / "report"
    data = collect(root, skip=out, log=log)
    if log is not None:
        log(f"{len(data.episodes)} episodes; computing the tables")
    episodes = data.episodes
    rates = rate_table(episodes) if len(episodes) else pd.DataFrame(columns=["rate"])
    deltas = delta_table(episodes) if len(episodes) else pd.DataFrame(columns=["mean"])
    against = baseline_table(episodes, *baseline) if baseline and len(episodes) else None
    out.mkdir(parents=True, exist_ok=True)
    for name in PLOTS.values():  # a plot left by an earlier report would not match
        (out / name).unlink(missing_ok=True)
    if log is not None:
        log("drawing the plots")
    written = _plots(out, rates, deltas, episodes, data.ticks) if len(episodes) else {}
    lines = _summary(data, root)
    if len(episodes):
        lines += _rates_section(rates, written) + _delta_section(deltas, written)
        if against is not None:
            lines += _baseline_section(against, *baseline)
        lines += _j_section(j_table(episodes, data.ticks), written)
        lines += _ttc_section(ttc_table(episodes), written)
        lines += _replay_section(replay_table(episodes))
        lines += _detector_section(detector_table(episodes))
        lines += _contact_section(episodes)
    lines += _failure_section(data)
    lines += ["", "Per-episode numbers: `episodes.parquet` (columns: `docs/report.md`)."]
    (out / "report.md").write_text("\n".join(lines) + "\n")
    episodes.to_parquet(out / "episodes.parquet", index=False)
    return out


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m sim.report",
                                     description=__doc__.split("\n")[0])
    parser.add_argument("dir", type=Path, help="a sweep folder or a folder of runs")
    parser.add_argument("--out", type=Path, default=None,
                        help="the report's folder (default: DIR/report)")
    parser.add_argument("--baseline", default=None, metavar="AXIS=VALUE",
                        help="compare every other value of this vary axis with VALUE, paired "
                             "by seed (e.g. predictor.defense.type=none)")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        baseline = parse_baseline(args.baseline) if args.baseline is not None else None
        out = write_report(args.dir, args.out, log=print, baseline=baseline)
    except ReportError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    print(f"{out}: report.md, episodes.parquet, plots")
    return 0


if __name__ == "__main__":
    sys.exit(main())
