"""Projection of a candidate perturbation onto the sets C_n (TA4TP eq. 4).

``project`` returns ``anchor + theta * (candidate - anchor)`` with one
``theta_n`` in [0, 1] per state, where ``anchor`` is any feasible
perturbation: the previous iterate (default: keeps as much of the *step* as
possible) or zero (the paper's literal ``theta o Delta``). Three stages:

1. exact projection onto the convex per-state parts: frozen states are set to
   their anchor (zero), and each state is clipped into its radius disk;
2. a greedy line search from the oldest to the newest state: ``theta_n`` is the
   largest value of a grid in [0, 1] for which every constraint whose newest
   state is n holds, given the already chosen older states. Kinematics couple
   up to four consecutive states, so this can dead-end (no grid value works
   because older states already moved);
3. a guarantee: if the greedy result is infeasible, all thetas are scaled by a
   common factor s in [0, 1] found by bisection that keeps the lower end
   feasible (s = 0 is the anchor itself).

The returned perturbation is feasible whenever the anchor is. Vectorised over
the batch: no Python loop over cases.
"""

from __future__ import annotations

import torch

from attacks.constraints import RADIUS_SHRINK, Constraints, is_feasible, state_violations

BISECTION_STEPS = 12


def clip_to_radius(constraints: Constraints, delta: torch.Tensor) -> torch.Tensor:
    """Frozen states to zero and each state into its disk: ``(B, P, 2)`` m."""
    limit = constraints.radius * (1.0 - RADIUS_SHRINK)
    norm = torch.linalg.norm(delta, dim=-1, keepdim=True)
    scale = torch.where(norm > limit, limit / norm.clamp(min=1e-300), torch.ones_like(norm))
    clipped = delta * scale
    return torch.where(constraints.frozen[..., None], torch.zeros_like(clipped), clipped)


def _greedy_thetas(
    constraints: Constraints, anchor: torch.Tensor, step: torch.Tensor, grid: torch.Tensor
) -> torch.Tensor:
    """Oldest-to-newest line search: ``(B, P, 2)`` twice -> theta ``(B, P)``."""
    B, P, _ = anchor.shape
    theta = torch.zeros(B, P, dtype=anchor.dtype)
    current = anchor.clone()
    G = grid.shape[0]
    for n in range(P):
        trial = current.expand(G, B, P, 2).clone()
        trial[:, :, n] = anchor[None, :, n] + grid[:, None, None] * step[None, :, n]
        ok = ~state_violations(constraints, trial)[..., n]  # (G, B)
        first_ok = torch.where(ok.any(0), ok.float().argmax(0), torch.full((B,), G - 1))
        theta[:, n] = grid[first_ok]
        current[:, n] = anchor[:, n] + theta[:, n, None] * step[:, n]
    return theta


def project(
    constraints: Constraints,
    anchor: torch.Tensor,
    candidate: torch.Tensor,
    grid_size: int = 9,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Project ``candidate`` toward the feasible ``anchor``.

    Args:
        constraints: sets C_n of B cases.
        anchor: ``(B, P, 2)`` metres, a feasible perturbation.
        candidate: ``(B, P, 2)`` metres, the unconstrained update.
        grid_size: number of theta values tried per state (linear in [0, 1]).

    Returns:
        ``(delta, theta)``: ``(B, P, 2)`` metres feasible perturbation and
        ``(B, P)`` the theta in [0, 1] applied to ``clipped - anchor``.
    """
    candidate = clip_to_radius(constraints, candidate)
    step = candidate - anchor
    theta = torch.ones(candidate.shape[:2], dtype=candidate.dtype)
    todo = torch.nonzero(~is_feasible(constraints, candidate)).squeeze(-1)
    if todo.numel() == 0:
        return candidate, theta
    sub = constraints.select(todo)
    grid = torch.linspace(1.0, 0.0, grid_size, dtype=candidate.dtype)
    sub_theta = _greedy_thetas(sub, anchor[todo], step[todo], grid)
    lo = torch.zeros(todo.numel(), dtype=candidate.dtype)
    hi = torch.ones_like(lo)
    greedy_ok = is_feasible(sub, anchor[todo] + sub_theta[..., None] * step[todo])
    lo = torch.where(greedy_ok, hi, lo)
    for _ in range(BISECTION_STEPS):
        if bool(greedy_ok.all()):
            break
        mid = 0.5 * (lo + hi)
        trial = anchor[todo] + (mid[:, None] * sub_theta)[..., None] * step[todo]
        ok = is_feasible(sub, trial) | greedy_ok
        lo = torch.where(ok, mid, lo)
        hi = torch.where(ok, hi, mid)
    theta[todo] = lo[:, None] * sub_theta
    return anchor + theta[..., None] * step, theta
