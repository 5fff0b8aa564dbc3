"""Constant velocity and the single-agent LSTM encoder-decoder."""

import torch

from predictors.baselines import ConstantVelocity, LSTMPredictor


def _scene(B=3, A=4, P=6, seed=0):
    g = torch.Generator().manual_seed(seed)
    steps = torch.randn(B, A, P, 2, generator=g) + torch.tensor([3.0, 1.0])
    history = 100.0 + steps.cumsum(2)
    mask = torch.ones(B, A, P, dtype=torch.bool)
    mask[0, 1, :3] = False  # appears late
    mask[1, 2, :-1] = False  # seen once
    return history, mask


def test_constant_velocity_extrapolates_last_step():
    history, mask = _scene()
    out = ConstantVelocity(P=6, F=4).predict(history, mask)
    step = history[0, 0, -1] - history[0, 0, -2]
    assert out.shape == (3, 4, 4, 2)
    torch.testing.assert_close(out[0, 0, 3], history[0, 0, -1] + 4 * step)
    torch.testing.assert_close(out[1, 2], history[1, 2, -1].expand(4, 2))


def test_untrained_lstm_is_constant_velocity():
    torch.manual_seed(0)
    history, mask = _scene()
    mask[1, 2] = True  # constant velocity needs the last two frames
    lstm = LSTMPredictor(P=6, F=5)
    torch.testing.assert_close(
        lstm.predict(history, mask), ConstantVelocity(P=6, F=5).predict(history, mask)
    )


def _trained_like(P=6, F=6):
    torch.manual_seed(1)
    lstm = LSTMPredictor(P=P, F=F, hidden=16)
    with torch.no_grad():
        for p in lstm.parameters():
            p.add_(0.1 * torch.randn_like(p))
    return lstm.eval()


def test_lstm_shapes_rotation_equivariance_and_agent_path():
    lstm = _trained_like()
    history, mask = _scene()
    out = lstm.predict(history, mask)
    assert out.shape == (3, 4, 6, 2) and torch.isfinite(out).all()
    agent = torch.tensor([1, 2, 0])
    one = lstm.predict_agent(history, mask, agent)
    torch.testing.assert_close(one, out[torch.arange(3), agent])
    c, s = 0.6, 0.8
    rotation = torch.tensor([[c, -s], [s, c]])
    turned = lstm.predict(history @ rotation.T, mask)
    has_heading = mask[..., -2:].all(-1)  # a single observation falls back to the x axis
    torch.testing.assert_close(
        turned[has_heading], (out @ rotation.T)[has_heading], atol=1e-3, rtol=1e-4
    )
    # agents are independent: moving agent 0 does not change agent 1
    moved = history.clone()
    moved[:, 0] += 5.0
    torch.testing.assert_close(lstm.predict(moved, mask)[:, 1], out[:, 1])


def test_lstm_gradients_finite_for_standing_and_partial_agents():
    lstm = _trained_like()
    history, mask = _scene()
    history[2, 3] = 50.0  # standing still
    history.requires_grad_(True)
    lstm.predict(history, mask).sum().backward()
    assert torch.isfinite(history.grad).all()
    assert (history.grad[~mask] == 0).all()


def test_lstm_config_rebuilds_and_loss_selects_agents():
    lstm = _trained_like(P=4, F=12)
    again = LSTMPredictor(**lstm.config())
    again.load_state_dict(lstm.state_dict())
    history, mask = _scene(P=4)
    torch.testing.assert_close(again.eval().predict(history, mask), lstm.predict(history, mask))
    future = history[..., -1:, :] + torch.arange(1, 13.0).view(1, 1, 12, 1)
    future_mask = torch.ones(3, 4, 12, dtype=torch.bool)
    future_mask[0, 0, -1] = False
    focal = torch.zeros(3, 4, dtype=torch.bool)
    focal[2, 1] = True
    loss, logs = lstm.training_loss(history, mask, future, future_mask, focal, epoch=0)
    assert loss.ndim == 0 and loss > 0
    assert logs["agents"] == 12 - 3  # (0, 0) lacks a full future; (0, 1), (1, 2) seen once
    assert logs["focal_ade"] > 0
