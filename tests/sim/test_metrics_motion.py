"""Where the agents go next: along their lanes, not along SUMO's lane-shape angle."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest

from sim.lane_graph import Connection, LaneGraph, LaneInfo
from sim.metrics import build_metrics
from sim.metrics.boxes import projected_time_to_collision
from sim.metrics.motion import ALIGN_TIME, FutureMotion, sideways
from sim.path import PathFrame
from tests.sim.test_metrics_worlds import make_input, make_world, straight_road

# Lanes k_0 and k_1 (3.2 m left of it) run east; their drawn shapes jog 0.8 m down and
# back within 9 m at x = 50, and go on over a junction lane onto m_0 / m_1.
JOG = np.array([[0.0, 0.0], [50.0, 0.0], [52.5, -0.8], [56.5, -0.8], [59.0, 0.0], [100.0, 0.0]])


def _lane(edge: str, index: int, shape) -> LaneInfo:
    return LaneInfo(edge, index, np.asarray(shape, dtype=float), frozenset(), frozenset())


GRAPH = LaneGraph(
    {"k_0": _lane("k", 0, JOG), "k_1": _lane("k", 1, JOG + [0.0, 3.2]),
     ":j_0_0": _lane(":j_0", 0, [[100.0, 0.0], [110.0, 0.0]]),
     "m_0": _lane("m", 0, [[110.0, 0.0], [300.0, 0.0]])},
    {"k_0": [Connection("m_0", (":j_0_0",))], ":j_0_0": [Connection("m_0", ())]})


def _motion(world, graph=GRAPH) -> FutureMotion:
    motion = FutureMotion(dt=0.1, graph=graph)
    motion.update(world, np.arange(len(world)))
    return motion


def test_a_vehicle_on_a_lane_follows_it_and_its_continuation() -> None:
    world = make_world([{"id": "a", "x": 95.0, "y": 0.0, "speed": 10.0, "lane": "k_0",
                         "length": 4.0}])
    # the front bumper, along the lane's shape (0.25 m longer than its x for the jog)
    world = dataclasses.replace(world, lane_position=np.array([97.25]))
    times = np.array([0.0, 1.0, 2.0])
    xy, yaw = _motion(world).poses(np.array([0]), times)
    np.testing.assert_allclose(xy[:, 0], [[95.0, 0.0], [105.0, 0.0], [115.0, 0.0]], atol=1e-3)
    np.testing.assert_allclose(yaw[:, 0], 0.0, atol=1e-9)
    jogging = dataclasses.replace(world, xy=np.array([[44.0, 0.0]]),
                                  lane_position=np.array([46.0]))
    xy, _ = _motion(jogging).poses(np.array([0]), times)
    assert xy[1, 0, 1] == pytest.approx(-0.8)  # through the jog, as SUMO will drive it
    np.testing.assert_allclose(xy[2, 0], [64.0, 0.0], atol=0.3)  # the jog is 0.25 m longer


def test_a_lane_change_goes_on_sideways() -> None:
    motion = FutureMotion(dt=0.1, graph=GRAPH)
    for step in range(3):  # 1 m/s to the left across its lane at 10 m/s
        world = make_world([{"id": "a", "x": 20.0 + step, "y": 0.1 * step, "speed": 10.0,
                             "lane": "k_0"}])
        world = dataclasses.replace(world, lane_position=np.array([22.5 + step]),
                                    lateral_offset=np.array([0.1 * step]))
        motion.update(world, np.array([0]))
    xy, yaw = motion.poses(np.array([0]), np.array([1.0]))
    np.testing.assert_allclose(xy[0, 0], [32.0, 1.2], atol=1e-9)
    assert yaw[0, 0] == pytest.approx(math.atan2(1.0, 10.0))


def test_off_every_lane_the_motion_is_a_straight_line_along_the_displacement() -> None:
    motion = FutureMotion(dt=0.1, graph=None)
    for k in range(6):  # east at 10 m/s, SUMO's angle swinging
        world = make_world([{"id": "a", "x": 1.0 * k, "y": 0.0, "yaw": 0.5 * (k % 2),
                             "speed": 10.0}])
        motion.update(world, np.array([0]))
    xy, yaw = motion.poses(np.array([0]), np.array([1.0]))
    np.testing.assert_allclose(xy[0, 0], [15.0, 0.0]) and np.testing.assert_allclose(yaw, 0.0)
    standing = _motion(make_world([{"id": "a", "x": 0.0, "y": 0.0, "yaw": 0.3}]), None)
    assert standing.heading[0] == 0.3  # no motion: SUMO's angle


def test_a_jogging_lane_beside_the_victim_gives_no_short_ttc() -> None:
    """The neighbour 9 m ahead drives on beside the victim through the jog of its lane; SUMO's
    angle points 0.31 rad into the victim's lane: projected along it the boxes 'meet'."""
    road = dataclasses.replace(straight_road(), graph=GRAPH)

    def on_lane(x: float, lane_y: float) -> tuple[float, float]:
        """(y, SUMO's angle) of a car whose centre is at ``x`` on a jogging lane."""
        k = int(np.clip(np.searchsorted(JOG[:, 0], x) - 1, 0, len(JOG) - 2))
        segment = JOG[k + 1] - JOG[k]
        return lane_y + np.interp(x, JOG[:, 0], JOG[:, 1]), math.atan2(segment[1], segment[0])

    metrics = build_metrics(["min_ttc"])
    along_angles = []
    for k in range(12):
        x = 40.3 + 1.0 * k
        y_ego, yaw_ego = on_lane(x, 0.0)
        y_next, yaw_next = on_lane(x + 9.0, 3.2)
        world = make_world(step=k, vehicles=[
            {"id": "ego", "x": x, "y": y_ego, "yaw": yaw_ego, "speed": 10.0, "lane": "k_0"},
            {"id": "next", "x": x + 9.0, "y": y_next, "yaw": yaw_next, "speed": 5.0,
             "lane": "k_1"}])
        world = dataclasses.replace(world, lane_position=world.xy[:, 0] + 2.5)
        metrics.step(make_input(world, road_map=road))
        ego, other = ((world.xy[i], world.yaw[i], world.speed[i], world.length[i],
                       world.width[i]) for i in (0, 1))
        other = (other[0][None], *(np.atleast_1d(v) for v in other[1:]))
        along_angles.append(projected_time_to_collision(ego, other)[0])
    assert min(along_angles) <= 0.95  # straight along SUMO's angles: a false conflict
    low = metrics.episode()["metrics"]["min_ttc"]["min"]
    assert low is None or low > 0.95


