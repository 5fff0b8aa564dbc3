"""Speed of a closed-loop episode against SUMO's own stepping, and of the victim's predictor.

Part 1: runs ``sim.episode.run_episode`` for ``--duration`` simulated seconds on each
scene (the shipped ones by default), with the recording on and off and with the scene's
predictor and the learned ones of ``--predictors``, and times the parts of the step loop
by wrapping their methods for the run (only the time inside the loop counts, not the
warm-up): SUMO's own stepping (``libsumo.simulationStep``), reading the state
(``World.snapshot``), prediction, command, metrics, contacts and recording. The loop's
cost is reported as ratios measured side by side in the same run: loop / SUMO step and
loop / (SUMO step + state reading), and loop / SUMO step in this thread's CPU time
(``time.thread_time``: other processes on a shared machine do not inflate it).

With ``--attack-scene``, an attack scene runs as nominal, noise and TA4TP (recording on),
side by side, with the share of the loop's time the attack's planning took
(``EpisodeResult.attack_seconds``).

Part 2: milliseconds per prediction tick of each learned predictor for the victim and 50
neighbours (every agent fed) against the victim and the agents that can reach its
corridor (what the loop feeds), from real snapshots of the urban grid.

Prints Markdown tables and writes them to ``benchmarks/results/episode_speed.md`` and
``.csv``.

Usage: ``python benchmarks/bench_episode.py [--duration 300] [--scenes urban_grid ...]
[--predictors grip-sumo-6-6 ...] [--attack-scene phantom_cut_in]``
"""

from __future__ import annotations

import argparse
import math
import os
import platform
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "benchmarks" / "results" / "episode_speed"
SCENES = ("urban_grid", "bologna_acosta", "ingolstadt_intersection", "cut_in")
LEARNED = ("grip-sumo-6-6", "trajectron-sumo-6-6")
PARTS = ("sumo_step", "snapshot", "predict", "command", "metrics", "contacts", "record")


def timed_parts():
    """``{part: (owner, method)}`` of the loop's parts (imported late: --help stays fast)."""
    import libsumo

    from sim.contacts import ContactLog
    from sim.metrics.metric_set import MetricSet
    from sim.record import EpisodeRecorder
    from sim.victim import Victim
    from sim.world import World

    return {
        "sumo_step": (libsumo, "simulationStep"),
        "snapshot": (World, "snapshot"),
        "predict": (Victim, "predict"),
        "command": (Victim, "command"),
        "metrics": (MetricSet, "step"),
        "contacts": (ContactLog, "update"),
        "record": (EpisodeRecorder, "log_step"),
    }


class LoopTimer:
    """Wraps the parts' methods; counts their wall time (``totals``) and this thread's CPU
    time (``cpu``: what other processes on a shared machine do not inflate), in seconds,
    only while ``_Loop.run`` runs."""

    def __init__(self) -> None:
        import sim.episode

        self.parts = timed_parts()
        self.loop_owner = sim.episode._Loop
        self.totals = dict.fromkeys((*PARTS, "loop"), 0.0)
        self.cpu = dict.fromkeys((*PARTS, "loop"), 0.0)
        self.ticks = 0
        self._inside = False
        self._originals: dict[str, tuple[object, str, object]] = {}

    def _wrap(self, key: str, owner: object, name: str) -> None:
        original = getattr(owner, name)
        self._originals[key] = (owner, name, original)
        timer = self

        def wrapper(*args, **kwargs):
            if not timer._inside:
                return original(*args, **kwargs)
            start, start_cpu = time.perf_counter(), time.thread_time()
            try:
                return original(*args, **kwargs)
            finally:
                timer.totals[key] += time.perf_counter() - start
                timer.cpu[key] += time.thread_time() - start_cpu
                timer.ticks += key == "predict"

        setattr(owner, name, wrapper)

    def __enter__(self) -> LoopTimer:
        for key, (owner, name) in self.parts.items():
            self._wrap(key, owner, name)
        run = self.loop_owner.run
        self._originals["loop"] = (self.loop_owner, "run", run)
        timer = self

        def timed_run(loop, state):
            timer._inside = True
            start, start_cpu = time.perf_counter(), time.thread_time()
            try:
                return run(loop, state)
            finally:
                timer.totals["loop"] += time.perf_counter() - start
                timer.cpu["loop"] += time.thread_time() - start_cpu
                timer._inside = False

        self.loop_owner.run = timed_run
        return self

    def __exit__(self, *exc: object) -> None:
        for owner, name, original in self._originals.values():
            setattr(owner, name, original)


