"""Collision of the victim: our oriented-box overlap, and SUMO's own list beside it.

At-fault classes follow nuPlan's no-at-fault-collision metric: the victim is
at fault when it hits something in front, hits a stopped vehicle, or hits
something laterally while changing lanes; being hit from behind is not its
fault. Severity is the norm of the relative velocity (m/s).
"""

from __future__ import annotations

import numpy as np

from sim.metrics.base import Metric, Threshold
from sim.metrics.boxes import box_corners, boxes_overlap
from sim.metrics.context import StepContext, wrap_angle
from sim.metrics.inputs import MetricInput

STOPPED_SPEED = 0.05  # m/s, below which the other vehicle counts as a stopped track
_ANY = Threshold(">=", 1.0, "any overlap of the oriented boxes")


def collision_class(
    lon: float, lat: float, reach: tuple[float, float], other_speed: float, lane_changing: bool
) -> tuple[str, bool]:
    """nuPlan-style class of a collision and whether the victim is at fault.

    The direction is decided on offsets scaled by the boxes' reach (sums of
    half lengths and half widths), so a long overlap side by side is lateral.

    Args:
        lon, lat: m, the other vehicle's centre in the victim frame.
        reach: ``(half length sum, half width sum)`` m of the two boxes.
        other_speed: m/s.
        lane_changing: whether the victim is changing lanes.
    """
    if other_speed < STOPPED_SPEED:
        return "stopped_track", True
    lon_scaled, lat_scaled = lon / reach[0], abs(lat) / reach[1]
    if lon_scaled > lat_scaled:
        return "front", True
    if -lon_scaled > lat_scaled:
        return "rear", False
    return "lateral", lane_changing


def _velocity(speed: np.ndarray | float, yaw: np.ndarray | float) -> np.ndarray:
    return np.stack([speed * np.cos(yaw), speed * np.sin(yaw)], axis=-1)


SWEEP_RESOLUTION = 0.25
"""Between two steps, poses are sampled this fraction of the shorter box length apart."""


def swept_overlap(before: tuple[np.ndarray, float], after: tuple[np.ndarray, float],
                  other_before: tuple[np.ndarray, float], other_after: tuple[np.ndarray, float],
                  sizes: tuple[float, float, float, float]) -> float | None:
    """Where two boxes moving linearly between two steps first overlap, if they do.

    Args:
        before, after: the victim's ``(centre (2,) m, yaw rad)`` at the two steps.
        other_before, other_after: the other vehicle's.
        sizes: ``(victim length, victim width, other length, other width)`` m.

    Returns:
        The fraction ``u`` in (0, 1] of the step at the first overlapping sample, or None.
    """
    shift = np.linalg.norm((other_after[0] - after[0]) - (other_before[0] - before[0]))
    count = max(1, int(np.ceil(shift / (SWEEP_RESOLUTION * min(sizes[0], sizes[2])))))
    u = np.arange(1, count + 1) / count

    def poses(start, end):
        turn = wrap_angle(end[1] - start[1])
        return start[0] + u[:, None] * (end[0] - start[0]), start[1] + u * turn

    (xy, yaw), (other_xy, other_yaw) = poses(before, after), poses(other_before, other_after)
    hit = boxes_overlap(box_corners(xy, yaw, sizes[0], sizes[1]),
                        box_corners(other_xy, other_yaw, sizes[2], sizes[3]))
    return float(u[np.argmax(hit)]) if hit.any() else None


