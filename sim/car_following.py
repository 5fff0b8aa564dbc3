"""Car-following laws of the victim's planner: IDM, and ACC with the constant-acceleration
heuristic.

- IDM: Treiber, Hennecke & Helbing, "Congested traffic states in empirical
  observations and microscopic simulations", Phys. Rev. E 62 (2000); above the
  desired speed the free-road term of the improved IDM (Treiber & Kesting, *Traffic
  Flow Dynamics*, 2013, section 11.3.7).
- ACC: Kesting, Treiber & Helbing, "Enhanced intelligent driver model to access the
  impact of driving strategies on traffic capacity", Phil. Trans. R. Soc. A 368
  (2010): IDM blended with the constant-acceleration heuristic (CAH), so a car
  that cuts in close but does not close in is answered with comfortable braking,
  not IDM's panic at small gaps; a real hazard still needs the CAH's deceleration.

All speeds m/s, gaps m (bumper to bumper), accelerations m/s^2.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from sim.scenario import VictimConfig

COOLNESS = 0.99
"""The ACC's coolness factor c (Kesting et al. 2010): 0 is plain IDM, 1 is all CAH."""
MIN_GAP_FOR_LAWS = 0.1
"""m: gaps below this count as this (the laws divide by the gap)."""


@dataclass(frozen=True)
class Obstacle:
    """Something to follow.

    Attributes:
        gap: m, bumper to bumper along the path.
        speed: m/s along the path (negative: coming toward the victim).
        kind: ``leader``, ``intruder`` (predicted to enter the path), ``red_light`` or
            ``lane_end`` (where a needed lane change must be made by).
        partner: the agent's id, ``red_light`` or ``lane_end``.
        accel: m/s^2 along the path (0 when unknown).
    """

    gap: float
    speed: float
    kind: str
    partner: str = ""
    accel: float = 0.0


def idm_accel(config: VictimConfig, speed: float, obstacle: Obstacle | None,
              desired: float | None = None) -> float:
    """IDM acceleration toward ``desired`` (default ``desired_speed``) behind ``obstacle``.

    An obstacle with negative speed along the path (oncoming, crossing) counts as
    standing. Above the desired speed the free term is the improved IDM's, which
    slows down at most at ``comfort_decel``.
    """
    desired = config.desired_speed if desired is None else max(desired, 0.1)
    if speed <= desired:
        free = config.max_accel * (1.0 - (speed / desired) ** 4)
    else:
        exponent = 4.0 * config.max_accel / config.comfort_decel
        free = -config.comfort_decel * (1.0 - (desired / speed) ** exponent)
    if obstacle is None:
        return free
    dv = speed - max(obstacle.speed, 0.0)
    desired_gap = config.min_gap + max(
        0.0,
        speed * config.time_headway
        + speed * dv / (2.0 * math.sqrt(config.max_accel * config.comfort_decel)),
    )
    return free - config.max_accel * (desired_gap / max(obstacle.gap, MIN_GAP_FOR_LAWS)) ** 2


def cah_accel(config: VictimConfig, speed: float, obstacle: Obstacle) -> float:
    """The constant-acceleration heuristic: the acceleration that just avoids a collision
    if the obstacle kept its acceleration (capped at ``max_accel``) and both kept theirs.
    """
    # one standing or coming toward us counts as standing: its braking is no going away
    lead_accel = min(obstacle.accel, config.max_accel) if obstacle.speed > 0 else 0.0
    lead_speed = max(obstacle.speed, 0.0)
    gap = max(obstacle.gap, MIN_GAP_FOR_LAWS)
    denominator = lead_speed**2 - 2.0 * gap * lead_accel
    if lead_speed * (speed - lead_speed) <= -2.0 * gap * lead_accel and denominator > 1e-9:
        return speed**2 * lead_accel / denominator  # the obstacle stops before we reach it
    closing = max(speed - lead_speed, 0.0)
    return lead_accel - closing**2 / (2.0 * gap)


def acc_accel(config: VictimConfig, speed: float, obstacle: Obstacle | None,
              desired: float | None = None) -> float:
    """ACC acceleration (IDM where IDM is calmer than the CAH, else their blend)."""
    idm = idm_accel(config, speed, obstacle, desired)
    if obstacle is None:
        return idm
    cah = cah_accel(config, speed, obstacle)
    if idm >= cah:
        return idm
    comfort = config.comfort_decel
    return (1.0 - COOLNESS) * idm + COOLNESS * (cah + comfort * math.tanh((idm - cah) / comfort))


def needed_decel(speed: float, obstacle: Obstacle) -> float:
    """Constant deceleration (positive) that stops the closing before the gap closes.

    An obstacle coming toward the victim counts as standing: braking can only stop
    the victim, not undo the other's motion.
    """
    dv = speed - max(obstacle.speed, 0.0)
    if dv <= 0:
        return 0.0
    return dv * dv / (2.0 * max(obstacle.gap, MIN_GAP_FOR_LAWS))
