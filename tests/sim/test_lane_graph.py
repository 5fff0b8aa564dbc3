"""The lane graph: the way in behind a lane and the path along a route, per vehicle class."""

from __future__ import annotations

import numpy as np

from sim.lane_graph import WAY_IN_BACKSTOP, Connection, LaneGraph, LaneInfo


def _lane(edge: str, index: int, shape, disallowed=(), allowed=()) -> LaneInfo:
    return LaneInfo(edge=edge, index=index, shape=np.array(shape, dtype=float),
                    allowed=frozenset(allowed), disallowed=frozenset(disallowed))


def _crossing_graph() -> LaneGraph:
    """Edge ``in`` (3 lanes: 0 a closed strip 3.5 m to the right, 1 and 2 for cars) runs
    east into ``out``; every lane of ``in`` links to ``out_0`` through its own internal lane
    (as at a real intersection where a closed strip still has a connection)."""
    lanes = {
        "in_0": _lane("in", 0, [[0, -3.5], [100, -3.5]], disallowed={"all"}),
        "in_1": _lane("in", 1, [[0, 0], [100, 0]]),
        "in_2": _lane("in", 2, [[0, 3.2], [100, 3.2]]),
        ":j_0_0": _lane(":j_0", 0, [[100, -3.5], [110, 0]], disallowed={"all"}),
        ":j_1_0": _lane(":j_1", 0, [[100, 0], [110, 0]]),
        ":j_2_0": _lane(":j_2", 0, [[100, 3.2], [110, 0]]),
        "out_0": _lane("out", 0, [[110, 0], [300, 0]]),
        "bus_0": _lane("bus", 0, [[300, 0], [400, 0]], allowed={"bus"}),
        "bus_1": _lane("bus", 1, [[300, 3.2], [400, 3.2]]),
    }
    connections = {
        "in_0": [Connection("out_0", (":j_0_0",))],
        "in_1": [Connection("out_0", (":j_1_0",))],
        "in_2": [Connection("out_0", (":j_2_0",))],
        ":j_0_0": [Connection("out_0", ())], ":j_1_0": [Connection("out_0", ())],
        ":j_2_0": [Connection("out_0", ())],
        "out_0": [Connection("bus_0", ()), Connection("bus_1", ())],
    }
    return LaneGraph(lanes, connections)


def test_the_way_in_is_the_lane_driven_never_a_forbidden_one() -> None:
    graph = _crossing_graph()
    # nothing driven known (a take-over): the first lane by index is the closed strip
    way = graph.way_in("in", "out_0", (), "passenger")
    assert np.allclose(way[0], [0, 0]) and np.allclose(way[-1], [110, 0])  # in_1, straight
    driven = graph.way_in("in", "out_0", ("in_2", ":j_2_0"), "passenger")
    assert np.allclose(driven[0], [0, 3.2])  # the lane it drove, even if not the straightest
    inside = graph.way_in("in", ":j_2_0", ("in_2",), "passenger")
    np.testing.assert_allclose(inside, [[0, 3.2], [100, 3.2]])  # up to the junction lane


def test_without_a_usable_way_in_a_straight_backstop_continues_the_lane() -> None:
    graph = _crossing_graph()
    np.testing.assert_allclose(graph.way_in(None, "out_0", (), "passenger"),
                               [[110 - WAY_IN_BACKSTOP, 0]])
    np.testing.assert_allclose(graph.way_in("in", "out_0", (), "bicycle")[0], [0, 0])


def test_the_route_path_takes_only_lanes_the_class_may_use() -> None:
    graph = _crossing_graph()
    car = graph.route_path("out_0", ["out", "bus"], 0, "passenger")
    assert np.allclose(car[-1], [400, 3.2])  # bus_0 forbids cars: lane 1, whatever the index
    bus = graph.route_path("out_0", ["out", "bus"], 0, "bus")
    assert np.allclose(bus[-1], [400, 0])
    through = graph.route_path(":j_1_0", ["out", "bus"], 0, "passenger")
    assert np.allclose(through[0], [100, 0]) and np.allclose(through[-1], [400, 3.2])


def test_the_side_of_higher_lane_indices() -> None:
    graph = _crossing_graph()
    assert graph.index_side("in") == 1  # lane 1 left of lane 0 (driving east)
    lefthand = LaneGraph({"w_0": _lane("w", 0, [[0, 3.2], [100, 3.2]]),
                          "w_1": _lane("w", 1, [[0, 0], [100, 0]])}, {})
    assert lefthand.index_side("w") == -1 and lefthand.index_side("nowhere") == 1
