"""Behaviours every learned model (GRIP-style, Trajectron-style) must have.

The scenes are synthetic constant-velocity / constant-turn-rate traffic made
by a seeded numpy function, so the tests need no dataset.
"""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pytest
import torch

from predictors.base import Predictor
from predictors.grip import GripPredictor
from predictors.trajectron import TrajectronPredictor

P, F, DT = 6, 6, 0.5


def synthetic_scenes(
    n: int, agents: int, seed: int, P: int = P, F: int = F, dt: float = DT
) -> dict[str, torch.Tensor]:
    """Seeded scenes of vehicles on constant speed and constant turn rate.

    Agents start in a 40 m square (so many are within 10 m of another), with
    speeds 0-12 m/s, random headings and turn rates up to 0.3 rad/s. The last
    agent of every scene is padding; the second-to-last misses its first two
    frames (partially observed).

    Returns:
        history ``(n, agents, P, 2)`` m, mask ``(n, agents, P)`` bool,
        future ``(n, agents, F, 2)`` m, future_mask ``(n, agents, F)`` bool,
        focal ``(n, agents)`` bool.
    """
    rng = np.random.default_rng(seed)
    T = P + F
    start = rng.uniform(-20.0, 20.0, size=(n, agents, 2)) + rng.uniform(-1e3, 1e3, (n, 1, 2))
    speed = rng.uniform(0.0, 12.0, size=(n, agents, 1))
    heading0 = rng.uniform(-np.pi, np.pi, size=(n, agents, 1))
    turn = rng.uniform(-0.3, 0.3, size=(n, agents, 1)) * (rng.random((n, agents, 1)) < 0.5)
    heading = heading0 + turn * dt * np.arange(T)
    steps = speed[..., None] * dt * np.stack((np.cos(heading), np.sin(heading)), axis=-1)
    positions = start[:, :, None, :] + np.cumsum(steps, axis=2)
    mask = np.ones((n, agents, T), dtype=bool)
    mask[:, -1] = False
    mask[:, -2, :2] = False
    positions = np.where(mask[..., None], positions, 0.0)
    hist = torch.tensor(positions[:, :, :P], dtype=torch.float32)
    fut = torch.tensor(positions[:, :, P:], dtype=torch.float32)
    hmask, fmask = torch.tensor(mask[:, :, :P]), torch.tensor(mask[:, :, P:])
    focal = hmask.all(-1) & fmask.all(-1) & torch.tensor(speed[..., 0] > 1.0)
    return {"history": hist, "mask": hmask, "future": fut, "future_mask": fmask, "focal": focal}


def randomise(model: Predictor, seed: int = 0) -> Predictor:
    """Add noise to every parameter, so that no weight is zero as at initialisation
    (GRIP's output layers start at 0, i.e. constant velocity)."""
    generator = torch.Generator().manual_seed(seed)
    with torch.no_grad():
        for parameter in model.parameters():
            parameter.add_(0.1 * torch.randn(parameter.shape, generator=generator))
    return model


MODELS: dict[str, Callable[[], Predictor]] = {
    "grip": lambda: GripPredictor(P=P, F=F, dt=DT),
    "trajectron": lambda: TrajectronPredictor(P=P, F=F, dt=DT),
}


@pytest.fixture(params=sorted(MODELS))
def model(request: pytest.FixtureRequest) -> Predictor:
    torch.manual_seed(0)
    return randomise(MODELS[request.param]()).eval()


def test_shapes_and_padding_agents_are_finite(model: Predictor) -> None:
    scenes = synthetic_scenes(3, 7, seed=1)
    out = model.predict(scenes["history"], scenes["mask"])
    assert out.shape == (3, 7, F, 2)
    assert torch.isfinite(out).all()


def test_garbage_in_masked_entries_changes_nothing_and_gives_no_nan(model: Predictor) -> None:
    scenes = synthetic_scenes(3, 7, seed=2)
    history, mask = scenes["history"], scenes["mask"]
    garbage = history.clone()
    garbage[~mask] = torch.tensor([1e6, -3e5])
    garbage.requires_grad_(True)
    clean = model.predict(history, mask)
    dirty = model.predict(garbage, mask)
    valid = mask.any(-1)
    torch.testing.assert_close(dirty[valid], clean[valid], rtol=0, atol=1e-5)
    assert torch.isfinite(dirty).all()
    dirty.sum().backward()
    assert torch.isfinite(garbage.grad).all()
    assert (garbage.grad[~mask] == 0).all()


def test_garbage_in_unobserved_futures_gives_finite_training_gradients(model: Predictor) -> None:
    scenes = synthetic_scenes(3, 6, seed=10)
    scenes["future_mask"][:, 1, 3:] = False
    scenes["future"][~scenes["future_mask"]] = torch.tensor([3e38, -3e38])
    history = scenes["history"].requires_grad_(True)
    model.train()
    loss, _ = model.training_loss(**scenes, epoch=2)
    loss.backward()
    assert torch.isfinite(loss) and torch.isfinite(history.grad).all()
    assert all(torch.isfinite(p.grad).all() for p in model.parameters() if p.grad is not None)


def test_predict_agent_equals_gathered_predict(model: Predictor) -> None:
    scenes = synthetic_scenes(5, 9, seed=3)
    agent = torch.tensor([0, 3, 7, 8, 1])  # 7 partially observed, 8 padding
    full = model.predict(scenes["history"], scenes["mask"])[torch.arange(5), agent]
    fast = model.predict_agent(scenes["history"], scenes["mask"], agent)
    torch.testing.assert_close(fast, full, rtol=1e-6, atol=1e-5)  # float32 at ~1 km