def test_a_lane_change_stops_at_the_next_lane_centre() -> None:
    times = np.array([0.0, 1.0, 3.0, 5.0])
    np.testing.assert_allclose(sideways(0.5, 1.0, times), [0.5, 1.5, 3.2, 3.2])
    np.testing.assert_allclose(sideways(-1.0, 1.0, times), [-1.0, 0.0, 0.0, 0.0])  # switched
    np.testing.assert_allclose(sideways(0.0, -1.0, times), [0.0, -1.0, -3.0, -3.2])
    np.testing.assert_allclose(sideways(0.3, 0.0, times), 0.3)


def test_the_victim_is_projected_along_its_route() -> None:
    """At the end of k_0 the straightest continuation goes on east; the victim's route turns
    north there: projected straight on, it met a queue it will never reach."""
    world = make_world([{"id": "ego", "x": 95.0, "y": 0.0, "speed": 10.0, "lane": "k_0"}])
    world = dataclasses.replace(world, lane_position=np.array([97.75]))
    turn = PathFrame(np.array([[0.0, 0.0], [100.0, 0.0], [100.0, 100.0]]))
    motion = FutureMotion(dt=0.1, graph=GRAPH)
    motion.update(world, np.array([0]), victim=0, victim_path=turn)
    xy, yaw = motion.poses(np.array([0]), np.array([1.0]))
    np.testing.assert_allclose(xy[0, 0], [100.0, 5.0], atol=1e-6)
    assert yaw[0, 0] == pytest.approx(np.pi / 2)


def test_a_long_vehicle_on_a_curved_lane_starts_where_it_is() -> None:
    """SUMO's centre of a 12.5 m bus on a 15 m radius lane is a chord behind its front, 1.3 m
    inside the arc: placed on the lane's line instead, its box touched the victim's."""
    angles = np.linspace(0.0, math.pi / 2, 40)
    arc = np.stack([15.0 * np.sin(angles), 15.0 - 15.0 * np.cos(angles)], axis=1)
    graph = LaneGraph({"c_0": _lane("c", 0, arc)}, {})
    front_angle = 18.0 / 15.0  # front bumper 18 m along the arc
    front = np.array([15.0 * math.sin(front_angle), 15.0 - 15.0 * math.cos(front_angle)])
    heading = front_angle - 0.5 * 12.5 / 15.0  # the chord of the bus's length
    centre = front - 6.25 * np.array([math.cos(heading), math.sin(heading)])
    world = make_world([{"id": "bus", "x": centre[0], "y": centre[1], "speed": 0.0,
                         "lane": "c_0", "length": 12.5}])
    world = dataclasses.replace(world, lane_position=np.array([18.0]))
    xy, _ = _motion(world, graph).poses(np.array([0]), np.array([0.0, 1.0]))
    np.testing.assert_allclose(xy[:, 0], [centre, centre], atol=1e-9)  # standing, where it is


