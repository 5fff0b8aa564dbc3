"""The episode's tally of a detector defence's flags."""

from __future__ import annotations

import math

from sim.detector_log import DetectorTally


def test_flags_of_the_adversary_and_of_real_traffic_are_told_apart() -> None:
    tally = DetectorTally("victim", "adversary")
    tally.update(0.5, ("victim", "a", "adversary"), ())
    tally.update(1.0, ("victim", "a", "adversary", "b"), ("adversary", "b"))
    tally.update(1.5, ("victim", "a"), ("victim", "a"))  # the adversary out of range
    out = tally.summary()
    assert (out["ticks"], out["scored"], out["flagged"]) == (3, 6, 3)
    assert (out["adversary_ticks"], out["adversary_flagged"]) == (2, 1)
    assert out["adversary_flag_rate"] == 0.5
    assert out["first_adversary_flag_time"] == 1.0
    assert out["victim_flagged"] == 1
    assert math.isclose(out["false_alarm_rate"], 2 / 4)  # a, b, a / a, a, b, a


def test_rates_without_anything_to_count_are_none() -> None:
    out = DetectorTally("victim", None).summary()
    assert out["ticks"] == 0
    assert out["adversary_flag_rate"] is None and out["false_alarm_rate"] is None
    assert out["first_adversary_flag_time"] is None
