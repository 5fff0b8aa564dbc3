"""Boxes keep to their heading where SUMO's angle is a lane-change artefact (sim.box_heading)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.box_heading import (
    HEADING_SLACK,
    LANE_CHANGE_SLACK_RATE,
    MAX_CURVATURE,
    RELEASE,
    LaneChangeHeading,
    TrafficHeadings,
    clamp_heading,
)
from sim.path import PathFrame
from sim.state import WorldState
from sim.sumo_inputs import SumoInputs
from sim.world import World, WorldOptions

LANE = PathFrame(np.array([[0.0, 0.0], [100.0, 0.0]]))


def _state(yaw: float, speed: float) -> WorldState:
    front = np.array([[50.0, -1.6], [30.0, 1.6]])
    yaws = np.array([yaw, 0.0])
    length = np.array([5.0, 22.0])
    xy = front - 0.5 * length[:, None] * np.stack([np.cos(yaws), np.sin(yaws)], axis=1)
    return WorldState(step=0, time=0.0, ids=("victim", "tram"), xy=xy, yaw=yaws,
                      speed=np.array([speed, 0.0]), accel=np.zeros(2), length=length,
                      width=np.array([1.8, 2.4]), lane_id=("e_0", "e_1"),
                      lane_index=np.array([0, 1]), lateral_offset=np.zeros(2))


@pytest.mark.parametrize("speed", [0.0, 5.0])
def test_an_angle_sumo_left_after_a_lane_change_is_clamped_about_the_front(speed) -> None:
    """SUMO turned a victim changing lanes at standstill by 28 degrees and kept the angle as
    it drove off; its rear corner reached the next lane and the boxes reported a collision
    SUMO never had."""
    turned = _state(math.radians(-28.0), speed)
    state, turn = clamp_heading(turned, "victim", LANE, lane_changing=False)
    assert turn == pytest.approx(math.radians(-28.0) + HEADING_SLACK)
    assert state.yaw[0] == pytest.approx(-HEADING_SLACK)
    front = state.xy[0] + 2.5 * np.array([math.cos(state.yaw[0]), math.sin(state.yaw[0])])
    np.testing.assert_allclose(front, [50.0, -1.6], atol=1e-9)  # the front stays
    np.testing.assert_array_equal(state.xy[1], turned.xy[1])  # nobody else moves
    assert state.index("tram") == 1


def test_a_lane_change_at_speed_may_point_across_the_lane_and_slow_ones_less() -> None:
    angle = math.radians(-20.0)
    moving = _state(angle, 2.0)  # within 5 + 2 x 10 degrees
    assert clamp_heading(moving, "victim", LANE, lane_changing=True) == (moving, 0.0)
    standing, _ = clamp_heading(_state(angle, 0.0), "victim", LANE, lane_changing=True)
    assert standing.yaw[0] == pytest.approx(-HEADING_SLACK)
    creeping, _ = clamp_heading(_state(angle, 1.0), "victim", LANE, lane_changing=True)
    assert creeping.yaw[0] == pytest.approx(-(HEADING_SLACK + LANE_CHANGE_SLACK_RATE))


def test_an_angle_near_the_path_is_left_as_sumo_has_it() -> None:
    state = _state(0.9 * HEADING_SLACK, 0.0)
    assert clamp_heading(state, "victim", LANE, lane_changing=False) == (state, 0.0)


def test_the_clamp_holds_from_a_lane_change_until_sumo_agrees_again() -> None:
    """Only lane changes: entering a junction's curve SUMO's chord lags the path's tangent
    by 10 degrees and more, which is right (clamped, the yaw jumped: a yaw-rate firing)."""
    clamp = LaneChangeHeading("victim")
    turned = _state(math.radians(-20.0), 3.0)
    assert clamp.apply(turned, LANE, lane_changing=False) == (turned, 0.0)  # no change yet
    clamp.apply(_state(0.0, 0.0), LANE, lane_changing=True)  # a change starts
    after, turn = clamp.apply(_state(math.radians(-20.0), 0.5), LANE, lane_changing=False)
    assert turn < 0.0 and after.yaw[0] == pytest.approx(-HEADING_SLACK) and clamp.active
    agreed = _state(math.radians(-2.0), 1.0)
    assert clamp.apply(agreed, LANE, lane_changing=False) == (agreed, 0.0)
    assert not clamp.active  # released: SUMO's angle stands again
    assert clamp.apply(turned, LANE, lane_changing=False) == (turned, 0.0)


# -- SUMO's traffic ----------------------------------------------------------------------

STEP = 0.1


def _traffic(yaw: float, speed: float, lateral: float, lane: str = "e_0",
             front: tuple[float, float] = (50.0, -1.6)) -> WorldState:
    """A car of SUMO's traffic (``car``, SUMO's angle ``yaw`` rad) and the victim."""
    fronts = np.array([front, [20.0, -1.6]])
    yaws = np.array([yaw, 0.0])
    length = np.array([5.0, 5.0])
    xy = fronts - 0.5 * length[:, None] * np.stack([np.cos(yaws), np.sin(yaws)], axis=1)
    return WorldState(step=0, time=0.0, ids=("car", "victim"), xy=xy, yaw=yaws,
                      speed=np.array([speed, 0.0]), accel=np.zeros(2), length=length,
                      width=np.array([1.8, 1.8]), lane_id=(lane, "e_0"),
                      lane_index=np.array([int(lane[-1]), 0]),
                      lateral_offset=np.array([lateral, 0.0]))


def _front(state: WorldState, row: int = 0) -> np.ndarray:
    yaw = state.yaw[row]
    return state.xy[row] + 0.5 * state.length[row] * np.array([math.cos(yaw), math.sin(yaw)])


def test_a_car_of_sumos_traffic_changing_lanes_at_standstill_does_not_turn() -> None:
    """On Berlin's Dorpfeldstrasse 28 cars and bicycles of SUMO's traffic stood 30 to 58
    degrees off their lanes after a lane change begun at standstill, for up to 18 s."""
    boxes = TrafficHeadings(STEP)
    boxes.apply(_traffic(0.0, 0.0, 0.0))
    reported = []
    for k in range(1, 30):  # SUMO slides the car sideways and turns it, standing
        sumo = _traffic(math.radians(-k), 0.0, -0.1 * k, front=(50.0, -1.6 - 0.1 * k))
        ours, started = boxes.apply(sumo)
        reported += started
        assert ours.yaw[0] == 0.0
        np.testing.assert_allclose(_front(ours), _front(sumo), atol=1e-9)  # SUMO's point
        np.testing.assert_array_equal(ours.xy[1], sumo.xy[1])  # nobody else moves
    assert [vid for vid, _ in reported] == ["car"]  # one event, when it passed 5 degrees
    assert reported[0][1] == pytest.approx(-math.radians(6.0))
    for _ in range(20):  # the change over, SUMO's angle stays while the car stands
        ours, started = boxes.apply(_traffic(math.radians(-29.0), 0.0, 0.0))
        assert ours.yaw[0] == 0.0 and not started
    assert "car" in boxes.spells


def test_a_box_turns_toward_sumos_angle_no_faster_than_it_drives_then_is_released() -> None:
    boxes = TrafficHeadings(STEP)
    boxes.apply(_traffic(0.0, 0.0, 0.3))  # a lane change starts
    yaw, steps = 0.0, 0
    sumo_angle = math.radians(-20.0)
    while "car" in boxes.spells:
        ours, _ = boxes.apply(_traffic(sumo_angle, 2.0, 0.0))
        assert abs(ours.yaw[0] - yaw) <= MAX_CURVATURE * 2.0 * STEP + 1e-12
        yaw, steps = float(ours.yaw[0]), steps + 1
        assert steps < 100
    assert abs(yaw - sumo_angle) <= RELEASE
    assert steps == math.ceil((abs(sumo_angle) - RELEASE) / (MAX_CURVATURE * 2.0 * STEP))
    state = _traffic(math.radians(-30.0), 2.0, 0.0)  # released: SUMO's angle stands
    assert boxes.apply(state) == (state, [])


def test_an_angle_sumo_turns_without_a_lane_change_stands() -> None:
    """Entering a junction's curve SUMO's chord lags the tangent: right, not clamped."""
    boxes = TrafficHeadings(STEP)
    boxes.apply(_traffic(0.0, 0.5, 0.0, lane="e_0"))
    turning = _traffic(math.radians(-15.0), 0.5, 0.0, lane=":j_0_0")
    assert boxes.apply(turning) == (turning, [])
    moved = _traffic(math.radians(-15.0), 0.5, 0.0, lane="f_0")  # onto the next edge
    assert boxes.apply(moved) == (moved, [])


def test_skipped_vehicles_keep_sumos_angle() -> None:
    """The victim has its own clamp, a scripted adversary the script's angle."""
    boxes = TrafficHeadings(STEP)
    boxes.apply(_traffic(0.0, 0.0, 0.3), skip=frozenset({"car"}))
    state = _traffic(math.radians(-25.0), 0.0, 0.3)
    assert boxes.apply(state, skip=frozenset({"car"})) == (state, [])
    assert not boxes.spells


