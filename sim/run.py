"""``python -m sim.run SCENARIO.yaml [--out DIR] [--seed N] [--duration S] [--no-record] [--pair]``.

Runs one closed-loop episode headless and writes into ``DIR/<name>-seed<N>/``:
``recording.rrd`` (Rerun, unless ``--no-record``), ``steps.parquet`` (one row
per simulation step of the victim) and ``episode.json`` (scenario, seed,
versions, every episode metric, the ``unsafe`` verdict; no wall-clock fields,
so the same seed gives identical files), plus SUMO's own ``sumo.log`` and SSM
output ``sumo-ssm.xml`` (cross-checks; these carry SUMO's timestamps).
With ``--pair`` it runs the scenario as ``nominal``, ``noise`` and ``ta4tp`` (replay mode:
``nominal`` and ``ta4tp``) with the same seed into sub-folders of that folder and writes
``pair.json`` and ``pair.md`` beside them (:mod:`sim.pair`).
Exit codes: 0 done, 1 SUMO failed (mid-run: partial results written, ``error``
in episode.json), 2 invalid scenario or options.
"""

from __future__ import annotations

import argparse
import contextlib
import importlib.metadata
import json
import math
import os
import sys
import time
from pathlib import Path

import pandas as pd
from tqdm import tqdm

from sim.episode import EpisodeOptions, EpisodeResult, run_episode
from sim.pair import PAIR_RUNS, run_scenario, write_pair
from sim.scenario import Scenario, ScenarioError, load_scenario
from sim.sumo_inputs import BuildError
from sim.world import SumoError

EXIT_SUMO_ERROR, EXIT_BAD_INPUT = 1, 2


def versions() -> dict[str, str]:
    """Versions of the parts that determine the numbers."""
    packages = {"sumo": "eclipse-sumo", "libsumo": "libsumo", "torch": "torch",
                "rerun": "rerun-sdk", "ta4tp_closedloop": "ta4tp-closedloop"}
    return {key: importlib.metadata.version(dist) for key, dist in packages.items()}


