import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st

from attacks.constraints import (
    Corridor,
    Obstacles,
    band_step,
    build_constraints,
    forward_radius,
    is_feasible,
    state_violations,
)
from predictors.kinematics import QUANTITIES, kinematics
from tests.attacks.helpers import BOUNDS, curved_histories

TIGHT = {q: (-0.5, 0.5) for q in BOUNDS} | {"speed": (0.0, 1.0)}


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), P=st.integers(4, 8))
def test_zero_perturbation_feasible_even_when_nominal_leaves_the_band(seed, P):
    nominal = torch.tensor(curved_histories(np.random.default_rng(seed), 3, P))
    c = build_constraints(nominal, 0.5, TIGHT)  # every nominal breaks these bounds
    assert is_feasible(c, torch.zeros_like(nominal)).all()


def test_band_is_widened_per_case_only_as_needed():
    nominal = torch.tensor(curved_histories(np.random.default_rng(1), 4, 6))
    c = build_constraints(nominal, 0.5, BOUNDS)
    values = kinematics(nominal, 0.5)
    speed = c.quantities.index("speed")
    assert torch.all(c.kin_hi[:, speed] >= values["speed"].amax(-1))
    assert torch.all(c.kin_hi[:, speed] >= 30.0)
    assert torch.all(c.kin_lo[:, speed] == 0.0)  # nominal speeds are above 0


def test_radius_and_frozen_violations():
    nominal = torch.tensor(curved_histories(np.random.default_rng(2), 1, 6))
    frozen = torch.zeros(1, 6, dtype=torch.bool)
    frozen[0, 0] = True
    c = build_constraints(nominal, 0.5, None, radius=1.0, frozen=frozen)
    delta = torch.zeros(1, 6, 2, dtype=torch.float64)
    delta[0, 3, 0] = 1.2
    delta[0, 0, 1] = 0.01
    bad = state_violations(c, delta)[0]
    assert bad.tolist() == [True, False, False, True, False, False]


def test_a_state_radius_caps_each_state_and_is_checked():
    nominal = torch.tensor(curved_histories(np.random.default_rng(2), 1, 6))
    own = torch.tensor([[1.0, 1.0, 0.3, 0.0, 2.0, 1.0]], dtype=torch.float64)
    c = build_constraints(nominal, 0.5, None, radius=1.0, state_radius=own)
    assert c.state_radius.tolist() == [[1.0, 1.0, 0.3, 0.0, 1.0, 1.0]]  # capped at radius
    delta = torch.zeros(1, 6, 2, dtype=torch.float64)
    delta[0, 2, 0], delta[0, 4, 1] = 0.4, 0.9
    assert state_violations(c, delta)[0].tolist() == [False, False, True, False, False, False]
    delta[0, 3, 0] = 1e-3  # a state of radius 0 may not move at all
    assert state_violations(c, delta)[0, 3]
    assert c.select(torch.tensor([0])).state_radius is c.state_radius
    with pytest.raises(ValueError, match="state_radius"):
        build_constraints(nominal, 0.5, None, state_radius=torch.full((1, 5), 1.0))


def test_the_forward_radius_shrinks_with_progress_and_never_lets_a_step_reverse():
    rng = np.random.default_rng(5)
    speeds = np.array([0.0, 0.0, 0.4, 1.0, 2.0, 8.0, 8.0, 3.0, 0.5, 0.0])  # m per step
    nominal = np.stack([np.concatenate([[0.0], np.cumsum(speeds)]),
                        np.zeros(len(speeds) + 1)], axis=1)
    radius = forward_radius(nominal, 1.0, np.radians(30))
    assert radius.shape == (len(speeds) - 1,)
    assert radius[0] == 0.0 and radius[-1] == 0.0  # standing: not a centimetre sideways
    assert radius[5] == 1.0  # fast: the whole radius
    inner = nominal[1:-1]
    for _ in range(2000):  # random perturbations inside the radii
        phi = rng.uniform(0, 2 * np.pi, len(inner))
        r = radius * np.sqrt(rng.uniform(size=len(inner)))
        moved = inner + r[:, None] * np.stack([np.cos(phi), np.sin(phi)], axis=1)
        step, along = np.diff(moved, axis=0), np.diff(inner, axis=0)
        turning = along[:, 0] > 0
        cos = (step[turning] * along[turning]).sum(-1) / (
            np.linalg.norm(step[turning], axis=-1) * np.linalg.norm(along[turning], axis=-1))
        assert (cos >= np.cos(np.arcsin(np.tan(np.radians(30)))) - 1e-12).all()
        assert np.allclose(moved[~np.r_[turning, False] & ~np.r_[False, turning]],
                           inner[~np.r_[turning, False] & ~np.r_[False, turning]])


