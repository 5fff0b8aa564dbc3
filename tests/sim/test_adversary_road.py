"""Where a scripted adversary drives (sim.adversary_road)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.adversary_road import AdversaryRoad, largest_curvature
from tests.sim.test_metrics_worlds import make_world, straight_road


def _road(shared: bool = False) -> AdversaryRoad:
    return AdversaryRoad(straight_road(lanes=2), lambda lane: shared)


def test_a_box_off_every_lane_is_told_once_per_spell() -> None:
    """A taken-over bus drove 19-25 m off every lane of a real district for 10 s; the run
    said nothing."""
    road = _road()
    texts = []
    for step, y in enumerate([0.0, 3.0, 25.0, 25.0, 3.2, 25.0]):
        texts += road.update(make_world([{"id": "adv", "x": 100.0, "y": y}], step=step), "adv")
    assert texts == ["the adversary's box left the road by 21.1 m at [100.0, 25.0] (its "
                     "script drives it there)"] * 2
    summary = road.summary()
    assert summary["offroad_time"] == 0.2 and summary["offroad_max"] > 21.0
    assert summary["wrong_way_time"] is None


def test_driving_against_a_lane_is_told_but_not_on_a_shared_lane() -> None:
    """A script carried a parked car's offset onto a one-lane side street, into the lane of
    the oncoming traffic."""
    against = make_world([{"id": "adv", "x": 100.0, "y": 3.2, "yaw": math.pi,
                           "lane": "e_1"}])
    road = _road()
    assert road.update(against, "adv") == [
        "the adversary drives against the direction of lane e_1 (where its script drives "
        "it)"]
    assert road.summary()["wrong_way_lane"] == "e_1"
    # SUMO keeps a placed vehicle on its route's lane wherever it is: geometry decides
    mapped = make_world([{"id": "adv", "x": 100.0, "y": 3.2, "yaw": math.pi, "lane": "e_0"}])
    assert _road().update(mapped, "adv")[0].startswith("the adversary drives against the "
                                                      "direction of lane e_1")
    assert _road(shared=True).update(against, "adv") == []  # a bidirectional lane
    along = make_world([{"id": "adv", "x": 100.0, "y": 3.2, "yaw": 0.2, "lane": "e_1"}])
    assert _road().update(along, "adv") == []


def test_largest_curvature_of_a_circle_a_line_and_a_standing_car() -> None:
    """A 5 m circle at 10 Hz and 8 m/s: 0.2 1/m; a straight line: 0; standing, or a few
    millimetres of creeping: nothing to measure; NaN rows (not on the network) left out."""
    angle = np.arange(40) * 0.8 / 5.0
    circle = 5.0 * np.stack([np.cos(angle), np.sin(angle)], axis=1)
    assert largest_curvature(circle) == pytest.approx(0.2, rel=2e-3)  # chords, not arcs
    line = np.stack([np.arange(10.0), np.zeros(10)], axis=1)
    assert largest_curvature(np.concatenate([line[:5], [[np.nan, np.nan]], line[5:]])) == 0.0
    assert largest_curvature(np.zeros((10, 2))) is None
    assert largest_curvature(np.stack([np.arange(10) * 0.005, np.zeros(10)], axis=1)) is None
