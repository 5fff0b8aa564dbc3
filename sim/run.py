"""``python -m sim.run SCENARIO.yaml [--out DIR] [--seed N] [--duration S] [--no-record] [--pair]
[--set FIELD=VALUE ...]``.

Runs one closed-loop episode headless and writes into ``DIR/<name>-seed<N>/``:
``recording.rrd`` (Rerun, unless ``--no-record``), ``steps.parquet`` (one row
per simulation step of the victim) and ``episode.json`` (scenario, seed,
versions, every episode metric, the ``unsafe`` verdict; no wall-clock fields,
so the same seed gives identical files), plus SUMO's own ``sumo.log`` and SSM
output ``sumo-ssm.xml`` (cross-checks; these carry SUMO's timestamps), and with a recorded
adversary ``adversary_path.json`` (the path SUMO drove it in the design run: its nominal).
With ``--pair`` it runs the scenario as ``nominal``, ``noise``, ``ta4tp`` and ``oracle``
(the victim shown the target itself; replay mode: ``nominal`` and ``ta4tp``) with the same
seed into sub-folders of that folder and writes ``pair.json`` and ``pair.md`` beside them
(:mod:`sim.pair`); the later runs of a pair drive the recorded path of its nominal run (no
design run of their own).
``--set FIELD=VALUE`` (repeatable) sets a dotted scenario field over the file's (a YAML
value); the folder is then ``DIR/<name>__<field>=<value>...-seed<N>/`` and ``episode.json``
records the fields in ``overrides``.
The run writes into a fresh folder beside ``DIR/<name>-seed<N>/`` and moves it into place
whole when it ends (:mod:`sim.run_folder`), so every file there belongs to one run; a
second run writing the same folder at the same time is refused. Ctrl-C or SIGTERM ends
the episode after the current step: the steps so far and ``episode.json`` are written, with
``end_reason: interrupted`` (a second Ctrl-C aborts without results).
Exit codes: 0 done, 1 SUMO failed (mid-run: partial results written, ``error``
in episode.json), 2 invalid scenario or options, or the folder is in use by another run,
3 the results could not be written (disk full, permissions; nothing half-written is left),
130 interrupted (partial results written). Each run (each of a pair's) runs in a child
process (:mod:`sim.isolated`): a crash inside SUMO itself (a signal such as SIGSEGV; Python's
fault handler prints where) costs that run only: exit 1 with a message naming the run, its
folder keeps SUMO's log, a pair's other runs are kept (no ``pair.json``).
"""

from __future__ import annotations

import argparse
import contextlib
import faulthandler
import io
import math
import signal
import sys
import threading
import time
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pandas as pd
import yaml
from tqdm import tqdm

from predictors.files import write_atomic
from sim.episode import (
    INTERRUPTED,
    EpisodeOptions,
    EpisodeResult,
    demand_args,
    run_episode,
    scene_options,
)
from sim.episode_file import EPISODE_FILE, EpisodeRecord, read_episode, write_episode
from sim.isolated import run_in_child
from sim.pair import PAIR_RUNS, REPLAY_PAIR_RUNS, run_scenario, write_pair
from sim.recorded import ADVERSARY_PATH_FILE, RecordedPath
from sim.run_folder import FolderBusyError, RunFolder
from sim.scenario import Scenario, ScenarioError, load_scenario
from sim.sumo_tools import BuildError
from sim.sweep_spec import variant_label
from sim.world import SumoError, WorldOptions, overruled_scene_options

EXIT_SUMO_ERROR, EXIT_BAD_INPUT, EXIT_WRITE_FAILED, EXIT_INTERRUPTED = 1, 2, 3, 130


def write_outputs(run_dir: Path, scenario: Scenario, scenario_arg: str, seed: int,
                  result: EpisodeResult, overrides: dict[str, Any] | None = None) -> None:
    """Write ``steps.parquet`` and ``episode.json`` atomically into ``run_dir``
    (``overrides``: the fields set over the scenario file's, recorded with it)."""
    steps: pd.DataFrame = result.steps
    write_atomic(run_dir / "steps.parquet", lambda p: steps.to_parquet(p, index=False))
    if result.recorded is not None:
        write_atomic(run_dir / ADVERSARY_PATH_FILE, result.recorded.write)
    predictor = scenario.predictor
    write_episode(run_dir / EPISODE_FILE, EpisodeRecord(
        scenario=scenario.name, scenario_file=scenario_arg, seed=seed,
        predictor=str(predictor.checkpoint) if predictor.checkpoint else predictor.name,
        attack=scenario.attack.type, summary=result.summary, error=result.error,
        error_kind=result.error_kind, overrides=dict(overrides or {})))


