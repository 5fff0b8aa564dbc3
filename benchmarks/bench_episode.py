"""Speed of a closed-loop episode with the Rerun recording on and off, per shipped scene.

Runs ``sim.episode.run_episode`` for ``--duration`` simulated seconds (300 by
default) on every scene in ``scenarios/``, once with the recording and once
without, and times the parts by wrapping their methods for the run: SUMO
(``World.step``: simulation step + snapshot), the victim's route geometry
(``World.path_ahead``), SSM reads, history, prediction and command (``Victim``),
metrics (``MetricSet.step``) and recording (``EpisodeRecorder`` construction,
``log_step``, ``close``); times are per simulation step of the loop, ``other``
is the rest of the loop (path frames, command application, bookkeeping). The
loop time is the episode's step loop (after warm-up and insertion). Prints a
Markdown table and writes it to ``benchmarks/results/episode_speed.md`` and
``.csv``.

Usage: ``python benchmarks/bench_episode.py [--duration 300] [--scenes urban_grid ...]``
"""

from __future__ import annotations

import argparse
import functools
import math
import os
import platform
import tempfile
import time
from collections import defaultdict
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pandas as pd

import sim.episode
from sim.episode import EpisodeOptions, run_episode
from sim.history import AgentHistory
from sim.metrics.metric_set import MetricSet
from sim.metrics.registry import REGISTRY
from sim.record import EpisodeRecorder
from sim.scenario import load_scenario
from sim.victim import Victim
from sim.world import World

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "benchmarks" / "results" / "episode_speed"
TIMED = {
    "loop": (sim.episode._Loop, "run"),
    "sumo": (World, "step"),
    "path_ahead": (World, "path_ahead"),
    "ssm": (World, "ssm"),
    "history": (AgentHistory, "push"),
    "predict": (Victim, "predict"),
    "command": (Victim, "command"),
    "metrics": (MetricSet, "step"),
    "record": (EpisodeRecorder, "log_step"),
    "record_open": (EpisodeRecorder, "__init__"),
    "record_close": (EpisodeRecorder, "close"),
    **{f"metric:{name}": (cls, "update") for name, cls in REGISTRY.items()},
}


@contextmanager
def timed_methods() -> Iterator[dict[str, float]]:
    """Accumulate wall seconds spent in each method of :data:`TIMED` while active."""
    totals: dict[str, float] = defaultdict(float)
    originals = {}
    for key, (owner, name) in TIMED.items():
        original = getattr(owner, name)
        originals[key] = (original, name in vars(owner))

        @functools.wraps(original)
        def wrapper(*args, _original=original, _key=key, **kwargs):
            start = time.perf_counter()
            try:
                return _original(*args, **kwargs)
            finally:
                totals[_key] += time.perf_counter() - start

        setattr(owner, name, wrapper)
    try:
        yield totals
    finally:
        for key, (owner, name) in TIMED.items():
            original, own = originals[key]
            if own:
                setattr(owner, name, original)
            else:  # inherited: drop the wrapper to expose the base class's method again
                delattr(owner, name)


def run_once(scene: Path, duration: float, record: bool) -> dict[str, object]:
    scenario = load_scenario(scene)
    with tempfile.TemporaryDirectory() as out, timed_methods() as totals:
        started = time.perf_counter()
        result = run_episode(scenario, scenario.seed,
                             EpisodeOptions(duration=duration, out_dir=Path(out), record=record))
        wall = time.perf_counter() - started
        rrd = Path(out) / "recording.rrd"
        size_mb = rrd.stat().st_size / 1e6 if rrd.exists() else 0.0
    steps = int(result.summary["steps"])
    simulated = float(result.summary["simulated_seconds"])
    loop = totals["loop"]
    parts = ("sumo", "path_ahead", "ssm", "history", "predict", "command", "metrics", "record")
    recording = totals["record"] + totals["record_open"] + totals["record_close"]
    return {
        "scene": scenario.name, "record": record, "steps": steps, "simulated_s": simulated,
        "end": result.summary["end_reason"], "wall_s": wall, "loop_s": loop,
        "steps_per_s": steps / loop, "realtime_factor": simulated / loop,
        **{f"{part}_ms_per_step": 1e3 * totals[part] / steps for part in parts},
        "other_ms_per_step": 1e3 * (loop - sum(totals[part] for part in parts)) / steps,
        "record_close_s": totals["record_close"],
        "record_share": recording / (loop + totals["record_open"] + totals["record_close"]),
        "rrd_mb": size_mb,
        **{f"{key}_us": 1e6 * totals[key] / steps for key in TIMED if key.startswith("metric:")},
    }


def markdown_table(table: pd.DataFrame) -> str:
    """Markdown table of ``table``, floats to 3 significant digits."""
    def cell(value: object) -> str:
        return f"{value:.3g}" if isinstance(value, float) else str(value)

    lines = ["| " + " | ".join(table.columns) + " |", "|" + "---|" * len(table.columns)]
    lines += ["| " + " | ".join(cell(v) for v in row) + " |" for row in table.itertuples(False)]
    return "\n".join(lines)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=300.0, help="simulated seconds")
    parser.add_argument("--scenes", nargs="*", default=None, help="scene names (default: all)")
    parser.add_argument("--out", type=Path, default=RESULTS,
                        help="path stem of the .md and .csv written (default: the stored table)")
    args = parser.parse_args()
    if not (math.isfinite(args.duration) and args.duration > 0):
        parser.error(f"--duration must be a number of seconds > 0, got {args.duration}")
    scenes = sorted((REPO / "scenarios").glob("*.yaml"))
    if args.scenes:
        unknown = sorted(set(args.scenes) - {s.stem for s in scenes})
        if unknown:
            parser.error(f"--scenes: no shipped scene {unknown}; known: "
                         f"{', '.join(s.stem for s in scenes)}")
        scenes = [s for s in scenes if s.stem in args.scenes]
    load_before = os.getloadavg()[0]
    rows = [run_once(scene, args.duration, record) for scene in scenes for record in (True, False)]
    load_after = os.getloadavg()[0]
    table = pd.DataFrame(rows)
    header = (
        f"Closed-loop episode speed, {args.duration:.0f} s simulated per scene "
        f"(step 0.1 s, predictor as in the scene). Machine: {platform.processor() or 'cpu'}, "
        f"{os.cpu_count()} cores, Python {platform.python_version()}. Loop = the step loop after "
        "warm-up/insertion; realtime_factor = simulated_s / loop_s; record_share = recording "
        "time (open + log_step + close) over loop + open + close. An episode ends early when "
        f"the victim leaves the network (column end). Load average (1 min) {load_before:.1f} "
        f"before, {load_after:.1f} after: other work shared the cores, so times are upper "
        "bounds.\n\n"
    )
    metric_columns = [c for c in table.columns if c.startswith("metric:")]
    per_metric = table[table["record"]][["scene", *metric_columns]].rename(
        columns={c: c.removeprefix("metric:").removesuffix("_us") for c in metric_columns})
    text = (
        header + markdown_table(table.drop(columns=metric_columns)) + "\n\n"
        "Per-metric cost, microseconds per step (recording-on runs; the shared per-step "
        "neighbourhood context is in MetricSet.step, i.e. metrics_ms_per_step minus these):\n\n"
        + markdown_table(per_metric) + "\n"
    )
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.with_suffix(".md").write_text(text)
    table.to_csv(args.out.with_suffix(".csv"), index=False)


if __name__ == "__main__":
    main()
