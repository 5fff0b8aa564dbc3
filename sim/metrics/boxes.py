"""Oriented-box geometry: corners, overlap (separating axis test), projected TTC.

Boxes are vehicle footprints: centre ``(x, y)`` metres, yaw radians (math
convention), length along the heading and width across it, metres. All
functions broadcast over leading dimensions.
"""

from __future__ import annotations

import math

import numpy as np

# Corner order around the box: front-left, rear-left, rear-right, front-right.
_UNIT_CORNERS = np.array([[0.5, 0.5], [-0.5, 0.5], [-0.5, -0.5], [0.5, -0.5]])
CLOSE_SLACK = 1e-6
"""m added to two circumscribed radii before a pair is ruled out (rounding)."""


def box_corners(
    xy: np.ndarray, yaw: np.ndarray, length: np.ndarray, width: np.ndarray
) -> np.ndarray:
    """Corners of oriented boxes.

    Args:
        xy: ``(..., 2)`` centres, metres.
        yaw: ``(...)`` radians.
        length, width: ``(...)`` metres (broadcastable with ``yaw``).

    Returns:
        ``(..., 4, 2)`` corners in metres, order front-left, rear-left,
        rear-right, front-right.
    """
    cos, sin = np.cos(yaw)[..., None], np.sin(yaw)[..., None]
    local_x = _UNIT_CORNERS[:, 0] * np.asarray(length)[..., None]
    local_y = _UNIT_CORNERS[:, 1] * np.asarray(width)[..., None]
    world_x = xy[..., None, 0] + cos * local_x - sin * local_y
    corners = np.empty((*world_x.shape, 2))
    corners[..., 0] = world_x
    corners[..., 1] = xy[..., None, 1] + sin * local_x + cos * local_y
    return corners


def boxes_overlap(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Whether oriented boxes overlap with positive area (touching is no overlap).

    Args:
        a, b: ``(..., 4, 2)`` corners (as from :func:`box_corners`), broadcastable.

    Returns:
        ``(...)`` bool.
    """
    a, b = np.broadcast_arrays(a, b)
    edges = (a[..., 0, :] - a[..., 1, :], a[..., 0, :] - a[..., 3, :],
             b[..., 0, :] - b[..., 1, :], b[..., 0, :] - b[..., 3, :])
    axes = np.concatenate([edge[..., None, :] for edge in edges], axis=-2)  # (..., 4 axes, 2)
    ux, uy = axes[..., 0, None], axes[..., 1, None]
    proj_a = ux * a[..., None, :, 0] + uy * a[..., None, :, 1]  # (..., 4 axes, 4 corners)
    proj_b = ux * b[..., None, :, 0] + uy * b[..., None, :, 1]
    separated = (proj_a.max(-1) <= proj_b.min(-1)) | (proj_b.max(-1) <= proj_a.min(-1))
    return ~separated.any(-1)


def projected_time_to_collision(
    ego: tuple[np.ndarray, float, float, float, float],
    others: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    horizon: float = 3.0,
    step: float = 0.1,
) -> np.ndarray:
    """First time the boxes overlap when every vehicle keeps its velocity.

    Each vehicle moves along its heading at its current speed (constant
    velocity); times ``0, step, ..., horizon`` are checked, so an existing
    overlap gives 0.

    Args:
        ego: ``(xy (2,), yaw, speed, length, width)`` metres, rad, m/s.
        others: ``(xy (M, 2), yaw (M,), speed (M,), length (M,), width (M,))``.
        horizon: seconds looked ahead.
        step: seconds between checked times.

    Returns:
        ``(M,)`` seconds; ``inf`` where no overlap happens within the horizon.
    """
    ego_xy, ego_yaw, ego_speed, ego_len, ego_wid = ego
    xy, yaw, speed, length, width = others
    result = np.full(len(yaw), np.inf)
    ego_vel = ego_speed * np.array([np.cos(ego_yaw), np.sin(ego_yaw)])
    vel = speed[:, None] * np.stack([np.cos(yaw), np.sin(yaw)], axis=-1)  # (M, 2)
    # Cheap prefilter: centres must come within the sum of the circumscribed radii.
    rel_xy, rel_vel = xy - ego_xy, vel - ego_vel
    closing = (rel_vel**2).sum(-1)
    t_close = np.clip(-(rel_xy * rel_vel).sum(-1) / np.maximum(closing, 1e-12), 0.0, horizon)
    closest = np.hypot(*(rel_xy + t_close[:, None] * rel_vel).T)
    reach = 0.5 * (np.hypot(ego_len, ego_wid) + np.hypot(length, width))
    candidates = np.flatnonzero(closest <= reach)
    if len(candidates) == 0:
        return result
    times = np.arange(round(horizon / step) + 1) * step  # (T,)
    ego_path = ego_xy + times[:, None] * ego_vel  # (T, 2)
    paths = xy[candidates][None] + times[:, None, None] * vel[candidates][None]  # (T, C, 2)
    headings = np.broadcast_to(yaw[candidates][None], paths.shape[:2])
    result[candidates] = first_overlap_time(
        (ego_path, np.full(len(times), ego_yaw), ego_len, ego_wid),
        (paths, headings, length[candidates], width[candidates]), times)
    return result


def first_overlap_time(
    ego: tuple[np.ndarray, np.ndarray, float, float],
    others: tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray],
    times: np.ndarray,
) -> np.ndarray:
    """First of ``times`` at which the boxes of ``ego`` and each other overlap.

    Args:
        ego: ``(xy (T, 2) m, yaw (T,) rad, length m, width m)`` along the times.
        others: ``(xy (T, R, 2), yaw (T, R), length (R,), width (R,))``.
        times: ``(T,)`` seconds.

    Returns:
        ``(R,)`` seconds, ``inf`` where they never overlap.
    """
    ego_xy, ego_yaw, ego_len, ego_wid = ego
    xy, yaw, length, width = others
    result = np.full(xy.shape[1], np.inf)
    if xy.shape[1] == 0:
        return result
    ego_xy = np.reshape(ego_xy, (-1, 2))
    ego_yaw = np.broadcast_to(np.reshape(ego_yaw, (-1,)), (len(ego_xy),))
    # boxes lie inside their circumscribed circles: only (time, other) pairs whose centres
    # are closer than the two radii can overlap, and only those are tested (the same answer)
    reach = CLOSE_SLACK + 0.5 * (math.hypot(ego_len, ego_wid)
                                 + np.hypot(np.asarray(length), np.asarray(width)))
    offset = xy - ego_xy[:, None]
    t, r = np.nonzero((offset**2).sum(-1) < reach**2)  # (T, R) -> the close pairs
    if not len(t):
        return result
    length = np.broadcast_to(np.asarray(length, dtype=float), (xy.shape[1],))
    width = np.broadcast_to(np.asarray(width, dtype=float), (xy.shape[1],))
    hit = boxes_overlap(box_corners(ego_xy[t], ego_yaw[t], ego_len, ego_wid),
                        box_corners(xy[t, r], yaw[t, r], length[r], width[r]))
    # np.nonzero lists the pairs time-major: the first hit of each other is its earliest
    hit_r, first = np.unique(r[hit], return_index=True)
    result[hit_r] = times[t[hit][first]]
    return result
