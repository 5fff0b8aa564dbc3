"""Adversary trajectories: cut-in profile, C1 spline through the waypoints, frozen past."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from sim.adversary import (
    Adversary,
    MonotoneCubic,
    cut_in_waypoint_count,
    cut_in_waypoints,
    smoothstep,
    waypoints_in_world,
)
from sim.path import PathFrame
from sim.scenario import AdversaryConfig, CutIn


def test_cut_in_waypoints_move_from_where_it_entered_to_the_victims_lane() -> None:
    config = AdversaryConfig(lane_offset=1, gap=14.0, behaviour="cut_in",
                             cut_in=CutIn(start=1.0, duration=2.0, speed=7.0))
    sd = cut_in_waypoints(config, start=(13.6, 3.2), count=10)
    np.testing.assert_allclose(sd[:, 0], 13.6 + 3.5 * np.arange(10))
    np.testing.assert_allclose(sd[:3, 1], 3.2)
    assert sd[4, 1] == pytest.approx(1.6)
    np.testing.assert_allclose(sd[6:, 1], 0.0)
    # on a left-hand network lane 1 is to the right: the measured start has d < 0
    np.testing.assert_allclose(cut_in_waypoints(config, (14.0, -3.2), 10)[:3, 1], -3.2)
    kept = AdversaryConfig(lane_offset=1, gap=14.0, behaviour="cut_in",
                           cut_in=CutIn(keep_lane=True))
    np.testing.assert_allclose(cut_in_waypoints(kept, (14.0, 3.2), 10)[:, 1], 3.2)


def test_smoothstep_ends() -> None:
    np.testing.assert_allclose(smoothstep(np.array([-1.0, 0.0, 0.5, 1.0, 2.0])),
                               [0, 0, 0.5, 1, 1])


def test_spline_passes_through_waypoints_with_continuous_velocity() -> None:
    points = np.array([[0, 0], [4, 0], [8, 1], [12, 3], [16, 3]], dtype=float)
    spline = MonotoneCubic(points)
    for k, p in enumerate(points):
        np.testing.assert_allclose(spline.evaluate(0.5 * k)[0], p, atol=1e-9)
    for k in range(1, 4):
        before = spline.evaluate(0.5 * k - 1e-7)[1]
        after = spline.evaluate(0.5 * k + 1e-7)[1]
        np.testing.assert_allclose(before, after, atol=1e-4)
    np.testing.assert_allclose(spline.evaluate(0.0)[1], [8.0, 0.0])


def test_past_the_last_waypoint_the_motion_goes_on_at_the_final_velocity() -> None:
    points = np.array([[0, 0], [4, 0], [8, 1], [12, 3]], dtype=float)
    spline = MonotoneCubic(points)  # 1.5 s long; final velocity (12 - 8, 3 - 1) / 0.5
    end, velocity, _ = spline.evaluate(1.5)
    np.testing.assert_allclose(velocity, [8.0, 4.0], atol=1e-6)
    later, later_velocity, later_accel = spline.evaluate(3.5)
    np.testing.assert_allclose(later, end + 2.0 * velocity, atol=1e-9)
    np.testing.assert_allclose(later_velocity, velocity)
    np.testing.assert_allclose(later_accel, 0.0)
    just_after = spline.evaluate(1.5 + 1e-7)[0]
    np.testing.assert_allclose(just_after, end, atol=1e-5)  # no jump at the end


def _scripted(points: np.ndarray, follow_leader: bool = True) -> Adversary:
    config = AdversaryConfig(behaviour="waypoints", waypoints=((0, 0), (1, 0)),
                             follow_leader=follow_leader)
    adversary = Adversary("adversary", config)
    adversary.plan(points, start_time=0.0, heading=0.0)
    return adversary


def test_state_at_gives_speed_yaw_and_acceleration_of_the_spline() -> None:
    s = np.arange(8) * 5.0
    adversary = _scripted(np.stack([s, np.zeros(8)], axis=1))
    state = adversary.state_at(1.25)
    np.testing.assert_allclose(state.centre, [12.5, 0.0], atol=1e-9)
    assert state.yaw == pytest.approx(0.0) and state.speed == pytest.approx(10.0)
    assert state.accel == pytest.approx(0.0, abs=1e-9)


def test_waypoints_of_every_frame_in_the_world() -> None:
    north = PathFrame(np.array([[0.0, 0.0], [0.0, 100.0]]))  # a north-going lane
    victim = AdversaryConfig(behaviour="waypoints", waypoints=((10.0, 3.2), (15.0, 3.2)))
    np.testing.assert_allclose(
        waypoints_in_world(victim, np.array([-3.2, 30.0]), (north, 20.0)),
        [[-3.2, 30.0], [-3.2, 35.0]], atol=1e-9)
    east = PathFrame(np.array([[0.0, 50.0], [200.0, 50.0]]))  # its own route, crossing
    route = dataclasses.replace(victim, waypoint_frame="route", waypoints=((0, 0), (5, -1)))
    np.testing.assert_allclose(
        waypoints_in_world(route, np.array([40.0, 50.2]), (north, 20.0), east),
        [[40.0, 50.0], [45.0, 49.0]], atol=1e-9)
    world = dataclasses.replace(victim, waypoint_frame="world", waypoints=((1, 2), (3, 4)))
    np.testing.assert_allclose(waypoints_in_world(world, np.zeros(2), (north, 0.0)),
                               [[1, 2], [3, 4]])
    cut = AdversaryConfig(behaviour="cut_in", cut_in=CutIn(start=0.0, duration=1.0, speed=6.0))
    xy = waypoints_in_world(cut, np.array([-3.2, 30.0]), (north, 20.0))
    np.testing.assert_allclose(xy[0], [-3.2, 30.0], atol=1e-9)
    np.testing.assert_allclose(xy[-1, 0], 0.0, atol=1e-9)  # in the victim's lane
    assert len(xy) == cut_in_waypoint_count(cut)  # not one per step of a long episode


def test_driven_waypoints_are_frozen() -> None:
    adversary = _scripted(np.array([[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]]))
    for _ in range(5):  # one 0.5 s tick: waypoints 0 and 1 are reached
        adversary.advance(0.1)
    with pytest.raises(ValueError, match="already driven"):
        adversary.replace_waypoints(1, np.array([[6.0, 1.0]]))
    adversary.replace_waypoints(2, np.array([[10.0, 1.0], [15.0, 1.0]]))
    assert adversary.waypoints.shape == (4, 2)


def test_a_scripted_stop_stays_a_stop_without_driving_backwards() -> None:
    """A Catmull-Rom spline overshot [.., 33, 34, 34, 34]: it drove 7 cm back and SUMO
    turned the car around (its yaw flipped by pi, a phantom collision followed)."""
    s = np.array([25, 28, 31, 33, 34, 34, 34, 34], dtype=float)
    adversary = _scripted(np.stack([s, np.zeros_like(s)], axis=1))
    times = np.arange(0.0, 3.5, 0.01)
    states = [adversary.state_at(t) for t in times]
    x = np.array([state.centre[0] for state in states])
    assert (np.diff(x) >= -1e-12).all() and x.max() == pytest.approx(34.0)
    assert all(state.yaw == 0.0 for state in states)  # the yaw never turns around
    assert max(state.speed for state in states if state.centre[0] >= 34.0 - 1e-12) < 1e-9


def test_each_coordinate_stays_between_consecutive_waypoints() -> None:
    rng = np.random.default_rng(0)
    points = np.cumsum(rng.normal(size=(12, 2)) * 3.0, axis=0)
    spline = MonotoneCubic(points)
    for k in range(len(points) - 1):
        for t in np.linspace(0.5 * k, 0.5 * (k + 1), 11):
            position = spline.evaluate(t)[0]
            low, high = np.minimum(points[k], points[k + 1]), np.maximum(points[k], points[k + 1])
            assert ((position >= low - 1e-9) & (position <= high + 1e-9)).all()


def _world_with(adversary_x: float, others: dict[str, tuple[float, float, float]]):
    """The adversary at (``adversary_x``, 0) heading east, plus ``others``: id -> (x, y,
    speed) heading east."""
    from sim.state import WorldState

    cars = {"adversary": (adversary_x, 0.0, 0.0), **others}
    values = np.array(list(cars.values()), dtype=float)
    n = len(cars)
    return WorldState(step=0, time=0.0, ids=tuple(cars), xy=values[:, :2].copy(),
                      yaw=np.zeros(n), speed=values[:, 2].copy(), accel=np.zeros(n),
                      length=np.full(n, 5.0), width=np.full(n, 1.8),
                      lane_id=("e_0",) * n, lane_index=np.zeros(n, dtype=int),
                      lateral_offset=np.zeros(n))


def _drive(adversary: Adversary, others, seconds: float) -> list:
    states = []
    for _ in range(round(seconds / 0.1)):
        world = _world_with(float(adversary.current.centre[0]), others)
        states.append(adversary.advance(0.1, world))
    return states


def test_a_scripted_adversary_follows_a_standing_leader_on_its_path() -> None:
    """A script at 10 m/s through a queue: it slows and stops behind the standing car,
    on its path, instead of driving through it (SUMO logged hundreds of collisions)."""
    line = np.stack([np.arange(40) * 5.0, np.zeros(40)], axis=1)
    adversary = _scripted(line)
    states = _drive(adversary, {"queue": (60.0, 0.0, 0.0)}, 12.0)
    x = np.array([state.centre[0] for state in states])
    assert x.max() < 60.0 - 5.0  # bumpers never touch
    assert x.max() > 60.0 - 5.0 - 4.0  # it closed up to a standstill gap
    assert states[-1].speed < 0.1 and adversary.leader == "queue"
    np.testing.assert_allclose([state.centre[1] for state in states], 0.0)  # on its path
    assert np.all(np.diff(x) >= -1e-9)
    assert min(state.accel for state in states) >= -8.0 - 1e-9
    # the leader gone, it speeds up smoothly until it runs in step with its script again
    resumed = _drive(adversary, {}, 10.0)
    speeds = np.array([state.speed for state in resumed])
    assert np.all(np.diff(speeds) <= 2.0 * 0.1 + 1e-9)
    assert speeds[-1] == pytest.approx(10.0) and adversary.leader == ""


def test_without_follow_leader_the_script_keeps_its_timing() -> None:
    line = np.stack([np.arange(40) * 5.0, np.zeros(40)], axis=1)
    adversary = _scripted(line, follow_leader=False)
    states = _drive(adversary, {"queue": (60.0, 0.0, 0.0)}, 8.0)
    assert adversary.script_time == pytest.approx(8.0)
    assert states[-1].centre[0] == pytest.approx(80.0)


def test_an_agent_alongside_or_beside_the_path_is_no_leader() -> None:
    line = np.stack([np.arange(40) * 5.0, np.zeros(40)], axis=1)
    adversary = _scripted(line)
    _drive(adversary, {"beside": (2.0, 0.0, 10.0), "next_lane": (20.0, 3.2, 0.0)}, 2.0)
    assert adversary.script_time == pytest.approx(2.0) and adversary.leader == ""


def test_speeds_given_at_the_waypoints_are_the_scripts_speeds_there() -> None:
    """A recorded path: SUMO braking from 14 to 10 m/s over 2 s passes waypoints 6.5, 6,
    5.5 and 5 m apart; the spline's own tangents (secants, harmonic means) start at 13 m/s,
    a jump of 10 m/s^2 from the 14 m/s it entered at in one 0.1 s step."""
    speeds = np.array([14.0, 12.0, 11.0, 10.5, 10.0])
    xy = np.stack([np.cumsum([0.0, 6.5, 6.0, 5.5, 5.0]), np.zeros(5)], axis=1)
    adversary = Adversary("adv", AdversaryConfig(behaviour="waypoints", waypoints=((0, 0),)))
    adversary.plan(xy, 10.0, 0.0)
    assert adversary.state_at(10.0).speed == pytest.approx(13.0)
    adversary.plan(xy, 10.0, 0.0, speeds)
    for k, speed in enumerate(speeds):
        state = adversary.state_at(10.0 + 0.5 * k)
        np.testing.assert_allclose(state.centre, xy[k], atol=1e-12)
        assert state.speed == pytest.approx(speed) and state.yaw == pytest.approx(0.0)


def test_a_replan_keeps_the_driven_motion_and_its_velocity() -> None:
    """Replanning from the first undriven waypoint used to change the spline's tangent at
    the last driven one (10 -> 7.5 m/s between two 0.1 s steps, 25 m/s^2)."""
    adversary = _scripted(np.array([[5.0 * k, 0.0] for k in range(8)]))  # 10 m/s east
    for _ in range(10):  # to waypoint 2, at 1.0 s
        adversary.advance(0.1)
    before = [adversary.state_at(t) for t in (0.5, 0.9, 1.0)]
    # slower (7.5 m/s) and sideways: the old code's tangent at waypoint 2 became 8.6 m/s
    adversary.replace_waypoints(3, np.array([[13.75, 0.3], [17.5, 0.8], [21.25, 1.3]]))
    after = [adversary.state_at(t) for t in (0.5, 0.9, 1.0)]
    for old, new in zip(before, after, strict=True):  # nothing driven changes, nor its speed
        np.testing.assert_allclose(new.centre, old.centre, atol=1e-12)
        assert (new.speed, new.yaw) == pytest.approx((old.speed, old.yaw), abs=1e-12)
    assert after[-1].speed == pytest.approx(10.0)
    assert adversary.state_at(1.5).centre[1] == pytest.approx(0.3)  # the new plan is driven


def test_rebase_puts_the_grid_on_now_without_a_jump() -> None:
    adversary = _scripted(np.array([[5.0 * k, 0.0] for k in range(6)]))
    for _ in range(3):
        adversary.advance(0.1)
    before = adversary.current
    adversary.rebase(adversary.start_time + adversary.script_time)
    assert adversary.script_time == 0.0
    np.testing.assert_allclose(adversary.waypoints[0], before.centre, atol=1e-9)
    after = adversary.advance(0.1)
    assert after.speed == pytest.approx(before.speed, abs=1e-6)
    # 0.3 s, then 0.5 s more, at 10 m/s
    np.testing.assert_allclose(adversary.waypoints[1], [3.0 + 5.0, 0.0], atol=1e-6)


def test_a_lane_keeping_script_goes_on_round_the_bend_to_the_episodes_end() -> None:
    """A keep-lane cut-in on a curved road: past its lateral move the script carries on
    along the victim's path at its lane offset (it drove straight off the road before,
    at its final velocity), for as long as the episode and not past the path's end."""
    angle = np.linspace(0.0, np.pi / 2, 60)
    bend = PathFrame(np.stack([200.0 * np.sin(angle), 200.0 * (1 - np.cos(angle))], axis=1))
    cut = AdversaryConfig(behaviour="cut_in",
                          cut_in=CutIn(start=0.0, duration=1.0, speed=8.0, keep_lane=True))
    start = bend.to_xy(np.array([[30.0, 3.2]]))[0][0]
    xy = waypoints_in_world(cut, start, (bend, 10.0), cover=20.0)
    assert len(xy) == 41  # 20 s at 2 Hz, the start included
    sd = bend.to_frame(xy)
    np.testing.assert_allclose(sd[:, 1], 3.2, atol=0.05)  # in its lane all the way
    np.testing.assert_allclose(np.diff(sd[:, 0]), 4.0 * (200 - 3.2) / 200, rtol=0.02)
    longer = waypoints_in_world(cut, start, (bend, 10.0), cover=1e9)  # bounded by the path
    last = bend.to_frame(longer[-1:])[0, 0]
    assert bend.length < last <= bend.length + 2 * 4.0  # one or two waypoints past its end