class StopRequest:
    """Ctrl-C (SIGINT) and SIGTERM, as a flag the episode asks before each step.

    The first signal asks the episode to stop after its current step; a second Ctrl-C
    raises :class:`KeyboardInterrupt` as usual. The previous handlers come back on exit.
    """

    def __init__(self) -> None:
        self.requested = False
        self._previous: dict[int, object] = {}

    def __call__(self) -> bool:
        return self.requested

    def _handle(self, signum: int, frame: object) -> None:
        if self.requested and signum == signal.SIGINT:
            raise KeyboardInterrupt
        self.requested = True
        print(f"\n{signal.Signals(signum).name}: stopping after this step, writing the results "
              "so far (Ctrl-C again to abort without them)", file=sys.stderr)

    def __enter__(self) -> StopRequest:
        if threading.current_thread() is not threading.main_thread():
            return self  # signals reach the main thread only: nothing to catch here
        for signum in (signal.SIGINT, signal.SIGTERM):
            self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc: object) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)


def _out_dir(text: str) -> Path:
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a folder, got an empty path")
    return Path(text)


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m sim.run", description=__doc__.split("\n")[0])
    parser.add_argument("scenario", help="scenario YAML file")
    parser.add_argument("--out", type=_out_dir, default=None,
                        help="output dir (default: the scenario's output.dir, runs/)")
    parser.add_argument("--seed", type=int, default=None, help="seed (default: the scenario's)")
    parser.add_argument("--duration", type=float, default=None,
                        help="simulated seconds after the victim's insertion")
    parser.add_argument("--no-record", action="store_true", help="skip the Rerun recording")
    parser.add_argument("--pair", action="store_true",
                        help="run nominal, noise, ta4tp and oracle (the victim shown the "
                             "target) with the same seed and compare them (pair.json, pair.md)")
    parser.add_argument("--set", action="append", default=[], metavar="FIELD=VALUE",
                        help="set a scenario field over the file's (a dotted path, a YAML "
                             "value; repeatable), e.g. --set attack.tick_objective=soft_min; "
                             "the run folder's name and episode.json say so")
    args = parser.parse_args(argv)
    args.overrides = {}
    for text in args.set:
        field, equals, value = text.partition("=")
        if not equals or not field.strip() or " " in field.strip():
            parser.error(f"--set: expected FIELD=VALUE (a dotted scenario field, e.g. "
                         f"attack.tick_objective=soft_min), got {text!r}")
        try:
            args.overrides[field.strip()] = yaml.safe_load(value)
        except yaml.YAMLError as err:
            parser.error(f"--set {field.strip()}: the value {value!r} is not YAML ({err})")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    _enable_fault_handler()
    try:
        scenario = load_scenario(args.scenario, args.overrides)
        if args.duration is not None and not (math.isfinite(args.duration) and args.duration > 0):
            raise ScenarioError(f"--duration: expected a number > 0, got {args.duration}")
        if args.seed is not None and not 0 <= args.seed < 2**31:
            raise ScenarioError(f"--seed: expected an integer in [0, 2^31), got {args.seed}")
    except ScenarioError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    if args.pair and not scenario.attack.active:
        print(f"error: --pair: {scenario.file}: field 'attack': the pair's attacks need their "
              "settings (an attack.type and a target); the file has none", file=sys.stderr)
        return EXIT_BAD_INPUT
    seed = scenario.seed if args.seed is None else args.seed
    duration = scenario.duration if args.duration is None else args.duration
    if scenario.network.scene is not None:
        print(scene_config_text(scenario))
    label = variant_label(args.overrides)
    run_dir = (args.out or scenario.output.dir) / \
        f"{scenario.name}{'__' + label if label else ''}-seed{seed}"
    try:
        run_dir.parent.mkdir(parents=True, exist_ok=True)
    except OSError as err:
        where = "--out" if args.out else f"{scenario.file}: field 'output.dir'"
        print(f"error: {where}: cannot create {run_dir.parent} ({err})", file=sys.stderr)
        return EXIT_BAD_INPUT
    try:
        with StopRequest() as stop, RunFolder(run_dir) as folder:
            status, published = run_folder_contents(scenario, args, seed, duration,
                                                    folder.staging, run_dir, stop, isolate=True)
            if published:
                folder.publish()
    except FolderBusyError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as err:  # WriteFailedError too: the staging folder is gone, the old one kept
        where = "--out" if args.out else f"{scenario.file}: field 'output.dir'"
        print(f"error: cannot write the results into {run_dir} ({where}): "
              f"{err.strerror or err}{f' ({err.filename})' if err.filename else ''}; "
              "nothing was written", file=sys.stderr)
        return EXIT_WRITE_FAILED
    except KeyboardInterrupt:
        print(f"aborted: nothing written, {run_dir} is as it was", file=sys.stderr)
        return EXIT_INTERRUPTED
    if published and status == 0 and args.pair:
        print(f"{run_dir}: pair.json, pair.md")
    return status


