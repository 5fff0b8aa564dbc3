import numpy as np
import pytest

from sim.metrics import build_metrics
from sim.metrics.drac import drac
from tests.sim.test_metrics_worlds import make_input, make_world


def _drac(vehicles):
    return build_metrics(["drac"]).step(make_input(make_world(vehicles)))


def test_drac_formula() -> None:
    assert drac(10.0, 5.0) == pytest.approx(10.0)
    assert drac(-1.0, 5.0) == 0.0


def test_closing_on_a_slow_leader_fires() -> None:
    values, events = _drac([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 15.0},
                            {"id": "b", "x": 25.0, "y": 0.3, "speed": 5.0}])
    assert values["drac"] == (pytest.approx(0.5 * 10.0**2 / 20.0), True)
    assert events == []  # 2.5 m/s^2 is below the 3.0 threshold


def test_harder_closing_fires() -> None:
    values, events = _drac([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 20.0},
                            {"id": "b", "x": 25.0, "y": 0.0, "speed": 5.0}])
    assert values["drac"][0] == pytest.approx(0.5 * 15.0**2 / 20.0)
    assert events == ["drac 5.62 m/s^2 (partner b; command: -)"]


def test_no_leader_is_not_valid_and_faster_leader_is_zero() -> None:
    values, _ = _drac([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 15.0},
                       {"id": "b", "x": 25.0, "y": 3.2, "speed": 5.0, "lane": "e_1"}])
    assert values["drac"][1] is False and np.isnan(values["drac"][0])
    values, _ = _drac([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 15.0},
                       {"id": "b", "x": 25.0, "y": 0.0, "speed": 20.0}])
    assert values["drac"] == (0.0, True)
