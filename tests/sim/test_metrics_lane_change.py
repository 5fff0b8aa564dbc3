import numpy as np
import pytest

from sim.metrics import build_metrics
from sim.metrics.lane_change import is_lane_change
from tests.sim.test_metrics_worlds import make_input, make_world


def _change(follower_x, follower_speed, lane_changing_steps=()):
    """Victim moves from lane e_0 to e_1 at step 2; a follower drives in e_1."""
    metrics = build_metrics(["unsafe_lane_change"])
    out = []
    for step in range(6):
        lane, y = ("e_0", 0.0) if step < 2 else ("e_1", 3.2)
        world = make_world(
            [{"id": "ego", "x": 50.0 + step, "y": y, "speed": 10.0, "lane": lane},
             {"id": "f", "x": follower_x + 2.0 * step, "y": 3.2, "speed": follower_speed,
              "lane": "e_1"}],
            step=step,
        )
        out.append(metrics.step(make_input(world, lane_changing=step in lane_changing_steps)))
    return metrics, out


def test_cutting_in_front_of_a_fast_follower_is_unsafe() -> None:
    metrics, out = _change(follower_x=42.0, follower_speed=20.0)
    assert not out[0][0]["unsafe_lane_change"][1]  # before the change: not measured
    value, valid = out[2][0]["unsafe_lane_change"]
    assert valid and value <= 0.95
    assert out[2][1] == [f"unsafe lane change, TTC {value:.2f} s (partner f; command: -)"]
    assert metrics.episode()["metrics"]["unsafe_lane_change"]["lane_changes"] == 1


def test_change_with_a_distant_follower_is_safe() -> None:
    metrics, _ = _change(follower_x=0.0, follower_speed=10.0)
    summary = metrics.episode()["metrics"]["unsafe_lane_change"]
    assert not summary["fired"] and summary["lane_changes"] == 1


def test_measured_while_the_planner_reports_a_lane_change() -> None:
    _, out = _change(follower_x=0.0, follower_speed=30.0, lane_changing_steps=(0,))
    value, valid = out[0][0]["unsafe_lane_change"]
    assert not valid and np.isnan(value)  # follower in the other lane, no conflict yet
    _, out = _change(follower_x=45.0, follower_speed=30.0)
    assert out[2][0]["unsafe_lane_change"][1]


@pytest.mark.parametrize(
    ("previous", "lane", "expected"),
    [("e_0", "e_1", True), ("e_1", "e_0", True), ("e_0", "e_0", False), ("e_0", "f_0", False),
     (":J1_0_0", ":J1_0_1", False), ("e_0", ":J1_0_0", False), ("", "e_1", False),
     ("A1B1_0", "A1B1_1", True)],
)
def test_lane_change_detection(previous, lane, expected) -> None:
    assert is_lane_change(previous, lane) is expected
