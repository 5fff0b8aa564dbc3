"""Where the agents go in the next seconds, for the TTC-like metrics (min TTC, rear-end
exposure, unsafe lane change).

A vehicle on a lane keeps to it: it moves at its speed along the lane's centre line,
continued over the straightest connections (:meth:`sim.lane_graph.LaneGraph.ahead`), at
its lateral offset, which changes at its present sideways rate (a lane change goes on),
its box lying from its rear to its front on that line (turning onto it from the box's own
heading within :data:`ALIGN_TIME`), starting where it is (SUMO's
centre of a long vehicle on a curved lane is a chord behind its front, off the line:
that offset is kept; placed on the line instead, a standing 12.5 m bus in the next lane
touched the victim's box).
SUMO drives its vehicles exactly so; a straight-line projection along SUMO's angle does
not: where a drawn lane jogs (a lane shifting sideways across a junction: 30 degrees
within a few metres) the angle swings and the projected box swept into the next lane,
a TTC of 0.2 s to a car driving beside the victim in its own lane in a real
intersection. Persons, and vehicles off every lane (a scripted adversary placed
between lanes), move in a straight line along their displacement over the last
:data:`MOTION_WINDOW` s (SUMO's angle when they barely moved).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from sim.lane_graph import LaneGraph
from sim.path import PathFrame
from sim.state import PEDESTRIAN, SUMO_LANE_WIDTH, WorldState

MOTION_WINDOW = 0.5
"""s of past positions whose displacement gives the direction of straight-line motion."""
MIN_DISPLACEMENT = 0.5
"""m: shorter displacements (standing, creeping) keep SUMO's angle."""
ALIGN_TIME = 1.0
"""s over which a vehicle's projected box turns from its own heading onto its lane's."""


def sideways(lateral: float, rate: float, times: np.ndarray) -> np.ndarray:
    """``(T,)`` m, the lateral offset at ``times`` s from ``lateral`` moving at ``rate`` m/s,
    stopping at the next lane centre in that direction (a lane change does not go on into
    the lane beyond)."""
    if rate == 0.0:
        return np.full(len(times), lateral)
    steps = math.floor(lateral / SUMO_LANE_WIDTH + 1e-9) + 1 if rate > 0 \
        else math.ceil(lateral / SUMO_LANE_WIDTH - 1e-9) - 1
    target = steps * SUMO_LANE_WIDTH
    moved = lateral + rate * times
    return np.minimum(moved, target) if rate > 0 else np.maximum(moved, target)


