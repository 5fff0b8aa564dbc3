import dataclasses

import numpy as np
import pytest
import torch
from hypothesis import given, settings
from hypothesis import strategies as st

from attacks.constraints import band_step, build_constraints, is_feasible
from attacks.experiments import check_problem
from attacks.ta4tp import AttackConfig, perturbed_scene, rotation_init, smooth_basis, ta4tp
from tests.attacks.helpers import LinearPredictor, scene_problem

P, F = 6, 6


@pytest.fixture(scope="module")
def model64(model):
    """The same model in float64, for tests of exact batching: in float32 a batch and a
    lone case round differently (by CPU kernel), and the optimiser carries that to 1e-4 m."""
    return LinearPredictor(P, F).double().eval()


def _in_float64(problem):
    return dataclasses.replace(problem, history=problem.history.double())


def _reachable_problem(model, seed: int, B: int = 4):
    """Targets = the model's prediction for the nominal shifted by a constant.

    A constant shift keeps every kinematic quantity, so the optimum J is 0.
    """
    problem = scene_problem(np.random.default_rng(seed), B, 3, P, F)
    if next(model.parameters()).dtype == torch.float64:
        problem = _in_float64(problem)
    shift = torch.tensor([0.3, -0.2], dtype=torch.float64).expand(B, P, 2)
    with torch.no_grad():
        target = model.predict_agent(perturbed_scene(problem, shift), problem.mask, problem.agent)
    return dataclasses.replace(problem, target=target.double())


MODES = ["penalty", "project", "project_penalty"]


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("optimizer", ["adam", "gd"])
def test_attack_drives_loss_to_the_known_optimum(model, optimizer, mode):
    problem = _reachable_problem(model, 0)
    start = ta4tp(model, problem, AttackConfig(optimizer=optimizer, k_max=0))
    lr = 0.1 if optimizer == "adam" else 0.3
    scale = "case" if mode == "project" else "coordinate"  # the best setting of each mode
    end = ta4tp(model, problem, AttackConfig(optimizer=optimizer, k_max=150, lr=lr, tau=0.0,
                                             constraint_mode=mode, adam_scale=scale))
    assert np.all(end.J < start.J)
    assert end.J.max() < 0.05
    assert is_feasible(problem.constraints, torch.tensor(end.delta)).all()


def test_result_is_consistent(model):
    problem = _reachable_problem(model, 1)
    result = ta4tp(model, problem, AttackConfig(k_max=20))
    with torch.no_grad():
        pred = model.predict_agent(
            perturbed_scene(problem, torch.tensor(result.delta)), problem.mask, problem.agent
        )
    assert np.allclose(pred.numpy(), result.predicted, atol=1e-5)
    assert np.allclose(result.perturbed, problem.constraints.nominal.numpy() + result.delta)
    assert np.all(result.stop_seconds <= result.wall_seconds + 1e-9)


@pytest.mark.parametrize("mode", MODES)
def test_batched_equals_one_at_a_time(model64, mode):
    model = model64
    problem = _reachable_problem(model, 2, B=5)
    config = AttackConfig(k_max=40, tau=0.05, restarts=1, constraint_mode=mode)
    batched = ta4tp(model, problem, config)
    for b in range(5):
        alone = ta4tp(model, problem.select(torch.tensor([b])), config)
        assert alone.iterations[0] == batched.iterations[b]
        assert np.allclose(alone.J[0], batched.J[b], atol=1e-6)
        assert np.allclose(alone.perturbed[0], batched.perturbed[b], atol=1e-6)


@pytest.mark.parametrize("mode", MODES)
def test_early_stop_is_per_case(model, mode):
    problem = _reachable_problem(model, 3, B=4)
    hard = problem.target.clone()
    hard[2:] += 8.0  # unreachable within a 1 m budget
    problem = dataclasses.replace(problem, target=hard)
    result = ta4tp(model, problem, AttackConfig(k_max=60, tau=0.05, constraint_mode=mode))
    assert np.all(result.J[:2] < 0.05) and np.all(result.iterations[:2] < 60)
    assert np.all(result.iterations[2:] == 60) and np.all(result.J[2:] > 1.0)
    assert np.all(result.stop_seconds[:2] <= result.stop_seconds[2:].min())


