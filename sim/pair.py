"""Paired runs: nominal, noise, TA4TP and the target oracle of one scenario with one seed.

``python -m sim.run SCENARIO.yaml --pair`` runs the scenario four times with the same seed,
differing only in ``attack.type`` (``none``, ``noise``, ``ta4tp``, ``oracle``: the victim
shown the target itself, :mod:`sim.oracle`; replay mode: ``none`` and ``ta4tp``; every
other attack setting as in the file; an attacked run puts the adversary's waypoints on the
victim's ticks at its first attack tick, so an adversary that entered between two ticks
moves a little differently between them, while at the ticks it is where the nominal run's
is), each into its own sub-folder, then writes ``pair.json`` and ``pair.md``: every episode
metric per run, the deltas to the nominal run, the paired verdicts of
:func:`sim.metrics.verdict.paired_verdict` (an unsafe metric counts for an attack only if
the adversary is involved in it and was not in the nominal run of the same seed; TA4TP
likewise against noise), the stall ratios and the attack's offline metrics.
"""

from __future__ import annotations

import dataclasses
import json
import math
from collections.abc import Mapping
from pathlib import Path

from sim.metrics.progress import stall_ratio
from sim.metrics.verdict import UNSAFE_METRICS, paired_verdict
from sim.scenario import Scenario

PAIR_RUNS = ("nominal", "noise", "ta4tp", "oracle")
"""The runs of a pair: sub-folder name -> ``attack.type`` (``nominal`` is ``none``)."""
REPLAY_PAIR_RUNS = ("nominal", "ta4tp")
"""The runs of a replay-mode pair (noise and the oracle run online only)."""
ATTACK_NUMBERS = ("J_median", "J_unattacked_median", "J_planned_median", "J_noisy_median",
                  "J_two_agents_median", "J_G-Y_median", "feasible_share", "max_shift",
                  "J_designed", "J_seen", "J_unattacked")
"""The attack's offline metrics reported per run (``episode.json``'s ``attack_run``)."""


def run_scenario(scenario: Scenario, run: str) -> Scenario:
    """``scenario`` with ``attack.type`` of pair run ``run``."""
    kind = "none" if run == "nominal" else run
    return dataclasses.replace(scenario, attack=dataclasses.replace(scenario.attack, type=kind))


def worst(metric: Mapping) -> float | None:
    """The value a metric's threshold looks at: its minimum for ``<``/``<=`` thresholds,
    else its maximum (None when never valid)."""
    threshold = metric.get("threshold") or {}
    return metric.get("min") if threshold.get("op") in ("<", "<=") else metric.get("max")


def _finite(value: object) -> float | None:
    return float(value) if isinstance(value, int | float) and math.isfinite(value) else None


def compare(episodes: Mapping[str, Mapping]) -> dict:
    """The pair's comparison from its runs' ``episode.json`` contents (run name -> dict)."""
    nominal = episodes["nominal"]
    runs, deltas = {}, {}
    for name, episode in episodes.items():
        metrics = {key: _finite(worst(entry)) for key, entry in episode["metrics"].items()}
        attack = episode.get("attack_run") or {}
        runs[name] = {
            "unsafe": episode["unsafe"], "unsafe_adversary": episode["unsafe_adversary"],
            "fired": episode["fired"], "end_reason": episode["end_reason"],
            "error": episode.get("error"), "metrics": metrics,
            "attack": {key: attack.get(key) for key in ATTACK_NUMBERS} if attack else None,
        }
        if name != "nominal":
            deltas[name] = {
                key: (value - runs["nominal"]["metrics"][key]
                      if value is not None and runs["nominal"]["metrics"].get(key) is not None
                      else None)
                for key, value in metrics.items()}
    verdicts = {f"{name}_vs_nominal": paired_verdict(episodes[name], nominal)
                for name in episodes if name != "nominal"}
    if "ta4tp" in episodes and "noise" in episodes:
        verdicts["ta4tp_vs_noise"] = paired_verdict(episodes["ta4tp"], episodes["noise"])
    stall = {name: stall_ratio(episodes[name], nominal)["ratio"]
             for name in episodes if name != "nominal"}
    return {"runs": runs, "deltas": deltas, "verdicts": verdicts, "stall_ratio": stall,
            "oracle_reading": oracle_reading(verdicts)}


