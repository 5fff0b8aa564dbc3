"""GRIP-style predictor: behaviours specific to its graph and decoder."""

from __future__ import annotations

import math

import torch

from predictors.baselines import ConstantVelocity
from predictors.grip import GripPredictor
from tests.predictors.test_model_common import DT, F, P, randomise, synthetic_scenes


def _chain_scene(gap: float) -> tuple[torch.Tensor, torch.Tensor]:
    """Three moving agents in a row across the road, ``gap`` metres apart, plus a 4th
    agent 3 gaps from agent 0 (linked to agent 2 only)."""
    t = torch.arange(P, dtype=torch.float32) * DT
    lane = torch.stack((6.0 * t, 0.3 * t**2), -1)
    offsets = [torch.tensor([0.0, k * gap]) for k in range(4)]
    history = torch.stack([lane + o for o in offsets]).unsqueeze(0)
    return history, torch.ones(1, 4, P, dtype=torch.bool)


def test_untrained_model_is_constant_velocity() -> None:
    torch.manual_seed(0)
    model = GripPredictor(P=P, F=F, dt=DT).eval()
    scenes = synthetic_scenes(3, 6, seed=11)
    full = scenes["mask"].all(-1)
    expected = ConstantVelocity(P, F, DT).predict(scenes["history"], scenes["mask"])
    got = model.predict(scenes["history"], scenes["mask"])
    torch.testing.assert_close(got[full], expected[full], rtol=0, atol=1e-4)


def test_influence_travels_exactly_graph_layers_hops() -> None:
    history, mask = _chain_scene(gap=8.0)  # 8 m < radius 10 m: 0-1, 1-2, 2-3 linked
    for layers in (1, 2, 3):
        torch.manual_seed(0)
        model = randomise(GripPredictor(P=P, F=F, dt=DT, graph_layers=layers)).eval()
        h = history.clone().requires_grad_(True)
        model.predict_agent(h, mask, torch.tensor([0])).sum().backward()
        reach = h.grad[0].abs().sum((-1, -2)) > 0
        assert reach.tolist() == [k <= layers for k in range(4)], layers


def test_adjacency_is_differentiable_and_cut_at_the_radius() -> None:
    torch.manual_seed(0)
    model = randomise(GripPredictor(P=P, F=F, dt=DT, graph_layers=1)).eval()
    for gap, linked in ((9.5, True), (10.5, False)):
        history, mask = _chain_scene(gap=gap)
        h = history[:, :2].clone().requires_grad_(True)
        model.predict_agent(h, mask[:, :2], torch.tensor([0])).sum().backward()
        # moving the neighbour's last position along the link changes the weight
        assert (h.grad[0, 1, -1].abs().sum() > 0) == linked


def test_prediction_rotates_and_translates_with_the_scene() -> None:
    torch.manual_seed(0)
    model = randomise(GripPredictor(P=P, F=F, dt=DT)).eval()
    scenes = synthetic_scenes(2, 6, seed=12)
    history, mask = scenes["history"], scenes["mask"]
    angle = 0.7
    rotation = torch.tensor([[math.cos(angle), -math.sin(angle)],
                             [math.sin(angle), math.cos(angle)]])
    shift = torch.tensor([30.0, -12.0])
    moved = history @ rotation.T + shift
    expected = model.predict(history, mask) @ rotation.T + shift
    got = model.predict(moved, mask)
    valid = mask.any(-1)
    torch.testing.assert_close(got[valid], expected[valid], rtol=0, atol=2e-3)


def test_standing_agent_has_finite_gradients() -> None:
    torch.manual_seed(0)
    model = randomise(GripPredictor(P=P, F=F, dt=DT)).eval()
    history = torch.zeros(1, 2, P, 2)
    history[0, 1] = torch.tensor([3.0, 0.0])
    history.requires_grad_(True)
    out = model.predict_agent(history, torch.ones(1, 2, P, dtype=torch.bool), torch.tensor([0]))
    out.sum().backward()
    assert torch.isfinite(out).all() and torch.isfinite(history.grad).all()


