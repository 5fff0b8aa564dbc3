"""Shared test material: synthetic driving histories and a linear predictor."""

from __future__ import annotations

import numpy as np
import torch
from torch import nn

from attacks.constraints import build_constraints
from attacks.objective import exponential_weights
from attacks.ta4tp import AttackProblem
from predictors.base import Predictor

BOUNDS = {
    "speed": (0.0, 30.0),
    "lon_acc": (-20.0, 20.0),
    "lat_acc": (-4.0, 4.0),
    "lon_jerk": (-67.0, 67.0),
    "lat_jerk": (-20.0, 20.0),
}


class LinearPredictor(Predictor):
    """A real torch model: prediction = last state + W (history - last state).

    With ``W`` set to ``constant_velocity_weights`` it is constant velocity.
    """

    def __init__(self, P: int, F: int, dt: float = 0.5, seed: int = 0) -> None:
        super().__init__()
        self.P, self.F, self.dt = P, F, dt
        torch.manual_seed(seed)
        self.linear = nn.Linear(2 * P, 2 * F, bias=False)

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        last = history[..., -1:, :]
        rel = (history - last).transpose(-1, -2).flatten(-2)  # (..., 2P): x then y
        out = self.linear(rel).unflatten(-1, (2, self.F)).transpose(-1, -2)
        return last + out


def curved_histories(rng: np.random.Generator, B: int, P: int, dt: float = 0.5) -> np.ndarray:
    """``(B, P, 2)`` metres: vehicles at 2-15 m/s on gentle arcs with mild noise."""
    speed = rng.uniform(2.0, 15.0, size=(B, 1))
    yaw_rate = rng.uniform(-0.15, 0.15, size=(B, 1))
    yaw0 = rng.uniform(-np.pi, np.pi, size=(B, 1))
    t = np.arange(P) * dt
    yaw = yaw0 + yaw_rate * t
    step = np.stack([np.cos(yaw), np.sin(yaw)], -1) * speed[..., None] * dt
    positions = np.cumsum(step, axis=1) + rng.uniform(-50, 50, size=(B, 1, 2))
    return positions + rng.normal(0.0, 0.05, size=positions.shape)


def scene_problem(
    rng: np.random.Generator, B: int, A: int, P: int, F: int, target: np.ndarray | None = None,
    bounds: dict | None = BOUNDS, frozen: np.ndarray | None = None,
) -> AttackProblem:
    """B scenes of A agents; agent 0 is the adversary; default target = shifted future."""
    histories = np.stack([curved_histories(rng, B, P) for _ in range(A)], 1)
    mask = np.ones((B, A, P), dtype=bool)
    nominal = torch.tensor(histories[:, 0], dtype=torch.float64)
    if target is None:
        step = histories[:, 0, -1] - histories[:, 0, -2]
        k = np.arange(1, F + 1)[None, :, None]
        target = histories[:, 0, -1][:, None] + k * step[:, None] + 0.5
    constraints = build_constraints(
        nominal, 0.5, bounds, radius=1.0,
        frozen=None if frozen is None else torch.tensor(frozen),
    )
    return AttackProblem(
        history=torch.tensor(histories, dtype=torch.float32),
        mask=torch.tensor(mask),
        agent=torch.zeros(B, dtype=torch.long),
        target=torch.tensor(target, dtype=torch.float64),
        weights=torch.tensor(exponential_weights(F)),
        constraints=constraints,
        seeds=np.arange(B) + 100,
    )
