"""The network's lanes as a graph (shapes, permissions, connections) and the paths along it.

Read once from SUMO when the world starts (:meth:`sim.world.World.lane_graph`), then
used without SUMO: the centre line a vehicle drives along its route, through the
junctions' internal lanes, built only from lanes its vehicle class may use.
"""

from __future__ import annotations

import functools
import heapq
import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from sim.path import PathFrame, clean_polyline

CONTINUATION = 80.0
"""m a lane's centre line is continued beyond its end for lane-following projections."""
WAY_IN_BACKSTOP = 30.0
"""m of straight line put behind a lane that has no usable way in (a route's first edge)."""


@dataclass(frozen=True)
class Connection:
    """A way from a normal lane onto the next normal lane.

    Attributes:
        to_lane: the normal lane reached.
        via: the internal (junction) lanes driven in between, in order.
    """

    to_lane: str
    via: tuple[str, ...]


@dataclass(frozen=True)
class LaneInfo:
    """One lane (normal or internal).

    Attributes:
        edge: its edge id.
        index: lane index on the edge (0 = rightmost).
        shape: ``(K, 2)`` centre line, metres.
        allowed: vehicle classes allowed (empty: every class not in ``disallowed``).
        disallowed: vehicle classes forbidden.
        length: m, SUMO's length of the lane, in which lane positions count (NaN: the
            shape's).
        junctions: ids of the junctions it touches: its edge's from and to junctions (a
            normal lane), the junction it lies in (an internal lane); empty: unknown.
    """

    edge: str
    index: int
    shape: np.ndarray
    allowed: frozenset[str]
    disallowed: frozenset[str]
    length: float = math.nan
    junctions: frozenset[str] = frozenset()

    @functools.cached_property
    def shape_length(self) -> float:
        """m along the shape."""
        return float(np.linalg.norm(np.diff(self.shape, axis=0), axis=1).sum())

    @property
    def scale(self) -> float:
        """Metres of shape per metre of lane position (1 where the lengths agree)."""
        return self.shape_length / self.length if self.length > 0 else 1.0

    def allows(self, vclass: str) -> bool:
        """Whether a vehicle of ``vclass`` may drive on this lane (SUMO's rule)."""
        if self.allowed:
            return vclass in self.allowed or "all" in self.allowed
        return vclass not in self.disallowed and "all" not in self.disallowed


