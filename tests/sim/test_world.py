"""The SUMO world: frame conversions, snapshots, placement, restart (real libsumo)."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from sim.metrics import MetricInput, build_metrics
from sim.scenario import GridNetwork
from sim.sumo_inputs import SumoInputs, grid_network
from sim.world import (
    SumoError,
    World,
    WorldOptions,
    centre_from_front,
    compass_from_yaw,
    yaw_from_compass,
)

ROUTE = ["A1B1", "B1C1"]


@pytest.fixture(scope="module")
def grid_inputs() -> SumoInputs:
    net = grid_network(GridNetwork(x_blocks=2, y_blocks=2, lanes=2, block_length=200.0,
                                   traffic_lights=False))
    return SumoInputs(net, (), ())


def test_compass_to_yaw() -> None:
    yaw = yaw_from_compass(np.array([90.0, 0.0, 180.0, 270.0]))
    expected = np.array([0.0, math.pi / 2, -math.pi / 2, math.pi])
    np.testing.assert_allclose(np.cos(yaw), np.cos(expected), atol=1e-12)
    np.testing.assert_allclose(np.sin(yaw), np.sin(expected), atol=1e-12)
    assert np.all(np.abs(yaw) <= math.pi)
    for yaw in (0.0, 1.0, -2.5, 3.0):
        assert yaw_from_compass(np.array([compass_from_yaw(yaw)]))[0] == pytest.approx(yaw)


def test_centre_is_behind_the_front_along_the_heading() -> None:
    centre = centre_from_front(np.array([[10.0, 0.0]]), np.array([math.pi / 2]), np.array([4.0]))
    np.testing.assert_allclose(centre, [[10.0, -2.0]], atol=1e-12)


def test_snapshot_of_an_east_going_vehicle(grid_inputs: SumoInputs) -> None:
    with World(grid_inputs, WorldOptions(seed=1)) as world:
        world.add_vehicle("car", ROUTE, lane=0, pos=30.0, speed=5.0)
        state = world.step()
        import libsumo

        front = np.array(libsumo.vehicle.getPosition("car"))
        i = state.index("car")
        assert state.yaw[i] == pytest.approx(0.0, abs=1e-9)
        np.testing.assert_allclose(state.xy[i], front - [state.length[i] / 2, 0.0], atol=1e-9)
        assert state.lane_id[i] == "A1B1_0"
        assert state.speed[i] == pytest.approx(5.0)


def test_move_to_places_the_centre_with_sub_lane_offset(grid_inputs: SumoInputs) -> None:
    with World(grid_inputs, WorldOptions(seed=1)) as world:
        world.add_vehicle("adv", ROUTE, lane=1, pos=30.0, speed=8.0)
        state = world.step()
        world.take_control("adv")
        start = state.xy[state.index("adv")].copy()
        for k in range(1, 40):  # drives across the junction onto the next edge
            target = start + [0.8 * k, -0.6 - 0.01 * k]
            world.move_to("adv", target, 0.05, speed=8.0)
            state = world.step()
            np.testing.assert_allclose(state.xy[state.index("adv")], target, atol=0.03)
            assert state.yaw[state.index("adv")] == pytest.approx(0.05, abs=1e-6)


def test_road_map_has_lanes_and_junctions(grid_inputs: SumoInputs) -> None:
    with World(grid_inputs, WorldOptions(seed=1)) as world:
        road = world.road_map
    lane = road.lane("A1B1_0")
    assert lane.index == 0 and lane.edge_id == "A1B1" and lane.allows_passenger
    assert lane.width == pytest.approx(3.2)
    assert not any(lane.id.startswith(":") for lane in road.lanes)
    internal = {lane.id for lane in road.internal_lanes}
    assert internal and all(lane_id.startswith(":") for lane_id in internal)
    assert internal == {lane_id for lane_id in road.graph.lanes if lane_id.startswith(":")}
    assert all(lane.width > 0 and len(lane.shape) >= 2 for lane in road.internal_lanes)
    assert len(road.junctions) >= 4
    assert road.bounds[2] > road.bounds[0]


def test_path_ahead_follows_the_route(grid_inputs: SumoInputs) -> None:
    with World(grid_inputs, WorldOptions(seed=1)) as world:
        world.add_vehicle("car", ROUTE, lane=0, pos=30.0, speed=5.0)
        world.step()
        path = world.path_ahead("car")
    assert path[0, 0] < 30.0 and path[-1, 0] > 385.0
    np.testing.assert_allclose(path[:, 1], path[0, 1])


def _headings(path: np.ndarray) -> np.ndarray:
    seg = np.diff(path, axis=0)
    seg = seg[np.linalg.norm(seg, axis=1) > 1e-6]
    return np.unwrap(np.arctan2(seg[:, 1], seg[:, 0]))


def test_path_ahead_turns_along_the_junction_lanes_and_never_backtracks(
        grid_inputs: SumoInputs) -> None:
    import libsumo

    turn = ["A1B1", "B1B0"]  # east, then right (south) at B1
    with World(grid_inputs, WorldOptions(seed=1)) as world:
        world.add_vehicle("car", turn, lane=0, pos=150.0, speed=10.0)
        world.step()
        world.take_control("car")
        path = world.path_ahead("car")
        (via,) = [link[4] for link in libsumo.lane.getLinks("A1B1_0") if link[0] == "B1B0_0"]
        via_shape = np.array(libsumo.lane.getShape(via))
        libsumo_start = np.array(libsumo.lane.getShape("A1B1_0")[0])
        inside = after = None
        for _ in range(100):  # drive through the junction, reading the path inside and after
            world.set_speed("car", 8.0)
            state = world.step()
            lane = state.lane_id[state.index("car")]
            if lane.startswith(":") and inside is None:
                inside = world.path_ahead("car")
            if lane == "B1B0_0":
                after = world.path_ahead("car")
                break
    # the curve through the junction is SUMO's internal lane, not a straight bridge
    assert all(np.min(np.linalg.norm(path - point, axis=1)) < 1e-9 for point in via_shape)
    assert inside is not None and inside[-1, 1] < path[0, 1] - 150.0  # on to the south edge
    assert _headings(path)[0] == pytest.approx(0.0, abs=1e-6)  # east
    # after the junction the path still starts on the way in: the car's rear is in the curve
    assert after is not None and np.allclose(after[0], libsumo_start)
    assert all(np.min(np.linalg.norm(after - point, axis=1)) < 1e-9 for point in via_shape)
    for p in (path, inside, after):  # ends south, turning in small steps, never back
        h = _headings(p)
        assert h[-1] == pytest.approx(-math.pi / 2, abs=0.05)
        assert np.all(np.abs(np.diff(h)) < math.pi / 4)


def test_path_ahead_of_a_loop_stops_before_the_first_repeated_edge(
        grid_inputs: SumoInputs) -> None:
    loop = ["A1B1", "B1B0", "B0A0", "A0A1"]  # clockwise around a block: right turns
    with World(grid_inputs, WorldOptions(seed=1)) as world:
        world.add_vehicle("car", loop * 3, lane=0, pos=30.0, speed=5.0)
        world.step()
        path = world.path_ahead("car")
    h = _headings(path)
    assert h[-1] - h[0] == pytest.approx(-3 * math.pi / 2, abs=0.05)  # three right turns
    assert np.linalg.norm(np.diff(path, axis=0), axis=1).sum() < 800.0  # one lap at most


def test_speed_commands_are_obeyed_even_into_a_collision(grid_inputs: SumoInputs) -> None:
    with World(grid_inputs, WorldOptions(seed=1)) as world:
        world.add_vehicle("lead", ROUTE, lane=0, pos=80.0, speed=0.0)
        world.add_vehicle("car", ROUTE, lane=0, pos=20.0, speed=10.0)
        state = world.step()
        assert state.has("car") and state.has("lead")
        world.take_control("car")
        import libsumo

        libsumo.vehicle.setSpeedMode("lead", 0)
        collided = False
        for _ in range(80):
            world.set_speed("car", 10.0)
            world.set_speed("lead", 0.0)
            state = world.step()
            assert state.speed[state.index("car")] == pytest.approx(10.0)
            collided |= bool(state.sumo_collisions)
    assert collided


def test_restart_after_close_and_ssm(grid_inputs: SumoInputs) -> None:
    """Twice (SUMO restarts after a close): "victim" at 10 m/s closes in on "lead" at 4 m/s.

    The SSM vehicle is named like every episode's victim: libsumo keeps the first
    run's ``--device.ssm.explicit`` ids for the whole process (see the next test).
    """
    for _ in range(2):
        options = WorldOptions(seed=3, ssm_vehicles=("victim",))
        with World(grid_inputs, options) as world:
            world.add_vehicle("lead", ROUTE, lane=0, pos=100.0, speed=4.0)
            world.add_vehicle("victim", ROUTE, lane=0, pos=30.0, speed=10.0)
            world.step()
            world.take_control("victim")
            world.take_control("lead")
            ssm = world.ssm("victim")  # 64 m apart: beyond the SSM device's 50 m range
            assert set(ssm) == {"minTTC", "maxDRAC", "minPET"}
            assert all(math.isnan(value) for value in ssm.values())
            metrics = build_metrics(["min_ttc"])
            ttc, drac, box_ttc = [], [], []
            for _ in range(90):  # the bumper gap shrinks from 64 m to 10 m at 6 m/s
                world.set_speed("victim", 10.0)
                world.set_speed("lead", 4.0)
                state = world.step()
                me, lead = state.index("victim"), state.index("lead")
                gap = (state.lane_position[lead] - state.length[lead]
                       - state.lane_position[me])
                closing = state.speed[me] - state.speed[lead]
                assert closing == pytest.approx(6.0)
                ttc.append(gap / closing)
                drac.append(closing**2 / (2.0 * gap))
                (value, valid), = metrics.step(MetricInput(
                    world=state, road_map=world.road_map, victim_id="victim", adversary_id=None,
                    victim_command_accel=0.0, victim_lane_changing=False, dt=0.1))[0].values()
                if valid:
                    box_ttc.append(value)
            ssm = world.ssm("victim")
        assert ssm["minTTC"] == pytest.approx(min(ttc), abs=0.01)  # SUMO rounds to 0.01
        assert ssm["maxDRAC"] == pytest.approx(max(drac), abs=0.01)
        assert math.isnan(ssm["minPET"])  # a following conflict: no crossing, no PET
        # our box TTC: the first 0.1 s step with overlapping boxes, so up to 0.1 s later
        assert 0.0 <= min(box_ttc) - ssm["minTTC"] <= 0.1 + 0.01


@pytest.mark.xfail(strict=True, reason="libsumo 1.28 keeps the first run's SSM vehicle ids; "
                   "WorldOptions.ssm_vehicles of a later World in the process are ignored")
def test_a_later_world_gets_its_own_ssm_vehicles(grid_inputs: SumoInputs) -> None:
    for vid in ("victim", "car"):
        with World(grid_inputs, WorldOptions(ssm_vehicles=(vid,))) as world:
            world.add_vehicle("lead", ROUTE, lane=0, pos=60.0, speed=0.0)
            world.add_vehicle(vid, ROUTE, lane=0, pos=30.0, speed=10.0)
            world.step()
            assert math.isfinite(world.ssm(vid)["minTTC"])  # 24 m to a standing car at 10 m/s


def test_bad_network_fails_clearly(tmp_path: Path) -> None:
    bad = tmp_path / "bad.net.xml"
    bad.write_text("<net><edge></net>")
    with pytest.raises(SumoError, match="bad.net.xml"):
        World(SumoInputs(bad, (), ()), WorldOptions())
    with World(SumoInputs(grid_network(GridNetwork(x_blocks=2, y_blocks=2)), (), ()),
               WorldOptions()) as world:
        assert world.time == 0.0


@pytest.mark.parametrize("method", ["next_edge", "route_path_from"])
def test_route_queries_on_an_unknown_vehicle_fail_clearly(grid_inputs: SumoInputs,
                                                           method: str) -> None:
    with World(grid_inputs, WorldOptions()) as world, \
            pytest.raises(SumoError, match=f"SUMO failed in {method}"):
        getattr(world, method)("nobody")


def test_one_simulation_per_process(grid_inputs: SumoInputs) -> None:
    with World(grid_inputs, WorldOptions()), pytest.raises(SumoError, match="already running"):
        World(grid_inputs, WorldOptions())
    with World(grid_inputs, WorldOptions()) as world:
        assert world.step().step == 1


def test_a_later_world_does_not_see_the_vehicles_of_an_earlier_one(
        grid_inputs: SumoInputs) -> None:
    """libsumo keeps subscription results across a close: a KeyError on a vehicle of the
    previous simulation in the next one's first snapshot."""
    with World(grid_inputs, WorldOptions()) as world:
        world.add_vehicle("old", ROUTE, lane=0, pos=30.0, speed=5.0)
        assert world.step().has("old")
    with World(grid_inputs, WorldOptions()) as world:
        assert world.snapshot().ids == ()
        assert world.step().ids == ()


