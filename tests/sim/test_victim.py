"""The prediction-aware victim planner on synthetic snapshots."""

from __future__ import annotations

import numpy as np
import pytest

import predictors
from sim.history import AgentHistory
from sim.path import PathFrame
from sim.scenario import VictimConfig
from sim.state import WorldState
from sim.victim import Obstacle, RoadAhead, Victim, idm_accel, needed_decel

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


def test_idm_free_road_and_following() -> None:
    assert idm_accel(CONFIG, 10.0, None) == pytest.approx(0.0)
    assert idm_accel(CONFIG, 0.0, None) == pytest.approx(CONFIG.max_accel)
    assert idm_accel(CONFIG, 10.0, Obstacle(5.0, 0.0, "leader")) < -CONFIG.emergency_decel
    assert needed_decel(10.0, Obstacle(10.0, 0.0, "leader")) == pytest.approx(5.0)
    assert needed_decel(5.0, Obstacle(10.0, 8.0, "leader")) == 0.0
    assert needed_decel(0.0, Obstacle(5.0, -10.0, "intruder")) == 0.0  # stopped: nothing to do
    oncoming, standing = Obstacle(20.0, -10.0, "intruder"), Obstacle(20.0, 0.0, "intruder")
    assert idm_accel(CONFIG, 8.0, oncoming) == idm_accel(CONFIG, 8.0, standing)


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
    command = victim.command(state, STRAIGHT, RoadAhead())
    assert command.reason in {"intruder", "emergency"}
    assert command.accel < -2.0
    assert command.speed == pytest.approx(10.0 + 0.1 * command.accel)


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
    assert victim.command(state, STRAIGHT, RoadAhead(red_light=3.0)).reason == "free"


def test_route_forced_lane_change_is_commanded_once() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0)})
    road = RoadAhead(lane_change_needed=-1)
    assert victim.command(state, STRAIGHT, road).lane_change == -1
    assert victim.lane_changing(state.time)
    assert victim.command(state, STRAIGHT, road).lane_change == 0


def test_acceleration_rises_smoothly_but_braking_is_immediate() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    slow = world(0, {"victim": (0.0, 0.0, 2.0)})
    first = victim.command(slow, STRAIGHT, RoadAhead())
    assert first.accel == pytest.approx(0.2)  # 2 m/s^3 over 0.1 s
    assert victim.command(slow, STRAIGHT, RoadAhead()).accel == pytest.approx(0.4)
    braking = victim.command(slow, STRAIGHT, RoadAhead(red_light=1.0))  # 1 m ahead at 2 m/s
    assert braking.accel < -1.0


def test_speed_limit_and_slowing_for_a_turn() -> None:
    victim = Victim("victim", CONFIG, predictors.load("cv"), step_length=0.1)
    state = world(0, {"victim": (0.0, 0.0, 10.0)})
    assert victim.command(state, STRAIGHT, RoadAhead(speed_limit=8.0)).accel < 0
    victim.last_accel = 0.0
    assert victim.command(state, STRAIGHT, RoadAhead(curvature=0.1)).accel < 0  # 5 m/s curve
    victim.last_accel = 0.0
    turn = victim.command(state, STRAIGHT, RoadAhead(turn=(25.0, 5.0, 0.0)))
    assert turn.reason == "turn"
    assert turn.accel == pytest.approx((25.0 - 100.0) / 50.0)
    assert victim.command(state, STRAIGHT, RoadAhead(turn=(25.0, 12.0, 0.0))).reason == "free"
    # a tight curve (radius 10 m) caps SUMO's 12 m/s at sqrt(2.5 * 10) = 5 m/s
    assert Victim.turn_speed(RoadAhead(turn=(25.0, 12.0, 0.1))) == pytest.approx(5.0)