@pytest.mark.parametrize("mode", MODES)
def test_frozen_states_stay_exactly_nominal(model, mode):
    frozen = np.zeros((3, P), dtype=bool)
    frozen[:, :3] = True
    problem = scene_problem(np.random.default_rng(4), 3, 2, P, F, frozen=frozen)
    result = ta4tp(model, problem, AttackConfig(k_max=30, constraint_mode=mode))
    nominal = problem.constraints.nominal.numpy()
    assert np.array_equal(result.perturbed[:, :3], nominal[:, :3])
    assert np.any(result.perturbed[:, 3:] != nominal[:, 3:])


def test_restarts_never_worse_and_deterministic(model):
    problem = scene_problem(np.random.default_rng(5), 4, 2, P, F)
    one = ta4tp(model, problem, AttackConfig(k_max=15, tau=0.0))
    more = ta4tp(model, problem, AttackConfig(k_max=15, tau=0.0, restarts=2))
    again = ta4tp(model, problem, AttackConfig(k_max=15, tau=0.0, restarts=2))
    assert np.all(more.J <= one.J + 1e-12)
    assert np.array_equal(more.perturbed, again.perturbed)


def test_non_finite_loss_is_reported(model):
    problem = scene_problem(np.random.default_rng(6), 2, 2, P, F)

    class Diverging(type(model)):
        def predict(self, history, mask):
            return super().predict(history, mask) * float("nan")

    broken = Diverging.__new__(Diverging)
    broken.__dict__.update(model.__dict__)
    with pytest.raises(FloatingPointError, match="not finite"):
        ta4tp(broken, problem, AttackConfig(k_max=3))


def test_inconsistent_problems_are_refused():
    """A wrong agent index attacked another vehicle with the adversary's trajectory; a NaN
    target, a hidden adversary or a model of another frame rate failed late or not at all."""
    problem = scene_problem(np.random.default_rng(6), 2, 2, P, F)
    bad = problem.target.clone()
    bad[0, 0, 0] = float("nan")
    cases = {"target must be": {"target": bad},
             "agent must be": {"agent": problem.agent + problem.history.shape[1]},
             "mask True": {"mask": torch.zeros_like(problem.mask)},
             "seeds must": {"seeds": problem.seeds[:1]}}
    other = (problem.agent + 1) % problem.history.shape[1]
    if not torch.allclose(problem.history[torch.arange(2), other].double(),
                          problem.constraints.nominal):
        cases["points at another vehicle"] = {"agent": other}
    for message, change in cases.items():
        with pytest.raises(ValueError, match=message):
            dataclasses.replace(problem, **change)


@pytest.mark.parametrize("weights", [[0.5, 0.5], [2.0] + [-0.2] * 5, [0.1] * 6])
def test_problem_with_bad_weights_is_refused(weights):
    problem = scene_problem(np.random.default_rng(6), 2, 2, P, F)
    with pytest.raises(ValueError, match="weights must"):
        dataclasses.replace(problem, weights=torch.tensor(weights, dtype=torch.float64))


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 100_000), lr=st.sampled_from([0.05, 0.3, 1.0]),
       k_max=st.integers(0, 12), optimizer=st.sampled_from(["adam", "gd"]),
       mode=st.sampled_from(MODES))
def test_results_pass_the_independent_check(model, seed, lr, k_max, optimizer, mode):
    """Large steps leave the bands; only feasible iterates (or the repaired last one) count."""
    problem = scene_problem(np.random.default_rng(seed), 3, 2, P, F)
    result = ta4tp(model, problem, AttackConfig(k_max=k_max, lr=lr, optimizer=optimizer,
                                                penalty_start=0.01, penalty_end=0.1,
                                                constraint_mode=mode))
    assert check_problem(problem, result.perturbed).passed.all()
    with torch.no_grad():
        pred = model.predict_agent(
            perturbed_scene(problem, torch.tensor(result.delta)), problem.mask, problem.agent)
    assert np.allclose(pred.numpy(), result.predicted, atol=1e-5)


