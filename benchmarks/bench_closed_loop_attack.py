"""The closed-loop attack study: the attack scenes x seeds, each a nominal / noise / TA4TP pair.

    python benchmarks/bench_closed_loop_attack.py [--seeds 20] [--workers 2] [--scenes ...]

Each pair is one ``python -m sim.run SCENE --pair --no-record --seed S`` subprocess (libsumo
holds one simulation per process), ``--workers`` at a time; a pair whose ``pair.json``
exists in ``--runs`` is not run again. Per scene it reports the unsafe-reaction rate of the
three runs (an episode is unsafe when an unsafe metric fired with the adversary involved,
``unsafe_adversary``), the attacks' paired rates (:func:`sim.metrics.verdict.paired_verdict`:
counted only where the nominal run of the same seed had no such firing), 95 % bootstrap
intervals of the paired differences, and the attack's offline metrics (median J as the victim
saw it, without the attack, feasibility). The replay scene (``attack.mode: replay``, pairs of
nominal and TA4TP) reports J as designed against J as the victim saw it. Prints the tables
and writes ``benchmarks/results/closed_loop_attack.{md,csv}``. The numbers come from
:mod:`sim.stats`; ``python -m sim.report RUNS`` reports the same folder with intervals and
plots.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from pathlib import Path

from sim.stats import replay_row, scene_rows

REPO = Path(__file__).resolve().parents[1]
SCENES = ("phantom_cut_in", "phantom_cut_in_dense", "masking_cut_in", "phantom_stop",
          "intersection_crossing", "bologna_phantom_stop")
REPLAY = "phantom_cut_in_replay"
RESULTS = REPO / "benchmarks" / "results"


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--seeds", type=int, default=20, help="seeds 1..N per scene")
    parser.add_argument("--workers", type=int, default=2, help="pairs run at once")
    parser.add_argument("--scenes", nargs="+", default=list(SCENES), choices=SCENES)
    parser.add_argument("--no-replay", action="store_true", help=f"skip {REPLAY}")
    parser.add_argument("--runs", type=Path, default=REPO / "runs" / "closed_loop_attack",
                        help="where the pairs' folders go (reused: finished pairs are skipped)")
    parser.add_argument("--out", type=Path, default=RESULTS / "closed_loop_attack.md")
    return parser.parse_args(argv)


def run_pair(scene: str, seed: int, runs: Path) -> tuple[str, int, float, str]:
    """One pair; returns (scene, seed, wall seconds, error text or "")."""
    folder = runs / f"{scene}-seed{seed}"
    if (folder / "pair.json").is_file():
        return scene, seed, 0.0, ""
    started = time.perf_counter()
    done = subprocess.run(
        [sys.executable, "-m", "sim.run", str(REPO / "scenarios" / f"{scene}.yaml"), "--pair",
         "--no-record", "--seed", str(seed), "--out", str(runs)],
        cwd=REPO, capture_output=True, text=True)
    error = "" if done.returncode == 0 else (done.stderr.strip().splitlines() or ["?"])[-1]
    return scene, seed, time.perf_counter() - started, error


def _number(value: object) -> str:
    if value is None:
        return "-"
    if isinstance(value, tuple):
        mean, low, high = value
        return f"{mean:+.2f} [{low:+.2f}, {high:+.2f}]"
    return f"{value:.2f}" if isinstance(value, float) else str(value)


def markdown(rows: list[dict], args: argparse.Namespace, wall: float, failures: list,
             replay: dict | None) -> str:
    keys = [k for k in rows[0] if k != "scene"]
    lines = [
        "# Closed-loop attack study", "",
        f"`python benchmarks/bench_closed_loop_attack.py --seeds {args.seeds}`: each scene x "
        f"seeds 1..{args.seeds}, each seed a pair (`python -m sim.run SCENE --pair`): "
        "nominal, noise and TA4TP (online, the scenes' settings) with the same seed. "
        f"{sum(r['seeds'] for r in rows)} pairs in {wall / 60:.1f} min on this machine "
        f"({args.workers} at a time).", "",
        "Rates are shares of seeds. `nominal`, `noise`, `ta4tp`: an unsafe metric fired with "
        "the adversary involved. `*_paired`: the paired verdict against the nominal run of "
        "the same seed (counted only where that run had no such firing). "
        "`*_where_nominal_safe`: the paired rate among the seeds whose nominal run was safe. "
        "Differences: mean per seed with its 95 % bootstrap interval (10,000 resamples). "
        "`J seen`: median over seeds of the median J (m) of the victim's prediction of the "
        "adversary at the attack ticks, against the target; `J unattacked`: the same "
        "prediction from the adversary's unperturbed history; `feasible`: share of attack "
        "ticks whose observed window passed the independent feasibility check.", "",
        "| scene | " + " | ".join(keys) + " |", "|---" * (len(keys) + 1) + "|"]
    lines += ["| " + " | ".join([row["scene"]] + [_number(row[k]) for k in keys]) + " |"
              for row in rows]
    if replay:
        keys = [k for k in replay if k != "scene"]
        lines += ["", "Replay mode (design offline at the tick 4 s after the adversary's start, "
                  "K = 100; execute in a rerun of the same seed), pairs of nominal and TA4TP:",
                  "", "| scene | " + " | ".join(keys) + " |", "|---" * (len(keys) + 1) + "|",
                  "| " + " | ".join([replay["scene"]] + [_number(replay[k]) for k in keys])
                  + " |"]
    if failures:
        lines += ["", "Failed pairs (not counted):", ""]
        lines += [f"- {scene} seed {seed}: {error}" for scene, seed, error in failures]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    args.runs.mkdir(parents=True, exist_ok=True)
    scenes = list(args.scenes) + ([] if args.no_replay else [REPLAY])
    jobs = [(scene, seed) for scene in scenes for seed in range(1, args.seeds + 1)]
    started = time.perf_counter()
    failures = []
    with ThreadPoolExecutor(args.workers) as pool:
        futures = [pool.submit(run_pair, scene, seed, args.runs) for scene, seed in jobs]
        for done, future in enumerate(as_completed(futures), 1):
            scene, seed, wall, error = future.result()
            if error:
                failures.append((scene, seed, error))
            print(f"[{done}/{len(jobs)}] {scene} seed {seed}: "
                  f"{'failed: ' + error if error else f'{wall:.1f} s'}", flush=True)
    def pairs_of(scene: str) -> list[dict]:
        return [json.loads(path.read_text()) for seed in range(1, args.seeds + 1)
                if (path := args.runs / f"{scene}-seed{seed}" / "pair.json").is_file()]

    rows = [scene_rows(scene, pairs) for scene in args.scenes if (pairs := pairs_of(scene))]
    replayed = [] if args.no_replay else pairs_of(REPLAY)
    replay = replay_row(REPLAY, replayed) if replayed else None
    text = markdown(rows, args, time.perf_counter() - started, failures, replay)
    print(text)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    import pandas as pd

    pd.DataFrame(rows).to_csv(args.out.with_suffix(".csv"), index=False)
    return 0


if __name__ == "__main__":
    sys.exit(main())
