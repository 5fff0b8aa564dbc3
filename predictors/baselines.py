"""Simple baseline predictors."""

from __future__ import annotations

import torch
from torch import nn

from predictors.base import Predictor, check_layout
from predictors.scene_frame import (
    clean_positions,
    finite_differences,
    from_frame,
    heading_unit,
    latest_index,
    take_frame,
    to_frame,
)


class ConstantVelocity(Predictor):
    """Extrapolates each agent's last observed velocity.

    The velocity is the displacement between the last two observed frames
    divided by ``dt``; an agent seen in only one frame stands still.
    """

    name = "cv"

    def __init__(self, P: int = 6, F: int = 6, dt: float = 0.5) -> None:
        super().__init__()
        self.P, self.F, self.dt = check_layout(P, F, dt)

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` metres, ``(B, A, P)`` bool -> ``(B, A, F, 2)`` metres."""
        last = history[..., -1, :]
        both_seen = (mask[..., -1] & mask[..., -2]).unsqueeze(-1).to(history.dtype)
        step = (history[..., -1, :] - history[..., -2, :]) * both_seen
        k = torch.arange(1, self.F + 1, dtype=history.dtype, device=history.device)
        return last.unsqueeze(-2) + k.view(1, 1, -1, 1) * step.unsqueeze(-2)


class LSTMPredictor(Predictor):
    """Single-agent LSTM encoder-decoder; agents do not see each other.

    Each agent's history is expressed in its own frame: origin at its latest
    observed position, x axis along its heading
    (:func:`predictors.scene_frame.heading_unit`). Per frame the encoder LSTM
    reads the relative position (/ ``position_scale``), the velocity
    (/ ``speed_scale``), the mask and the velocity-valid flag. An LSTM-cell
    decoder then predicts, per future frame, a change of the previous
    velocity (so the untrained model is constant velocity); velocities are
    integrated, rotated back and anchored at the latest observed position.

    Args:
        P: observed frames; F: predicted frames; dt: seconds between frames.
        hidden: LSTM hidden size.
        speed_scale: m/s; position_scale: m (fixed input normalisation).
    """

    name = "lstm"

    def __init__(
        self, P: int = 6, F: int = 6, dt: float = 0.5, hidden: int = 64,
        speed_scale: float = 10.0, position_scale: float = 20.0,
    ) -> None:
        super().__init__()
        self.P, self.F, self.dt = check_layout(P, F, dt)
        self.hidden = int(hidden)
        self.speed_scale, self.position_scale = float(speed_scale), float(position_scale)
        self.encoder = nn.LSTM(6, self.hidden, batch_first=True)
        self.decoder = nn.LSTMCell(2 + self.hidden, self.hidden)
        self.out = nn.Linear(self.hidden, 2)
        nn.init.zeros_(self.out.weight)
        nn.init.zeros_(self.out.bias)

    def config(self) -> dict:
        """JSON-serialisable constructor kwargs: ``LSTMPredictor(**config())`` rebuilds it."""
        return {
            "P": self.P, "F": self.F, "dt": self.dt, "hidden": self.hidden,
            "speed_scale": self.speed_scale, "position_scale": self.position_scale,
        }

    def _agents(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(N, P, 2)`` metres, ``(N, P)`` bool -> ``(N, F, 2)`` metres, agents independent."""
        positions, anchor = clean_positions(history, mask)
        velocity, vel_valid, _, _ = finite_differences(positions, mask, self.dt)
        unit = heading_unit(velocity, vel_valid, positions, mask, self.dt)  # (N, 2)
        frame_unit = unit.unsqueeze(-2)
        rel = to_frame(positions - anchor.unsqueeze(-2), frame_unit) / self.position_scale
        local_v = to_frame(velocity, frame_unit) / self.speed_scale
        dtype = history.dtype
        features = torch.cat(
            (local_v, rel, mask.unsqueeze(-1).to(dtype), vel_valid.unsqueeze(-1).to(dtype)), -1
        )
        _, (h, c) = self.encoder(features)
        context = h[0]
        state = (h[0], c[0])
        previous = take_frame(local_v, latest_index(vel_valid))
        steps = []
        for _ in range(self.F):
            state = self.decoder(torch.cat((previous, context), dim=-1), state)
            previous = previous + self.out(state[0])
            steps.append(previous)
        local_future = torch.stack(steps, dim=1).cumsum(dim=1) * (self.dt * self.speed_scale)
        return anchor.unsqueeze(-2) + from_frame(local_future, frame_unit)

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` metres, ``(B, A, P)`` bool -> ``(B, A, F, 2)`` metres."""
        B, A = mask.shape[:2]
        flat = self._agents(history.reshape(B * A, self.P, 2), mask.reshape(B * A, self.P))
        return flat.reshape(B, A, self.F, 2)

    def predict_agent(
        self, history: torch.Tensor, mask: torch.Tensor, agent: torch.Tensor
    ) -> torch.Tensor:
        """Runs the network on ``agent (B,)`` only -> ``(B, F, 2)`` metres."""
        rows = torch.arange(history.shape[0], device=history.device)
        return self._agents(history[rows, agent], mask[rows, agent])

    def training_loss(
        self, history: torch.Tensor, mask: torch.Tensor, future: torch.Tensor,
        future_mask: torch.Tensor, focal: torch.Tensor, epoch: int,
    ) -> tuple[torch.Tensor, dict[str, float]]:
        """Mean displacement error (metres) over every agent seen in the last two observed
        frames with a full future (all types, not only focal ones).

        Args:
            history ``(B, A, P, 2)`` m, mask ``(B, A, P)`` bool, future ``(B, A, F, 2)`` m,
            future_mask ``(B, A, F)`` bool, focal ``(B, A)`` bool (logged only), epoch unused.

        Returns:
            ``(loss, {"ade": ..., "focal_ade": ..., "agents": ...})``.
        """
        del epoch
        learn = future_mask.all(-1) & mask[..., -1] & mask[..., -2]
        predicted = self._agents(history[learn], mask[learn])
        error = torch.sqrt(((predicted - future[learn]) ** 2).sum(-1) + 1e-6).mean(-1)  # (M,)
        ade = error.mean() if error.numel() else predicted.sum() * 0.0
        focal_error = error.detach()[focal[learn]]
        logs = {
            "ade": float(ade.detach()),
            "focal_ade": float(focal_error.mean()) if focal_error.numel() else float("nan"),
            "agents": float(error.numel()),
        }
        return ade, logs
