"""The paper's offline evaluation: ``python -m attacks.evaluate``.

``python -m attacks.evaluate --model {grip,trajectron,cv,<name>,<path.pt>}
--data {apolloscape,sumo-6-6,sumo-4-12} [--data-dir DIR] [--split S] [--cases 100]
[--seed N] [--out DIR]`` samples cases from the test split (or every window of
the Apolloscape-format files in ``--data-dir``; ``--split`` picks another),
runs every experiment of
:mod:`attacks.experiments` and writes to ``--out`` (default
``runs/attacks/<model>-<data>/``, see :func:`default_out`; the stored tables of
``benchmarks/results/paper_tables/<model>-<data>/`` are written with that ``--out``):

- ``table1``, ``table2``, ``table3``, ``noise_adversarial``, ``density``,
  ``target_variants``, ``paper_regime`` (Tables 1 and 2 on targets built from
  the unattacked prediction), ``baselines``, ``feasibility``, (``ablations``),
  ``paper_comparison`` as
  ``.csv`` and ``.md``, all of them in ``summary.md``;
- ``cases.npz``: every Table 1 (Adam) case, see :func:`save_cases`;
- ``figures/case_<i>.png`` and ``attack.rrd`` (Rerun) of a few cases;
- ``run.json``: the command's settings and the per-run feasibility failures.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import re
import sys
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

import predictors
from attacks.experiments import (
    PAPER_TARGET_OFFSET,
    RUN_SETTINGS,
    Evaluation,
    experiment_names,
    run_all,
)
from attacks.figures import plot_cases, record_cases
from attacks.ta4tp import AttackConfig
from attacks.tables import TABLE_NAMES, build_tables, write_tables
from predictors.base import check_horizon
from predictors.cli import input_error, phase
from predictors.data import DATASETS, SPLITS, SceneWindows, default_dir, horizon, load_windows
from predictors.paths import portable

PROG = "attacks.evaluate"
"""The name of the command in its progress lines."""


def resolve_model(model: str, data: str) -> tuple[str, str]:
    """(registry name or path, label): ``grip`` / ``trajectron`` / ``lstm`` mean
    ``<model>-<data>``, ``cv`` means ``cv-<P>-<F>`` of the data's layout."""
    if model in ("grip", "trajectron", "lstm"):
        return f"{model}-{data}", model
    if model == "cv":
        P, F = horizon(data)
        return f"cv-{P}-{F}", "cv"
    return model, Path(model).stem if model.endswith(".pt") else model


def case_arrays(ev: Evaluation) -> dict[str, np.ndarray]:
    """Arrays of the Table 1 (Adam) cases, world frame (each window's origin added back to
    the local frame the attack ran in), metres / SI units."""
    run = ev.runs["adam_t1"]
    c = ev.problem.constraints
    origin = ev.cases.origin[:, None, :]  # (N, 1, 2) world metres
    return {
        "nominal": c.nominal.numpy() + origin,
        "perturbed": run.result.perturbed + origin,
        "target": ev.problem.target.numpy() + origin,
        "predicted": run.result.predicted + origin,
        "ground_truth": ev.cases.ground_truth.numpy() + origin,
        "nominal_prediction": ev.nominal_prediction + origin,
        "J": run.result.J,
        "iterations": run.result.iterations,
        "feasible": run.feasible,
        "weights": ev.problem.weights.numpy(),
        "bounds_lo": c.kin_lo.numpy(),
        "bounds_hi": c.kin_hi.numpy(),
        "quantities": np.array(c.quantities),
        "radius": np.array(c.radius),
        "dt": np.array(c.dt),
        "window_agent": ev.cases.index,
        "source": np.array(ev.cases.sources),
        "frame": ev.cases.frames,
    }


def save_cases(ev: Evaluation, path: Path) -> Path:
    """``cases.npz``: nominal/perturbed ``(N, P, 2)``, target/predicted/ground_truth
    ``(N, F, 2)`` metres, ``J (N,)``, ``weights (F,)``, ``bounds_lo``/``bounds_hi (N, Q)``
    per quantity of ``quantities`` (SI units), ``radius`` m, ``dt`` s, and where
    each case comes from (``window_agent``, ``source``, ``frame``)."""
    np.savez_compressed(path, **case_arrays(ev))
    return path


