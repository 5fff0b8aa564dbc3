"""Detecting perturbed input histories, and a predictor that falls back on detection.

Scores of one agent's observed history (higher = more suspicious):

- ``spread``: how much the predictor's output for the agent moves when every observed
  position of the scene is resampled in a disk of ``fraction`` x the agent's mean step
  length (the noise of the paper's Table 3 protocol): the mean over N seeded noisy copies
  and over the F predicted frames of the distance to the copies' mean prediction, divided
  by the noise radius (a dimensionless gain). The paper (Section V, "DNN Robustness to
  Random Noise on Adversarial Inputs") suggests this stability separates clean from
  adversarial inputs.
- ``kinematic``: the variance of the agent's acceleration vectors over its mean squared
  speed (1/s^2), the anomaly score of Zhang et al. 2022: a perturbation shakes the
  accelerations without changing the speed much.

A :class:`Detector` is a score and a threshold chosen on clean validation inputs for a
stated false-positive rate. :class:`FallbackOnDetection` is the defended predictor.
``python -m attacks.detect`` runs :mod:`attacks.detection_study` (results:
``docs/detection.md``).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

import numpy as np
import torch

from attacks.cases import Cases, plausible_cases, sample_cases
from predictors.base import Predictor
from predictors.data import SceneWindows
from predictors.defended import RandomizedSmoothing

SCORES = ("spread", "kinematic")
DETECTOR_COPIES = 16
"""Noisy copies per spread score."""
DETECTOR_FRACTION = 0.02
"""The spread score's noise radius over the agent's mean step length (the paper's Table 3)."""


def _rows(agent: torch.Tensor) -> torch.Tensor:
    return torch.arange(agent.shape[0], device=agent.device)


def spread_score(
    model: Predictor, history: torch.Tensor, mask: torch.Tensor, agent: torch.Tensor,
    copies: int = DETECTOR_COPIES, fraction: float = DETECTOR_FRACTION, seed: int = 0,
) -> torch.Tensor:
    """``(B,)`` gain: mean distance (m) of ``agent``'s predictions over ``copies`` noisy
    copies of the scene to their mean, over the noise radius (m).

    Args:
        history: ``(B, A, P, 2)`` metres; mask ``(B, A, P)`` bool; agent ``(B,)`` long.
        fraction: noise radius over each agent's mean observed step length.
        seed: the noise's seed (a score is a deterministic function of its input batch).
    """
    noise = RandomizedSmoothing(model, copies=copies, radius=fraction, seed=seed)
    noisy = noise.noisy_copies(history, mask)  # (N, B, A, P, 2)
    B = history.shape[0]
    flat = noisy.reshape(copies * B, *history.shape[1:])
    out = model.predict_agent(flat, mask.repeat(copies, 1, 1), agent.repeat(copies))
    out = out.reshape(copies, B, *out.shape[1:])  # (N, B, F, 2)
    distance = torch.linalg.vector_norm(out - out.mean(0, keepdim=True), dim=-1)  # (N, B, F)
    own = history[_rows(agent), agent]  # (B, P, 2)
    radius = fraction * _mean_step(own, mask[_rows(agent), agent]).detach()
    return distance.mean((0, 2)) / radius.clamp(min=1e-6)


def _mean_step(track: torch.Tensor, seen: torch.Tensor) -> torch.Tensor:
    """Mean length (m) of the observed steps of ``track (B, P, 2)``, ``seen (B, P)``: ``(B,)``."""
    pair = (seen[:, 1:] & seen[:, :-1]).to(track.dtype)
    steps = torch.linalg.vector_norm(track[:, 1:] - track[:, :-1], dim=-1)
    return (steps * pair).sum(-1) / pair.sum(-1).clamp(min=1.0)


def kinematic_score(track: torch.Tensor, dt: float, min_speed: float = 0.5,
                    seen: torch.Tensor | None = None) -> torch.Tensor:
    """``(B,)`` 1/s^2: variance of the acceleration vectors of ``track (B, P, 2)`` metres
    (sum over x and y, m^2/s^4) over the mean squared speed (at least ``min_speed`` m/s).

    With ``seen (B, P)`` bool only velocities between two seen frames and accelerations
    over three count (a history padded by repeating a position is no acceleration); a
    track with no such acceleration scores 0.
    """
    if seen is None:
        seen = torch.ones(track.shape[:2], dtype=torch.bool, device=track.device)
    velocity = (track[:, 1:] - track[:, :-1]) / dt
    v_ok = (seen[:, 1:] & seen[:, :-1]).to(track.dtype)  # (B, P-1)
    acceleration = (velocity[:, 1:] - velocity[:, :-1]) / dt  # (B, P-2, 2)
    a_ok = v_ok[:, 1:] * v_ok[:, :-1]  # (B, P-2)
    count = a_ok.sum(-1)
    mean = (acceleration * a_ok[..., None]).sum(1, keepdim=True) / count.clamp(min=1)[:, None, None]
    variance = (((acceleration - mean) ** 2).sum(-1) * a_ok).sum(-1) / count.clamp(min=1)
    speed2 = ((velocity**2).sum(-1) * v_ok).sum(-1) / v_ok.sum(-1).clamp(min=1)
    return torch.where(count > 0, variance / speed2.clamp(min=min_speed**2),
                       torch.zeros_like(variance))


@dataclass(frozen=True)
class Detector:
    """A score and its threshold: an agent is flagged where its score > ``threshold``.

    Attributes:
        score: one of :data:`SCORES`.
        threshold: the score's threshold (units of the score).
        fpr: the false-positive rate on the clean validation inputs it was chosen for.
        copies, fraction, seed: the spread score's noise (see :func:`spread_score`).
    """

    score: str
    threshold: float = math.inf
    fpr: float = 0.05
    copies: int = DETECTOR_COPIES
    fraction: float = DETECTOR_FRACTION
    seed: int = 0

    def __post_init__(self) -> None:
        if self.score not in SCORES:
            raise ValueError(f"score must be one of {SCORES}, got {self.score!r}")
        if not 0 < self.fpr < 1 or self.copies < 2 or not self.fraction > 0:
            raise ValueError(f"need 0 < fpr < 1, copies >= 2, fraction > 0: {self}")

    def scores(self, model: Predictor, history: torch.Tensor, mask: torch.Tensor,
               agent: torch.Tensor, seed: int | None = None) -> torch.Tensor:
        """``(B,)`` scores of ``agent (B,)`` in scenes ``(B, A, P, 2)`` m, ``(B, A, P)`` bool,
        differentiable in ``history``; ``seed`` replaces the detector's noise seed."""
        if self.score == "kinematic":
            rows = _rows(agent)
            return kinematic_score(history[rows, agent], model.dt, seen=mask[rows, agent])
        return spread_score(model, history, mask, agent, self.copies, self.fraction,
                            self.seed if seed is None else seed)

    def calibrated(self, clean_scores: np.ndarray, fpr: float | None = None) -> Detector:
        """This detector with the threshold flagging a share ``fpr`` (default its own) of
        ``clean_scores (N,)``: their (1 - fpr) quantile."""
        fpr = self.fpr if fpr is None else fpr
        threshold = float(np.quantile(np.asarray(clean_scores, dtype=np.float64), 1 - fpr))
        return dataclasses.replace(self, threshold=threshold, fpr=fpr)


VALIDATION_CASES = 500
"""Clean validation cases the thresholds are chosen on (fewer if the split has fewer)."""


def validation_cases(windows: SceneWindows, seed: int) -> Cases:
    """Up to :data:`VALIDATION_CASES` clean, plausible focal cases of ``windows`` (inside
    their mu +/- 3 sigma band), drawn with the seed's stream 2.

    Raises:
        ValueError: no plausible focal case to draw.
    """
    return sample_cases(windows, VALIDATION_CASES, np.random.default_rng([seed, 2]),
                        plausible_cases(windows, windows.stats.bounds(3.0)))


@torch.no_grad()
def clean_scores(detector: Detector, model: Predictor, validation: Cases) -> np.ndarray:
    """``(N,)`` scores of the ``validation`` cases' focal agents."""
    return detector.scores(model, validation.history, validation.mask,
                           validation.agent).double().numpy()


def calibrate(detector: Detector, model: Predictor, validation: Cases) -> Detector:
    """``detector`` with its threshold at its ``fpr`` of the clean ``validation`` scores."""
    return detector.calibrated(clean_scores(detector, model, validation))


def roc_curve(negatives: np.ndarray, positives: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """``(fpr, tpr)`` of the rule "flag where score >= t" over every threshold t, from
    (0, 0) to (1, 1); ties move both rates in one step (a diagonal segment)."""
    negatives, positives = np.asarray(negatives, float), np.asarray(positives, float)
    if negatives.size == 0 or positives.size == 0:
        raise ValueError("need at least one negative and one positive score")
    thresholds = np.unique(np.concatenate([negatives, positives]))[::-1]
    fpr = np.array([0.0] + [(negatives >= t).mean() for t in thresholds])
    tpr = np.array([0.0] + [(positives >= t).mean() for t in thresholds])
    return fpr, tpr


def auc(negatives: np.ndarray, positives: np.ndarray) -> float:
    """Area under :func:`roc_curve`: P(positive > negative) + P(tie) / 2."""
    fpr, tpr = roc_curve(negatives, positives)
    return float(np.sum(np.diff(fpr) * (tpr[1:] + tpr[:-1]) / 2))


def tpr_at_fpr(negatives: np.ndarray, positives: np.ndarray, fpr: float) -> float:
    """Share of ``positives`` above the threshold that flags at most ``fpr`` of
    ``negatives`` (flag where score > the negatives' ``ceil((1 - fpr) N)``-th smallest)."""
    ordered = np.sort(np.asarray(negatives, float))
    k = min(math.ceil((1 - fpr) * len(ordered) - 1e-9), len(ordered)) - 1
    threshold = ordered[k] if k >= 0 else -math.inf
    return float((np.asarray(positives, float) > threshold).mean())


class FallbackOnDetection(Predictor):
    """``model``'s prediction, replaced by ``fallback``'s for each agent ``detector`` flags.

    The scores are computed without gradient: an attacker differentiating through this
    predictor sees the branch each agent takes, not the detector.
    """

    def __init__(self, model: Predictor, fallback: Predictor, detector: Detector) -> None:
        super().__init__()
        if (model.P, model.F) != (fallback.P, fallback.F) or abs(model.dt - fallback.dt) > 1e-9:
            raise ValueError(f"fallback's layout {(fallback.P, fallback.F, fallback.dt)} is "
                             f"not the model's {(model.P, model.F, model.dt)}")
        self.model, self.fallback, self.detector = model, fallback, detector
        self.P, self.F, self.dt = model.P, model.F, model.dt
        self.name = f"fallback-{model.name}"
        self.flags: torch.Tensor | None = None
        """``(B, A)`` bool: the agents the detector flagged in the last :meth:`predict` call
        (None before the first)."""

    def flagged(self, history: torch.Tensor, mask: torch.Tensor,
                agent: torch.Tensor) -> torch.Tensor:
        """``(B,)`` bool: the detector flags ``agent (B,)`` in scenes ``(B, A, P, 2)`` m."""
        with torch.no_grad():
            scores = self.detector.scores(self.model, history, mask, agent)
        return scores > self.detector.threshold

    def predict_agent(self, history: torch.Tensor, mask: torch.Tensor,
                      agent: torch.Tensor) -> torch.Tensor:
        """``(B, F, 2)`` m of ``agent (B,)`` in each scene."""
        flagged = self.flagged(history, mask, agent)[:, None, None]
        own = self.model.predict_agent(history, mask, agent)
        safe = self.fallback.predict_agent(history, mask, agent).to(own.dtype)
        return torch.where(flagged, safe, own)

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` m, ``(B, A, P)`` bool -> ``(B, A, F, 2)`` m (every agent scored)."""
        B, A = history.shape[:2]
        agent = torch.arange(A, device=history.device).repeat(B)
        scene = history.repeat_interleave(A, 0)
        flagged = self.flagged(scene, mask.repeat_interleave(A, 0), agent).view(B, A, 1, 1)
        self.flags = flagged[..., 0, 0].clone()
        own = self.model.predict(history, mask)
        return torch.where(flagged, self.fallback.predict(history, mask).to(own.dtype), own)


if __name__ == "__main__":  # the command line lives beside the study it runs
    from attacks.detection_study import main

    main()