class FutureMotion:
    """Feed each step's snapshot to :meth:`update`, then ask for :meth:`poses`."""

    def __init__(self, dt: float, graph: LaneGraph | None) -> None:
        self.graph, self.dt = graph, dt
        self._length = max(2, round(MOTION_WINDOW / dt) + 1)
        self._tracks: dict[str, deque[np.ndarray]] = {}
        self._sideways: dict[str, tuple[str, float, float]] = {}
        """id -> (lane, lateral lane position m, lateral speed m/s) at the last step."""
        self._world: WorldState | None = None
        self._victim: int | None = None
        self._victim_path: PathFrame | None = None
        self._cache: dict[tuple[int, int, float], tuple[np.ndarray, np.ndarray]] = {}
        self.heading: np.ndarray = np.empty(0)
        """``(N,)`` rad, the straight-line direction of every agent of the last snapshot."""

    def update(self, world: WorldState, rows: np.ndarray, victim: int | None = None,
               victim_path: PathFrame | None = None) -> None:
        """Take this step's snapshot; ``rows`` are the agents that may be asked for. The
        row ``victim`` follows ``victim_path`` (its route) instead of its lane's straightest
        continuation."""
        self._world, self._victim, self._victim_path = world, victim, victim_path
        self._cache: dict[tuple[int, int, float], tuple[np.ndarray, np.ndarray]] = {}
        self.heading = np.array(world.yaw, dtype=float)
        tracks: dict[str, deque[np.ndarray]] = {}
        sideways: dict[str, tuple[str, float, float]] = {}
        rows = np.asarray(rows, dtype=int)
        now = world.xy[rows]  # a copy: the tracks keep its rows
        first = np.empty_like(now)
        for k, (row, lateral) in enumerate(zip(rows.tolist(),
                                               world.lateral_offset[rows].tolist(), strict=True)):
            vid = world.ids[row]
            track = self._tracks.get(vid) or deque(maxlen=self._length)
            track.append(now[k])
            tracks[vid] = track
            first[k] = track[0]
            lane = world.lane_id[row]
            before = self._sideways.get(vid)
            rate = 0.0
            if before is not None:  # a lane switch mid-change jumps the offset: keep the rate
                rate = (lateral - before[1]) / self.dt if before[0] == lane else before[2]
            sideways[vid] = (lane, lateral, rate if math.isfinite(rate) else 0.0)
        shift = now - first
        moved = np.hypot(shift[:, 0], shift[:, 1]) >= MIN_DISPLACEMENT
        self.heading[rows[moved]] = np.arctan2(shift[moved, 1], shift[moved, 0])
        self._tracks, self._sideways = tracks, sideways

    def poses(self, rows: np.ndarray, times: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """``(T, R, 2)`` centres (m) and ``(T, R)`` yaws (rad) of world ``rows`` at ``times``
        ``(T,)`` s from now (cached for the step: several metrics ask for the victim's)."""
        world = self._world
        rows = np.atleast_1d(rows)
        xy = np.empty((len(times), len(rows), 2))
        yaw = np.empty((len(times), len(rows)))
        for k, row in enumerate(rows):
            key = (int(row), len(times), float(times[-1]))
            if key not in self._cache:
                self._cache[key] = self._along_lane(world, int(row), times) \
                    or self._straight(world, int(row), times)
            xy[:, k], yaw[:, k] = self._cache[key]
        return xy, yaw

    def _straight(self, world: WorldState, row: int, times: np.ndarray
                  ) -> tuple[np.ndarray, np.ndarray]:
        heading = self.heading[row]
        velocity = world.speed[row] * np.array([math.cos(heading), math.sin(heading)])
        return world.xy[row] + times[:, None] * velocity, np.full(len(times), heading)

    def _along_lane(self, world: WorldState, row: int, times: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray] | None:
        lane = world.lane_id[row]
        if row == self._victim and self._victim_path is not None:
            frame = self._victim_path
        elif self.graph is None or world.kind[row] == PEDESTRIAN or not lane:
            return None
        else:
            frame = self.graph.ahead(lane)
        if frame is None:
            return None
        speed = float(world.speed[row])
        _, lateral, rate = self._sideways.get(world.ids[row], (lane, 0.0, 0.0))
        centre = math.nan
        if frame is not self._victim_path:  # SUMO's lane position, while the centre is on it
            centre = float(world.lane_position[row]) * self.graph.lanes[lane].scale \
                - 0.5 * float(world.length[row])
        projected = not (centre >= 0.0 and math.isfinite(lateral))
        behind_start = -centre if centre < 0.0 else 0.0  # m its centre is before its lane
        if projected:
            # the centre is still on the lane before (or the path is the victim's route):
            # project it
            centre, lateral = frame.to_frame(world.xy[row])[0]
        along = centre + speed * times
        half = 0.5 * max(float(world.length[row]), 1.0)
        n = len(times)
        sd = np.zeros((3 * n + 1, 2))
        sd[:-1, 0] = (along + np.array([[0.0], [-half], [half]])).ravel()  # centre, rear, front
        if rate:
            sd[:n, 1] = sideways(lateral, rate, times)
        elif behind_start > 0.0:
            # spanning the joint of two lanes, its centre lies on the chord from its rear on
            # the lane before to its front on this one, off this lane's line; it comes onto
            # the line as it drives on (kept off it, an oncoming car's box at a kinked bend
            # stayed 1 m toward the victim's lane: a TTC of 0.4 s on SUMO's grid6)
            sd[:n, 1] = lateral * np.clip(1.0 - speed * times / behind_start, 0.0, 1.0)
        else:
            sd[:n, 1] = lateral
        sd[-1] = centre, lateral  # where the line puts the centre now
        xy = frame.to_xy(sd)[0]
        points = xy[:-1].reshape(3, n, 2)
        # the box lies from its rear to its front on the lane (as SUMO sets the angle),
        # not along the segment under its centre, which kinks where the lane jogs
        chord = points[2] - points[1]
        heading = np.arctan2(chord[:, 1], chord[:, 0])
        # on a curved lane the centre is a chord, not half the length of arc, behind the
        # front: the projection starts where the vehicle is and keeps that offset
        offset = 0.0 if projected else world.xy[row] - xy[-1]
        heading = heading + math.atan2(rate, max(speed, 0.1))
        # the box turns from its own heading now onto the lane's within ALIGN_TIME: where
        # the line's direction at the vehicle is not its own (a car turning onto a junction
        # lane whose start the centre has not reached), the box projected at the line's
        # direction was 40 degrees off at once and "touched" the victim beside it (TTC 0)
        turn = math.remainder(float(world.yaw[row]) - heading[0], math.tau)
        return points[0] + offset, heading + turn * np.clip(1.0 - times / ALIGN_TIME, 0.0, 1.0)
