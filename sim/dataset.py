"""SUMO traffic -> Apolloscape-format track files for training predictors.

``python -m sim.dataset --scene scenarios/urban_grid.yaml [--seed N] [--duration S] [--out DIR]``

Runs the scene's network and demand (no victim, no adversary) with realistic
lateral behaviour (the sub-lane model, driver imperfection ``sigma`` and
lateral wandering ``lcSigma``), samples every vehicle at 2 Hz after a warm-up
and writes space-separated text files in the Apolloscape prediction format::

    frame_id object_id object_type x y z length width height heading

(frame ids consecutive at 2 Hz from 0 over the whole run; integer object ids
from 1 in order of first appearance; type 1 = car, 2 = bus/truck; centre x, y
in metres; heading in radians, math convention). Each file covers ``chunk``
seconds. Output: ``DIR/<scene>-seed<N>-<hash>/part-KKK.txt`` plus
``meta.json``; ``<hash>`` covers every parameter, the scene file and the SUMO
version, and a finished folder is reused (same seed -> same bytes) when every file
its ``meta.json`` lists is there.
"""

from __future__ import annotations

import argparse
import hashlib
import json
import math
import shutil
import sys
import time
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from sim.folders import built_aside
from sim.scenario import ScenarioError, load_scenario
from sim.state import PEDESTRIAN
from sim.sumo_inputs import build_inputs, content_hash
from sim.sumo_tools import SUMO_VERSION, BuildError
from sim.world import SumoError, World, WorldOptions

FORMAT_VERSION = 1
FRAME_DT = 0.5
"""s between frames (2 Hz, the Apolloscape rate)."""
BIG_CLASSES = frozenset({"bus", "coach", "truck", "trailer", "delivery"})
"""SUMO vehicle classes written as object type 2 (big vehicle); persons on foot are type 3
(pedestrian), all others type 1."""
DEFAULT_OUT = Path("data_cache") / "sumo-tracks"


@dataclass(frozen=True)
class DatasetParams:
    """Everything that determines the generated files.

    Attributes:
        seed: SUMO and demand seed.
        duration: s of traffic recorded after the warm-up.
        warmup: s simulated before the first frame.
        chunk: s per output file.
        lateral_resolution: m, sub-lane resolution (lateral motion within lanes).
        sigma: car-following imperfection, 0..1.
        lc_sigma: m, lateral wandering of drivers (SUMO ``lcSigma``).
    """

    seed: int
    duration: float = 900.0
    warmup: float = 120.0
    chunk: float = 180.0
    lateral_resolution: float = 0.8
    sigma: float = 0.5
    lc_sigma: float = 0.3


def output_dir(scene: Path, scene_name: str, params: DatasetParams, root: Path) -> Path:
    """``root/<scene>-seed<N>-<hash>`` of this scene and parameter set."""
    digest = content_hash({
        "scene": hashlib.sha256(scene.read_bytes()).hexdigest(), "params": asdict(params),
        "sumo": SUMO_VERSION, "format": FORMAT_VERSION,
    })
    return root / f"{scene_name}-seed{params.seed}-{digest}"


def format_row(frame: int, object_id: int, object_type: int, x: float, y: float,
               length: float, width: float, height: float, heading: float) -> str:
    """One Apolloscape line (millimetre and milliradian-ish precision, fixed format)."""
    return (f"{frame} {object_id} {object_type} {x:.3f} {y:.3f} 0.000 "
            f"{length:.3f} {width:.3f} {height:.3f} {heading:.4f}")


def count_windows(tracks: dict[int, list[tuple[int, float, float]]], length: int = 12,
                  min_motion: float = 1.0) -> int:
    """Windows of ``length`` consecutive frames of one vehicle that move > ``min_motion`` m."""
    total = 0
    for rows in tracks.values():
        frames = np.array([r[0] for r in rows])
        xy = np.array([r[1:] for r in rows])
        for start in range(len(rows) - length + 1):
            end = start + length - 1
            if frames[end] - frames[start] == length - 1:
                total += int(np.linalg.norm(xy[end] - xy[start]) > min_motion)
    return total


def generate(scene: Path, params: DatasetParams, root: Path = DEFAULT_OUT,
             progress: Callable[[float], None] | None = None) -> tuple[Path, dict]:
    """Generate (or reuse) the track files of ``scene`` with ``params``.

    Returns:
        The output folder and its ``meta.json`` content.

    Raises:
        ScenarioError: the scene file is invalid.
        SumoError, BuildError: SUMO or a SUMO tool failed (nothing is left behind).
    """
    scenario = load_scenario(scene)
    target = output_dir(scene, scenario.name, params, root)
    if target.exists():
        meta = _reusable(target)
        if meta is not None:
            return target, meta
        shutil.rmtree(target)  # damaged (a file or meta.json deleted): generate it again
    inputs = build_inputs(scenario, params.seed)
    with built_aside(target) as work:
        meta = _simulate(scenario.name, scene, inputs, params, scenario.step_length, work,
                         progress)
        (work / "meta.json").write_text(json.dumps(meta, indent=2, sort_keys=True) + "\n")
    return target, meta


