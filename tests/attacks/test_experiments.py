import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

from attacks.experiments import (
    RUN_SETTINGS,
    default_targets,
    keep_two_agents,
    make_problem,
    plausible_cases,
    run_all,
    sample_cases,
    side_of,
)
from attacks.objective import average_displacement
from attacks.ta4tp import AttackConfig, ta4tp
from predictors.baselines import ConstantVelocity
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


def test_run_all_draws_plausible_cases_and_reports_the_unfiltered_run(windows):
    model = ConstantVelocity(windows.P, windows.F, windows.dt)
    ev = run_all(model, windows, 4, 0, 2.363, AttackConfig(k_max=2), k_long=2, k_short=1)
    plausible = plausible_cases(windows, windows.stats.bounds(3.0))
    allowed = {tuple(row) for row in windows.cases()[plausible]}
    assert all(tuple(row) in allowed for row in ev.cases.index)
    assert ev.focal_cases == len(plausible)
    assert ev.plausible_fraction == pytest.approx(plausible.mean())
    assert len(ev.runs["unfiltered"].result.J) == 4 and ev.runs["unfiltered"].feasible.all()
    assert np.allclose(ev.unfiltered_j_g_y, 2.363)
    unfiltered = run_all(model, windows, 4, 0, 2.363, AttackConfig(k_max=2), k_long=2,
                         k_short=1, plausible_only=False)
    assert "unfiltered" not in unfiltered.runs and len(unfiltered.unfiltered_j_g_y) == 0


def test_run_settings_reach_each_table_run(windows):
    model = ConstantVelocity(windows.P, windows.F, windows.dt)
    ev = run_all(model, windows, 2, 0, 2.363, AttackConfig(k_max=2), k_long=2, k_short=1,
                 plausible_only=False, run_settings={"gd_t2": {"lr": 0.5, "max_step": 0.2}})
    assert ev.runs["gd_t2"].config.lr == 0.5 and ev.runs["gd_t2"].config.max_step == 0.2
    assert ev.runs["gd_t1"].config.max_step == RUN_SETTINGS["gd_t1"]["max_step"]
    assert ev.runs["adam_t2"].config.k_max == 1
    assert ev.runs["adam_t1"].config.lr == RUN_SETTINGS["adam_t1"]["lr"]
    for name in ("adam_t1", "gd_t1", "adam_t2", "gd_t2"):  # the paper's regime: same settings
        assert ev.runs[f"prediction_{name}"].config == ev.runs[name].config


def test_ablations_that_drop_bounds_keep_the_paper_constraints_steps(windows):
    model = ConstantVelocity(windows.P, windows.F, windows.dt)
    ev = run_all(model, windows, 3, 0, 2.363, AttackConfig(), ablations=True, k_long=4,
                 k_short=1, plausible_only=False)
    paper_steps = ev.problem.scale()
    assert torch.all(paper_steps < 1.0)  # the bands set it, so dropping them would change it
    run = ev.ablations["no_kinematic_limits"]
    variant = make_problem(ev.cases, ev.problem.target.numpy(), ev.problem.weights.numpy(),
                           None, windows.dt, ev.seed, step_scale=paper_steps)
    again = ta4tp(model, variant, run.config)
    np.testing.assert_array_equal(again.delta, run.result.delta)
    own_steps = ta4tp(model, make_problem(ev.cases, ev.problem.target.numpy(),
                                          ev.problem.weights.numpy(), None, windows.dt,
                                          ev.seed), run.config)
    assert not np.allclose(own_steps.delta, run.result.delta)
