import json

import pytest

from sim.metrics import build_metrics
from sim.metrics.progress import stall_ratio
from tests.sim.test_metrics_worlds import make_input, make_world


def _episode(speed, steps=11):
    metrics = build_metrics(["progress", "collision"])
    for step in range(steps):
        world = make_world([{"id": "ego", "x": speed * 0.1 * step, "y": 0.0}], step=step)
        metrics.step(make_input(world))
    return metrics


def test_progress_is_the_distance_driven() -> None:
    summary = _episode(10.0).episode()
    assert summary["metrics"]["progress"]["distance_m"] == pytest.approx(10.0)
    assert summary["metrics"]["progress"]["max"] == pytest.approx(10.0)


def test_stall_ratio_needs_the_paired_run() -> None:
    alone = _episode(1.0).episode()
    assert alone["stall"]["valid"] is False and alone["stall"]["ratio"] is None


def test_stall_fires_below_a_fifth_of_the_paired_progress() -> None:
    baseline = _episode(10.0).episode()
    stalled = _episode(1.0).episode(baseline=baseline)
    assert stalled["stall"]["ratio"] == pytest.approx(0.1) and stalled["stall"]["fired"]
    assert "stall_ratio" in stalled["fired"]
    assert stalled["unsafe"] is False  # a stall alone is not an unsafe reaction
    normal = _episode(9.0).episode(baseline=json.loads(json.dumps(baseline)))
    assert normal["stall"]["valid"] and not normal["stall"]["fired"]


def test_baseline_without_progress_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="progress"):
        stall_ratio(_episode(1.0).episode(), {"metrics": {}})
