"""Hard and emergency braking of the victim from its smoothed acceleration.

The victim's longitudinal acceleration (m/s^2, from the world snapshot) is
smoothed with a 0.5 s causal moving average. Hard braking: below
-4.05 m/s^2 (nuPlan comfort bound on longitudinal acceleration). Emergency
braking: beyond the vehicle type's comfortable deceleration, 4.5 m/s^2 (SUMO's
passenger-car default ``decel``). The partner is what the strongest braking command
of the window answered to.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from sim.metrics.base import Metric, Threshold
from sim.metrics.context import StepContext
from sim.metrics.inputs import MetricInput
from sim.metrics.smoothing import SMOOTHING_WINDOW, MovingAverage


class _SmoothedAccel(Metric):
    unit = "m/s^2"

    def __init__(self) -> None:
        self._average: MovingAverage | None = None
        self._commands: deque[tuple[float, str]] = deque()

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        if self._average is None:
            self._average = MovingAverage(inp.dt)
            self._commands = deque(maxlen=max(1, round(SMOOTHING_WINDOW / inp.dt)))
        self._commands.append((inp.victim_command_accel, inp.victim_command_partner))
        value = self._average.push(float(inp.world.accel[ctx.victim]))
        return (value, True) if self._average.ready else (np.nan, False)

    def partner(self, inp: MetricInput) -> str:
        return min(self._commands, key=lambda command: command[0])[1] if self._commands else ""


class HardBraking(_SmoothedAccel):
    """Smoothed acceleration, fires below -4.05 m/s^2."""

    name = "hard_braking"
    threshold = Threshold("<", -4.05, "nuPlan ego_lon_acceleration comfort bound")

    def event_text(self, value: float) -> str:
        return f"hard braking {value:.1f} m/s^2"


class EmergencyBraking(_SmoothedAccel):
    """Smoothed acceleration, fires below -4.5 m/s^2."""

    name = "emergency_braking"
    threshold = Threshold("<", -4.5, "SUMO passenger vClass default decel 4.5 m/s^2")

    def event_text(self, value: float) -> str:
        return f"emergency braking {value:.1f} m/s^2"
