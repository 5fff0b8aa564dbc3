"""Rates with Wilson intervals and paired bootstrap differences."""

from __future__ import annotations

import math

import numpy as np
import pytest

from sim.stats import paired_delta, rate, wilson_interval


@pytest.mark.parametrize(("k", "n", "low", "high"), [
    (0, 20, 0.0, 0.1611),     # z^2 / (n + z^2)
    (10, 20, 0.2993, 0.7007),
    (1, 10, 0.0179, 0.4042),
    (20, 20, 0.8389, 1.0),
    (18, 20, 0.6990, 0.9721),
])
def test_wilson_interval_matches_the_closed_form(k: int, n: int, low: float,
                                                  high: float) -> None:
    assert wilson_interval(k, n) == pytest.approx((low, high), abs=1e-4)


@pytest.mark.parametrize("n", [1, 3, 10, 20, 37, 100])
def test_wilson_interval_of_none_or_all_ends_exactly_at_0_or_1(n: int) -> None:
    assert wilson_interval(0, n)[0] == 0.0 and wilson_interval(n, n)[1] == 1.0
    assert wilson_interval(0, n)[1] > 0.0 and wilson_interval(n, n)[0] < 1.0


def test_wilson_interval_narrows_towards_the_normal_approximation() -> None:
    low, high = wilson_interval(5000, 10000)
    half = 1.959964 * math.sqrt(0.25 / 10000)
    assert (low, high) == pytest.approx((0.5 - half, 0.5 + half), abs=1e-5)
    assert wilson_interval(3, 10, level=0.5)[1] - wilson_interval(3, 10, level=0.5)[0] < \
        wilson_interval(3, 10)[1] - wilson_interval(3, 10)[0]


def test_wilson_interval_of_nothing_is_undefined_and_bad_counts_are_refused() -> None:
    assert all(math.isnan(v) for v in wilson_interval(0, 0))
    with pytest.raises(ValueError, match="successes <= n"):
        wilson_interval(3, 2)
    with pytest.raises(ValueError, match="level"):
        wilson_interval(1, 2, level=1.0)


def test_rate_counts_and_intervals() -> None:
    out = rate([True, False, True, True])
    assert (out["n"], out["k"], out["rate"]) == (4, 3, 0.75)
    assert (out["low"], out["high"]) == wilson_interval(3, 4)
    assert rate(np.array([], dtype=bool))["n"] == 0 and math.isnan(rate([])["rate"])


def test_paired_delta_is_seeded_and_paired() -> None:
    a = np.array([1, 1, 0, 1, 1, 0, 1, 1, 1, 0], dtype=float)
    b = np.array([0, 1, 0, 0, 0, 0, 1, 0, 0, 0], dtype=float)
    first = paired_delta(a, b)
    assert first == paired_delta(a, b)  # the fixed seed: the same interval
    assert first == {"n": 10, "mean": 0.5, "low": 0.2, "high": 0.8}
    rng = np.random.default_rng(7)
    x = rng.normal(5.0, 2.0, 30)
    y = x - 0.3 + rng.normal(0.0, 0.1, 30)  # the same cases, 0.3 lower
    paired = paired_delta(x, y)
    assert paired["low"] < 0.3 < paired["high"]
    assert paired_delta(x, y, seed=1) != paired  # another seed resamples otherwise
    unpaired = paired_delta(x, np.roll(y, 1))  # the cases' spread is no longer removed
    assert unpaired["high"] - unpaired["low"] > 10 * (paired["high"] - paired["low"])
    zeros = paired_delta(np.zeros(5), np.zeros(5))
    assert (zeros["mean"], zeros["low"], zeros["high"]) == (0.0, 0.0, 0.0)


def test_paired_delta_of_one_or_no_pair_and_mismatched_runs() -> None:
    one = paired_delta([1.0], [0.0])
    assert one["mean"] == 1.0 and math.isnan(one["low"]) and math.isnan(one["high"])
    assert paired_delta([], [])["n"] == 0 and math.isnan(paired_delta([], [])["mean"])
    with pytest.raises(ValueError, match="same cases"):
        paired_delta([1.0, 0.0], [1.0])
