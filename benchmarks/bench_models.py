"""Forward+backward time of the learned predictors: full ``predict`` vs ``predict_agent``.

The attack's hot path is ``predict_agent`` with gradients w.r.t. the input
positions for a batch of cases. This script times one forward+backward pass
for B scenes of A agents (synthetic seeded traffic in a 60 m square, untrained
weights: the time does not depend on the weights), prints a Markdown table
and writes it to ``benchmarks/results/model_speed.md``.

Usage: ``python benchmarks/bench_models.py [--batch 100] [--agents 17] [--threads 1]``
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:  # torch and the predictors are imported late: --help stays fast
    import torch

    from predictors.base import Predictor

RESULTS = Path(__file__).parent / "results" / "model_speed.md"


def scenes(batch: int, agents: int, P: int, dt: float, seed: int) -> tuple[torch.Tensor, ...]:
    """Seeded straight-line traffic: history ``(B, A, P, 2)`` m, mask ``(B, A, P)`` bool."""
    import numpy as np
    import torch

    rng = np.random.default_rng(seed)
    start = rng.uniform(-30.0, 30.0, size=(batch, agents, 1, 2))
    velocity = rng.uniform(-10.0, 10.0, size=(batch, agents, 1, 2))
    history = start + velocity * dt * np.arange(P)[None, None, :, None]
    return torch.tensor(history, dtype=torch.float32), torch.ones(batch, agents, P, dtype=bool)


def time_call(
    run: Callable[[torch.Tensor], torch.Tensor], history: torch.Tensor, repeats: int
) -> float:
    """Median milliseconds of ``run(history)`` forward + backward (sum of the output)."""
    times = []
    for i in range(repeats + 2):
        history.grad = None
        start = time.perf_counter()
        run(history).sum().backward()
        if i >= 2:  # two warm-up calls
            times.append(1e3 * (time.perf_counter() - start))
    return statistics.median(times)


def main() -> None:
    """Time the predictors and write the table (arguments: see ``--help``)."""
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--batch", type=int, default=100)
    parser.add_argument("--agents", type=int, default=17)
    parser.add_argument("--threads", type=int, default=1)
    parser.add_argument("--repeats", type=int, default=10)
    parser.add_argument("--out", type=Path, default=RESULTS,
                        help="the Markdown file written (default: the stored table)")
    args = parser.parse_args()
    for name in ("batch", "agents", "threads", "repeats"):
        if getattr(args, name) < 1:
            parser.error(f"--{name} must be >= 1, got {getattr(args, name)}")
    import torch

    from predictors.grip import GripPredictor
    from predictors.trajectron import TrajectronPredictor

    torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    rows = []
    for P, F in ((6, 6), (4, 12)):
        models: dict[str, Predictor] = {
            "grip": GripPredictor(P=P, F=F).eval(),
            "trajectron": TrajectronPredictor(P=P, F=F).eval(),
        }
        history, mask = scenes(args.batch, args.agents, P, 0.5, seed=0)
        history.requires_grad_(True)
        agent = torch.zeros(args.batch, dtype=torch.long)
        for name, model in models.items():
            full = time_call(lambda h, m=model, k=mask: m.predict(h, k), history, args.repeats)
            one = time_call(lambda h, m=model, k=mask, a=agent: m.predict_agent(h, k, a),
                            history, args.repeats)
            rows.append(f"| {name} | {P} | {F} | {full:.1f} | {one:.1f} |")
    table = "\n".join([
        f"Forward+backward, B={args.batch} scenes of {args.agents} agents, "
        f"{args.threads} thread(s), torch {torch.__version__}, {platform.processor() or 'cpu'}, "
        f"median of {args.repeats} (ms)",
        "",
        "| model | P | F | predict (all agents) | predict_agent (one per scene) |",
        "|---|---|---|---|---|",
        *rows,
    ])
    print(table)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(table + "\n")


if __name__ == "__main__":
    main()
