"""The Predictor interface every trajectory model implements.

A predictor maps the observed absolute positions of every agent in a scene to
their future positions. Velocities, headings and normalisation are derived
inside the model from positions, so an attack only ever perturbs positions.
"""

from __future__ import annotations

import math
import numbers

import torch
from torch import nn


class Predictor(nn.Module):
    """Base class of all trajectory predictors.

    Subclasses set the class or instance attributes ``P`` (observed frames),
    ``F`` (predicted frames) and ``dt`` (seconds between frames) and implement
    :meth:`predict`. Everything must be differentiable with respect to
    ``history``.
    """

    P: int
    F: int
    dt: float
    name: str = "predictor"

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """Predict every agent's future.

        Args:
            history: ``(B, A, P, 2)`` absolute positions in metres, in one frame shared
                by the scene's agents (the evaluation passes each window in its local
                frame: the world frame shifted by a whole-metre origin, so a model must
                not depend on where the origin is). Entries where ``mask`` is False are
                ignored (any finite value).
            mask: ``(B, A, P)`` bool, True where the agent was observed.

        Returns:
            ``(B, A, F, 2)`` predicted absolute positions in metres.
        """
        raise NotImplementedError

    def predict_agent(
        self, history: torch.Tensor, mask: torch.Tensor, agent: torch.Tensor
    ) -> torch.Tensor:
        """Predict the future of one agent per scene.

        Models override this to compute only what the chosen agent's output
        depends on (the attack's hot path); the default predicts everyone.

        Args:
            history: ``(B, A, P, 2)`` metres.
            mask: ``(B, A, P)`` bool.
            agent: ``(B,)`` long, index of the agent in each scene.

        Returns:
            ``(B, F, 2)`` predicted absolute positions in metres.
        """
        future = self.predict(history, mask)
        return future[torch.arange(future.shape[0], device=future.device), agent]

    def forward(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        return self.predict(history, mask)


def check_layout(P: int, F: int, dt: float) -> tuple[int, int, float]:
    """``(P, F, dt)`` of a model, checked: P >= 2 observed frames (a velocity needs two),
    F >= 1 predicted frames, dt > 0 finite seconds (numpy numbers are fine, bools are not).

    Raises:
        ValueError: naming the bad value.
    """
    for name, value, low, what in (("P", P, 2, "observed frames"),
                                   ("F", F, 1, "predicted frames")):
        if isinstance(value, bool) or not isinstance(value, numbers.Real) \
                or not math.isfinite(value) or int(value) != value or value < low:
            raise ValueError(f"{name} must be an integer >= {low} ({what}), got {value!r}")
    if isinstance(dt, bool) or not isinstance(dt, numbers.Real) or not math.isfinite(dt) \
            or dt <= 0:
        raise ValueError(f"dt must be a finite number of seconds > 0, got {dt!r}")
    return int(P), int(F), float(dt)


def check_horizon(model: Predictor, P: int, F: int, what: str = "the data",
                  dt: float | None = None) -> None:
    """Refuse a model whose observed/predicted frame counts differ from the data's.

    Args:
        model: the predictor (its ``P`` and ``F``, frames at ``dt`` s).
        P: observed frames of the data.
        F: future frames of the data.
        what: how the message names the data (e.g. ``"--data sumo-4-12"``).

        dt: seconds between the data's frames; None: not checked.

    Raises:
        ValueError: ``model has P=.., F=.. but <what> has P=.., F=..`` (or the same of dt).
    """
    if (model.P, model.F) != (P, F):
        raise ValueError(f"model has P={model.P}, F={model.F} but {what} has P={P}, F={F}")
    if dt is not None and abs(model.dt - dt) > 1e-9:
        raise ValueError(f"model has frames dt={model.dt:g} s apart but {what} has "
                         f"dt={dt:g} s")