def test_a_box_turns_onto_its_lane_from_its_own_heading() -> None:
    """A car still driving east on a_1 has its front 0.5 m into a left-turn junction lane
    whose first metres point 40 degrees north (its lane 3.0 m from the victim's): SUMO names
    that lane, and the line there points 40 degrees off the car. Its box starts at its own
    heading and turns onto the lane's within ALIGN_TIME; projected at the line's direction
    at once, its rear corner swung into the victim's lane beside it (TTC 0 on Berlin's
    Dörpfeldstraße)."""
    turn = np.array([[50.0, 3.0], [53.0, 3.0 + 3.0 * math.tan(0.7)], [55.0, 12.0]])
    graph = LaneGraph(
        {"a_0": _lane("a", 0, [[0.0, 0.0], [60.0, 0.0]]),
         "a_1": _lane("a", 1, [[0.0, 3.0], [50.0, 3.0]]), ":t_0_0": _lane(":t_0", 0, turn)},
        {"a_1": [Connection("x_0", (":t_0_0",))], ":t_0_0": []})
    road = dataclasses.replace(straight_road(lanes=2, length=60.0), graph=graph)
    world = make_world([
        {"id": "ego", "x": 45.3, "y": 0.0, "speed": 8.0, "lane": "a_0"},
        {"id": "car", "x": 48.0, "y": 3.0, "speed": 3.3, "lane": ":t_0_0"}])
    world = dataclasses.replace(world, lane_position=np.array([47.8, 0.5]))
    times = np.array([0.0, 0.5, ALIGN_TIME, 2.0])
    _, yaw = _motion(world, graph).poses(np.array([1]), times)
    assert yaw[0, 0] == pytest.approx(0.0)
    assert 0.3 < yaw[2, 0] < 1.3 and yaw[1, 0] < yaw[2, 0]  # onto the turn
    metrics = build_metrics(["min_ttc"])
    values, _ = metrics.step(make_input(world, road_map=road))
    value, valid = values["min_ttc"]
    assert not valid or value > 0.95


def test_a_car_spanning_a_kinked_lane_joint_comes_onto_its_lane() -> None:
    """An oncoming car (8 m/s west on o_0, 3.2 m left of the victim's lane) has its front
    0.2 m past a joint where its road bends by 23 degrees: its rear is still on the lane
    before, so SUMO's centre lies on the chord, 0.94 m off o_0's line toward the victim, its
    box 22 degrees off the lane. Kept off the line (as a lane change would be), its box swept
    the victim's lane edge: a min TTC of 0.4 s on SUMO's grid6, where both cars kept their
    lanes. It comes onto the line as its rear follows its front over the joint."""
    graph = LaneGraph(
        {"e_0": _lane("e", 0, [[0.0, 0.0], [120.0, 0.0]]),
         "o_0": _lane("o", 0, [[60.0, 3.2], [0.0, 3.2]])},
        {"e_0": [], "o_0": []})
    road = dataclasses.replace(straight_road(lanes=1, length=120.0), graph=graph)
    rear = np.array([60.0, 3.2]) + 4.8 * np.array([math.cos(math.radians(23.0)),
                                                   -math.sin(math.radians(23.0))])
    front = np.array([59.8, 3.2])
    centre, chord = 0.5 * (rear + front), front - rear
    world = make_world([
        {"id": "ego", "x": centre[0] - 5.2, "y": 0.0, "speed": 4.4, "lane": "e_0"},
        {"id": "car", "x": centre[0], "y": centre[1], "yaw": math.atan2(chord[1], chord[0]),
         "speed": 7.75, "lane": "o_0"}])
    world = dataclasses.replace(world, lane_position=np.array([centre[0] - 5.2 + 2.5, 0.2]))
    times = np.array([0.0, 0.2, 0.4, 1.0])
    xy, _ = _motion(world, graph).poses(np.array([1]), times)
    assert xy[0, 0, 1] == pytest.approx(centre[1])  # where SUMO has it now
    assert xy[2, 0, 1] == pytest.approx(3.2) and xy[3, 0, 1] == pytest.approx(3.2)  # on o_0
    metrics = build_metrics(["min_ttc"])
    values, _ = metrics.step(make_input(world, road_map=road))
    value, valid = values["min_ttc"]
    assert not valid or value > 0.95
