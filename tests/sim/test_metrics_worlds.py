"""Hand-built worlds and road maps for the metric tests (real inputs, built directly)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from sim.metrics import MetricInput
from sim.state import Lane, RoadMap, WorldState

LANE_WIDTH = 3.2


def straight_road(lanes: int = 2, length: float = 400.0) -> RoadMap:
    """An edge ``e`` of parallel lanes along +x, lane 0 centred on y = 0, lane k at y = 3.2 k."""
    lane_list = tuple(
        Lane(
            id=f"e_{k}", edge_id="e", index=k,
            shape=np.array([[0.0, LANE_WIDTH * k], [length, LANE_WIDTH * k]]),
            width=LANE_WIDTH, allows_passenger=True,
        )
        for k in range(lanes)
    )
    top = LANE_WIDTH * (lanes - 0.5)
    return RoadMap(lanes=lane_list, junctions=(), bounds=(0.0, -LANE_WIDTH / 2, length, top))


def make_world(
    vehicles: Sequence[dict], step: int = 0, dt: float = 0.1,
    sumo_collisions: tuple[tuple[str, str], ...] = (),
) -> WorldState:
    """World from dicts with keys id, x, y and optional yaw, speed, accel, length, width, lane."""
    def column(key: str, default: float) -> np.ndarray:
        return np.array([float(v.get(key, default)) for v in vehicles])

    return WorldState(
        step=step, time=step * dt, ids=tuple(v["id"] for v in vehicles),
        xy=np.array([[v["x"], v["y"]] for v in vehicles], dtype=float).reshape(-1, 2),
        yaw=column("yaw", 0.0), speed=column("speed", 0.0), accel=column("accel", 0.0),
        length=column("length", 5.0), width=column("width", 1.8),
        lane_id=tuple(v.get("lane", "e_0") for v in vehicles),
        lane_index=np.array([int(v.get("lane", "e_0").rsplit("_", 1)[1]) for v in vehicles]),
        lateral_offset=np.zeros(len(vehicles)), sumo_collisions=sumo_collisions,
    )


def make_input(
    world: WorldState, road_map: RoadMap | None = None, command_accel: float = 0.0,
    lane_changing: bool = False, dt: float = 0.1,
) -> MetricInput:
    """MetricInput for victim ``"ego"`` and no adversary."""
    return MetricInput(
        world=world, road_map=road_map or straight_road(), victim_id="ego", adversary_id=None,
        victim_command_accel=command_accel, victim_lane_changing=lane_changing, dt=dt,
    )


def test_make_world_rows_match_the_dicts() -> None:
    world = make_world([{"id": "ego", "x": 1.0, "y": 2.0, "speed": 3.0},
                        {"id": "b", "x": 4.0, "y": 5.0, "lane": "e_1"}])
    assert world.index("b") == 1
    assert world.xy[1].tolist() == [4.0, 5.0]
    assert world.speed.tolist() == [3.0, 0.0]
    assert world.lane_index.tolist() == [0, 1]
