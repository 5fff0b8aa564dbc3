"""Kinematic quantities of 2-D trajectories, in the trajectory's own frame.

Shared by the dataset statistics (predictors) and the attack's constraints
(attacks). All quantities use SI units and finite differences at the
trajectory's frame interval ``dt``:

- ``speed`` ``(..., T-1)`` m/s: norm of the velocity between consecutive states.
- ``lon_acc`` / ``lat_acc`` ``(..., T-2)`` m/s^2: acceleration between
  consecutive velocities, projected on the direction of motion (the unit
  vector of the sum of the two velocities) and on its left normal.
- ``lon_jerk`` / ``lat_jerk`` ``(..., T-3)`` m/s^3: differences of
  ``lon_acc`` / ``lat_acc`` divided by ``dt``.
"""

from __future__ import annotations

import torch

QUANTITIES: tuple[str, ...] = ("speed", "lon_acc", "lat_acc", "lon_jerk", "lat_jerk")
UNITS: dict[str, str] = {
    "speed": "m/s",
    "lon_acc": "m/s^2",
    "lat_acc": "m/s^2",
    "lon_jerk": "m/s^3",
    "lat_jerk": "m/s^3",
}
_EPS = 1e-6


def kinematics(positions: torch.Tensor, dt: float) -> dict[str, torch.Tensor]:
    """Compute every quantity of :data:`QUANTITIES` from positions.

    Args:
        positions: ``(..., T, 2)`` metres, T >= 4 for jerks to exist.
        dt: seconds between consecutive states.

    Returns:
        Mapping quantity -> tensor, shapes as in the module docstring. When a
        vehicle stands still the direction of motion falls back to the x axis
        (the split into lon/lat is then arbitrary but the magnitude is right).
    """
    velocity = (positions[..., 1:, :] - positions[..., :-1, :]) / dt
    speed = torch.sqrt((velocity**2).sum(-1) + _EPS**2) - _EPS
    accel = (velocity[..., 1:, :] - velocity[..., :-1, :]) / dt
    direction = velocity[..., 1:, :] + velocity[..., :-1, :]
    norm = torch.sqrt((direction**2).sum(-1, keepdim=True) + _EPS**2)
    fallback = torch.zeros_like(direction)
    fallback[..., 0] = 1.0
    moving = norm > 10 * _EPS
    unit = torch.where(moving, direction / norm, fallback)
    lon_acc = (accel * unit).sum(-1)
    lat_acc = accel[..., 1] * unit[..., 0] - accel[..., 0] * unit[..., 1]
    return {
        "speed": speed,
        "lon_acc": lon_acc,
        "lat_acc": lat_acc,
        "lon_jerk": (lon_acc[..., 1:] - lon_acc[..., :-1]) / dt,
        "lat_jerk": (lat_acc[..., 1:] - lat_acc[..., :-1]) / dt,
    }