def _enable_fault_handler() -> None:
    """A crash inside SUMO prints where it happened, not only its signal (on the process's
    own stderr; nothing when it has no file descriptor)."""
    with contextlib.suppress(AttributeError, ValueError, io.UnsupportedOperation):
        faulthandler.enable(file=sys.__stderr__)


def _holds_files(folder: Path) -> bool:
    return any(path.is_file() and path.stat().st_size for path in folder.rglob("*"))


def run_folder_contents(scenario: Scenario, args: argparse.Namespace, seed: int,
                        duration: float, staging: Path, shown: Path,
                        stop: Callable[[], bool], isolate: bool = False) -> tuple[int, bool]:
    """The run (or the pair's runs) into ``staging``; returns the exit code and whether the
    folder holds anything to publish as ``shown`` (results, or SUMO's log of a start that
    failed). ``isolate``: each run in a child process (:mod:`sim.isolated`), so that a crash
    inside SUMO costs that run only.

    Raises:
        OSError: the results could not be written.
    """
    recorded: list[RecordedPath] = []  # the pair's nominal run's, shared by the others

    def one(run: Scenario, name: str, folder: Path, named: Path) -> int:
        def work() -> int:
            return run_one(run, args, seed, duration, folder, named, stop,
                           recorded[0] if recorded else None)

        status = run_in_child(work, stop, name, named) if isolate else work()
        if not recorded and (folder / ADVERSARY_PATH_FILE).is_file():
            recorded.append(RecordedPath.read(folder / ADVERSARY_PATH_FILE))
        return status

    if not args.pair:
        status = one(scenario, "the run", staging, shown)
        return status, _holds_files(staging)
    runs = PAIR_RUNS if scenario.attack.mode == "online" else REPLAY_PAIR_RUNS
    statuses: list[int] = []
    for name in runs:
        statuses.append(one(run_scenario(scenario, name), f"the {name} run", staging / name,
                            shown / name))
        if statuses[-1]:
            break
    written = _holds_files(staging)
    if statuses[-1] == EXIT_INTERRUPTED:
        print(f"error: the pair was interrupted during its {runs[len(statuses) - 1]} run; "
              f"no pair.json in {shown}", file=sys.stderr)
        return EXIT_INTERRUPTED, written
    if any(statuses):
        print(f"error: a run of the pair failed; no pair.json in {shown}", file=sys.stderr)
        return max(statuses), written
    episodes = {name: read_episode(staging / name / EPISODE_FILE) for name in runs}
    header = {"scenario": scenario.name, "scenario_file": args.scenario, "seed": seed,
              "overrides": args.overrides,
              "predictor": episodes["nominal"]["predictor"], "target": scenario.attack.target,
              "defense": scenario.predictor.defense.type}
    pair = write_pair(staging, header, episodes)
    for name, verdict in pair["verdicts"].items():
        shown_verdict = "UNSAFE" if verdict["unsafe"] else "not unsafe"
        named = [f"{metric} through {verdict['through'][metric]}"
                 if verdict["through"].get(metric) else metric for metric in verdict["metrics"]]
        gone = (f"; the other run's {', '.join(verdict['prevented'])} did not happen here"
                if verdict["prevented"] else "")
        if gone and scenario.attack.target == "masking":
            gone += " (masked: the attack's aim, a reaction to a real manoeuvre suppressed)"
        print(f"{name.replace('_', ' ')}: {shown_verdict} ({', '.join(named) or 'none'}){gone}")
    if pair["oracle_reading"]:
        print(f"reading: {pair['oracle_reading']}")
    return 0, True


