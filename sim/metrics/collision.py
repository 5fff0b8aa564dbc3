"""Collision of the victim: our oriented-box overlap, and SUMO's own list beside it.

At-fault classes follow nuPlan's no-at-fault-collision metric: the victim is
at fault when it hits something in front, hits a stopped vehicle, or hits
something laterally while changing lanes; being hit from behind is not its
fault. Severity is the norm of the relative velocity (m/s).
"""

from __future__ import annotations

import numpy as np

from sim.metrics.base import Metric, MetricInput, Threshold
from sim.metrics.boxes import boxes_overlap
from sim.metrics.context import StepContext

STOPPED_SPEED = 0.05  # m/s, below which the other vehicle counts as a stopped track
_ANY = Threshold(">=", 1.0, "any overlap (DESIGN.md)")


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


class Collision(Metric):
    """Number of vehicles whose box overlaps the victim's box (fires at 1)."""

    name = "collision"
    unit = "vehicles"
    threshold = _ANY

    def __init__(self) -> None:
        self._first: dict[str, object] | None = None
        self._partners: list[str] = []

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        world = inp.world
        # Only boxes whose circumscribed circles meet can overlap.
        radius = 0.5 * np.hypot(world.length, world.width)
        close = np.flatnonzero(
            np.hypot(ctx.lon, ctx.lat) < radius[ctx.near] + radius[ctx.victim]
        )
        if len(close):
            close = close[boxes_overlap(ctx.victim_box[None], ctx.near_boxes[close])]
        hits = close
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
                kind, at_fault = collision_class(
                    float(ctx.lon[k]), float(ctx.lat[k]), reach, float(world.speed[row]),
                    inp.victim_lane_changing,
                )
                self._first = {
                    "other": other, "time": float(ctx.time),
                    "relative_speed": float(np.hypot(*rel)), "class": kind, "at_fault": at_fault,
                }
        return float(len(hits)), True

    def event_text(self, value: float) -> str:
        first = self._first or {}
        return (
            f"collision victim<->{first.get('other')} at {first.get('relative_speed', 0.0):.1f} m/s"
            f" ({first.get('class')})"
        )

    def details(self) -> dict[str, object]:
        return {"first": self._first, "partners": list(self._partners)}


class SumoCollision(Metric):
    """1 when SUMO's collision list names the victim this step (cross-check)."""

    name = "collision_sumo"
    unit = "flag"
    threshold = _ANY

    def __init__(self) -> None:
        self._partners: list[str] = []

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        hit = False
        for collider, victim in inp.world.sumo_collisions:
            if inp.victim_id in (collider, victim):
                hit = True
                other = victim if collider == inp.victim_id else collider
                if other not in self._partners:
                    self._partners.append(other)
        return float(hit), True

    def event_text(self, value: float) -> str:
        return f"SUMO collision victim<->{self._partners[-1] if self._partners else '?'}"

    def details(self) -> dict[str, object]:
        return {"partners": list(self._partners)}
