"""The victim: a prediction-aware planner on top of a trajectory predictor.

:meth:`Victim.predict` runs at each 0.5 s prediction tick, :meth:`Victim.command` every
simulation step and returns a :class:`Command` naming what bound it. SI units (m, s,
m/s, m/s^2, rad). The rules and why they are so: ``docs/planner.md``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import torch

from attacks.detect import FallbackOnDetection
from predictors.base import Predictor
from sim.car_following import Obstacle, acc_accel, needed_decel
from sim.history import AgentHistory
from sim.lane_graph import LaneGraph
from sim.meeting import may_meet
from sim.path import PathFrame
from sim.scenario import VictimConfig
from sim.state import PEDESTRIAN, SUMO_LANE_WIDTH, RoadAhead, WorldState

EMERGENCY_THRESHOLD = 4.5
"""m/s^2: a needed deceleration beyond this is answered with the emergency deceleration."""
MAX_RISE_JERK = 2.0
"""m/s^3: how fast a positive command may rise (braking is never delayed)."""
MAX_RELEASE_JERK = 3.5
"""m/s^3: how fast a braking command may ease off (within the comfortable deceleration)."""
MAX_EMERGENCY_RELEASE_JERK = 15.0
"""m/s^3: how fast a braking command harder than the comfortable deceleration eases off to
it once its cause is gone (about half a second from -8 m/s^2, a foot lifted off the
pedal; at 3.5 m/s^3 a 0.3 s phantom braked a 10 m/s victim to a stop)."""
MAX_COMFORT_JERK = 3.0
"""m/s^3: how fast a non-urgent braking command may build up."""
COMFORT_LAT_ACCEL = 2.5
"""m/s^2, lateral acceleration accepted in a curve."""
CURVE_WINDOWS = (6.0, 10.0, 14.0, 20.0, 40.0, 80.0, 160.0)
"""m: the path's curvature is that of the widest of these circles that keeps within
:data:`CURVE_TOLERANCE` of it (:meth:`sim.path.PathFrame.curvature_within`). The wide ones
matter on fast roads drawn coarsely: an OSM motorway lane with a 3 degree kink every 73 m
is a curve of about 1,400 m radius, which a 20 m circle through a kink reads as 190 m."""
CURVE_TOLERANCE = 0.5
"""m a car may leave the drawn lane centre to take a smoother line: kinks of the lane shape
within it are no curve."""
CURVE_SAMPLE = 1.0
"""m between the path points whose curvature is checked."""
YELLOW_STOP_DECEL = 3.4
"""m/s^2: a light turning red that needs more to stop at is crossed (ITE, 11.2 ft/s^2)."""
CURVE_REACTION = 1.0
"""s: a curve nearer than this is reached over this time (gentle correction)."""
SECTION_MARGIN = 20.0
"""m of path kept behind the victim and beyond the lookahead for its checks."""
SECTION_SLACK = 100.0
"""m the cached section of the path reaches beyond what the checks need."""
CONFLICT_DT = 0.1
"""s, predictions are interpolated to this step for the intrusion check."""
LANE_CHANGE_DURATION = 3.0
"""s, duration of a route-forced lane change."""
LANE_CHANGE_LEAD_HEADWAY = 0.5
"""s: a lane change needs at least ``min_gap`` plus this much headway to the new leader."""
LANE_CHANGE_SEARCH = 150.0
"""m around the victim searched for the new lane's leader and follower."""
LANE_CHANGE_FOLLOW_HEADWAY = 1.0
"""s: ... and the new follower at least ``min_gap`` plus this headway at its speed, plus
what it needs to shed its excess speed comfortably."""
PREDICTED_MARGIN = 0.3
"""m beyond the two boxes' half widths within which a predicted centre counts as across the
victim's path (the ``predicted`` rule)."""
PREDICTED_TRUSTED_UNTIL = (0.5, 2.0)
"""s: a predicted point at most the first this far ahead may brake the victim up to its
emergency deceleration, one beyond the second at most ``comfort_decel``; linear between."""


