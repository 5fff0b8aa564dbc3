"""Baselines beside TA4TP: random noise and an untargeted attack.

- :func:`ball_noise`: the paper's Table 3 noise, each waypoint resampled
  uniformly in a disk of radius ``fraction`` x the trajectory's mean step.
- :func:`budget_noise`: random perturbation of the attack's own size budget
  (uniform in the radius disk per state), projected onto the same sets C_n.
- :func:`untargeted`: maximise the ADE of the prediction from the ground truth
  under the same constraints (the untargeted attack of Zhang et al., CVPR 2022).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import torch

from attacks.constraints import Constraints
from attacks.projection import project
from attacks.ta4tp import AttackConfig, AttackProblem, AttackResult, minimise
from predictors.base import Predictor


def _uniform_disk(
    rng: np.random.Generator, shape: tuple[int, ...], radius: np.ndarray
) -> np.ndarray:
    """Uniform samples in disks: ``shape + (2,)``, radius broadcast to ``shape``."""
    r = np.asarray(radius)[..., None] * np.sqrt(rng.uniform(size=(*shape, 1)))
    phi = rng.uniform(0.0, 2 * math.pi, size=(*shape, 1))
    return np.concatenate([r * np.cos(phi), r * np.sin(phi)], -1)


def ball_noise(trajectory: np.ndarray, fraction: float, rng: np.random.Generator) -> np.ndarray:
    """Noisy copy of ``(N, P, 2)`` metres: each waypoint uniform in a disk.

    The disk radius is ``fraction`` x the mean distance between consecutive
    waypoints of that trajectory (the paper uses 0.02).
    """
    trajectory = np.asarray(trajectory, dtype=np.float64)
    mean_step = np.linalg.norm(np.diff(trajectory, axis=1), axis=-1).mean(-1)  # (N,)
    radius = np.broadcast_to((fraction * mean_step)[:, None], trajectory.shape[:2])
    return trajectory + _uniform_disk(rng, trajectory.shape[:2], radius)


def budget_noise(
    constraints: Constraints, rng: np.random.Generator, grid_size: int = 9
) -> np.ndarray:
    """Random feasible perturbation of the attack's budget: ``(B, P, 2)`` metres.

    Uniform in the radius disk per state, then projected toward zero onto C_n.
    """
    radius = np.full((constraints.B, constraints.P), constraints.radius)
    raw = torch.as_tensor(_uniform_disk(rng, radius.shape, radius))
    delta, _ = project(constraints, torch.zeros_like(raw), raw, grid_size)
    return delta.numpy()


def untargeted(
    model: Predictor, problem: AttackProblem, ground_truth: torch.Tensor, config: AttackConfig
) -> AttackResult:
    """Maximise the prediction's ADE from ``ground_truth (B, F, 2)`` metres.

    ``result.J`` is the negative ADE (the minimised loss); ``problem.target``
    is ignored (so is a ``rotate`` start, which needs a target: Delta^0 is
    random). No early stop.
    """
    truth = ground_truth.double()

    def loss(pred: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
        return -torch.sqrt(((pred - truth[index]) ** 2).sum(-1) + 1e-12).mean(-1)

    return minimise(model, problem, loss, dataclasses.replace(config, tau=-math.inf, init="random"))
