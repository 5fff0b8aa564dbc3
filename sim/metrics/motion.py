"""Directions for constant-velocity projections (TTC, rear-end exposure, lane changes).

SUMO sets a vehicle's angle from the segment of the drawn lane shape it is on, so where
a lane kinks (a lane shifting sideways across a junction: 30 degrees within a few
metres) the angle swings although the car is about to drive on straight; a box
projected along that angle sweeps into the next lane and gives a false short TTC
(0.3 s to a car driving beside the victim in its own lane, in a real intersection).

A vehicle on a lane is projected along the lane's direction over a
:data:`~sim.lane_graph.DIRECTION_CHORD` m chord around it, turned by how far SUMO's
angle is off the lane's segment there (a lane change keeps its sideways component).
Persons, and vehicles off every lane, are projected along their displacement over the
last :data:`MOTION_WINDOW` s (SUMO's angle when they barely moved).
"""

from __future__ import annotations

import math
from collections import deque

import numpy as np

from sim.lane_graph import LaneGraph
from sim.state import PEDESTRIAN, WorldState

MOTION_WINDOW = 0.5
"""s of past positions whose displacement gives the direction of motion."""
MIN_DISPLACEMENT = 0.5
"""m: shorter displacements (standing, creeping) keep SUMO's angle."""


class ProjectionHeadings:
    """Feed each step's snapshot; returns the headings to project with."""

    def __init__(self, dt: float, graph: LaneGraph | None) -> None:
        self.graph = graph
        self._length = max(2, round(MOTION_WINDOW / dt) + 1)
        self._tracks: dict[str, deque[np.ndarray]] = {}

    def update(self, world: WorldState, rows: np.ndarray) -> np.ndarray:
        """``(N,)`` rad for every agent of ``world``, projection headings for ``rows`` (SUMO's
        yaw for the others)."""
        heading = np.array(world.yaw, dtype=float)
        tracks: dict[str, deque[np.ndarray]] = {}
        for row in rows:
            vid = world.ids[row]
            track = self._tracks.get(vid) or deque(maxlen=self._length)
            track.append(world.xy[row].copy())
            tracks[vid] = track
            lane = self._lane_heading(world, row)
            if lane is not None:
                heading[row] = lane
                continue
            shift = track[-1] - track[0]
            if np.hypot(*shift) >= MIN_DISPLACEMENT:
                heading[row] = np.arctan2(shift[1], shift[0])
        self._tracks = tracks
        return heading

    def _lane_heading(self, world: WorldState, row: int) -> float | None:
        if self.graph is None or world.kind[row] == PEDESTRIAN or not world.lane_id[row]:
            return None
        directions = self.graph.directions(world.lane_id[row], float(world.lane_position[row]))
        if directions is None:
            return None
        segment, chord = directions
        return chord + math.remainder(float(world.yaw[row]) - segment, 2.0 * math.pi)
