"""Shared, differentiable preprocessing of scene histories for the learned models.

Everything here is NaN-free for any finite input, forward and backward: values
at unobserved frames (mask False) are replaced with ``torch.where`` before any
arithmetic, so garbage there never reaches a gradient, and divisions and
``atan2``-like operations are guarded.
"""

from __future__ import annotations

import torch

_MIN_SPEED = 0.2  # m/s: below this a velocity gives no usable heading


def latest_index(mask: torch.Tensor) -> torch.Tensor:
    """``(..., T)`` bool -> ``(...,)`` long: index of the latest True frame (0 if none)."""
    T = mask.shape[-1]
    steps = torch.arange(T, device=mask.device).expand(mask.shape)
    return torch.where(mask, steps, torch.zeros_like(steps)).amax(-1)


def take_frame(values: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """``(..., T, C)`` and ``(...,)`` long -> ``(..., C)``: the frame ``index`` of each row."""
    gather_index = index[..., None, None].expand(*index.shape, 1, values.shape[-1])
    return values.gather(-2, gather_index).squeeze(-2)


def clean_positions(history: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
    """Replace unobserved positions by the agent's latest observed one.

    Args:
        history: ``(..., T, 2)`` metres, any finite value where ``mask`` is False.
        mask: ``(..., T)`` bool.

    Returns:
        ``(positions (..., T, 2), anchor (..., 2))`` metres: positions with
        unobserved frames set to the anchor, and the anchor = latest observed
        position (0 for an agent never observed). Gradients reach only
        observed entries.
    """
    m = mask.unsqueeze(-1)
    zeroed = torch.where(m, history, torch.zeros_like(history))
    anchor = take_frame(zeroed, latest_index(mask))
    return torch.where(m, zeroed, anchor.unsqueeze(-2)), anchor


def finite_differences(
    positions: torch.Tensor, mask: torch.Tensor, dt: float
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
    """Velocities and accelerations from positions, aligned to the frames.

    Args:
        positions: ``(..., T, 2)`` metres (already cleaned).
        mask: ``(..., T)`` bool.
        dt: seconds between frames.

    Returns:
        ``(velocity (..., T, 2) m/s, velocity_valid (..., T) bool,
        acceleration (..., T, 2) m/s^2, acceleration_valid (..., T) bool)``;
        frame t uses frames t-1 (and t-2); invalid entries are 0.
    """
    step = torch.zeros_like(positions)
    step[..., 1:, :] = (positions[..., 1:, :] - positions[..., :-1, :]) / dt
    vel_valid = torch.zeros_like(mask)
    vel_valid[..., 1:] = mask[..., 1:] & mask[..., :-1]
    velocity = step * vel_valid.unsqueeze(-1).to(positions.dtype)
    acc = torch.zeros_like(positions)
    acc[..., 1:, :] = (velocity[..., 1:, :] - velocity[..., :-1, :]) / dt
    acc_valid = torch.zeros_like(mask)
    acc_valid[..., 1:] = vel_valid[..., 1:] & vel_valid[..., :-1]
    acceleration = acc * acc_valid.unsqueeze(-1).to(positions.dtype)
    return velocity, vel_valid, acceleration, acc_valid


def heading_unit(
    velocity: torch.Tensor, vel_valid: torch.Tensor, positions: torch.Tensor, mask: torch.Tensor,
    dt: float,
) -> torch.Tensor:
    """Differentiable heading direction of each agent at its latest frame.

    The latest valid velocity gives the direction when faster than 0.2 m/s;
    otherwise the mean velocity over the observed history (latest minus
    earliest observed position); otherwise the x axis. Normalisation uses
    the guarded ("double where") trick, so a standing agent has zero, not
    NaN, gradients.

    Args:
        velocity: ``(..., T, 2)`` m/s, ``vel_valid`` ``(..., T)`` bool (from
            :func:`finite_differences`).
        positions: ``(..., T, 2)`` cleaned metres, ``mask`` ``(..., T)`` bool.
        dt: seconds between frames.

    Returns:
        ``(..., 2)`` unit vectors (cos, sin of the heading).
    """
    last_v = take_frame(velocity, latest_index(vel_valid))
    T = mask.shape[-1]
    steps = torch.arange(T, device=mask.device).expand(mask.shape)
    first = torch.where(mask, steps, torch.full_like(steps, T)).amin(-1).clamp(max=T - 1)
    last = latest_index(mask)
    elapsed = ((last - first).clamp(min=1) * dt).to(positions.dtype).unsqueeze(-1)
    mean_v = (take_frame(positions, last) - take_frame(positions, first)) / elapsed
    min_sq = _MIN_SPEED**2
    use_last = ((last_v**2).sum(-1, keepdim=True) > min_sq)
    use_mean = ((mean_v**2).sum(-1, keepdim=True) > min_sq)
    fallback = torch.zeros_like(last_v)
    fallback[..., 0] = 1.0
    direction = torch.where(use_last, last_v, torch.where(use_mean, mean_v, fallback))
    norm_sq = (direction**2).sum(-1, keepdim=True)
    return direction / torch.sqrt(torch.where(norm_sq > 0.5 * min_sq, norm_sq, torch.ones_like(
        norm_sq)))


def to_frame(vectors: torch.Tensor, unit: torch.Tensor) -> torch.Tensor:
    """Rotate world vectors ``(..., 2)`` into the frame whose x axis is ``unit`` ``(..., 2)``."""
    c, s = unit[..., 0], unit[..., 1]
    x, y = vectors[..., 0], vectors[..., 1]
    return torch.stack((c * x + s * y, -s * x + c * y), dim=-1)


def from_frame(vectors: torch.Tensor, unit: torch.Tensor) -> torch.Tensor:
    """Inverse of :func:`to_frame`: frame vectors ``(..., 2)`` back to world axes."""
    c, s = unit[..., 0], unit[..., 1]
    x, y = vectors[..., 0], vectors[..., 1]
    return torch.stack((c * x - s * y, s * x + c * y), dim=-1)


def neighbour_weights(anchor: torch.Tensor, present: torch.Tensor, radius: float) -> torch.Tensor:
    """Smooth, compactly supported interaction weights between agents.

    ``w_ij = (1 - d_ij^2 / r^2)^2`` for ``d_ij < r`` and 0 beyond (and 0 on
    the diagonal and for absent agents): continuous with a continuous
    gradient, so an attacker's perturbation moves the weights smoothly, and
    exactly zero outside the radius, so far agents have no influence at all.
    Uses squared distances only (no ``sqrt``, no NaN gradient at d = 0).

    Args:
        anchor: ``(B, A, 2)`` metres, each agent's latest observed position.
        present: ``(B, A)`` bool, agents observed at least once.
        radius: metres.

    Returns:
        ``(B, A, A)`` weights in [0, 1].
    """
    d2 = ((anchor.unsqueeze(2) - anchor.unsqueeze(1)) ** 2).sum(-1)
    w = torch.relu(1.0 - d2 / radius**2) ** 2
    pair = present.unsqueeze(2) & present.unsqueeze(1)
    pair = pair & ~torch.eye(anchor.shape[1], dtype=torch.bool, device=anchor.device)
    return w * pair.to(w.dtype)


def nearest_within(
    anchor: torch.Tensor, present: torch.Tensor, centre: torch.Tensor, radius: float,
    include_centre: bool,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Indices of the agents within ``radius`` of each centre agent, padded.

    Args:
        anchor: ``(B, A, 2)`` metres; ``present`` ``(B, A)`` bool.
        centre: ``(B, R)`` long, the centre agents.
        radius: metres (strict: ``d < radius``).
        include_centre: put the centre itself first (True) or leave it out.

    Returns:
        ``(index (B, R, K) long, valid (B, R, K) bool)`` with K the largest
        count over the batch (at least 1); invalid slots point at agent 0.
    """
    B, A, _ = anchor.shape
    centre_pos = anchor.detach().gather(1, centre.unsqueeze(-1).expand(-1, -1, 2))
    d2 = ((centre_pos.unsqueeze(2) - anchor.detach().unsqueeze(1)) ** 2).sum(-1)  # (B, R, A)
    is_centre = centre.unsqueeze(-1) == torch.arange(A, device=anchor.device)
    inside = (d2 < radius**2) & present.unsqueeze(1)
    inside = inside | is_centre if include_centre else inside & ~is_centre
    key = torch.where(inside, d2, torch.full_like(d2, float("inf")))
    key = torch.where(is_centre & inside, torch.full_like(d2, -1.0), key)
    K = max(int(inside.sum(-1).max()), 1) if inside.numel() else 1
    order = key.topk(min(K, A), dim=-1, largest=False)
    valid = torch.isfinite(order.values)
    return torch.where(valid, order.indices, torch.zeros_like(order.indices)), valid


def gather_agents(values: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
    """``(B, A, ...)`` and ``(B, R, K)`` long -> ``(B, R, K, ...)``: agents picked per row."""
    B, R, K = index.shape
    flat = index.reshape(B, R * K)
    tail = values.shape[2:]
    expanded = flat.reshape(B, R * K, *([1] * len(tail))).expand(B, R * K, *tail)
    return values.gather(1, expanded).reshape(B, R, K, *tail)
