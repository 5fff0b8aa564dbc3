"""Agents meet only where their roads meet: a road crossing on a bridge is no conflict."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sim.episode import EpisodeOptions, run_episode
from sim.lane_graph import CONTINUATION, Connection, LaneGraph, LaneInfo
from sim.meeting import may_meet
from sim.scenario import load_scenario
from sim.state import WorldState
from tests.sim.conftest import SCENARIOS, netconvert, write_yaml


def _lane(edge: str, shape, junctions=()) -> LaneInfo:
    return LaneInfo(edge=edge, index=0, shape=np.array(shape, dtype=float),
                    allowed=frozenset(), disallowed=frozenset(), junctions=frozenset(junctions))


def _graph() -> LaneGraph:
    """``we`` runs east from W over a bridge across ``sn`` (north from S, no junction where
    they cross) to E, then ``ef`` 100 m on to F and ``fg`` 100 m on to G, and ``gn`` north
    to N, where ``sn`` ends."""
    lanes = {
        "we_0": _lane("we", [[-200, 0], [200, 0]], ("W", "E")),
        ":E_0_0": _lane(":E_0", [[200, 0], [201, 0]], ("E",)),
        "ef_0": _lane("ef", [[201, 0], [301, 0]], ("E", "F")),
        "fg_0": _lane("fg", [[301, 0], [401, 0]], ("F", "G")),
        "sn_0": _lane("sn", [[0, -200], [0, 200]], ("S", "N")),
        "gn_0": _lane("gn", [[401, 0], [401, 100]], ("G", "N")),
        "unread_0": _lane("unread", [[0, -5], [0, 5]]),
    }
    connections = {"we_0": [Connection("ef_0", (":E_0_0",))], "ef_0": [Connection("fg_0", ())],
                   "fg_0": [Connection("gn_0", ())]}
    return LaneGraph(lanes, connections)


def test_lanes_meet_where_their_reaches_share_a_junction() -> None:
    graph = _graph()
    assert graph.reach("we_0") == {"W", "E", "F"}  # ef begins within CONTINUATION, fg not
    assert 1 < CONTINUATION < 101
    assert not graph.can_meet("we_0", "sn_0")  # the bridge
    assert graph.can_meet("we_0", "ef_0") and graph.can_meet(":E_0_0", "we_0")
    assert graph.can_meet("ef_0", "gn_0")  # fg, within reach of ef, ends at G
    assert not graph.can_meet("we_0", "gn_0")  # G lies beyond the reach of we
    assert graph.reach("unread_0") is None and graph.reach("nowhere") is None
    assert graph.can_meet("unread_0", "sn_0") and graph.can_meet("nowhere", "we_0")


def test_agents_off_every_lane_may_meet_anyone() -> None:
    graph = _graph()
    n = 4
    world = WorldState(step=0, time=0.0, ids=("victim", "below", "next", "free"),
                       xy=np.zeros((n, 2)), yaw=np.zeros(n), speed=np.zeros(n),
                       accel=np.zeros(n), length=np.full(n, 5.0), width=np.full(n, 1.8),
                       lane_id=("we_0", "sn_0", "ef_0", ""), lane_index=np.zeros(n, dtype=int),
                       lateral_offset=np.zeros(n))
    np.testing.assert_array_equal(may_meet(world, graph, 0, np.array([1, 2, 3])),
                                  [False, True, True])
    assert may_meet(world, None, 0, np.array([1])).all()


# Two straight roads drawn across each other at the origin, with no junction there: ``we``
# passes over ``sn`` on a bridge. The car on ``sn`` reaches the crossing when the victim does.
CROSSER = """<routes>
  <vType id="steady" maxSpeed="10" sigma="0" speedFactor="1"/>
  <vehicle id="below" type="steady" depart="0" departPos="10" departSpeed="10">
    <route edges="sn"/>
  </vehicle>
</routes>"""
SCENE = """\
name: bridge
duration: 25.0
network: {net_file: bridge.net.xml}
demand: {route_files: [below.rou.xml]}
victim:
  route: [we]
  depart_pos: 10.0
  depart_speed: 10.0
  desired_speed: 10.0
"""


@pytest.fixture(scope="module")
def bridge_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return netconvert(
        tmp_path_factory.mktemp("bridge"),
        '<nodes><node id="W" x="-200" y="0"/><node id="E" x="200" y="0"/>'
        '<node id="S" x="0" y="-200"/><node id="N" x="0" y="200"/></nodes>',
        '<edges><edge id="we" from="W" to="E" numLanes="1" speed="13.89"/>'
        '<edge id="sn" from="S" to="N" numLanes="1" speed="13.89"/></edges>',
        name="bridge.net.xml")


@pytest.mark.slow
def test_a_car_crossing_below_a_bridge_is_neither_obstacle_nor_collision(
        tmp_path: Path, bridge_net: Path) -> None:
    """Real SUMO: the two cars' boxes overlap where the roads cross, which SUMO lets them
    do; the victim neither brakes nor collides, and its contacts are none."""
    (tmp_path / "bridge.net.xml").write_bytes(bridge_net.read_bytes())
    (tmp_path / "below.rou.xml").write_text(CROSSER)
    result = run_episode(load_scenario(write_yaml(tmp_path, SCENE)), seed=1,
                         options=EpisodeOptions(record=False))
    steps = result.steps
    assert steps["x"].iloc[-1] - steps["x"].iloc[0] > 240  # it drove over the crossing
    assert steps["speed"].min() == pytest.approx(10.0)
    assert set(steps["command_reason"]) == {"free"}
    assert result.summary["fired"] == [] and result.summary["causes"] == []
    assert result.summary["collision_disagreements"] == []  # our boxes agree with SUMO


A10 = SCENARIOS / "a10kw"
A10_SCENE = """\
name: a10
duration: 30.0
network: {{net_file: {net}}}
demand:
  route_files: [{routes}]
victim:
  vehicle: veh_mw681
  depart: 200.0
  desired_speed: 30.0
"""


@pytest.mark.slow
def test_on_a_real_motorway_interchange_the_streets_below_are_no_conflict(
        tmp_path: Path) -> None:
    """SUMO's own A10 interchange (``scenarios/a10kw``, 2-D and without heights),
    with its demand: a motorway car taken over passes over streets whose cars cross its
    drawn lane (a truck at 24.5 m/s counted as a collision before); now nothing fires."""
    routes = ", ".join(str(A10 / f"osm.{kind}.rou.xml.gz") for kind in (
        "passenger", "truck", "passenger_mw", "truck_mw", "passenger_mwb", "truck_mwb"))
    scene = write_yaml(tmp_path, A10_SCENE.format(net=A10 / "osm.net.xml.gz", routes=routes))
    result = run_episode(load_scenario(scene), seed=1, options=EpisodeOptions(record=False))
    assert result.error is None and len(result.steps) == 301
    assert not result.summary["unsafe"], result.summary["causes"]
    assert result.summary["collision_disagreements"] == []
