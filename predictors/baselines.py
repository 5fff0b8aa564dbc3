"""Simple baseline predictors."""

from __future__ import annotations

import torch

from predictors.base import Predictor


class ConstantVelocity(Predictor):
    """Extrapolates each agent's last observed velocity.

    The velocity is the displacement between the last two observed frames
    divided by ``dt``; an agent seen in only one frame stands still.
    """

    name = "cv"

    def __init__(self, P: int = 6, F: int = 6, dt: float = 0.5) -> None:
        super().__init__()
        self.P, self.F, self.dt = P, F, dt

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` metres, ``(B, A, P)`` bool -> ``(B, A, F, 2)`` metres."""
        last = history[..., -1, :]
        both_seen = (mask[..., -1] & mask[..., -2]).unsqueeze(-1).to(history.dtype)
        step = (history[..., -1, :] - history[..., -2, :]) * both_seen
        k = torch.arange(1, self.F + 1, dtype=history.dtype, device=history.device)
        return last.unsqueeze(-2) + k.view(1, 1, -1, 1) * step.unsqueeze(-2)
