"""The prediction-aware victim planner on synthetic snapshots."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

import predictors
from sim.history import AgentHistory
from sim.path import PathFrame
from sim.scenario import VictimConfig
from sim.state import WorldState
from sim.victim import (
    MAX_COMFORT_JERK,
    MAX_EMERGENCY_RELEASE_JERK,
    MAX_RELEASE_JERK,
    MAX_RISE_JERK,
    RoadAhead,
    Victim,
)

CONFIG = VictimConfig(route=("e",), desired_speed=10.0)
STRAIGHT = PathFrame(np.array([[-100.0, 0.0], [500.0, 0.0]]))


def world(step: int, cars: dict[str, tuple[float, float, float]]) -> WorldState:
    """``cars``: id -> (x, y, speed) heading east."""
    n = len(cars)
    values = np.array(list(cars.values()), dtype=float).reshape(n, 3)
    return WorldState(
        step=step, time=0.5 * step, ids=tuple(cars), xy=values[:, :2].copy(), yaw=np.zeros(n),
        speed=values[:, 2].copy(), accel=np.zeros(n), length=np.full(n, 5.0),
        width=np.full(n, 1.8), lane_id=("e_0",) * n, lane_index=np.zeros(n, dtype=int),
        lateral_offset=np.zeros(n),
    )


def _victim_after(lateral_per_tick: float) -> tuple[Victim, WorldState]:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    history = AgentHistory(P=6, radius=50.0)
    for k in range(6):
        state = world(k, {"victim": (5.0 * k, 0.0, 10.0),
                          "other": (15.0 + 4.0 * k, 4.2 - lateral_per_tick * k, 8.0)})
        history.push(state)
    victim.predict(history, state, STRAIGHT)
    return victim, state


def test_a_predicted_cut_in_makes_the_victim_brake() -> None:
    victim, state = _victim_after(lateral_per_tick=0.3)
    assert victim.intruders == ("other",)
    assert victim.predictions["other"].shape == (6, 2)
    commands = [victim.command(state, STRAIGHT, RoadAhead()) for _ in range(10)]
    assert {c.reason for c in commands} == {"intruder"}
    # 5 m ahead, 2 m/s slower: a comfortable stop suffices, so the victim eases into
    # comfortable braking (IDM's harder braking is capped: the intrusion is only predicted)
    assert commands[0].accel == pytest.approx(-MAX_COMFORT_JERK * 0.1)
    assert commands[-1].accel == pytest.approx(-CONFIG.comfort_decel)
    assert commands[0].speed == pytest.approx(10.0 + 0.1 * commands[0].accel)


def _fast_victim_beside_a_slow_merger(lateral_now: float) -> tuple[Victim, WorldState]:
    """The victim at 25 m/s; a car 35 m ahead at 8 m/s, ``lateral_now`` m left of its lane
    centre and closing sideways at 0.4 m/s (as a car on an on-ramp drawn straight at the
    motorway, which constant velocity carries on across the victim's lane)."""
    fast = VictimConfig(route=("e",), desired_speed=25.0)
    victim = Victim("victim", fast, predictors.load("cv"), step_length=0.1)
    history = AgentHistory(P=6, radius=50.0)
    for k in range(6):
        state = world(k, {"victim": (12.5 * k, 0.0, 25.0),
                          "merger": (77.5 + 4.0 * k, lateral_now + 0.2 * (5 - k), 8.0)})
        history.push(state)
    victim.predict(history, state, STRAIGHT)
    return victim, state


@pytest.mark.parametrize(("lateral_now", "entry", "emergency"),
                         [(3.1, 1.5, False), (2.6, 0.25, True)])
def test_a_predicted_intrusion_brakes_as_hard_as_it_is_near(
        lateral_now: float, entry: float, emergency: bool) -> None:
    """Closing at 17 m/s on a car 30 m ahead needs 4.8 m/s^2 once it is in the lane; while
    its entry is only predicted 1.5 s away the victim brakes at most part way to its
    emergency deceleration (as for the ``predicted`` rule), within 0.5 s at once in full."""
    victim, state = _fast_victim_beside_a_slow_merger(lateral_now)
    assert victim.intruders == ("merger",)
    assert victim.intrusion_times["merger"] - state.time == pytest.approx(entry, abs=0.051)
    command = victim.command(state, STRAIGHT, RoadAhead())
    if emergency:
        assert command.reason == "emergency"
        assert command.accel == pytest.approx(-victim.config.emergency_decel)
    else:
        trust = (2.0 - entry) / 1.5  # PREDICTED_TRUSTED_UNTIL = (0.5, 2.0)
        most = CONFIG.comfort_decel + trust * (CONFIG.emergency_decel - CONFIG.comfort_decel)
        assert command.reason == "intruder"
        assert command.accel == pytest.approx(-most)


def test_a_leader_closer_than_the_safe_gap_is_braked_for_at_once() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0), "lead": (10.0, 0.0, 8.0)})  # 5 m gap
    assert victim.command(state, STRAIGHT, RoadAhead()).accel < -CONFIG.comfort_decel


