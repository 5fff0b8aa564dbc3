import dataclasses

import numpy as np
import pytest
import torch

from attacks.adaptive import adaptive_ta4tp
from attacks.detect import Detector
from attacks.experiments import check_problem
from attacks.objective import weighted_distance
from attacks.ta4tp import AttackConfig, minimise, perturbed_scene, ta4tp
from tests.attacks.helpers import LinearPredictor, scene_problem

P, F = 6, 6
CONFIG = AttackConfig(k_max=40, tau=0.0)


class BentPredictor(LinearPredictor):
    """A real nonlinear torch model: the linear map of rel + sin(2 rel) / 2 of the relative
    positions rel, so its sensitivity to noise (the spread score) depends on the input."""

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        last = history[..., -1:, :]
        rel = history - last
        rel = (rel + 0.5 * torch.sin(2 * rel)).transpose(-1, -2).flatten(-2)
        return last + self.linear(rel).unflatten(-1, (2, self.F)).transpose(-1, -2)


@pytest.fixture(scope="module")
def model():
    torch.set_num_threads(1)
    return BentPredictor(P, F).eval()


@pytest.fixture(scope="module")
def problem():
    return scene_problem(np.random.default_rng(11), 12, 3, P, F)


def _scores(detector, model, problem, delta):
    scene = perturbed_scene(problem, torch.as_tensor(delta))
    with torch.no_grad():
        return detector.scores(model, scene, problem.mask, problem.agent).numpy()


def _calibrated(score, model, problem):
    """The detector with the threshold at the median score of the non-adaptive attack."""
    plain = ta4tp(model, problem, CONFIG)
    detector = Detector(score, copies=4)
    return detector.calibrated(_scores(detector, model, problem, plain.delta), 0.5), plain


@pytest.mark.parametrize("score", ["kinematic", "spread"])
def test_adaptive_attack_stays_under_the_threshold_and_passes_the_independent_check(
        model, problem, score):
    detector, plain = _calibrated(score, model, problem)
    result = adaptive_ta4tp(model, problem, CONFIG, detector)
    assert bool(check_problem(problem, result.perturbed).passed.all())
    adaptive_scores = _scores(detector, model, problem, result.delta)
    plain_scores = _scores(detector, model, problem, plain.delta)
    flagged = (adaptive_scores > detector.threshold).mean()
    assert flagged < (plain_scores > detector.threshold).mean()
    assert result.J.mean() >= plain.J.mean() - 1e-9  # staying hidden costs J


def test_a_detector_the_plain_attack_already_evades_costs_the_adaptive_attack_nothing(
        model, problem):
    plain = ta4tp(model, problem, CONFIG)
    lenient = Detector("kinematic", threshold=1e9)
    result = adaptive_ta4tp(model, problem, CONFIG, lenient, start=plain.delta)
    assert bool((result.J <= plain.J + 1e-9).all())


def test_adaptive_result_reports_the_targeted_loss_alone(model, problem):
    detector, _ = _calibrated("kinematic", model, problem)
    result = adaptive_ta4tp(model, problem, CONFIG, detector)
    expected = weighted_distance(torch.as_tensor(result.predicted), problem.target,
                                 problem.weights).numpy()
    np.testing.assert_allclose(result.J, expected)


def test_adaptive_attack_is_deterministic(model, problem):
    detector, _ = _calibrated("spread", model, problem)
    first = adaptive_ta4tp(model, problem, CONFIG, detector)
    again = adaptive_ta4tp(model, problem, CONFIG, detector)
    np.testing.assert_array_equal(first.delta, again.delta)


def test_an_uncalibrated_detector_is_refused(model, problem):
    with pytest.raises(ValueError, match="threshold"):
        adaptive_ta4tp(model, problem, CONFIG, Detector("kinematic"))


def test_scene_loss_enters_the_minimised_loss(model, problem):
    """A huge loss on moving the adversary keeps the attack at (nearly) no perturbation."""
    target, weights = problem.target.double(), problem.weights.double()
    rows = torch.arange(problem.history.shape[0])

    def loss(pred, index):
        return weighted_distance(pred, target[index], weights)

    def stay(scene, index):
        moved = scene[rows[: len(index)], problem.agent[index]] - problem.history[index, 0]
        return 1e3 * (moved**2).sum((-1, -2))

    free = minimise(model, problem, loss, CONFIG)
    held = minimise(model, problem, loss, dataclasses.replace(CONFIG, init_radius=0.0,
                                                              init="random"), scene_loss=stay)
    assert np.abs(held.delta).max() < 0.05 < np.abs(free.delta).max()
