"""One attack over several prediction ticks: a predictor applied to sliding windows.

The closed-loop attack perturbs states the adversary has not driven yet; each of them
enters the victim's input at several coming ticks. :class:`SlidingWindows` turns a
model observing ``P`` states into one observing ``L = P - 1 + H`` states whose output
is the base model's prediction at each of the ``H`` windows ending at states
``P - 1, ..., L - 1``, concatenated: ``(B, H * F, 2)``. With the target of every tick
concatenated the same way and the weights tiled (:func:`tiled_weights`: ``w / H`` for
equal ticks), TA4TP's J of the wrapped model is the (weighted) mean over the ticks of each
tick's J, and :func:`attacks.ta4tp.ta4tp` optimises all ticks at once.
:func:`ticks_objective` also gives the soft minimum over the ticks: a target the victim
reacts to at the first tick that shows it is reached by one tick.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np
import torch

from attacks.objective import weighted_distance
from predictors.base import Predictor


class SlidingWindows(Predictor):
    """The base predictor at ``ticks`` consecutive windows of its input.

    Attributes:
        base: the predictor of ``P`` observed and ``F`` predicted states.
        ticks: H, the number of windows.
    """

    def __init__(self, base: Predictor, ticks: int) -> None:
        super().__init__()
        if ticks < 1:
            raise ValueError(f"ticks must be >= 1, got {ticks}")
        self.base, self.ticks = base, ticks
        self.P, self.F, self.dt = base.P + ticks - 1, base.F * ticks, base.dt
        self.name = f"{base.name}-windows{ticks}"

    def _windows(self, history: torch.Tensor, mask: torch.Tensor
                 ) -> tuple[torch.Tensor, torch.Tensor]:
        """``(B, A, L, 2)``, ``(B, A, L)`` -> ``(B H, A, P, 2)``, ``(B H, A, P)``."""
        B, A, L, _ = history.shape
        if L != self.P:
            raise ValueError(f"expected {self.P} observed states (P - 1 + ticks), got {L}")
        P, H = self.base.P, self.ticks
        windows = history.unfold(2, P, 1)  # (B, A, H, 2, P)
        windows = windows.permute(0, 2, 1, 4, 3).reshape(B * H, A, P, 2)
        masks = mask.unfold(2, P, 1).permute(0, 2, 1, 3).reshape(B * H, A, P)
        return windows, masks

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, L, 2)`` m -> ``(B, A, H F, 2)`` m: window h's prediction at ``h F ...``."""
        B, A = history.shape[:2]
        windows, masks = self._windows(history, mask)
        future = self.base.predict(windows, masks)  # (B H, A, F, 2)
        future = future.reshape(B, self.ticks, A, self.base.F, 2).permute(0, 2, 1, 3, 4)
        return future.reshape(B, A, self.F, 2)

    def predict_agent(self, history: torch.Tensor, mask: torch.Tensor,
                      agent: torch.Tensor) -> torch.Tensor:
        """``(B, A, L, 2)`` m, ``(B, A, L)``, ``(B,)`` -> ``(B, H F, 2)`` m."""
        B = history.shape[0]
        windows, masks = self._windows(history, mask)
        future = self.base.predict_agent(windows, masks, agent.repeat_interleave(self.ticks))
        return future.reshape(B, self.F, 2)


def tiled_weights(weights: np.ndarray, ticks: int, decay: float = 1.0) -> np.ndarray:
    """``(F,)`` weights summing to 1 -> ``(ticks F,)`` summing to 1: tick h's copy of the
    weights scaled by ``decay ** h`` (1: every tick alike; below 1 the nearer ticks, whose
    states are certain to be driven, count more), normalised."""
    scale = float(decay) ** np.arange(ticks)
    tiled = np.asarray(weights, dtype=np.float64)[None] * (scale / scale.sum())[:, None]
    return tiled.reshape(-1)


def ticks_objective(kind: str, weights: torch.Tensor, ticks: int, temperature: float
                    ) -> Callable[[torch.Tensor, torch.Tensor], torch.Tensor]:
    """The objective over ``ticks`` windows: ``(B, H F, 2)`` m prediction and target ->
    ``(B,)`` m.

    Args:
        kind: ``mean``, J with the tiled ``weights`` (the weighted mean of the ticks' J);
            ``soft_min``, ``-T log sum_h pi_h exp(-J_h / T)``, J_h each tick's J with the
            base weights and pi_h each tick's share of ``weights`` (from above by the
            smallest J_h plus ``T log(1 / pi_h)``, toward the mean as T grows).
        weights: ``(H F,)`` tiled weights (:func:`tiled_weights`), summing to 1.
        ticks: H.
        temperature: T, m (``soft_min`` only).
    """
    weights = torch.as_tensor(weights, dtype=torch.float64)
    if kind == "mean":
        return lambda predicted, target: weighted_distance(predicted, target, weights)
    if kind != "soft_min":
        raise ValueError(f"kind must be mean or soft_min, got {kind!r}")
    if not math.isfinite(temperature) or temperature <= 0:
        raise ValueError(f"temperature must be > 0, got {temperature}")
    per_tick = weights.reshape(ticks, -1)
    prior = per_tick.sum(-1)  # (H,)
    base = per_tick[0] / prior[0]  # (F,): every tick's weights, summing to 1
    log_prior = torch.log(prior)

    def soft_min(predicted: torch.Tensor, target: torch.Tensor) -> torch.Tensor:
        B, F = predicted.shape[0], base.shape[0]
        J = weighted_distance(predicted.reshape(B * ticks, F, 2),
                              target.reshape(B * ticks, F, 2), base).reshape(B, ticks)
        return -temperature * torch.logsumexp(log_prior - J / temperature, dim=-1)

    return soft_min