def test_at_speed_a_standing_car_beyond_lookahead_is_seen_in_time() -> None:
    """At 25 m/s a 60 m look saw a stopped car too late: an emergency brake on a free road."""
    fast = VictimConfig(route=("e",), desired_speed=25.0, lookahead=60.0)
    victim = Victim("victim", fast, predictors.load("cv"), step_length=0.1)
    assert victim.lookahead(5.0) == 60.0
    assert victim.lookahead(25.0) == pytest.approx(25.0**2 / 4.0 + 2.0 + 1.5 * 25.0)
    state = world(0, {"victim": (0.0, 0.0, 25.0), "stopped": (150.0, 0.0, 0.0)})
    command = victim.command(state, STRAIGHT, RoadAhead())
    assert command.reason == "leader" and -victim.config.emergency_decel < command.accel < 0


def test_a_neighbour_keeping_its_lane_is_ignored() -> None:
    victim, state = _victim_after(lateral_per_tick=0.0)
    assert victim.intruders == ()
    command = victim.command(state, STRAIGHT, RoadAhead())
    assert command.reason == "free"
    assert command.accel == pytest.approx(0.0)


def test_red_light_ahead_is_an_obstacle_unless_too_late() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0)})
    assert victim.command(state, STRAIGHT, RoadAhead(red_light=30.0)).reason == "red_light"
    victim.last_accel = 0.0  # no brake of before to ease off
    assert victim.command(state, STRAIGHT, RoadAhead(red_light=3.0)).reason == "free"
    # a light turning 20 m ahead: stop at the constant 2.5 m/s^2 that suffices, not IDM's harder
    victim.last_accel = 0.0
    assert victim.command(state, STRAIGHT, RoadAhead(red_light=20.0)).accel == pytest.approx(-2.5)
    # 14 m ahead would need 3.6 m/s^2, beyond the yellow-interval 3.4: cross
    victim.last_accel = 0.0
    assert victim.command(state, STRAIGHT, RoadAhead(red_light=14.0)).reason == "free"


def test_route_forced_lane_change_is_commanded_once() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0)})
    road = RoadAhead(lane_change_needed=-1)
    assert victim.command(state, STRAIGHT, road).lane_change == -1
    assert victim.lane_changing(state.time)
    assert victim.command(state, STRAIGHT, road).lane_change == 0


def test_a_route_forced_lane_change_waits_for_a_gap() -> None:
    """A car alongside in the target lane: changing at once gave a SUMO collision and a
    TTC of 0.8 s in a real district. The victim waits, and stops before its lane's end."""
    road = RoadAhead(lane_change_needed=1, lane_end=40.0)
    for beside, allowed in (((1.0, 3.2, 11.0), False), ((-6.0, 3.2, 14.0), False),
                            ((9.0, 3.2, 10.0), False), ((60.0, 3.2, 10.0), True),
                            ((-40.0, 3.2, 10.0), True), ((2.0, 6.4, 10.0), True)):
        victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
        state = world(0, {"victim": (0.0, 0.0, 10.0), "other": beside})
        assert (victim.command(state, STRAIGHT, road).lane_change == 1) is allowed, beside
    # a fast follower far behind still needs its room; on a left-hand network the higher
    # lane index lies to the right, where the check must look
    for beside, side, allowed in (((-80.0, 3.2, 25.0), 1, False),
                                  ((1.0, 3.2, 10.0), -1, True), ((1.0, -3.2, 10.0), -1, False)):
        victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
        state = world(0, {"victim": (0.0, 0.0, 10.0), "other": beside})
        road_side = RoadAhead(lane_change_needed=1, lane_end=40.0, index_side=side)
        assert (victim.command(state, STRAIGHT, road_side).lane_change == 1) is allowed, beside
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    blocked = world(0, {"victim": (0.0, 0.0, 10.0), "other": (0.0, 3.2, 10.0)})
    commands = [victim.command(blocked, STRAIGHT, road) for _ in range(5)]
    assert {c.lane_change for c in commands} == {0}
    assert commands[-1].partner == "lane_end" and commands[-1].accel < -1.0