def test_penalty_weight_is_geometric_from_start_to_end():
    config = AttackConfig(k_max=11, penalty_start=2.0, penalty_end=2000.0)
    weights = [config.penalty_weight(k) for k in range(11)]
    assert weights[0] == pytest.approx(2.0) and weights[-1] == pytest.approx(2000.0)
    assert np.allclose(np.diff(np.log(weights)), np.log(1000.0) / 10)


@pytest.mark.parametrize("field", [
    {"optimizer": "sgd"}, {"lr": 0.0}, {"anchor": "x"}, {"constraint_mode": "clip"},
    {"penalty_start": 0.0}, {"penalty_shrink": 0.5},
])
def test_bad_config_is_named(field):
    with pytest.raises(ValueError, match=next(iter(field))):
        AttackConfig(**field)


def test_smooth_basis_is_invertible_and_scaled():
    T = smooth_basis(6)
    assert torch.linalg.matrix_rank(T) == 6
    assert torch.allclose(T.abs().amax(0), torch.ones(6, dtype=torch.float64))
    assert torch.allclose(T[:, 0], torch.ones(6, dtype=torch.float64))


def test_smooth_basis_attack_reduces_loss_and_stays_feasible(model):
    problem = _reachable_problem(model, 7)
    start = ta4tp(model, problem, AttackConfig(k_max=0, basis="smooth"))
    end = ta4tp(model, problem, AttackConfig(k_max=60, basis="smooth", tau=0.0))
    assert np.all(end.J < start.J)
    assert is_feasible(problem.constraints, torch.tensor(end.delta)).all()


def test_rotation_init_is_rigid_bounded_and_turns_toward_the_target():
    from predictors.kinematics import kinematics

    problem = scene_problem(np.random.default_rng(8), 5, 2, P, F)
    delta = rotation_init(problem)
    nominal = problem.constraints.nominal
    before, after = kinematics(nominal, 0.5), kinematics(nominal + delta, 0.5)
    for q in before:
        assert torch.allclose(before[q], after[q], atol=1e-6), q
    assert torch.linalg.norm(delta, dim=-1).max() <= 0.9 + 1e-9
    assert torch.all(delta[:, -1] == 0)

    def angle_to_goal(x):
        heading, goal = x[:, -1] - x[:, -2], problem.target[:, -1] - x[:, -1]
        cos = (heading * goal).sum(-1) / heading.norm(dim=-1) / goal.norm(dim=-1)
        return torch.acos(cos.clamp(-1.0, 1.0))

    assert torch.all(angle_to_goal(nominal + delta) <= angle_to_goal(nominal) + 1e-9)


def test_rotate_init_attack_feasible(model):
    problem = scene_problem(np.random.default_rng(9), 4, 2, P, F)
    result = ta4tp(model, problem, AttackConfig(k_max=20, init="rotate"))
    assert is_feasible(problem.constraints, torch.tensor(result.delta)).all()


def test_per_case_adam_step_keeps_the_gradient_direction(model):
    problem = scene_problem(np.random.default_rng(10), 3, 2, P, F, bounds=None)
    config = AttackConfig(k_max=0, lr=0.01, adam_scale="case", init="random", init_radius=0.0)
    start = torch.tensor(ta4tp(model, problem, config).delta)
    x = start.clone().requires_grad_(True)
    pred = model.predict_agent(perturbed_scene(problem, x), problem.mask, problem.agent)
    loss = torch.sqrt(((pred.double() - problem.target) ** 2).sum(-1) + 1e-12)
    (grad,) = torch.autograd.grad((loss * problem.weights).sum(), x)
    step = torch.tensor(ta4tp(model, problem, dataclasses.replace(config, k_max=1)).delta) - start
    cosine = (step * -grad).sum((1, 2)) / step.norm(dim=(1, 2)) / grad.norm(dim=(1, 2))
    assert torch.allclose(cosine, torch.ones(3, dtype=torch.float64), atol=1e-6)
    rms = step.pow(2).mean((1, 2)).sqrt()
    assert torch.allclose(rms, torch.full((3,), 0.01, dtype=torch.float64), rtol=1e-3)


