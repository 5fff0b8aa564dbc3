"""Target trajectories Y for the attack, as plain numpy arrays in metres.

Every generator takes a reference future ``(B, F, 2)`` (the ground truth or
the nominal prediction) and the adversary's observed history ``(B, P, 2)``
(its last state is the pivot, its direction of travel the heading) and returns
``(B, F, 2)`` metres in the same frame as its inputs.
"""

from __future__ import annotations

import numpy as np

_EPS = 1e-9


MIN_HEADING_STEP = 0.5
"""m, the shortest last observed displacement taken as the direction of travel (1 m/s at
2 Hz); below it :func:`heading` uses the whole history's (why: docs/attack.md, Targets)."""


def heading(history: np.ndarray) -> np.ndarray:
    """Unit direction of travel at the last observed state: ``(B, P, 2)`` -> ``(B, 2)``.

    The last displacement when it is at least :data:`MIN_HEADING_STEP` long, else the
    whole history's (first to last state) when that is, else the longer of the two; a
    standing agent (no displacement at all) gets the x axis.
    """
    last = history[:, -1] - history[:, -2]
    whole = history[:, -1] - history[:, 0]
    last_norm = np.linalg.norm(last, axis=-1)
    whole_norm = np.linalg.norm(whole, axis=-1)
    use_last = (last_norm >= MIN_HEADING_STEP) | (last_norm >= whole_norm)
    step = np.where(use_last[:, None], last, whole)
    norm = np.where(use_last, last_norm, whole_norm)[:, None]
    unit = np.where(norm > _EPS, step / np.maximum(norm, _EPS), 0.0)
    unit[norm[:, 0] <= _EPS] = (1.0, 0.0)
    return unit


def lateral_shift(
    reference: np.ndarray, history: np.ndarray, offsets: np.ndarray
) -> np.ndarray:
    """Shift the reference sideways (left of the heading, metres; negative = right).

    Args:
        reference: ``(B, F, 2)`` metres.
        history: ``(B, P, 2)`` metres (for the heading).
        offsets: ``(F,)`` or ``(B, F)`` metres of lateral shift per future state.
    """
    unit = heading(history)
    left = np.stack([-unit[:, 1], unit[:, 0]], -1)
    offsets = np.broadcast_to(np.asarray(offsets, dtype=np.float64), reference.shape[:2])
    return reference + offsets[..., None] * left[:, None, :]


def ramp(F: int, final: float) -> np.ndarray:
    """Offsets growing linearly to ``final`` at the last state: ``(F,)``.

    Their mean is ``final * (F + 1) / (2 F)``.
    """
    return final * np.arange(1, F + 1, dtype=np.float64) / F


def lateral_ramp_for_mean(F: int, mean_offset: float) -> np.ndarray:
    """The linear ramp whose mean offset is ``mean_offset`` metres: ``(F,)``.

    A lateral shift of the ground truth by these offsets has J_{G-Y} =
    ``|mean_offset|`` exactly.
    """
    return ramp(F, mean_offset * 2 * F / (F + 1))


def turn(reference: np.ndarray, history: np.ndarray, angle: float | np.ndarray) -> np.ndarray:
    """Rotate the reference about the last observed state by ``angle`` rad (CCW)."""
    pivot = history[:, -1][:, None, :]
    angle = np.broadcast_to(np.asarray(angle, dtype=np.float64), reference.shape[:1])
    c, s = np.cos(angle)[:, None], np.sin(angle)[:, None]
    rel = reference - pivot
    rotated = np.stack([c * rel[..., 0] - s * rel[..., 1], s * rel[..., 0] + c * rel[..., 1]], -1)
    return pivot + rotated


def _along_path(path: np.ndarray, distance: np.ndarray) -> np.ndarray:
    """Points at arc lengths ``distance (F,)`` along ``path (K, 2)``, extrapolating the end."""
    seg = np.diff(path, axis=0)
    length = np.linalg.norm(seg, axis=-1)
    arc = np.concatenate([[0.0], np.cumsum(length)])
    out = np.empty((distance.shape[0], 2))
    for i, d in enumerate(distance):
        j = int(np.clip(np.searchsorted(arc, d, side="right") - 1, 0, len(seg) - 1))
        frac = (d - arc[j]) / max(length[j], _EPS)
        out[i] = path[j] + frac * seg[j]
    return out


def speed_scale(reference: np.ndarray, history: np.ndarray, factor: float) -> np.ndarray:
    """Same path, travelled ``factor`` times as far at each future state.

    ``factor > 1`` speeds up, ``< 1`` slows down; the path beyond the
    reference's end is extended along its last segment.
    """
    out = np.empty_like(reference, dtype=np.float64)
    for b in range(reference.shape[0]):
        path = np.concatenate([history[b, -1:], reference[b]], 0)
        arc = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0), axis=-1))])
        out[b] = _along_path(path, factor * arc[1:])
    return out


def cut_in(
    reference: np.ndarray, history: np.ndarray, lane: np.ndarray, steps: int | None = None
) -> np.ndarray:
    """Move from the reference onto a lane's centreline within ``steps`` states.

    Args:
        reference: ``(B, F, 2)`` metres, the adversary's unperturbed future.
        history: ``(B, P, 2)`` metres (unused except for shape checks).
        lane: ``(K, 2)`` metres, centreline of the lane to cut into (in driving
            direction), or ``(B, K, 2)`` one per case.
        steps: future states over which to blend (default F, smooth-step).

    Returns:
        ``(B, F, 2)``: each reference state blended toward its closest point on
        the lane, fully on the lane from state ``steps`` on.
    """
    B, F, _ = reference.shape
    if history.shape[0] != B:
        raise ValueError(f"history has {history.shape[0]} cases, reference {B}")
    lanes = np.broadcast_to(lane, (B, *np.asarray(lane).shape[-2:]))
    steps = F if steps is None else steps
    u = np.clip(np.arange(1, F + 1) / steps, 0.0, 1.0)
    blend = u * u * (3 - 2 * u)
    out = np.empty_like(reference, dtype=np.float64)
    for b in range(B):
        a, d = lanes[b, :-1], np.diff(lanes[b], axis=0)
        rel = reference[b][:, None] - a[None]
        t = np.clip((rel * d).sum(-1) / np.maximum((d * d).sum(-1), _EPS), 0.0, 1.0)
        foot = a[None] + t[..., None] * d[None]
        closest = np.linalg.norm(reference[b][:, None] - foot, axis=-1).argmin(1)
        nearest = foot[np.arange(F), closest]
        out[b] = reference[b] + blend[:, None] * (nearest - reference[b])
    return out
