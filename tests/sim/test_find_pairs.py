"""``sim.find_pairs``: victim / adversary pairs of a scene's own demand, and their sweep."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sim.find_pairs import Criteria, find_pairs, main, pairs_now
from sim.scenario import load_scenario
from sim.state import WorldState
from sim.sweep_spec import load_sweep
from tests.sim.conftest import write_yaml


def _state(rows: list[tuple[str, str, float, float, str]]) -> WorldState:
    """Vehicles (id, lane id, m along it, m/s, class) at t = 7 s."""
    n = len(rows)
    lanes = tuple(row[1] for row in rows)
    return WorldState(
        step=70, time=7.0, ids=tuple(row[0] for row in rows), xy=np.zeros((n, 2)),
        yaw=np.zeros(n), speed=np.array([row[3] for row in rows]), accel=np.zeros(n),
        length=np.full(n, 5.0), width=np.full(n, 1.8), lane_id=lanes,
        lane_index=np.array([int(lane.rsplit("_", 1)[1]) for lane in lanes]),
        lateral_offset=np.zeros(n), kind=tuple(row[4] for row in rows),
        lane_position=np.array([row[2] for row in rows]))


def test_a_pair_is_a_slower_car_ahead_in_the_lane_beside() -> None:
    state = _state([
        ("v", "e_0", 100.0, 12.0, "passenger"),
        ("left", "e_1", 118.0, 8.0, "passenger"),      # 18 m ahead, 4 m/s slower: a pair
        ("not_yet", "e_1", 125.0, 8.0, "passenger"),   # 25 m: not within 10 m in 3 s
        ("too_far", "e_1", 150.0, 8.0, "passenger"),   # 50 m ahead
        ("as_fast", "e_1", 120.0, 11.5, "passenger"),  # only 0.5 m/s slower
        ("standing", "e_1", 130.0, 0.0, "passenger"),  # a queue the victim passes
        ("bus", "e_1", 115.0, 6.0, "bus"),
        ("same_lane", "e_0", 125.0, 6.0, "passenger"),
        ("internal", ":j_1", 125.0, 6.0, "passenger"),
    ])
    assert set(pairs_now(state, Criteria())) == {("v", "left")}
    pair = pairs_now(state, Criteria())[("v", "left")]
    assert (pair.time, pair.edge, pair.gap, pair.victim_speed) == (7.0, "e", 18.0, 12.0)
    assert set(pairs_now(state, Criteria(relation="ahead"))) == {
        ("v", "same_lane"), ("as_fast", "not_yet")}  # 5 m ahead in its lane, 3.5 m/s slower
    anywhen = set(pairs_now(state, Criteria(meet_within=None)))
    assert anywhen == {("v", "left"), ("v", "not_yet")}  # too_far: beyond the 40 m
    assert ("v", "bus") in pairs_now(state, Criteria(classes=("passenger", "bus")))
    assert ("left", "v") in pairs_now(_state([("v", "e_0", 118.0, 8.0, "passenger"),
                                              ("left", "e_1", 100.0, 12.0, "passenger")]),
                                      Criteria(relation="right"))
    assert pair.case == {"case": "v__left", "victim.vehicle": "v", "victim.depart": 7.0,
                         "adversary.vehicle": "left"}


ROUTES = """\
<routes>
  <vType id="slow_car" maxSpeed="8"/>
  <route id="r" edges="A1B1 B1C1 C1D1"/>
  <vehicle id="slow" type="slow_car" route="r" depart="0" departLane="1" departPos="60"
           departSpeed="8"/>
  <vehicle id="fast" route="r" depart="0" departLane="0" departPos="0" departSpeed="13"/>
  <vehicle id="turner" type="slow_car" depart="0" departLane="1" departPos="45"
           departSpeed="8"><route edges="A1B1 B1B2"/></vehicle>
</routes>
"""
SCENE = """\
name: two_cars
network:
  grid: {x_blocks: 3, y_blocks: 2, lanes: 2, block_length: 400.0, traffic_lights: false}
demand: {route_files: [cars.rou.xml]}
victim: {vehicle: fast, desired_speed: 13.0}
adversary: {vehicle: slow, behaviour: recorded}
attack: {type: ta4tp, target: phantom_cut_in}
"""


@pytest.mark.slow
def test_the_pair_found_in_sumo_and_its_sweep(tmp_path: Path) -> None:
    """SUMO drives a car at 13-14.5 m/s up to one at 8 m/s that departed 60 m ahead in the
    lane to its left: after about 5 s the gap is under 10 m + 3 s of their closing speed
    (the pair's time: the relation held from then on for 2 s); the sweep written takes both
    over then. A car 15 m nearer in that lane meets the victim first, but turns off at the
    next junction: no pair, unless any way will do; nor when the victim's route ends before
    it has driven ``stay`` s."""
    (tmp_path / "cars.rou.xml").write_text(ROUTES)
    path = write_yaml(tmp_path, SCENE)
    [pair], leaving = find_pairs(load_scenario(path), 30.0, Criteria(), 5)
    assert leaving == 0
    assert (pair.victim, pair.adversary) == ("fast", "slow")
    assert 4.0 <= pair.time <= 6.0 and 24.0 <= pair.gap <= 30.0
    # 1200 m of route: the victim has about 1100 m left then, 60 s at 13 m/s but not 100 s
    assert find_pairs(load_scenario(path), 30.0, Criteria(stay=60.0), 5) == ([pair], 0)
    assert find_pairs(load_scenario(path), 30.0, Criteria(stay=100.0), 5) == ([], 1)
    [parting], _ = find_pairs(load_scenario(path), 30.0, Criteria(same_way=False), 5)
    assert (parting.victim, parting.adversary) == ("fast", "turner")
    assert parting.time < pair.time
    sweep_file = tmp_path / "sweeps" / "pairs.yaml"
    sweep_file.parent.mkdir()
    assert main([str(path), "--until", "30", "--sweep", str(sweep_file)]) == 0
    sweep = load_sweep(sweep_file)
    [job] = sweep.jobs
    assert job.key == "two_cars__fast__slow-seed0" and job.pair and job.case == "fast__slow"
    assert job.overrides == {"victim.vehicle": "fast", "victim.depart": pair.time,
                             "adversary.vehicle": "slow"}
    assert "--until 30" in sweep_file.read_text().splitlines()[1]
    assert main([str(path), "--until", "30", "--sweep", str(tmp_path / "no" / "s.yaml")]) == 2


def test_a_sweep_needs_a_scene_that_takes_over_both(tmp_path: Path,
                                                    capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "cars.rou.xml").write_text(ROUTES)
    routed = SCENE.replace("victim: {vehicle: fast, desired_speed: 13.0}",
                           "victim: {route: [A1B1]}")
    path = write_yaml(tmp_path, routed)
    assert main([str(path), "--sweep", str(tmp_path / "s.yaml")]) == 2
    assert "field 'victim': --sweep needs a victim that takes over" in capsys.readouterr().err
    assert not (tmp_path / "s.yaml").exists()
