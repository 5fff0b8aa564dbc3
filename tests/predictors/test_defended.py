"""``predictors.defended``: input smoothing and randomized smoothing behind the Predictor
interface."""

from __future__ import annotations

import pytest
import torch

import predictors
from predictors.baselines import ConstantVelocity
from predictors.defended import RandomizedSmoothing, SmoothedInput


def _scene(B: int = 2, A: int = 3, P: int = 6) -> tuple[torch.Tensor, torch.Tensor]:
    t = torch.arange(P, dtype=torch.float64)
    speed = torch.tensor([5.0, 8.0, 2.0])[:A]
    x = speed[None, :, None] * t + 0.3 * t**2  # quadratic in time
    history = torch.stack([x, torch.ones_like(x) * torch.arange(A)[None, :, None]], -1)
    return history.expand(B, A, P, 2).clone(), torch.ones(B, A, P, dtype=torch.bool)


def test_smoothing_keeps_a_quadratic_path_and_flattens_a_zigzag() -> None:
    history, mask = _scene()
    model = SmoothedInput(ConstantVelocity())
    torch.testing.assert_close(model.smooth(history, mask), history)
    zigzag = history.clone()
    zigzag[..., 1] += 0.4 * (-1.0) ** torch.arange(6)
    smoothed = model.smooth(zigzag, mask)
    assert (smoothed[..., 1] - history[..., 1]).abs().max() < 0.2  # was 0.4


def test_smoothing_leaves_agents_seen_too_rarely() -> None:
    history, mask = _scene()
    mask[:, 0, :4] = False  # agent 0 seen in 2 frames: a quadratic needs 3
    history[:, 0, -1, 1] += 1.0
    smoothed = SmoothedInput(ConstantVelocity()).smooth(history, mask)
    torch.testing.assert_close(smoothed[:, 0], history[:, 0])


def test_randomized_smoothing_is_deterministic_and_differentiable() -> None:
    history, mask = _scene()
    history.requires_grad_(True)
    model = RandomizedSmoothing(ConstantVelocity(), copies=8, radius=0.1, seed=3)
    out = model.predict(history, mask)
    assert out.shape == (2, 3, 6, 2)
    torch.testing.assert_close(out, model.predict(history, mask))
    out.sum().backward()
    assert history.grad is not None and history.grad.abs().sum() > 0
    other = RandomizedSmoothing(ConstantVelocity(), copies=8, radius=0.1, seed=4)
    assert not torch.equal(out, other.predict(history, mask))


@pytest.mark.parametrize("reducer", ["median", "mean"])
def test_the_noise_stays_in_the_disk_and_the_output_near_the_model(reducer: str) -> None:
    history, mask = _scene()
    model = RandomizedSmoothing(ConstantVelocity(), copies=32, radius=0.05, reducer=reducer)
    copies = model.noisy_copies(history, mask)
    mean_step = (history[..., 1:, :] - history[..., :-1, :]).norm(dim=-1).mean(-1)
    moved = (copies - history).norm(dim=-1)  # (copies, B, A, P)
    assert (moved <= 0.05 * mean_step[None, ..., None] + 1e-12).all()
    plain = ConstantVelocity().predict(history, mask)
    assert (model.predict(history, mask) - plain).norm(dim=-1).max() < 0.05 * 6 * 2 * 8


def test_a_defended_shipped_model_predicts_one_agent_as_it_predicts_all() -> None:
    grip = predictors.load("grip-sumo-6-6").double()
    history, mask = _scene()
    for model in (SmoothedInput(grip), RandomizedSmoothing(grip, copies=4)):
        agent = torch.tensor([1, 2])
        one = model.predict_agent(history, mask, agent)
        torch.testing.assert_close(one, model.predict(history, mask)[torch.arange(2), agent])
        assert (model.P, model.F, model.dt) == (grip.P, grip.F, grip.dt)


def test_bad_settings_are_refused() -> None:
    with pytest.raises(ValueError, match="degree"):
        SmoothedInput(ConstantVelocity(), degree=0)
    with pytest.raises(ValueError, match="reducer"):
        RandomizedSmoothing(ConstantVelocity(), reducer="max")
    with pytest.raises(ValueError, match="radius > 0"):
        RandomizedSmoothing(ConstantVelocity(), radius=0.0)
