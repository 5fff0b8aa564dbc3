"""The victim's box keeps to its path's heading (sim.victim_heading)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.path import PathFrame
from sim.state import WorldState
from sim.victim_heading import (
    HEADING_SLACK,
    LANE_CHANGE_SLACK_RATE,
    LaneChangeHeading,
    clamp_heading,
)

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
