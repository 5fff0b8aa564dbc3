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
    assert events == ["collision victim<->veh12 at 2.0 m/s (lateral) (partner veh12; command: -)"]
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
    assert events == ["SUMO collision victim<->b (partner b; command: -)"]


def test_collision_event_fires_once_while_overlapping() -> None:
    metrics = build_metrics(["collision"])
    texts = []
    for step in range(5):
        world = make_world([{"id": "ego", "x": 50.0, "y": 0.0, "speed": 5.0},
                            {"id": "b", "x": 54.0, "y": 0.0}], step=step)
        texts += metrics.step(make_input(world))[1]
    assert texts == ["collision victim<->b at 5.0 m/s (stopped_track) (partner b; command: -)"]
    summary = metrics.episode()["metrics"]["collision"]
    assert summary["fire_steps"] == 5 and summary["first_fire_time"] == 0.0
    assert summary["first"]["at_fault"] is True


def test_a_car_passing_through_the_victim_between_two_steps_is_a_collision() -> None:
    """At 0.5 s steps a car closing at 50 m/s is 7 m behind, then 13 m ahead: no step sees the
    boxes overlap; the swept check does, and classes it where they met (from behind)."""
    metrics = build_metrics(["collision"])
    values = []
    for step, (x_other, x_ego) in enumerate([(33.0, 40.0), (58.0, 45.0)]):
        world = make_world([{"id": "ego", "x": x_ego, "y": 0.0, "speed": 10.0},
                            {"id": "fast", "x": x_other, "y": 0.0, "speed": 60.0}], step=step)
        values.append(metrics.step(make_input(world))[0]["collision"][0])
    assert values == [0.0, 1.0]
    first = metrics.episode()["metrics"]["collision"]["first"]
    assert first["other"] == "fast" and first["class"] == "rear"


def test_a_contact_that_ends_is_not_counted_one_step_longer() -> None:
    metrics = build_metrics(["collision"])
    values = []
    for step, x in enumerate([54.0, 54.0, 58.0]):  # overlapping twice, then 3 m clear
        world = make_world([{"id": "ego", "x": 50.0, "y": 0.0, "speed": 5.0},
                            {"id": "b", "x": x, "y": 0.0, "speed": 8.0}], step=step)
        values.append(metrics.step(make_input(world))[0]["collision"][0])
    assert values == [1.0, 1.0, 0.0]


def test_cars_side_by_side_that_never_touch_between_steps_are_no_collision() -> None:
    metrics = build_metrics(["collision"])
    for step, x in enumerate([30.0, 60.0]):  # one lane over, overtaking fast
        world = make_world([{"id": "ego", "x": 40.0 + 5 * step, "y": 0.0, "speed": 10.0},
                            {"id": "fast", "x": x, "y": 3.2, "speed": 60.0, "lane": "e_1"}],
                           step=step)
        assert metrics.step(make_input(world))[0]["collision"][0] == 0.0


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