def test_a_focused_world_reports_only_agents_near_its_centres(grid_inputs: SumoInputs) -> None:
    with World(grid_inputs, WorldOptions()) as world:
        world.add_vehicle("car", ROUTE, lane=0, pos=20.0, speed=0.0)
        world.add_vehicle("near", ROUTE, lane=1, pos=60.0, speed=0.0)
        world.add_vehicle("far", ["B1C1"], lane=0, pos=150.0, speed=0.0)
        state = world.step()
        assert {"car", "near", "far"} <= set(state.ids)  # unfocused: everyone
        for vid in state.ids:
            world.take_control(vid)
            world.set_speed(vid, 0.0)
        world.focus(("car", "nobody"), radius=100.0)  # absent centres are skipped
        state = world.step()
        assert set(state.ids) == {"car", "near"}
        np.testing.assert_allclose(state.xy[state.index("near")][0] - state.xy[
            state.index("car")][0], 40.0, atol=1e-6)
        world.add_focus("far")
        assert set(world.step().ids) == {"car", "near", "far"}
        # a centre moved off every lane (a scripted adversary on a lane not on its route)
        # has no context of its own but is still reported
        world.move_to("far", np.array([330.0, 150.0]), 0.0, 0.0)
        state = world.step()
        assert state.has("far") and state.lane_id[state.index("far")] == ""


