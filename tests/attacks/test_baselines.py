import numpy as np
import torch

from attacks.baselines import ball_noise, budget_noise, untargeted
from attacks.constraints import is_feasible
from attacks.objective import average_displacement
from attacks.ta4tp import AttackConfig
from tests.attacks.helpers import LinearPredictor, curved_histories, scene_problem


def test_ball_noise_stays_in_the_radius_and_is_seeded():
    trajectory = curved_histories(np.random.default_rng(0), 4, 6)
    noisy = ball_noise(trajectory, 0.02, np.random.default_rng(1))
    again = ball_noise(trajectory, 0.02, np.random.default_rng(1))
    mean_step = np.linalg.norm(np.diff(trajectory, axis=1), axis=-1).mean(-1)
    shift = np.linalg.norm(noisy - trajectory, axis=-1)
    assert np.all(shift <= 0.02 * mean_step[:, None] + 1e-12)
    assert np.all(shift > 0)
    assert np.array_equal(noisy, again)


def test_budget_noise_is_feasible():
    problem = scene_problem(np.random.default_rng(2), 6, 2, 6, 6)
    delta = budget_noise(problem.constraints, np.random.default_rng(3))
    assert is_feasible(problem.constraints, torch.tensor(delta)).all()
    assert np.abs(delta).max() > 0.05


def test_untargeted_attack_increases_the_displacement():
    torch.set_num_threads(1)
    model = LinearPredictor(6, 6).eval()
    problem = scene_problem(np.random.default_rng(4), 4, 2, 6, 6)
    with torch.no_grad():
        clean = model.predict_agent(problem.history, problem.mask, problem.agent).double()
    result = untargeted(model, problem, clean, AttackConfig(k_max=30))
    assert np.all(average_displacement(result.predicted, clean.numpy()) > 0.3)
    assert np.all(result.iterations == 30)