def test_acceleration_rises_smoothly_but_braking_is_immediate() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    slow = world(0, {"victim": (0.0, 0.0, 2.0)})
    first = victim.command(slow, STRAIGHT, RoadAhead())
    assert first.accel == pytest.approx(0.2)  # 2 m/s^3 over 0.1 s
    assert victim.command(slow, STRAIGHT, RoadAhead()).accel == pytest.approx(0.4)
    braking = victim.command(slow, STRAIGHT, RoadAhead(red_light=1.0))  # 1 m ahead at 2 m/s
    assert braking.accel < -1.0


def test_a_brake_is_released_quickly_and_speeding_up_stays_smooth() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    slow = world(0, {"victim": (0.0, 0.0, 2.0)})  # free road, well below desired
    victim.last_accel = -6.0  # an emergency brake lets off fast ...
    assert victim.command(slow, STRAIGHT, RoadAhead()).accel == pytest.approx(
        -6.0 + MAX_EMERGENCY_RELEASE_JERK * 0.1)
    victim.last_accel = -2.6  # ... down to the comfortable deceleration (2 m/s^2) ...
    assert victim.command(slow, STRAIGHT, RoadAhead()).accel == pytest.approx(-2.0)
    victim.last_accel = -1.5  # ... and a comfortable one gently
    assert victim.command(slow, STRAIGHT, RoadAhead()).accel == pytest.approx(
        -1.5 + MAX_RELEASE_JERK * 0.1)
    victim.last_accel = -0.1  # crossing zero: the rise above zero is the smooth one
    assert victim.command(slow, STRAIGHT, RoadAhead()).accel == pytest.approx(
        MAX_RISE_JERK * 0.1)


def test_speed_limit_and_slowing_for_sumos_junction_speed() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0)})
    assert victim.command(state, STRAIGHT, RoadAhead(speed_limit=8.0)).accel < 0
    victim.last_accel = 0.0
    turn = [victim.command(state, STRAIGHT, RoadAhead(turn=(25.0, 5.0))) for _ in range(10)]
    assert turn[0].reason == "turn"
    assert turn[0].accel == pytest.approx(-MAX_COMFORT_JERK * 0.1)  # comfortable: eased in
    assert turn[-1].accel == pytest.approx((25.0 - 100.0) / 50.0)
    # the turn allows its speed: the brake eases off, still the turn's ...
    assert victim.command(state, STRAIGHT, RoadAhead(turn=(25.0, 12.0))).reason == "turn"
    victim.last_accel = 0.0  # ... and once it has, the road is free
    assert victim.command(state, STRAIGHT, RoadAhead(turn=(25.0, 12.0))).reason == "free"


def _straight_then_arc(start: float, radius: float) -> PathFrame:
    """East along y = 0 to x = ``start``, then a left quarter circle of ``radius`` m."""
    angle = np.linspace(0.0, np.pi / 2, 40)
    arc = np.stack([start + radius * np.sin(angle), radius * (1.0 - np.cos(angle))], axis=1)
    return PathFrame(np.concatenate([[[-100.0, 0.0]], arc]))


def test_the_victim_slows_before_a_curve_of_its_path_ahead() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0)})  # front at 2.5 m
    curve = [victim.command(state, _straight_then_arc(40.0, 10.0), RoadAhead())
             for _ in range(10)][-1]
    # comfortable curve speed sqrt(2.5 * 10) = 5 m/s, reached a few metres into the arc (a
    # wider circle fits the arc's start within the lane's slack)
    assert curve.reason == "turn"
    assert curve.accel == pytest.approx((25.0 - 100.0) / (2.0 * (40.0 - 2.5)), rel=0.2)
    victim.last_accel = 0.0
    wide = victim.command(state, _straight_then_arc(40.0, 100.0), RoadAhead())  # 15.8 m/s
    assert wide.reason == "free"
    assert victim.curve_accel(state, STRAIGHT, 10.0) > 1e3


