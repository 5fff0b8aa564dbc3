import numpy as np
import pytest

from sim.metrics import build_metrics
from tests.sim.test_metrics_worlds import make_input, make_world


def _ttc(vehicles):
    return build_metrics(["min_ttc"]).step(make_input(make_world(vehicles)))


def test_stopped_car_ahead_gives_the_bumper_gap_over_speed() -> None:
    (value, valid), = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 10.0},
                            {"id": "b", "x": 10.0, "y": 0.0}])[0].values()
    assert valid and value == pytest.approx(0.6)  # 5 m gap / 10 m/s, first overlap after 0.5 s


def test_unsafe_ttc_fires_an_event() -> None:
    values, events = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 10.0},
                           {"id": "b", "x": 10.0, "y": 0.0}])
    assert events == ["min TTC 0.60 s (partner b; command: -)"]


def test_car_in_the_next_lane_is_no_conflict() -> None:
    values, events = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 10.0},
                           {"id": "b", "x": 10.0, "y": 3.2, "lane": "e_1"}])
    assert values["min_ttc"][1] is False and np.isnan(values["min_ttc"][0])
    assert events == []


def test_faster_car_behind_is_left_to_the_rear_end_measure() -> None:
    values, _ = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 5.0},
                      {"id": "b", "x": -8.0, "y": 0.0, "speed": 15.0}])
    assert values["min_ttc"][1] is False


def test_crossing_car_counts() -> None:
    # b comes from the right heading north; both reach (20, 0) at 2 s.
    values, events = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 10.0},
                           {"id": "b", "x": 20.0, "y": -20.0, "yaw": np.pi / 2, "speed": 10.0}])
    value, valid = values["min_ttc"]
    assert valid and 1.5 < value < 2.0 and events == []


def test_far_vehicles_are_ignored() -> None:
    values, _ = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 30.0},
                      {"id": "b", "x": 70.0, "y": 0.0}])
    assert values["min_ttc"][1] is False  # beyond the 60 m neighbourhood


def test_a_car_alongside_swerving_in_counts() -> None:
    # b is level with the victim in the next lane and turns into it: a side-swipe
    values, _ = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 10.0},
                      {"id": "b", "x": -0.5, "y": 3.2, "yaw": -0.35, "speed": 10.0,
                       "lane": "e_1"}])
    value, valid = values["min_ttc"]
    assert valid and value < 0.95
    parallel, _ = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 10.0},
                        {"id": "b", "x": -0.5, "y": 3.2, "speed": 10.0, "lane": "e_1"}])
    assert parallel["min_ttc"][1] is False  # alongside but not closing in
    overlapping, _ = _ttc([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 10.0},
                           {"id": "b", "x": -0.5, "y": 1.0, "speed": 10.0}])
    assert overlapping["min_ttc"] == (0.0, True)  # boxes already overlap
