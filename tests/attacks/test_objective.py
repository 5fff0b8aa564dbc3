import numpy as np
import pytest
import torch

from attacks.objective import (
    average_displacement,
    check_weights,
    exponential_weights,
    weighted_distance,
)


def test_exponential_weights_increase_and_sum_to_one():
    w = exponential_weights(6, decay=0.7)
    assert w.shape == (6,)
    assert np.isclose(w.sum(), 1.0)
    assert np.all(np.diff(w) > 0)
    assert np.all((w > 0) & (w <= 1))


def test_decay_one_is_uniform():
    assert np.allclose(exponential_weights(4, decay=1.0), 0.25)


@pytest.mark.parametrize("bad", [np.array([0.5, 0.6]), np.array([1.5, -0.5]), np.ones(3) / 3])
def test_check_weights_rejects_bad_weights(bad):
    with pytest.raises(ValueError, match="weights"):
        check_weights(bad, 2)


def test_weighted_distance_is_weighted_sum_of_norms():
    pred = torch.zeros(1, 2, 2, dtype=torch.float64)
    target = torch.tensor([[[3.0, 4.0], [0.0, 1.0]]], dtype=torch.float64)
    J = weighted_distance(pred, target, torch.tensor([0.25, 0.75], dtype=torch.float64))
    assert J.item() == pytest.approx(0.25 * 5 + 0.75 * 1, abs=1e-6)


def test_weighted_distance_gradient_finite_at_zero():
    pred = torch.zeros(1, 2, 2, dtype=torch.float64, requires_grad=True)
    J = weighted_distance(pred, torch.zeros(1, 2, 2, dtype=torch.float64),
                          torch.tensor([0.5, 0.5], dtype=torch.float64))
    J.sum().backward()
    assert torch.isfinite(pred.grad).all()


def test_average_displacement():
    a = np.zeros((2, 3, 2))
    b = np.zeros((2, 3, 2))
    b[1, :, 0] = [1.0, 2.0, 3.0]
    assert np.allclose(average_displacement(a, b), [0.0, 2.0])
