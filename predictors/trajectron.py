"""A Trajectron++-style CVAE predictor (after Salzmann et al., "Trajectron++:
Dynamically-Feasible Trajectory Forecasting With Heterogeneous Data", ECCV 2020).

Every agent is encoded in its own frame: origin at its latest observed
position, x axis along its heading (latest velocity, guarded for standing
agents, :func:`predictors.scene_frame.heading_unit`). Inputs are positions
only; velocities and accelerations are finite differences inside the model.

- **History encoder**: an LSTM over the agent's state per frame (relative
  position / ``position_scale``, velocity / ``speed_scale``, acceleration /
  ``acc_scale``, and the three validity flags).
- **Edge encoders**: for each neighbour within ``radius`` metres (at the
  latest observed frame), one LSTM (run batched over every pair) over the
  neighbour's state in the agent's frame concatenated with the agent's own.
  Edges are weighted with the smooth compactly supported
  ``(1 - d^2/r^2)^2`` (:func:`predictors.scene_frame.neighbour_weights`), so
  the weights follow an attacker's perturbation differentiably and a
  neighbour beyond ``radius`` has exactly zero influence. The edge
  encodings are aggregated by a weighted sum (Trajectron++'s aggregation)
  and by an additive-gated dot-product attention with the history encoding
  as the query (a "no neighbour" slot keeps it defined for lonely agents).
- **Discrete latent** z with ``latent`` (25) values: ``p(z|x)`` from the
  encoding x; ``q(z|x,y)`` adds a bidirectional LSTM over the ground-truth
  future (training only).
- **Decoder**: a GRU producing, per step, a bivariate Gaussian (means,
  standard deviations, correlation) over the controls of a unicycle, heading
  rate ω (rad/s) and longitudinal acceleration a (m/s²), as Trajectron++
  uses for vehicles. Dynamics (Euler, in the agent frame, heading 0 and the
  agent's speed at the start): ``phi_{k} = phi_{k-1} + ω dt``,
  ``s_{k} = s_{k-1} + a dt``, ``p_k = p_{k-1} + s_k (cos phi_k, sin phi_k) dt``.
  The control covariance is propagated to positions by linearising these
  dynamics (as Trajectron++ integrates its Gaussian mixture), plus an
  isotropic tracking noise, giving a Gaussian over every future position.
- **Training** (:meth:`TrajectronPredictor.training_loss`): the negative
  ELBO ``-sum_z q(z|x,y) log p(y|x,z) + beta KL(q || p)``, with the
  expectation taken exactly over the 25 latent values (no sampling) and the
  KL weight annealed with a sigmoid of the epoch,
  ``beta = 1 / (1 + exp(-(epoch - kl_center) / kl_width))``. The
  information-bottleneck term of Trajectron++ is not used.
- **predict()** is the most-likely mode: ``argmax p(z|x)``, then the Gaussian
  means (no sampling) integrated through the dynamics — deterministic and
  differentiable w.r.t. the input positions after the argmax.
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

_STATE = 9  # relative position, velocity, acceleration (2 each) + 3 validity flags
_FUTURE_STATE = 5  # relative position, velocity (2 each) + validity flag


def _matmul2(a: torch.Tensor, b: torch.Tensor) -> torch.Tensor:
    """Product of batches of 2x2 matrices ``(..., 2, 2)`` by elementwise arithmetic
    (much faster than a batched matmul of millions of tiny matrices)."""
    a00, a01, a10, a11 = a[..., 0, 0], a[..., 0, 1], a[..., 1, 0], a[..., 1, 1]
    b00, b01, b10, b11 = b[..., 0, 0], b[..., 0, 1], b[..., 1, 0], b[..., 1, 1]
    return torch.stack((torch.stack((a00 * b00 + a01 * b10, a00 * b01 + a01 * b11), -1),
                        torch.stack((a10 * b00 + a11 * b10, a10 * b01 + a11 * b11), -1)), -2)


class _LatentProjection(nn.Module):
    """Affine map of ``[x, onehot(z)]`` stored as ``w_x (x_dim, H)``, ``w_z (latent, H)``, ``b``."""

    def __init__(self, x_dim: int, latent: int, size: int) -> None:
        super().__init__()
        bound = 1.0 / math.sqrt(x_dim + latent)
        self.w_x = nn.Parameter(torch.empty(x_dim, size).uniform_(-bound, bound))
        self.w_z = nn.Parameter(torch.empty(latent, size).uniform_(-bound, bound))
        self.b = nn.Parameter(torch.empty(size).uniform_(-bound, bound))


class _FactorisedGRUCell(nn.Module):
    """GRU cell whose input ``[x, onehot(z), previous (2)]`` is projected in parts.

    ``forward(input_gates (..., 3H), h (..., H)) -> (..., H)`` where the caller has
    already summed the input projections (``w_x``, ``w_z``, ``w_previous``, ``b_input``).
    """

    def __init__(self, x_dim: int, latent: int, hidden: int) -> None:
        super().__init__()
        bound = 1.0 / math.sqrt(hidden)

        def uniform(*shape: int) -> nn.Parameter:
            return nn.Parameter(torch.empty(*shape).uniform_(-bound, bound))

        self.w_x, self.w_z = uniform(x_dim, 3 * hidden), uniform(latent, 3 * hidden)
        self.w_previous, self.b_input = uniform(2, 3 * hidden), uniform(3 * hidden)
        self.w_state, self.b_state = uniform(hidden, 3 * hidden), uniform(3 * hidden)

    def forward(self, input_gates: torch.Tensor, h: torch.Tensor) -> torch.Tensor:
        return gru_update(input_gates, h @ self.w_state + self.b_state, h)


class TrajectronPredictor(Predictor):
    """Trajectron++-style CVAE with unicycle dynamics (see the module docstring).

    Args:
        P: observed frames; F: predicted frames; dt: seconds between frames.
        radius: metres, neighbours (edges) cut-off.
        hidden: LSTM size of the history, edge and future encoders.
        decoder_hidden: GRU size of the decoder.
        latent: number of values of the discrete latent.
        position_scale (m), speed_scale (m/s), acc_scale (m/s²): fixed input
            normalisation.
        omega_scale (rad/s), control_acc_scale (m/s²): scale of the controls.
        kl_center, kl_width: epochs, the sigmoid KL-annealing schedule.
        max_speed: m/s; agents with a faster step anywhere in their observed history or
            future are not learned from (tracking outliers: the Apolloscape tracks have
            speeds above 100 m/s, which would dominate a Gaussian likelihood).
        position_noise: m, standard deviation of an isotropic tracking noise added to
            every predicted position covariance: a unicycle cannot move sideways, so
            without it the lateral jitter of slow, noisily tracked agents dominates
            the likelihood; it also weights the horizon's steps more evenly. Measured
            on Apolloscape (5 epochs, seed 0): validation ADE 2.85 m with 0.5 m,
            2.54 m with 2.0 m.
    """

    name = "trajectron"

    def __init__(
        self,
        P: int,
        F: int,
        dt: float = 0.5,
        radius: float = 20.0,
        hidden: int = 32,
        decoder_hidden: int = 32,
        latent: int = 25,
        position_scale: float = 20.0,
        speed_scale: float = 10.0,
        acc_scale: float = 5.0,
        omega_scale: float = 0.5,
        control_acc_scale: float = 3.0,
        kl_center: float = 3.0,
        kl_width: float = 1.0,
        max_speed: float = 40.0,
        position_noise: float = 2.0,
    ) -> None:
        super().__init__()
        self.P, self.F, self.dt = check_layout(P, F, dt)
        self.radius, self.hidden = float(radius), int(hidden)
        self.decoder_hidden, self.latent = int(decoder_hidden), int(latent)
        self.position_scale, self.speed_scale = float(position_scale), float(speed_scale)
        self.acc_scale, self.omega_scale = float(acc_scale), float(omega_scale)
        self.control_acc_scale = float(control_acc_scale)
        self.kl_center, self.kl_width = float(kl_center), float(kl_width)
        self.max_speed, self.position_noise = float(max_speed), float(position_noise)
        H = self.hidden
        self.history_encoder = nn.LSTM(_STATE, H, batch_first=True)
        self.edge_encoder = nn.LSTM(2 * _STATE, H, batch_first=True)
        self.query = nn.Linear(H, H, bias=False)
        self.key = nn.Linear(H, H, bias=False)
        self.value = nn.Linear(H, H)
        x_dim = 3 * H
        self.prior = nn.Sequential(nn.Linear(x_dim, H), nn.ReLU(), nn.Linear(H, self.latent))
        self.future_encoder = nn.LSTM(_FUTURE_STATE, H, batch_first=True, bidirectional=True)
        self.posterior = nn.Sequential(
            nn.Linear(x_dim + 2 * H, H), nn.ReLU(), nn.Linear(H, self.latent)
        )
        self.decoder_init = _LatentProjection(x_dim, self.latent, self.decoder_hidden)
        self.decoder = _FactorisedGRUCell(x_dim, self.latent, self.decoder_hidden)
        self.control = nn.Linear(self.decoder_hidden, 5)
        with torch.no_grad():  # start near constant velocity with moderate spread
            self.control.weight.mul_(0.1)
            self.control.bias.zero_()

    def config(self) -> dict:
        """JSON-serialisable constructor kwargs: ``TrajectronPredictor(**config())`` rebuilds it."""
        return {
            "P": self.P, "F": self.F, "dt": self.dt, "radius": self.radius,
            "hidden": self.hidden, "decoder_hidden": self.decoder_hidden,
            "latent": self.latent, "position_scale": self.position_scale,
            "speed_scale": self.speed_scale, "acc_scale": self.acc_scale,
            "omega_scale": self.omega_scale, "control_acc_scale": self.control_acc_scale,
            "kl_center": self.kl_center, "kl_width": self.kl_width, "max_speed": self.max_speed,
            "position_noise": self.position_noise,
        }

    # -- encoders ------------------------------------------------------------------------------

    def _states(
        self, positions: torch.Tensor, mask: torch.Tensor, velocity: torch.Tensor,
        vel_valid: torch.Tensor, acceleration: torch.Tensor, acc_valid: torch.Tensor,
        origin: torch.Tensor, unit: torch.Tensor,
    ) -> torch.Tensor:
        """States ``(..., P, 2)`` (and flags ``(..., P)``) in the frame of ``origin`` /
        ``unit`` ``(..., 2)`` -> ``(..., P, 9)`` normalised features."""
        frame = unit.unsqueeze(-2)
        dtype = positions.dtype
        return torch.cat(
            (
                to_frame(positions - origin.unsqueeze(-2), frame) / self.position_scale,
                to_frame(velocity, frame) / self.speed_scale,
                to_frame(acceleration, frame) / self.acc_scale,
                mask.unsqueeze(-1).to(dtype),
                vel_valid.unsqueeze(-1).to(dtype),
                acc_valid.unsqueeze(-1).to(dtype),
            ),
            dim=-1,
        )

    def _encode(
        self, history: torch.Tensor, mask: torch.Tensor, rows: torch.Tensor
    ) -> dict[str, torch.Tensor]:
        """Encode the agents ``rows (B, R)`` of the scenes.

        Args:
            history: ``(B, A, P, 2)`` m; mask ``(B, A, P)`` bool.

        Returns:
            ``x (B, R, 3*hidden)`` encodings, ``anchor (B, R, 2)`` m, ``unit (B, R, 2)``
            heading, ``speed (B, R)`` m/s along the heading.
        """
        positions, anchor = clean_positions(history, mask)
        velocity, vel_valid, acceleration, acc_valid = finite_differences(positions, mask, self.dt)
        unit = heading_unit(velocity, vel_valid, positions, mask, self.dt)
        present = mask.any(-1)
        B, R = rows.shape
        P = self.P

        me = rows.unsqueeze(-1)  # (B, R, 1)
        my = [gather_agents(v, me)[:, :, 0] for v in
              (positions, mask, velocity, vel_valid, acceleration, acc_valid, anchor, unit)]
        own = self._states(*my[:6], my[6], my[7])  # (B, R, P, 9)
        _, (h_own, _) = self.history_encoder(own.reshape(B * R, P, _STATE))
        h_own = h_own[0].reshape(B, R, self.hidden)

        index, valid = nearest_within(anchor, present, rows, self.radius, include_centre=False)
        K = index.shape[-1]
        nb = [gather_agents(v, index) for v in (positions, mask, velocity, vel_valid,
                                                acceleration, acc_valid)]
        origin = my[6].unsqueeze(2).expand(B, R, K, 2)
        frame = my[7].unsqueeze(2).expand(B, R, K, 2)
        theirs = self._states(*nb, origin, frame)  # (B, R, K, P, 9)
        pair = torch.cat((theirs, own.unsqueeze(2).expand(B, R, K, P, _STATE)), dim=-1)
        _, (h_edge, _) = self.edge_encoder(pair.reshape(B * R * K, P, 2 * _STATE))
        h_edge = h_edge[0].reshape(B, R, K, self.hidden)

        all_weights = neighbour_weights(anchor, present, self.radius)  # (B, A, A)
        row_weights = all_weights.gather(1, me.expand(B, R, all_weights.shape[-1]))
        w = row_weights.gather(2, index) * valid.to(history.dtype)  # (B, R, K)
        summed = (w.unsqueeze(-1) * h_edge).sum(2)
        score = (self.query(h_own).unsqueeze(2) * self.key(h_edge)).sum(-1)
        score = (score / math.sqrt(self.hidden)).clamp(-10.0, 10.0)
        gate = w * torch.exp(score)
        alpha = gate / (1.0 + gate.sum(-1, keepdim=True))
        attended = (alpha.unsqueeze(-1) * self.value(h_edge)).sum(2)

        last_velocity = take_frame(my[2], latest_index(my[3]))  # (B, R, 2) world
        speed = to_frame(last_velocity, my[7])[..., 0]
        x = torch.cat((h_own, summed, attended), dim=-1)
        return {"x": x, "anchor": my[6], "unit": my[7], "speed": speed}

    def _encode_future(
        self, future: torch.Tensor, future_mask: torch.Tensor, anchor: torch.Tensor,
        unit: torch.Tensor,
    ) -> torch.Tensor:
        """``(N, F, 2)`` m, ``(N, F)`` bool, anchor/unit ``(N, 2)`` -> ``(N, 2*hidden)``."""
        fm = future_mask.unsqueeze(-1)
        cleaned = torch.where(fm, future, anchor.unsqueeze(-2))
        previous = torch.cat((anchor.unsqueeze(-2), cleaned[:, :-1]), dim=1)
        frame = unit.unsqueeze(-2)
        features = torch.cat(
            (to_frame(cleaned - anchor.unsqueeze(-2), frame) / self.position_scale,
             to_frame(cleaned - previous, frame) / (self.dt * self.speed_scale),
             fm.to(future.dtype)), dim=-1,
        )
        _, (h, _) = self.future_encoder(features)
        return torch.cat((h[0], h[1]), dim=-1)

    # -- decoder and dynamics ------------------------------------------------------------------

    def _decode(self, x: torch.Tensor, z: torch.Tensor) -> torch.Tensor:
        """GRU decoder, run for several latent values per agent at once.

        The input of every step is ``[x, onehot(z), previous raw control means]``;
        its constant part (x and z) is projected once, the z part being a row
        of the input matrix (what a one-hot times a matrix is).

        Args:
            x: ``(N, x_dim)`` encodings; z: ``(N, Z)`` long latent values per agent.

        Returns:
            ``(N, Z, F, 5)`` raw control outputs.
        """
        cell = self.decoder
        x_gates = x @ cell.w_x + cell.b_input
        constant = x_gates.unsqueeze(1) + cell.w_z[z]  # (N, Z, 3H)
        h = torch.tanh((x @ self.decoder_init.w_x + self.decoder_init.b).unsqueeze(1)
                       + self.decoder_init.w_z[z])
        previous = x.new_zeros(*z.shape, 2)
        outputs = []
        for _ in range(self.F):
            h = cell(constant + previous @ cell.w_previous, h)
            out = self.control(h)
            previous = out[..., :2]
            outputs.append(out)
        return torch.stack(outputs, dim=2)

    def _integrate(
        self, controls: torch.Tensor, speed: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """Unicycle means in the agent frame.

        Args:
            controls: ``(..., F, 2)`` heading rate (rad/s) and acceleration (m/s²).
            speed: ``(...,)`` m/s at the last observed frame.

        Returns:
            ``(positions (..., F, 2) m, speeds (..., F) m/s, headings (..., F) rad)``.
        """
        heading = torch.cumsum(controls[..., 0] * self.dt, dim=-1)
        speeds = speed.unsqueeze(-1) + torch.cumsum(controls[..., 1] * self.dt, dim=-1)
        step = speeds.unsqueeze(-1) * torch.stack((torch.cos(heading), torch.sin(heading)), -1)
        return torch.cumsum(step * self.dt, dim=-2), speeds, heading

    def _controls(self, raw: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """Raw ``(..., F, 5)`` -> control means ``(..., F, 2)``, covariances ``(..., F, 2, 2)``."""
        scale = raw.new_tensor([self.omega_scale, self.control_acc_scale])
        mean = raw[..., :2] * scale
        sigma = torch.exp(raw[..., 2:4].clamp(-5.0, 3.0)) * scale
        rho = 0.95 * torch.tanh(raw[..., 4])
        off = rho * sigma[..., 0] * sigma[..., 1]
        cov = torch.stack((torch.stack((sigma[..., 0] ** 2, off), -1),
                           torch.stack((off, sigma[..., 1] ** 2), -1)), -2)
        return mean, cov

    def _position_covariance(
        self, speeds: torch.Tensor, heading: torch.Tensor, control_cov: torch.Tensor
    ) -> torch.Tensor:
        """Linearised propagation of independent per-step control covariances.

        ``dp_T/du_j = sum_{k=j+1..T} dt^2 [s_k (-sin phi_k, cos phi_k), (cos phi_k, sin phi_k)]``
        for the controls ``u_j = (ω_j, a_j)``, j < T.

        Args:
            speeds, heading: ``(..., F)``; control_cov: ``(..., F, 2, 2)``.

        Returns:
            ``(..., F, 2, 2)`` m², position covariance at each future step, plus the
            tracking noise ``position_noise**2`` on the diagonal.
        """
        c, s = torch.cos(heading), torch.sin(heading)
        d_omega = torch.stack((-speeds * s, speeds * c), -1)  # (..., F, 2)
        d_acc = torch.stack((c, s), -1)
        M = torch.stack((d_omega, d_acc), -1) * self.dt**2  # (..., F, 2 rows, 2 cols)
        C = torch.cat((torch.zeros_like(M[..., :1, :, :]), torch.cumsum(M, dim=-3)), dim=-3)
        # sum_{j<T} (C_T - C_j) S_j (C_T - C_j)^T expanded into prefix sums over j (O(F)):
        # C_T A_T C_T^T - C_T B_T - B_T^T C_T^T + D_T, A = sum S_j, B = sum S_j C_j^T,
        # D = sum C_j S_j C_j^T
        C_T, C_j = C[..., 1:, :, :], C[..., :-1, :, :]
        S_Cj = _matmul2(control_cov, C_j.transpose(-1, -2))
        A = torch.cumsum(control_cov, dim=-3)
        B = torch.cumsum(S_Cj, dim=-3)
        D = torch.cumsum(_matmul2(C_j, S_Cj), dim=-3)
        C_T_B = _matmul2(C_T, B)
        cov = _matmul2(_matmul2(C_T, A), C_T.transpose(-1, -2))
        cov = cov - C_T_B - C_T_B.transpose(-1, -2) + D
        noise = self.position_noise**2 * torch.eye(2, dtype=M.dtype, device=M.device)
        return cov + noise

    # -- Predictor interface -------------------------------------------------------------------

    def _most_likely(self, history: torch.Tensor, mask: torch.Tensor, rows: torch.Tensor
                     ) -> torch.Tensor:
        """Most-likely futures of the agents ``rows (B, R)`` -> ``(B, R, F, 2)`` metres."""
        enc = self._encode(history, mask, rows)
        B, R = rows.shape
        x = enc["x"].reshape(B * R, -1)
        z = self.prior(x).argmax(-1, keepdim=True)  # (B*R, 1)
        mean, _ = self._controls(self._decode(x, z)[:, 0])
        local, _, _ = self._integrate(mean, enc["speed"].reshape(B * R))
        world = from_frame(local, enc["unit"].reshape(B * R, 1, 2))
        return (world + enc["anchor"].reshape(B * R, 1, 2)).reshape(B, R, self.F, 2)

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        """``(B, A, P, 2)`` metres, ``(B, A, P)`` bool -> ``(B, A, F, 2)`` metres (most likely)."""
        B, A = mask.shape[:2]
        return self._most_likely(history, mask, torch.arange(A, device=mask.device).expand(B, A))

    def predict_agent(
        self, history: torch.Tensor, mask: torch.Tensor, agent: torch.Tensor
    ) -> torch.Tensor:
        """The agent's own encoder, its neighbours' edge encoders and one decoder run.

        ``agent (B,)`` long -> ``(B, F, 2)`` metres, equal to ``predict(...)[range(B), agent]``.
        """
        return self._most_likely(history, mask, agent.reshape(-1, 1))[:, 0]

    def _plausible(
        self, history: torch.Tensor, mask: torch.Tensor, future: torch.Tensor,
        future_mask: torch.Tensor,
    ) -> torch.Tensor:
        """``(B, A)`` bool: no observed step (history then future) faster than ``max_speed``."""
        positions = torch.cat((history, future), dim=2).detach()
        seen = torch.cat((mask, future_mask), dim=2)
        both = seen[..., 1:] & seen[..., :-1]
        step = ((positions[..., 1:, :] - positions[..., :-1, :]) ** 2).sum(-1)
        step = torch.where(both, step, torch.zeros_like(step))
        return (step <= (self.max_speed * self.dt) ** 2).all(-1)

    def kl_weight(self, epoch: int) -> float:
        """Sigmoid KL annealing: ~0 at epoch 0, 0.5 at ``kl_center``, -> 1."""
        return 1.0 / (1.0 + math.exp(-(epoch - self.kl_center) / self.kl_width))

    def training_loss(
        self, history: torch.Tensor, mask: torch.Tensor, future: torch.Tensor,
        future_mask: torch.Tensor, focal: torch.Tensor, epoch: int,
    ) -> tuple[torch.Tensor, dict[str, float]]:
        """Negative ELBO per future step, averaged over agents observed at the last frame
        with a full future and no step faster than ``max_speed`` (every such agent, not
        only focal ones).

        Args:
            history ``(B, A, P, 2)`` m, mask ``(B, A, P)`` bool, future ``(B, A, F, 2)`` m,
            future_mask ``(B, A, F)`` bool, focal ``(B, A)`` bool (unused here; the
            training loop's common signature),
            epoch: sets the KL weight (:meth:`kl_weight`).

        Returns:
            ``(loss, logs)``; logs: ``nll`` (per step, nats), ``kl``, ``beta``, ``ade`` of the
            posterior's best mode mean (m), ``agents``.
        """
        B, A = mask.shape[:2]
        learn = (future_mask.all(-1) & mask[..., -1]
                 & self._plausible(history, mask, future, future_mask))
        scene, agent = learn.nonzero(as_tuple=True)  # one row per learned agent, its scene
        N, Z = scene.shape[0], self.latent
        beta = self.kl_weight(epoch)
        if N == 0:
            zero = sum(p.sum() for p in self.parameters()) * 0.0
            return zero, {"nll": 0.0, "kl": 0.0, "beta": beta, "ade": 0.0, "agents": 0.0}
        enc = self._encode(history[scene], mask[scene], agent.unsqueeze(-1))  # as predict_agent
        x, anchor, unit = enc["x"][:, 0], enc["anchor"][:, 0], enc["unit"][:, 0]
        speed = enc["speed"][:, 0]
        target = future[scene, agent]  # (N, F, 2)
        y = self._encode_future(target, torch.ones_like(target[..., 0], dtype=torch.bool),
                                anchor, unit)
        log_p = torch.log_softmax(self.prior(x), -1)  # (N, Z)
        log_q = torch.log_softmax(self.posterior(torch.cat((x, y), -1)), -1)
        q = log_q.exp()
        raw = self._decode(x, torch.arange(Z, device=x.device).expand(N, Z))  # (N, Z, F, 5)
        mean, control_cov = self._controls(raw)
        local, speeds, heading = self._integrate(mean, speed.view(N, 1).expand(N, Z))
        cov = self._position_covariance(speeds, heading, control_cov)  # (N, Z, F, 2, 2)
        truth = to_frame(target - anchor.unsqueeze(1), unit.unsqueeze(1))  # (N, F, 2)
        error = truth.unsqueeze(1) - local
        a, b, d = cov[..., 0, 0], cov[..., 0, 1], cov[..., 1, 1]
        det = a * d - b * b
        mahalanobis = (d * error[..., 0] ** 2 - 2 * b * error[..., 0] * error[..., 1]
                       + a * error[..., 1] ** 2) / det
        log_lik = -0.5 * (mahalanobis + torch.log(det)) - math.log(2 * math.pi)  # (N, Z, F)
        expected = (q * log_lik.sum(-1)).sum(-1)  # (N,)
        kl = (q * (log_q - log_p)).sum(-1)
        loss = (-expected + beta * kl).mean() / self.F
        with torch.no_grad():
            best = q.argmax(-1)
            ade = torch.sqrt((error[torch.arange(N), best] ** 2).sum(-1) + 1e-12).mean()
        logs = {"nll": (-expected.mean() / self.F).item(), "kl": kl.mean().item(),
                "beta": beta, "ade": ade.item(), "agents": float(N)}
        return loss, logs
