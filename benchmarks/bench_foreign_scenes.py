"""Nominal closed-loop episodes on real SUMO scenes nobody here wrote: how often the victim's
reaction is UNSAFE when nothing attacks it, and what each UNSAFE verdict names as its cause.

The scenes are the ones installed with ``eclipse-sumo`` under ``$SUMO_HOME/tools/game/``,
each run from its own ``.sumocfg`` (network, demand, begin and the SUMO options its authors
set; ``network.sumocfg``) where SUMO can load it, and one shipped in ``scenarios/``; the
pinned SUMO fixes their content:

- ``A10KW``: a motorway interchange near Berlin from OpenStreetMap (ramps, trucks, city
  streets crossing below the motorway on bridges: a 2-D network without heights);
- ``fokr_bs_demo``: the Braunschweig research intersection (8-lane approaches, bicycle and
  pedestrian flows, a demand on the clock from 15:00);
- ``bs3d``: a Braunschweig city junction with cars, buses and trucks;
- ``ramp``: a motorway with an on-ramp and an off-ramp;
- ``square``: a 2 x 2 signalised grid whose light programs hold one direction for minutes
  (SUMO's traffic-light game), with emergency vehicles;
- ``corridor``: an arterial with coordinated signals and side streets, random (Poisson)
  flows;
- ``grid6``: a signalised grid with random flows that grow over time;
- ``doerpfeldstr``: a Berlin shopping street (DLR's scenario, ``scenarios/doerpfeldstr/``)
  with counted cars and bicycles, trams and cars stopping in the lane to park.

The victim takes over demand vehicles (``victim.vehicle``), without an adversary, for
``--duration`` s, with each predictor of ``--predictors``. One ``sim.sweep`` per scene (its
scenario file is written into a temporary folder: the paths are this machine's), then per
scene and predictor: the episodes, how many were UNSAFE, the vehicles SUMO did not insert in
time (a scenario that does not fit: exit 2), the metrics that fired and, for every UNSAFE
episode, its first unsafe firing's metric, partner and the planner rule behind it. Read the
recordings of the UNSAFE ones (``--record``, ``python -m sim.render``) before calling a
verdict false or real.

Prints Markdown tables and writes ``benchmarks/results/foreign_scenes.{md,csv}``.

Usage: ``python benchmarks/bench_foreign_scenes.py [--scenes A10KW ...] [--predictors cv
grip-sumo-6-6] [--duration 60] [--workers 2] [--record] [--out STEM]``
"""

from __future__ import annotations

import argparse
import collections
import csv
import json
import platform
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "benchmarks" / "results" / "foreign_scenes"


@dataclass(frozen=True)
class ForeignScene:
    """A scene nobody here wrote: its own SUMO configuration ``config`` (its network, demand,
    begin and options, ``network.sumocfg``), or where SUMO cannot load that, its files
    (``net``, ``routes``, ``additional`` from ``begin`` s); paths relative to
    ``$SUMO_HOME/tools/game/``, or to the repository's ``scenarios/`` when ``shipped``; the
    victim's free-road speed and the demand vehicles it takes over."""

    desired_speed: float
    vehicles: tuple[str, ...]
    config: str | None = None
    net: str = ""
    routes: tuple[str, ...] = ()
    additional: tuple[str, ...] = ()
    begin: float = 0.0
    shipped: bool = False