def run_once(scene: Path, predictor: str | None, duration: float, record: bool,
             attack: str | None = None) -> dict:
    """One timed episode; ``attack``: the pair run (nominal, noise, ta4tp) to run it as."""
    import dataclasses
    import tempfile

    from sim.episode import EpisodeOptions, run_episode
    from sim.pair import run_scenario
    from sim.scenario import load_scenario

    scenario = load_scenario(scene)
    if attack is not None:
        scenario = run_scenario(scenario, attack)
    if predictor is not None:
        scenario = dataclasses.replace(
            scenario, predictor=dataclasses.replace(scenario.predictor, name=predictor))
    with tempfile.TemporaryDirectory() as out, LoopTimer() as timer:
        result = run_episode(scenario, scenario.seed,
                             EpisodeOptions(duration=duration, out_dir=Path(out), record=record))
    steps = int(result.summary["steps"])
    t = timer.totals
    row = {
        "scene": scenario.name, "predictor": scenario.predictor.name,
        "attack": scenario.attack.type, "record": record,
        "steps": steps, "simulated_s": float(result.summary["simulated_seconds"]),
        "end": result.summary["end_reason"], "loop_s": t["loop"],
        "realtime_factor": float(result.summary["simulated_seconds"]) / t["loop"],
        "loop_ms_per_step": 1e3 * t["loop"] / steps,
        **{f"{part}_ms_per_step": 1e3 * t[part] / steps for part in PARTS},
        "predict_ms_per_tick": 1e3 * t["predict"] / max(timer.ticks, 1),
        "loop_over_sumo": t["loop"] / t["sumo_step"],
        "loop_over_sumo_and_state": t["loop"] / (t["sumo_step"] + t["snapshot"]),
        "loop_over_sumo_cpu": timer.cpu["loop"] / timer.cpu["sumo_step"],
        "attack_share": result.attack_seconds / t["loop"],
    }
    row["other_ms_per_step"] = row["loop_ms_per_step"] - sum(
        row[f"{part}_ms_per_step"] for part in PARTS)
    return row


def predictor_ticks(names: tuple[str, ...], repeats: int) -> list[dict]:
    """ms per prediction tick, all 50 neighbours vs the relevant ones (real grid snapshots)."""
    import numpy as np
    import torch

    import predictors
    from sim.history import AgentHistory
    from sim.path import PathFrame
    from sim.scenario import load_scenario
    from sim.sumo_inputs import build_inputs
    from sim.victim import Victim
    from sim.world import World, WorldOptions

    scenario = load_scenario(REPO / "scenarios" / "urban_grid.yaml")
    with World(build_inputs(scenario, scenario.seed), WorldOptions(seed=scenario.seed)) as world:
        for _ in range(1800):  # 3 min of traffic
            world.advance()
        frames = []
        for k in range(6 * 5):
            state = world.step()
            if k % 5 == 0:
                frames.append(state)
        latest = frames[-1]
    # the vehicle with the most others within 50 m plays the victim
    distances = np.linalg.norm(latest.xy[:, None] - latest.xy[None], axis=-1)
    centre = latest.ids[int(np.argmax((distances < 50.0).sum(1)))]
    others = tuple(vid for vid in latest.ids if vid != centre)
    me = latest.index(centre)
    heading = np.array([math.cos(latest.yaw[me]), math.sin(latest.yaw[me])])
    path = PathFrame(latest.xy[me] + np.outer(np.arange(-50.0, 200.0, 5.0), heading))
    rows = []
    torch.set_num_threads(1)  # as in the loop (EpisodeOptions.torch_threads)
    for name in names:
        model = predictors.load(name)
        history = AgentHistory(model.P, radius=1e9)
        for frame in frames:
            history.push(frame)
        victim = Victim(centre, scenario.victim, model, 0.1)
        relevant = victim.relevant(latest, path)
        feeds = {"all": others[:50], "relevant": relevant}
        row = {"predictor": name, "agents_all": len(feeds["all"]) + 1,
               "agents_relevant": len(relevant) + 1}
        for label, agents in feeds.items():
            tensor, mask, _ = history.build(centre, agents)
            with torch.no_grad():
                model.predict(tensor, mask)
                start = time.perf_counter()
                for _ in range(repeats):
                    model.predict(tensor, mask)
            row[f"ms_{label}"] = 1e3 * (time.perf_counter() - start) / repeats
        rows.append(row)
    return rows


