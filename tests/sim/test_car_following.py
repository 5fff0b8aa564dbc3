"""The car-following laws: IDM, the constant-acceleration heuristic and their ACC blend."""

from __future__ import annotations

import pytest

from sim.car_following import Obstacle, acc_accel, cah_accel, idm_accel, needed_decel
from sim.scenario import VictimConfig

CONFIG = VictimConfig(route=("e",), desired_speed=10.0)


def test_idm_free_road_and_following() -> None:
    assert idm_accel(CONFIG, 10.0, None) == pytest.approx(0.0)
    assert idm_accel(CONFIG, 0.0, None) == pytest.approx(CONFIG.max_accel)
    assert idm_accel(CONFIG, 10.0, Obstacle(5.0, 0.0, "leader")) < -CONFIG.emergency_decel
    assert needed_decel(10.0, Obstacle(10.0, 0.0, "leader")) == pytest.approx(5.0)
    assert needed_decel(5.0, Obstacle(10.0, 8.0, "leader")) == 0.0
    assert needed_decel(0.0, Obstacle(5.0, -10.0, "intruder")) == 0.0  # stopped: nothing to do
    oncoming, standing = Obstacle(20.0, -10.0, "intruder"), Obstacle(20.0, 0.0, "intruder")
    assert idm_accel(CONFIG, 8.0, oncoming) == idm_accel(CONFIG, 8.0, standing)


def test_above_the_desired_speed_the_free_road_slows_down_comfortably() -> None:
    """IDM's free term asked for -35 m/s^2 at twice the desired speed: a victim departing
    (or taken over) faster than desired braked at its emergency rate on an empty road."""
    assert idm_accel(CONFIG, 20.0, None) == pytest.approx(
        -CONFIG.comfort_decel * (1 - 0.5 ** (4 * CONFIG.max_accel / CONFIG.comfort_decel)))
    for speed in (10.01, 12.0, 20.0, 40.0):
        assert -CONFIG.comfort_decel <= idm_accel(CONFIG, speed, None) < 0
    assert idm_accel(CONFIG, 10.0 + 1e-9, None) == pytest.approx(0.0, abs=1e-6)  # continuous


def test_cah_is_the_kinematic_need() -> None:
    # a standing obstacle: the constant deceleration that stops at it
    assert cah_accel(CONFIG, 10.0, Obstacle(25.0, 0.0, "leader")) == pytest.approx(-2.0)
    # same speed, neither accelerating: nothing to do however close
    assert cah_accel(CONFIG, 10.0, Obstacle(1.0, 10.0, "leader")) == pytest.approx(0.0)
    # a braking leader that stops before we reach it: v^2 a_l / (v_l^2 - 2 s a_l)
    assert cah_accel(CONFIG, 10.0, Obstacle(20.0, 10.0, "leader", accel=-2.0)) == pytest.approx(
        100.0 * -2.0 / (100.0 + 80.0))
    # the leader's acceleration counts at most as our own maximum
    fast = cah_accel(CONFIG, 10.0, Obstacle(20.0, 10.0, "leader", accel=9.0))
    assert fast == pytest.approx(CONFIG.max_accel)


def test_acc_is_calm_where_only_the_gap_is_small() -> None:
    """A car cutting in 10 m ahead at our speed (Kesting et al. 2010, Fig. 3): IDM brakes
    beyond the comfortable deceleration, the ACC about at it."""
    cut_in = Obstacle(10.0, 10.0, "leader")
    assert idm_accel(CONFIG, 10.0, cut_in) < -5.0
    assert -CONFIG.comfort_decel * 1.05 < acc_accel(CONFIG, 10.0, cut_in) < -1.0


def test_acc_still_brakes_hard_for_a_real_hazard() -> None:
    standing = Obstacle(12.0, 0.0, "leader")  # 12 m to a standing car at 10 m/s
    need = needed_decel(10.0, standing)
    assert acc_accel(CONFIG, 10.0, standing) < -need
    assert acc_accel(CONFIG, 10.0, standing) == pytest.approx(
        idm_accel(CONFIG, 10.0, standing) * 0.01
        + 0.99 * (-need - CONFIG.comfort_decel), abs=0.05)


def test_acc_equals_idm_where_idm_is_calmer() -> None:
    for obstacle in (None, Obstacle(80.0, 10.0, "leader"), Obstacle(40.0, 12.0, "leader")):
        idm = idm_accel(CONFIG, 6.0, obstacle)
        assert idm > 0 and acc_accel(CONFIG, 6.0, obstacle) == idm


def test_an_oncoming_car_that_brakes_is_still_no_leader_pulling_away() -> None:
    """Braking while coming toward the victim is a positive acceleration along its path."""
    oncoming = Obstacle(20.0, -5.0, "intruder", accel=3.0)
    assert cah_accel(CONFIG, 10.0, oncoming) == cah_accel(CONFIG, 10.0,
                                                          Obstacle(20.0, 0.0, "intruder"))