@pytest.mark.slow
def test_sumos_own_lane_change_at_standstill_leaves_the_box_on_its_lane(
        lane_drop: SumoInputs) -> None:
    """Real SUMO: a car stopped at the end of its lane, held there by a car beside it,
    changes lanes standing once that car has gone; SUMO turns it by more than 20 degrees."""
    import libsumo

    with World(lane_drop, WorldOptions(seed=1)) as world:
        world.add_vehicle("car", ["a", "b"], lane=1, pos=990.0, speed=0.0)
        world.add_vehicle("beside", ["a", "b"], lane=0, pos=985.0, speed=0.0)
        libsumo.vehicle.setSpeed("beside", 0.0)
        boxes = TrafficHeadings(STEP)
        worst_sumo = worst_ours = 0.0
        previous = None
        for n in range(100):
            if n == 30:
                libsumo.vehicle.setSpeed("beside", -1)  # SUMO drives it off
            sumo = world.step()
            in_spell = "car" in boxes.spells
            ours, _ = boxes.apply(sumo)
            row = ours.index("car")
            if ours.lane_id[row].startswith("a_") and ours.speed[row] < 0.1:
                worst_sumo = max(worst_sumo, abs(sumo.yaw[row]))
                worst_ours = max(worst_ours, abs(ours.yaw[row]))
            if in_spell:  # released, SUMO's angle stands (it jumps 12 degrees at 4.5 m/s)
                assert abs(ours.yaw[row] - previous) <= \
                    MAX_CURVATURE * ours.speed[row] * STEP + RELEASE + 1e-9
            np.testing.assert_allclose(_front(ours, row), _front(sumo, row), atol=1e-9)
            previous = float(ours.yaw[row])
        assert worst_sumo > math.radians(20.0)  # the artefact is SUMO's
        assert worst_ours < math.radians(1.0)
        assert ours.lane_id[row] == "b_0" and not boxes.spells  # released on its way
