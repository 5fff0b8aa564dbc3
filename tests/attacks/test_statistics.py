"""Bootstrap intervals of the tables' means."""

import numpy as np
import pytest

from attacks.statistics import bootstrap_mean_ci, paired_difference


def test_interval_holds_the_mean_narrows_with_cases_and_is_seeded():
    rng = np.random.default_rng(0)
    few, many = rng.exponential(0.4, 25), rng.exponential(0.4, 2500)
    low, high = bootstrap_mean_ci(few, seed=1)
    assert low < few.mean() < high
    wide, narrow = high - low, np.subtract(*bootstrap_mean_ci(many, seed=1)[::-1])
    assert narrow < wide / 5  # ~ 1 / sqrt(100) as wide
    assert bootstrap_mean_ci(few, seed=1) == (low, high)
    assert bootstrap_mean_ci(few, seed=2) != (low, high)
    # the normal approximation's 95 % interval for a large sample
    se = many.std(ddof=1) / np.sqrt(len(many))
    lo_many, hi_many = bootstrap_mean_ci(many, seed=1)
    assert lo_many == pytest.approx(many.mean() - 1.96 * se, abs=0.2 * se)
    assert hi_many == pytest.approx(many.mean() + 1.96 * se, abs=0.2 * se)


def test_paired_difference_removes_the_spread_of_the_cases():
    rng = np.random.default_rng(3)
    cases = rng.exponential(1.0, 100)  # very different cases
    a, b = cases, cases + 0.05 + rng.normal(0, 0.01, 100)  # b is worse on every case
    d = paired_difference(a, b, seed=0)
    assert d["mean"] == pytest.approx(-0.05, abs=0.005)
    assert d["high"] < 0  # paired: clearly better
    separate = bootstrap_mean_ci(a, 0), bootstrap_mean_ci(b, 0)
    assert separate[0][1] > separate[1][0]  # unpaired intervals overlap
    assert d["share a < b"] == 1.0


@pytest.mark.parametrize("values", [[], [1.0, np.nan], [[1.0, 2.0]]])
def test_bad_values_are_refused(values):
    with pytest.raises(ValueError, match="finite"):
        bootstrap_mean_ci(np.array(values), seed=0)


def test_paired_runs_must_share_cases():
    with pytest.raises(ValueError, match="same cases"):
        paired_difference(np.zeros(3), np.zeros(4), seed=0)


def test_one_case_has_no_interval():
    low, high = bootstrap_mean_ci(np.array([0.518]), seed=0)
    assert np.isnan(low) and np.isnan(high)
    difference = paired_difference(np.array([0.5]), np.array([0.7]), seed=0)
    assert difference["mean"] == pytest.approx(-0.2) and np.isnan(difference["low"])
