"""The closed loop on a real network nobody here drew: the Ingolstadt research intersection
that ships with SUMO (``scenarios/ingolstadt_fkk``: sidewalks, bike lanes, a signal, lane
shapes that jog where they are joined), with its own demand (a vehicle-type distribution
of cars, buses, trucks and bicycles that replaces SUMO's default type)."""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest

from sim.episode import EpisodeOptions, run_episode
from sim.metrics.verdict import UNSAFE_METRICS
from sim.scenario import load_scenario
from sim.victim import Victim
from tests.sim.conftest import SCENARIOS

pytestmark = pytest.mark.slow  # SUMO episodes


def _intersection(adversary: bool = False):
    scenario = load_scenario(SCENARIOS / "ingolstadt_intersection.yaml")
    return scenario if adversary else dataclasses.replace(scenario, adversary=None)


def test_the_path_behind_is_the_lane_driven_and_leaders_keep_their_speed(
        monkeypatch: pytest.MonkeyPatch) -> None:
    seen: list[tuple[np.ndarray, np.ndarray, list]] = []
    command, obstacles = Victim.command, Victim.obstacles

    def recording_obstacles(self, world, path, s_me, red_light):
        found = obstacles(self, world, path, s_me, red_light)
        seen[-1][2].extend((o, world) for o in found if o.kind == "leader")
        return found

    def recording_command(self, world, path, road):
        me = world.index(self.id)
        seen.append((world.xy[me].copy(), path.points, []))
        return command(self, world, path, road)

    monkeypatch.setattr(Victim, "obstacles", recording_obstacles)
    monkeypatch.setattr(Victim, "command", recording_command)
    result = run_episode(_intersection(), seed=1, options=EpisodeOptions(record=False))
    assert result.error is None
    driven = np.array([xy for xy, _, _ in seen])
    # the path runs through where the victim was 2 s ago (its own lane, not a neighbour's)
    for k in range(20, len(seen), 10):
        _, points, _ = seen[k]
        past = driven[k - 20]
        a, b = points[:-1], points[1:]
        t = np.clip(((past - a) * (b - a)).sum(1) / np.maximum(((b - a) ** 2).sum(1), 1e-9),
                    0, 1)
        assert np.min(np.linalg.norm(a + t[:, None] * (b - a) - past, axis=1)) < 0.6
    # a leader travelling the victim's way moves along the path at SUMO's speed, also where
    # the lane shapes join and jog (a stub 90 degrees off made one a standing obstacle)
    errors = []
    for _, _, found in seen:
        for obstacle, world in found:
            i, me = world.index(obstacle.partner), world.index("victim")
            if world.speed[i] > 1.0 and np.cos(world.yaw[i] - world.yaw[me]) > 0.9:
                errors.append(abs(obstacle.speed - world.speed[i]))
    assert len(errors) > 50 and max(errors) < 0.5
    # the jog is no reason for a false alarm
    assert not result.summary["unsafe"], result.summary["causes"]


def test_every_unsafe_firing_names_its_partner() -> None:
    scenes = [_intersection(adversary=True)]
    scenes += [load_scenario(SCENARIOS / name) for name in ("cut_in.yaml", "bologna_acosta.yaml")]
    causes = []
    for scenario in scenes:
        result = run_episode(scenario, seed=2, options=EpisodeOptions(record=False))
        causes += [c for c in result.summary["causes"] if c["metric"] in UNSAFE_METRICS]
    assert causes  # the cut-in is a real hazard
    for cause in causes:
        assert cause["partner"], cause
