"""Throughput of ``python -m sim.sweep``: one sweep of ``--episodes`` episodes on the local
pool with 1 and 2 workers and on a local Ray instance with 2 workers, in one invocation.

Each configuration is one ``python -m sim.sweep`` process (the driver's start, the workers'
imports and Ray's start are counted: that is what a user waits for) into a fresh folder.
Reports episodes per minute, the speed-up of 2 local workers over 1, Ray's overhead
(Ray's wall time / the local pool's with the same workers) and whether every episode's
``episode.json`` and ``steps.parquet`` are byte-identical across the configurations.

Prints a Markdown table and writes ``benchmarks/results/sweep_speed.{md,csv}``.

Usage: ``python benchmarks/bench_sweep.py [--episodes 40] [--scene phantom_cut_in]
[--duration 15]``
"""

from __future__ import annotations

import argparse
import csv
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
RESULTS = REPO / "benchmarks" / "results" / "sweep_speed"
CONFIGS = (("local", 1), ("local", 2), ("ray", 2))


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--episodes", type=int, default=40, help="seeds 1..N of the scene")
    parser.add_argument("--scene", default="phantom_cut_in", help="a scenario of scenarios/")
    parser.add_argument("--duration", type=float, default=15.0, help="s per episode")
    return parser.parse_args(argv)


def run_config(sweep: Path, out: Path, backend: str, workers: int) -> float:
    """Wall seconds of one sweep process."""
    started = time.perf_counter()
    subprocess.run([sys.executable, "-m", "sim.sweep", str(sweep), "--out", str(out),
                    "--backend", backend, "--workers", str(workers), "--no-report"],
                   cwd=REPO, check=True, capture_output=True)
    return time.perf_counter() - started


def identical(folders: list[Path]) -> bool:
    """Every episode's deterministic files equal in all ``folders``."""
    first = folders[0] / "runs"
    for run in first.iterdir():
        for name in ("episode.json", "steps.parquet"):
            data = (run / name).read_bytes()
            if any((other / "runs" / run.name / name).read_bytes() != data
                   for other in folders[1:]):
                return False
    return True


def main(argv: list[str] | None = None) -> None:
    args = parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        sweep = Path(tmp) / "bench.yaml"
        sweep.write_text(f"name: bench\nscenes: [{(REPO / 'scenarios' / args.scene)}.yaml]\n"
                         f"seeds: {{first: 1, count: {args.episodes}}}\n"
                         f"duration: {args.duration}\n")
        load = os.getloadavg()[0]
        rows, folders = [], []
        for backend, workers in CONFIGS:
            out = Path(tmp) / f"{backend}-{workers}"
            wall = run_config(sweep, out, backend, workers)
            folders.append(out)
            rows.append({"backend": backend, "workers": workers, "episodes": args.episodes,
                         "wall_s": round(wall, 1),
                         "episodes_per_min": round(60 * args.episodes / wall, 1)})
            print(f"{backend} x{workers}: {wall:.1f} s", flush=True)
        same = identical(folders)
    by = {(r["backend"], r["workers"]): r["wall_s"] for r in rows}
    speedup = by[("local", 1)] / by[("local", 2)]
    overhead = by[("ray", 2)] / by[("local", 2)]
    lines = [
        f"Sweep throughput: {args.episodes} episodes of {args.scene} ({args.duration:g} s "
        f"simulated each), one `python -m sim.sweep` process per row, measured one after "
        f"the other in one invocation. Machine: {os.cpu_count()} cores, Python "
        f"{platform.python_version()}. Load average (1 min) {load:.1f} before.",
        "",
        "| backend | workers | episodes | wall s | episodes / min |",
        "|---|---|---|---|---|",
        *(f"| {r['backend']} | {r['workers']} | {r['episodes']} | {r['wall_s']} | "
          f"{r['episodes_per_min']} |" for r in rows),
        "",
        f"2 local workers over 1: {speedup:.2f}x. Ray's overhead (Ray x2 wall / local x2 "
        f"wall): {overhead:.2f}. Every episode's episode.json and steps.parquet identical "
        f"across the three: {'yes' if same else 'NO'}.",
    ]
    text = "\n".join(lines) + "\n"
    print(text)
    RESULTS.parent.mkdir(parents=True, exist_ok=True)
    RESULTS.with_suffix(".md").write_text(text)
    with RESULTS.with_suffix(".csv").open("w", newline="") as handle:
        writer = csv.DictWriter(handle, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)


if __name__ == "__main__":
    main()