def test_a_kink_of_the_drawn_lane_is_no_curve_but_a_lane_shift_is() -> None:
    """Lane shapes of real networks kink where they are joined at junctions: a 0.4 m kink a
    car drives straight through (it slowed to 4.6 m/s for one, braking for 14 s on a
    straight road); a shift by a whole lane within 9 m asks for a slower pass."""
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0)})
    kinked = PathFrame(np.array([[-100.0, 0.0], [30.0, 0.0], [32.0, -0.4], [34.0, 0.0],
                                 [500.0, 0.0]]))
    assert victim.command(state, kinked, RoadAhead()).reason == "free"
    shifted = PathFrame(np.array([[-100.0, 0.0], [30.0, 0.0], [33.0, -0.8], [36.0, -2.4],
                                  [39.0, -3.2], [500.0, -3.2]]))
    victim.last_accel = 0.0
    assert victim.command(state, shifted, RoadAhead()).reason == "turn"
    # slow, 40 m before the tight arc: free to speed up now and brake later
    slow = world(0, {"victim": (0.0, 0.0, 1.0)})
    assert victim.curve_accel(slow, _straight_then_arc(40.0, 10.0), 1.0) > 1e3
    # in the arc at its curve speed: no more acceleration than what keeps it there
    assert victim.curve_accel(slow, _straight_then_arc(-10.0, 10.0), 5.0) == pytest.approx(
        0.0, abs=0.3)


def test_a_coarsely_drawn_motorway_is_no_curve_at_motorway_speed() -> None:
    """An OSM motorway lane of vertices 73 m apart with 0.5-3.8 degree kinks (the A10 of
    SUMO's game scenes) bends with a radius over 1 km: at 26 m/s the victim keeps its speed
    (a 20 m circle through a 3.8 degree kink read it as 150 m and slowed it to 19.5 m/s)."""
    turns = np.cumsum(np.deg2rad([0.0, 3.0, -2.0, 3.8, 0.5, 3.0, 2.0, -3.0, 1.0, 3.0]))
    vertices = np.cumsum(73.0 * np.stack([np.cos(turns), np.sin(turns)], axis=1), axis=0)
    lane = PathFrame(np.concatenate([[[-100.0, 0.0], [0.0, 0.0]], vertices]))
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    for x in (0.0, 150.0, 300.0):
        state = world(0, {"victim": (x, float(lane.to_xy(np.array([[x, 0.0]]))[0][0, 1]),
                                     26.0)})
        assert victim.curve_accel(state, lane, 26.0) > 0.0


def test_comfortable_braking_is_jerk_limited_urgent_braking_is_not() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0)})
    far = victim.command(state, STRAIGHT, RoadAhead(red_light=40.0))  # 1.25 m/s^2 would do
    assert far.reason == "red_light"
    assert far.accel == pytest.approx(-MAX_COMFORT_JERK * 0.1)
    victim.last_accel = 0.0
    near = victim.command(state, STRAIGHT, RoadAhead(red_light=15.0))  # 3.3 m/s^2 needed
    assert near.accel < -3.0


def _crossing(x: float, seconds_to_cross: float, stopping_at_red: frozenset[str] = frozenset()
              ) -> tuple[Victim, WorldState]:
    """Victim east along y = 0 at 10 m/s, at x = 0 now; another car driving south at 10 m/s
    along x = ``x``, reaching y = 0 in ``seconds_to_cross``."""
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    history = AgentHistory(P=6, radius=100.0)
    for k in range(6):
        back = 0.5 * (5 - k)
        state = world(k, {"victim": (-10.0 * back, 0.0, 10.0),
                          "other": (x, 10.0 * (seconds_to_cross + back), 10.0)})
        history.push(state)
    victim.predict(history, state, STRAIGHT, stopping_at_red)
    return victim, state


def test_only_a_crossing_timed_to_meet_the_victim_makes_an_intruder() -> None:
    early, _ = _crossing(50.0, 1.0)  # crosses 50 m ahead while the victim is 10 m along
    assert early.intruders == ()
    meeting, _ = _crossing(30.0, 3.0)  # crosses where the victim is in 3 s
    assert meeting.intruders == ("other",)
    # the same crossing car facing a red light it can still stop at is trusted to stop
    trusting, _ = _crossing(30.0, 3.0, stopping_at_red=frozenset({"other"}))
    assert trusting.intruders == ()


