"""Immutable snapshots of the simulated world, free of any SUMO type.

Everything downstream of :mod:`sim.world` (history, victim, adversary,
metrics, recording) reads these objects only. Positions are vehicle *centres*
in metres, yaw is in radians in the math convention (0 = +x, counter-clockwise).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from sim.lane_graph import LaneGraph

PREDICTION_DT = 0.5
"""s between prediction ticks (2 Hz, the predictors' rate)."""
SUMO_LANE_WIDTH = 3.2
"""m, SUMO's default lane width (where a lane's own is not known, e.g. inside junctions)."""
PASSENGER = "passenger"
PEDESTRIAN = "pedestrian"
"""The ``kind`` of a person on foot (persons riding a vehicle are that vehicle)."""
PERSON_PREFIX = "person:"
"""Persons' ids in a :class:`WorldState` (SUMO keeps vehicle and person ids apart)."""


@dataclass(frozen=True)
class WorldState:
    """All vehicles at one simulation step.

    Attributes:
        step: simulation step index (0-based).
        time: simulation time in seconds.
        ids: ``(N,)`` vehicle ids.
        xy: ``(N, 2)`` centre positions, metres.
        yaw: ``(N,)`` heading, radians, math convention.
        speed: ``(N,)`` m/s.
        accel: ``(N,)`` longitudinal acceleration, m/s^2.
        length: ``(N,)`` metres.
        width: ``(N,)`` metres.
        lane_id: ``(N,)`` SUMO lane id ("" when off any lane).
        lane_index: ``(N,)`` lane index within the edge (-1 when unknown).
        lateral_offset: ``(N,)`` lateral offset from the lane centre, metres.
        sumo_collisions: pairs ``(collider, victim)`` SUMO reported this step.
        kind: ``(N,)`` SUMO vehicle class (``passenger``, ``bus``, ``bicycle``, ...) or
            :data:`PEDESTRIAN` for a person on foot; empty: every agent a passenger car.
        lane_position: ``(N,)`` metres of the front along the lane (NaN when unknown).
    """

    step: int
    time: float
    ids: tuple[str, ...]
    xy: np.ndarray
    yaw: np.ndarray
    speed: np.ndarray
    accel: np.ndarray
    length: np.ndarray
    width: np.ndarray
    lane_id: tuple[str, ...]
    lane_index: np.ndarray
    lateral_offset: np.ndarray
    sumo_collisions: tuple[tuple[str, str], ...] = ()
    kind: tuple[str, ...] = ()
    lane_position: np.ndarray | None = None
    _index: dict[str, int] = field(default_factory=dict, repr=False, compare=False)

    def __post_init__(self) -> None:
        self._index.update({vid: i for i, vid in enumerate(self.ids)})
        if not self.kind:
            object.__setattr__(self, "kind", (PASSENGER,) * len(self.ids))
        if self.lane_position is None:
            object.__setattr__(self, "lane_position", np.full(len(self.ids), np.nan))
        for arr in (self.xy, self.yaw, self.speed, self.accel, self.length, self.width):
            arr.setflags(write=False)

    def __len__(self) -> int:
        return len(self.ids)

    def is_vehicle(self) -> np.ndarray:
        """``(N,)`` bool, True for vehicles (False for persons on foot)."""
        return np.array([kind != PEDESTRIAN for kind in self.kind], dtype=bool)

    def has(self, vehicle_id: str) -> bool:
        return vehicle_id in self._index

    def index(self, vehicle_id: str) -> int:
        """Row of ``vehicle_id``; KeyError naming the id when absent."""
        try:
            return self._index[vehicle_id]
        except KeyError:
            message = f"vehicle {vehicle_id!r} is not in the world at step {self.step}"
            raise KeyError(message) from None


@dataclass(frozen=True)
class Lane:
    """One lane of the road network.

    Attributes:
        id: SUMO lane id.
        edge_id: SUMO edge id.
        index: lane index on its edge (0 = rightmost).
        shape: ``(K, 2)`` centre line, metres.
        width: metres.
        allows_passenger: whether passenger cars may drive on it.
    """

    id: str
    edge_id: str
    index: int
    shape: np.ndarray
    width: float
    allows_passenger: bool


@dataclass(frozen=True)
class RoadMap:
    """Static geometry of the network, read once when the world starts.

    Attributes:
        lanes: every non-internal lane.
        junctions: ``(K, 2)`` polygons of the junction areas, metres.
        bounds: ``(xmin, ymin, xmax, ymax)`` metres.
        graph: every lane (internal ones too) with its connections, when known.
        internal_lanes: the lanes inside junctions (drivable; SUMO's junction polygon need
            not hold them: on a Berlin network a turn's internal lane ran 1.3 m outside it).
    """

    lanes: tuple[Lane, ...]
    junctions: tuple[np.ndarray, ...]
    bounds: tuple[float, float, float, float]
    graph: LaneGraph | None = None
    internal_lanes: tuple[Lane, ...] = ()

    def lane(self, lane_id: str) -> Lane:
        for lane in self.lanes:
            if lane.id == lane_id:
                return lane
        raise KeyError(f"lane {lane_id!r} is not in the road map")


@dataclass(frozen=True)
class RoadAhead:
    """What the network says about the victim's road ahead (read from SUMO each step).

    Attributes:
        red_light: m to the next red or yellow light, None when there is none.
        lane_change_needed: lane indices to move (+ = higher index) to stay on the route.
        speed_limit: m/s on the current lane.
        turn: (m to the next junction, m/s SUMO allows through it), None when none is ahead.
        lane_end: m to where the current lane stops following the route (a needed lane
            change must be made before it), None when no change is needed.
        index_side: +1 when a higher lane index lies to the left, -1 when to the right
            (left-hand traffic).
    """

    red_light: float | None = None
    lane_change_needed: int = 0
    speed_limit: float = math.inf
    turn: tuple[float, float] | None = None
    lane_end: float | None = None
    index_side: int = 1
