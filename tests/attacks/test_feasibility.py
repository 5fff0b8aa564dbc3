import numpy as np
import pytest
import shapely
import torch
from hypothesis import given, settings
from hypothesis import strategies as st

from attacks.constraints import build_constraints
from attacks.feasibility import check_trajectories, numpy_kinematics
from attacks.projection import project
from predictors.kinematics import kinematics
from tests.attacks.helpers import BOUNDS, curved_histories


@settings(max_examples=30, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_numpy_kinematics_agree_with_the_shared_definition(seed):
    positions = curved_histories(np.random.default_rng(seed), 3, 7)
    ours = numpy_kinematics(positions, 0.5)
    shared = kinematics(torch.tensor(positions), 0.5)
    for q, v in shared.items():
        assert np.allclose(ours[q], v.numpy(), atol=1e-5), q


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), scale=st.floats(0.05, 2.0))
def test_projected_trajectories_pass_the_independent_check(seed, scale):
    rng = np.random.default_rng(seed)
    nominal = torch.tensor(curved_histories(rng, 5, 6))
    c = build_constraints(nominal, 0.5, BOUNDS)
    delta, _ = project(c, torch.zeros_like(nominal), torch.tensor(rng.normal(0, scale, (5, 6, 2))))
    report = check_trajectories(
        nominal.numpy(), (nominal + delta).numpy(), 0.5, 1.0, c.quantities,
        c.kin_lo.numpy(), c.kin_hi.numpy(),
    )
    assert report.pass_rate == 1.0, report.failures


def test_each_violation_is_reported_by_name():
    t = np.arange(6) * 0.5
    nominal = np.stack([10 * t, 0 * t], -1)[None].repeat(3, 0)
    lo = np.array([[-4.0]] * 3)
    hi = np.array([[4.0]] * 3)
    perturbed = nominal.copy()
    perturbed[0, 2, 1] = 1.5  # too far
    perturbed[1, 5, 1] = 0.99  # lateral acceleration 3.96 m/s^2... plus the bend below
    perturbed[1, 4, 1] = -0.5
    frozen = np.zeros((3, 6), dtype=bool)
    frozen[2, 0] = True
    perturbed[2, 0, 0] += 1e-9
    report = check_trajectories(nominal, perturbed, 0.5, 1.0, ("lat_acc",), lo, hi, frozen=frozen)
    assert report.passed.tolist() == [False, False, False]
    text = "\n".join(report.failures)
    assert "case 0: state 2 moved" in text
    assert "case 1: lat_acc" in text
    assert "case 2: frozen state 0 moved" in text


def test_corridor_and_obstacles_checked_with_shapely():
    t = np.arange(6) * 0.5
    nominal = np.stack([10 * t, 0 * t], -1)[None]
    perturbed = nominal.copy()
    perturbed[0, 1, 1] = 0.8
    corridor = shapely.LineString([(-5, 0), (40, 0)]).buffer(0.5)
    box = shapely.box(9.0, -2.0, 11.0, -0.6)
    report = check_trajectories(
        nominal, perturbed, 0.5, 1.0, corridors=[corridor], corridor_slack=np.zeros((1, 6)),
        obstacles=[[box]], obstacle_need=np.full((1, 6), 0.3),
    )
    assert not report.passed[0]
    assert any("outside the corridor" in f for f in report.failures)
    perturbed[0, 1, 1] = 0.0
    perturbed[0, 2, 1] = -0.45
    report = check_trajectories(
        nominal, perturbed, 0.5, 1.0, obstacles=[[box]], obstacle_need=np.full((1, 6), 0.3),
    )
    assert any("from an obstacle" in f for f in report.failures)


def test_stored_bounds_are_rederived_from_the_band():
    from attacks.constraints import WIDEN

    rng = np.random.default_rng(11)
    nominal = torch.tensor(curved_histories(rng, 4, 6))
    c = build_constraints(nominal, 0.5, BOUNDS)
    args = (nominal.numpy(), nominal.numpy(), 0.5, 1.0, c.quantities)
    lo, hi = c.kin_lo.numpy(), c.kin_hi.numpy()
    assert check_trajectories(*args, lo, hi, band=BOUNDS, widen=WIDEN).pass_rate == 1.0
    loose = hi.copy()
    loose[2, 2] += 1.0  # a lat_acc bound wider than the band and the nominal justify
    report = check_trajectories(*args, lo, loose, band=BOUNDS, widen=WIDEN)
    assert report.passed.tolist() == [True, True, False, True]
    assert "lat_acc bounds" in report.failures[0]


def test_non_finite_limits_are_refused_not_passed():
    """NaN bounds compare False: a 0.9 m zig-zag with 7 m/s^2 of lateral acceleration passed."""
    nominal = np.zeros((1, 4, 2))
    nominal[0, :, 0] = np.arange(4.0)
    with pytest.raises(ValueError, match="bounds_lo must be finite"):
        check_trajectories(nominal, nominal, 0.5, 1.0, quantities=("speed",),
                           bounds_lo=np.array([[np.nan]]), bounds_hi=np.array([[10.0]]))


def test_each_state_is_checked_against_its_own_radius():
    nominal = curved_histories(np.random.default_rng(4), 2, 6)
    perturbed = nominal.copy()
    perturbed[0, 2, 0] += 0.5
    perturbed[1, 4, 1] += 0.5
    radius = np.ones((2, 6))
    radius[0, 2] = 0.4  # case 0's state 2 may move 0.4 m only
    report = check_trajectories(nominal, perturbed, 0.5, radius)
    assert report.passed.tolist() == [False, True]
    assert report.failures == ("case 0: state 2 moved 0.5000 m > 0.4 m",)
