"""Deceleration rate to avoid a crash of the victim behind its leader.

DRAC = 0.5 * dv^2 / gap (m/s^2), with dv the closing speed along the victim's
heading and gap the bumper-to-bumper distance; 0 when not closing. The
leader is the nearest vehicle ahead in the victim's corridor. Fires above
3.0 m/s^2 (SUMO SSM default DRAC threshold). Valid when a leader exists.
"""

from __future__ import annotations

import numpy as np

from sim.metrics.base import Metric, Threshold
from sim.metrics.context import StepContext, leader
from sim.metrics.inputs import MetricInput

_MIN_GAP = 0.01  # m, gaps below this are treated as this (boxes already touch)


def drac(closing_speed: float, gap: float) -> float:
    """0.5 * closing_speed^2 / gap in m/s^2; 0 when not closing."""
    if closing_speed <= 0:
        return 0.0
    return 0.5 * closing_speed**2 / max(gap, _MIN_GAP)


class DRAC(Metric):
    """DRAC of the victim to its leader, m/s^2."""

    name = "drac"
    unit = "m/s^2"
    threshold = Threshold(">", 3.0, "SUMO SSM device DRAC threshold")

    def __init__(self) -> None:
        self._step_partner = ""

    def partner(self, inp: MetricInput) -> str:
        return self._step_partner

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        k = leader(inp, ctx)
        self._step_partner = inp.world.ids[ctx.near[k]] if k is not None else ""
        if k is None:
            return np.nan, False
        world, row = inp.world, ctx.near[k]
        gap = float(ctx.lon[k]) - 0.5 * float(world.length[ctx.victim] + world.length[row])
        closing = float(world.speed[ctx.victim] - world.speed[row] * np.cos(ctx.rel_yaw[k]))
        return drac(closing, gap), True
