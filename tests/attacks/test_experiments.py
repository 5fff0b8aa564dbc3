from pathlib import Path

import numpy as np
import pytest

from attacks.experiments import default_targets, keep_two_agents, sample_cases, side_of
from attacks.objective import average_displacement
from predictors.data import load_windows

EXCERPT = Path(__file__).resolve().parents[1] / "predictors" / "data"


@pytest.fixture(scope="module")
def windows():
    return load_windows("apolloscape", "all", EXCERPT)


def test_sampled_cases_are_focal_and_seeded(windows):
    a = sample_cases(windows, 5, np.random.default_rng(0))
    b = sample_cases(windows, 5, np.random.default_rng(0))
    assert np.array_equal(a.index, b.index)
    assert all(windows.focal[w, i] for w, i in a.index)
    rows = np.arange(5)
    assert np.allclose(a.history[rows, a.agent].numpy(), windows.history[a.index[:, 0],
                                                                          a.index[:, 1]])


def test_default_targets_have_the_requested_distance_and_side(windows):
    cases = sample_cases(windows, 6, np.random.default_rng(1))
    target = default_targets(cases, 2.363, np.random.default_rng(2))
    gt = cases.ground_truth.numpy()
    assert np.allclose(average_displacement(gt, target), 2.363)
    side = side_of(target, gt, cases.nominal.numpy())
    assert set(side) <= {-1.0, 1.0}
    mirrored = 2 * gt - target
    assert np.array_equal(side_of(mirrored, gt, cases.nominal.numpy()), -side)


def test_keep_two_agents(windows):
    cases = sample_cases(windows, 6, np.random.default_rng(3))
    two = keep_two_agents(cases, np.random.default_rng(4))
    kept = two.mask.any(-1).sum(-1)
    seen = cases.mask[:, :, -1].sum(-1)
    assert np.array_equal(kept.numpy(), np.minimum(seen.numpy(), 2))
    rows = np.arange(6)
    assert two.mask[rows, two.agent].all()
    assert (two.history[~two.mask] == 0).all()