def _three_agent_scene() -> tuple[torch.Tensor, torch.Tensor]:
    """Agent 0 and a neighbour 4 m beside it, agent 2 is 500 m away; all moving."""
    t = torch.arange(P, dtype=torch.float32) * DT
    lane = torch.stack((8.0 * t, torch.zeros_like(t)), -1)
    history = torch.stack((lane, lane + torch.tensor([3.0, 2.5]), lane + 500.0)).unsqueeze(0)
    return history, torch.ones(1, 3, P, dtype=torch.bool)


def test_gradients_reach_agent_and_neighbour_but_not_far_agent(model: Predictor) -> None:
    history, mask = _three_agent_scene()
    history.requires_grad_(True)
    model.predict_agent(history, mask, torch.tensor([0])).sum().backward()
    grad = history.grad[0]
    assert torch.isfinite(grad).all()
    assert grad[0].abs().sum() > 0
    assert grad[1].abs().sum() > 1e-6
    assert (grad[2] == 0).all()


def test_last_position_moves_the_whole_prediction(model: Predictor) -> None:
    history, mask = _three_agent_scene()
    base = model.predict_agent(history, mask, torch.tensor([0]))
    shifted_history = history.clone()
    shifted_history[0, :, :, :] += torch.tensor([2.0, -1.0])  # translate the whole scene
    shifted = model.predict_agent(shifted_history, mask, torch.tensor([0]))
    torch.testing.assert_close(shifted - base, torch.tensor([2.0, -1.0]).expand_as(base),
                               rtol=0, atol=1e-4)


def test_same_weights_same_output(model: Predictor) -> None:
    scenes = synthetic_scenes(2, 6, seed=4)
    first = model.predict(scenes["history"], scenes["mask"])
    second = model.predict(scenes["history"], scenes["mask"])
    assert torch.equal(first, second)


def test_config_and_state_dict_rebuild_the_model(model: Predictor) -> None:
    import json

    config = json.loads(json.dumps(model.config()))
    rebuilt = type(model)(**config)
    rebuilt.load_state_dict(model.state_dict())
    rebuilt.eval()
    scenes = synthetic_scenes(2, 6, seed=5)
    assert torch.equal(rebuilt.predict(scenes["history"], scenes["mask"]),
                       model.predict(scenes["history"], scenes["mask"]))


@pytest.fixture
def one_thread():
    """Small tensors: one thread is faster than two fighting over a shared CPU."""
    threads = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(threads)


# scenes, epochs, batch size, required relative drop of the held-out loss
TRAINING_RUN = {"grip": (256, 8, 32, 0.3), "trajectron": (64, 4, 16, 0.1)}


@pytest.mark.slow
@pytest.mark.parametrize("name", sorted(MODELS))
def test_a_short_training_run_reduces_the_loss(name: str, one_thread: None) -> None:
    torch.manual_seed(0)
    model = MODELS[name]()
    model.train()
    scenes, epochs, batch_size, drop = TRAINING_RUN[name]
    train = synthetic_scenes(scenes, 6, seed=6)
    held_out = synthetic_scenes(32, 6, seed=7)
    optimiser = torch.optim.Adam(model.parameters(), lr=3e-3)

    def held_out_loss() -> float:
        model.eval()
        with torch.no_grad():
            loss, _ = model.training_loss(**held_out, epoch=5)
        model.train()
        return float(loss)

    before = held_out_loss()
    for epoch in range(epochs):
        for start in range(0, scenes, batch_size):
            batch = {k: v[start:start + batch_size] for k, v in train.items()}
            loss, logs = model.training_loss(**batch, epoch=epoch)
            assert torch.isfinite(loss) and all(np.isfinite(v) for v in logs.values())
            optimiser.zero_grad()
            loss.backward()
            optimiser.step()
    assert held_out_loss() < before - drop * abs(before)


def test_batch_without_learnable_agents_gives_zero_loss(model: Predictor) -> None:
    scenes = synthetic_scenes(2, 4, seed=8)
    scenes["future_mask"][:, :, -1] = False
    loss, logs = model.training_loss(**scenes, epoch=0)
    loss.backward()
    assert loss.item() == 0.0 and logs["agents"] == 0.0


@pytest.mark.parametrize("name", sorted(MODELS))
def test_nuscenes_like_horizon_p4_f12(name: str) -> None:
    torch.manual_seed(0)
    cls = type(MODELS[name]())
    model = randomise(cls(P=4, F=12, dt=DT)).eval()
    scenes = synthetic_scenes(3, 6, seed=9, P=4, F=12)
    history = scenes["history"].requires_grad_(True)
    agent = torch.tensor([0, 2, 4])
    full = model.predict(history, scenes["mask"])
    fast = model.predict_agent(history, scenes["mask"], agent)
    assert full.shape == (3, 6, 12, 2)
    # world coordinates up to ~1 km: float32 rounding of the anchor addition is ~1e-7 relative
    torch.testing.assert_close(fast, full[torch.arange(3), agent], rtol=1e-6, atol=1e-5)
    fast.sum().backward()
    assert torch.isfinite(history.grad).all() and history.grad.abs().sum() > 0
    loss, _ = model.training_loss(**scenes, epoch=0)
    assert torch.isfinite(loss)
