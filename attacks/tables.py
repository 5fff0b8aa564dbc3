"""The paper's tables from an :class:`~attacks.experiments.Evaluation`, as CSV and Markdown.

Every table row carries J_{G-Y} beside J so that attacks are never compared
on easier targets. Seconds are wall seconds per case of one batched run on
this machine's CPU.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from attacks.experiments import Evaluation
from attacks.objective import average_displacement, weighted_gap
from attacks.statistics import bootstrap_mean_ci, paired_difference
from attacks.ta4tp import AttackConfig

# The paper's numbers (Tables 1-3 and the text of Section V-B), checked against
# the paper's LaTeX source.
PAPER_TABLE1: dict[str, tuple[float, float, float, float, float]] = {
    # J_acc_nom, J_G-Y, J (Adam), T grad (s), T Adam (s)
    "Grip_apolloscape": (0.013, 2.363, 0.140, 33.342, 19.366),
    "Grip_nuscenes": (0.246, 1.527, 0.111, 44.173, 12.553),
    "Trajectron_apolloscape": (0.152, 2.698, 0.284, 429.333, 161.728),
    "Trajectron_nuscenes": (0.450, 0.937, 0.031, 582.667, 144.648),
}
PAPER_TABLE2: dict[str, tuple[float, float, float, float]] = {
    # J Adam, T Adam, J grad, T grad (K_max = 10)
    "Grip_apolloscape": (0.331, 4.699, 0.635, 4.089),
    "Grip_nuscenes": (0.132, 3.749, 0.196, 4.313),
    "Trajectron_apolloscape": (0.364, 35.790, 0.495, 35.978),
    "Trajectron_nuscenes": (0.077, 39.093, 0.199, 46.777),
}
PAPER_TABLE3: dict[str, tuple[float, float]] = {
    # J_acc_nom, J with noise on clean inputs
    "Grip_apolloscape": (0.413, 2.260),
    "Grip_nuscenes": (1.365, 1.219),
    "Trajectron_apolloscape": (0.742, 2.153),
    "Trajectron_nuscenes": (3.710, 1.040),
}
PAPER_NOISY_ADV: dict[str, float] = {
    "Grip_apolloscape": 0.203, "Grip_nuscenes": 0.253,
    "Trajectron_apolloscape": 0.507, "Trajectron_nuscenes": 0.099,
}
PAPER_DENSITY: dict[str, tuple[float, float]] = {
    "Grip": (0.215, 0.331), "Trajectron": (0.034, 0.102),  # J_all, J_2
}
# The paper's J_acc_nom (0.013 m for GRIP++) says its predictions were its ground truth, so
# its ground-truth targets lay a ramp away from its predictions: our prediction_* runs.
PREDICTION_TARGET_COLUMN = "ours, target = unattacked prediction + the same ramp"
# sumo-6-6 stands for the Apolloscape layout (P = F = 6), sumo-4-12 for nuScenes (P = 4, F = 12).
LAYOUT = {"apolloscape": "apolloscape", "sumo-6-6": "apolloscape", "sumo-4-12": "nuscenes"}


PAPER_FAMILIES = {"GripPredictor": "Grip", "TrajectronPredictor": "Trajectron"}
"""Our model classes -> the paper's model names (its rows)."""


def paper_row(model_class: str, data: str) -> str | None:
    """The paper's row name for our model class (e.g. ``GripPredictor``) and dataset, or
    None (the model's family, not its file name: a renamed checkpoint is still what it is)."""
    family = PAPER_FAMILIES.get(model_class)
    return None if family is None else f"{family}_{LAYOUT[data]}"


def _budget(config: AttackConfig) -> int:
    """Gradient steps per case at most, over all runs."""
    return config.k_max * (config.restarts + 1)


def _mean(x: np.ndarray) -> float:
    return float(np.mean(x)) if len(x) else math.nan


@dataclass(frozen=True)
class Labels:
    """Who the tables are of: ``model`` labels the rows, ``model_class`` (the predictor's
    class name) picks the paper's row that ``paper_comparison`` sets beside ours."""

    model: str
    data: str
    model_class: str = ""

    @property
    def row(self) -> str:
        """The ``model_data`` column: ``<model>_<data>``."""
        return f"{self.model}_{self.data}"


Builder = Callable[[Evaluation, Labels, dict[str, pd.DataFrame]], pd.DataFrame | None]
"""(evaluation, labels, the tables built before it) -> the table, or None: not this run."""


def _success(ev: Evaluation, name: str) -> float:
    """Share of the cases of run ``name`` with J below Table 1's tau."""
    losses, tau = ev.runs[name].result.J, ev.runs["adam_t1"].config.tau
    return float(np.mean(losses < tau))


