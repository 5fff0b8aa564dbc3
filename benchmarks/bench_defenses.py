"""Offline defences against TA4TP: nominal ADE cost, J-bar under attack, milliseconds.

``python benchmarks/bench_defenses.py [--models grip trajectron] [--data apolloscape
sumo-6-6] [--cases 100] [--seed 0] [--threads 1]``

On Table 1's test cases and targets (``attacks.detection_study.make_setup``), for each
defence of ``predictors.defended`` and ``attacks.detect.FallbackOnDetection`` (constant
velocity for agents flagged at 5 % false-positive rate on clean validation cases):

- ADE: the defended model's unattacked ADE from the ground truth (m), and its change over
  the bare model's (%);
- J non-adaptive: TA4TP planned against the bare model, J (m) of the defended model's
  prediction at that input;
- J adaptive: TA4TP planned against the defended model itself (the fallback: the adaptive
  attack of ``attacks.adaptive`` that knows the detector), J of the defended prediction;
- feasible: share of the adaptive attack's inputs passing the independent check;
- ms: wall milliseconds per predicted agent, one no-grad batch of every case (best of 3).

Prints a Markdown table and writes ``benchmarks/results/defenses.{md,csv}``.
"""

from __future__ import annotations

import argparse
import time

from cli_options import RESULTS, model_data_args


def parse_args(argv: list[str] | None = None) -> argparse.Namespace:
    return model_data_args(__doc__, argv)


def milliseconds(model, problem, repeats: int = 3) -> float:
    """Wall ms per case of one no-grad ``predict_agent`` of the whole batch, best of
    ``repeats``."""
    import torch

    best = float("inf")
    with torch.no_grad():
        for _ in range(repeats):
            start = time.perf_counter()
            model.predict_agent(problem.history, problem.mask, problem.agent)
            best = min(best, time.perf_counter() - start)
    return 1000 * best / problem.agent.numel()


def defences(setup, plain) -> dict:
    """name -> (defended predictor, adaptive attack ``(problem, config) -> AttackResult``);
    the fallback's adaptive attack starts from ``plain``, the non-adaptive result."""
    from attacks.adaptive import adaptive_ta4tp
    from attacks.detect import Detector, FallbackOnDetection, calibrate
    from attacks.detection_study import OPERATING_FPR
    from attacks.ta4tp import ta4tp
    from predictors.baselines import ConstantVelocity
    from predictors.defended import RandomizedSmoothing, SmoothedInput

    model = setup.model
    cv = ConstantVelocity(model.P, model.F, model.dt)
    out = {}
    for name, defended in (("none", model), ("smoothed input, degree 2", SmoothedInput(model)),
                           ("smoothed input, degree 3", SmoothedInput(model, degree=3)),
                           ("randomized smoothing, 16 x 0.1, median", RandomizedSmoothing(model)),
                           ("randomized smoothing, 16 x 0.02, median",
                            RandomizedSmoothing(model, radius=0.02))):
        out[name] = (defended, lambda p, c, d=defended: ta4tp(d, p, c))
    for score in ("kinematic", "spread"):
        detector = calibrate(Detector(score, fpr=OPERATING_FPR), model, setup.validation)
        out[f"fallback to cv, {score} @ 5 % FPR"] = (
            FallbackOnDetection(model, cv, detector),
            lambda p, c, det=detector: adaptive_ta4tp(model, p, c, det, start=plain.delta))
    return out


def measure(label: str, data: str, cases: int, seed: int) -> list[dict]:
    """Every defence's row for one model on one dataset."""
    import numpy as np

    import predictors
    from attacks.detection_study import make_setup
    from attacks.experiments import check_problem, objective, predict_at
    from attacks.objective import average_displacement
    from attacks.ta4tp import ta4tp
    from predictors.data import load_windows

    model = predictors.load(f"{label}-{data}")
    setup = make_setup(model, data, load_windows(data, "test"), load_windows(data, "val"),
                       cases, seed)
    p = setup.problem
    zero = np.zeros(tuple(p.constraints.nominal.shape))
    plain = ta4tp(model, p, setup.config)
    bare_ade = float(average_displacement(predict_at(model, p, zero), setup.ground_truth).mean())
    rows = []
    for name, (defended, attack) in defences(setup, plain).items():
        print(f"bench_defenses: {label} {data} {name}", flush=True)
        ade = float(average_displacement(predict_at(defended, p, zero),
                                         setup.ground_truth).mean())
        adaptive = plain if name == "none" else attack(p, setup.config)
        rows.append({
            "model": label, "data": data, "defence": name, "cases": int(len(plain.J)),
            "ADE (m)": ade, "ADE cost (%)": 100 * (ade / bare_ade - 1),
            "J non-adaptive (m)": float(objective(p, predict_at(defended, p, plain.delta)).mean()),
            "J adaptive (m)": float(objective(p, predict_at(defended, p, adaptive.delta)).mean()),
            "adaptive feasible": float(check_problem(p, adaptive.perturbed, setup.bounds)
                                       .passed.mean()),
            "ms / prediction": milliseconds(defended, p),
        })
    return rows


def main(argv: list[str] | None = None) -> None:
    args = parse_args(argv)
    import torch

    from attacks.detection_study import write_table

    torch.set_num_threads(args.threads)
    rows = [row for data in args.data for label in args.models
            for row in measure(label, data, args.cases, args.seed)]
    RESULTS.mkdir(exist_ok=True)
    heading = (f"# Offline defences against TA4TP ({args.cases} cases per model and dataset, "
               f"seed {args.seed}, CPU, {args.threads} torch thread(s))\n\n")
    print(write_table(rows, RESULTS, "defenses", heading))


if __name__ == "__main__":
    main()
