from pathlib import Path

import numpy as np
import pytest
import torch

from attacks.cases import make_problem, plausible_cases
from attacks.experiments import EXPERIMENTS, RUN_SETTINGS, experiment_names, run_all
from attacks.ta4tp import AttackConfig, ta4tp
from predictors.baselines import ConstantVelocity
from predictors.data import load_windows

EXCERPT = Path(__file__).resolve().parents[1] / "predictors" / "data"


@pytest.fixture(scope="module")
def windows():
    return load_windows("apolloscape", "all", EXCERPT)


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


def test_progress_names_every_experiment_in_order_as_it_starts(windows):
    model = ConstantVelocity(windows.P, windows.F, windows.dt)
    seen: list[str] = []
    run_all(model, windows, 2, 0, 2.363, AttackConfig(k_max=2), k_long=2, k_short=1,
            progress=seen.append)
    assert seen == experiment_names() == [e.name for e in EXPERIMENTS if e.when != "ablations"]
    assert seen[:5] == ["nominal", "adam_t1", "gd_t1", "adam_t2", "gd_t2"]
    assert "unfiltered" not in experiment_names(plausible_only=False)
    assert experiment_names(ablations=True)[-1] == "adam_betas_0.9_0.999"


def test_long_runs_must_divide_k_long(windows):
    model = ConstantVelocity(windows.P, windows.F, windows.dt)
    with pytest.raises(ValueError, match="long_runs=3 must divide k_long=4"):
        run_all(model, windows, 2, 0, 2.363, AttackConfig(), k_long=4, long_runs=3)
