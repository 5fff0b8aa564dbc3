import numpy as np
import pytest

from sim.metrics import build_metrics
from tests.sim.test_metrics_worlds import make_input, make_world


def _run(accels, names=("hard_braking", "emergency_braking")):
    metrics = build_metrics(list(names))
    out = []
    for step, accel in enumerate(accels):
        world = make_world([{"id": "ego", "x": step * 1.0, "y": 0.0, "speed": 10.0,
                             "accel": accel}], step=step)
        out.append(metrics.step(make_input(world)))
    return metrics, out


def test_hard_deceleration_sequence_fires_hard_but_not_emergency() -> None:
    metrics, out = _run([0.0] * 5 + [-4.3] * 10)
    events = [text for _, texts in out for text in texts]
    assert events == ["hard braking -4.3 m/s^2 (partner none; command: -)"]
    summary = metrics.episode()["metrics"]
    assert summary["hard_braking"]["fired"] and not summary["emergency_braking"]["fired"]
    assert summary["hard_braking"]["first_fire_time"] == pytest.approx(0.9)  # window full of -4.3
    assert summary["hard_braking"]["min"] == pytest.approx(-4.3)


def test_emergency_braking_beyond_the_vehicle_decel() -> None:
    metrics, _ = _run([-6.0] * 10)
    summary = metrics.episode()["metrics"]
    assert summary["emergency_braking"]["fired"] and summary["hard_braking"]["fired"]


def test_a_single_spike_is_smoothed_away() -> None:
    metrics, out = _run([0.0] * 5 + [-9.0] + [0.0] * 5)
    assert not metrics.episode()["metrics"]["hard_braking"]["fired"]
    first_value, first_valid = out[0][0]["hard_braking"]
    assert not first_valid and np.isnan(first_value)  # window not full yet
