"""Trajectron-style predictor: latent, dynamics, covariance and loss."""

from __future__ import annotations

import math

import torch

from predictors.trajectron import TrajectronPredictor
from tests.predictors.test_model_common import DT, F, P, randomise, synthetic_scenes


def _model(**hparams: float) -> TrajectronPredictor:
    torch.manual_seed(0)
    return randomise(TrajectronPredictor(P=P, F=F, dt=DT, **hparams)).eval()


def test_kl_weight_is_a_sigmoid_from_zero_to_one() -> None:
    model = TrajectronPredictor(P=P, F=F, dt=DT, kl_center=3.0, kl_width=1.0)
    weights = [model.kl_weight(e) for e in range(12)]
    assert weights[0] < 0.05 and abs(weights[3] - 0.5) < 1e-9 and weights[11] > 0.999
    assert all(a < b for a, b in zip(weights, weights[1:], strict=False))


def test_training_loss_uses_the_annealed_kl() -> None:
    model = _model()
    scenes = synthetic_scenes(4, 6, seed=21)
    with torch.no_grad():
        early, logs_early = model.training_loss(**scenes, epoch=0)
        late, logs_late = model.training_loss(**scenes, epoch=20)
    assert logs_early["kl"] > 0
    expected = (logs_late["beta"] - logs_early["beta"]) * logs_early["kl"] / F
    assert math.isclose(float(late - early), expected, rel_tol=1e-4, abs_tol=1e-6)


def test_predict_is_the_mean_of_the_most_likely_latent() -> None:
    model = _model()
    scenes = synthetic_scenes(2, 5, seed=22)
    history, mask = scenes["history"], scenes["mask"]
    rows = torch.arange(5).expand(2, 5)
    enc = model._encode(history, mask, rows)
    x = enc["x"].reshape(10, -1)
    every = torch.arange(model.latent).expand(10, model.latent)
    mean, _ = model._controls(model._decode(x, every))  # (10, Z, F, 2)
    local, _, _ = model._integrate(mean, enc["speed"].reshape(10, 1).expand(10, model.latent))
    best = model.prior(x).argmax(-1)
    chosen = local[torch.arange(10), best]
    from predictors.scene_frame import from_frame

    world = from_frame(chosen, enc["unit"].reshape(10, 1, 2)) + enc["anchor"].reshape(10, 1, 2)
    torch.testing.assert_close(model.predict(history, mask).reshape(10, F, 2), world,
                               rtol=0, atol=1e-5)
    spread = (local - local.mean(1, keepdim=True)).abs().amax()
    assert spread > 1e-3  # the latent value matters


def test_unicycle_integration() -> None:
    model = TrajectronPredictor(P=P, F=F, dt=DT)
    straight, speeds, heading = model._integrate(torch.zeros(1, F, 2), torch.tensor([4.0]))
    k = torch.arange(1, F + 1, dtype=torch.float32)
    torch.testing.assert_close(straight[0], torch.stack((4.0 * DT * k, torch.zeros(F)), -1))
    controls = torch.tensor([0.2, 1.0]).expand(1, F, 2)
    _, speeds, heading = model._integrate(controls, torch.tensor([4.0]))
    torch.testing.assert_close(speeds[0], 4.0 + 1.0 * DT * k)
    torch.testing.assert_close(heading[0], 0.2 * DT * k)


def test_position_covariance_is_the_linearised_control_covariance() -> None:
    model = _model()
    torch.manual_seed(3)
    raw = torch.randn(F, 5)
    mean, control_cov = model._controls(raw)
    speed = torch.tensor(6.0)

    def positions(controls: torch.Tensor) -> torch.Tensor:
        return model._integrate(controls, speed)[0].reshape(-1)

    jac = torch.autograd.functional.jacobian(positions, mean).reshape(F, 2, F, 2)
    expected = torch.einsum("tajb,jbc,tdjc->tad", jac, control_cov, jac)
    _, speeds, heading = model._integrate(mean, speed)
    got = model._position_covariance(speeds, heading, control_cov)
    got = got - model.position_noise**2 * torch.eye(2)
    torch.testing.assert_close(got, expected, rtol=1e-4, atol=1e-6)


def test_neighbours_count_only_inside_the_radius() -> None:
    model = _model(radius=20.0)
    t = torch.arange(P, dtype=torch.float32) * DT
    lane = torch.stack((7.0 * t, torch.zeros_like(t)), -1)
    for gap, linked in ((19.0, True), (21.0, False)):
        history = torch.stack((lane, lane + torch.tensor([0.0, gap]))).unsqueeze(0)
        history.requires_grad_(True)
        mask = torch.ones(1, 2, P, dtype=torch.bool)
        model.predict_agent(history, mask, torch.tensor([0])).sum().backward()
        assert (history.grad[0, 1].abs().sum() > 0) == linked


def test_standing_agent_has_finite_gradients() -> None:
    model = _model()
    history = torch.zeros(1, 2, P, 2)
    history[0, 1] = torch.tensor([3.0, 1.0])
    history.requires_grad_(True)
    out = model.predict_agent(history, torch.ones(1, 2, P, dtype=torch.bool), torch.tensor([0]))
    out.sum().backward()
    assert torch.isfinite(out).all() and torch.isfinite(history.grad).all()


def test_agents_faster_than_max_speed_are_not_learned_from() -> None:
    model = _model(max_speed=40.0)
    scenes = synthetic_scenes(2, 6, seed=23)
    outlier = {k: v.clone() for k, v in scenes.items()}
    outlier["future"][0, 0, 3:] += 100.0  # a 100 m tracking jump: 200 m/s
    ignored = {k: v.clone() for k, v in scenes.items()}
    ignored["future_mask"][0, 0] = False
    with torch.no_grad():
        with_jump, _ = model.training_loss(**outlier, epoch=5)
        without, _ = model.training_loss(**ignored, epoch=5)
        honest, _ = model.training_loss(**scenes, epoch=5)
    torch.testing.assert_close(with_jump, without)
    assert not torch.isclose(honest, without)
