import numpy as np
import torch

from attacks.constraints import Corridor, Obstacles, build_constraints
from attacks.penalty import violation
from predictors.kinematics import kinematics
from tests.attacks.helpers import BOUNDS, curved_histories


def _constraints(seed: int, B: int = 3):
    nominal = torch.tensor(curved_histories(np.random.default_rng(seed), B, 6))
    return build_constraints(nominal, 0.5, BOUNDS)


def test_no_violation_at_the_nominal_and_for_a_rigid_shift():
    c = _constraints(0)
    zero = torch.zeros_like(c.nominal)
    assert torch.all(violation(c, zero, 0.01) == 0)
    shift = torch.tensor([0.4, -0.3], dtype=torch.float64).expand_as(zero)
    assert torch.all(violation(c, shift, 0.01) == 0)  # a translation changes no kinematics


def test_zigzag_is_penalised_and_grows_with_its_size():
    c = _constraints(1)
    zigzag = torch.zeros_like(c.nominal)
    zigzag[:, 3] = torch.tensor([0.0, 0.6])
    small, large = violation(c, 0.5 * zigzag, 0.0), violation(c, zigzag, 0.0)
    lat = kinematics(c.nominal + zigzag, 0.5)["lat_acc"].abs().amax(-1)
    assert torch.all(lat > BOUNDS["lat_acc"][1])  # the zigzag breaks the lateral bound
    assert torch.all(large > small) and torch.all(large > 0)


def test_gradient_step_reduces_the_violation():
    c = _constraints(1)
    delta = torch.zeros_like(c.nominal)
    delta[:, 3] = torch.tensor([0.0, 0.6])
    x = delta.clone().requires_grad_(True)
    before = violation(c, x, 0.01)
    (grad,) = torch.autograd.grad(before.sum(), x)
    after = violation(c, delta - 1e-4 * grad / grad.norm(), 0.01)
    assert torch.all(before > 0) and torch.all(after < before.detach())


def test_shrink_penalises_values_just_inside_the_band():
    c = _constraints(3, B=1)
    delta = torch.zeros_like(c.nominal)
    delta[0, 3, 1] = 0.2
    lat = kinematics(c.nominal + delta, 0.5)["lat_acc"].abs().amax()
    hi = float(c.kin_hi[0, c.quantities.index("lat_acc")])
    assert lat < hi  # feasible, but ...
    width = float(c.kin_hi[0, 2] - c.kin_lo[0, 2])
    shrink = (hi - float(lat)) / width + 0.05  # ... inside the shrunk band's margin
    assert violation(c, delta, 0.0)[0] == 0 and violation(c, delta, shrink)[0] > 0


def test_corridor_excess_is_penalised_in_metres():
    nominal = torch.tensor([[[float(i), 0.0] for i in range(6)]], dtype=torch.float64)
    segments = torch.tensor([[[[0.0, 0.0], [10.0, 0.0]]]], dtype=torch.float64)
    corridor = Corridor(segments, torch.tensor([[1.5]], dtype=torch.float64))
    c = build_constraints(nominal, 0.5, None, radius=3.0, corridor=corridor)
    inside = torch.zeros_like(nominal)
    inside[..., 1] = 1.0
    outside = torch.zeros_like(nominal)
    outside[0, 5, 1] = 2.0  # 0.5 m beyond the 1.5 m half width
    assert violation(c, inside, 0.0)[0] == 0
    assert torch.isclose(violation(c, outside, 0.0)[0], torch.tensor(0.5**2, dtype=torch.float64),
                         atol=1e-2)


def test_padding_corridor_gives_no_penalty_and_no_nan():
    nominal = torch.tensor([[[float(i), 0.0] for i in range(6)]] * 2, dtype=torch.float64)
    segments = torch.tensor([[[[0.0, 0.0], [10.0, 0.0]]]] * 2, dtype=torch.float64)
    half = torch.tensor([[1.5], [-float("inf")]], dtype=torch.float64)  # case 1: padding only
    c = build_constraints(nominal, 0.5, None, radius=3.0, corridor=Corridor(segments, half))
    delta = torch.zeros_like(nominal)
    delta[:, 5, 1] = 2.0
    x = delta.clone().requires_grad_(True)
    value = violation(c, x, 0.0)
    (grad,) = torch.autograd.grad(value.sum(), x)
    assert torch.isfinite(value).all() and torch.isfinite(grad).all()
    assert value[0] > 0 and value[1] == 0


def test_obstacle_intrusion_is_penalised():
    nominal = torch.tensor([[[float(i), 0.0] for i in range(6)]], dtype=torch.float64)
    box = torch.tensor([[[[4.5, 1.0], [5.5, 1.0], [5.5, 2.0], [4.5, 2.0]]]], dtype=torch.float64)
    c = build_constraints(nominal, 0.5, None, radius=3.0,
                          obstacles=Obstacles(box, torch.tensor([[True]]), 0.3))
    clear = torch.zeros_like(nominal)
    inside = torch.zeros_like(nominal)
    inside[0, 5, 1] = 1.5  # (5, 1.5): inside the box
    assert violation(c, clear, 0.0)[0] == 0
    assert violation(c, inside, 0.0)[0] > 0.5**2