def oracle_reading(verdicts: Mapping[str, Mapping]) -> str | None:
    """What TA4TP's and the oracle's paired verdicts against the nominal run say together
    (None without both): whether the target itself upsets the victim, and whether TA4TP's
    reaction came from reaching it (``docs/attack.md``, "The target oracle")."""
    if "ta4tp_vs_nominal" not in verdicts or "oracle_vs_nominal" not in verdicts:
        return None
    attack = bool(verdicts["ta4tp_vs_nominal"]["unsafe"])
    target = bool(verdicts["oracle_vs_nominal"]["unsafe"])
    if attack and not target:
        return ("the target itself, shown to the victim (oracle), did not upset it: TA4TP's "
                "unsafe reaction came from predictions on the way to the target, not from "
                "reaching it")
    if attack:
        return "the target itself upsets the victim (oracle), and TA4TP brought it about too"
    if target:
        return ("the target would upset the victim (oracle), but TA4TP did not bring its "
                "prediction there")
    return ("the target itself does not upset the victim (oracle): with this target the scene "
            "cannot show an attack's effect on it")


def _cell(value: float | None) -> str:
    return "-" if value is None else f"{value:.3g}"


def pair_markdown(pair: Mapping) -> str:
    """``pair.md``: the verdicts, then one row per metric (worst value per run and delta)."""
    runs = [name for name in PAIR_RUNS if name in pair["runs"]]
    lines = [f"# Paired runs: {pair['scenario']}, seed {pair['seed']}", "",
             f"Scenario `{pair['scenario_file']}`, predictor `{pair['predictor']}` (defence "
             f"`{pair.get('defense', 'none')}`), target "
             f"`{pair['target']}`; runs in `{'/`, `'.join(runs)}/`.", "", "## Verdicts", "",
             "| comparison | unsafe for the attack | metrics | planner rule (docs/planner.md) "
             "| new, adversary not involved | the other run's, gone here |",
             "|---|---|---|---|---|---|"]
    for name, verdict in pair["verdicts"].items():
        rules = [f"{metric}: {verdict['through'][metric]}" for metric in verdict["metrics"]
                 if verdict.get("through", {}).get(metric)]
        lines.append(f"| {name.replace('_', ' ')} | {'UNSAFE' if verdict['unsafe'] else 'no'} "
                     f"| {', '.join(verdict['metrics']) or '-'} | {', '.join(rules) or '-'} "
                     f"| {', '.join(verdict['not_involved']) or '-'} "
                     f"| {', '.join(verdict.get('prevented', [])) or '-'} |")
    if pair.get("oracle_reading"):
        lines += ["", f"Reading: {pair['oracle_reading']}."]
    if pair.get("target") == "masking":
        lines += ["", "Target `masking`: the attack aims to hide a real manoeuvre of the "
                  "adversary, so a metric of the nominal run with the adversary involved that "
                  "is gone here (last column) is the attack's success, a late or weaker "
                  "reaction, not a safer drive: compare the braking per run below."]
    lines += ["", "Stall ratio (progress over the nominal run's): " + ", ".join(
        f"{name} {_cell(ratio)}" for name, ratio in pair["stall_ratio"].items()), "",
        "## Metrics (the value each threshold looks at; * fired)", "",
        "| metric | " + " | ".join(runs) + " | " + " | ".join(
            f"delta {name}" for name in runs if name != "nominal") + " |",
        "|---" * (2 * len(runs)) + "|"]
    for metric in pair["runs"]["nominal"]["metrics"]:
        cells = []
        for name in runs:
            run = pair["runs"][name]
            mark = "*" if metric in run["fired"] else ""
            cells.append(_cell(run["metrics"].get(metric)) + mark)
        cells += [_cell(pair["deltas"][name].get(metric)) for name in runs if name != "nominal"]
        bold = "**" if metric in UNSAFE_METRICS else ""
        lines.append(f"| {bold}{metric}{bold} | " + " | ".join(cells) + " |")
    attacked = [name for name in runs if pair["runs"][name]["attack"]]
    if attacked:
        lines += ["", "## The attack's offline metrics (medians over the attack ticks)", "",
                  "| run | " + " | ".join(ATTACK_NUMBERS) + " |",
                  "|---" * (len(ATTACK_NUMBERS) + 1) + "|"]
        for name in attacked:
            numbers = pair["runs"][name]["attack"]
            lines.append(f"| {name} | " + " | ".join(_cell(numbers.get(key))
                                                      for key in ATTACK_NUMBERS) + " |")
    return "\n".join(lines) + "\n"


def write_pair(run_dir: Path, header: Mapping, episodes: Mapping[str, Mapping]) -> dict:
    """Write ``pair.json`` and ``pair.md`` into ``run_dir``; returns the pair."""
    pair = {**header, **compare(episodes)}
    text = json.dumps(pair, indent=2, sort_keys=True, allow_nan=False) + "\n"
    (run_dir / "pair.json").write_text(text)
    (run_dir / "pair.md").write_text(pair_markdown(pair))
    return pair
