"""Statistics of closed-loop studies: rates with Wilson intervals and paired bootstrap
differences by seed.

Rates are shares of episodes (0/1 outcomes, e.g. ``unsafe_adversary``); their 95 % interval
is the Wilson score interval, which stays inside [0, 1] and is not degenerate at 0 or n
successes. Two runs of the same seeds are compared paired: the difference of their outcomes
per seed, its mean and the seeded percentile bootstrap interval of that mean
(:func:`attacks.statistics.paired_difference`, 10,000 resamples), so the same inputs give the
same interval.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from statistics import NormalDist

import numpy as np

from attacks.statistics import LEVEL, RESAMPLES, paired_difference

BOOTSTRAP_SEED = 0
"""Seed of every paired bootstrap (same pairs, same interval)."""
SEEN_TOLERANCE = 0.1
"""m: a replay's J as seen counts as the designed one within this."""

__all__ = ["BOOTSTRAP_SEED", "LEVEL", "RESAMPLES", "SEEN_TOLERANCE", "paired_delta", "rate",
           "wilson_interval"]


def wilson_interval(successes: int, n: int, level: float = LEVEL) -> tuple[float, float]:
    """Wilson score interval of a proportion ``successes / n``.

    Args:
        successes: number of positive outcomes, ``0 <= successes <= n``.
        n: number of outcomes.
        level: coverage, in (0, 1).

    Returns:
        ``(low, high)`` as shares in [0, 1]; ``(nan, nan)`` for ``n == 0``.

    Raises:
        ValueError: counts out of range or ``level`` outside (0, 1).
    """
    if not 0 <= successes <= n:
        raise ValueError(f"expected 0 <= successes <= n, got {successes} of {n}")
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must be in (0, 1), got {level}")
    if n == 0:
        return math.nan, math.nan
    z = NormalDist().inv_cdf(1.0 - (1.0 - level) / 2)
    share = successes / n
    scale = 1.0 + z * z / n
    centre = (share + z * z / (2 * n)) / scale
    half = z / scale * math.sqrt(share * (1.0 - share) / n + z * z / (4 * n * n))
    # at none and at all the bound is exactly 0 and 1 (computed, it is off by rounding:
    # 2.8e-17 for 0 of 10, above the rate itself)
    low = 0.0 if successes == 0 else max(0.0, centre - half)
    high = 1.0 if successes == n else min(1.0, centre + half)
    return low, high


def rate(outcomes: Sequence[bool] | np.ndarray, level: float = LEVEL) -> dict[str, float]:
    """Share of positive outcomes ``(N,)`` (bool or 0/1) with its Wilson interval.

    Returns:
        ``{"n", "k", "rate", "low", "high"}``: counts, then shares in [0, 1] (NaN for N = 0).
    """
    values = np.asarray(outcomes, dtype=bool).reshape(-1)
    n, k = int(values.size), int(values.sum())
    low, high = wilson_interval(k, n, level)
    return {"n": n, "k": k, "rate": k / n if n else math.nan, "low": low, "high": high}


def paired_delta(a: Sequence[float] | np.ndarray, b: Sequence[float] | np.ndarray,
                 seed: int = BOOTSTRAP_SEED, resamples: int = RESAMPLES,
                 level: float = LEVEL) -> dict[str, float]:
    """Mean of ``a - b`` over paired cases ``(N,)`` (e.g. 0/1 outcomes of two runs per seed)
    with its seeded percentile bootstrap interval.

    Returns:
        ``{"n", "mean", "low", "high"}`` in the unit of ``a`` (a share for 0/1 outcomes);
        NaN mean and bounds for N = 0, NaN bounds for N = 1.

    Raises:
        ValueError: ``a`` and ``b`` differ in shape.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"paired runs must have the same cases, got {a.shape} and {b.shape}")
    if a.size == 0:
        return {"n": 0, "mean": math.nan, "low": math.nan, "high": math.nan}
    diff = paired_difference(a, b, seed, resamples, level)
    return {"n": int(a.size), "mean": diff["mean"], "low": diff["low"], "high": diff["high"]}