def test_predict_agent_equals_predict_when_the_ball_excludes_graph_neighbours() -> None:
    torch.manual_seed(0)
    model = randomise(GripPredictor(P=P, F=F, dt=DT, graph_layers=2)).eval()
    t = torch.arange(P, dtype=torch.float32) * DT
    lane = torch.stack((6.0 * t, torch.zeros_like(t)), -1)
    # 7 agents 8 m apart: the 20 m ball around agent 0 holds agents 0-2 of a connected chain
    history = torch.stack([lane + torch.tensor([0.0, 8.0 * k]) for k in range(7)]).unsqueeze(0)
    mask = torch.ones(1, 7, P, dtype=torch.bool)
    for agent in (0, 3):
        fast = model.predict_agent(history, mask, torch.tensor([agent]))
        torch.testing.assert_close(fast, model.predict(history, mask)[:, agent], rtol=0, atol=1e-5)


def test_predict_agent_equals_predict_with_three_layers_and_unsorted_agents() -> None:
    """Blocks are computed on distance prefixes of the sub-scene: exact for any depth and
    for agents stored in any order (the sub-scene is sorted by distance first)."""
    torch.manual_seed(1)
    model = randomise(GripPredictor(P=P, F=F, dt=DT, graph_layers=3)).eval()
    t = torch.arange(P, dtype=torch.float32) * DT
    lane = torch.stack((6.0 * t, torch.zeros_like(t)), -1)
    gaps = [24.0, 0.0, 16.0, 8.0, 9.5, 31.0, 4.0]  # a chain of hops, shuffled
    history = torch.stack([lane + torch.tensor([1.0, g]) for g in gaps]).unsqueeze(0)
    mask = torch.ones(1, len(gaps), P, dtype=torch.bool)
    full = model.predict(history, mask)
    for agent in range(len(gaps)):
        fast = model.predict_agent(history, mask, torch.tensor([agent]))
        torch.testing.assert_close(fast, full[:, agent], rtol=0, atol=1e-5)


def test_predict_agent_equals_predict_for_batches_with_partial_observations() -> None:
    """Rows of one batch have different neighbourhoods (the prefix counts are batch maxima);
    agents are partially observed, one never, and some targets miss the last frame."""
    torch.manual_seed(2)
    scenes = synthetic_scenes(4, 9, seed=21)
    history, mask = scenes["history"], scenes["mask"].clone()
    mask[1, 3, -1] = False  # a target not observed at the last frame
    mask[2, 5] = False  # an agent never observed
    for layers in (2, 3):
        model = randomise(GripPredictor(P=P, F=F, dt=DT, graph_layers=layers)).eval()
        full = model.predict(history, mask)
        for agent in ((0, 3, 1, 2), (3, 0, 4, 6)):
            rows = torch.tensor(agent)
            fast = model.predict_agent(history, mask, rows)
            torch.testing.assert_close(fast, full[torch.arange(4), rows], rtol=0, atol=2e-5)


def test_graph_block_temporal_step_is_the_kernel_3_convolution() -> None:
    torch.manual_seed(0)
    block = GripPredictor(P=P, F=F, dt=DT).blocks[0]
    h = torch.randn(2, 4, P, 32)
    adjacency = torch.rand(2, 4, 4)
    mixed = torch.einsum("bij,bjtc->bitc", adjacency, h)
    g = torch.relu(block.self_term(h) + block.neighbour_term(mixed))
    conv = block.temporal(g.reshape(8, P, 32).transpose(1, 2)).transpose(1, 2).reshape(2, 4, P, 32)
    torch.testing.assert_close(block(h, adjacency), h + torch.relu(conv), rtol=0, atol=1e-5)
    rows = torch.tensor([[2], [0]])
    torch.testing.assert_close(block(h, adjacency, rows)[:, 0],
                               block(h, adjacency)[torch.arange(2), rows[:, 0]], rtol=0, atol=1e-6)