def test_an_unknown_neighbour_leaves_the_other_step_to_decide():
    nominal = np.array([[np.nan, np.nan], [0.0, 0.0], [4.0, 0.0], [8.0, 0.0]])
    assert forward_radius(nominal, 1.0, np.radians(30)).tolist() == [1.0, 1.0]


def test_kinematic_violation_charged_to_newest_state():
    t = np.arange(6) * 0.5
    nominal = torch.tensor(np.stack([10 * t, 0 * t], -1)[None])
    c = build_constraints(nominal, 0.5, {"lat_acc": (-2.0, 2.0)})
    delta = torch.zeros(1, 6, 2, dtype=torch.float64)
    delta[0, 5, 1] = 0.9  # bends only the last step: 3.6 m/s^2 over states 3..5
    bad = state_violations(c, delta)[0]
    assert bad.tolist() == [False] * 5 + [True]


def test_corridor_and_obstacles():
    t = np.arange(6) * 0.5
    nominal = torch.tensor(np.stack([10 * t, 0 * t], -1)[None])
    corridor = Corridor(
        segments=torch.tensor([[[[-10.0, 0.0], [40.0, 0.0]]]]),
        half_width=torch.tensor([[0.5]]),
    )
    box = torch.tensor([[[[9.0, -2.0], [11.0, -2.0], [11.0, -0.6], [9.0, -0.6]]]])
    obstacles = Obstacles(polygons=box, valid=torch.tensor([[True]]), clearance=0.3)
    c = build_constraints(nominal, 0.5, None, corridor=corridor, obstacles=obstacles)
    delta = torch.zeros(1, 6, 2, dtype=torch.float64)
    assert is_feasible(c, delta).all()
    delta[0, 1, 1] = 0.7  # leaves the corridor
    delta[0, 2, 1] = -0.45  # inside corridor but 0.15 m from the box at x = 10
    assert state_violations(c, delta)[0].tolist() == [False, True, True, False, False, False]


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"bounds": {"yaw": (0, 1)}}, "unknown kinematic"),
        ({"bounds": {"speed": (2.0, 1.0)}}, "lo <= hi"),
        ({"bounds": None, "radius": 0.0}, "radius"),
    ],
)
def test_bad_input_is_named(kwargs, message):
    nominal = torch.tensor(curved_histories(np.random.default_rng(3), 1, 6))
    with pytest.raises(ValueError, match=message):
        build_constraints(nominal, 0.5, **kwargs)


def test_nan_nominal_rejected():
    nominal = torch.zeros(1, 6, 2, dtype=torch.float64)
    nominal[0, 2, 0] = float("nan")
    with pytest.raises(ValueError, match="NaN"):
        build_constraints(nominal, 0.5, BOUNDS)


def test_violation_can_be_charged_to_the_oldest_state():
    t = np.arange(6) * 0.5
    nominal = torch.tensor(np.stack([10 * t, 0 * t], -1)[None])
    c = build_constraints(nominal, 0.5, {"lat_acc": (-2.0, 2.0)})
    delta = torch.zeros(1, 6, 2, dtype=torch.float64)
    delta[0, 5, 1] = 0.9  # lat_acc over states 3..5
    assert state_violations(c, delta, charge="oldest")[0].tolist() == [False] * 3 + [True, False,
                                                                                     False]


