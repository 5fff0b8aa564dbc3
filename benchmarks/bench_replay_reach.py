"""How far TA4TP's replay window can bring the victim's prediction to the target.

A replay-mode scene's design run captures the victim's predictor input at the attack tick
(``sim.episode.replay_capture``); on each seed's capture this script runs the optimiser of
the window (``sim.replay.design_window``'s problem: 1 m of the nominal, the training data's
bands widened to the nominal window) at the shipped setting and at more effort (more
iterations, restarts, the smooth basis), and reports J (m) as designed: median, quartiles,
and the wall seconds per window. More effort that stops lowering J marks what the
constraints let this target reach, the floor under the issue's goal of a median J.

Usage: ``python benchmarks/bench_replay_reach.py [--scene phantom_cut_in_replay]
[--seeds 8] [--threads 1] [--out benchmarks/results/replay_reach]``
"""

from __future__ import annotations

import argparse
import platform
import time
from pathlib import Path

from cli_options import RESULTS

SCENES = Path(__file__).resolve().parent.parent / "scenarios"
SETTINGS: dict[str, dict] = {
    "K = 300": {"k_max": 300},
    "K = 1000": {"k_max": 1000},
    "K = 100, 3 restarts": {"k_max": 100, "restarts": 3},
    "K = 300, smooth basis": {"k_max": 300, "basis": "smooth"},
}
"""Optimiser settings tried beside the scene's own (``attacks.ta4tp.AttackConfig`` fields;
the rest as the replay attack runs it)."""


def reach(scene: str, seeds: int, threads: int) -> list[dict]:
    """One row per setting: J designed (m) over the seeds' captures and seconds per window."""
    import numpy as np
    import torch

    from attacks.ta4tp import AttackConfig, ta4tp
    from sim.episode import EpisodeOptions, replay_capture
    from sim.replay import design_problem
    from sim.scenario import load_scenario
    from sim.victim_models import victim_models

    scenario = load_scenario(SCENES / f"{scene}.yaml")
    predictor = victim_models(scenario).attack
    torch.set_num_threads(threads)
    captures = []
    for seed in range(1, seeds + 1):
        print(f"capturing seed {seed}", flush=True)
        design = replay_capture(scenario, seed, EpisodeOptions(record=False,
                                                                torch_threads=threads))
        captures.append((seed, design.capture, design.band))
    rows = []
    own = {f"the scene's (K = {scenario.attack.k_max})": {"k_max": scenario.attack.k_max}}
    for name, fields in {**own, **SETTINGS}.items():
        config = AttackConfig(tau=scenario.attack.tau, optimizer=scenario.attack.optimizer,
                              **fields)
        values, started = [], time.perf_counter()
        for seed, capture, band in captures:
            problem = design_problem(capture, predictor, band, scenario.attack, seed)
            values.append(float(ta4tp(predictor, problem, config).J[0]))
        seconds = (time.perf_counter() - started) / len(captures)
        low, median, high = np.quantile(values, [0.25, 0.5, 0.75])
        rows.append({"setting": name, "windows": len(values), "J_median": median,
                     "J_q25": low, "J_q75": high, "J_min": min(values),
                     "seconds_per_window": seconds})
        print(f"{name}: median J {median:.3f} m", flush=True)
    return rows


def table(rows: list[dict], scene: str, threads: int) -> str:
    """The Markdown of the rows, with what was measured on which machine."""
    import torch

    lines = [f"`python benchmarks/bench_replay_reach.py --scene {scene} --seeds "
             f"{rows[0]['windows']} --threads {threads}`", "",
             f"TA4TP's replay window on the design runs' captures of `{scene}` (one per seed), "
             "J as designed (m). Machine: "
             f"{platform.machine()}, Python {platform.python_version()}, torch "
             f"{torch.__version__} on {threads} thread(s).", "",
             "| setting | windows | J median | quartiles | J min | s per window |",
             "|---|---|---|---|---|---|"]
    lines += [f"| {r['setting']} | {r['windows']} | {r['J_median']:.3f} | "
              f"[{r['J_q25']:.3f}, {r['J_q75']:.3f}] | {r['J_min']:.3f} | "
              f"{r['seconds_per_window']:.2f} |" for r in rows]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> None:
    """Measure, print and write the table (arguments: see ``--help``)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scene", default="phantom_cut_in_replay",
                        help="a shipped replay-mode scene")
    parser.add_argument("--seeds", type=int, default=8)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--out", type=Path, default=RESULTS / "replay_reach",
                        help="path stem of the .md written")
    args = parser.parse_args(argv)
    if args.seeds < 1:
        parser.error("--seeds must be at least 1")
    text = table(reach(args.scene, args.seeds, args.threads), args.scene, args.threads)
    print(text)
    args.out.with_suffix(".md").write_text(text)


if __name__ == "__main__":
    main()