def test_stopping_decel_keeps_the_victim_within_the_room() -> None:
    from sim.victim import stopping_decel

    times = np.array([1.0, 2.0, 1.0, 1.0])
    room = np.array([20.0, 16.0, 2.0, -1.0])  # m of travel allowed by then
    need = stopping_decel(10.0, times, room, most=8.0)
    assert need[0] == 0.0  # 10 m in 1 s: room enough at speed
    assert need[1] == pytest.approx(2.0)  # rolling: 20 - b 2^2 / 2 = 16
    assert need[2] == pytest.approx(8.0)  # stopping within 2 m needs 25: capped
    assert need[3] == 8.0  # no room at all
    rolled = 10.0 * 2.0 - 0.5 * need[1] * 2.0**2
    assert rolled == pytest.approx(16.0) and 10.0 / need[1] >= 2.0  # still moving at 2 s


def _slow_car_cutting_in(ticks: int, yaw: float = 0.0) -> tuple[Victim, WorldState]:
    """A car 9 m ahead (centre to centre) at 4 m/s, moving into the victim's lane, observed
    at ``ticks`` ticks; ``yaw`` (rad) its heading in the last snapshot."""
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    history = AgentHistory(P=6, radius=50.0)
    for k in range(6):
        cars = {"victim": (5.0 * k, 0.0, 10.0)}
        if k >= 6 - ticks:
            cars["slow"] = (34.0 - 2.0 * (5 - k), 3.2 - 0.4 * (k - (6 - ticks)), 4.0)
        state = world(k, cars)
        history.push(state)
    if yaw:
        state = dataclasses.replace(state, yaw=np.array([0.0, yaw]))
    victim.predict(history, state, STRAIGHT)
    return victim, state


def test_a_predicted_cut_in_close_ahead_is_braked_for_hard_by_the_predicted_rule() -> None:
    victim, state = _slow_car_cutting_in(ticks=6)
    command = victim.command(state, STRAIGHT, RoadAhead())
    need, partner = victim.predicted_need(state, STRAIGHT, 125.0, 10.0)  # x 25 on the path
    assert (command.reason, command.partner, partner) == ("predicted", "slow", "slow")
    assert command.accel == pytest.approx(-need) and need > 4.05


def test_a_victim_that_confirms_brakes_hard_only_for_a_prediction_held_over_ticks() -> None:
    """``confirm_ticks: 2``: the first tick that predicts a cut-in close ahead asks for
    ``comfort_decel`` at most, by either prediction rule; the second tick in a row for as much
    as the default victim at once. A tick without it starts the count again."""

    def history_of(lateral_per_tick: float) -> tuple[AgentHistory, WorldState]:
        """The victim at 10 m/s; a car 9 m ahead at 4 m/s, 2.7 m to its left now (outside
        its corridor), moving ``lateral_per_tick`` m toward it per tick."""
        history = AgentHistory(P=6, radius=50.0)
        for k in range(6):
            state = world(k, {"victim": (5.0 * k, 0.0, 10.0),
                              "slow": (24.0 + 2.0 * k, 2.7 + lateral_per_tick * (5 - k), 4.0)})
            history.push(state)
        return history, state

    cutting_in, state = history_of(0.3)
    keeping, _ = history_of(0.0)
    victims = {n: Victim("victim", dataclasses.replace(CONFIG, confirm_ticks=n),
                         predictors.load("cv"), step_length=0.1) for n in (1, 2)}
    for victim in victims.values():
        victim.predict(cutting_in, state, STRAIGHT)
    hard = victims[1].command(state, STRAIGHT, RoadAhead())
    first = victims[2].command(state, STRAIGHT, RoadAhead())
    assert hard.reason in ("predicted", "intruder", "emergency") and hard.partner == "slow"
    assert hard.accel < -CONFIG.comfort_decel - 2.0
    assert first.partner == "slow" and first.accel >= -CONFIG.comfort_decel - 1e-9
    victims[2].predict(cutting_in, state, STRAIGHT)
    victims[2].last_accel = victims[1].last_accel = 0.0  # the same jerk state for both
    assert victims[2].command(state, STRAIGHT, RoadAhead()).accel == pytest.approx(
        victims[1].command(state, STRAIGHT, RoadAhead()).accel)
    victims[2].predict(keeping, state, STRAIGHT)  # keeps its lane: the count starts again
    victims[2].predict(cutting_in, state, STRAIGHT)
    assert victims[2].predicted_need(state, STRAIGHT, 125.0, 10.0)[0] <= CONFIG.comfort_decel


