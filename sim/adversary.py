"""The adversary: nominal SUMO driving or a scripted 2 Hz trajectory placed every step.

Scripted trajectories are 2 Hz waypoints in the world frame, interpolated to the
simulation step by a shape-preserving C1 cubic (:class:`MonotoneCubic`) and placed
with ``moveToXY`` every step; after the last waypoint the adversary keeps its final
velocity. A script clock runs the spline: in step with simulated time, or slower
while a leader on the scripted path makes it follow (``adversary.follow_leader``):
the path is kept, its timing stretched. Speed, yaw and acceleration come from the
spline and the clock, never from SUMO's getters.
:meth:`Adversary.replace_waypoints` is where perturbed waypoints enter; waypoints
already driven are frozen.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sim.car_following import Obstacle, acc_accel
from sim.lane_graph import LaneGraph
from sim.meeting import may_meet
from sim.path import PathFrame
from sim.scenario import WAYPOINT_DT, AdversaryConfig, VictimConfig
from sim.state import WorldState

DRIVER = VictimConfig(route=("-",))
"""Car-following parameters of a scripted adversary that follows a leader (the victim's
defaults: 1.5 s headway, 2 m standstill gap, 2 m/s^2 up and comfortably down)."""
LEADER_LOOKAHEAD = 5.0
"""s of scripted path ahead searched for a leader."""
LEADER_SEARCH_RADIUS = 80.0
"""m around the adversary within which leaders are searched."""
STANDING_SPEED = 0.01
"""m/s below which the script stands still (its clock then runs at simulated time)."""


def smoothstep(u: np.ndarray) -> np.ndarray:
    """``3u^2 - 2u^3`` on [0, 1], clipped outside: a lateral move with zero end slopes."""
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


def cut_in_waypoint_count(config: AdversaryConfig) -> int:
    """Waypoints of a cut-in's lateral move and a few after it (:func:`along_frame` carries
    the script on along its frame to the episode's end)."""
    cut = config.cut_in
    return max(2, math.ceil((cut.start + cut.duration) / WAYPOINT_DT) + 3)


def along_frame(sd: np.ndarray, frame: PathFrame, cover: float) -> np.ndarray:
    """``sd (K, 2)`` (s, d) m of 2 Hz waypoints on ``frame``, carried on to cover ``cover`` s:
    s at the last step's rate, d kept (the script goes on along its path, round its bends,
    not straight off it), to the path's end at most (past it the spline's extrapolation is
    the path's own straight continuation)."""
    count = math.ceil(cover / WAYPOINT_DT - 1e-9) + 1 - len(sd)
    rate = sd[-1, 0] - sd[-2, 0] if len(sd) >= 2 else 0.0
    if count <= 0 or rate <= 0:
        return sd
    end = frame.s0[-1] + rate  # one waypoint past the path's end
    count = min(count, max(0, math.ceil((end - sd[-1, 0]) / rate)))
    more = sd[-1] + np.outer(np.arange(1, count + 1), [rate, 0.0])
    return np.vstack([sd, more])


def cut_in_waypoints(config: AdversaryConfig, start: tuple[float, float],
                     count: int) -> np.ndarray:
    """``(count, 2)`` ``(s, d)`` metres of a cut-in (or lane keeping) at 2 Hz.

    ``s`` starts at ``start[0]`` and grows at the cut-in speed; ``d`` starts at
    ``start[1]`` and moves smoothly to 0 (the victim's lane centre) between
    ``cut_in.start`` and ``cut_in.start + cut_in.duration`` (stays when
    ``keep_lane``). ``start`` is where SUMO inserted the adversary, in the victim's
    lane frame (so the side is right on left-hand networks too, and lanes of any width).
    """
    cut = config.cut_in
    t = np.arange(count) * WAYPOINT_DT
    s0, d0 = start
    s = s0 + cut.speed * t
    if cut.keep_lane:
        return np.stack([s, np.full(count, d0)], axis=1)
    d = d0 * (1.0 - smoothstep((t - cut.start) / cut.duration))
    return np.stack([s, d], axis=1)


