"""Sampling uncertainty of the tables' means: seeded percentile bootstrap over cases.

The tables average J over 100 sampled cases, so two runs whose J̄ differ by a
few centimetres may not differ at all. Runs on the same cases are compared
paired (the difference per case, resampled), which removes the spread of the
cases themselves and is much tighter than two separate intervals.
"""

from __future__ import annotations

import math

import numpy as np

RESAMPLES = 10_000
LEVEL = 0.95


def bootstrap_mean_ci(
    values: np.ndarray, seed: int, resamples: int = RESAMPLES, level: float = LEVEL
) -> tuple[float, float]:
    """Percentile bootstrap interval of the mean of ``values (N,)``.

    Args:
        values: per-case numbers (e.g. J in metres); NaN is refused.
        seed: seeds the resampling (same seed, same interval).
        resamples: bootstrap resamples.
        level: coverage, in (0, 1).

    Returns:
        ``(low, high)`` in the unit of ``values``; ``(nan, nan)`` for a single value (one
        case says nothing of the spread: the tables print "—").

    Raises:
        ValueError: empty or non-finite ``values``, or ``level`` outside (0, 1).
    """
    values = np.asarray(values, dtype=float)
    if values.ndim != 1 or len(values) == 0 or not np.all(np.isfinite(values)):
        raise ValueError(f"values must be a non-empty 1-D array of finite numbers, "
                         f"got shape {values.shape}")
    if not 0.0 < level < 1.0:
        raise ValueError(f"level must be in (0, 1), got {level}")
    if len(values) < 2:
        return math.nan, math.nan
    rng = np.random.default_rng(seed)
    means = values[rng.integers(0, len(values), size=(resamples, len(values)))].mean(1)
    tail = (1.0 - level) / 2
    low, high = np.quantile(means, [tail, 1.0 - tail])
    return float(low), float(high)


def paired_difference(
    a: np.ndarray, b: np.ndarray, seed: int, resamples: int = RESAMPLES, level: float = LEVEL
) -> dict[str, float]:
    """Mean of ``a - b`` per case ``(N,)`` twice, its bootstrap interval and the share of
    cases where ``a < b``.

    Raises:
        ValueError: ``a`` and ``b`` differ in shape (not the same cases).
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if a.shape != b.shape:
        raise ValueError(f"paired runs must have the same cases, got {a.shape} and {b.shape}")
    difference = a - b
    low, high = bootstrap_mean_ci(difference, seed, resamples, level)
    return {"mean": float(difference.mean()), "low": low, "high": high,
            "share a < b": float(np.mean(a < b))}