@pytest.mark.parametrize("mode", MODES)
def test_result_is_never_worse_than_no_perturbation(model, mode):
    """A start that hurts (a far-off random Delta^0, one step) still returns J <= J(0)."""
    problem = scene_problem(np.random.default_rng(11), 4, 2, P, F)
    with torch.no_grad():
        pred = model.predict_agent(problem.history, problem.mask, problem.agent)
    unattacked = torch.sqrt(((pred.double() - problem.target) ** 2).sum(-1) + 1e-12)
    unattacked = (unattacked * problem.weights).sum(-1).numpy()
    config = AttackConfig(k_max=1, init="random", init_radius=1.0, lr=1e-6, tau=0.0,
                          constraint_mode=mode)
    result = ta4tp(model, problem, config)
    assert (result.J - unattacked <= 1e-9).all()


@pytest.mark.parametrize("basis", ["positions", "smooth"])
@pytest.mark.parametrize("optimizer", ["adam", "gd"])
def test_max_step_limits_every_state_step(model, optimizer, basis):
    problem = scene_problem(np.random.default_rng(12), 3, 2, P, F, bounds=None)
    base = AttackConfig(k_max=0, optimizer=optimizer, init="random", init_radius=0.0, tau=0.0,
                        basis=basis)
    start = ta4tp(model, problem, base).delta
    free = ta4tp(model, problem, dataclasses.replace(base, k_max=1, lr=50.0)).delta - start
    limited = ta4tp(model, problem, dataclasses.replace(base, k_max=1, lr=50.0,
                                                        max_step=0.05)).delta - start
    assert np.linalg.norm(free, axis=-1).max() > 0.05
    assert np.linalg.norm(limited, axis=-1).max() <= 0.05 + 1e-9
    assert np.linalg.norm(limited, axis=-1).max() > 0.04


def test_batched_equals_one_at_a_time_when_the_last_iterate_is_repaired(model64, monkeypatch):
    """A weak penalty and long steps leave the last iterates outside the bands."""
    import attacks.ta4tp as module

    model = model64
    problem = _in_float64(scene_problem(np.random.default_rng(13), 5, 2, P, F))
    config = AttackConfig(k_max=8, lr=0.6, tau=0.0, penalty_start=1e-3, penalty_end=1e-2)
    repaired = []
    original = module._repair

    def counting(*args):
        repaired.append(args[4].numel())  # the cases whose last iterate is infeasible
        return original(*args)

    monkeypatch.setattr(module, "_repair", counting)
    batched = ta4tp(model, problem, config)
    alone = [ta4tp(model, problem.select(torch.tensor([b])), config) for b in range(5)]
    assert repaired and repaired[0] > 0  # the batched run repaired some last iterates
    for b in range(5):
        assert np.allclose(alone[b].J[0], batched.J[b], atol=1e-6)
        assert np.allclose(alone[b].perturbed[0], batched.perturbed[b], atol=1e-6)
    assert check_problem(problem, batched.perturbed).passed.all()


def test_a_case_already_below_tau_unperturbed_stops_at_once(model):
    problem = _reachable_problem(model, 14, B=3)
    with torch.no_grad():
        pred = model.predict_agent(problem.history, problem.mask, problem.agent)
    target = problem.target.clone()
    target[0] = pred[0].double()  # case 0: the unattacked prediction is the target
    result = ta4tp(model, dataclasses.replace(problem, target=target),
                   AttackConfig(k_max=30, tau=0.01))
    assert result.iterations[0] == 0 and result.J[0] < 0.01
    assert np.all(result.delta[0] == 0)
    assert np.all(result.iterations[1:] > 0)