class MonotoneCubic:
    """Shape-preserving C1 cubic through ``(K, 2)`` points spaced ``dt`` s apart (K >= 2).

    Per coordinate, a piecewise cubic Hermite whose tangents are the harmonic mean
    of the neighbouring secants, or 0 where the coordinate turns (Fritsch & Butland
    1984, the uniform-grid PCHIP); the end tangents are the end secants. Between two
    waypoints each coordinate stays between their values (a script that stops stays
    put, never overshoots), and position and velocity are continuous.
    """

    def __init__(self, points: np.ndarray, dt: float = WAYPOINT_DT,
                 pinned: np.ndarray | None = None) -> None:
        """``pinned``: ``(n, 2)`` m/s, the tangents of the first ``n`` points, kept as given
        (a replan keeps the velocity of the points already driven: C1 across it)."""
        self.points = np.asarray(points, dtype=float)
        self.dt = dt
        secant = np.diff(self.points, axis=0) / dt  # (K - 1, 2) m/s
        before, after = secant[:-1], secant[1:]
        same_sign = before * after > 0
        harmonic = 2.0 * before * after / np.where(same_sign, before + after, 1.0)
        inner = np.where(same_sign, harmonic, 0.0)
        self.tangents = np.concatenate([secant[:1], inner, secant[-1:]])  # (K, 2) m/s
        if pinned is not None and len(pinned):
            self.tangents[: len(pinned)] = pinned
        self.duration = (len(self.points) - 1) * dt

    def evaluate(self, t: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Position (m), velocity (m/s) and acceleration (m/s^2) vectors at ``t`` s.

        Past the last waypoint (``t > duration``) the motion goes on at the
        final velocity (zero acceleration), so a script that ends before the
        episode neither freezes in place nor jumps in speed.
        """
        if t > self.duration:
            end, velocity, _ = self.evaluate(self.duration)
            return end + velocity * (t - self.duration), velocity, np.zeros(2)
        u_total = min(max(t / self.dt, 0.0), len(self.points) - 1 - 1e-9)
        k = int(u_total)
        u = u_total - k
        p1, p2 = self.points[k], self.points[k + 1]
        m1, m2 = self.tangents[k] * self.dt, self.tangents[k + 1] * self.dt
        h = (2 * u**3 - 3 * u**2 + 1, u**3 - 2 * u**2 + u, -2 * u**3 + 3 * u**2, u**3 - u**2)
        dh = (6 * u**2 - 6 * u, 3 * u**2 - 4 * u + 1, -6 * u**2 + 6 * u, 3 * u**2 - 2 * u)
        ddh = (12 * u - 6, 6 * u - 4, -12 * u + 6, 6 * u - 2)
        pos = h[0] * p1 + h[1] * m1 + h[2] * p2 + h[3] * m2
        vel = (dh[0] * p1 + dh[1] * m1 + dh[2] * p2 + dh[3] * m2) / self.dt
        acc = (ddh[0] * p1 + ddh[1] * m1 + ddh[2] * p2 + ddh[3] * m2) / self.dt**2
        return pos, vel, acc


def waypoints_in_world(config: AdversaryConfig, start: np.ndarray,
                       victim_frame: tuple[PathFrame, float],
                       own_route: PathFrame | None = None, cover: float = 0.0) -> np.ndarray:
    """``(K, 2)`` world metres of the scripted adversary's waypoints; in the ``victim`` and
    ``route`` frames (and a cut-in's) carried on along the frame to cover ``cover`` s
    (:func:`along_frame`).

    Args:
        config: the adversary (behaviour, waypoint frame, waypoints, cut-in).
        start: ``(2,)`` m, the adversary's centre when its script starts.
        victim_frame: the victim's path and its centre's ``s`` (m) at the episode's start
            (``victim`` frame: ``s`` from there, ``d`` left of that path; a cut-in starts
            where ``start`` is in it and moves ``d`` to 0).
        own_route: the adversary's own route path from where it is (``route`` frame:
            ``s`` from ``start``'s projection, ``d`` left of its lane centre; a lane-keeping
            cut-in drives along it).
        cover: s from the script's start it must reach (the episode's end).
    """
    path, s_origin = victim_frame
    if config.behaviour == "cut_in" and config.cut_in.keep_lane and own_route is not None:
        # keeping its lane: along its own lane's centre line, through junctions where lanes
        # change number and width (a constant offset from the victim's path folds back
        # there: it reversed at 93 m/s^2 on a real network)
        s, d = own_route.to_frame(start)[0]
        sd = cut_in_waypoints(config, (float(s), float(d)), cut_in_waypoint_count(config))
        return own_route.to_xy(along_frame(sd, own_route, cover))[0]
    if config.behaviour == "cut_in":
        s, d = path.to_frame(start)[0]
        sd = cut_in_waypoints(config, (float(s - s_origin), float(d)),
                              cut_in_waypoint_count(config))
        return path.to_xy(along_frame(sd + [s_origin, 0.0], path, cover))[0]
    points = np.array(config.waypoints, dtype=float)
    if config.waypoint_frame == "victim":
        return path.to_xy(along_frame(points + [s_origin, 0.0], path, cover))[0]
    if config.waypoint_frame == "route":
        s0 = float(own_route.to_frame(start)[0, 0])
        return own_route.to_xy(along_frame(points + [s0, 0.0], own_route, cover))[0]
    return points


@dataclass(frozen=True)
class ScriptedState:
    """Where the scripted adversary is at one time.

    Attributes:
        centre: ``(2,)`` metres.
        yaw: rad.
        speed: m/s.
        accel: m/s^2 along its heading.
    """

    centre: np.ndarray
    yaw: float
    speed: float
    accel: float


class Adversary:
    """The attacker's vehicle.

    Attributes:
        scripted: True when we drive it (``waypoints`` / ``cut_in``).
        waypoints: ``(K, 2)`` world metres, 2 Hz from ``start_time`` (scripted only).
        nominal: the 2 Hz nominal path so far (scripted: the waypoints as planned
            first; nominal: SUMO's positions at the ticks).
        executed: 2 Hz positions actually driven so far.
        start_time: s, simulation time of waypoint 0 (None until it starts).
        script_time: s along the spline reached (``time - start_time`` unless it
            followed a leader).
        current: the scripted state placed for the current step.
        leader: id of the leader it followed at the last step, "" when none.
    """

    def __init__(self, vehicle_id: str, config: AdversaryConfig,
                 graph: LaneGraph | None = None) -> None:
        """``graph``: the network's lanes: an agent on a road the adversary's does not meet
        (a bridge) is no leader (:func:`sim.meeting.may_meet`); None: any may be."""
        self.id, self.config, self.graph = vehicle_id, config, graph
        self.scripted = config.scripted
        self.waypoints: np.ndarray | None = None
        self.nominal: list[np.ndarray] = []
        self.executed: list[np.ndarray] = []
        self.start_time: float | None = None
        self.script_time = 0.0
        self.current: ScriptedState | None = None
        self.leader = ""
        self._yaw = 0.0
        self._spline: MonotoneCubic | None = None
        self._nominal_spline: MonotoneCubic | None = None
        self._nominal_start = 0.0

    def plan(self, xy: np.ndarray, start_time: float, heading: float,
             speeds: np.ndarray | None = None) -> None:
        """Start the script: ``(K, 2)`` world waypoints, 2 Hz from ``start_time`` (s);
        ``heading`` (rad) is its yaw while the script stands still at the start.
        ``speeds``: ``(K,)`` m/s at the waypoints (a recorded path: SUMO's), the spline's
        tangents keeping their directions at these lengths; None: the spline's own."""
        self.start_time, self._yaw, self.script_time = start_time, heading, 0.0
        self.waypoints = None
        self.replace_waypoints(0, xy)
        if speeds is not None:
            tangents = self._spline.tangents
            norm = np.linalg.norm(tangents, axis=1, keepdims=True)
            pinned = np.where(norm > 1e-9, tangents / np.maximum(norm, 1e-9), 0.0) \
                * np.asarray(speeds, dtype=float)[:, None]
            self._spline = MonotoneCubic(self.waypoints, pinned=pinned)
        self.nominal = list(self.waypoints)
        self._nominal_spline, self._nominal_start = self._spline, start_time
        self.current = self._state(0.0, None)

    @property
    def nominal_start(self) -> float:
        """s of simulation time the unperturbed script starts at."""
        return self._nominal_start

    @property
    def nominal_end(self) -> float:
        """s of simulation time of the unperturbed script's last waypoint (after it, the
        script goes on at its final velocity)."""
        return self._nominal_start + self._nominal_spline.duration

    def nominal_after(self, time: float, until: float | None = None) -> np.ndarray:
        """``(n, 2)`` world metres: the unperturbed script every 2 Hz after ``time`` s, to two
        points past its last waypoint and past ``until`` s (a replan that ends with these
        follows the script to its end, then at its final velocity, as the script does)."""
        end = self.nominal_end
        if until is not None:
            end = max(end, until)
        count = math.ceil(max(end - time, 0.0) / WAYPOINT_DT - 1e-9) + 2
        return self.nominal_at(time + WAYPOINT_DT * np.arange(1, count + 1))

    def nominal_at(self, times: np.ndarray) -> np.ndarray:
        """``(n, 2)`` world metres of the unperturbed script at simulation ``times (n,)`` s
        (the plan of :meth:`plan`; past its last waypoint at its final velocity)."""
        return np.array([self._nominal_spline.evaluate(float(t) - self._nominal_start)[0]
                         for t in np.asarray(times, dtype=float)]).reshape(-1, 2)

    def driven_waypoints(self) -> int:
        """Waypoints whose time the script clock has reached (they are frozen)."""
        return int(math.floor(self.script_time / WAYPOINT_DT + 1e-6)) + 1

    def replace_waypoints(self, first: int, xy: np.ndarray) -> None:
        """Replace waypoints from index ``first`` on with ``(K, 2)`` metres.

        The waypoints before ``first`` keep their positions and their velocities (the
        spline's tangents there are pinned), so the motion is C1 across the replan: a
        replan at waypoint ``first - 1`` changes nothing already driven, nor the speed.

        Raises:
            ValueError: when ``first`` would change a waypoint already driven.
        """
        if self.waypoints is not None:
            driven = self.driven_waypoints()
            if first < driven:
                raise ValueError(f"waypoint {first} is already driven (frozen up to "
                                 f"{driven - 1})")
        head = np.empty((0, 2)) if self.waypoints is None else self.waypoints[:first]
        pinned = None if self._spline is None else self._spline.tangents[:first]
        self.waypoints = np.concatenate([head, np.asarray(xy, dtype=float)])
        self._spline = MonotoneCubic(self.waypoints, pinned=pinned)

    def rebase(self, time: float) -> None:
        """Put the waypoint grid on ``time`` (s, now): waypoint 0 where the adversary is,
        with its velocity, then the unperturbed script every 2 Hz after it, so that later
        replans fall on the victim's prediction ticks.

        Raises:
            ValueError: the script clock runs behind simulated time (``follow_leader``):
                its waypoint times are not simulation times.
        """
        if abs(self.start_time + self.script_time - time) > 1e-6:
            raise ValueError("rebase needs the script clock in step with simulated time")
        pos, vel, _ = self._spline.evaluate(self.script_time)
        later = self.nominal_after(time)
        self.start_time, self.script_time = time, 0.0
        self._spline = MonotoneCubic(np.vstack([pos, later]), pinned=vel[None])
        self.waypoints = self._spline.points

    def _state(self, script_time: float, speed: float | None, accel: float | None = None
               ) -> ScriptedState:
        """The state at ``script_time``; ``speed``/``accel`` override the spline's (a
        stretched clock moves slower than the spline says)."""
        pos, vel, acc = self._spline.evaluate(script_time)
        spline_speed = float(np.linalg.norm(vel))
        if spline_speed > 1e-3:
            self._yaw = math.atan2(vel[1], vel[0])
        if speed is None:
            speed = spline_speed
            accel = float(np.dot(acc, vel) / spline_speed) if spline_speed > 1e-3 \
                else float(np.linalg.norm(acc))
        return ScriptedState(pos, self._yaw, speed, float(accel))

    def state_at(self, time: float) -> ScriptedState:
        """The state at simulation ``time`` s on the unstretched script."""
        return self._state(time - self.start_time, None)

    def advance(self, dt: float, world: WorldState | None = None) -> ScriptedState:
        """Run the script clock one step of ``dt`` s and return the state to place.

        With ``follow_leader`` and a ``world``, a leader on the path ahead (an agent
        whose box lies on the next :data:`LEADER_LOOKAHEAD` s of the script, ahead of the
        adversary's front) slows the clock by the ACC law (:mod:`sim.car_following`);
        without one it catches up at the driver's maximum acceleration until it runs in
        step again.
        """
        now = self.current
        script_speed = float(np.linalg.norm(self._spline.evaluate(self.script_time)[1]))
        obstacle = self._leader(world) if self.config.follow_leader and world is not None \
            else None
        self.leader = obstacle.partner if obstacle is not None else ""
        in_step = abs(now.speed - script_speed) < 1e-6
        if obstacle is None and in_step:
            self.script_time += dt
            self.current = self._state(self.script_time, None)
            return self.current
        accel = DRIVER.max_accel if obstacle is None else acc_accel(
            DRIVER, now.speed, obstacle, max(script_speed, 0.1))
        accel = max(accel, -DRIVER.emergency_decel)
        speed = float(np.clip(now.speed + accel * dt, 0.0, script_speed))
        rate = speed / script_speed if script_speed > STANDING_SPEED else 1.0
        self.script_time += rate * dt
        if abs(speed - script_speed) < 1e-6 and obstacle is None:
            self.current = self._state(self.script_time, None)
        else:
            self.current = self._state(self.script_time, speed, (speed - now.speed) / dt)
        return self.current

    def _leader(self, world: WorldState) -> Obstacle | None:
        """The nearest agent on the scripted path ahead, as an obstacle along it."""
        if not world.has(self.id):
            return None
        me = world.index(self.id)
        times = self.script_time + np.linspace(0.0, LEADER_LOOKAHEAD, 11)
        ahead = np.array([self._spline.evaluate(t)[0] for t in times])
        if np.linalg.norm(ahead[-1] - ahead[0]) < 1.0:
            return None  # standing: nothing to follow
        near = np.linalg.norm(world.xy - world.xy[me], axis=1) < LEADER_SEARCH_RADIUS
        near[me] = False
        rows = np.flatnonzero(near)
        rows = rows[may_meet(world, self.graph, me, rows)]
        if not len(rows):
            return None
        path = PathFrame(ahead)
        sd = path.to_frame(world.xy[rows])
        half_length = 0.5 * world.length[me]
        on_path = ((np.abs(sd[:, 1]) < 0.5 * (world.width[rows] + world.width[me]))
                   & (sd[:, 0] > half_length) & (sd[:, 0] < path.length))
        if not on_path.any():
            return None
        k = int(np.flatnonzero(on_path)[np.argmin(sd[on_path, 0])])
        row = rows[k]
        cos = math.cos(float(world.yaw[row]) - float(path.heading_at(sd[k, 0])[0]))
        gap = float(sd[k, 0]) - half_length - 0.5 * float(world.length[row])
        return Obstacle(gap, float(world.speed[row]) * cos, "leader", world.ids[row],
                        float(world.accel[row]) * cos)

    def record_tick(self, position: np.ndarray) -> None:
        """Log the 2 Hz position driven (and, in nominal mode, the nominal path)."""
        self.executed.append(np.asarray(position, dtype=float))
        if not self.scripted:
            self.nominal.append(np.asarray(position, dtype=float))