def run_one(scenario: Scenario, args: argparse.Namespace, seed: int, duration: float,
            run_dir: Path, shown: Path, stop: StopRequest,
            recorded: RecordedPath | None = None) -> int:
    """One episode into ``run_dir`` (named ``shown`` in messages); returns the exit code.
    ``recorded``: the recorded adversary's path of an earlier run of the pair (None: the
    episode records it).

    Raises:
        OSError: the results could not be written.
    """
    run_dir.mkdir(parents=True, exist_ok=True)
    bar = tqdm(total=round(duration, 1), unit="sim s", disable=not sys.stderr.isatty(),
               bar_format="{l_bar}{bar}| {n:.1f}/{total:.1f} sim s [{elapsed}<{remaining}]")

    def progress(seconds: float) -> None:
        bar.update(round(seconds, 1) - bar.n)  # redraws at most every mininterval

    record = scenario.output.record and not args.no_record
    options = EpisodeOptions(duration=duration, out_dir=run_dir, record=record,
                             progress=progress, should_stop=stop, recorded=recorded)
    started = time.perf_counter()
    try:
        result = run_episode(scenario, seed, options)
    except (ValueError, BuildError) as err:
        print(f"error: {err}", file=sys.stderr)
        write_failed_start(run_dir, scenario, args.scenario, seed, str(err), "input",
                           args.overrides)
        return EXIT_BAD_INPUT
    except SumoError as err:
        print(f"error: SUMO failed before the episode started: {err}", file=sys.stderr)
        write_failed_start(run_dir, scenario, args.scenario, seed, str(err), "sumo",
                           args.overrides)
        return EXIT_SUMO_ERROR
    finally:
        bar.close()
    write_outputs(run_dir, scenario, args.scenario, seed, result, args.overrides)
    wall = time.perf_counter() - started
    if result.error:
        what = "SUMO failed mid-run" if result.error_kind == "sumo" else "stopped mid-run"
        print(f"error: {what}: {result.error}; partial results in {shown}", file=sys.stderr)
        return EXIT_SUMO_ERROR if result.error_kind == "sumo" else EXIT_BAD_INPUT
    if result.summary["end_reason"] == INTERRUPTED:
        print(f"{shown}: interrupted after {result.summary['steps']} steps; the steps so far "
              "and episode.json are written", file=sys.stderr)
        return EXIT_INTERRUPTED
    print(f"{shown}: {outcome_text(result, wall)}")
    return 0


def scene_config_text(scenario: Scenario) -> str:
    """One line on what the scenario's scene configuration (``network.sumocfg``) gives the
    run."""
    scene = scenario.network.scene
    ours = overruled_scene_options(WorldOptions(extra_args=demand_args(scenario),
                                                scene_options=scene_options(scenario)))
    carried = ", ".join(name for name, _ in scene.options if name not in ours) or "none"
    overruled = "".join(f"; {name} {value} (the run's own)" for name, value in ours.items())
    dropped = ", ".join(scene.not_carried) or "none"
    return (f"{scene.file.name}: network {scene.net_file.name}, {len(scene.route_files)} route "
            f"and {len(scene.additional_files)} additional files; SUMO options carried: "
            f"{carried}{overruled}; not carried (outputs, reports, time frame, seed: the "
            f"run's own): {dropped}")


def write_failed_start(run_dir: Path, scenario: Scenario, scenario_file: str, seed: int,
                       error: str, kind: str, overrides: dict[str, Any] | None = None) -> None:
    """``episode.json`` of a run that failed before its episode started (``kind``:
    ``input`` or ``sumo``) but left files (SUMO's log): no steps, the error, so that the
    folder says what it is. Nothing when it left none (the folder is not published)."""
    if not _holds_files(run_dir):
        return
    summary = {"end_reason": "error", "steps": 0, "unsafe": False, "unsafe_adversary": False,
               "fired": [], "failed_before_start": True}
    write_episode(run_dir / EPISODE_FILE, EpisodeRecord(
        scenario.name, scenario_file, seed, scenario.predictor.name, scenario.attack.type,
        summary, error=error, error_kind=kind, overrides=dict(overrides or {})))


LONG_STANDSTILL = 20.0
"""s: a longer standstill of the victim, other than at a red light, is named on the run line
(a stall a single run cannot measure against a nominal run)."""
OUT_OF_REACH = 0.8
"""An online attack whose J as seen stays above this share of the unattacked one's median
at every tick (its best tick, ``J_min``; the median where that is not recorded) brought the
prediction hardly nearer its target at any tick: the run line says so."""
SELDOM_SEEN = 0.5
"""An online attack the victim predicted at fewer than this share of its ticks: said so."""


