"""A GRIP++-style graph predictor (after Li et al., "GRIP++: Enhanced Graph-based
Interaction-aware Trajectory Prediction for Autonomous Driving", 2019/2020).

Pipeline (all inside :meth:`GripPredictor.predict`, differentiable w.r.t. the
input positions):

1. Features per agent and frame: displacement from the previous frame
   (dx, dy, divided by ``dt * speed_scale``), position relative to the
   agent's latest observed position (divided by ``position_scale``), the
   observation mask and the displacement-valid flag, all expressed in the
   agent's own heading frame (heading from its latest velocity, guarded for
   standing agents, :func:`predictors.scene_frame.heading_unit`), so the
   model is invariant to translations of the scene, and to its rotations
   except through agents standing still for their whole history: their frame
   falls back to the world x axis, and through the graph that moves a moving
   neighbour's prediction (by up to 0.56 m per case under a 90 degree rotation
   of the Apolloscape files; the mean ADE moves by 0.005 m). (GRIP++
   itself works in world axes; in our small-data, few-CPU-minutes setting the
   heading frame learns turning far faster.) The decoded displacements are
   rotated back to world axes.
2. Interaction graph at the latest observed frame: agents closer than
   ``radius`` metres are linked with the smooth, compactly supported weight
   ``(1 - d^2/r^2)^2`` (:func:`predictors.scene_frame.neighbour_weights`). It
   is built from the input positions inside the model, so it follows an
   attacker's perturbation *and is differentiable*; beyond ``radius`` the
   weight is exactly 0, so far agents have exactly zero influence.
3. ``graph_layers`` blocks of graph convolution (self term + row-normalised
   neighbour mean, ``sum_j w_ij h_j / (1 + sum_j w_ij)``) followed by a
   temporal convolution (kernel 3) with a residual connection.
4. A seq2seq GRU: an encoder GRU over the P frames, then ``heads`` decoder
   GRUs (run batched) predict F displacements each; their outputs are
   averaged, as GRIP++ averages its decoders. Each step predicts a change of
   the previous displacement (so the untrained model is constant velocity).
5. Anchored at the latest observed position: output = anchor + cumulative
   displacements.

Because a node's output after ``graph_layers`` graph layers depends only on
agents at most that many hops away, and each hop is shorter than ``radius``,
:meth:`GripPredictor.predict_agent` runs the same network on the agents
within ``graph_layers * radius`` of the target only and decodes that one
agent.
"""

from __future__ import annotations

import math

import torch
from torch import nn

from predictors.base import Predictor, check_layout
from predictors.gru import gru_update
from predictors.scene_frame import (
    clean_positions,
    finite_differences,
    from_frame,
    gather_agents,
    heading_unit,
    latest_index,
    nearest_within,
    neighbour_weights,
    take_frame,
    to_frame,
)

_IN_CHANNELS = 6


class _GraphBlock(nn.Module):
    """Graph convolution then temporal convolution, residual: ``(B, A, T, C) -> same``."""

    def __init__(self, channels: int) -> None:
        super().__init__()
        self.self_term = nn.Linear(channels, channels)
        self.neighbour_term = nn.Linear(channels, channels, bias=False)
        self.temporal = nn.Conv1d(channels, channels, kernel_size=3, padding=1)

    def forward(
        self, h: torch.Tensor, adjacency: torch.Tensor, rows: torch.Tensor | None = None
    ) -> torch.Tensor:
        """``h (B, A, T, C)``, ``adjacency (B, A, A)`` row-normalised -> ``(B, A, T, C)``;
        or only the agents ``rows (B, R)`` -> ``(B, R, T, C)`` (the last block needs no more);
        or, with ``adjacency (B, R, A)`` and no ``rows``, only the first R agents."""
        if rows is not None:
            pick = rows.unsqueeze(-1)
            own = gather_agents(h, pick)[:, :, 0]
            adjacency = adjacency.gather(1, pick.expand(*rows.shape, adjacency.shape[-1]))
        else:
            own = h[:, : adjacency.shape[1]]
        C = own.shape[-1]
        mixed = torch.einsum("bij,bjtc->bitc", adjacency, h)
        g = torch.relu(self.self_term(own) + self.neighbour_term(mixed))
        # the kernel-3, zero-padded convolution as one matmul for the three taps, whose
        # outputs are shifted in time and summed (faster than Conv1d for these small tensors)
        taps = nn.functional.linear(g, self.temporal.weight.permute(2, 0, 1).reshape(3 * C, C))
        before, now, after = taps.split(C, dim=-1)  # taps applied to frames t-1, t, t+1
        t = (now + self.temporal.bias + nn.functional.pad(before[..., :-1, :], (0, 0, 1, 0))
             + nn.functional.pad(after[..., 1:, :], (0, 0, 0, 1)))
        return own + torch.relu(t)