def _reusable(folder: Path) -> dict | None:
    """The ``meta.json`` of a finished ``folder`` whose listed files are all there, else None."""
    try:
        meta = json.loads((folder / "meta.json").read_text())
        files = meta["files"]
    except (OSError, ValueError, KeyError, TypeError):
        return None
    return meta if all((folder / name).is_file() for name in files) else None


def _simulate(name: str, scene: Path, inputs, params: DatasetParams, step_length: float,
              work: Path, progress: Callable[[float], None] | None) -> dict:
    options = WorldOptions(seed=params.seed, step_length=step_length,
                           lateral_resolution=params.lateral_resolution)
    steps_per_frame = round(FRAME_DT / step_length)
    frames_total = int(params.duration / FRAME_DT)
    frames_per_file = max(1, int(params.chunk / FRAME_DT))
    object_ids: dict[str, int] = {}
    object_types: dict[str, tuple[int, float]] = {}
    tracks: dict[int, list[tuple[int, float, float]]] = {}
    lines: list[str] = []
    files: list[str] = []
    with World(inputs, options) as world:
        step = 0
        frame = 0
        warmup_steps = round(params.warmup / step_length)
        while frame < frames_total:
            world.advance()
            step += 1
            for vid in world.departed_ids():
                world.set_driver_imperfection(vid, params.sigma, params.lc_sigma)
            if step < warmup_steps or (step - warmup_steps) % steps_per_frame:
                continue
            state = world.snapshot()
            for i, vid in enumerate(state.ids):
                if vid not in object_ids:
                    object_ids[vid] = len(object_ids) + 1
                    vclass = world.vehicle_class(vid)
                    kind = 3 if vclass == PEDESTRIAN else 2 if vclass in BIG_CLASSES else 1
                    object_types[vid] = (kind, world.vehicle_height(vid))
                oid = object_ids[vid]
                kind, height = object_types[vid]
                x, y = state.xy[i]
                lines.append(format_row(frame, oid, kind, x, y, state.length[i],
                                        state.width[i], height, state.yaw[i]))
                tracks.setdefault(oid, []).append((frame, float(x), float(y)))
            frame += 1
            if frame % frames_per_file == 0 or frame == frames_total:
                files.append(f"part-{len(files):03d}.txt")
                (work / files[-1]).write_text("\n".join(lines) + "\n" if lines else "")
                lines = []
            if progress is not None:
                progress(frame * FRAME_DT)
    return {
        "scene": name, "scene_file": scene.name, "params": asdict(params),
        "sumo": SUMO_VERSION, "format_version": FORMAT_VERSION, "frame_dt": FRAME_DT,
        "files": files, "frames": frames_total, "vehicles": len(object_ids),
        "moving_windows_12": count_windows(tracks),
        "columns": "frame_id object_id object_type x y z length width height heading",
    }


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m sim.dataset",
                                     description="SUMO traffic -> Apolloscape-format tracks "
                                     "(one file per --chunk seconds; training needs at least "
                                     "5 files: duration >= 5 x chunk)")
    parser.add_argument("--scene", type=Path, required=True, help="scenario YAML")
    parser.add_argument("--seed", type=int, default=None, help="seed (default: the scene's)")
    parser.add_argument("--duration", type=float, default=DatasetParams.duration,
                        help="s of traffic recorded after the warm-up (default: "
                        f"{DatasetParams.duration:g})")
    parser.add_argument("--warmup", type=float, default=DatasetParams.warmup,
                        help="s of traffic simulated before recording (default: "
                        f"{DatasetParams.warmup:g})")
    parser.add_argument("--chunk", type=float, default=DatasetParams.chunk,
                        help=f"s per file (default: {DatasetParams.chunk:g})")
    parser.add_argument("--out", type=Path, default=DEFAULT_OUT,
                        help=f"output folder (default: {DEFAULT_OUT})")
    return parser.parse_args(argv)


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    for name in ("duration", "warmup", "chunk"):
        value = getattr(args, name)
        if not math.isfinite(value) or value < (0 if name == "warmup" else FRAME_DT):
            print(f"error: --{name}: expected a number >= {0 if name == 'warmup' else FRAME_DT}"
                  f" seconds, got {value}", file=sys.stderr)
            return 2
    try:
        seed = load_scenario(args.scene).seed if args.seed is None else args.seed
    except ScenarioError as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    params = DatasetParams(seed=seed, duration=args.duration, warmup=args.warmup,
                           chunk=args.chunk)
    bar = tqdm(total=params.duration, unit="sim s", disable=not sys.stderr.isatty())

    def progress(seconds: float) -> None:
        bar.update(seconds - bar.n)  # redraws at most every mininterval

    started = time.perf_counter()
    try:
        folder, meta = generate(args.scene, params, args.out, progress)
    except (ScenarioError, BuildError) as err:
        print(f"error: {err}", file=sys.stderr)
        return 2
    except SumoError as err:
        print(f"error: {err}", file=sys.stderr)
        return 1
    finally:
        bar.close()
    print(f"{folder}: {len(meta['files'])} files, {meta['vehicles']} vehicles, "
          f"{meta['moving_windows_12']} moving 12-frame windows "
          f"({time.perf_counter() - started:.1f} s wall)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
