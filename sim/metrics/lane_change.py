"""Unsafe lane change: low TTC to the new leader or follower around a lane change.

Measured while the victim executes a lane change and for
:data:`POST_CHANGE_WINDOW` seconds after its lane index changes on the same
edge. Value: the smaller of the victim's projected box TTC to the leader in
its corridor and the follower's TTC to the victim (s). Valid in that window
when a conflict exists. Unsafe at <= 0.95 s (nuPlan TTC bound).
"""

from __future__ import annotations

import numpy as np

from sim.metrics.base import Metric
from sim.metrics.context import StepContext, follower, leader, ttc_between
from sim.metrics.inputs import MetricInput
from sim.metrics.ttc import TTC_UNSAFE

POST_CHANGE_WINDOW = 1.0  # s


def edge_of(lane_id: str) -> str:
    """SUMO edge id of a lane id (``edge_index``)."""
    return lane_id.rsplit("_", 1)[0]


def is_lane_change(previous: str, lane: str) -> bool:
    """Whether moving from lane ``previous`` to ``lane`` changes lanes on one normal edge.

    Internal (junction) lanes, whose ids start with ``:``, never count.
    """
    if not previous or not lane or lane == previous or ":" in (previous[0], lane[0]):
        return False
    return edge_of(lane) == edge_of(previous)


class UnsafeLaneChange(Metric):
    """Min TTC to the new leader / follower during and after a lane change, s."""

    name = "unsafe_lane_change"
    unit = "s"
    threshold = TTC_UNSAFE

    def __init__(self) -> None:
        self._lane: str | None = None
        self._changed_at = -np.inf
        self._changes = 0
        self._step_partner = ""

    def partner(self, inp: MetricInput) -> str:
        return self._step_partner

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        lane = inp.world.lane_id[ctx.victim]
        if self._lane is not None and is_lane_change(self._lane, lane):
            self._changed_at = ctx.time
            self._changes += 1
        if lane:
            self._lane = lane
        in_window = inp.victim_lane_changing or ctx.time - self._changed_at <= POST_CHANGE_WINDOW
        if not in_window:
            return np.nan, False
        ttc = []
        ahead, behind = leader(inp, ctx), follower(inp, ctx)
        if ahead is not None:
            ttc.append((ttc_between(inp, ctx, ctx.victim, ctx.near[[ahead]])[0], ahead))
        if behind is not None:
            ttc.append((ttc_between(inp, ctx, int(ctx.near[behind]), np.array([ctx.victim]))[0],
                        behind))
        value, k = min(ttc, default=(np.inf, None))
        self._step_partner = inp.world.ids[ctx.near[k]] if k is not None else ""
        return (float(value), True) if np.isfinite(value) else (np.nan, False)

    def event_text(self, value: float) -> str:
        return f"unsafe lane change, TTC {value:.2f} s"

    def details(self) -> dict[str, object]:
        return {"lane_changes": self._changes}
