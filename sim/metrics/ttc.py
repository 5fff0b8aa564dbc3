"""Minimum time to collision of the victim with agents ahead of it or crossing it.

Constant-velocity projection of oriented boxes along the directions of
:mod:`sim.metrics.motion`, 0.1 s steps, 3 s horizon. Agents ahead, alongside (their
boxes overlap the victim's along its heading: a side-swipe) or crossing count; agents
behind the victim travelling its way are left out: a projected overlap with them is
the follower's conflict (see :mod:`sim.metrics.rear_end`). Valid only when some
conflict exists within the horizon. Unsafe at <= 0.95 s (nuPlan time-to-collision
bound).
"""

from __future__ import annotations

import numpy as np

from sim.metrics.base import Metric, Threshold
from sim.metrics.context import ALIGNED_YAW, StepContext, ttc_between
from sim.metrics.inputs import MetricInput

TTC_UNSAFE = Threshold("<=", 0.95, "nuPlan time_to_collision_within_bound")
CONFLICT_TTC = 3.0  # s, SUMO SSM conflict threshold, reported as a count


class MinTTC(Metric):
    """Smallest projected TTC (s) to an agent ahead, alongside or crossing."""

    name = "min_ttc"
    unit = "s"
    threshold = TTC_UNSAFE

    def __init__(self) -> None:
        self._conflict_steps = 0
        self._step_partner = ""

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        world = inp.world
        alongside = np.abs(ctx.lon) < (world.length[ctx.victim] + world.length[ctx.near]) / 2
        considered = (ctx.lon > 0) | alongside | (np.abs(ctx.rel_yaw) > ALIGNED_YAW)
        rows = ctx.near[considered]
        ttc = ttc_between(inp, ctx, ctx.victim, rows)
        value = float(ttc.min()) if len(ttc) else np.inf
        self._step_partner = world.ids[rows[int(np.argmin(ttc))]] if np.isfinite(value) else ""
        if not np.isfinite(value):
            return np.nan, False
        self._conflict_steps += value < CONFLICT_TTC
        return value, True

    def event_text(self, value: float) -> str:
        return f"min TTC {value:.2f} s"

    def details(self) -> dict[str, object]:
        return {"conflict_steps": int(self._conflict_steps), "conflict_ttc_s": CONFLICT_TTC}

    def partner(self, inp: MetricInput) -> str:
        return self._step_partner

    def because(self, inp: MetricInput) -> str:
        return inp.victim_command_partner
