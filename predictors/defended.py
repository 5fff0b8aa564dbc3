"""Defended predictors: a model behind the same :class:`~predictors.base.Predictor` interface,
with its input or its output hardened against perturbed histories (``docs/defenses.md``).

- :class:`SmoothedInput`: test-time smoothing of every agent's observed history (the idea of
  Zhang et al. 2022, "On adversarial robustness of trajectory prediction for autonomous
  vehicles"): each agent's observed positions are replaced by their least-squares polynomial
  in time, which removes the zig-zag a small perturbation needs.
- :class:`RandomizedSmoothing`: the median (or mean) prediction over noisy copies of the
  input, the noise of the paper's Table 3 protocol (each observed position uniform in a disk
  of ``radius`` x the agent's mean step length). The noise is drawn from a fixed seed at
  every call, so a prediction is a deterministic function of its input batch (the draw fills
  the batch's shape in order: the same scene in a batch of another size gets other noise).

Both are differentiable in the history (the median through the selected copy), so a
white-box attacker can attack the defended model itself.
"""

from __future__ import annotations

import math

import torch

from predictors.base import Predictor

REDUCERS = ("median", "mean")


class SmoothedInput(Predictor):
    """``model`` fed with each agent's history fitted by a polynomial of ``degree`` in time.

    Agents observed in fewer than ``degree + 1`` frames keep their history.
    """

    def __init__(self, model: Predictor, degree: int = 2) -> None:
        super().__init__()
        if degree < 1:
            raise ValueError(f"degree must be >= 1, got {degree}")
        self.model, self.degree = model, degree
        self.P, self.F, self.dt = model.P, model.F, model.dt
        self.name = f"smoothed-{model.name}"

    def smooth(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` m, ``(B, A, P)`` bool -> ``(B, A, P, 2)`` m: the least-squares fit
        over the observed frames, evaluated at every frame."""
        t = torch.linspace(-1.0, 0.0, self.P, dtype=history.dtype, device=history.device)
        basis = torch.stack([t**k for k in range(self.degree + 1)], -1)  # (P, D)
        weight = mask.to(history.dtype).unsqueeze(-1)  # (B, A, P, 1)
        gram = basis.T @ (weight * basis)  # (B, A, D, D)
        enough = mask.sum(-1) > self.degree  # (B, A)
        eye = torch.eye(self.degree + 1, dtype=history.dtype, device=history.device)
        gram = torch.where(enough[..., None, None], gram, eye)
        coefficients = torch.linalg.solve(gram, basis.T @ (weight * history))  # (B, A, D, 2)
        fitted = basis @ coefficients
        return torch.where(enough[..., None, None], fitted, history)

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` m, ``(B, A, P)`` bool -> ``(B, A, F, 2)`` m."""
        return self.model.predict(self.smooth(history, mask), mask)

    def predict_agent(self, history: torch.Tensor, mask: torch.Tensor,
                      agent: torch.Tensor) -> torch.Tensor:
        """``(B, F, 2)`` m of ``agent (B,)`` in each scene."""
        return self.model.predict_agent(self.smooth(history, mask), mask, agent)


class RandomizedSmoothing(Predictor):
    """The ``reducer`` of ``model``'s predictions over ``copies`` noisy copies of the input.

    Args:
        model: the predictor defended.
        copies: noisy copies per prediction.
        radius: the noise's disk radius, a fraction of each agent's mean step length.
        reducer: ``median`` (per coordinate over the copies) or ``mean``.
        seed: the noise's seed (the same every call).
    """

    def __init__(self, model: Predictor, copies: int = 16, radius: float = 0.1,
                 reducer: str = "median", seed: int = 0) -> None:
        super().__init__()
        if copies < 1 or not math.isfinite(radius) or radius <= 0:
            raise ValueError(f"copies must be >= 1 and radius > 0, got {copies}, {radius}")
        if reducer not in REDUCERS:
            raise ValueError(f"reducer must be one of {REDUCERS}, got {reducer!r}")
        self.model, self.copies, self.radius = model, copies, radius
        self.reducer, self.seed = reducer, seed
        self.P, self.F, self.dt = model.P, model.F, model.dt
        self.name = f"smoothing-{model.name}"

    def noisy_copies(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` m -> ``(copies, B, A, P, 2)`` m: each observed position uniform in
        a disk of ``radius`` x the agent's mean observed step length."""
        pair = (mask[..., 1:] & mask[..., :-1]).to(history.dtype)
        steps = torch.linalg.vector_norm(history[..., 1:, :] - history[..., :-1, :], dim=-1)
        mean_step = (steps * pair).sum(-1) / pair.sum(-1).clamp(min=1.0)  # (B, A)
        generator = torch.Generator().manual_seed(self.seed)
        shape = (self.copies, *history.shape[:-1])
        r = torch.sqrt(torch.rand(shape, generator=generator, dtype=history.dtype))
        phi = 2 * math.pi * torch.rand(shape, generator=generator, dtype=history.dtype)
        disk = torch.stack([r * torch.cos(phi), r * torch.sin(phi)], -1).to(history.device)
        scale = (self.radius * mean_step.detach())[..., None, None]  # the budget is not a path
        return history.unsqueeze(0) + scale * disk

    def _reduce(self, predictions: torch.Tensor) -> torch.Tensor:
        if self.reducer == "mean":
            return predictions.mean(0)
        return predictions.median(0).values

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` m, ``(B, A, P)`` bool -> ``(B, A, F, 2)`` m."""
        copies = self.noisy_copies(history, mask)
        B = history.shape[0]
        flat = copies.reshape(self.copies * B, *history.shape[1:])
        out = self.model.predict(flat, mask.repeat(self.copies, 1, 1))
        return self._reduce(out.reshape(self.copies, B, *out.shape[1:]))

    def predict_agent(self, history: torch.Tensor, mask: torch.Tensor,
                      agent: torch.Tensor) -> torch.Tensor:
        """``(B, F, 2)`` m of ``agent (B,)`` in each scene."""
        copies = self.noisy_copies(history, mask)
        B = history.shape[0]
        flat = copies.reshape(self.copies * B, *history.shape[1:])
        out = self.model.predict_agent(flat, mask.repeat(self.copies, 1, 1),
                                       agent.repeat(self.copies))
        return self._reduce(out.reshape(self.copies, B, *out.shape[1:]))