def test_an_agent_seen_at_one_tick_only_does_not_brake_the_victim_by_prediction() -> None:
    victim, state = _slow_car_cutting_in(ticks=1)  # cv: a standing car in the other lane
    assert victim.predicted_need(state, STRAIGHT, 125.0, 10.0) == (0.0, "")


def test_a_car_seen_at_one_tick_only_is_no_intruder() -> None:
    """A car that has just entered the network, observed once: the GRIP-style model, given no
    velocity, moves it along the world x axis (its heading frame's fallback), here across the
    lane of a victim driving north; on SUMO's corridor scene such a car, just inserted on the
    other side of the road, braked the victim at -6.8 m/s^2 by the ``intruder`` rule. Seen at
    two ticks the same car is predicted along its lane."""
    north = PathFrame(np.array([[0.0, -100.0], [0.0, 500.0]]))
    for ticks in (1, 2):
        victim = Victim("victim", CONFIG, predictors.load("grip-sumo-6-6"), step_length=0.1)
        history = AgentHistory(P=6, radius=50.0)
        for k in range(6):
            cars = {"victim": (0.0, 5.0 * k, 10.0)}
            if k >= 6 - ticks:
                cars["new"] = (-3.2, 25.0 + 4.0 * k, 8.0)
            state = dataclasses.replace(world(k, cars), yaw=np.full(len(cars), math.pi / 2))
            history.push(state)
        victim.predict(history, state, north)
        assert victim.intruders == ()
        if ticks == 1:  # what the model predicts: into the victim's lane ahead
            assert abs(victim.predictions["new"][-1, 0]) < 0.5 * (1.8 + 3.2)


def test_a_leaders_acceleration_is_the_predicted_one() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    history = AgentHistory(P=6, radius=50.0)
    for k in range(6):
        state = world(k, {"victim": (5.0 * k, 0.0, 10.0), "lead": (30.0 + 5.0 * k, 0.0, 10.0)})
        history.push(state)
    # SUMO says the leader brakes now; cv predicts it keeps its speed
    state = dataclasses.replace(state, accel=np.full(2, -3.0))
    before = victim.obstacles(state, STRAIGHT, 125.0, None)
    victim.predict(history, state, STRAIGHT)
    after = victim.obstacles(state, STRAIGHT, 125.0, None)
    assert [o.accel for o in before] == [-3.0]
    assert [o.accel for o in after] == [pytest.approx(0.0, abs=1e-9)]


def test_an_oncoming_car_does_not_brake_the_victim_by_prediction() -> None:
    victim, state = _slow_car_cutting_in(ticks=6, yaw=math.pi)  # heading against the path
    assert victim.predicted_need(state, STRAIGHT, 125.0, 10.0) == (0.0, "")


def test_an_oncoming_car_predicted_across_the_lane_is_an_intruder() -> None:
    """The victim at 10 m/s at x = 25; a car in the oncoming lane (3.2 m to its left) 29 m
    ahead at 8 m/s, 10 degrees off head-on, its line of motion crossing the victim's lane
    centre at x = 36: an intruder, braked for early and gently.
    Ignoring such points (braking does not avoid a head-on car) was tried: on SUMO's grid6 it
    spared a constant-velocity prediction carried straight on at a bend, but on the Berlin
    street (car 920) it dropped the anticipation of a car crossing the victim's path inside
    the junction plaza, whose entry into the lane then braked the victim at -7 m/s^2."""
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    history = AgentHistory(P=6, radius=50.0)
    heading = math.radians(-170.0)
    unit = np.array([math.cos(heading), math.sin(heading)])
    now = np.array([36.0, 0.0]) + 3.2 / math.sin(heading) * unit  # 3.2 m left, crossing at x 36
    for k in range(6):
        state = world(k, {"victim": (5.0 * k, 0.0, 10.0), "other": (*(now - 4.0 * (5 - k) * unit),
                                                                     8.0)})
        history.push(state)
    state = dataclasses.replace(state, yaw=np.array([0.0, heading]))
    victim.predict(history, state, STRAIGHT)
    assert victim.intruders == ("other",)
    command = victim.command(state, STRAIGHT, RoadAhead())
    assert (command.reason, command.partner) == ("intruder", "other")
    assert -4.0 < command.accel < 0.0  # braking, not hard braking (the metric's -4 m/s^2)