def test_a_person_named_like_a_vehicle_hides_neither(grid_inputs: SumoInputs) -> None:
    """randomTrips numbers vehicles and pedestrians alike: merged into one context result,
    the person named "x" hid the car "x" (the victim could drive into it)."""
    import libsumo

    with World(grid_inputs, WorldOptions()) as world:
        world.add_vehicle("car", ROUTE, lane=0, pos=20.0, speed=0.0)
        world.add_vehicle("x", ROUTE, lane=1, pos=40.0, speed=0.0)
        libsumo.person.add("x", "A1B1", 60.0)
        libsumo.person.appendWalkingStage("x", ["A1B1"], 150.0)
        state = world.step()
        for state_now in (state, None):
            if state_now is None:
                world.focus(("car",), radius=100.0)
                state_now = world.step()
            assert {"car", "x", "person:x"} <= set(state_now.ids)
            assert state_now.kind[state_now.index("x")] == "passenger"
            assert state_now.kind[state_now.index("person:x")] == "pedestrian"


@pytest.mark.parametrize(("pos", "needed"), [(50.0, 0), (900.0, -1)])
def test_a_lane_change_is_asked_for_only_near_where_the_lane_stops_following_the_route(
        lane_drop: SumoInputs, pos: float, needed: int) -> None:
    """SUMO's best lane points to the lane that goes on from the first metre; the victim
    was told to change (a tram track lane shared with oncoming trams on a real street sent
    it out of a lane that went on along its whole route)."""
    with World(lane_drop, WorldOptions(seed=1)) as world:
        world.add_vehicle("car", ["a", "b"], lane=1, pos=pos, speed=10.0)
        state = world.step()
        road = world.road_ahead("car", state)
        assert road.lane_change_needed == needed
        assert (road.lane_end is None) == (needed == 0)
