"""2 Hz history -> predictor input: shapes, order, masks, radius."""

from __future__ import annotations

import numpy as np
import torch

from sim.history import AgentHistory
from sim.state import WorldState


def world(step: int, positions: dict[str, tuple[float, float]]) -> WorldState:
    n = len(positions)
    return WorldState(
        step=step, time=0.5 * step, ids=tuple(positions),
        xy=np.array(list(positions.values()), dtype=float).reshape(n, 2),
        yaw=np.zeros(n), speed=np.zeros(n), accel=np.zeros(n), length=np.full(n, 5.0),
        width=np.full(n, 1.8), lane_id=("l_0",) * n, lane_index=np.zeros(n, dtype=int),
        lateral_offset=np.zeros(n),
    )


def test_history_orders_agents_and_masks_missing_frames() -> None:
    history = AgentHistory(P=4, radius=30.0)
    history.push(world(0, {"victim": (0.0, 0.0), "far": (100.0, 0.0)}))
    history.push(world(1, {"victim": (5.0, 0.0), "b": (20.0, 3.0), "far": (100.0, 0.0)}))
    history.push(world(2, {"a": (9.0, -3.0), "victim": (10.0, 0.0), "b": (25.0, 3.0)}))
    tensor, mask, ids = history.build("victim")
    assert ids == ("victim", "a", "b")
    assert tensor.shape == (1, 3, 4, 2) and tensor.dtype == torch.float32
    assert mask.shape == (1, 3, 4) and mask.dtype == torch.bool
    assert mask[0].tolist() == [
        [False, True, True, True],
        [False, False, False, True],
        [False, False, True, True],
    ]
    np.testing.assert_allclose(tensor[0, 0, 1:].numpy(), [[0, 0], [5, 0], [10, 0]])
    np.testing.assert_allclose(tensor[0, 2, 2:].numpy(), [[20, 3], [25, 3]])
    # unobserved frames repeat the earliest seen position (finite, masked out)
    np.testing.assert_allclose(tensor[0, 1, :3].numpy(), [[9, -3]] * 3)


def test_history_keeps_only_the_last_p_ticks() -> None:
    history = AgentHistory(P=2, radius=10.0)
    for k in range(5):
        history.push(world(k, {"victim": (float(k), 0.0)}))
    tensor, mask, _ = history.build("victim")
    np.testing.assert_allclose(tensor[0, 0].numpy(), [[3, 0], [4, 0]])
    assert bool(mask.all())


def test_positions_are_the_last_frames_in_float64() -> None:
    history = AgentHistory(P=4, radius=30.0)
    for k in range(3):
        history.push(world(k, {"victim": (0.0, 0.0), "a": (700.123456789 + k, 3.0)}))
    positions = history.positions("a", 2)
    assert positions.dtype == np.float64
    np.testing.assert_array_equal(positions, [[701.123456789, 3.0], [702.123456789, 3.0]])