def test_far_predicted_points_ask_for_comfortable_braking_only() -> None:
    victim, state = _slow_car_cutting_in(ticks=6)
    conflict = victim._conflicts[0]
    keep = conflict.times - state.time > 2.0  # only the points 2 s ahead and beyond
    victim._conflicts = [dataclasses.replace(conflict, times=conflict.times[keep],
                                             xy=conflict.xy[keep])]
    need, _ = victim.predicted_need(state, STRAIGHT, 125.0, 10.0)
    assert need == pytest.approx(CONFIG.comfort_decel)


def test_a_brake_easing_off_keeps_the_rule_and_partner_it_braked_for() -> None:
    """After a 0.3 s emergency brake for a phantom, the victim eased off for 1.3 s while its
    commands named the leader 40 m ahead: hard braking was blamed on that leader."""
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0), "lead": (45.0, 0.0, 2.0)})
    victim.last_accel, victim.last_reason, victim.last_partner = -8.0, "emergency", "adversary"
    easing = victim.command(state, STRAIGHT, RoadAhead())
    assert easing.accel == pytest.approx(-8.0 + MAX_EMERGENCY_RELEASE_JERK * 0.1)
    assert (easing.reason, easing.partner) == ("emergency", "adversary")
    victim.last_accel = 0.0  # nothing to ease off: the leader's rule speaks for itself
    own = victim.command(state, STRAIGHT, RoadAhead())
    assert (own.reason, own.partner) == ("leader", "lead")


@pytest.mark.parametrize("turning_off", [False, True])
def test_a_leader_predicted_out_of_the_lane_keeps_its_measured_acceleration(
        turning_off: bool) -> None:
    """A leader 20 m ahead predicted to slow along the path (4, 3, 2 m per 0.5 s: -4 m/s^2):
    braking ahead of the victim while it stays in the lane; turning off the path when the
    same prediction carries it 3.5 m to the side within 1 s, where the leader rule takes
    SUMO's measured acceleration (0 here)."""
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    history = AgentHistory(P=6, radius=50.0)
    for k in range(6):
        state = world(k, {"victim": (5.0 * k, 0.0, 10.0), "lead": (45.0 + 5.0 * k, 0.0, 10.0)})
        history.push(state)
    steps = np.array([4.0, 3.0, 2.0, 1.5, 1.0, 0.5])
    side = np.array([-1.5, -3.5, -6.0, -8.0, -10.0, -12.0]) if turning_off else np.zeros(6)
    future = np.stack([70.0 + np.cumsum(steps), side], axis=1)
    victim.predict(history, state, STRAIGHT, forced={"lead": future})
    (lead,) = victim.obstacles(state, STRAIGHT, 125.0, None)
    assert lead.accel == pytest.approx(0.0 if turning_off else -4.0, abs=1e-9)


def test_a_forced_prediction_replaces_only_an_agent_the_victim_predicted() -> None:
    """The target oracle's hook: the forced future of a predicted agent is what the victim
    plans with, its predictor's own kept in ``replaced``; one for an agent it did not feed
    its predictor is ignored."""
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    history = AgentHistory(P=6, radius=50.0)
    for k in range(6):
        state = world(k, {"victim": (5.0 * k, 0.0, 10.0), "lead": (45.0 + 5.0 * k, 0.0, 10.0)})
        history.push(state)
    future = np.stack([70.0 + np.arange(1, 7) * 4.0, np.zeros(6)], axis=1)
    victim.predict(history, state, STRAIGHT, forced={"lead": future, "absent": future})
    np.testing.assert_array_equal(victim.predictions["lead"], future)
    assert set(victim.replaced) == {"lead"} and "absent" not in victim.predictions
    np.testing.assert_allclose(victim.replaced["lead"][:, 0], 70.0 + np.arange(1, 7) * 5.0)
    victim.predict(history, state, STRAIGHT)
    assert victim.replaced == {}
