"""Projections along the direction of motion, not SUMO's lane-shape angle."""

from __future__ import annotations

import numpy as np

from sim.metrics import build_metrics
from sim.metrics.motion import MotionHeadings
from tests.sim.test_metrics_worlds import make_input, make_world


def test_the_heading_is_the_direction_of_recent_motion() -> None:
    motion = MotionHeadings(dt=0.1)
    for k in range(6):  # east at 10 m/s, SUMO's angle swinging 30 degrees on a kink
        world = make_world([{"id": "a", "x": 1.0 * k, "y": 0.0, "yaw": 0.5 * (k % 2),
                             "speed": 10.0}])
        heading = motion.update(world, np.array([0]))
    assert heading[0] == np.arctan2(0.0, 5.0)
    standing = MotionHeadings(dt=0.1).update(
        make_world([{"id": "a", "x": 0.0, "y": 0.0, "yaw": 0.3, "speed": 0.0}]), np.array([0]))
    assert standing[0] == 0.3  # no motion: SUMO's angle


def test_a_kinked_angle_alongside_gives_no_short_ttc() -> None:
    """Two cars side by side in their lanes; the neighbour's SUMO angle points 25 degrees
    into the victim's lane on a drawn kink for a few steps (a real intersection): projected
    along that angle it 'hits' the victim within 0.5 s."""
    metrics = build_metrics(["min_ttc"])
    values = []
    for k in range(8):
        yaw = 0.44 if k >= 5 else 0.0
        world = make_world(step=k, vehicles=[
            {"id": "ego", "x": 1.0 * k, "y": 0.0, "speed": 10.0},
            {"id": "next", "x": 1.0 * k + 2.0, "y": -3.2, "yaw": yaw, "speed": 10.0,
             "lane": "e_1"},
        ])
        (value, valid), = metrics.step(make_input(world))[0].values()
        values.append(value if valid else np.inf)
    assert min(values) > 3.0