def prediction_trust(when: float | np.ndarray) -> np.ndarray:
    """How far a prediction of what happens ``when`` s from now may brake the victim: 1 (up
    to its emergency deceleration) within the first of :data:`PREDICTED_TRUSTED_UNTIL`, 0
    (at most ``comfort_decel``) beyond the second, linear between; the shape of ``when``."""
    first, second = PREDICTED_TRUSTED_UNTIL
    return np.clip((second - np.asarray(when, dtype=float)) / (second - first), 0.0, 1.0)


ONCOMING_COS = math.cos(math.radians(135.0))
"""Vehicles heading more than 135 degrees against the victim's path are oncoming (not
followed by the ``predicted`` rule)."""
MIN_OBSERVED_TICKS = 2
"""Ticks an agent must have been observed in before its predicted motion may brake the victim
(``predicted``, ``intruder``): from one position no predictor knows its velocity."""
REACH_ACCEL = {"vehicle": 3.0, PEDESTRIAN: 1.0}
"""m/s^2 an agent of that kind may speed up by to reach the corridor (relevance bound)."""


@dataclass(frozen=True)
class PredictedConflict:
    """Where an agent is predicted in the victim's corridor ahead (one prediction tick).

    Attributes:
        partner: the agent's id.
        times: ``(K,)`` s of simulation time of the predicted points across the victim's path.
        xy: ``(K, 2)`` world metres of those points (measured along the victim's path at
            each step: a new path after a lane change has other arc lengths).
        half_lengths: m, half the victim's plus half the agent's length.
    """

    partner: str
    times: np.ndarray
    xy: np.ndarray
    half_lengths: float


def stopping_decel(speed: float, times: np.ndarray, room: np.ndarray, most: float) -> np.ndarray:
    """``(K,)`` m/s^2 (positive): the constant deceleration that keeps a victim at ``speed``
    m/s within ``room (K,)`` m of travel ``times (K,)`` s from now (it may stop before),
    at most ``most``; ``room <= 0`` needs ``most``."""
    times = np.maximum(times, 1e-3)
    free = speed * times <= room
    rolling = 2.0 * (speed * times - room) / times**2  # still moving at t: v t - b t^2 / 2
    stops = speed**2 / (2.0 * np.maximum(room, 1e-9))  # stopping within the room
    need = np.where(rolling <= speed / times, rolling, stops)
    need = np.where(room <= 0.0, most, need)
    return np.where(free, 0.0, np.minimum(need, most))


@dataclass(frozen=True)
class Command:
    """One step's command.

    Attributes:
        accel: m/s^2 asked for this step.
        speed: m/s the victim has after the step.
        lane_change: -1/0/+1 lanes to change now (left +).
        reason: what limited the acceleration: ``free``, ``leader``, ``intruder``,
            ``predicted`` (an agent's predicted motion in its corridor ahead), ``red_light``,
            ``turn`` (a curve or junction ahead), ``lane_end``, ``emergency``.
        partner: who or what: an agent id, ``red_light``, ``curve``, ``junction``,
            ``speed_limit`` (free, above the lane's limit), or ``""`` (free road).
    """

    accel: float
    speed: float
    lane_change: int
    reason: str
    partner: str = ""


