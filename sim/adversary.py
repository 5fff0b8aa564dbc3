"""The adversary: nominal SUMO driving or a scripted 2 Hz trajectory placed every step.

Scripted trajectories are 2 Hz waypoints (the predictor's rate) in the world
frame, interpolated to the simulation step by a shape-preserving cubic
(:class:`MonotoneCubic`; C1: continuous position and velocity, so no jumps
SUMO would flag, and no overshoot: a stop stays a stop) and
placed with ``moveToXY`` every step, keeping sub-lane lateral offsets; after
the last waypoint the adversary keeps its final velocity. The
adversary's speed, yaw and acceleration come from that spline, never from
SUMO's getters. :meth:`Adversary.replace_waypoints` is where perturbed
(attacked) waypoints enter; waypoints already driven are frozen.
"""

from __future__ import annotations

import math

import numpy as np

from sim.path import PathFrame
from sim.scenario import AdversaryConfig

WAYPOINT_DT = 0.5
"""s between waypoints (2 Hz)."""


def smoothstep(u: np.ndarray) -> np.ndarray:
    """``3u^2 - 2u^3`` on [0, 1], clipped outside: a lateral move with zero end slopes."""
    u = np.clip(u, 0.0, 1.0)
    return u * u * (3.0 - 2.0 * u)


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
    waypoints each coordinate stays between their values, so a script that stops
    stays put (a Catmull-Rom spline overshot the stop, drove backwards and turned the
    car around) and position and velocity are continuous.
    """

    def __init__(self, points: np.ndarray, dt: float = WAYPOINT_DT) -> None:
        self.points = np.asarray(points, dtype=float)
        self.dt = dt
        secant = np.diff(self.points, axis=0) / dt  # (K - 1, 2) m/s
        before, after = secant[:-1], secant[1:]
        same_sign = before * after > 0
        harmonic = 2.0 * before * after / np.where(same_sign, before + after, 1.0)
        inner = np.where(same_sign, harmonic, 0.0)
        self.tangents = np.concatenate([secant[:1], inner, secant[-1:]])  # (K, 2) m/s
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


class Adversary:
    """The attacker's vehicle.

    Attributes:
        scripted: True when we drive it (``waypoints`` / ``cut_in``).
        waypoints: ``(K, 2)`` world metres, 2 Hz from ``start_time`` (scripted only).
        nominal: the 2 Hz nominal path so far (scripted: the waypoints as planned
            first; nominal: SUMO's positions at the ticks).
        executed: 2 Hz positions actually driven so far.
        last_yaw: rad, the yaw placed last (kept when standing still).
    """

    def __init__(self, vehicle_id: str, config: AdversaryConfig) -> None:
        self.id, self.config = vehicle_id, config
        self.scripted = config.behaviour != "nominal"
        self.waypoints: np.ndarray | None = None
        self.nominal: list[np.ndarray] = []
        self.executed: list[np.ndarray] = []
        self.start_time = 0.0
        self.last_yaw = 0.0
        self._spline: MonotoneCubic | None = None

    def plan(self, path: PathFrame, victim_s: float, start: tuple[float, float],
             start_time: float, horizon: float) -> None:
        """Fix the scripted waypoints in the world frame.

        Args:
            path: the victim's lane path at insertion.
            victim_s: m, the victim's centre along ``path`` at ``start_time``.
            start: ``(s, d)`` m, where the adversary is at ``start_time`` relative to the
                victim (``s`` along ``path`` from ``victim_s``, ``d`` left of it).
            start_time: s, simulation time of waypoint 0.
            horizon: s the trajectory must cover.
        """
        if not self.scripted:
            return
        count = max(2, math.ceil(horizon / WAYPOINT_DT) + 2)
        if self.config.behaviour == "cut_in":
            sd = cut_in_waypoints(self.config, start, count)
        else:
            sd = np.array(self.config.waypoints, dtype=float)
        sd = sd + np.array([victim_s, 0.0])
        xy, heading = path.to_xy(sd)
        self.start_time = start_time
        self.last_yaw = float(heading[0])
        self.replace_waypoints(0, xy)
        self.nominal = list(xy)

    def replace_waypoints(self, first: int, xy: np.ndarray) -> None:
        """Replace waypoints from index ``first`` on with ``(K, 2)`` metres.

        Raises:
            ValueError: when ``first`` would change a waypoint already driven.
        """
        driven = len(self.executed)
        if self.waypoints is not None and first < driven:
            raise ValueError(f"waypoint {first} is already driven (frozen up to {driven - 1})")
        head = np.empty((0, 2)) if self.waypoints is None else self.waypoints[:first]
        self.waypoints = np.concatenate([head, np.asarray(xy, dtype=float)])
        self._spline = MonotoneCubic(self.waypoints)

    def state_at(self, time: float) -> tuple[np.ndarray, float, float, float]:
        """Scripted state at ``time`` s: centre (m), yaw (rad), speed (m/s), accel (m/s^2)."""
        pos, vel, acc = self._spline.evaluate(time - self.start_time)
        speed = float(np.linalg.norm(vel))
        if speed > 1e-3:
            self.last_yaw = math.atan2(vel[1], vel[0])
            accel = float(np.dot(acc, vel) / speed)
        else:
            accel = float(np.linalg.norm(acc))
        return pos, self.last_yaw, speed, accel

    def record_tick(self, position: np.ndarray) -> None:
        """Log the 2 Hz position driven (and, in nominal mode, the nominal path)."""
        self.executed.append(np.asarray(position, dtype=float))
        if not self.scripted:
            self.nominal.append(np.asarray(position, dtype=float))