def test_steps_are_in_units_of_the_step_scale(model):
    problem = scene_problem(np.random.default_rng(14), 3, 2, P, F, bounds=None)  # scale: 1 m
    config = AttackConfig(k_max=1, init="random", init_radius=0.0, tau=0.0, lr=0.05,
                          schedule="constant")
    metres = ta4tp(model, problem, config).delta  # Adam's first step: lr per coordinate
    half = dataclasses.replace(problem, step_scale=torch.full((3,), 0.5, dtype=torch.float64))
    halved = ta4tp(model, half, config).delta
    moved = np.abs(metres) > 1e-6
    assert moved.mean() > 0.9
    np.testing.assert_allclose(np.abs(metres[moved]), 0.05, rtol=1e-4)
    np.testing.assert_allclose(halved, metres / 2, atol=1e-9)
    with pytest.raises(ValueError, match="step_scale"):
        dataclasses.replace(problem, step_scale=torch.ones(2, dtype=torch.float64))


@pytest.mark.parametrize("mode", MODES)
def test_batched_equals_one_at_a_time_with_per_case_step_scales(model64, mode):
    model = model64
    problem = _reachable_problem(model, 15, B=5)
    problem = dataclasses.replace(
        problem, step_scale=torch.tensor([0.2, 1.0, 0.5, 2.0, 0.05], dtype=torch.float64))
    config = AttackConfig(k_max=30, tau=0.05, restarts=1, constraint_mode=mode, max_step=0.5)
    batched = ta4tp(model, problem, config)
    assert len(set(batched.iterations.tolist())) > 1  # cases stop at different steps
    for b in range(5):
        alone = ta4tp(model, problem.select(torch.tensor([b])), config)
        assert alone.iterations[0] == batched.iterations[b]
        assert np.allclose(alone.perturbed[0], batched.perturbed[b], atol=1e-6)


def test_default_step_scale_is_the_band_step(model):
    problem = scene_problem(np.random.default_rng(16), 3, 2, P, F)  # with kinematic bounds
    scale = band_step(problem.constraints)
    assert torch.all(scale < 1.0)  # the bands, not the radius, set it here
    torch.testing.assert_close(problem.scale(), scale)
    config = AttackConfig(k_max=5)
    default = ta4tp(model, problem, config)
    explicit = ta4tp(model, dataclasses.replace(problem, step_scale=scale), config)
    metres = ta4tp(model, dataclasses.replace(
        problem, step_scale=torch.ones(3, dtype=torch.float64)), config)
    np.testing.assert_array_equal(default.delta, explicit.delta)
    assert not np.allclose(default.delta, metres.delta)


@pytest.mark.parametrize("optimizer", ["adam", "gd"])
def test_max_step_is_in_units_of_the_step_scale(model, optimizer):
    problem = scene_problem(np.random.default_rng(17), 3, 2, P, F, bounds=None)
    scale = torch.tensor([0.5, 1.0, 2.0], dtype=torch.float64)
    problem = dataclasses.replace(problem, step_scale=scale)
    base = AttackConfig(k_max=0, optimizer=optimizer, init="random", init_radius=0.0, tau=0.0)
    start = ta4tp(model, problem, base).delta
    step = ta4tp(model, problem, dataclasses.replace(base, k_max=1, lr=50.0,
                                                     max_step=0.1)).delta - start
    longest = np.linalg.norm(step, axis=-1).max(-1)  # (3,) m
    np.testing.assert_allclose(longest, 0.1 * scale.numpy(), rtol=1e-6)


def test_constraints_of_another_frame_rate_are_refused(model):
    problem = scene_problem(np.random.default_rng(6), 2, 2, P, F)
    slower = build_constraints(problem.constraints.nominal, 2 * model.dt, None)
    with pytest.raises(ValueError, match="constraints were built with dt="):
        ta4tp(model, dataclasses.replace(problem, constraints=slower), AttackConfig(k_max=2))
