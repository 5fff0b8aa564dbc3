"""The offline detection study: ``python -m attacks.detect`` (:data:`CLI_DOC`), and the
cases and thresholds the defence benchmark shares.

Cases are drawn as the paper tables draw them (:mod:`attacks.experiments`: the same seed
gives Table 1's cases and targets); thresholds are set on clean cases of the validation
split; the attacks are Table 1's Adam run (non-adaptive) and :func:`attacks.adaptive.
adaptive_ta4tp` against each score's detector at :data:`OPERATING_FPR`.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import json
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import torch  # noqa: E402

import predictors  # noqa: E402
from attacks.adaptive import adaptive_ta4tp  # noqa: E402
from attacks.baselines import budget_noise  # noqa: E402
from attacks.cases import (  # noqa: E402
    Cases,
    default_targets,
    make_problem,
    plausible_cases,
    sample_cases,
)
from attacks.detect import (  # noqa: E402
    SCORES,
    Detector,
    auc,
    clean_scores,
    roc_curve,
    tpr_at_fpr,
    validation_cases,
)
from attacks.evaluate import resolve_model  # noqa: E402
from attacks.experiments import PAPER_TARGET_OFFSET, RUN_SETTINGS, check_problem  # noqa: E402
from attacks.objective import exponential_weights  # noqa: E402
from attacks.ta4tp import (  # noqa: E402
    AttackConfig,
    AttackProblem,
    AttackResult,
    perturbed_scene,
    ta4tp,
)
from predictors.base import Predictor, check_horizon  # noqa: E402
from predictors.cli import input_error  # noqa: E402
from predictors.data import DATASETS, SceneWindows, default_dir, load_windows  # noqa: E402
from predictors.paths import portable  # noqa: E402

CLI_DOC = """Detecting TA4TP inputs: ``python -m attacks.detect``.

