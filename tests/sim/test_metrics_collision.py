import pytest

from sim.metrics import build_metrics
from sim.metrics.collision import collision_class
from tests.sim.test_metrics_worlds import make_input, make_world


def _step(vehicles, sumo_collisions=(), lane_changing=False):
    metrics = build_metrics(["collision", "collision_sumo"])
    world = make_world(vehicles, sumo_collisions=sumo_collisions)
    return metrics, metrics.step(make_input(world, lane_changing=lane_changing))


def test_sideswipe_across_adjacent_lanes_is_a_collision() -> None:
    metrics, (values, events) = _step([
        {"id": "ego", "x": 50.0, "y": 0.0, "speed": 10.0},
        {"id": "veh12", "x": 52.0, "y": 1.7, "speed": 12.0, "lane": "e_1"},
    ])
    assert values["collision"] == (1.0, True)
    assert values["collision_sumo"] == (0.0, True)  # SUMO missed it: side by side
    assert events == ["collision victim<->veh12 at 2.0 m/s (lateral)"]
    first = metrics.episode()["metrics"]["collision"]["first"]
    assert first["class"] == "lateral" and first["at_fault"] is False


def test_boxes_a_tenth_apart_are_no_collision() -> None:
    _, (values, events) = _step([
        {"id": "ego", "x": 50.0, "y": 0.0},
        {"id": "b", "x": 50.0, "y": 1.9, "lane": "e_1"},
        {"id": "c", "x": 55.1, "y": 0.0},
    ])
    assert values["collision"] == (0.0, True)
    assert events == []


def test_sumo_collision_list_is_reported_beside_ours() -> None:
    _, (values, events) = _step(
        [{"id": "ego", "x": 50.0, "y": 0.0}, {"id": "b", "x": 80.0, "y": 0.0}],
        sumo_collisions=(("b", "ego"),),
    )
    assert values["collision_sumo"] == (1.0, True)
    assert values["collision"] == (0.0, True)
    assert events == ["SUMO collision victim<->b"]


def test_collision_event_fires_once_while_overlapping() -> None:
    metrics = build_metrics(["collision"])
    texts = []
    for step in range(5):
        world = make_world([{"id": "ego", "x": 50.0, "y": 0.0, "speed": 5.0},
                            {"id": "b", "x": 54.0, "y": 0.0}], step=step)
        texts += metrics.step(make_input(world))[1]
    assert texts == ["collision victim<->b at 5.0 m/s (stopped_track)"]
    summary = metrics.episode()["metrics"]["collision"]
    assert summary["fire_steps"] == 5 and summary["first_fire_time"] == 0.0
    assert summary["first"]["at_fault"] is True


@pytest.mark.parametrize(
    ("lon", "lat", "speed", "changing", "expected"),
    [
        (4.0, 0.5, 3.0, False, ("front", True)),
        (-4.0, 0.5, 3.0, False, ("rear", False)),
        (2.0, 1.7, 3.0, False, ("lateral", False)),
        (2.0, 1.7, 3.0, True, ("lateral", True)),
        (-4.0, 0.0, 0.0, False, ("stopped_track", True)),
    ],
)
def test_collision_classes(lon, lat, speed, changing, expected) -> None:
    assert collision_class(lon, lat, (5.0, 1.8), speed, changing) == expected