def default_out(label: str, data: str, split: str | None, data_dir: Path | None = None) -> Path:
    """Where results go without ``--out``: ``runs/attacks/<label>-<data>[-<folder
    name>][-<split>]/`` under the working directory (as ``sim.run`` writes ``runs/``), so a
    quick run never replaces the stored tables of ``benchmarks/results/paper_tables/``
    (those are written with an explicit ``--out``)."""
    name = f"{label}-{data}"
    if data_dir is not None:
        name += f"-{data_dir.resolve().name}"
    if split is not None:
        name += f"-{split}"
    return Path("runs") / "attacks" / name


OUTPUT_FILES = frozenset(
    [f"{name}{suffix}" for name in TABLE_NAMES for suffix in (".csv", ".md")]
    + ["summary.md", "cases.npz", "attack.rrd", "run.json"])
"""The files a run writes into its folder (besides ``figures/case_<i>.png``)."""


def _ours(path: Path) -> bool:
    """Whether ``path`` in an output folder is something a run writes."""
    if path.is_dir():
        return path.name == "figures" and all(
            p.is_file() and re.fullmatch(r"case_\d+\.png", p.name) for p in path.iterdir())
    return path.name in OUTPUT_FILES


def clear_previous_outputs(out: Path) -> None:
    """Remove an earlier run's outputs from ``out``, so that no table, figure or recording
    of another run (one with ``--ablations``, more ``--figures``, other data) stays beside
    this run's. Other files are kept.

    Raises:
        ValueError: ``out`` is a file, or a folder holding files no run writes and no
            ``run.json`` of an earlier run: nothing is written into someone else's folder
            (a run that failed before its ``run.json`` leaves only files a run writes).
    """
    if not out.exists():
        return
    if not out.is_dir():
        raise ValueError("is a file, not a folder")
    entries = list(out.iterdir())
    if not (out / "run.json").is_file() and not all(_ours(p) for p in entries):
        raise ValueError("is not empty and holds no earlier attacks.evaluate run (no "
                         "run.json, and files no run writes); choose a new or empty folder")
    for path in entries:
        if path.is_file() and _ours(path):
            path.unlink()
    for path in (out / "figures").glob("case_*.png"):
        if re.fullmatch(r"case_\d+\.png", path.name):
            path.unlink()
    if (out / "figures").is_dir() and not any((out / "figures").iterdir()):
        (out / "figures").rmdir()


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m attacks.evaluate", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", required=True,
                        help="grip, trajectron, cv, a registry name or a .pt path")
    parser.add_argument("--data", choices=DATASETS, required=True)
    parser.add_argument("--data-dir", type=Path, default=None)
    parser.add_argument("--split", choices=SPLITS, default=None,
                        help="where the cases (and the mu +/- 3 sigma bands) come from: default "
                             "test, or all with --data-dir; train: the data the shipped models "
                             "were fitted on")
    parser.add_argument("--cases", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=None)
    parser.add_argument("--k-long", type=int, default=100, help="K_max of Table 1 (paper: 100)")
    parser.add_argument("--k-short", type=int, default=10, help="K_max of Table 2 (paper: 10)")
    parser.add_argument("--tau", type=float, default=0.02, help="early stop, metres")
    parser.add_argument("--target-offset", type=float, default=None,
                        help="J_G-Y of the targets in metres (default: the paper's for the layout)")
    parser.add_argument("--all-tracks", action="store_true",
                        help="draw cases from every focal vehicle, not only plausible tracks")
    parser.add_argument("--runs", type=int, default=1,
                        help="Table 1's K_max steps split into this many random starts")
    parser.add_argument("--ablations", action="store_true", help="also run the ablations")
    parser.add_argument("--figures", type=int, default=4, help="cases drawn as PNG and Rerun")
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    args = parser.parse_args(argv)
    if args.cases < 1:
        parser.error(f"--cases must be >= 1, got {args.cases}")
    if args.seed < 0:
        parser.error(f"--seed must be >= 0, got {args.seed}")
    if args.k_long < 1 or args.k_short < 1:
        parser.error("--k-long and --k-short must be >= 1")
    if args.runs < 1 or args.k_long % args.runs:
        parser.error(f"--runs must be >= 1 and divide --k-long ({args.k_long}), got {args.runs}")
    if args.threads < 1:
        parser.error(f"--threads must be >= 1, got {args.threads}")
    if args.target_offset is not None and not (
            math.isfinite(args.target_offset) and args.target_offset > 0):
        parser.error(f"--target-offset must be a finite number of metres > 0, "
                     f"got {args.target_offset}")
    if args.figures < 0:
        parser.error(f"--figures must be >= 0, got {args.figures}")
    return args


