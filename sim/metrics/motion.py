"""Directions of motion for constant-velocity projections.

SUMO sets a vehicle's angle from the shape of the lane it is on, so where a drawn lane
kinks (a lane shifting sideways across a junction: 30 degrees within a few metres)
the angle swings although the car drives on nearly straight; projecting the box
along that angle sweeps it into the next lane and gives a false short TTC. The
direction of motion over the last :data:`MOTION_WINDOW` s does not.
"""

from __future__ import annotations

from collections import deque

import numpy as np

from sim.state import WorldState

MOTION_WINDOW = 0.5
"""s of past positions whose displacement gives the direction of motion."""
MIN_DISPLACEMENT = 0.5
"""m: shorter displacements (standing, creeping) keep SUMO's angle."""


class MotionHeadings:
    """Feed each step's snapshot; returns the headings to project with."""

    def __init__(self, dt: float) -> None:
        self._length = max(2, round(MOTION_WINDOW / dt) + 1)
        self._tracks: dict[str, deque[np.ndarray]] = {}

    def update(self, world: WorldState, rows: np.ndarray) -> np.ndarray:
        """``(N,)`` rad for every agent of ``world``: for ``rows`` the direction of their
        displacement over the window (when long enough), else SUMO's yaw."""
        heading = np.array(world.yaw, dtype=float)
        tracks: dict[str, deque[np.ndarray]] = {}
        for row in rows:
            vid = world.ids[row]
            track = self._tracks.get(vid) or deque(maxlen=self._length)
            track.append(world.xy[row].copy())
            tracks[vid] = track
            shift = track[-1] - track[0]
            if np.hypot(*shift) >= MIN_DISPLACEMENT:
                heading[row] = np.arctan2(shift[1], shift[0])
        self._tracks = tracks
        return heading