def test_band_step_is_how_far_one_state_moves_before_a_band_stops_it():
    dt, h = 0.5, 2.0
    straight = torch.stack([torch.arange(6.0) * 5.0, torch.zeros(6)], -1)[None].double()
    c = build_constraints(straight, dt, {"lon_acc": (-h, h)}, radius=1.0)
    step = float(band_step(c)[0])
    assert step == pytest.approx(h * dt**2 / 2)  # a second difference moves by 2 d / dt^2
    for factor, feasible in ((0.99, True), (1.01, False)):
        delta = torch.zeros_like(straight)
        delta[0, 3, 0] = factor * step  # one interior state, along the track
        assert bool(is_feasible(c, delta)[0]) is feasible
    jerk = build_constraints(straight, dt, {"lon_acc": (-h, h), "lat_jerk": (-1.0, 1.0)})
    assert float(band_step(jerk)[0]) == pytest.approx(1.0 * dt**3 / 3)  # the smaller one
    loose = build_constraints(straight, dt, {"lon_acc": (-100.0, 100.0)}, radius=1.0)
    assert float(band_step(loose)[0]) == 1.0  # at most the radius
    assert float(band_step(build_constraints(straight, dt, None, radius=3.0))[0]) == 3.0
    no_lateral_jerk = build_constraints(straight, dt, {"lat_jerk": (0.0, 0.0)}, radius=1.0)
    assert float(band_step(no_lateral_jerk)[0]) == pytest.approx(0.01)  # the floor, not ~1e-4


def test_short_histories_keep_the_quantities_they_define():
    """P = 3 with the dataset's full bounds crashed: no jerk exists on 3 states."""
    nominal = torch.tensor([[[0.0, 0.0], [5.0, 0.0], [10.0, 0.0]]], dtype=torch.float64)
    bounds = {q: (-100.0, 100.0) for q in QUANTITIES}
    constraints = build_constraints(nominal, 0.5, bounds)
    assert constraints.quantities == ("speed", "lon_acc", "lat_acc")


def test_non_finite_geometry_and_settings_are_refused():
    """NaN padding made every corridor slack NaN: the corridor was off, and passed the check."""
    nominal = torch.zeros(1, 4, 2, dtype=torch.float64)
    nominal[0, :, 0] = torch.arange(4.0)
    segments = torch.tensor([[[[0.0, 0.0], [10.0, 0.0]], [[float("nan")] * 2] * 2]])
    half_width = torch.tensor([[1.0, -float("inf")]])
    with pytest.raises(ValueError, match="corridor segments must be finite"):
        build_constraints(nominal, 0.5, None, corridor=Corridor(segments, half_width))
    for dt, radius in ((0.0, 1.0), (float("nan"), 1.0), (0.5, float("inf"))):
        with pytest.raises(ValueError, match="dt must be|radius must be"):
            build_constraints(nominal, dt, None, radius=radius)


def test_a_curvature_bound_keeps_a_slow_step_from_turning_and_leaves_a_fast_one():
    """0.2 1/m: a 0.16 m step (walking pace at 2 Hz) may turn by 0.032 rad, not 30 degrees;
    a 4 m step (8 m/s) keeps the 30 degree bound, to the last bit."""
    speeds = np.array([4.0, 4.0, 4.0, 0.16, 0.16, 0.16])
    nominal = np.stack([np.concatenate([[0.0], np.cumsum(speeds)]),
                        np.zeros(len(speeds) + 1)], axis=1)
    free = forward_radius(nominal, 1.0, np.radians(30))
    bound = forward_radius(nominal, 1.0, np.radians(30), max_curvature=0.2)
    assert bound[:2].tolist() == free[:2].tolist()
    np.testing.assert_allclose(bound[3:], 0.5 * np.tan(0.2 * 0.16) * 0.16, rtol=1e-12)
    assert (bound[3:] < free[3:] / 10).all()
