import numpy as np
import pytest
import torch

from attacks.constraints import build_constraints, is_feasible
from attacks.horizon import SlidingWindows, ticks_objective, tiled_weights
from attacks.objective import exponential_weights, weighted_distance
from attacks.ta4tp import AttackConfig, AttackProblem, ta4tp
from tests.attacks.helpers import BOUNDS, curved_histories

P, F, H = 6, 6, 4


def _scene(rng: np.random.Generator, A: int = 3) -> tuple[torch.Tensor, torch.Tensor]:
    L = P - 1 + H
    history = np.stack([curved_histories(rng, 1, L)[0] for _ in range(A)])[None]
    return torch.tensor(history, dtype=torch.float32), torch.ones(1, A, L, dtype=torch.bool)


def test_each_tick_is_the_base_model_on_its_window(model):
    history, mask = _scene(np.random.default_rng(0))
    windows = SlidingWindows(model, H)
    assert (windows.P, windows.F, windows.dt) == (P - 1 + H, H * F, model.dt)
    joint = windows.predict_agent(history, mask, torch.tensor([1]))
    everyone = windows.predict(history, mask)
    for h in range(H):
        alone = model.predict_agent(history[:, :, h:h + P], mask[:, :, h:h + P], torch.tensor([1]))
        torch.testing.assert_close(joint[:, h * F:(h + 1) * F], alone)
        torch.testing.assert_close(everyone[:, 1, h * F:(h + 1) * F], alone)


def test_a_window_of_the_wrong_length_is_refused(model):
    history, mask = _scene(np.random.default_rng(1))
    with pytest.raises(ValueError, match="observed states"):
        SlidingWindows(model, H + 1).predict_agent(history, mask, torch.tensor([0]))


@pytest.mark.parametrize("decay", [1.0, 0.7])
def test_tiled_weights_sum_to_one_and_favour_near_ticks(decay):
    weights = tiled_weights(exponential_weights(F), H, decay)
    assert weights.shape == (H * F,) and weights.sum() == pytest.approx(1.0)
    per_tick = weights.reshape(H, F).sum(1)
    np.testing.assert_allclose(per_tick[1:] / per_tick[:-1], decay)


def _window_problem(model, frozen_count: int, initial: np.ndarray | None = None,
                    bounds=BOUNDS, widen: bool = True):
    rng = np.random.default_rng(2)
    history, mask = _scene(rng)
    nominal = history[0, 0].double()[None]
    frozen = torch.arange(P - 1 + H)[None] < frozen_count
    constraints = build_constraints(nominal, 0.5, bounds, frozen=frozen, widen=widen)
    target = torch.as_tensor(rng.normal(0, 3, size=(1, H * F, 2))) + nominal[:, -1:]
    return AttackProblem(history, mask, torch.tensor([0]), target,
                         torch.as_tensor(tiled_weights(exponential_weights(F), H)),
                         constraints, np.array([5]),
                         initial=None if initial is None else torch.as_tensor(initial))


def test_the_windowed_attack_lowers_j_and_never_moves_a_frozen_state(model):
    windows = SlidingWindows(model, H)
    problem = _window_problem(model, P - 1)
    start = ta4tp(windows, problem, AttackConfig(k_max=0))
    end = ta4tp(windows, problem, AttackConfig(k_max=30, init="random"))
    assert end.J[0] < start.J[0]
    assert np.all(end.delta[0, :P - 1] == 0.0)
    assert bool(is_feasible(problem.constraints, torch.as_tensor(end.delta))[0])


def test_a_warm_start_is_where_the_search_begins(model):
    windows = SlidingWindows(model, H)
    found = ta4tp(windows, _window_problem(model, P - 1), AttackConfig(k_max=30, init="random"))
    warm = ta4tp(windows, _window_problem(model, P - 1, found.delta), AttackConfig(k_max=0))
    assert warm.J[0] == pytest.approx(found.J[0])  # k_max 0: the warm start itself
    np.testing.assert_allclose(warm.delta, found.delta)


def test_without_widening_nothing_feasible_gives_infinite_j(model):
    tight = {q: (0.0, 0.0) for q in BOUNDS}  # no motion at all is permissible
    windows = SlidingWindows(model, H)
    problem = _window_problem(model, P - 1, bounds=tight, widen=False)
    assert not bool(is_feasible(problem.constraints, torch.zeros(1, P - 1 + H, 2))[0])
    result = ta4tp(windows, problem, AttackConfig(k_max=5))
    assert result.J[0] == np.inf
    np.testing.assert_array_equal(result.delta, 0.0)


def _tick_errors(offsets: list[float], F: int = 6) -> tuple[torch.Tensor, torch.Tensor]:
    """A prediction ``(1, H F, 2)`` whose tick h is ``offsets[h]`` m off the zero target."""
    predicted = torch.zeros(1, len(offsets) * F, 2, dtype=torch.float64)
    for h, offset in enumerate(offsets):
        predicted[0, h * F:(h + 1) * F, 1] = offset
    return predicted, torch.zeros_like(predicted)


def test_the_mean_objective_is_the_tiled_weighted_distance():
    weights = torch.as_tensor(tiled_weights(exponential_weights(6), 3, 0.7))
    predicted, target = _tick_errors([3.0, 2.0, 0.5])
    mean = ticks_objective("mean", weights, 3, 0.1)(predicted, target)
    torch.testing.assert_close(mean, weighted_distance(predicted, target, weights))
    prior = torch.tensor([1.0, 0.7, 0.49], dtype=torch.float64) / 2.19
    torch.testing.assert_close(mean, (prior * torch.tensor([3.0, 2.0, 0.5])).sum()[None])


def test_the_soft_minimum_is_reached_by_one_tick():
    """The victim reacts to the first tick that shows the phantom: one tick bent to the
    target is enough; the mean dilutes it with the ticks that are not."""
    weights = torch.as_tensor(tiled_weights(exponential_weights(6), 3, 0.7))
    prior = np.array([1.0, 0.7, 0.49]) / 2.19
    J = np.array([3.0, 2.0, 0.5])
    predicted, target = _tick_errors(list(J))
    for temperature in (0.01, 0.1, 1.0):
        soft = float(ticks_objective("soft_min", weights, 3, temperature)(predicted, target))
        assert J.min() <= soft <= (J + temperature * np.log(1.0 / prior)).min() + 1e-9
    near_min = float(ticks_objective("soft_min", weights, 3, 0.01)(predicted, target))
    assert near_min == pytest.approx(0.5, abs=0.02)
    wide = float(ticks_objective("soft_min", weights, 3, 1e4)(predicted, target))
    assert wide == pytest.approx(float(prior @ J), abs=1e-3)


def test_the_soft_minimum_has_a_gradient_on_the_best_tick():
    weights = torch.as_tensor(tiled_weights(exponential_weights(6), 2, 0.7))
    predicted, target = _tick_errors([3.0, 0.5])
    predicted.requires_grad_(True)
    ticks_objective("soft_min", weights, 2, 0.1)(predicted, target).sum().backward()
    grad = predicted.grad[0, :, 1].abs()
    assert grad[6:].sum() > 1e3 * grad[:6].sum()  # the tick at 0.5 m carries it


@pytest.mark.parametrize(("kind", "temperature"), [("max", 0.1), ("soft_min", 0.0),
                                                   ("soft_min", float("nan"))])
def test_a_ticks_objective_that_does_not_exist_is_refused(kind, temperature):
    with pytest.raises(ValueError):
        ticks_objective(kind, torch.full((12,), 1 / 12), 2, temperature)
