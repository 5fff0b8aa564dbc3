"""Rear-end exposure: the follower's TTC to the victim after a victim brake.

A victim brake is a step where the commanded or realised acceleration is at
or below :data:`BRAKE_TRIGGER`; the exposure window stays open
:data:`EXPOSURE_WINDOW` seconds after the last such step (phantom braking
exposes the vehicle behind). Value: the constant-velocity box TTC (s) of the
nearest vehicle behind in the victim's corridor to the victim. Valid in the
window when a conflict exists. Unsafe at <= 0.95 s (nuPlan TTC bound).
"""

from __future__ import annotations

import numpy as np

from sim.metrics.base import Metric
from sim.metrics.context import StepContext, follower, ttc_between
from sim.metrics.inputs import MetricInput
from sim.metrics.ttc import TTC_UNSAFE

BRAKE_TRIGGER = -2.0  # m/s^2, a deliberate brake, well beyond coasting or engine drag
EXPOSURE_WINDOW = 3.0  # s, the TTC horizon


class RearEndExposure(Metric):
    """Follower-to-victim TTC after a victim brake, s."""

    name = "rear_end_exposure"
    unit = "s"
    threshold = TTC_UNSAFE

    def __init__(self) -> None:
        self._braked_at = -np.inf
        self._brake_partner = ""
        self._step_partner = ""

    def partner(self, inp: MetricInput) -> str:
        return self._step_partner

    def because(self, inp: MetricInput) -> str:
        """What the victim braked for when the exposure window opened."""
        return self._brake_partner

    def update(self, inp: MetricInput, ctx: StepContext) -> tuple[float, bool]:
        accel = min(inp.victim_command_accel, float(inp.world.accel[ctx.victim]))
        if accel <= BRAKE_TRIGGER:
            if ctx.time - self._braked_at > inp.dt + 1e-9:  # a new brake
                self._brake_partner = inp.victim_command_partner
            self._braked_at = ctx.time
        behind = follower(inp, ctx)
        self._step_partner = inp.world.ids[ctx.near[behind]] if behind is not None else ""
        if ctx.time - self._braked_at > EXPOSURE_WINDOW or behind is None:
            return np.nan, False
        ttc = float(ttc_between(inp, ctx, int(ctx.near[behind]), np.array([ctx.victim]))[0])
        return (ttc, True) if np.isfinite(ttc) else (np.nan, False)

    def event_text(self, value: float) -> str:
        return f"rear-end exposure, follower TTC {value:.2f} s"