class _HeadsGRUCell(nn.Module):
    """``heads`` independent GRU cells evaluated with one batched matmul each.

    Input ``x (heads, N, I)`` is projected by the caller with ``w_input (heads, I, 3H)``
    and ``b_input``, so constant parts of the input are projected only once; state
    ``h (heads, N, H)`` -> new state ``(heads, N, H)``.
    """

    def __init__(self, heads: int, input_size: int, hidden: int) -> None:
        super().__init__()
        bound = 1.0 / math.sqrt(hidden)

        def uniform(*shape: int) -> nn.Parameter:
            return nn.Parameter(torch.empty(*shape).uniform_(-bound, bound))

        self.w_input = uniform(heads, input_size, 3 * hidden)
        self.w_state = uniform(heads, hidden, 3 * hidden)
        self.b_input = uniform(heads, 1, 3 * hidden)
        self.b_state = uniform(heads, 1, 3 * hidden)

    def step(self, gi: torch.Tensor, h: torch.Tensor) -> torch.Tensor:
        """Input gates already projected ``gi (heads, N, 3H)``, state ``h`` -> new state."""
        return gru_update(gi, torch.baddbmm(self.b_state, h, self.w_state), h)


class GripPredictor(Predictor):
    """GRIP++-style graph + seq2seq GRU predictor (see the module docstring).

    Args:
        P: observed frames; F: predicted frames; dt: seconds between frames.
        radius: metres, graph edge cut-off (GRIP++ links agents within ~10 m).
        graph_layers: number of graph+temporal blocks (= hops of influence).
        channels: width of the graph blocks.
        hidden: GRU hidden size.
        heads: decoder GRUs averaged.
        speed_scale: m/s, divides velocities; position_scale: m, divides
            relative positions (fixed input normalisation).
    """

    name = "grip"

    def __init__(
        self,
        P: int,
        F: int,
        dt: float = 0.5,
        radius: float = 10.0,
        graph_layers: int = 2,
        channels: int = 32,
        hidden: int = 64,
        heads: int = 3,
        speed_scale: float = 10.0,
        position_scale: float = 20.0,
    ) -> None:
        super().__init__()
        self.P, self.F, self.dt = check_layout(P, F, dt)
        self.radius, self.graph_layers = float(radius), int(graph_layers)
        self.channels, self.hidden, self.heads = int(channels), int(hidden), int(heads)
        self.speed_scale, self.position_scale = float(speed_scale), float(position_scale)
        self.embed = nn.Linear(_IN_CHANNELS, self.channels)
        self.blocks = nn.ModuleList(_GraphBlock(self.channels) for _ in range(self.graph_layers))
        self.encoder = nn.GRU(self.channels + _IN_CHANNELS, self.hidden, batch_first=True)
        self.init_state = nn.Linear(self.hidden, self.heads * self.hidden)
        self.decoder = _HeadsGRUCell(self.heads, 2 + self.hidden, self.hidden)
        self.out_w = nn.Parameter(torch.zeros(self.heads, self.hidden, 2))
        self.out_b = nn.Parameter(torch.zeros(self.heads, 1, 2))

    def config(self) -> dict:
        """JSON-serialisable constructor kwargs: ``GripPredictor(**config())`` rebuilds it."""
        return {
            "P": self.P, "F": self.F, "dt": self.dt, "radius": self.radius,
            "graph_layers": self.graph_layers, "channels": self.channels,
            "hidden": self.hidden, "heads": self.heads, "speed_scale": self.speed_scale,
            "position_scale": self.position_scale,
        }

    # -- network -------------------------------------------------------------------------------

    def _features(self, history: torch.Tensor, mask: torch.Tensor) -> tuple[torch.Tensor, ...]:
        """``(B, A, P, 2)``, ``(B, A, P)`` -> features ``(B, A, P, 6)`` in each agent's heading
        frame, anchor ``(B, A, 2)`` m, heading unit vector ``(B, A, 2)``, last valid velocity
        ``(B, A, 2)`` m/s in the heading frame, present ``(B, A)`` bool."""
        positions, anchor = clean_positions(history, mask)
        velocity, vel_valid, _, _ = finite_differences(positions, mask, self.dt)
        unit = heading_unit(velocity, vel_valid, positions, mask, self.dt)
        frame_unit = unit.unsqueeze(-2)
        velocity = to_frame(velocity, frame_unit)
        rel = to_frame(positions - anchor.unsqueeze(-2), frame_unit) / self.position_scale
        dtype = history.dtype
        features = torch.cat(
            (velocity / self.speed_scale, rel, mask.unsqueeze(-1).to(dtype),
             vel_valid.unsqueeze(-1).to(dtype)), dim=-1,
        )
        last_velocity = take_frame(velocity, latest_index(vel_valid))
        return features, anchor, unit, last_velocity, mask.any(-1)

    def _scene(
        self, history: torch.Tensor, mask: torch.Tensor, rows: torch.Tensor,
        prefix: list[int] | None = None,
    ) -> torch.Tensor:
        """Graph over the whole (sub-)scene; decode agents ``rows (B, R)`` -> ``(B, R, F, 2)`` m.

        ``prefix``: one count per graph block, each block computed for the first
        that many agents only (the last count must be 1 and ``rows`` the first
        agent); exact when the agents are sorted by distance from the first and
        every agent block l needs lies within the previous block's prefix.
        """
        features, anchor, unit, last_velocity, present = self._features(history, mask)
        weights = neighbour_weights(anchor, present, self.radius)
        adjacency = weights / (1.0 + weights.sum(-1, keepdim=True))
        h = self.embed(features)
        B, R = rows.shape
        if prefix is None:
            for block in self.blocks[:-1]:
                h = block(h, adjacency)
            h = self.blocks[-1](h, adjacency, rows)
        else:
            if prefix[-1] != 1 or R != 1 or bool(rows.any()):
                raise ValueError(f"prefix {prefix} needs one row, the first agent, last count 1")
            for block, count in zip(self.blocks, prefix, strict=True):
                h = block(h, adjacency[:, :count, : h.shape[1]])
        h_rows = h.reshape(B * R, self.P, self.channels)
        pick = rows.reshape(B, R, 1)
        f_rows = gather_agents(features, pick).reshape(B * R, self.P, _IN_CHANNELS)
        _, state = self.encoder(torch.cat((h_rows, f_rows), dim=-1))
        start = gather_agents(last_velocity, pick).reshape(B * R, 2) / self.speed_scale
        steps = self._decode(state[0], start) * (self.dt * self.speed_scale)  # (N, F, 2) m
        unit_rows = gather_agents(unit, pick).reshape(B * R, 1, 2)
        future = from_frame(steps, unit_rows).cumsum(dim=1)
        anchor_rows = gather_agents(anchor, pick).reshape(B * R, 1, 2)
        return (anchor_rows + future).reshape(B, R, self.F, 2)

    def _decode(self, state: torch.Tensor, start: torch.Tensor) -> torch.Tensor:
        """Encoder state ``(N, hidden)`` and last velocity ``(N, 2)`` / speed_scale ->
        ``(N, F, 2)`` per-step velocities / speed_scale, averaged over the heads."""
        N = state.shape[0]
        h = torch.tanh(self.init_state(state)).reshape(N, self.heads, self.hidden).transpose(0, 1)
        context = state.unsqueeze(0).expand(self.heads, N, self.hidden)
        cell = self.decoder
        constant = torch.baddbmm(cell.b_input, context, cell.w_input[:, 2:])  # projected once
        w_previous = cell.w_input[:, :2]
        previous = start.unsqueeze(0).expand(self.heads, N, 2)
        outputs = []
        for _ in range(self.F):
            h = cell.step(constant + torch.bmm(previous, w_previous), h)
            previous = previous + torch.baddbmm(self.out_b, h, self.out_w)
            outputs.append(previous)
        return torch.stack(outputs, dim=2).mean(0)

    # -- Predictor interface -------------------------------------------------------------------

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` metres, ``(B, A, P)`` bool -> ``(B, A, F, 2)`` metres."""
        B, A = mask.shape[:2]
        rows = torch.arange(A, device=mask.device).expand(B, A)
        return self._scene(history, mask, rows)

    def predict_agent(
        self, history: torch.Tensor, mask: torch.Tensor, agent: torch.Tensor
    ) -> torch.Tensor:
        """Only the agents within ``graph_layers * radius`` of ``agent (B,)`` -> ``(B, F, 2)`` m.

        Equal to ``predict(history, mask)[range(B), agent]`` (up to float rounding):
        every agent that can influence the target through ``graph_layers`` hops
        is within that distance. The sub-scene is sorted by distance from the
        target, and graph block l (of L) is computed only for the agents within
        ``(L - 1 - l) * radius`` of it: the others cannot reach the target in the
        remaining hops.
        """
        _, anchor = clean_positions(history, mask)
        index, valid = nearest_within(
            anchor, mask.any(-1), agent.reshape(-1, 1), self.graph_layers * self.radius,
            include_centre=True,
        )
        index, valid = index[:, 0], valid[:, 0]  # (B, K), target first
        sub_history = gather_agents(history, index.unsqueeze(1))[:, 0]
        sub_mask = gather_agents(mask, index.unsqueeze(1))[:, 0] & valid.unsqueeze(-1)
        sub_anchor = anchor.detach().gather(1, index.unsqueeze(-1).expand(-1, -1, 2))
        d2 = ((sub_anchor - sub_anchor[:, :1]) ** 2).sum(-1)  # (B, K), ascending
        prefix = [
            max(int(((d2 < ((self.graph_layers - 1 - layer) * self.radius) ** 2) & valid)
                    .sum(-1).max()), 1)
            for layer in range(self.graph_layers)
        ]
        rows = torch.zeros_like(agent).reshape(-1, 1)
        return self._scene(sub_history, sub_mask, rows, prefix)[:, 0]

    def training_loss(
        self, history: torch.Tensor, mask: torch.Tensor, future: torch.Tensor,
        future_mask: torch.Tensor, focal: torch.Tensor, epoch: int,
    ) -> tuple[torch.Tensor, dict[str, float]]:
        """Mean displacement error (metres) over agents observed at the last frame with a
        full future (every such agent, not only focal ones).

        Args:
            history ``(B, A, P, 2)`` m, mask ``(B, A, P)`` bool, future ``(B, A, F, 2)`` m,
            future_mask ``(B, A, F)`` bool, focal ``(B, A)`` bool (logged only), epoch unused.

        Returns:
            ``(loss, {"ade": ..., "fde": ..., "agents": ...})``.
        """
        del epoch
        learn = future_mask.all(-1) & mask[..., -1]
        # decode only the learned agents: their indices first in each scene, padded
        R = max(int(learn.sum(1).max()), 1) if learn.numel() else 1
        rows = torch.argsort((~learn).to(torch.int8), dim=1, stable=True)[:, :R]  # (B, R)
        row_learn = learn.gather(1, rows)
        predicted = self._scene(history, mask, rows)  # (B, R, F, 2)
        pick = rows.unsqueeze(-1)
        target = torch.where(row_learn[..., None, None], gather_agents(future, pick)[:, :, 0],
                             predicted.detach())  # no arithmetic on unobserved futures
        error = torch.sqrt(((predicted - target) ** 2).sum(-1) + 1e-6)  # (B, R, F)
        weight = row_learn.to(error.dtype)
        count = weight.sum().clamp(min=1.0)
        ade = (error.mean(-1) * weight).sum() / count
        fde = (error[..., -1] * weight).sum() / count
        focal_w = (focal.gather(1, rows) & row_learn).to(error.dtype)
        focal_ade = (error.mean(-1) * focal_w).sum() / focal_w.sum().clamp(min=1.0)
        logs = {"ade": ade.item(), "fde": fde.item(), "focal_ade": focal_ade.item(),
                "agents": weight.sum().item()}
        return ade, logs