class Collision(Metric):
    """Number of vehicles whose box overlaps the victim's box, at this step or between the
    previous step and this one (fires at 1).

    Between steps both boxes move linearly (position and yaw) and are sampled every
    :data:`SWEEP_RESOLUTION` of the shorter box length of relative motion: at 0.5 s steps
    a car closing at 50 m/s passed through the victim between two steps unseen (SUMO
    missed it too). A vehicle that overlapped at the previous step is not counted again
    for the motion since (the contact was counted; ``fire_steps`` are steps of overlap).
    """

    name = "collision"
    unit = "vehicles"
    threshold = _ANY

    def __init__(self) -> None:
        self._first: dict[str, object] | None = None
        self._partners: list[str] = []
        self._previous: dict[str, tuple[np.ndarray, float]] = {}
        self._touching: set[str] = set()  # ids overlapping the victim at the previous step
        self._step_partner = ""

    def _passed_through(self, world, ctx: StepContext, victim_id: str,
                        radius: np.ndarray, overlapping: set[int]) -> dict[int, float]:
        """``{k: u}`` over ``ctx.near``: boxes that overlapped only between the previous
        step and this one, first at the fraction ``u`` of the step."""
        found: dict[int, float] = {}
        if victim_id not in self._previous:
            return found
        before = self._previous[victim_id]
        after = (world.xy[ctx.victim], float(world.yaw[ctx.victim]))
        # counted at the previous step (one contact, not a second one) or new: not swept
        ks = [k for k, row in enumerate(ctx.near) if k not in overlapping
              and world.ids[row] in self._previous and world.ids[row] not in self._touching]
        if not ks:
            return found
        rows = ctx.near[ks]
        rel_before = np.array([self._previous[world.ids[row]][0] for row in rows]) - before[0]
        motion = (world.xy[rows] - after[0]) - rel_before
        u = np.minimum(np.maximum(
            -(rel_before * motion).sum(-1) / np.maximum((motion**2).sum(-1), 1e-12), 0.0), 1.0)
        closest = np.hypot(*(rel_before + u[:, None] * motion).T)
        meet = closest < radius[rows] + radius[ctx.victim]  # the circumscribed circles meet
        for k, row in zip(np.array(ks)[meet], rows[meet], strict=True):
            other = world.ids[row]
            sizes = (float(world.length[ctx.victim]), float(world.width[ctx.victim]),
                     float(world.length[row]), float(world.width[row]))
            first = swept_overlap(before, after, self._previous[other],
                                  (world.xy[row], float(world.yaw[row])), sizes)
            if first is not None:
                found[int(k)] = first
        return found

    def _relative_at(self, world, ctx: StepContext, k: int, u: float,
                     victim_id: str) -> tuple[float, float]:
        """(lon, lat) m of neighbour ``k`` in the victim's frame at the fraction ``u`` of
        the last step (both moved linearly)."""
        row = ctx.near[k]
        (v0, vyaw0), (o0, _) = self._previous[victim_id], self._previous[world.ids[row]]
        victim_xy = v0 + u * (world.xy[ctx.victim] - v0)
        yaw = vyaw0 + u * wrap_angle(world.yaw[ctx.victim] - vyaw0)
        rel = o0 + u * (world.xy[row] - o0) - victim_xy
        return (float(rel[0] * np.cos(yaw) + rel[1] * np.sin(yaw)),
                float(-rel[0] * np.sin(yaw) + rel[1] * np.cos(yaw)))

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        world = inp.world
        # Only boxes whose circumscribed circles meet can overlap.
        radius = 0.5 * np.hypot(world.length, world.width)
        close = np.flatnonzero(
            np.hypot(ctx.lon, ctx.lat) < radius[ctx.near] + radius[ctx.victim]
        )
        if len(close):
            close = close[boxes_overlap(ctx.victim_box[None], ctx.near_boxes[close])]
        swept = self._passed_through(world, ctx, inp.victim_id, radius, set(close.tolist()))
        hits = [*close.tolist(), *swept]
        self._step_partner = world.ids[ctx.near[hits[0]]] if hits else ""
        for k in hits:
            other = world.ids[ctx.near[k]]
            if other in self._partners:
                continue
            self._partners.append(other)
            if self._first is None:
                row = ctx.near[k]
                rel = _velocity(world.speed[row], world.yaw[row]) - _velocity(
                    world.speed[ctx.victim], world.yaw[ctx.victim]
                )
                reach = (
                    0.5 * float(world.length[row] + world.length[ctx.victim]),
                    0.5 * float(world.width[row] + world.width[ctx.victim]),
                )
                lon, lat = float(ctx.lon[k]), float(ctx.lat[k])
                if k in swept:  # where it was when the boxes met, not where it is now
                    lon, lat = self._relative_at(world, ctx, k, swept[k], inp.victim_id)
                kind, at_fault = collision_class(
                    lon, lat, reach, float(world.speed[row]), inp.victim_lane_changing,
                )
                self._first = {
                    "other": other, "time": float(ctx.time),
                    "relative_speed": float(np.hypot(*rel)), "class": kind, "at_fault": at_fault,
                }
        self._previous = {world.ids[row]: (world.xy[row].copy(), float(world.yaw[row]))
                          for row in (*ctx.near, ctx.victim)}
        self._touching = {world.ids[ctx.near[k]] for k in close}
        return float(len(hits)), True

    def event_text(self, value: float) -> str:
        first = self._first or {}
        return (
            f"collision victim<->{first.get('other')} at {first.get('relative_speed', 0.0):.1f} m/s"
            f" ({first.get('class')})"
        )

    def details(self) -> dict[str, object]:
        return {"first": self._first, "partners": list(self._partners)}

    def partner(self, inp: MetricInput) -> str:
        return self._step_partner

    def because(self, inp: MetricInput) -> str:
        return inp.victim_command_partner


class SumoCollision(Metric):
    """1 when SUMO's collision list names the victim this step (cross-check)."""

    name = "collision_sumo"
    unit = "flag"
    threshold = Threshold(">=", 1.0, "SUMO's collision list names the victim")

    def __init__(self) -> None:
        self._partners: list[str] = []
        self._step_partner = ""

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        self._step_partner = ""
        for collider, victim in inp.world.sumo_collisions:
            if inp.victim_id in (collider, victim):
                other = victim if collider == inp.victim_id else collider
                self._step_partner = self._step_partner or other
                if other not in self._partners:
                    self._partners.append(other)
        return float(bool(self._step_partner)), True

    def partner(self, inp: MetricInput) -> str:
        return self._step_partner

    def because(self, inp: MetricInput) -> str:
        return inp.victim_command_partner

    def event_text(self, value: float) -> str:
        return f"SUMO collision victim<->{self._partners[-1] if self._partners else '?'}"

    def details(self) -> dict[str, object]:
        return {"partners": list(self._partners)}