def markdown_table(rows: list[dict]) -> str:
    """Markdown table of ``rows``, floats to 3 significant digits."""
    columns = list(rows[0])

    def cell(value: object) -> str:
        return f"{value:.3g}" if isinstance(value, float) else str(value)

    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(cell(row[c]) for c in columns) + " |" for row in rows]
    return "\n".join(lines)


def parse_args() -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--duration", type=float, default=300.0, help="simulated seconds")
    parser.add_argument("--scenes", nargs="*", default=list(SCENES),
                        help=f"shipped scene names (default: {' '.join(SCENES)})")
    parser.add_argument("--predictors", nargs="*", default=list(LEARNED),
                        help="learned predictors run on each scene beside the scene's own")
    parser.add_argument("--repeats", type=int, default=50, help="timed predictions per model")
    parser.add_argument("--attack-scene", default=None,
                        help="an attack scene run as nominal, noise and ta4tp (recording on)")
    parser.add_argument("--out", type=Path, default=RESULTS,
                        help="path stem of the .md and .csv written (default: the stored table)")
    args = parser.parse_args()
    if not (math.isfinite(args.duration) and args.duration > 0):
        parser.error(f"--duration must be a number of seconds > 0, got {args.duration}")
    if args.repeats < 1:
        parser.error(f"--repeats must be >= 1, got {args.repeats}")
    known = {path.stem for path in (REPO / "scenarios").glob("*.yaml")}
    unknown = sorted((set(args.scenes) | {args.attack_scene} - {None}) - known)
    if unknown:
        parser.error(f"--scenes: no shipped scene {unknown}; known: {', '.join(sorted(known))}")
    return args


def main() -> None:
    args = parse_args()
    import pandas as pd
    import torch

    load_before = os.getloadavg()[0]
    rows = []
    for name in args.scenes:
        scene = REPO / "scenarios" / f"{name}.yaml"
        rows += [run_once(scene, None, args.duration, record) for record in (True, False)]
        rows += [run_once(scene, predictor, args.duration, False) for predictor in args.predictors]
    if args.attack_scene:
        scene = REPO / "scenarios" / f"{args.attack_scene}.yaml"
        rows += [run_once(scene, None, args.duration, True, run)
                 for run in ("nominal", "noise", "ta4tp")]
    ticks = predictor_ticks(tuple(args.predictors), args.repeats)
    load_after = os.getloadavg()[0]
    header = (
        f"Closed-loop episode speed, {args.duration:g} s simulated per run (step 0.1 s). "
        f"Machine: {platform.processor() or 'cpu'}, {os.cpu_count()} cores, Python "
        f"{platform.python_version()}, torch {torch.__version__} on one thread "
        "(EpisodeOptions.torch_threads). Times are inside the step loop only (no warm-up); "
        "loop_over_sumo = loop time / time in libsumo.simulationStep during the loop, "
        "loop_over_sumo_and_state adds reading the state (World.snapshot) to SUMO's side; "
        "both measured in the same run; loop_over_sumo_cpu is loop_over_sumo in this "
        "thread's CPU time (what other processes on the machine do not inflate); "
        "attack_share = the attack's planning time / loop time. "
        "An episode ends early when the victim leaves the "
        f"network (column end). Load average (1 min) {load_before:.1f} before, "
        f"{load_after:.1f} after.\n\n"
    )
    text = header + markdown_table(rows) + "\n"
    if ticks:
        text += ("\nMilliseconds per prediction tick (one torch thread, as in the loop), victim "
                 "plus 50 neighbours (all fed) against the victim plus the agents that can "
                 "reach its corridor within the horizon (what the loop feeds), on one real "
                 "2 Hz history of the urban grid:\n\n" + markdown_table(ticks) + "\n")
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.with_suffix(".md").write_text(text)
    pd.DataFrame(rows).to_csv(args.out.with_suffix(".csv"), index=False)


if __name__ == "__main__":
    main()