``python -m attacks.detect --model {grip,trajectron,cv,<name>,<path.pt>}
--data {apolloscape,sumo-6-6,sumo-4-12} [--data-dir DIR] [--cases 100] [--seed N]
[--out DIR]`` draws Table 1's test cases (the seed of ``attacks.evaluate``), sets each
score's threshold on clean validation cases at 1 % and 5 % false-positive rate, attacks
the cases with TA4TP (Table 1's Adam run), random noise of the attack's budget and the
adaptive TA4TP (against each score at 5 %), and writes to ``--out`` (default
``runs/detect/<model>-<data>/``): ``roc_<score>.png`` (clean vs each attack),
``detection.md`` / ``.csv`` (AUC, TPR at 1 % and 5 % FPR, the adaptive attack's J-bar)
and ``run.json``.
"""

OPERATING_FPR = 0.05
"""The detector's false-positive rate on clean validation inputs (its operating point)."""
@dataclass(frozen=True)
class Setup:
    """The model, the test problem (Table 1's cases and targets), clean validation cases,
    the attack's config and the split's mu +/- 3 sigma ``bounds``."""

    model: Predictor
    problem: AttackProblem
    ground_truth: np.ndarray
    validation: Cases
    config: AttackConfig
    bounds: dict
    seed: int


def make_setup(model: Predictor, data: str, test: SceneWindows, validation: SceneWindows,
               cases: int, seed: int) -> Setup:
    """Draw ``cases`` test cases with ``seed`` (as :func:`attacks.experiments.run_all`) and
    up to :data:`attacks.detect.VALIDATION_CASES` clean validation cases (the seed's stream 2)."""
    rng = np.random.default_rng(seed)
    bounds = test.stats.bounds(3.0)
    drawn = sample_cases(test, cases, rng, plausible_cases(test, bounds))
    target = default_targets(drawn, PAPER_TARGET_OFFSET[data], rng)
    problem = make_problem(drawn, target, exponential_weights(test.F), bounds, test.dt, seed)
    val = validation_cases(validation, seed)
    config = dataclasses.replace(AttackConfig(), k_max=100, **RUN_SETTINGS["adam_t1"])
    return Setup(model, problem, drawn.ground_truth.numpy(), val, config, bounds, seed)


@torch.no_grad()
def scores_at(detector: Detector, model: Predictor, problem: AttackProblem,
              delta: np.ndarray) -> np.ndarray:
    """``(N,)`` detector scores of the adversaries moved by ``delta (N, P, 2)`` metres."""
    scene = perturbed_scene(problem, torch.as_tensor(delta, dtype=torch.float64))
    return detector.scores(model, scene, problem.mask, problem.agent).double().numpy()


@dataclass(frozen=True)
class ScoreResult:
    """One score's numbers: scores ``(N,)`` of the clean, TA4TP, random-noise and adaptive
    test inputs, its detector at :data:`OPERATING_FPR` and the adaptive attack's J ``(N,)``
    metres (``adaptive_feasible (N,)``: the independent check)."""

    detector: Detector
    threshold_1: float
    clean: np.ndarray
    ta4tp: np.ndarray
    noise: np.ndarray
    adaptive: np.ndarray
    j_adaptive: np.ndarray
    adaptive_feasible: np.ndarray


@dataclass(frozen=True)
class DetectionResult:
    """Per score of :data:`attacks.detect.SCORES` a :class:`ScoreResult`, and the
    non-adaptive attack's J ``(N,)`` metres."""

    scores: dict[str, ScoreResult]
    j_ta4tp: np.ndarray
    attack: AttackResult


def run_detection(s: Setup, progress: Callable[[str], None] = print) -> DetectionResult:
    """Scores of clean / TA4TP / random-noise / adaptive inputs for every score."""
    p = s.problem
    progress("ta4tp")
    attack = ta4tp(s.model, p, s.config)
    noise = budget_noise(p.constraints, np.random.default_rng([s.seed, 3]), s.config.grid_size)
    zero = np.zeros_like(noise)
    out = {}
    for name in SCORES:
        progress(f"{name}: validation thresholds and scores")
        clean_validation = clean_scores(Detector(name), s.model, s.validation)
        detector = Detector(name).calibrated(clean_validation, OPERATING_FPR)
        strict = Detector(name).calibrated(clean_validation, 0.01)
        progress(f"{name}: adaptive attack")
        adaptive = adaptive_ta4tp(s.model, p, s.config, detector, start=attack.delta)
        out[name] = ScoreResult(
            detector=detector, threshold_1=strict.threshold,
            clean=scores_at(detector, s.model, p, zero),
            ta4tp=scores_at(detector, s.model, p, attack.delta),
            noise=scores_at(detector, s.model, p, noise),
            adaptive=scores_at(detector, s.model, p, adaptive.delta),
            j_adaptive=adaptive.J,
            adaptive_feasible=check_problem(p, adaptive.perturbed, s.bounds).passed,
        )
    return DetectionResult(out, attack.J, attack)


def detection_rows(result: DetectionResult, label: str, data: str) -> list[dict]:
    """One table row per score: AUCs, TPR at 1 % / 5 % FPR (test ROC and validation
    thresholds), the adaptive attack's detection rate and J-bar."""
    rows = []
    for name, r in result.scores.items():
        t5, t1 = r.detector.threshold, r.threshold_1
        j_plain, j_adaptive = float(result.j_ta4tp.mean()), float(r.j_adaptive.mean())
        rows.append({
            "model": label, "data": data, "score": name, "cases": len(r.clean),
            "AUC TA4TP": auc(r.clean, r.ta4tp), "AUC noise": auc(r.clean, r.noise),
            "TPR@1% (test ROC)": tpr_at_fpr(r.clean, r.ta4tp, 0.01),
            "TPR@5% (test ROC)": tpr_at_fpr(r.clean, r.ta4tp, 0.05),
            "TPR@1% (val thr.)": float((r.ta4tp > t1).mean()),
            "TPR@5% (val thr.)": float((r.ta4tp > t5).mean()),
            "test FPR@5% (val thr.)": float((r.clean > t5).mean()),
            "noise flagged@5%": float((r.noise > t5).mean()),
            "adaptive flagged@5%": float((r.adaptive > t5).mean()),
            "J TA4TP (m)": j_plain, "J adaptive (m)": j_adaptive,
            "J adaptive / J TA4TP": j_adaptive / j_plain,
            "adaptive feasible": float(r.adaptive_feasible.mean()),
        })
    return rows


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m attacks.detect", description=CLI_DOC,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", required=True,
                        help="grip, trajectron, cv, a registry name or a .pt path")
    parser.add_argument("--data", choices=DATASETS, required=True)
    parser.add_argument("--data-dir", type=Path, default=None,
                        help="Apolloscape-format files (its val and test splits are used)")
    parser.add_argument("--cases", type=int, default=100, help="test cases (the paper: 100)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=None,
                        help="default runs/detect/<model>-<data>/")
    parser.add_argument("--threads", type=int, default=1, help="torch threads")
    args = parser.parse_args(argv)
    if args.cases < 1 or args.seed < 0 or args.threads < 1:
        parser.error("--cases and --threads must be >= 1, --seed >= 0")
    return args


def _load(args: argparse.Namespace) -> tuple[str, str, Predictor, SceneWindows, SceneWindows]:
    """(registry name, label, model, test windows, validation windows); exits 2 on bad input."""
    name, label = resolve_model(args.model, args.data)
    try:
        model = predictors.load(name)
    except (ValueError, FileNotFoundError) as error:
        input_error(f"--model {args.model}: {error}")
    try:
        test = load_windows(args.data, "test", args.data_dir)
        validation = load_windows(args.data, "val", args.data_dir)
    except (ValueError, FileNotFoundError) as error:
        input_error(f"--data {args.data}: {error}")
    try:
        check_horizon(model, test.P, test.F, what=f"--data {args.data}", dt=test.dt)
    except ValueError as error:
        input_error(f"--model {args.model}: {error}")
    return name, label, model, test, validation


def plot_roc(score: str, curves: dict[str, tuple[np.ndarray, np.ndarray]], title: str,
             path: Path) -> None:
    """ROC curves (name -> (clean scores, attacked scores)) of one score as a PNG."""
    figure, axes = plt.subplots(figsize=(4.5, 4.5))
    for name, (clean, attacked) in curves.items():
        fpr, tpr = roc_curve(clean, attacked)
        axes.plot(fpr, tpr, label=f"{name} (AUC {auc(clean, attacked):.2f})")
    axes.plot([0, 1], [0, 1], ":", color="grey")
    axes.set(xlabel="false-positive rate (clean)", ylabel="true-positive rate",
             title=f"{title}: {score} score", xlim=(0, 1), ylim=(0, 1))
    axes.legend(loc="lower right", fontsize=8)
    figure.tight_layout()
    figure.savefig(path, dpi=120)
    plt.close(figure)


def write_table(rows: list[dict], out: Path, stem: str, heading: str = "") -> str:
    """``<stem>.csv`` and ``<stem>.md`` (``heading``, then the table) in ``out``; returns the
    Markdown."""
    columns = list(rows[0])
    with open(out / f"{stem}.csv", "w", newline="") as handle:
        writer = csv.DictWriter(handle, columns)
        writer.writeheader()
        writer.writerows(rows)

    def cell(value: object) -> str:
        return f"{value:.3f}" if isinstance(value, float) else str(value)

    lines = ["| " + " | ".join(columns) + " |", "|" + "---|" * len(columns)]
    lines += ["| " + " | ".join(cell(row[c]) for c in columns) + " |" for row in rows]
    text = heading + "\n".join(lines) + "\n"
    (out / f"{stem}.md").write_text(text)
    return text


def main(argv: list[str] | None = None) -> Path:
    """Run the detection study of one model on one dataset; returns the output folder."""
    args = parse_args(argv)
    torch.set_num_threads(args.threads)
    name, label, model, test, validation = _load(args)
    out = args.out or Path("runs") / "detect" / f"{label}-{args.data}"
    try:
        out.mkdir(parents=True, exist_ok=True)
    except OSError as error:  # a file in the way, no permission
        input_error(f"--out {out}: cannot make the folder ({error.strerror or error})")
    try:
        setup = make_setup(model, args.data, test, validation, args.cases, args.seed)
    except ValueError as error:  # no (plausible) focal case to draw in a split
        input_error(f"--data {args.data}: {error}")
    result = run_detection(setup, lambda step: print(f"attacks.detect: {step}", flush=True))
    for score, r in result.scores.items():
        curves = {"TA4TP": (r.clean, r.ta4tp), "random noise": (r.clean, r.noise),
                  "adaptive TA4TP": (r.clean, r.adaptive)}
        plot_roc(score, curves, f"{label}, {args.data}", out / f"roc_{score}.png")
    table = write_table(detection_rows(result, label, args.data), out, "detection")
    record = {
        "options": {k: portable(v) if isinstance(v, Path) else v for k, v in vars(args).items()},
        "model": name, "data": args.data,
        "data_folder": portable(args.data_dir or default_dir(args.data)),
        "cases": int(len(result.j_ta4tp)), "validation_cases": int(len(setup.validation.agent)),
        "seed": args.seed, "config": dataclasses.asdict(setup.config),
        "detectors": {k: dataclasses.asdict(r.detector) for k, r in result.scores.items()},
    }
    (out / "run.json").write_text(json.dumps(record, indent=2))
    print(table)
    print(f"attacks.detect: wrote {out}")
    return out

