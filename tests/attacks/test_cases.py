import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

from attacks.cases import (
    default_targets,
    keep_two_agents,
    plausible_cases,
    sample_cases,
    side_of,
)
from attacks.objective import average_displacement
from predictors.data import load_windows
from predictors.kinematics import kinematics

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


def test_plausible_cases_exclude_a_track_that_jumps(windows):
    bounds = windows.stats.bounds(3.0)
    every = windows.cases()
    plausible = plausible_cases(windows, bounds)
    assert plausible.shape == (len(every),) and plausible.any()
    w, a = every[np.argmax(plausible)]
    glitched = windows.future.copy()
    glitched[w, a, 2] += np.array([3.0, 0.0], dtype=glitched.dtype)  # a 3 m jump in the future
    after = plausible_cases(dataclasses.replace(windows, future=glitched), bounds)
    assert not after[np.argmax(plausible)]
    assert np.array_equal(np.delete(after, np.argmax(plausible)),
                          np.delete(plausible, np.argmax(plausible)))
    track = np.concatenate([windows.history[w, a], windows.future[w, a]]).astype(np.float64)
    values = kinematics(torch.from_numpy(track), windows.dt)
    assert all(bool(((v >= bounds[q][0]) & (v <= bounds[q][1])).all())
               for q, v in values.items())


def test_select_keeps_the_rows_of_every_field(windows):
    cases = sample_cases(windows, 5, np.random.default_rng(0))
    rows = np.array([3, 1])
    sub = cases.select(rows)
    assert np.array_equal(sub.index, cases.index[rows])
    assert torch.equal(sub.nominal, cases.nominal[rows])
    assert torch.equal(sub.ground_truth, cases.ground_truth[rows])
    assert sub.sources == (cases.sources[3], cases.sources[1])
    assert np.array_equal(sub.frames, cases.frames[rows])
    assert np.array_equal(sub.origin, cases.origin[rows])
