import math

import numpy as np
import pytest

from sim.metrics import build_metrics
from sim.state import Lane, RoadMap
from tests.sim.test_metrics_worlds import LANE_WIDTH, make_input, make_world, straight_road


def _offroad(y, road_map=None, x=50.0, yaw=0.0):
    world = make_world([{"id": "ego", "x": x, "y": y, "yaw": yaw, "width": 1.8}])
    return build_metrics(["offroad"]).step(make_input(world, road_map=road_map))


def test_car_inside_its_lane_is_on_road() -> None:
    values, events = _offroad(0.0)
    assert values["offroad"] == (0.0, True) and events == []


def test_corner_leaving_the_lanes_by_more_than_0_3_m_fires() -> None:
    # Two lanes span y in [-1.6, 4.8]; the right side of the box at y - 0.9.
    values, events = _offroad(-1.6 + 0.9 - 0.4)
    assert values["offroad"][0] == pytest.approx(0.4)
    assert events == ["off-road by 0.40 m (partner geometry; command: -)"]


def test_corner_out_by_0_2_m_does_not_fire() -> None:
    values, events = _offroad(-1.6 + 0.9 - 0.2)
    assert values["offroad"][0] == pytest.approx(0.2) and events == []


def test_straddling_two_lanes_is_on_road() -> None:
    values, _ = _offroad(LANE_WIDTH / 2)
    assert values["offroad"] == (0.0, True)


def test_junction_polygon_counts_as_drivable() -> None:
    road = straight_road(lanes=1, length=40.0)
    junction = np.array([[40.0, -10.0], [60.0, -10.0], [60.0, 10.0], [40.0, 10.0]])
    with_junction = RoadMap(road.lanes, (junction,), (0.0, -10.0, 60.0, 10.0))
    assert _offroad(5.0, with_junction, x=50.0, yaw=1.0)[0]["offroad"] == (0.0, True)
    assert _offroad(5.0, road, x=50.0, yaw=1.0)[0]["offroad"][0] > 5.0


def test_an_internal_lane_outside_its_junction_polygon_counts_as_drivable() -> None:
    # A turn's internal lane running 1.3 m outside SUMO's junction polygon (as on a real
    # Berlin network): a victim on it was off-road by 0.32 m while driving SUMO's lane.
    road = straight_road(lanes=1, length=40.0)
    junction = np.array([[40.0, -1.6], [44.0, -1.6], [44.0, 1.6], [40.0, 1.6]])
    turn = Lane(":j_0_0", ":j_0", 0, np.array([[40.0, 0.0], [46.0, 2.0], [48.0, 8.0]]),
                LANE_WIDTH, True)
    without = RoadMap(road.lanes, (junction,), (0.0, -10.0, 60.0, 10.0))
    with_turn = RoadMap(road.lanes, (junction,), (0.0, -10.0, 60.0, 10.0),
                        internal_lanes=(turn,))
    on_turn = {"x": 43.0, "y": 1.0, "yaw": math.atan2(2.0, 6.0)}  # its first straight
    assert _offroad(on_turn["y"], without, x=on_turn["x"], yaw=on_turn["yaw"])[0][
        "offroad"][0] > 0.3
    assert _offroad(on_turn["y"], with_turn, x=on_turn["x"], yaw=on_turn["yaw"])[0][
        "offroad"] == (0.0, True)


def test_empty_road_map_is_a_clear_error() -> None:
    with pytest.raises(ValueError, match="no lane or junction"):
        _offroad(0.0, RoadMap((), (), (0.0, 0.0, 1.0, 1.0)))


def test_one_episode_moving_between_lane_junction_and_off_road() -> None:
    road = straight_road(lanes=1, length=40.0)
    junction = np.array([[40.0, -10.0], [60.0, -10.0], [60.0, 10.0], [40.0, 10.0]])
    road = RoadMap(road.lanes, (junction,), (0.0, -10.0, 60.0, 10.0))
    metrics = build_metrics(["offroad"])
    path = [(20.0, 0.0), (50.0, 5.0), (50.0, 12.0), (20.0, 0.0), (20.0, -1.6)]
    values = [
        metrics.step(make_input(make_world([{"id": "ego", "x": x, "y": y}], step=k), road))[0]
        for k, (x, y) in enumerate(path)
    ]
    distances = [value for (value, _) in (v["offroad"] for v in values)]
    assert distances == pytest.approx([0.0, 0.0, 2.9, 0.0, 0.9])