SCENES = {
    "A10KW": ForeignScene(
        30.0, ("veh_mw397", "veh_mw437", "veh_mw477", "veh_mw517", "veh_mw559", "veh_mw599",
               "veh_mw640", "veh_mw681", "veh283", "veh314", "veh348", "veh384"),
        config="A10KW.sumocfg"),
    "fokr_bs_demo": ForeignScene(
        12.0, ("1695567792663500", "1695567808213471", "1695567825462201", "1695567836913214",
               "1695567870512639", "1695567888713701", "1695567896215710", "1695567904833770"),
        config="fokr_bs_demo.sumocfg"),
    "bs3d": ForeignScene(  # its bs3d.sumocfg asks for the 3-D viewer (osg-view): SUMO refuses it
        12.0, ("1_horizontal.4", "2_horizontal.5", "1_left.2", "2_left.2", "3_left.2",
               "4_left.2", "4_right.2", "3_right.3"),
        net="bs3d/bs.net.xml", routes=("bs3d/bs3d.rou.xml",)),
    "ramp": ForeignScene(
        33.0, tuple(f"highway1.{n}" for n in range(150, 326, 25)), config="ramp.sumocfg"),
    "square": ForeignScene(
        13.9, ("vertic.14", "vertic.18", "horiz.44", "horiz.60", "emergency1.2", "vertic.54",
               "vertic.66", "vertic.77"), config="square.sumocfg"),
    "corridor": ForeignScene(
        13.9, ("N20_0.0", "W30.4", "O10.8", "O10.12", "W30.10", "W30.15", "O10.22", "W30.20"),
        config="corridor.sumocfg"),
    "grid6": ForeignScene(
        13.9, ("topBottom.6", "bottomTop2.6", "topBottom.18", "bottomTop2.15", "topBottom3.2",
               "bottomTop3.14", "topBottom2.34", "bottomTop3.27"), config="grid6.sumocfg"),
    "doerpfeldstr": ForeignScene(  # shipped without DLR's configurations
        13.9, tuple(str(n) for n in range(120, 2120, 50)),
        net="doerpfeldstr/net.net.xml.gz",
        routes=tuple(f"doerpfeldstr/{f}" for f in (
            "samplertrips.rou.xml.gz", "samplertrips_bike.rou.xml.gz", "parking_heavy.rou.xml",
            "parking_vehicle.rou.xml", "pt_lines.rou.xml")),
        additional=tuple(f"doerpfeldstr/{f}" for f in (
            "vtypes.add.xml", "stops.add.xml", "tram_tls.add.xml")),
        begin=50300.0, shipped=True),
}
"""The vehicles: departing a few minutes into each demand, spread over its approaches."""


def game_folder() -> Path:
    """``$SUMO_HOME/tools/game`` of the installed SUMO."""
    import sumo

    return Path(sumo.SUMO_HOME) / "tools" / "game"


def scene_folder(scene: ForeignScene) -> Path:
    """The folder ``scene``'s files are relative to."""
    return REPO / "scenarios" if scene.shipped else game_folder()


def scenario_text(name: str, scene: ForeignScene, folder: Path, duration: float) -> str:
    """The scenario file of ``scene`` (absolute paths into ``folder``; a configuration's
    begin is the scenario's)."""
    def paths(files: tuple[str, ...]) -> str:
        return "[" + ", ".join(json.dumps(str(folder / f)) for f in files) + "]"

    if scene.config is not None:
        source = [f"network: {{sumocfg: {json.dumps(str(folder / scene.config))}}}"]
    else:
        source = [f"begin: {scene.begin}",
                  f"network: {{net_file: {json.dumps(str(folder / scene.net))}}}",
                  f"demand: {{route_files: {paths(scene.routes)}"
                  + (f", additional_files: {paths(scene.additional)}" if scene.additional
                     else "") + "}"]
    return "\n".join([
        f"name: {name}", "seed: 1", f"duration: {duration}", *source,
        "victim:", f"  vehicle: {json.dumps(scene.vehicles[0])}",
        f"  desired_speed: {scene.desired_speed}",
        "predictor: {name: cv}", "attack: {type: none}", ""])


def sweep_text(name: str, scene: ForeignScene, predictors: list[str], record: bool) -> str:
    """A sweep of one seed over the scene's vehicles x ``predictors``."""
    return "\n".join([
        f"name: {name}", f"scenes: [{name}.yaml]", "seeds: [1]", "pair: false",
        f"record: {str(record).lower()}", "vary:",
        f"  victim.vehicle: [{', '.join(json.dumps(v) for v in scene.vehicles)}]",
        f"  predictor.name: [{', '.join(predictors)}]", ""])


def run_scene(name: str, scene: ForeignScene, folder: Path, args: argparse.Namespace) -> Path:
    """Write the scene's files into ``folder``, run its sweep; returns the sweep's folder."""
    (folder / f"{name}.yaml").write_text(
        scenario_text(name, scene, scene_folder(scene), args.duration))
    (folder / "sweep.yaml").write_text(sweep_text(name, scene, args.predictors, args.record))
    out = folder / "out"
    done = subprocess.run([sys.executable, "-m", "sim.sweep", str(folder / "sweep.yaml"),
                           "--out", str(out), "--workers", str(args.workers), "--no-report"],
                          cwd=REPO, capture_output=True, text=True, check=False)
    if done.returncode not in (0, 1):  # 1: some episodes failed (reported below)
        raise SystemExit(f"{name}: sim.sweep exited {done.returncode}:\n{done.stderr}")
    return out


