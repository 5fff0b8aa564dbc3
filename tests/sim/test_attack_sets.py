"""The in-loop attack's own sets: radii from the nominal's progress, the lane corridor."""

from __future__ import annotations

import numpy as np
import pytest
import shapely
import torch

from attacks.constraints import build_constraints, corridor_excess
from sim.adversary import Adversary
from sim.attack_sets import lane_corridor, lane_half_width, state_radius
from sim.scenario import AdversaryConfig


def _adversary(steps: list[float], start: float = 10.0) -> Adversary:
    """Scripted along y = 0 with these 2 Hz step lengths (m), from ``start`` s."""
    x = np.concatenate([[0.0], np.cumsum(steps)])
    adversary = Adversary("adversary", AdversaryConfig(behaviour="waypoints",
                                                       waypoints=((0, 0), (1, 0))))
    adversary.plan(np.stack([x, np.zeros_like(x)], axis=1), start_time=start, heading=0.0)
    return adversary


def test_radii_follow_the_script_and_ignore_what_came_before_it() -> None:
    adversary = _adversary([4.0, 4.0, 4.0, 0.0, 0.0, 0.0])
    radius = state_radius(adversary, 9.5, 6, 0.5, 1.0)  # a tick before the script, 5 in it
    assert radius[0] == 1.0  # before the start: only the step after it counts
    assert radius[1] == 1.0 and radius[2] == 1.0  # 4 m per tick: the whole radius
    assert radius[-1] == 0.0  # standing: not moved at all


def test_the_lane_corridor_keeps_states_near_the_nominal_path_sideways() -> None:
    adversary = _adversary([4.0] * 8)
    lane = lane_corridor(adversary, 10.5, 4, 0.5, 0.7)  # a half width as given
    assert lane.centre[0, 0] == 0.0  # from the script's start, not a tick before it
    assert len(lane.centre) == 1 + 5 * 5  # 10 Hz to a tick after the last state
    nominal = adversary.nominal_at(10.5 + 0.5 * np.arange(4))
    c = build_constraints(torch.as_tensor(nominal[None]), 0.5, None, radius=1.0,
                          corridor=lane.constraint())
    sideways = torch.as_tensor(nominal[None] + [0.0, 0.8])
    along = torch.as_tensor(nominal[None] + [0.8, 0.0])
    assert (corridor_excess(c.corridor, sideways) > 0.09).all()
    assert (corridor_excess(c.corridor, along) <= 0).all()
    args = lane.check_args(np.array([9.5, 10.0, 10.5]))
    assert args["corridor_slack"].tolist() == [[np.inf, 0.7, 0.7]]
    assert isinstance(args["corridors"][0], shapely.LineString)


def test_the_box_keeps_a_margin_from_its_lane_lines() -> None:
    assert lane_half_width(3.2, 1.8) == pytest.approx(0.45)  # 0.7 m of room, 0.25 m kept
    assert lane_half_width(2.5, 2.55) == 0.0  # a bus wider than its lane: not sideways
