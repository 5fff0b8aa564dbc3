"""The victim: a prediction-aware planner on top of a trajectory predictor.

Every 0.5 s (a prediction tick) the victim predicts each neighbour's next F
positions. A neighbour becomes an *intruder* when its predicted motion
(interpolated to :data:`CONFLICT_DT`) enters the victim's *corridor* (its path
ahead along its route, half-width = lane width / 2 + the neighbour's half
width) *where and when the victim would be there* at its current speed: within
a safe following distance ahead of the victim's predicted position, or beside
it (cross traffic facing a red light it can still stop at is trusted to stop).
Every simulation step the victim follows, with the IDM car-following law
(Treiber et al. 2000), the closest of: its current leader in the corridor,
every intruder (projected onto the corridor at its current position, moving
with its speed along the path), and a red light. For intruders and red lights
it brakes no harder than the constant deceleration that stops the closing in
time, or ``comfort_decel`` if that is more (IDM over-brakes at small gaps; a
predicted intrusion is not yet a fact); it crosses a light that turned red or
yellow too late to stop at :data:`YELLOW_STOP_DECEL`. It keeps to the lane's speed
limit and to SUMO's speed through the next junction, and slows down (constant
deceleration) before any part of its path ahead whose curvature asks for more
than :data:`COMFORT_LAT_ACCEL` at its speed. When the deceleration needed to
stop behind any obstacle exceeds :data:`EMERGENCY_THRESHOLD` it brakes with its
emergency deceleration. Changes of the commanded acceleration are
jerk-limited: releasing the brake at :data:`MAX_RELEASE_JERK`, speeding up at
:data:`MAX_RISE_JERK`, comfortable braking at
:data:`MAX_COMFORT_JERK`; braking is immediate when the situation is urgent
(a constant deceleration beyond the comfortable one is needed, or the leader or
red light is closer than the safe gap ``min_gap + time_headway * speed``). It changes
lanes only when its route demands it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from predictors.base import Predictor
from sim.history import AgentHistory
from sim.path import PathFrame
from sim.scenario import VictimConfig
from sim.state import WorldState

EMERGENCY_THRESHOLD = 4.5
"""m/s^2: needed deceleration beyond which the victim brakes at its emergency rate
(SUMO's default passenger-car deceleration, see DESIGN.md)."""
MAX_RISE_JERK = 2.0
"""m/s^3: a positive commanded acceleration rises at most this fast (speeding up is
smooth); it may fall at once (braking is never delayed)."""
MAX_RELEASE_JERK = 3.5
"""m/s^3: a braking command eases off at most this fast: quickly (at 2 m/s^3 an
emergency stop took 3 s to release and the victim kept braking on a free road), and
still below nuPlan's 4.13 m/s^3 comfort bound."""
MAX_COMFORT_JERK = 3.0
"""m/s^3: the commanded acceleration falls at most this fast while braking is not urgent
(below nuPlan's 4.13 m/s^3 comfort bound)."""
COMFORT_LAT_ACCEL = 2.5
"""m/s^2, lateral acceleration the victim accepts in a curve."""
CURVE_WINDOW = 6.0
"""m, the length over which the path's curvature is measured (about a car's length)."""
CURVE_SAMPLE = 1.0
"""m between the points of the path ahead whose curvature the victim checks."""
YELLOW_STOP_DECEL = 3.4
"""m/s^2: a light turning yellow or red that would need more to stop at is crossed (the
deceleration of ITE's yellow-interval formula, 11.2 ft/s^2)."""
CURVE_REACTION = 1.0
"""s: a curve closer than this many seconds at the current speed (or under the car) is
reached over this time, so a small excess speed in a curve is corrected gently."""
SECTION_MARGIN = 20.0
"""m of path kept behind the victim and beyond ``lookahead`` for its checks (longer than
any vehicle); projections onto that section only are cheap on long routes."""
CONFLICT_DT = 0.1
"""s, predictions are interpolated to this step for the time-consistent intrusion check."""
LANE_CHANGE_DURATION = 3.0
"""s, duration of a route-forced lane change."""


@dataclass(frozen=True)
class Command:
    """One step's command.

    Attributes:
        accel: m/s^2 asked for this step.
        speed: m/s the victim has after the step.
        lane_change: -1/0/+1 lanes to change now (left +).
        reason: what limited the acceleration: ``free``, ``leader``, ``intruder``,
            ``red_light``, ``turn`` (slowing for the next junction), or ``emergency``
            when emergency braking.
    """

    accel: float
    speed: float
    lane_change: int
    reason: str


@dataclass(frozen=True)
class Obstacle:
    """Something to follow: bumper gap (m) and speed along the path (m/s)."""

    gap: float
    speed: float
    kind: str


@dataclass(frozen=True)
class RoadAhead:
    """What the network says about the victim's road ahead (read from SUMO each step).

    Attributes:
        red_light: m to the next red or yellow light, None when there is none.
        lane_change_needed: lanes to move (left +) to stay on a lane of the route.
        speed_limit: m/s on the current lane.
        turn: (m to the next junction, m/s SUMO allows through it), None when none is ahead.
    """

    red_light: float | None = None
    lane_change_needed: int = 0
    speed_limit: float = math.inf
    turn: tuple[float, float] | None = None


def idm_accel(config: VictimConfig, speed: float, obstacle: Obstacle | None,
              desired: float | None = None) -> float:
    """IDM acceleration, m/s^2, toward ``desired`` (default ``desired_speed``), behind ``obstacle``.

    An obstacle with negative speed along the path (oncoming, crossing) counts as standing.
    Above the desired speed the free-road term is the improved IDM's, which slows down at
    most at ``comfort_decel`` (IDM's ``1 - (v / v0)^4`` asks for -35 m/s^2 at twice v0:
    a victim departing or taken over faster than its desired speed, or entering a slower
    road, braked at its emergency rate on an empty road).
    """
    desired = config.desired_speed if desired is None else max(desired, 0.1)
    if speed <= desired:
        free = config.max_accel * (1.0 - (speed / desired) ** 4)
    else:  # IIDM (Treiber & Kesting 2013): at most comfort_decel above the desired speed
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
    return free - config.max_accel * (desired_gap / max(obstacle.gap, 0.1)) ** 2


def needed_decel(speed: float, obstacle: Obstacle) -> float:
    """Constant deceleration (m/s^2, positive) that stops the closing before the gap closes.

    An obstacle coming toward the victim (negative speed along the path) counts as
    standing: braking can only stop the victim, not undo the other's motion.
    """
    dv = speed - max(obstacle.speed, 0.0)
    if dv <= 0:
        return 0.0
    return dv * dv / (2.0 * max(obstacle.gap, 0.1))


class Victim:
    """Planner state of one victim vehicle."""

    def __init__(self, vehicle_id: str, config: VictimConfig, predictor: Predictor,
                 step_length: float) -> None:
        self.id, self.config, self.predictor = vehicle_id, config, predictor
        self.step_length = step_length
        self.predictions: dict[str, np.ndarray] = {}
        """Last tick's predictions: neighbour id -> ``(F, 2)`` metres."""
        self.intruders: tuple[str, ...] = ()
        self.lane_change_until = -math.inf
        self.lane_width = 3.2
        self.last_accel = 0.0
        """m, width of the victim's current lane (the episode updates it)."""

    def lane_changing(self, time: float) -> bool:
        return time < self.lane_change_until

    def corridor_half_width(self, neighbour_width: float) -> float:
        """m: half the victim's lane width plus half the neighbour's width."""
        return 0.5 * self.lane_width + 0.5 * neighbour_width

    def lookahead(self, speed: float) -> float:
        """m of path ahead the victim checks at ``speed`` m/s: ``lookahead``, or farther when
        it needs more to stop comfortably behind a standing obstacle (``speed^2 / (2
        comfort_decel)`` plus the safe gap; at 25 m/s a 60 m look saw a stopped car too late
        and braked at its emergency rate)."""
        c = self.config
        stopping = speed**2 / (2.0 * c.comfort_decel) + c.min_gap + c.time_headway * speed
        return max(c.lookahead, stopping)

    def _section(self, world: WorldState, path: PathFrame) -> PathFrame:
        """The part of ``path`` the victim's checks look at (:data:`SECTION_MARGIN`)."""
        me = world.index(self.id)
        s_me = float(path.to_frame(world.xy[me])[0, 0])
        ahead = self.lookahead(float(world.speed[me]))
        return path.section(s_me - SECTION_MARGIN, s_me + ahead + SECTION_MARGIN)

    def predict(self, history: AgentHistory, world: WorldState, path: PathFrame,
                stopping_at_red: frozenset[str] = frozenset()) -> None:
        """Prediction tick: predict neighbours and find the intruders (see the module doc).

        Neighbours in ``stopping_at_red`` (they face a red light they can still stop at)
        are trusted to stop and are never intruders.
        """
        tensor, mask, ids = history.build(self.id)
        with torch.no_grad():
            future = self.predictor.predict(tensor, mask)[0].double().numpy()
        self.predictions = {vid: future[a] for a, vid in enumerate(ids) if vid != self.id}
        path = self._section(world, path)
        me = world.index(self.id)
        s_me = path.to_frame(world.xy[me])[0, 0]
        speed = float(world.speed[me])
        horizon = self.predictor.F * self.predictor.dt
        times = np.arange(1, round(horizon / CONFLICT_DT) + 1) * CONFLICT_DT
        s_me_future = s_me + speed * times
        ahead_gap = self.config.min_gap + self.config.time_headway * speed
        intruders = []
        for vid, points in self.predictions.items():
            if vid in stopping_at_red:
                continue
            i = world.index(vid)
            track = np.concatenate([world.xy[i][None], points])
            knots = np.arange(len(track)) * self.predictor.dt
            xy = np.stack([np.interp(times, knots, track[:, c]) for c in (0, 1)], axis=1)
            sd = path.to_frame(xy)
            half_lengths = 0.5 * (world.length[me] + world.length[i])
            offset = sd[:, 0] - s_me_future
            conflict = ((np.abs(sd[:, 1]) < self.corridor_half_width(world.width[i]))
                        & (offset > -half_lengths) & (offset < half_lengths + ahead_gap)
                        & (sd[:, 0] < s_me + self.lookahead(speed)))
            if conflict.any():
                intruders.append(vid)
        self.intruders = tuple(intruders)

    def _obstacles(self, world: WorldState, path: PathFrame, red_light: float | None
                   ) -> list[Obstacle]:
        me = world.index(self.id)
        ahead = self.lookahead(float(world.speed[me]))
        near = np.linalg.norm(world.xy - world.xy[me], axis=1) < ahead + SECTION_MARGIN
        others = [i for i in np.flatnonzero(near) if i != me]
        sd_me = path.to_frame(world.xy[me])[0]
        obstacles = []
        if others:
            sd = path.to_frame(world.xy[others])
            _, heading = path.to_xy(sd)
            for k, i in enumerate(others):
                s, d = sd[k]
                gap = s - sd_me[0] - 0.5 * (world.length[me] + world.length[i])
                in_lane = abs(d) < self.corridor_half_width(world.width[i])
                intruder = world.ids[i] in self.intruders
                if not (in_lane or intruder) or s <= sd_me[0] or gap > ahead:
                    continue
                along = world.speed[i] * math.cos(world.yaw[i] - heading[k])
                obstacles.append(Obstacle(gap, along, "leader" if in_lane else "intruder"))
        if red_light is not None and red_light >= 0:
            obstacles.append(Obstacle(red_light, 0.0, "red_light"))
        return obstacles

    def curve_accel(self, world: WorldState, path: PathFrame, speed: float) -> float:
        """m/s^2, the most the victim may accelerate for the curves of its path.

        The comfortable curve speed (lateral :data:`COMFORT_LAT_ACCEL`) of every point from
        the victim's rear to :meth:`lookahead` ahead of its front bounds the speed: a point
        farther than :data:`CURVE_REACTION` s ahead whose curve speed is below ``speed``
        asks for the constant deceleration that reaches it there; a nearer one (or one
        under the car) bounds the acceleration to reach its curve speed in that time,
        so the victim neither overshoots in a curve nor brakes hard in it. Very large
        where the road is straight.
        """
        me = world.index(self.id)
        half = 0.5 * float(world.length[me])
        s_front = path.to_frame(world.xy[me])[0, 0] + half
        s = np.arange(s_front - 2.0 * half, s_front + self.lookahead(speed), CURVE_SAMPLE)
        limit_sq = COMFORT_LAT_ACCEL / np.maximum(path.curvature(s, CURVE_WINDOW), 1e-9)
        reach = max(CURVE_REACTION * speed, 1.0)
        near = s - s_front <= reach
        bound = np.where(near | (limit_sq < speed**2),
                         (limit_sq - speed**2) / (2.0 * np.maximum(s - s_front, reach)), math.inf)
        return float(np.min(bound))

    def command(self, world: WorldState, path: PathFrame, road: RoadAhead) -> Command:
        """This step's command from the current snapshot, the road and the last predictions."""
        speed = float(world.speed[world.index(self.id)])
        path = self._section(world, path)
        desired = min(self.config.desired_speed, road.speed_limit)
        accel, reason = idm_accel(self.config, speed, None, desired), "free"
        slow_down = self.curve_accel(world, path, speed)
        if road.turn is not None and speed > road.turn[1]:
            distance, limit = road.turn
            slow_down = min(slow_down, (limit**2 - speed**2) / (2.0 * max(distance, 1.0)))
        if slow_down < accel:
            accel, reason = slow_down, "turn"
        urgent = slow_down < -self.config.comfort_decel
        emergency = False
        safe_gap = self.config.min_gap + self.config.time_headway * speed
        for obstacle in self._obstacles(world, path, road.red_light):
            need = needed_decel(speed, obstacle)
            if obstacle.kind == "red_light" and need > YELLOW_STOP_DECEL:
                continue  # too late to stop comfortably at the yellow: cross
            a = idm_accel(self.config, speed, obstacle, desired)
            if obstacle.kind != "leader":  # IDM over-brakes at small gaps
                a = max(a, -max(self.config.comfort_decel, need))
            if a < accel:
                accel, reason = a, obstacle.kind
            urgent |= need > self.config.comfort_decel or (obstacle.kind != "intruder"
                                                            and obstacle.gap < safe_gap)
            emergency |= obstacle.kind != "red_light" and need > EMERGENCY_THRESHOLD
        if emergency:
            accel, reason = -self.config.emergency_decel, "emergency"
        accel = min(accel, self.last_accel + MAX_RELEASE_JERK * self.step_length,
                    max(self.last_accel, 0.0) + MAX_RISE_JERK * self.step_length)
        if not urgent:
            accel = max(accel, self.last_accel - MAX_COMFORT_JERK * self.step_length)
        accel = float(np.clip(accel, -self.config.emergency_decel, self.config.max_accel))
        new_speed = max(0.0, speed + accel * self.step_length)
        accel = (new_speed - speed) / self.step_length
        self.last_accel = accel
        change = 0
        if road.lane_change_needed and not self.lane_changing(world.time):
            change = int(np.sign(road.lane_change_needed))
            self.lane_change_until = world.time + LANE_CHANGE_DURATION
        return Command(accel, new_speed, change, reason)
