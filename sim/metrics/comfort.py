"""Abrupt reactions of the victim: longitudinal jerk, lateral acceleration, yaw rate.

All from the victim's own state over steps, each smoothed by a 0.5 s causal
moving average, reported as magnitudes. Bounds are nuPlan's comfort bounds:
jerk 4.13 m/s^3, lateral acceleration 4.89 m/s^2, yaw rate 0.95 rad/s.
"""

from __future__ import annotations

import numpy as np

from sim.metrics.base import Metric, Threshold
from sim.metrics.context import StepContext, wrap_angle
from sim.metrics.inputs import MetricInput
from sim.metrics.smoothing import MovingAverage


class LonJerk(Metric):
    """|d/dt of the smoothed longitudinal acceleration|, m/s^3."""

    name = "lon_jerk"
    unit = "m/s^3"
    threshold = Threshold(">", 4.13, "nuPlan ego_jerk comfort bound")

    def __init__(self) -> None:
        self._average: MovingAverage | None = None
        self._previous: float | None = None

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        if self._average is None:
            self._average = MovingAverage(inp.dt)
        accel = self._average.push(float(inp.world.accel[ctx.victim]))
        previous, self._previous = self._previous, accel if self._average.ready else None
        if previous is None or self._previous is None:
            return np.nan, False
        return abs(accel - previous) / inp.dt, True


class _YawRateBased(Metric):
    """Shared state: smoothed yaw rate (rad/s) from consecutive victim headings."""

    def __init__(self) -> None:
        self._average: MovingAverage | None = None
        self._previous_yaw: float | None = None

    def _yaw_rate(self, inp: MetricInput, ctx: StepContext) -> float | None:
        if self._average is None:
            self._average = MovingAverage(inp.dt)
        yaw = float(inp.world.yaw[ctx.victim])
        previous, self._previous_yaw = self._previous_yaw, yaw
        if previous is None:
            return None
        rate = self._average.push(float(wrap_angle(yaw - previous)) / inp.dt)
        return rate if self._average.ready else None


class YawRate(_YawRateBased):
    """|smoothed yaw rate|, rad/s."""

    name = "yaw_rate"
    unit = "rad/s"
    threshold = Threshold(">", 0.95, "nuPlan ego_yaw_rate comfort bound")

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        rate = self._yaw_rate(inp, ctx)
        return (np.nan, False) if rate is None else (abs(rate), True)


class LatAcc(_YawRateBased):
    """|speed x smoothed yaw rate|, m/s^2 (centripetal acceleration)."""

    name = "lat_acc"
    unit = "m/s^2"
    threshold = Threshold(">", 4.89, "nuPlan ego_lat_acceleration comfort bound")

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        rate = self._yaw_rate(inp, ctx)
        if rate is None:
            return np.nan, False
        return abs(float(inp.world.speed[ctx.victim]) * rate), True
