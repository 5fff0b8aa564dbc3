"""The attack objective J and its weights (TA4TP eq. 1).

J = sum_m w_m ||P~_m - Y_m||_2 over the F predicted states, weights in [0, 1]
summing to 1. Distances are metres.
"""

from __future__ import annotations

import numpy as np
import torch

_SMOOTH = 1e-12  # m^2, keeps the gradient of ||.|| finite at zero distance


def exponential_weights(F: int, decay: float = 0.7) -> np.ndarray:
    """Exponential-moving-average weights, increasing toward the last state.

    ``w_m`` is proportional to ``decay ** (F - m)`` for m = 1..F, so
    ``0 < w_m < w_{m+1}`` (the paper's choice) for ``decay`` in (0, 1);
    ``decay = 1`` gives uniform weights.

    Returns:
        ``(F,)`` float64 summing to 1.
    """
    if F < 1:
        raise ValueError(f"F must be >= 1, got {F}")
    if not 0.0 < decay <= 1.0:
        raise ValueError(f"decay must be in (0, 1], got {decay}")
    raw = decay ** np.arange(F - 1, -1, -1, dtype=np.float64)
    return raw / raw.sum()


def check_weights(weights: np.ndarray, F: int) -> np.ndarray:
    """Validate explicit weights: shape ``(F,)``, each in [0, 1], sum 1."""
    weights = np.asarray(weights, dtype=np.float64)
    if weights.shape != (F,):
        raise ValueError(f"weights must have shape ({F},), got {weights.shape}")
    if not np.all(np.isfinite(weights)) or weights.min() < 0 or weights.max() > 1:
        raise ValueError(f"weights must be finite and in [0, 1], got {weights}")
    if abs(weights.sum() - 1.0) > 1e-6:
        raise ValueError(f"weights must sum to 1, got sum {weights.sum()}")
    return weights


def weighted_distance(
    predicted: torch.Tensor, target: torch.Tensor, weights: torch.Tensor
) -> torch.Tensor:
    """J per case: ``(B, F, 2)`` m, ``(B, F, 2)`` m, ``(F,)`` -> ``(B,)`` m."""
    distance = torch.sqrt(((predicted - target) ** 2).sum(-1) + _SMOOTH)
    return (distance * weights).sum(-1)


def average_displacement(predicted: np.ndarray, reference: np.ndarray) -> np.ndarray:
    """Mean Euclidean distance over states: ``(..., F, 2)`` m twice -> ``(...)`` m.

    The paper's J_acc^nom (prediction vs ground truth) and J_{G-Y} (ground truth
    vs target).
    """
    return np.linalg.norm(np.asarray(predicted) - np.asarray(reference), axis=-1).mean(-1)


def weighted_gap(a: np.ndarray, b: np.ndarray, weights: np.ndarray) -> np.ndarray:
    """J's weighted distance between ``a`` and ``b`` ``(N, F, 2)`` m, weights ``(F,)`` -> ``(N,)`` m
    (numpy, unsmoothed)."""
    return (np.linalg.norm(np.asarray(a) - np.asarray(b), axis=-1) * weights).sum(-1)
