"""Speed of TA4TP: batched vs one case at a time vs the model's own floor.

``python benchmarks/bench_attack.py [--models grip-apolloscape trajectron-apolloscape]
[--data apolloscape] [--cases 100] [--k 100] [--single 10] [--threads 1]``

For each model, on the same sampled test cases (plausible tracks) and targets as
the evaluation:

- floor: K x (forward + backward of ``predict_agent`` on the whole batch, the
  backward pass from the attack's own loss J), the time no attack on this
  model can beat; per case = / cases;
- batched: one TA4TP run of all cases (Adam, K steps, no early stop: tau = 0),
  and the same with the evaluation's tau = 0.02 (best of 3 runs each, after a
  warm-up; the floor is best of 3 as well: the CPU is shared);
- single: the first ``--single`` cases attacked one at a time (tau = 0).

Prints a Markdown table and writes ``benchmarks/results/attack_speed.{md,csv}``.
Wall seconds on this machine's CPU with ``--threads`` torch threads.
"""

from __future__ import annotations

import argparse
import dataclasses
import time
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # torch, pandas and the packages are imported late: --help stays fast
    import pandas as pd

    from attacks.ta4tp import AttackConfig

from cli_options import DATASETS, RESULTS


def floor_seconds(model, problem, k: int, repeats: int = 20) -> float:
    """Seconds of ``k`` forward+backward passes of the batch (best of 3 x ``repeats``)."""
    import torch

    from attacks.objective import weighted_distance
    from attacks.ta4tp import perturbed_scene

    x = torch.zeros_like(problem.constraints.nominal, requires_grad=True)
    target, weights = problem.target.double(), problem.weights.double()
    best = float("inf")
    for _ in range(3):
        start = time.perf_counter()
        for _ in range(repeats):
            pred = model.predict_agent(perturbed_scene(problem, x), problem.mask, problem.agent)
            torch.autograd.grad(weighted_distance(pred.double(), target, weights).sum(), x)
        best = min(best, (time.perf_counter() - start) / repeats * k)
    return best


def attack_seconds(model, problem, config: AttackConfig, repeats: int = 3) -> float:
    """Wall seconds of one TA4TP run of the batch, best of ``repeats``."""
    from attacks.ta4tp import ta4tp

    return min(ta4tp(model, problem, config).wall_seconds for _ in range(repeats))


def bench_model(name: str, data: str, cases: int, k: int, single: int, seed: int) -> dict:
    """One row of the table: model ``name`` on ``cases`` test cases of ``data``."""
    import numpy as np
    import torch

    import predictors
    from attacks.cases import default_targets, make_problem, plausible_cases, sample_cases
    from attacks.experiments import PAPER_TARGET_OFFSET
    from attacks.objective import exponential_weights
    from attacks.ta4tp import AttackConfig, ta4tp
    from predictors.data import load_windows

    model = predictors.load(name)
    windows = load_windows(data, "test")
    rng = np.random.default_rng(seed)
    bounds = windows.stats.bounds(3.0)
    sampled = sample_cases(windows, cases, rng, plausible_cases(windows, bounds))
    target = default_targets(sampled, PAPER_TARGET_OFFSET[data], rng)
    problem = make_problem(sampled, target, exponential_weights(windows.F), bounds, windows.dt,
                           seed)
    n = len(sampled.agent)
    config = AttackConfig(k_max=k, tau=0.0)
    ta4tp(model, problem, dataclasses.replace(config, k_max=2))  # warm-up
    floor = floor_seconds(model, problem, k)
    batched = attack_seconds(model, problem, config)
    early = attack_seconds(model, problem, dataclasses.replace(config, tau=0.02))
    m = min(single, n)
    start = time.perf_counter()
    for b in range(m):
        ta4tp(model, problem.select(torch.tensor([b])), config)
    single_s = (time.perf_counter() - start) / m
    return {
        "model": name, "data": data, "cases": n, "K": k,
        "floor (ms/case)": 1e3 * floor / n,
        "batched (ms/case)": 1e3 * batched / n,
        "batched / floor": batched / floor,
        "batched, tau=0.02 (ms/case)": 1e3 * early / n,
        f"one at a time (ms/case, {m} cases)": 1e3 * single_s,
        "one at a time / batched": single_s / (batched / n),
    }


def main(argv: list[str] | None = None) -> pd.DataFrame:
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--models", nargs="+",
                        default=["grip-apolloscape", "trajectron-apolloscape"])
    parser.add_argument("--data", default="apolloscape", choices=DATASETS)
    parser.add_argument("--cases", type=int, default=100)
    parser.add_argument("--k", type=int, default=100)
    parser.add_argument("--single", type=int, default=10)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--out", type=Path, default=RESULTS)
    args = parser.parse_args(argv)
    for name in ("cases", "k", "single", "threads"):
        if getattr(args, name) < 1:
            parser.error(f"--{name} must be >= 1, got {getattr(args, name)}")
    import pandas as pd
    import torch

    import predictors
    from attacks.tables import to_markdown
    from predictors.base import check_horizon
    from predictors.data import horizon

    P, F = horizon(args.data)
    for name in args.models:  # every model before any timing
        try:
            check_horizon(predictors.load(name), P, F, what=f"--data {args.data}", dt=0.5)
        except (ValueError, FileNotFoundError) as error:
            parser.error(f"--models {name}: {error}")
    torch.set_num_threads(args.threads)
    rows = [bench_model(m, args.data, args.cases, args.k, args.single, args.seed)
            for m in args.models]
    table = pd.DataFrame(rows)
    args.out.mkdir(parents=True, exist_ok=True)
    table.to_csv(args.out / "attack_speed.csv", index=False)
    text = (f"# TA4TP speed ({args.threads} torch thread(s), CPU, wall time)\n\n"
            + to_markdown(table))
    (args.out / "attack_speed.md").write_text(text)
    print(text)
    return table


if __name__ == "__main__":
    main()