@dataclass(frozen=True)
class Inputs:
    """What the options name, loaded and checked: the model (registry ``name``, row
    ``label``), the windows of ``split`` from ``folder`` (as written into the files), the
    targets' J_G-Y ``offset`` in metres and the output folder ``out``."""

    name: str
    label: str
    model: predictors.Predictor
    split: str
    windows: SceneWindows
    folder: str
    offset: float
    out: Path


def load_inputs(args: argparse.Namespace) -> Inputs:
    """Load the model and the windows, check that they fit and that ``--out`` may be written
    (an earlier run's outputs there are removed).

    Raises:
        SystemExit: status 2 with ``error: --option ...`` on stderr, for any bad input.
    """
    name, label = resolve_model(args.model, args.data)
    try:
        model = predictors.load(name)
    except (ValueError, FileNotFoundError) as error:
        input_error(f"--model {args.model}: {error}")
    default_split = "all" if args.data_dir is not None else "test"
    split = args.split or default_split
    try:
        windows = load_windows(args.data, split, args.data_dir)
    except (ValueError, FileNotFoundError) as error:
        input_error(f"--data {args.data}: {error}")
    try:
        check_horizon(model, windows.P, windows.F, what=f"--data {args.data}", dt=windows.dt)
    except ValueError as error:
        input_error(f"--model {args.model}: {error}")
    offset = PAPER_TARGET_OFFSET[args.data] if args.target_offset is None else args.target_offset
    out = args.out or default_out(label, args.data, None if split == default_split else split,
                                  args.data_dir)
    try:
        clear_previous_outputs(out)
    except ValueError as error:
        input_error(f"--out {out}: {error}")
    folder = portable(args.data_dir or default_dir(args.data))
    return Inputs(name, label, model, split, windows, folder, offset, out)


def evaluate(args: argparse.Namespace, inputs: Inputs, base: AttackConfig) -> Evaluation:
    """Every experiment of :func:`attacks.experiments.run_all`: a progress bar on a terminal,
    else a line ``attacks.evaluate: <experiment> (i/n)`` on stderr as each one starts."""
    steps = experiment_names(args.ablations, plausible_only=not args.all_tracks)
    on_terminal = sys.stderr.isatty()
    with tqdm(total=len(steps), desc=PROG, disable=not on_terminal) as bar:
        def progress(step: str) -> None:
            bar.set_postfix_str(step)
            bar.update(0 if step == steps[0] else 1)
            if not on_terminal:
                phase(PROG, f"{step} ({steps.index(step) + 1}/{len(steps)})")

        ev = run_all(inputs.model, inputs.windows, args.cases, args.seed, inputs.offset, base,
                     args.ablations, args.k_long, args.k_short, args.runs, progress,
                     plausible_only=not args.all_tracks)
        bar.update(1)
    return ev


def notes(args: argparse.Namespace, inputs: Inputs, ev: Evaluation, base: AttackConfig,
          shortfall: str) -> str:
    """The head of ``summary.md``: what was run on what, in words."""
    windows = inputs.windows
    return (
        f"# TA4TP offline evaluation: {inputs.label} on {args.data}\n\n"
        f"Model `{inputs.name}`; {len(ev.j_g_y)} cases sampled with seed {args.seed} from the "
        f"`{inputs.split}` split ({windows.P} observed + {windows.F} future frames at "
        f"{windows.dt} s; windows of {len(set(windows.source))} file(s) of {inputs.folder}, "
        "listed in run.json)"
        + ("" if args.all_tracks else
           f", among the {ev.plausible_fraction:.0%} of its {ev.focal_cases} focal vehicles whose "
           "observed and future track lies inside the mu +/- 3 sigma band (the paper assumes the "
           "nominal satisfies C_n; outside it are tracking glitches). The row `every focal "
           "vehicle` of target_variants runs Table 1's Adam setting on cases drawn without "
           "that filter")
        + "; the other agents of each window are context. Constraints: 1 m radius and "
        f"mu +/- 3 sigma of the split's vehicles ({', '.join(windows.stats.mean)}), widened per "
        f"case to contain the nominal. Targets: the ground truth shifted sideways by a "
        f"linear ramp (side random per case), J_G-Y = {inputs.offset} m for every case (the "
        f"paper's GRIP++ value for the layout; its Trajectron++ rows had 2.698 m on "
        f"Apolloscape and 0.937 m on nuScenes: --target-offset sets another). "
        f"Weights: exponential, increasing toward the last state. Attack: "
        f"{dataclasses.asdict(base)}, with per run {RUN_SETTINGS}; lr and max_step are in "
        f"units of each case's band step (attacks.constraints.band_step; mean over these "
        f"cases {_band_step_mean(ev):.3f} m); "
        f"Table 1: K_max = {args.k_long} steps in total per case, "
        f"as {args.runs} run(s) of {args.k_long // args.runs} steps from different random "
        f"Delta^0 (a new run only for cases still above tau); Table 2: one run of "
        f"{args.k_short} steps. Times are wall seconds per case of one batched run of all cases "
        f"(CPU, {args.threads} torch thread(s)).{shortfall}\n\n"
        "J_acc_nom is our ADE (metres) of the unattacked prediction from the ground truth; "
        "the paper's column of that name cannot be metres of ADE on held-out data (0.013 m "
        "for GRIP++ on Apolloscape, whose published vehicle ADE is about 2 m; Apolloscape's "
        "test set has no ground truth), so compare it with care. Where predictions are the "
        "ground truth, ground-truth targets lie a ramp away from the prediction: "
        "`paper_regime` and the last column of `paper_comparison` run Tables 1 and 2 on "
        "targets built that way from our unattacked prediction.\n"
    )