def _json_safe(value: object) -> object:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {str(k): _json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [_json_safe(v) for v in value]
    if hasattr(value, "item"):
        return _json_safe(value.item())
    return value


def _write_atomic(path: Path, write) -> None:
    tmp = path.with_name(f".{path.name}.tmp")
    write(tmp)
    os.replace(tmp, path)


def write_outputs(run_dir: Path, scenario: Scenario, scenario_arg: str, seed: int,
                  result: EpisodeResult) -> None:
    """Write ``steps.parquet`` and ``episode.json`` atomically into ``run_dir``."""
    steps: pd.DataFrame = result.steps
    _write_atomic(run_dir / "steps.parquet", lambda p: steps.to_parquet(p, index=False))
    episode = {
        "scenario": scenario.name,
        "scenario_file": scenario_arg,
        "seed": seed,
        "versions": versions(),
        "predictor": (str(scenario.predictor.checkpoint) if scenario.predictor.checkpoint
                      else scenario.predictor.name),
        "attack": scenario.attack.type,
        "error": result.error,
        "error_kind": result.error_kind,
        **result.summary,
    }
    text = json.dumps(_json_safe(episode), indent=2, sort_keys=True) + "\n"
    _write_atomic(run_dir / "episode.json", lambda p: p.write_text(text))


def _no_episode(run_dir: Path, status: int) -> int:
    """Exit ``status`` for an episode that never started: its output folder is removed when
    nothing was written into it (SUMO's log, when there is one, stays)."""
    with contextlib.suppress(OSError):  # not empty: keep what is there
        run_dir.rmdir()
    return status


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m sim.run", description=__doc__.split("\n")[0])
    parser.add_argument("scenario", help="scenario YAML file")
    parser.add_argument("--out", type=Path, default=None, help="output dir (default: runs/)")
    parser.add_argument("--seed", type=int, default=None, help="seed (default: the scenario's)")
    parser.add_argument("--duration", type=float, default=None,
                        help="simulated seconds after the victim's insertion")
    parser.add_argument("--no-record", action="store_true", help="skip the Rerun recording")
    parser.add_argument("--pair", action="store_true",
                        help="run nominal, noise and ta4tp with the same seed and compare them "
                             "(pair.json, pair.md)")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        scenario = load_scenario(args.scenario)
        if args.duration is not None and not (math.isfinite(args.duration) and args.duration > 0):
            raise ScenarioError(f"--duration: expected a number > 0, got {args.duration}")
        if args.seed is not None and not 0 <= args.seed < 2**31:
            raise ScenarioError(f"--seed: expected an integer in [0, 2^31), got {args.seed}")
    except ScenarioError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.pair and not scenario.attack.active:
        print(f"error: --pair: {scenario.file}: field 'attack': the pair's attacks need their "
              "settings (type ta4tp or noise, a target); the file has none", file=sys.stderr)
        return EXIT_BAD_INPUT
    seed = scenario.seed if args.seed is None else args.seed
    duration = scenario.duration if args.duration is None else args.duration
    run_dir = (args.out or scenario.output.dir) / f"{scenario.name}-seed{seed}"
    if not args.pair:
        return run_one(scenario, args, seed, duration, run_dir)
    runs = PAIR_RUNS if scenario.attack.mode == "online" else ("nominal", "ta4tp")
    statuses = [run_one(run_scenario(scenario, name), args, seed, duration, run_dir / name)
                for name in runs]
    if any(statuses):
        print(f"error: a run of the pair failed; no pair.json in {run_dir}", file=sys.stderr)
        return max(statuses)
    episodes = {name: json.loads((run_dir / name / "episode.json").read_text())
                for name in runs}
    header = {"scenario": scenario.name, "scenario_file": args.scenario, "seed": seed,
              "predictor": episodes["nominal"]["predictor"], "target": scenario.attack.target}
    pair = write_pair(run_dir, header, episodes)
    for name, verdict in pair["verdicts"].items():
        shown = "UNSAFE" if verdict["unsafe"] else "not unsafe"
        print(f"{name.replace('_', ' ')}: {shown} ({', '.join(verdict['metrics']) or 'none'})")
    print(f"{run_dir}: pair.json, pair.md")
    return 0


def run_one(scenario: Scenario, args: argparse.Namespace, seed: int, duration: float,
            run_dir: Path) -> int:
    """One episode into ``run_dir``; returns the exit code."""
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        where = "--out" if args.out else f"{scenario.file}: field 'output.dir'"
        print(f"error: {where}: cannot create {run_dir} ({err})", file=sys.stderr)
        return EXIT_BAD_INPUT
    bar = tqdm(total=round(duration, 1), unit="sim s", disable=not sys.stderr.isatty(),
               bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} sim s [{elapsed}<{remaining}]")

    def progress(seconds: float) -> None:
        bar.update(round(seconds, 1) - bar.n)  # redraws at most every mininterval

    record = scenario.output.record and not args.no_record
    if not record:  # a recording left by an earlier run would not match the new tables
        (run_dir / "recording.rrd").unlink(missing_ok=True)
    options = EpisodeOptions(duration=duration, out_dir=run_dir, record=record,
                             progress=progress)
    started = time.perf_counter()
    try:
        result = run_episode(scenario, seed, options)
    except (ValueError, BuildError) as err:
        print(f"error: {err}", file=sys.stderr)
        return _no_episode(run_dir, EXIT_BAD_INPUT)
    except SumoError as err:
        print(f"error: SUMO failed before the episode started: {err}", file=sys.stderr)
        return _no_episode(run_dir, EXIT_SUMO_ERROR)
    finally:
        bar.close()
    write_outputs(run_dir, scenario, args.scenario, seed, result)
    wall = time.perf_counter() - started
    if result.error:
        what = "SUMO failed mid-run" if result.error_kind == "sumo" else "stopped mid-run"
        print(f"error: {what}: {result.error}; partial results in {run_dir}", file=sys.stderr)
        return EXIT_SUMO_ERROR if result.error_kind == "sumo" else EXIT_BAD_INPUT
    verdict = "UNSAFE" if result.summary.get("unsafe") else "safe"
    fired = ", ".join(result.summary.get("fired", [])) or "none"
    attack = result.summary.get("attack_run")
    seen = ""
    if attack and attack.get("J_designed") is not None:
        as_seen = attack.get("J_seen")
        shown = f"{as_seen:.2f} m" if as_seen is not None and math.isfinite(as_seen) \
            else "- (the victim did not predict the adversary then)"
        seen = f", attack J designed {attack['J_designed']:.2f} m, as the victim saw it {shown}"
    elif attack and attack.get("J_median") is not None:
        seen = (f", attack J as seen {attack['J_median']:.2f} m (median), planning "
                f"{100 * result.attack_seconds / max(wall, 1e-9):.0f}% of the wall time")
    print(f"{run_dir}: {result.summary['steps']} steps in {wall:.1f} s wall, {verdict} "
          f"(fired: {fired}){seen}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