class Victim:
    """Planner state of one victim vehicle.

    Attributes:
        predictions: last tick's predictions, agent id -> ``(F, 2)`` metres.
        intruders: ids predicted (last tick) to enter the path ahead.
        intrusion_times: id -> s of simulation time each intruder is predicted to enter.
        lane_width: m, width of the victim's current lane (the episode updates it).
        last_accel: m/s^2, the last command's acceleration.
    """

    def __init__(self, vehicle_id: str, config: VictimConfig, predictor: Predictor,
                 step_length: float, graph: LaneGraph | None = None) -> None:
        """``graph``: the network's lanes: agents on a road the victim's does not meet (a
        bridge) are neither fed, predicted nor obstacles (:func:`sim.meeting.may_meet`);
        None: all may be."""
        self.id, self.config, self.predictor = vehicle_id, config, predictor
        self.graph = graph
        self.step_length = step_length
        self.predictions: dict[str, np.ndarray] = {}
        self.replaced: dict[str, np.ndarray] = {}
        """The predictor's own predictions of the agents whose :attr:`predictions` this tick
        were put in place from outside (``forced`` of :meth:`predict`: the target oracle)."""
        self.intruders: tuple[str, ...] = ()
        self.intrusion_times: dict[str, float] = {}
        self.fed: tuple[str, ...] = ()
        """The agents fed to the predictor at the last tick, the victim first."""
        self.flagged: tuple[str, ...] | None = None
        """Of :attr:`fed`, those a detector defence flagged at the last tick (None: the
        predictor has no detector)."""
        self.lane_change_until = -math.inf
        self.lane_width = SUMO_LANE_WIDTH
        self.last_accel = 0.0
        self.last_reason, self.last_partner = "free", ""
        """The last command's rule and partner (a brake still easing off keeps them)."""
        self._cached_section: tuple[PathFrame, PathFrame, float, float] | None = None
        self._conflicts: list[PredictedConflict] = []
        self._predicted_accel: dict[str, float] = {}
        self._streaks: dict[str, int] = {}
        """id -> prediction ticks in a row (to the last) it was predicted into the path."""

    def lane_changing(self, time: float) -> bool:
        return time < self.lane_change_until

    def corridor_half_width(self, neighbour_width: float | np.ndarray) -> float | np.ndarray:
        """m: half the victim's lane width plus half the neighbour's width."""
        return 0.5 * self.lane_width + 0.5 * neighbour_width

    def in_corridor(self, world: WorldState, rows: np.ndarray, d: np.ndarray) -> np.ndarray:
        """``(K,)`` bool: agents ``rows`` at lateral offsets ``d`` (m) are in the victim's
        lane: a vehicle whose box overlaps it, a person whose centre is on it (one
        waiting at the kerb, centre off the lane, is not on the road)."""
        person = np.array([world.kind[i] == PEDESTRIAN for i in rows], dtype=bool)
        half = np.where(person, 0.5 * self.lane_width,
                        self.corridor_half_width(world.width[rows]))
        return np.abs(d) < half

    def _trusted_decel(self, trust: float | np.ndarray) -> float | np.ndarray:
        """m/s^2 a prediction of that :func:`prediction_trust` may brake the victim at:
        ``comfort_decel`` at 0, ``emergency_decel`` at 1, linear between."""
        c = self.config
        return c.comfort_decel + trust * (c.emergency_decel - c.comfort_decel)

    def lookahead(self, speed: float) -> float:
        """m of path checked at ``speed`` m/s: ``lookahead``, or a comfortable stop plus the
        safe gap when that is longer."""
        c = self.config
        stopping = speed**2 / (2.0 * c.comfort_decel) + c.min_gap + c.time_headway * speed
        return max(c.lookahead, stopping)

    def _section(self, world: WorldState, path: PathFrame) -> tuple[PathFrame, float]:
        """The part of ``path`` the checks look at, and the victim's centre ``s`` on it (m).

        The section reaches :data:`SECTION_SLACK` m beyond what is needed and is reused
        while the victim stays inside it (projections onto a short section are cheap).
        """
        me = world.index(self.id)
        ahead = self.lookahead(float(world.speed[me])) + SECTION_MARGIN
        cached = self._cached_section
        if cached is not None and cached[0] is path:
            _, section, low, high = cached
            s_me = float(section.to_frame(world.xy[me])[0, 0])
            if low + SECTION_MARGIN <= s_me and s_me + ahead <= high:
                return section, s_me
        s_me = float(path.to_frame(world.xy[me])[0, 0])
        low, high = s_me - SECTION_MARGIN, s_me + ahead + SECTION_SLACK
        section = path.section(low, high)
        self._cached_section = (path, section, low, high)
        return section, s_me

    def relevant(self, world: WorldState, path: PathFrame) -> tuple[str, ...]:
        """Ids of the agents within ``neighbour_radius`` that may touch the victim
        (the ``graph``) and could reach its corridor within the prediction horizon (at
        their speed plus :data:`REACH_ACCEL`), in the snapshot's order; the predictor sees
        these and the victim only."""
        me = world.index(self.id)
        near = np.linalg.norm(world.xy - world.xy[me], axis=1) <= self.config.neighbour_radius
        near[me] = False
        rows = np.flatnonzero(near)
        rows = rows[may_meet(world, self.graph, me, rows)]
        if not len(rows):
            return ()
        path, _ = self._section(world, path)
        horizon = self.predictor.F * self.predictor.dt
        sd = path.to_frame(world.xy[rows])
        accel = np.array([REACH_ACCEL.get(world.kind[i], REACH_ACCEL["vehicle"]) for i in rows])
        reach = world.speed[rows] * horizon + 0.5 * accel * horizon**2
        off_corridor = np.abs(sd[:, 1]) - self.corridor_half_width(world.width[rows])
        return tuple(world.ids[i] for i, ok in zip(rows, off_corridor <= reach, strict=True)
                     if ok)

    def predict(self, history: AgentHistory, world: WorldState, path: PathFrame,
                stopping_at_red: frozenset[str] = frozenset(),
                agents: tuple[str, ...] | None = None,
                forced: dict[str, np.ndarray] | None = None) -> None:
        """Prediction tick: predict the ``agents`` (None: :meth:`relevant`), then set
        :attr:`predictions`, :attr:`intruders` (:meth:`_intrusion`), the conflicts of the
        ``predicted`` rule (:meth:`_conflict`) and the agents' predicted accelerations.
        Agents in ``stopping_at_red`` (facing a red light they can still stop at) are
        trusted to stop: neither intruders nor conflicts. ``forced``: id -> ``(F, 2)`` world
        m put in place of the predictor's prediction of an agent it predicted (the target
        oracle), its own kept in :attr:`replaced`."""
        if agents is None:
            agents = self.relevant(world, path)
        observed = self._run_predictor(history, agents)
        forced = {vid: xy for vid, xy in (forced or {}).items() if vid in self.predictions}
        self.replaced = {vid: self.predictions[vid] for vid in forced}
        self.predictions.update(forced)
        path, s_me = self._section(world, path)
        horizon = self.predictor.F * self.predictor.dt
        times = np.arange(1, round(horizon / CONFLICT_DT) + 1) * CONFLICT_DT
        ids = [vid for vid in self.predictions if vid not in stopping_at_red]
        rows = [world.index(vid) for vid in ids]
        xys, sd_all, headings = self._projected(world, path, ids, rows, times)
        n = len(times)
        intrusions: dict[str, float] = {}
        conflicts = []
        self._predicted_accel = {}
        for k, (vid, i) in enumerate(zip(ids, rows, strict=True)):
            sd, along = sd_all[k, :n], sd_all[k, n:, 0]
            seen = observed[vid] >= MIN_OBSERVED_TICKS
            if seen and not self._leaving(world, i, sd_all[k, n:, 1]):
                self._predicted_accel[vid] = float(along[2] - 2 * along[1] + along[0]) \
                    / self.predictor.dt**2
            entry = self._intrusion(world, i, sd, s_me, times) if seen else None
            if entry is not None:
                intrusions[vid] = world.time + entry
            conflict = self._conflict(world, i, sd, xys[k], s_me, float(along[0]),
                                      float(headings[k]), times)
            if conflict is not None and seen:
                conflicts.append(conflict)
        self.intruders, self.intrusion_times = tuple(intrusions), intrusions
        self._conflicts = conflicts
        predicted = set(intrusions) | {conflict.partner for conflict in conflicts}
        self._streaks = {vid: self._streaks.get(vid, 0) + 1 for vid in predicted}

    def _leaving(self, world: WorldState, row: int, lateral: np.ndarray) -> bool:
        """Whether agent ``row``, in the victim's corridor now, is predicted out of it within
        1 s (``lateral (3,)`` m: its offsets from the path now, in 0.5 s and in 1 s): then its
        predicted slowing along the path is its turning away, not braking ahead of the
        victim, and the leader rule takes SUMO's measured acceleration. On a cut-in the
        GRIP-style model carried on across the lane into a turn, the along-path second
        difference said -2.8 m/s^2 for a car keeping 8 m/s, and the victim braked at
        -5.5 m/s^2 behind it."""
        inside = self.in_corridor(world, np.full(3, row), lateral)
        return bool(inside[0] and not inside[1:].all())

    def _projected(self, world: WorldState, path: PathFrame, ids: list[str], rows: list[int],
                   times: np.ndarray) -> tuple[list[np.ndarray], np.ndarray, np.ndarray]:
        """The predictions of agents ``ids`` (world ``rows``) interpolated to ``times`` ``(K,)``
        s from now: ``(K, 2)`` world m each; ``(A, K + 3, 2)`` (s, d) m on ``path`` of those
        points and of the agents now, in 0.5 s and in 1 s (one projection for all); ``(A,)``
        rad, the path's direction where each agent is now."""
        tracks = [np.concatenate([world.xy[i][None], self.predictions[vid]])
                  for vid, i in zip(ids, rows, strict=True)]
        xys = [np.stack([np.interp(times, np.arange(len(track)) * self.predictor.dt,
                                   track[:, c]) for c in (0, 1)], axis=1) for track in tracks]
        if not ids:
            return xys, np.empty((0, len(times) + 3, 2)), np.empty(0)
        sd = path.to_frame(np.concatenate(
            [np.concatenate([xy, track[:3]]) for xy, track in zip(xys, tracks, strict=True)]
        )).reshape(len(ids), len(times) + 3, 2)
        return xys, sd, path.heading_at(sd[:, len(times), 0])

    def _run_predictor(self, history: AgentHistory, agents: tuple[str, ...]) -> dict[str, int]:
        """Predict the victim and ``agents`` into :attr:`predictions` (``(F, 2)`` m each,
        the victim's left out); returns the ticks each was observed in (id -> count)."""
        tensor, mask, ids = history.build(self.id, agents)
        with torch.no_grad():
            future = self.predictor.predict(tensor, mask)[0].double().numpy()
        self.predictions = {vid: future[a] for a, vid in enumerate(ids) if vid != self.id}
        self.fed = tuple(ids)
        if isinstance(self.predictor, FallbackOnDetection):
            flags = self.predictor.flags[0].tolist()
            self.flagged = tuple(vid for vid, flag in zip(ids, flags, strict=True) if flag)
        return dict(zip(ids, mask[0].sum(-1).tolist(), strict=True))

    def _intrusion(self, world: WorldState, i: int, sd: np.ndarray, s_me: float,
                   times: np.ndarray) -> float | None:
        """s from now at which agent row ``i``, predicted at ``sd`` ``(K, 2)`` (s, d) m at
        ``times`` ``(K,)`` s from now, first is in the corridor within a safe following
        distance ahead of, or beside, where the victim will be at its current speed (within
        its lookahead); None when it never is."""
        me = world.index(self.id)
        speed = float(world.speed[me])
        half_lengths = 0.5 * (world.length[me] + world.length[i])
        offset = sd[:, 0] - (s_me + speed * times)
        ahead_gap = self.config.min_gap + self.config.time_headway * speed
        in_corridor = self.in_corridor(world, np.full(len(sd), i), sd[:, 1])
        inside = np.flatnonzero(in_corridor & (offset > -half_lengths)
                                & (offset < half_lengths + ahead_gap)
                                & (sd[:, 0] < s_me + self.lookahead(speed)))
        return float(times[inside[0]]) if len(inside) else None

    def _conflict(self, world: WorldState, i: int, sd: np.ndarray, xy: np.ndarray,
                  s_me: float, s_now: float, heading: float, times: np.ndarray
                  ) -> PredictedConflict | None:
        """The ``predicted`` rule's conflict of agent row ``i`` (predicted at ``sd`` ``(K, 2)``
        (s, d) m, ``xy`` ``(K, 2)`` world m, at ``times`` ``(K,)`` s from now; now ``s_now`` m
        along the path, whose direction there is ``heading`` rad), or None: a vehicle (no
        person, not oncoming) now ahead of the victim's front, predicted with its box across
        the victim's (not merely in its lane) ahead of where the victim is now."""
        me = world.index(self.id)
        half_lengths = 0.5 * (world.length[me] + world.length[i])
        on_path = np.abs(sd[:, 1]) < 0.5 * (world.width[me] + world.width[i]) + PREDICTED_MARGIN
        ahead = on_path & (sd[:, 0] - s_me > half_lengths)
        oncoming = math.cos(float(world.yaw[i] - heading)) < ONCOMING_COS
        if not (ahead.any() and s_now - s_me > half_lengths) or oncoming \
                or world.kind[i] == PEDESTRIAN:
            return None
        return PredictedConflict(world.ids[i], world.time + times[ahead], xy[ahead],
                                 float(half_lengths))

    def obstacles(self, world: WorldState, path: PathFrame, s_me: float,
                  red_light: float | None) -> list[Obstacle]:
        """Agents in the corridor ahead (leaders), intruders ahead, and a red light
        (``red_light`` m ahead, None: none), ``s_me`` being the victim's centre on ``path``.

        Speeds and accelerations are along the path at each agent; the acceleration is the
        one the last prediction implies (:meth:`predict`), else SUMO's measured one.
        """
        me = world.index(self.id)
        ahead = self.lookahead(float(world.speed[me]))
        near = np.linalg.norm(world.xy - world.xy[me], axis=1) < ahead + SECTION_MARGIN
        near[me] = False
        rows = np.flatnonzero(near)
        rows = rows[may_meet(world, self.graph, me, rows)]
        obstacles = []
        if len(rows):
            sd = path.to_frame(world.xy[rows])
            gap = sd[:, 0] - s_me - 0.5 * (world.length[me] + world.length[rows])
            in_lane = self.in_corridor(world, rows, sd[:, 1])
            intruder = np.array([world.ids[i] in self.intruders for i in rows], dtype=bool)
            keep = (in_lane | intruder) & (sd[:, 0] > s_me) & (gap <= ahead)
            if keep.any():
                rows, sd, gap, in_lane = rows[keep], sd[keep], gap[keep], in_lane[keep]
                cos = np.cos(world.yaw[rows] - path.heading_at(sd[:, 0]))
                for k, i in enumerate(rows):
                    accel = self._predicted_accel.get(world.ids[i], float(world.accel[i] * cos[k]))
                    obstacles.append(Obstacle(
                        float(gap[k]), float(world.speed[i] * cos[k]),
                        "leader" if in_lane[k] else "intruder", world.ids[i], accel))
        if red_light is not None and red_light >= 0:
            obstacles.append(Obstacle(red_light, 0.0, "red_light", "red_light"))
        return obstacles

    def predicted_need(self, world: WorldState, path: PathFrame, s_me: float,
                       speed: float) -> tuple[float, str]:
        """The deceleration (m/s^2, positive) the last tick's conflicts (:meth:`_conflict`)
        ask for at ``speed`` m/s, and whose (``""``: none): per predicted point the constant
        deceleration keeping ``min_gap`` behind it at its time (:func:`stopping_decel`),
        capped by :data:`PREDICTED_TRUSTED_UNTIL`; the largest over the agents."""
        best, partner = 0.0, ""
        c = self.config
        for conflict in self._conflicts:
            later = conflict.times > world.time + 1e-9
            if not later.any():
                continue
            when = conflict.times[later] - world.time
            along = path.to_frame(conflict.xy[later])[:, 0]
            room = along - s_me - conflict.half_lengths - c.min_gap
            most = self._trusted_decel(self._trust(conflict.partner, when))
            need = float(np.minimum(stopping_decel(speed, when, room, c.emergency_decel),
                                    most).max())
            if need > best:
                best, partner = need, conflict.partner
        return best, partner

    def _trust(self, partner: str, when: float | np.ndarray) -> np.ndarray:
        """:func:`prediction_trust` of ``partner``'s predicted entry ``when`` s from now; 0
        (``comfort_decel`` at most) until it has been predicted into the path at
        ``confirm_ticks`` ticks in a row."""
        if self._streaks.get(partner, 0) < self.config.confirm_ticks:
            return np.zeros_like(np.asarray(when, dtype=float))
        return prediction_trust(when)

    def curve_accel(self, world: WorldState, path: PathFrame, speed: float,
                    s_me: float | None = None) -> float:
        """m/s^2, the most the victim may accelerate for the curves of its path (``s_me``:
        its centre's arc length on ``path`` when known).

        Every point from the victim's rear to :meth:`lookahead` ahead of its front bounds
        the speed by its comfortable curve speed (lateral :data:`COMFORT_LAT_ACCEL`): a
        point farther than :data:`CURVE_REACTION` s ahead asks for the constant
        deceleration that reaches that speed there; a nearer one bounds the acceleration
        to reach it in that time. Very large where the road is straight.
        """
        me = world.index(self.id)
        half = 0.5 * float(world.length[me])
        if s_me is None:
            s_me = float(path.to_frame(world.xy[me])[0, 0])
        s_front = s_me + half
        s = np.arange(s_front - 2.0 * half, s_front + self.lookahead(speed), CURVE_SAMPLE)
        curvature = path.curvature_profile(s, CURVE_WINDOWS, CURVE_TOLERANCE, CURVE_SAMPLE)
        limit_sq = COMFORT_LAT_ACCEL / np.maximum(curvature, 1e-9)
        reach = max(CURVE_REACTION * speed, 1.0)
        near = s - s_front <= reach
        bound = np.where(near | (limit_sq < speed**2),
                         (limit_sq - speed**2) / (2.0 * np.maximum(s - s_front, reach)), math.inf)
        return float(np.min(bound))

    def _road_bound(self, world: WorldState, path: PathFrame, s_me: float, speed: float,
                    road: RoadAhead) -> tuple[float, str]:
        """The acceleration curves and the next junction allow, and which of them binds."""
        bound, partner = self.curve_accel(world, path, speed, s_me), "curve"
        if road.turn is not None and speed > road.turn[1]:
            distance, limit = road.turn
            junction = (limit**2 - speed**2) / (2.0 * max(distance, 1.0))
            if junction < bound:
                bound, partner = junction, "junction"
        return bound, partner

    def command(self, world: WorldState, path: PathFrame, road: RoadAhead) -> Command:
        """This step's command from the current snapshot, the road and the last predictions."""
        c = self.config
        speed = float(world.speed[world.index(self.id)])
        path, s_me = self._section(world, path)
        desired = min(c.desired_speed, road.speed_limit)
        accel = acc_accel(c, speed, None, desired)
        reason, partner = "free", "speed_limit" if speed > desired and desired < c.desired_speed \
            else ""
        bound, bound_partner = self._road_bound(world, path, s_me, speed, road)
        if bound < accel:
            accel, reason, partner = bound, "turn", bound_partner
        urgent = bound < -c.comfort_decel
        emergency: Obstacle | None = None
        safe_gap = c.min_gap + c.time_headway * speed
        obstacles = self.obstacles(world, path, s_me, road.red_light)
        if road.lane_end is not None and not self.lane_changing(world.time):
            obstacles.append(Obstacle(max(road.lane_end, 0.0), 0.0, "lane_end", "lane_end"))
        for obstacle in obstacles:
            need = needed_decel(speed, obstacle)
            if obstacle.kind == "red_light" and need > YELLOW_STOP_DECEL:
                continue  # too late to stop comfortably at the yellow: cross
            a = acc_accel(c, speed, obstacle, desired)
            trust = 1.0
            if obstacle.kind == "intruder":  # a predicted intrusion is not yet a fact
                trust = self._trust(obstacle.partner, self.intrusion_times.get(
                    obstacle.partner, world.time) - world.time)
                a = max(a, -min(max(c.comfort_decel, need), self._trusted_decel(trust)))
            elif obstacle.kind != "leader":
                a = max(a, -max(c.comfort_decel, need))
            if a < accel:
                accel, reason, partner = a, obstacle.kind, obstacle.partner
            urgent |= need > c.comfort_decel or (obstacle.kind != "intruder"
                                                 and obstacle.gap < safe_gap)
            if obstacle.kind in ("leader", "intruder") and need > EMERGENCY_THRESHOLD \
                    and trust >= 1.0 and (emergency is None
                                          or need > needed_decel(speed, emergency)):
                emergency = obstacle
        predicted, predicted_partner = self.predicted_need(world, path, s_me, speed)
        if predicted > 0.0 and -predicted < accel:
            accel, reason, partner = -predicted, "predicted", predicted_partner
        urgent |= predicted > c.comfort_decel
        if emergency is not None:
            accel, reason, partner = -c.emergency_decel, "emergency", emergency.partner
        asked = accel
        accel = self._jerk_limited(accel, urgent)
        if accel < min(asked - 1e-9, 0.0) and self.last_accel < 0.0:
            # still easing off the last brake: that brake's rule and partner bind, not the
            # rule that asked for less (a leader 40 m ahead took the blame for a phantom's)
            reason, partner = self.last_reason, self.last_partner
        new_speed = max(0.0, speed + accel * self.step_length)
        accel = (new_speed - speed) / self.step_length
        self.last_accel = accel
        self.last_reason, self.last_partner = reason, partner
        change = 0
        if road.lane_change_needed and not self.lane_changing(world.time):
            direction = int(np.sign(road.lane_change_needed))
            if self.gap_to_change(world, path, s_me, direction * road.index_side):
                change = direction
                self.lane_change_until = world.time + LANE_CHANGE_DURATION
        return Command(accel, new_speed, change, reason, partner)

    def gap_to_change(self, world: WorldState, path: PathFrame, s_me: float,
                      side: int) -> bool:
        """Whether the lane to the ``side`` (left +1, right -1) has room to change into now:
        the new leader at least ``min_gap`` + :data:`LANE_CHANGE_LEAD_HEADWAY` s ahead, the
        new follower at least ``min_gap`` + :data:`LANE_CHANGE_FOLLOW_HEADWAY` s behind
        (at its speed) plus what it needs to slow to the victim's speed comfortably."""
        c = self.config
        me = world.index(self.id)
        speed = float(world.speed[me])
        near = np.linalg.norm(world.xy - world.xy[me], axis=1) < max(
            self.lookahead(speed), LANE_CHANGE_SEARCH)
        near[me] = False
        rows = np.flatnonzero(near)
        rows = rows[may_meet(world, self.graph, me, rows)]
        if not len(rows):
            return True
        sd = path.to_frame(world.xy[rows])
        target = side * self.lane_width
        beside = np.abs(sd[:, 1] - target) < self.corridor_half_width(world.width[rows])
        for k in np.flatnonzero(beside):
            i = rows[k]
            along = float(sd[k, 0] - s_me)
            gap = abs(along) - 0.5 * float(world.length[me] + world.length[i])
            other = float(world.speed[i])
            if along >= 0:
                needed = c.min_gap + LANE_CHANGE_LEAD_HEADWAY * speed
            else:
                excess = max(other - speed, 0.0)
                needed = (c.min_gap + LANE_CHANGE_FOLLOW_HEADWAY * other
                          + excess**2 / (2.0 * c.comfort_decel))
            if gap < needed:
                return False
        return True

    def _jerk_limited(self, accel: float, urgent: bool) -> float:
        """``accel`` after the jerk limits (braking builds up gently unless ``urgent``)."""
        dt = self.step_length
        last, comfort = self.last_accel, self.config.comfort_decel
        release = last + MAX_RELEASE_JERK * dt
        if last < -comfort:  # an emergency brake lets off fast down to the comfortable one
            release = min(last + MAX_EMERGENCY_RELEASE_JERK * dt, max(-comfort, release))
        accel = min(accel, release, max(last, 0.0) + MAX_RISE_JERK * dt)
        if not urgent:
            accel = max(accel, self.last_accel - MAX_COMFORT_JERK * dt)
        return float(min(max(accel, -self.config.emergency_decel), self.config.max_accel))
