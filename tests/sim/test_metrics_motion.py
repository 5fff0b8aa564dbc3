"""Projections along the lane's direction or the motion, not SUMO's lane-shape angle."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from sim.lane_graph import LaneGraph, LaneInfo
from sim.metrics import build_metrics
from sim.metrics.boxes import projected_time_to_collision
from sim.metrics.motion import ProjectionHeadings
from tests.sim.test_metrics_worlds import make_input, make_world, straight_road

# Lane "k_0" runs east but its drawn shape jogs 0.8 m down and back within 9 m at x = 50.
JOG = np.array([[0.0, 0.0], [50.0, 0.0], [52.5, -0.8], [56.5, -0.8], [59.0, 0.0], [200.0, 0.0]])
GRAPH = LaneGraph({"k_0": LaneInfo("k", 0, JOG, frozenset(), frozenset()),
                   "k_1": LaneInfo("k", 1, JOG + [0.0, 3.2], frozenset(), frozenset())}, {})


def test_a_vehicle_on_a_lane_is_projected_along_the_lanes_chord() -> None:
    headings = ProjectionHeadings(dt=0.1, graph=GRAPH)
    on_the_jog = make_world([{"id": "a", "x": 51.0, "y": -0.3, "yaw": -0.31, "lane": "k_0"}])
    on_the_jog = dataclasses.replace(on_the_jog, lane_position=np.array([51.0]))
    assert headings.update(on_the_jog, np.array([0]))[0] == pytest.approx(0.0, abs=0.1)
    changing = dataclasses.replace(on_the_jog, yaw=np.array([-0.31 + 0.2]))  # 0.2 rad aside
    assert headings.update(changing, np.array([0]))[0] == pytest.approx(0.2, abs=0.1)


def test_off_every_lane_the_heading_is_the_direction_of_recent_motion() -> None:
    motion = ProjectionHeadings(dt=0.1, graph=None)
    for k in range(6):  # east at 10 m/s, SUMO's angle swinging
        world = make_world([{"id": "a", "x": 1.0 * k, "y": 0.0, "yaw": 0.5 * (k % 2)}])
        heading = motion.update(world, np.array([0]))
    assert heading[0] == 0.0
    standing = ProjectionHeadings(dt=0.1, graph=None).update(
        make_world([{"id": "a", "x": 0.0, "y": 0.0, "yaw": 0.3}]), np.array([0]))
    assert standing[0] == 0.3  # no motion: SUMO's angle


def test_a_kinked_angle_alongside_gives_no_short_ttc() -> None:
    """The neighbour drives on beside the victim through the jog of its lane; SUMO's angle
    points 0.31 rad into the victim's lane: projected along it, the boxes 'meet' within
    0.5 s. Along its lane there is no conflict."""
    road = dataclasses.replace(straight_road(), graph=GRAPH)

    def on_lane(x: float, lane_y: float) -> tuple[float, float]:
        """(y, SUMO's angle) of a car whose front is at ``x`` on the jogging lane."""
        k = int(np.clip(np.searchsorted(JOG[:, 0], x) - 1, 0, len(JOG) - 2))
        segment = JOG[k + 1] - JOG[k]
        return lane_y + np.interp(x, JOG[:, 0], JOG[:, 1]), math.atan2(segment[1], segment[0])

    metrics = build_metrics(["min_ttc"])
    raw = []
    for k in range(12):
        x = 40.3 + 1.0 * k  # the neighbour 9 m ahead enters the jog first
        y_ego, yaw_ego = on_lane(x, 0.0)
        y_next, yaw_next = on_lane(x + 9.0, 3.2)
        world = make_world(step=k, vehicles=[
            {"id": "ego", "x": x, "y": y_ego, "yaw": yaw_ego, "speed": 10.0, "lane": "k_0"},
            {"id": "next", "x": x + 9.0, "y": y_next, "yaw": yaw_next, "speed": 5.0,
             "lane": "k_1"}])
        world = dataclasses.replace(world, lane_position=world.xy[:, 0].copy())
        metrics.step(make_input(world, road_map=road))
        state = [(world.xy[i], world.yaw[i], world.speed[i], world.length[i], world.width[i])
                 for i in (0, 1)]
        others = tuple(np.atleast_1d(np.asarray(v)) for v in state[1])
        others = (others[0].reshape(1, 2), *others[1:])
        raw.append(projected_time_to_collision(state[0], others)[0])
    assert min(raw) <= 0.95  # along SUMO's angles: a false conflict
    low = metrics.episode()["metrics"]["min_ttc"]["min"]
    assert low is None or low > 0.95