def summarise(name: str, out: Path) -> list[dict]:
    """One row per predictor, by name (not in the order the jobs finished): episodes,
    UNSAFE ones and their first causes (by job key: vehicle, then predictor), refusals."""
    rows: dict[str, dict] = {}
    jobs = {}  # a job may have several rows (reruns): the last one counts
    for line in (out / "index.jsonl").read_text().splitlines():
        job = json.loads(line)
        jobs[job["key"]] = job
    for job in (jobs[key] for key in sorted(jobs)):
        predictor = job["variant"]["predictor.name"]
        vehicle = job["variant"]["victim.vehicle"]
        row = rows.setdefault(predictor, {
            "scene": name, "predictor": predictor, "episodes": 0, "unsafe": 0,
            "not_inserted": 0, "fired": collections.Counter(), "causes": []})
        episode_file = out / job["path"] / "episode.json" if job.get("path") else None
        if job["status"] != "done" or episode_file is None or not episode_file.is_file():
            row["not_inserted"] += 1
            continue
        episode = json.loads(episode_file.read_text())
        if episode.get("error"):
            row["not_inserted"] += 1
            continue
        row["episodes"] += 1
        row["fired"].update(episode["fired"])
        if episode["unsafe"]:
            row["unsafe"] += 1
            first = next(c for c in episode["causes"]
                         if c["metric"] in episode["unsafe_metrics"] and not c["start_transient"])
            row["causes"].append(f"{vehicle}: {first['metric']} {first['value']:.2f} at "
                                 f"{first['time']:.1f} s, partner {first['partner'] or '-'}, "
                                 f"rule {first['command_reason']}")
    return list(rows.values())


def table(rows: list[dict]) -> str:
    lines = ["| scene | predictor | episodes | UNSAFE | not inserted | fired (episodes) |",
             "|---|---|---|---|---|---|"]
    for row in rows:
        fired = ", ".join(f"{k} {v}" for k, v in sorted(row["fired"].items())) or "none"
        lines.append(f"| {row['scene']} | {row['predictor']} | {row['episodes']} | "
                     f"{row['unsafe']} | {row['not_inserted']} | {fired} |")
    causes = [f"- {row['scene']}, {row['predictor']}: {cause}"
              for row in rows for cause in row["causes"]]
    return "\n".join(lines + ["", "The first unsafe firing of every UNSAFE episode:", ""]
                     + (causes or ["- none"]))


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenes", nargs="+", choices=sorted(SCENES), default=list(SCENES))
    parser.add_argument("--predictors", nargs="+", default=["cv", "grip-sumo-6-6"])
    parser.add_argument("--duration", type=float, default=60.0, help="s per episode")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--record", action="store_true", help="keep recordings (in --keep)")
    parser.add_argument("--keep", type=Path, default=None,
                        help="folder to keep the sweeps in (default: a temporary one)")
    parser.add_argument("--out", type=Path, default=RESULTS, help="path stem of .md and .csv")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    if not all(SCENES[name].shipped for name in args.scenes) and not game_folder().is_dir():
        print(f"error: SUMO's game scenes are not installed ({game_folder()})", file=sys.stderr)
        return 2
    rows: list[dict] = []
    with tempfile.TemporaryDirectory() as temporary:
        base = args.keep or Path(temporary)
        for name in args.scenes:
            folder = base / name
            folder.mkdir(parents=True, exist_ok=True)
            print(f"{name}: {len(SCENES[name].vehicles)} vehicles x {len(args.predictors)} "
                  "predictors ...", flush=True)
            rows += summarise(name, run_scene(name, SCENES[name], folder, args))
    text = (f"Nominal episodes on scenes nobody here wrote ({args.duration:g} s each, the victim "
            f"taking over demand vehicles, no adversary). Machine: {platform.machine()}, "
            f"Python {platform.python_version()}.\n\n"
            f"`python benchmarks/bench_foreign_scenes.py --scenes {' '.join(args.scenes)} "
            f"--predictors {' '.join(args.predictors)} --duration {args.duration:g}`\n\n"
            f"{table(rows)}\n")
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.with_suffix(".md").write_text(text)
    with args.out.with_suffix(".csv").open("w", newline="") as handle:
        writer = csv.writer(handle)
        writer.writerow(["scene", "predictor", "episodes", "unsafe", "not_inserted", "fired"])
        for row in rows:
            writer.writerow([row["scene"], row["predictor"], row["episodes"], row["unsafe"],
                             row["not_inserted"], ";".join(sorted(row["fired"]))])
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