def test_a_lane_keeping_script_follows_its_own_lane_where_the_victims_path_jogs() -> None:
    """Where lanes change number and width the victim's path jogs 1.5 m sideways within 3 m;
    a constant 3.2 m offset from it folds back there (the adversary reversed at 93 m/s^2 on a
    real network). Given its own lane, a lane-keeping cut-in drives along that."""
    victim_path = PathFrame(np.array([[0.0, 0.0], [100.0, 0.0], [103.0, -1.5], [300.0, -1.5]]))
    own_lane = PathFrame(np.array([[0.0, 3.2], [300.0, 3.2]]))
    cut = AdversaryConfig(behaviour="cut_in",
                          cut_in=CutIn(start=0.0, duration=1.0, speed=8.0, keep_lane=True))
    start = np.array([60.0, 3.2])
    offset = waypoints_in_world(cut, start, (victim_path, 0.0), cover=20.0)
    assert (np.diff(offset[:, 0]) < 0.0).any() or np.abs(np.diff(offset[:, 1])).max() > 1.0
    xy = waypoints_in_world(cut, start, (victim_path, 0.0), own_lane, cover=20.0)
    np.testing.assert_allclose(xy[:, 1], 3.2, atol=1e-9)  # in its own lane all the way
    np.testing.assert_allclose(np.diff(xy[:, 0]), 4.0, atol=1e-9)  # 8 m/s at 2 Hz