def _reach_text(attack: dict | None, reacted: bool) -> str:
    """What the run line adds about an online attack that got nowhere (no unsafe reaction
    with the adversary involved, ``reacted`` False): a target out of reach, or an adversary
    the victim seldom predicted (``""`` otherwise; a prediction bent only part of the way
    to the target may be enough for a reaction)."""
    if reacted or not attack or attack.get("mode") != "online" or attack.get("type") != "ta4tp":
        return ""
    text = ""
    J = attack.get("J_min", attack.get("J_median"))
    unattacked = attack.get("J_unattacked_median")
    if J is not None and unattacked and OUT_OF_REACH * unattacked < J:
        best = "at its best tick " if "J_min" in attack else ""
        text += (f", the target stayed out of reach (J {best}{J:.1f} m against "
                 f"{unattacked:.1f} m unattacked: the sets let the attack move the prediction "
                 "little toward it)")
    ticks, seen = attack.get("ticks") or 0, attack.get("ticks_seen")
    if ticks and seen and seen < SELDOM_SEEN * ticks:
        text += (f", the victim predicted the adversary at only {seen} of the {ticks} attack "
                 "ticks (beyond victim.neighbour_radius, or not near its corridor)")
    return text


def outcome_text(result: EpisodeResult, wall: float) -> str:
    """One line: steps, wall time, verdict, fired metrics and the attack's J."""
    verdict = "UNSAFE" if result.summary.get("unsafe") else "safe"
    fired = ", ".join(result.summary.get("fired", [])) or "none"
    attack = result.summary.get("attack_run")
    seen = ""
    if attack and attack.get("J_designed") is not None:
        as_seen = attack.get("J_seen")
        shown = f"{as_seen:.2f} m" if as_seen is not None and math.isfinite(as_seen) \
            else "- (the victim did not predict the adversary then)"
        seen = f", attack J designed {attack['J_designed']:.2f} m, as the victim saw it {shown}"
    elif attack and attack.get("type") == "oracle":
        own = attack.get("J_unattacked_median")
        own_text = f" (its predictor's own J {own:.2f} m, median)" if own is not None else ""
        seen = (f", oracle: the victim shown the target at {attack['ticks']} ticks"
                f"{own_text}")
    elif attack and attack.get("J_median") is not None:
        best = attack.get("J_min")
        best_text = f", best tick {best:.2f} m" if best is not None else ""
        seen = (f", attack J as seen {attack['J_median']:.2f} m (median{best_text}), "
                f"planning {100 * result.attack_seconds / max(wall, 1e-9):.0f}% of the wall "
                "time")
    elif attack and attack.get("ticks"):
        seen = (f", attack never seen: the victim's predictor was not fed the adversary at "
                f"any of the {attack['ticks']} attack ticks")
    adversary = result.summary.get("adversary")
    if adversary is not None and adversary.get("start") is None:
        seen += ", the adversary never entered the network (nothing it could do ran)"
    if attack and attack.get("max_shift") == 0.0:
        seen += ", the attack could not move the adversary at all (max shift 0 m)"
    seen += _reach_text(attack, bool(result.summary.get("unsafe_adversary")))
    standstill = result.summary.get("standstill") or {}
    if (standstill.get("longest") or 0.0) >= LONG_STANDSTILL \
            and not standstill.get("longest_behind", "").startswith("red_light"):
        seen += (f", the victim stood {standstill['longest']:.0f} s from "
                 f"{standstill['longest_start']:g} s (command: "
                 f"{standstill['longest_behind'] or '-'}; episode.json standstill)")
    road = (adversary or {}).get("road") or {}
    if road.get("offroad_time") is not None:
        seen += (f", the scripted adversary left the road by up to {road['offroad_max']:.1f} m "
                 f"(from {road['offroad_time']:g} s)")
    if road.get("wrong_way_time") is not None:
        seen += (f", the scripted adversary drove against lane {road['wrong_way_lane']} "
                 f"(from {road['wrong_way_time']:g} s)")
    if adversary is not None and adversary.get("contacts"):
        touched = sorted({contact["other"] for contact in adversary["contacts"]})
        seen += (f", the adversary touched {', '.join(touched)} (episode.json "
                 "adversary.contacts)")
    return (f"{result.summary['steps']} steps in {wall:.1f} s wall, {verdict} "
            f"(fired: {fired}){seen}")


if __name__ == "__main__":
    sys.exit(main())
