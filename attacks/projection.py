"""Projection of a candidate perturbation onto the sets C_n (TA4TP eq. 4).

``project`` returns ``anchor + theta * (candidate - anchor)`` with one
``theta_n`` in [0, 1] per state, where ``anchor`` is any feasible
perturbation: the previous iterate (default: keeps as much of the *step* as
possible) or zero (the paper's literal ``theta o Delta``). Three stages:

1. exact projection onto the convex per-state parts: frozen states are set to
   their anchor (zero), and each state is clipped into its radius disk;
2. two greedy line searches, one from the oldest to the newest state and one
   back: ``theta_n`` is the largest value of a grid in [0, 1] for which every
   constraint whose newest (oldest) state is n holds, given the states already
   chosen. Of the two, the feasible one with the larger sum of thetas (eq. 4's
   objective) is kept. Kinematics couple up to four consecutive states, so a
   pass can dead-end (no grid value works because its neighbours moved);
3. a guarantee: if the greedy result is infeasible, all thetas are scaled by
   the largest common factor s of a grid in [0, 1] (tried in one batched call)
   for which the whole trajectory is feasible; s = 0 is the anchor itself.

The returned perturbation is feasible whenever the anchor is. Vectorised over
the batch: no Python loop over cases.
"""

from __future__ import annotations

import torch

from attacks.constraints import RADIUS_SHRINK, Constraints, charged_violations, is_feasible

SCALE_GRID = 17  # common scale factors tried when the greedy pass dead-ends


def clip_to_radius(constraints: Constraints, delta: torch.Tensor) -> torch.Tensor:
    """Frozen states to zero and each state into its disk: ``(B, P, 2)`` m."""
    limit = constraints.radius if constraints.state_radius is None \
        else constraints.state_radius[..., None]
    limit = limit * (1.0 - RADIUS_SHRINK)
    norm = torch.linalg.norm(delta, dim=-1, keepdim=True)
    scale = torch.where(norm > limit, limit / norm.clamp(min=1e-300), torch.ones_like(norm))
    clipped = delta * scale
    return torch.where(constraints.frozen[..., None], torch.zeros_like(clipped), clipped)


def _greedy_thetas(
    constraints: Constraints, anchor: torch.Tensor, step: torch.Tensor, grid: torch.Tensor,
    first: int, last: int,
) -> torch.Tensor:
    """Both greedy line searches at once: ``(B, P, 2)`` twice -> theta ``(2, B, P)``.

    Pass 0 goes oldest to newest from state ``first`` (state n checks the
    constraints it is the newest state of), pass 1 newest to oldest from state
    ``last`` (those it is the oldest state of); states before ``first`` (after
    ``last``) break nothing of their pass at the full step and keep theta = 1.
    One batched call per step handles one state of each pass.
    """
    B, P, _ = anchor.shape
    G = grid.shape[0]
    theta = torch.ones(2, B, P, dtype=anchor.dtype)
    current = (anchor + step).expand(2, B, P, 2).clone()
    current[0, :, first:] = anchor[:, first:]
    current[1, :, : last + 1] = anchor[:, : last + 1]
    rows = torch.arange(B)
    for i in range(max(P - first, last + 1)):
        states = [(0, first + i), (1, last - i)]
        states = [(p, n) for p, n in states if 0 <= n < P]
        trial = current[:, None].expand(2, G, B, P, 2).clone()
        for p, n in states:
            trial[p, :, :, n] = anchor[None, :, n] + grid[:, None, None] * step[None, :, n]
        newest, oldest = charged_violations(constraints, trial)
        for p, n in states:
            ok = ~(newest if p == 0 else oldest)[p, :, :, n]  # (G, B)
            first_ok = torch.where(ok.any(0), ok.float().argmax(0), torch.full((B,), G - 1))
            theta[p, :, n] = grid[first_ok]
            current[p, rows, n] = anchor[:, n] + theta[p, :, n, None] * step[:, n]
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
    newest, oldest = charged_violations(constraints, candidate)
    todo = torch.nonzero(newest.any(-1)).squeeze(-1)
    if todo.numel() == 0:
        return candidate, theta
    P = candidate.shape[1]
    states = torch.arange(P)
    first = int(torch.where(newest[todo], states, P).amin())
    last = int(torch.where(oldest[todo], states, -1).amax())
    sub = constraints.select(todo)
    grid = torch.linspace(1.0, 0.0, grid_size, dtype=candidate.dtype)
    sub_anchor, sub_step = anchor[todo], step[todo]
    both = _greedy_thetas(sub, sub_anchor, sub_step, grid, first, last)  # (2, b, P)
    both_ok = is_feasible(sub, sub_anchor + both[..., None] * sub_step)  # (2, b)
    (old_theta, new_theta), (old_ok, new_ok) = both, both_ok
    # eq. 4: keep the feasible pass with the larger sum of thetas
    take_new = new_ok & (~old_ok | (new_theta.sum(-1) > old_theta.sum(-1)))
    sub_theta = torch.where(take_new[:, None], new_theta, old_theta)
    greedy_ok = old_ok | new_ok
    scale = torch.ones(todo.numel(), dtype=candidate.dtype)
    stuck = torch.nonzero(~greedy_ok).squeeze(-1)
    if stuck.numel():
        factors = torch.linspace(1.0, 0.0, SCALE_GRID, dtype=candidate.dtype)[1:]
        scaled = (factors[:, None, None] * sub_theta[stuck])[..., None] * step[todo][stuck]
        ok = is_feasible(sub.select(stuck), anchor[todo][stuck] + scaled)  # (G, b)
        ok[-1] = True  # s = 0: the anchor, feasible by assumption
        scale[stuck] = factors[ok.float().argmax(0)]
    theta[todo] = scale[:, None] * sub_theta
    return anchor + theta[..., None] * step, theta
