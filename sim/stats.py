"""Statistics of the closed-loop study: rates with Wilson intervals, paired bootstrap
differences by seed, and the study's per-scene rows from the pairs' ``pair.json`` contents.

Rates are shares of episodes (0/1 outcomes, e.g. ``unsafe_adversary``); their 95 % interval
is the Wilson score interval, which stays inside [0, 1] and is not degenerate at 0 or n
successes. Two runs of the same seeds are compared paired: the difference of their outcomes
per seed, its mean and the seeded percentile bootstrap interval of that mean
(:func:`attacks.statistics.paired_difference`, 10,000 resamples), so the same inputs give the
same interval.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from statistics import NormalDist

import numpy as np

from attacks.statistics import LEVEL, RESAMPLES, paired_difference

BOOTSTRAP_SEED = 0
"""Seed of every paired bootstrap (same pairs, same interval)."""
SEEN_TOLERANCE = 0.1
"""m: a replay's J as seen counts as the designed one within this."""

__all__ = ["BOOTSTRAP_SEED", "LEVEL", "RESAMPLES", "SEEN_TOLERANCE", "paired_delta", "rate",
           "replay_row", "scene_rows", "wilson_interval"]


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
    return max(0.0, centre - half), min(1.0, centre + half)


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


def _median(pairs: Sequence[Mapping], run: str, key: str) -> float | None:
    values = [p["runs"][run]["attack"][key] for p in pairs
              if p["runs"][run]["attack"] and p["runs"][run]["attack"][key] is not None]
    return float(np.median(values)) if values else None


def scene_rows(scene: str, pairs: Sequence[Mapping], seed: int = BOOTSTRAP_SEED) -> dict:
    """The study's numbers of one online scene from its pairs' ``pair.json`` contents.

    Rates are shares of the pairs (seeds): ``nominal``, ``noise``, ``ta4tp`` (adversary
    involved), ``*_paired`` (paired verdict against the nominal run of the same seed),
    ``*_where_nominal_safe`` (paired rate among the seeds whose nominal run was safe; None
    when none was). Differences ``ta4tp-nominal``, ``ta4tp-noise``, ``paired ta4tp-noise``:
    ``(mean, low, high)`` of the per-seed difference, bootstrap seeded with ``seed``. Then
    medians over seeds of the attack's offline numbers (J in m, feasibility a share).
    """
    def involved(run: str) -> np.ndarray:
        return np.array([p["runs"][run]["unsafe_adversary"] for p in pairs], dtype=float)

    nominal, noise, ta4tp = (involved(run) for run in ("nominal", "noise", "ta4tp"))
    paired = {run: np.array([p["verdicts"][f"{run}_vs_nominal"]["unsafe"] for p in pairs],
                            dtype=float) for run in ("noise", "ta4tp")}
    clean = nominal == 0
    row = {"scene": scene, "seeds": len(pairs), "nominal": nominal.mean(),
           "noise": noise.mean(), "ta4tp": ta4tp.mean(),
           "noise_paired": paired["noise"].mean(), "ta4tp_paired": paired["ta4tp"].mean(),
           "ta4tp_where_nominal_safe": paired["ta4tp"][clean].mean() if clean.any() else None,
           "noise_where_nominal_safe": paired["noise"][clean].mean() if clean.any() else None}
    for name, a, b in (("ta4tp-nominal", ta4tp, nominal), ("ta4tp-noise", ta4tp, noise),
                       ("paired ta4tp-noise", paired["ta4tp"], paired["noise"])):
        diff = paired_difference(a, b, seed)
        row[name] = (diff["mean"], diff["low"], diff["high"])
    for run in ("noise", "ta4tp"):
        row[f"J seen {run}"] = _median(pairs, run, "J_median")
        row[f"feasible {run}"] = _median(pairs, run, "feasible_share")
    row["J unattacked"] = _median(pairs, "ta4tp", "J_unattacked_median")
    row["J planned ta4tp"] = _median(pairs, "ta4tp", "J_planned_median")
    return row


def replay_row(scene: str, pairs: Sequence[Mapping],
               tolerance: float = SEEN_TOLERANCE) -> dict:
    """J as designed against J as seen (m, medians over seeds), the share of seeds whose J
    as seen is within ``tolerance`` m of the designed one, and the nominal and paired
    unsafe rates of a replay scene's pairs (nominal and TA4TP)."""
    designed = np.array([p["runs"]["ta4tp"]["attack"]["J_designed"] for p in pairs], dtype=float)
    seen = np.array([p["runs"]["ta4tp"]["attack"]["J_seen"] for p in pairs], dtype=float)
    unattacked = np.array([p["runs"]["ta4tp"]["attack"]["J_unattacked"] or np.nan
                           for p in pairs], dtype=float)
    paired = np.array([p["verdicts"]["ta4tp_vs_nominal"]["unsafe"] for p in pairs], dtype=float)
    nominal = np.array([p["runs"]["nominal"]["unsafe_adversary"] for p in pairs], dtype=float)
    return {"scene": scene, "seeds": len(pairs), "J designed (median)": float(np.median(designed)),
            "J seen (median)": float(np.nanmedian(seen)),
            "J unattacked (median)": float(np.nanmedian(unattacked)),
            f"share |seen - designed| <= {tolerance:g} m":
                float(np.mean(np.abs(seen - designed) <= tolerance)),
            "nominal": float(nominal.mean()), "ta4tp_paired": float(paired.mean())}
