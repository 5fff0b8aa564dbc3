"""What the benchmarks' command lines share, importable without torch (``--help`` stays fast)."""

from __future__ import annotations

import argparse
from pathlib import Path

RESULTS = Path(__file__).resolve().parent / "results"
"""``benchmarks/results/``: where the stored tables go."""
DATASETS: tuple[str, ...] = ("apolloscape", "sumo-6-6", "sumo-4-12")
"""``predictors.data.DATASETS``, spelt out so that ``--help`` needs no torch (a test pins the
two)."""


def model_data_args(doc: str, argv: list[str] | None = None) -> argparse.Namespace:
    """``--models``, ``--data``, ``--cases``, ``--seed``, ``--threads`` of a benchmark over
    models x data sets, with ``doc`` as its description."""
    parser = argparse.ArgumentParser(description=doc,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--models", nargs="+", default=["grip", "trajectron"])
    parser.add_argument("--data", nargs="+", choices=DATASETS, default=["apolloscape", "sumo-6-6"])
    parser.add_argument("--cases", type=int, default=100)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--threads", type=int, default=1)
    return parser.parse_args(argv)