class LaneGraph:
    """Lanes, their permissions and connections.

    Args:
        lanes: lane id -> :class:`LaneInfo` (normal and internal lanes).
        connections: normal lane id -> its :class:`Connection` s.
    """

    def __init__(self, lanes: dict[str, LaneInfo], connections: dict[str, list[Connection]]
                 ) -> None:
        self.lanes = lanes
        self.connections = connections
        self.edge_lanes: dict[str, list[str]] = {}
        for lane_id, info in sorted(lanes.items(), key=lambda item: item[1].index):
            if not lane_id.startswith(":"):
                self.edge_lanes.setdefault(info.edge, []).append(lane_id)
        self._ahead: dict[str, PathFrame | None] = {}
        self._sides: dict[str, int] = {}
        self._reach: dict[str, frozenset[str] | None] = {}
        self._meet: dict[tuple[str, str], bool] = {}

    def ahead(self, lane_id: str) -> PathFrame | None:
        """The centre line from the start of ``lane_id`` on, continued over the straightest
        connection of each lane for :data:`CONTINUATION` m beyond it, as a path frame;
        cached. None for an unknown lane or a shape of no length.

        It is where a vehicle on that lane goes if it keeps to its lane: the frame of
        lane-following projections of the others, whose routes are unknown.
        """
        if lane_id not in self._ahead:
            self._ahead[lane_id] = None
            if lane_id in self.lanes and self.lanes[lane_id].shape_length > 0:
                points, lane, reach = [self.shape(lane_id)], lane_id, 0.0
                while reach < CONTINUATION:
                    nexts = self._continuations(lane)
                    if not nexts:
                        break
                    lane = min(nexts, key=lambda c: _join_turn(points[-1], self.shape(c)))
                    points.append(self.shape(lane))
                    reach += self.lanes[lane].shape_length
                self._ahead[lane_id] = PathFrame(clean_polyline(np.concatenate(points)))
        return self._ahead[lane_id]

    def reach(self, lane_id: str) -> frozenset[str] | None:
        """The junctions an agent on ``lane_id`` touches now or soon: the lane's own and
        those of every lane it may drive onto (any connection, internal lanes included)
        within :data:`CONTINUATION` m beyond its end; cached. None when unknown (a lane not
        in the graph, or one whose junctions were not read)."""
        if lane_id not in self._reach:
            info = self.lanes.get(lane_id)
            reach = None
            if info is not None and info.junctions:
                found, seen = set(info.junctions), {lane_id}
                frontier = [(0.0, lane) for lane in self._onward(lane_id)]  # nearest first
                while frontier:
                    driven, lane = heapq.heappop(frontier)
                    if lane in seen or lane not in self.lanes:
                        continue
                    seen.add(lane)
                    found |= self.lanes[lane].junctions
                    driven += self.lanes[lane].shape_length
                    if driven < CONTINUATION:
                        for after in self._onward(lane):
                            heapq.heappush(frontier, (driven, after))
                reach = frozenset(found)
            self._reach[lane_id] = reach
        return self._reach[lane_id]

    def can_meet(self, lane_a: str, lane_b: str) -> bool:
        """Whether agents on ``lane_a`` and ``lane_b`` may touch within the next seconds: their
        :meth:`reach` es share a junction (the same edge, consecutive edges, edges into one
        junction), or either is unknown (no lane, a lane not in the graph). Roads drawn
        across each other without a junction (a bridge, a tunnel) never meet: SUMO lets
        their vehicles pass through each other. Cached per pair."""
        key = (lane_a, lane_b) if lane_a <= lane_b else (lane_b, lane_a)
        if key not in self._meet:
            reach_a, reach_b = self.reach(lane_a), self.reach(lane_b)
            self._meet[key] = reach_a is None or reach_b is None or bool(reach_a & reach_b)
        return self._meet[key]

    def _onward(self, lane_id: str) -> list[str]:
        """Every lane a connection of ``lane_id`` reaches: its internal lanes and the
        lane after them."""
        return [lane for connection in self.connections.get(lane_id, [])
                for lane in (*connection.via, connection.to_lane)]

    def index_side(self, edge: str) -> int:
        """+1 when a higher lane index of ``edge`` lies to the left (right-hand traffic), -1
        when to the right (a ``--lefthand`` network); +1 for an edge of one lane."""
        if edge not in self._sides:
            lanes = self.edge_lanes.get(edge, [])
            side = 1
            if len(lanes) >= 2:
                first, second = self.shape(lanes[0]), self.shape(lanes[1])
                if len(first) >= 2:
                    along = first[1] - first[0]
                    across = second[0] - first[0]
                    side = 1 if along[0] * across[1] - along[1] * across[0] >= 0 else -1
            self._sides[edge] = side
        return self._sides[edge]

    def _continuations(self, lane_id: str) -> list[str]:
        """The lanes a vehicle on ``lane_id`` drives onto next (the first internal lane of
        each connection of a normal lane; the next lane of an internal one)."""
        lanes = []
        for connection in self.connections.get(lane_id, []):
            lane = connection.via[0] if connection.via else connection.to_lane
            if lane in self.lanes and lane not in lanes:
                lanes.append(lane)
        return lanes

    def usable(self, lane_ids: Sequence[str], vclass: str) -> bool:
        """Whether ``vclass`` may drive every lane of ``lane_ids``."""
        return all(lane in self.lanes and self.lanes[lane].allows(vclass) for lane in lane_ids)

    def shape(self, lane_id: str) -> np.ndarray:
        return self.lanes[lane_id].shape

    def way_in(self, edge: str | None, lane_id: str, trail: Sequence[str], vclass: str
               ) -> np.ndarray:
        """``(K, 2)`` metres behind the start of ``lane_id``: the lane of ``edge`` the vehicle
        came from and the internal lanes from it into ``lane_id``.

        ``lane_id`` may be internal (the vehicle is inside a junction; the way in then
        ends before it). Among the lanes of ``edge`` linking into ``lane_id``, the one
        in ``trail`` (the lanes the vehicle drove, newest last) wins; otherwise one that
        ``vclass`` may use, the straightest join first. Without any, a straight
        :data:`WAY_IN_BACKSTOP` m line continues ``lane_id`` backwards.
        """
        candidates: list[tuple[str, tuple[str, ...]]] = []
        for start in self.edge_lanes.get(edge, []) if edge is not None else []:
            for connection in self.connections.get(start, []):
                if lane_id in connection.via:
                    candidates.append((start, connection.via[:connection.via.index(lane_id)]))
                elif connection.to_lane == lane_id:
                    candidates.append((start, connection.via))
        driven = [c for c in candidates if c[0] in trail]
        if driven:
            start, inside = max(driven, key=lambda c: _last_index(trail, c[0]))
        else:
            usable = [c for c in candidates if self.usable((c[0], *c[1]), vclass)]
            if not usable:
                return self._backstop(lane_id)
            target = self.shape(lane_id)
            start, inside = min(usable, key=lambda c: (_join_turn(self.shape(c[0]), target),
                                                      self.lanes[c[0]].index))
        return np.concatenate([self.shape(lane) for lane in (start, *inside)])

    def _backstop(self, lane_id: str) -> np.ndarray:
        shape = clean_polyline(self.shape(lane_id))
        if len(shape) < 2:
            return np.empty((0, 2))
        direction = (shape[1] - shape[0]) / np.linalg.norm(shape[1] - shape[0])
        return (shape[0] - WAY_IN_BACKSTOP * direction)[None]

    def route_path(self, lane_id: str, edges: Sequence[str], index: int, vclass: str
                   ) -> np.ndarray:
        """``(K, 2)`` metres: the centre line from the start of ``lane_id`` along ``edges``.

        Inside a junction (an internal ``lane_id``) it first follows the internal lanes
        to the next normal lane. At each junction it takes the connection to the next
        route edge, among those ``vclass`` may drive, whose target lane index is closest
        to ``index`` (the vehicle's lane index). Where none leaves the current lane (a
        lane change is due), a straight bridge leads to the next edge's usable lane of
        the closest index. A route that repeats an edge (a loop) is followed to just
        before the first repetition; ``edges`` may start with the current edge.
        """
        points = [self.shape(lane_id)]
        while lane_id.startswith(":"):
            successors = [c.to_lane for c in self.connections.get(lane_id, [])]
            if not successors:
                return np.concatenate(points)
            lane_id = successors[0]
            points.append(self.shape(lane_id))
        seen = {self.lanes[lane_id].edge}
        for edge in edges[1:] if edges and edges[0] in seen else edges:
            if edge in seen or edge not in self.edge_lanes:
                break
            seen.add(edge)
            links = [c for c in self.connections.get(lane_id, [])
                     if self.lanes[c.to_lane].edge == edge
                     and self.usable((c.to_lane, *c.via), vclass)]
            if not links:
                usable = [lane for lane in self.edge_lanes[edge] if self.lanes[lane].allows(vclass)]
                lanes = usable or self.edge_lanes[edge]
                lane_id = min(lanes, key=lambda lane: abs(self.lanes[lane].index - index))
                points.append(self.shape(lane_id))
                continue
            link = min(links, key=lambda c: abs(self.lanes[c.to_lane].index - index))
            points += [self.shape(lane) for lane in link.via]
            lane_id = link.to_lane
            points.append(self.shape(lane_id))
        return np.concatenate(points)


def _last_index(trail: Sequence[str], lane_id: str) -> int:
    return max(i for i, lane in enumerate(trail) if lane == lane_id)


def _join_turn(before: np.ndarray, after: np.ndarray) -> float:
    """rad, the heading change from the end of ``before`` to the start of ``after``."""
    before, after = clean_polyline(before), clean_polyline(after)
    if len(before) < 2 or len(after) < 2:
        return math.pi
    a, b = before[-1] - before[-2], after[1] - after[0]
    return abs(math.atan2(a[0] * b[1] - a[1] * b[0], a @ b))
