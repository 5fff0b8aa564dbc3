import numpy as np
import pytest

from sim.metrics import build_metrics
from tests.sim.test_metrics_worlds import make_input, make_world


def _run(states, names):
    metrics = build_metrics(names)
    for step, (yaw, speed, accel) in enumerate(states):
        world = make_world([{"id": "ego", "x": step * 1.0, "y": 0.0, "yaw": yaw, "speed": speed,
                             "accel": accel}], step=step)
        metrics.step(make_input(world))
    return metrics.episode()["metrics"]


def test_sudden_brake_onset_is_a_jerk() -> None:
    summary = _run([(0.0, 10.0, 0.0)] * 6 + [(0.0, 10.0, -4.0)] * 6, ["lon_jerk"])
    assert summary["lon_jerk"]["fired"]
    assert summary["lon_jerk"]["max"] == pytest.approx(4.0 / 5 / 0.1)  # spread over the window


def test_gentle_brake_onset_is_no_jerk() -> None:
    ramp = [(0.0, 10.0, -0.1 * k) for k in range(20)]  # 1 m/s^3
    summary = _run(ramp, ["lon_jerk"])
    assert not summary["lon_jerk"]["fired"] and summary["lon_jerk"]["max"] < 1.01


def test_fast_swerve_fires_yaw_rate_and_lateral_acceleration() -> None:
    turning = [(0.15 * k, 10.0, 0.0) for k in range(12)]  # 1.5 rad/s at 10 m/s -> 15 m/s^2
    summary = _run(turning, ["yaw_rate", "lat_acc"])
    assert summary["yaw_rate"]["fired"] and summary["lat_acc"]["fired"]


def test_gentle_curve_is_comfortable_across_the_angle_wrap() -> None:
    curve = [(np.pi - 0.4 + 0.02 * k, 10.0, 0.0) for k in range(40)]  # 0.2 rad/s, wraps at pi
    summary = _run(curve, ["yaw_rate", "lat_acc"])
    assert not summary["yaw_rate"]["fired"] and not summary["lat_acc"]["fired"]
    assert abs(summary["yaw_rate"]["max"] - 0.2) < 1e-6
