"""Per-step facts shared by all metrics, computed once: victim row, neighbours, boxes.

Only agents within :data:`NEIGHBOUR_RADIUS` of the victim that may touch it
(:func:`sim.meeting.may_meet`: not on a road that crosses the victim's on a bridge) are
considered, which keeps every metric's cost independent of the size of the network.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sim.meeting import may_meet
from sim.metrics.boxes import box_corners, first_overlap_time
from sim.metrics.inputs import MetricInput
from sim.metrics.motion import FutureMotion

NEIGHBOUR_RADIUS = 60.0  # m, centre distance
ALIGNED_YAW = np.pi / 4  # rad, heading difference below which two vehicles travel together


@dataclass(frozen=True)
class StepContext:
    """The victim's neighbourhood at one step, in world and victim frames.

    Attributes:
        time: s, simulation time.
        victim: row of the victim in ``world``.
        near: ``(M,)`` rows of the other agents within the radius that may touch the victim.
        lon: ``(M,)`` m, neighbour centre ahead (+) of the victim's centre along its heading.
        lat: ``(M,)`` m, neighbour centre to the victim's left (+).
        rel_yaw: ``(M,)`` rad in (-pi, pi], neighbour heading minus victim heading.
        victim_box: ``(4, 2)`` m, victim corners.
        near_boxes: ``(M, 4, 2)`` m, neighbour corners.
        motion: where the agents go in the next seconds (:mod:`sim.metrics.motion`).
    """

    time: float
    victim: int
    near: np.ndarray
    lon: np.ndarray
    lat: np.ndarray
    rel_yaw: np.ndarray
    victim_box: np.ndarray
    near_boxes: np.ndarray
    motion: FutureMotion


def wrap_angle(angle: np.ndarray | float) -> np.ndarray:
    """Angles wrapped to (-pi, pi], radians."""
    return np.pi - np.mod(np.pi - np.asarray(angle), 2 * np.pi)


def build_context(inp: MetricInput, motion: FutureMotion | None = None) -> StepContext:
    """Gather the victim's neighbourhood (``motion``: the episode's, which remembers the
    agents' last steps; a fresh one when None); ValueError on non-finite states."""
    world = inp.world
    victim = world.index(inp.victim_id)
    offset = world.xy - world.xy[victim]
    dist2 = (offset**2).sum(-1)
    near_mask = dist2 <= NEIGHBOUR_RADIUS**2
    near_mask[victim] = False
    rows = np.flatnonzero(near_mask)
    rows = rows[may_meet(world, inp.road_map.graph, victim, rows)]
    checked = np.append(rows, victim)
    state = np.column_stack(
        [world.xy[checked], world.yaw[checked], world.speed[checked],
         world.length[checked], world.width[checked]]
    )
    if not np.isfinite(state).all():
        bad = [world.ids[r] for r in checked[~np.isfinite(state).all(axis=1)]]
        raise ValueError(f"step {world.step}: non-finite position/yaw/speed/size of {bad}")
    if not np.isfinite(dist2).all():
        bad = [world.ids[r] for r in np.flatnonzero(~np.isfinite(dist2))]
        raise ValueError(f"step {world.step}: non-finite position of {bad}")
    cos, sin = np.cos(world.yaw[victim]), np.sin(world.yaw[victim])
    rel = offset[rows]
    return StepContext(
        time=world.time,
        victim=victim,
        near=rows,
        lon=rel[:, 0] * cos + rel[:, 1] * sin,
        lat=-rel[:, 0] * sin + rel[:, 1] * cos,
        rel_yaw=wrap_angle(world.yaw[rows] - world.yaw[victim]),
        victim_box=box_corners(
            world.xy[victim], world.yaw[victim], world.length[victim], world.width[victim]
        ),
        near_boxes=box_corners(
            world.xy[rows], world.yaw[rows], world.length[rows], world.width[rows]
        ),
        motion=_updated(motion or FutureMotion(inp.dt, inp.road_map.graph), inp, checked,
                        victim),
    )


def _updated(motion: FutureMotion, inp: MetricInput, rows: np.ndarray,
             victim: int) -> FutureMotion:
    motion.update(inp.world, rows, victim, inp.victim_path)
    return motion


def same_corridor(inp: MetricInput, ctx: StepContext) -> np.ndarray:
    """``(M,)`` bool: neighbours travelling the victim's way whose boxes overlap it laterally."""
    world = inp.world
    half_widths = 0.5 * (world.width[ctx.near] + world.width[ctx.victim])
    return (np.abs(ctx.lat) < half_widths) & (np.abs(ctx.rel_yaw) < ALIGNED_YAW)


def leader(inp: MetricInput, ctx: StepContext) -> int | None:
    """Index into ``ctx.near`` of the nearest vehicle ahead in the victim's corridor."""
    candidates = np.flatnonzero(same_corridor(inp, ctx) & (ctx.lon > 0))
    return int(candidates[np.argmin(ctx.lon[candidates])]) if len(candidates) else None


def follower(inp: MetricInput, ctx: StepContext) -> int | None:
    """Index into ``ctx.near`` of the nearest vehicle behind in the victim's corridor."""
    candidates = np.flatnonzero(same_corridor(inp, ctx) & (ctx.lon < 0))
    return int(candidates[np.argmax(ctx.lon[candidates])]) if len(candidates) else None


TTC_HORIZON = 3.0
"""s looked ahead by the TTC-like metrics."""
TTC_STEP = 0.1
"""s between the times checked."""


def ttc_between(inp: MetricInput, ctx: StepContext, ego_row: int,
                other_rows: np.ndarray) -> np.ndarray:
    """``(K,)`` s, the first time the box of ``ego_row`` overlaps each of ``other_rows`` when
    all move as :mod:`sim.metrics.motion` says (0 for an existing overlap, ``inf`` beyond
    :data:`TTC_HORIZON`)."""
    world = inp.world
    other_rows = np.atleast_1d(np.asarray(other_rows, dtype=int))
    result = np.full(len(other_rows), np.inf)
    radius = 0.5 * np.hypot(world.length, world.width)
    gap = np.hypot(*(world.xy[other_rows] - world.xy[ego_row]).T) - radius[other_rows] \
        - radius[ego_row]
    reach = (world.speed[other_rows] + world.speed[ego_row]) * TTC_HORIZON
    candidates = np.flatnonzero(gap <= reach)  # the others cannot meet it within the horizon
    if not len(candidates):
        return result
    times = np.arange(round(TTC_HORIZON / TTC_STEP) + 1) * TTC_STEP
    rows = other_rows[candidates]
    ego_xy, ego_yaw = ctx.motion.poses(np.array([ego_row]), times)
    xy, yaw = ctx.motion.poses(rows, times)
    result[candidates] = first_overlap_time(
        (ego_xy[:, 0], ego_yaw[:, 0], float(world.length[ego_row]), float(world.width[ego_row])),
        (xy, yaw, world.length[rows], world.width[rows]), times)
    return result
