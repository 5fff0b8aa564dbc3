"""Where a scripted adversary drives: off the road, or against a lane's direction.

A script is the user's (or the attack's, inside the lane corridor): SUMO places the vehicle
wherever it says. Tried on real networks, a taken-over bus whose route-frame waypoints
drifted 25 m to the left drove 19-25 m off every lane for 10 s, and a parked car's script
that ended one lane to the left carried that offset onto a one-lane side street, into the
lane of the oncoming traffic, where its box hit two cars; the run said nothing of either.
:class:`AdversaryRoad`, fed at each prediction tick, says so (events and the episode's
``adversary.road``); it does not change the verdict, which judges the victim.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import numpy as np

from sim.metrics.boxes import box_corners
from sim.metrics.offroad import DrivableArea
from sim.path import PathFrame
from sim.state import RoadMap, WorldState

CURVATURE_MIN_STEP = 0.02
"""m: shorter steps (standing, creeping) have no direction to turn."""
CAR_CURVATURE = 0.2
"""1/m, a passenger car's tightest turn (a 5 m turning radius), for comparison."""


def largest_curvature(xy: np.ndarray) -> float | None:
    """1/m: the largest heading change per metre driven along ``xy (T, 2)`` metres (a path
    at the step rate; steps shorter than :data:`CURVATURE_MIN_STEP` and NaN rows left out);
    None without two steps to compare. A car turns at :data:`CAR_CURVATURE` at most: an
    attack that moves the adversary sideways at walking pace shows here
    (``attack.max_curvature``)."""
    xy = np.asarray(xy, dtype=float)
    xy = xy[np.isfinite(xy).all(axis=1)]
    step = np.diff(xy, axis=0)
    length = np.hypot(step[:, 0], step[:, 1])
    moving = length >= CURVATURE_MIN_STEP
    if moving.sum() < 2:
        return None
    heading = np.unwrap(np.arctan2(step[moving, 1], step[moving, 0]))
    between = 0.5 * (length[moving][1:] + length[moving][:-1])
    return float((np.abs(np.diff(heading)) / between).max())


OFFROAD_NOTICE = 0.3
"""m a box corner may be outside every lane and junction (the victim's ``offroad``
threshold, nuPlan's drivable-area compliance)."""
WRONG_WAY_COS = -0.5
"""cos of the angle between the adversary's heading and its lane's direction below which it
drives against the lane (more than 120 degrees off)."""


class AdversaryRoad:
    """Feed :meth:`update` the adversary's snapshots; :meth:`summary` for episode.json.

    Args:
        road_map: the network's lanes and junctions.
        shared: whether a lane id is shared with the opposite direction (a bidirectional
            lane: driving either way on it is no wrong way).
    """

    def __init__(self, road_map: RoadMap, shared: Callable[[str], bool]) -> None:
        self._area = DrivableArea(road_map)
        self._shapes = {lane.id: lane.shape for lane in road_map.lanes}
        self._frames: dict[str, PathFrame] = {}
        self._shared = shared
        self.offroad_max = 0.0
        self.offroad_time: float | None = None
        self.wrong_way_time: float | None = None
        self.wrong_way_lane = ""
        self._off = self._wrong = False

    def update(self, state: WorldState, adversary_id: str) -> list[str]:
        """The event texts of this snapshot (each once per spell off the road or against a
        lane)."""
        row = state.index(adversary_id)
        events = []
        corners = box_corners(state.xy[row], state.yaw[row], state.length[row],
                              state.width[row])
        off = float(self._area.distance_outside(corners).max())
        self.offroad_max = max(self.offroad_max, off)
        if off > OFFROAD_NOTICE and not self._off:
            self.offroad_time = self.offroad_time if self.offroad_time is not None \
                else state.time
            x, y = state.xy[row]
            events.append(f"the adversary's box left the road by {off:.1f} m at "
                          f"[{x:.1f}, {y:.1f}] (its script drives it there)")
        self._off = off > OFFROAD_NOTICE
        lane = self._wrong_lane(state, row)
        wrong = lane is not None
        if wrong and not self._wrong:
            if self.wrong_way_time is None:
                self.wrong_way_time, self.wrong_way_lane = state.time, lane
            events.append(f"the adversary drives against the direction of lane {lane} "
                          "(where its script drives it)")
        self._wrong = wrong
        return events

    def _wrong_lane(self, state: WorldState, row: int) -> str | None:
        """A lane under the adversary's centre against whose direction it drives, when every
        lane under it (outside junctions) is such a lane and none is shared with the
        opposite direction; None otherwise. Geometry, not SUMO's lane: a vehicle placed
        by its script stays mapped to its route's lane wherever it is."""
        lanes = [lane for lane in self._area.lanes_at(state.xy[row])
                 if not lane.startswith(":")]
        if not lanes or any(self._shared(lane) for lane in lanes):
            return None
        if all(self._against(lane, state, row) for lane in lanes):
            return lanes[0]
        return None

    def _against(self, lane: str, state: WorldState, row: int) -> bool:
        if lane not in self._frames:
            self._frames[lane] = PathFrame(self._shapes[lane])
        frame = self._frames[lane]
        s = frame.to_frame(state.xy[row])[0, 0]
        heading = float(frame.heading_at(np.array([s]))[0])
        return math.cos(float(state.yaw[row]) - heading) < WRONG_WAY_COS

    def summary(self) -> dict:
        """``{"offroad_max": m, "offroad_time": s of the first spell or None,
        "wrong_way_time": s or None, "wrong_way_lane": its lane or ""}``."""
        return {"offroad_max": self.offroad_max, "offroad_time": self.offroad_time,
                "wrong_way_time": self.wrong_way_time, "wrong_way_lane": self.wrong_way_lane}