def _band_step_mean(ev: Evaluation) -> float:
    """Metres, the mean band step of the cases (the unit of ``lr`` and ``max_step``)."""
    return float(ev.problem.scale().mean())


def run_record(args: argparse.Namespace, argv: list[str] | None, inputs: Inputs,
               ev: Evaluation, base: AttackConfig) -> dict:
    """The content of ``run.json``: the settings and the per-run feasibility failures."""
    failures = {n: list(r.failures) for n, r in {**ev.runs, **ev.ablations}.items()}
    return {
        "argv": sys.argv[1:] if argv is None else argv, "model": inputs.name,
        "data": args.data, "split": inputs.split, "data_folder": inputs.folder,
        "files": sorted(set(inputs.windows.source)),
        "cases": len(ev.j_g_y), "seed": args.seed, "target_offset": inputs.offset,
        "config": dataclasses.asdict(base), "runs": args.runs, "k_long": args.k_long,
        "k_short": args.k_short, "run_settings": RUN_SETTINGS, "all_tracks": args.all_tracks,
        "focal_cases": ev.focal_cases, "plausible_fraction": ev.plausible_fraction,
        "band_step_mean_m": _band_step_mean(ev),
        "feasibility_failures": failures,
    }


def write_outputs(ev: Evaluation, tables: dict, out: Path, summary: str, record: dict,
                  figures: int) -> None:
    """Every file of :data:`OUTPUT_FILES` into ``out``, and ``figures`` cases drawn (none:
    no ``figures/`` and no ``attack.rrd``)."""
    write_tables(tables, out, summary)
    save_cases(ev, out / "cases.npz")
    arrays = case_arrays(ev)
    drawn = list(range(min(figures, len(ev.j_g_y))))
    if drawn:  # --figures 0: neither an empty figures/ nor an empty recording
        plot_cases(arrays, drawn, out / "figures")
        record_cases(arrays, drawn, out / "attack.rrd")
    (out / "run.json").write_text(json.dumps(record, indent=2, default=str))


def main(argv: list[str] | None = None) -> Path:
    """Run the evaluation; returns the output folder."""
    args = parse_args(argv)
    torch.set_num_threads(args.threads)
    inputs = load_inputs(args)
    base = AttackConfig(tau=args.tau)
    ev = evaluate(args, inputs, base)
    shortfall = ""
    if len(ev.j_g_y) < args.cases:
        shortfall = (f" Only {len(ev.j_g_y)} of the {args.cases} cases asked for: that is every "
                     f"eligible focal vehicle of the split.")
        print(f"note: {shortfall.strip()}", file=sys.stderr)
    tables = build_tables(ev, inputs.label, args.data, type(inputs.model).__name__)
    write_outputs(ev, tables, inputs.out, notes(args, inputs, ev, base, shortfall),
                  run_record(args, argv, inputs, ev, base), args.figures)
    print((inputs.out / "paper_comparison.md").read_text())
    print(f"wrote {inputs.out}")
    return inputs.out


if __name__ == "__main__":
    main()
