"""The adaptive attacker: TA4TP that knows the detector (:mod:`attacks.detect`).

It minimises, per case, J + ``weight`` x max(0, score / threshold - ``margin``): the
targeted loss plus a hinge on the detector's score of the perturbed input, which is zero
once the score is a safe margin under the threshold. It starts from the non-adaptive
attack's result (a case that result already hides costs nothing), and the best iterate is
the one of lowest J + hinge. The spread score's noise is drawn afresh at every evaluation
(expectation over transformation, EOT: the attacker does not know the detector's noise
seed); the kinematic score has no noise.
"""

from __future__ import annotations

import dataclasses
import itertools

import numpy as np
import torch

from attacks.detect import Detector
from attacks.objective import weighted_distance
from attacks.seeding import derive_seed
from attacks.ta4tp import AttackConfig, AttackProblem, AttackResult, minimise, ta4tp
from predictors.base import Predictor

ADAPTIVE_WEIGHT = 10.0
"""Metres of loss per unit of the score's excess over ``margin`` x threshold."""
ADAPTIVE_MARGIN: dict[str, float] = {"spread": 0.8, "kinematic": 0.98}
"""Per score, the fraction of the threshold where the hinge starts: room for the detector's
own noise (the spread score's seed is unknown to the attacker; the kinematic score is exact)."""


def adaptive_ta4tp(
    model: Predictor, problem: AttackProblem, config: AttackConfig, detector: Detector,
    weight: float = ADAPTIVE_WEIGHT, margin: float | None = None, eot_seed: int = 1,
    start: np.ndarray | None = None,
) -> AttackResult:
    """TA4TP against ``model`` with the detector's hinge in the loss.

    Args:
        detector: a calibrated detector (finite threshold > 0).
        margin: where the hinge starts, a fraction of the threshold; None:
            :data:`ADAPTIVE_MARGIN` of the detector's score.
        eot_seed: the attacker's noise stream: evaluation i draws seed (eot_seed, i).
        start: ``(B, P, 2)`` metres, the Delta to start from; None: the result of
            ``ta4tp(model, problem, config)`` (run here).

    Returns:
        The attack's result; ``J (B,)`` metres is the targeted loss alone (without the hinge)
        at the kept ``perturbed (B, P, 2)`` metres.
    """
    if not np.isfinite(detector.threshold) or detector.threshold <= 0:
        raise ValueError(f"the detector needs a finite threshold > 0, got {detector.threshold}")
    margin = ADAPTIVE_MARGIN[detector.score] if margin is None else margin
    target, weights = problem.target.double(), problem.weights.double()
    calls = itertools.count()

    def loss(pred: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
        return weighted_distance(pred, target[index], weights)

    def hinge(scene: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
        seed = derive_seed(eot_seed, next(calls))
        score = detector.scores(model, scene, problem.mask[index], problem.agent[index], seed)
        return weight * torch.relu(score / detector.threshold - margin)

    if start is None:
        start = ta4tp(model, problem, config).delta
    warm = dataclasses.replace(problem, initial=torch.as_tensor(start, dtype=torch.float64))
    result = minimise(model, warm, loss, config, scene_loss=hinge)
    pure = weighted_distance(torch.as_tensor(result.predicted), target, weights)
    return dataclasses.replace(result, J=pure.numpy())