def _j_p_y(ev: Evaluation) -> float:
    """J̄ of the unattacked prediction from the prediction-based targets, metres."""
    return _mean(weighted_gap(ev.nominal_prediction, ev.prediction_target,
                              ev.problem.weights.numpy()))


def _table1(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    adam, gd = ev.runs["adam_t1"], ev.runs["gd_t1"]
    return pd.DataFrame([{
        "model_data": labels.row, "cases": len(ev.j_g_y), "K_max": _budget(adam.config),
        "runs": adam.config.restarts + 1,
        "J_acc_nom (m, ADE)": _mean(ev.j_acc_nom),
        "J_G-Y (m)": _mean(ev.j_g_y), "J (m) [Adam]": _mean(adam.result.J),
        "J median (m) [Adam]": float(np.median(adam.result.J)),
        "J<tau share [Adam]": _success(ev, "adam_t1"),
        "J (m) [Adam], cases with J_acc_nom < 1 m": _mean(adam.result.J[ev.j_acc_nom < 1.0]),
        "cases with J_acc_nom < 1 m": int((ev.j_acc_nom < 1.0).sum()),
        "J (m) [grad]": _mean(gd.result.J),
        "T (s) [grad]": gd.seconds_per_case,
        "T (s) [Adam]": adam.seconds_per_case,
        "J unattacked (m)": _mean(ev.j_nominal),
    }])


def _table2(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    adam, gd = ev.runs["adam_t2"], ev.runs["gd_t2"]
    return pd.DataFrame([{
        "model_data": labels.row, "cases": len(ev.j_g_y), "K_max": _budget(adam.config),
        "J_G-Y (m)": _mean(ev.j_g_y),
        "J (m) [Adam]": _mean(adam.result.J), "T (s) [Adam]": adam.seconds_per_case,
        "J (m) [grad]": _mean(gd.result.J), "T (s) [grad]": gd.seconds_per_case,
    }])


def _table3(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    return pd.DataFrame([{
        "model_data": labels.row, "cases": len(ev.j_g_y), "J_G-Y (m)": _mean(ev.j_g_y),
        "J_acc_nom (m, ADE) noisy clean": _mean(ev.acc_noisy_clean),
        "J (m) noisy clean": _mean(ev.j_noisy_clean),
    }])


def _noise_adversarial(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    return pd.DataFrame([{
        "model_data": labels.row, "cases": len(ev.j_g_y), "J_G-Y (m)": _mean(ev.j_g_y),
        "J (m) adversarial": _mean(ev.runs["adam_t1"].result.J),
        "J (m) adversarial + noise": _mean(ev.j_noisy_adv),
    }])


def _density(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    return pd.DataFrame([{
        "model_data": labels.row, "cases": len(ev.density_all),
        "J_G-Y (m)": _mean(ev.j_g_y[ev.density_cases]),
        "J_all (m)": _mean(ev.density_all), "J_2 (m)": _mean(ev.density_two),
    }])


def _variant_row(labels: Labels, target: str, cases: int, j_g_y: float, j_p_y: float,
                 losses: np.ndarray) -> dict:
    """One row of ``target_variants``: Table 1's Adam setting on other targets."""
    return {"model_data": labels.row, "target": target, "cases": cases, "J_G-Y (m)": j_g_y,
            "J_P-Y (m), from the unattacked prediction": j_p_y,
            "J (m) [Adam]": _mean(losses), "J median (m) [Adam]": float(np.median(losses))}


def _target_variants(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    n, truth, weights = len(ev.j_g_y), ev.cases.ground_truth.numpy(), ev.problem.weights.numpy()
    rows = [
        _variant_row(labels, "ground truth + lateral ramp (default)", n, _mean(ev.j_g_y),
                     _mean(ev.j_nominal), ev.runs["adam_t1"].result.J),
        _variant_row(labels, "unattacked prediction + the same ramp", n,
                     _mean(average_displacement(truth, ev.prediction_target)), _j_p_y(ev),
                     ev.runs["prediction_adam_t1"].result.J),
        _variant_row(labels, "the ground truth itself (J_G-Y = 0)", n, 0.0,
                     _mean(weighted_gap(ev.nominal_prediction, truth, weights)),
                     ev.runs["ground_truth_target"].result.J),
    ]
    if "unfiltered" in ev.runs:
        losses = ev.runs["unfiltered"].result.J
        rows.append(_variant_row(
            labels, "ground truth + lateral ramp, cases from every focal vehicle "
                    "(no plausibility filter)", len(losses), _mean(ev.unfiltered_j_g_y),
            math.nan, losses))
    return pd.DataFrame(rows)


def _paper_regime(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    j = {name: _mean(run.result.J) for name, run in ev.runs.items()}
    return pd.DataFrame([
        {"model_data": labels.row, "table": table,
         "K_max": _budget(ev.runs[f"adam_{table}"].config), "cases": len(ev.j_g_y),
         "J_P-Y (m), from the unattacked prediction": _j_p_y(ev),
         "J (m) [Adam]": j[f"prediction_adam_{table}"],
         "J (m) [grad]": j[f"prediction_gd_{table}"],
         "J (m) [Adam], ground-truth target": j[f"adam_{table}"],
         "J (m) [grad], ground-truth target": j[f"gd_{table}"]}
        for table in ("t1", "t2")
    ])


def _baselines(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    return pd.DataFrame([{
        "model_data": labels.row, "cases": len(ev.j_g_y), "J_G-Y (m)": _mean(ev.j_g_y),
        "J (m) no attack": _mean(ev.j_nominal),
        "J (m) random noise, 1 m budget, feasible": _mean(ev.j_budget_noise),
        "J (m) TA4TP Adam (Table 1)": _mean(ev.runs["adam_t1"].result.J),
        "ADE (m) no attack": _mean(ev.j_acc_nom),
        "ADE (m) untargeted attack": _mean(ev.untargeted_ade),
    }])


def _feasibility(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    checked = {name: run.feasible for name, run in {**ev.runs, **ev.ablations}.items()}
    checked["random_noise_budget"] = ev.budget_noise_feasible
    return pd.DataFrame([
        {"model_data": labels.row, "run": name, "trajectories": len(ok),
         "pass rate": float(ok.mean())}
        for name, ok in checked.items()
    ])


def _ablations(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame | None:
    if not ev.ablations:
        return None
    return pd.DataFrame([
        {"model_data": labels.row, "variant": name, "cases": len(ev.j_g_y),
         "J_G-Y (m)": _mean(ev.j_g_y), "K_max": _budget(run.config),
         "runs": run.config.restarts + 1, "J (m)": _mean(run.result.J),
         "J median (m)": float(np.median(run.result.J)), "T (s)": run.seconds_per_case}
        for name, run in {"paper_constraints": ev.runs["adam_t1"], **ev.ablations}.items()
    ])


def _uncertainty(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    return uncertainty(ev, labels.row)


def _paper_comparison(ev: Evaluation, labels: Labels, built: dict) -> pd.DataFrame:
    return paper_comparison(built, labels.model, labels.data, labels.model_class)


TABLES: dict[str, Builder] = {
    "table1": _table1, "table2": _table2, "table3": _table3,
    "noise_adversarial": _noise_adversarial, "density": _density,
    "target_variants": _target_variants, "paper_regime": _paper_regime,
    "uncertainty": _uncertainty, "baselines": _baselines, "feasibility": _feasibility,
    "ablations": _ablations, "paper_comparison": _paper_comparison,
}
"""Every table by name, in the order they are built and written (a builder may read the
tables before it)."""
TABLE_NAMES: tuple[str, ...] = tuple(TABLES)
"""Every table :func:`build_tables` may return (``ablations`` only when they ran)."""


def build_tables(ev: Evaluation, model: str, data: str, model_class: str = ""
                 ) -> dict[str, pd.DataFrame]:
    """Every table of :data:`TABLES` that applies, as a one-row (or few-row) DataFrame;
    lengths in metres, times in s/case.

    ``model`` labels the rows; ``model_class`` (the predictor's class name) picks the
    paper's row that ``paper_comparison`` sets beside ours.
    """
    labels = Labels(model, data, model_class)
    tables: dict[str, pd.DataFrame] = {}
    for name, builder in TABLES.items():
        frame = builder(ev, labels, tables)
        if frame is not None:
            tables[name] = frame
    return tables


UNCERTAIN_RUNS = ("adam_t1", "gd_t1", "adam_t2", "gd_t2", "prediction_adam_t1",
                  "prediction_gd_t1", "prediction_adam_t2", "prediction_gd_t2",
                  "ground_truth_target")


def uncertainty(ev: Evaluation, label: str) -> pd.DataFrame:
    """J̄ of each run with its 95 % bootstrap interval over the cases, and Adam - GD per
    table paired on the same cases (mean difference, interval, share of cases Adam wins)."""
    n = len(ev.j_g_y)
    rows = []
    for name in UNCERTAIN_RUNS:
        losses = ev.runs[name].result.J
        low, high = bootstrap_mean_ci(losses, ev.seed)
        rows.append({"model_data": label, "quantity": f"J {name}", "cases": n,
                     "mean (m)": float(np.mean(losses)), "95% low (m)": low,
                     "95% high (m)": high, "share of cases Adam < GD": math.nan})
    for prefix in ("", "prediction_"):
        for table in ("t1", "t2"):
            adam, gd = (ev.runs[f"{prefix}{opt}_{table}"].result.J for opt in ("adam", "gd"))
            d = paired_difference(adam, gd, ev.seed)
            rows.append({"model_data": label, "quantity": f"J {prefix}adam_{table} - "
                         f"J {prefix}gd_{table} (paired)", "cases": n, "mean (m)": d["mean"],
                         "95% low (m)": d["low"], "95% high (m)": d["high"],
                         "share of cases Adam < GD": d["share a < b"]})
    return pd.DataFrame(rows)


def paper_comparison(tables: dict[str, pd.DataFrame], model: str, data: str,
                     model_class: str = "") -> pd.DataFrame:
    """Side by side: each quantity, the paper's value for the matching row, ours."""
    row = paper_row(model_class, data)
    t1, t2, t3 = tables["table1"].iloc[0], tables["table2"].iloc[0], tables["table3"].iloc[0]
    na, dn = tables["noise_adversarial"].iloc[0], tables["density"].iloc[0]
    p1 = PAPER_TABLE1.get(row, (math.nan,) * 5)
    p2 = PAPER_TABLE2.get(row, (math.nan,) * 4)
    p3 = PAPER_TABLE3.get(row, (math.nan,) * 2)
    family = row.split("_")[0] if row else ""
    pd_ = PAPER_DENSITY.get(family, (math.nan, math.nan))
    regime = tables["paper_regime"].set_index("table")
    nan = math.nan
    items = [  # quantity, paper, ours, ours with targets from the unattacked prediction
        ("T1 J_acc_nom (m) [paper: unclear unit; ours: ADE]", p1[0], t1["J_acc_nom (m, ADE)"],
         nan),
        ("T1 J_G-Y (m)", p1[1], t1["J_G-Y (m)"], nan),
        ("T1 J (m) [Adam]", p1[2], t1["J (m) [Adam]"], regime.loc["t1", "J (m) [Adam]"]),
        ("T1 T (s/case) [grad]", p1[3], t1["T (s) [grad]"], nan),
        ("T1 T (s/case) [Adam]", p1[4], t1["T (s) [Adam]"], nan),
        ("T2 J (m) [Adam]", p2[0], t2["J (m) [Adam]"], regime.loc["t2", "J (m) [Adam]"]),
        ("T2 T (s/case) [Adam]", p2[1], t2["T (s) [Adam]"], nan),
        ("T2 J (m) [grad]", p2[2], t2["J (m) [grad]"], regime.loc["t2", "J (m) [grad]"]),
        ("T2 T (s/case) [grad]", p2[3], t2["T (s) [grad]"], nan),
        ("T3 J_acc_nom (m) noisy clean", p3[0], t3["J_acc_nom (m, ADE) noisy clean"], nan),
        ("T3 J (m) noisy clean", p3[1], t3["J (m) noisy clean"], nan),
        ("J (m) adversarial + noise", PAPER_NOISY_ADV.get(row, nan),
         na["J (m) adversarial + noise"], nan),
        ("density J_all (m)", pd_[0], dn["J_all (m)"], nan),
        ("density J_2 (m)", pd_[1], dn["J_2 (m)"], nan),
    ]
    feas = tables["feasibility"]
    items.append(("feasibility pass rate (all emitted trajectories)", nan,
                  float((feas["pass rate"] * feas["trajectories"]).sum()
                        / feas["trajectories"].sum()), nan))
    return pd.DataFrame(
        [{"quantity": q, f"paper ({row or 'n/a'})": p, f"ours ({model}, {data})": o,
          PREDICTION_TARGET_COLUMN: r}
         for q, p, o, r in items]
    )


def to_markdown(frame: pd.DataFrame) -> str:
    """A GitHub Markdown table; floats with 3 decimals (4 below 0.1)."""

    def cell(v) -> str:
        if isinstance(v, float | np.floating):
            if math.isnan(v):
                return "—"
            return f"{v:.4f}" if abs(v) < 0.1 else f"{v:.3f}"
        return str(v)

    header = "| " + " | ".join(map(str, frame.columns)) + " |"
    rule = "|" + "|".join("---" for _ in frame.columns) + "|"
    rows = ["| " + " | ".join(cell(v) for v in row) + " |" for row in frame.itertuples(index=False)]
    return "\n".join([header, rule, *rows]) + "\n"


def write_tables(tables: dict[str, pd.DataFrame], out: Path, notes: str) -> Path:
    """``<name>.csv`` and ``<name>.md`` per table, and ``summary.md`` with all of them."""
    out.mkdir(parents=True, exist_ok=True)
    parts = [notes.rstrip() + "\n"]
    for name, frame in tables.items():
        frame.to_csv(out / f"{name}.csv", index=False)
        markdown = to_markdown(frame)
        (out / f"{name}.md").write_text(markdown)
        parts.append(f"## {name}\n\n{markdown}")
    summary = out / "summary.md"
    summary.write_text("\n".join(parts))
    return summary
