"""Exterior penalty of the sets C_n, for the ``penalty`` constraint mode of TA4TP.

The per-state projection of the paper (eq. 4) cuts every step that breaks a
kinematic bound, and a kinematic quantity couples up to four neighbouring
states, so most of a gradient step that bends the history is thrown away.
The penalty mode instead lets the iterate leave the kinematic bands, adds

    rho_k * sum_q sum_i (v_qi / s_q)^2

to J, where ``v_qi`` is how far quantity q at index i lies outside its band
shrunk by ``shrink`` of its width on each side (so that converged iterates
lie strictly inside the true band), ``s_q`` is a sixth of the band's width
(one sigma of the dataset for the mu +/- 3 sigma band), and ``rho_k`` grows
geometrically over the run. Corridor and obstacle constraints enter the same
way in metres. The radius disk and frozen states are not penalised: they are
enforced exactly on every iterate (:func:`attacks.projection.clip_to_radius`).
"""

from __future__ import annotations

import torch

from attacks.constraints import MARGIN, Constraints, corridor_excess, obstacle_distance
from predictors.kinematics import kinematics


def violation(constraints: Constraints, delta: torch.Tensor, shrink: float) -> torch.Tensor:
    """Squared, normalised constraint violations per case (0 inside every shrunk band).

    Args:
        constraints: the sets C_n of B cases.
        delta: ``(B, P, 2)`` metres, perturbations (differentiable).
        shrink: fraction in [0, 0.5) of each kinematic band's width kept
            clear on both sides.

    Returns:
        ``(B,)``, differentiable w.r.t. ``delta``: the kinematic terms are
        dimensionless (in units of sigma), corridor and obstacle terms m^2.
    """
    c = constraints
    positions = c.nominal + delta
    total = torch.zeros(delta.shape[0], dtype=delta.dtype)
    if c.quantities:
        values = kinematics(positions, c.dt)
        width = c.kin_hi - c.kin_lo  # (B, Q)
        lo = c.kin_lo + shrink * width + MARGIN
        hi = c.kin_hi - shrink * width - MARGIN
        scale = (width / 6.0).clamp(min=1e-9)
        for j, q in enumerate(c.quantities):
            v = values[q]
            outside = torch.relu(v - hi[:, j : j + 1]) + torch.relu(lo[:, j : j + 1] - v)
            total = total + ((outside / scale[:, j : j + 1]) ** 2).sum(-1)
    if c.corridor is not None:  # a case with only padding segments has no corridor (inf slack)
        slack = c.corridor_slack
        excess = corridor_excess(c.corridor, positions)
        outside = torch.where(torch.isfinite(slack), torch.relu(excess - slack + MARGIN),
                              torch.zeros_like(excess))
        total = total + (outside**2).sum(-1)
    if c.obstacles is not None:
        inside = torch.relu(c.obstacle_need + MARGIN - obstacle_distance(c.obstacles, positions))
        total = total + (inside**2).sum(-1)
    return total
