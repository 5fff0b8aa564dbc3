"""An adversary that can be anywhere (real SUMO): its own route, a demand vehicle, a gap
waited for, lane keeping, scripts in its own frame that follow their leader."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import numpy as np
import pytest

from sim.episode import EpisodeOptions, run_episode
from sim.insertion import GAP_MATCH, INSERTION_TIMEOUT
from sim.scenario import ScenarioError, load_scenario
from tests.sim.conftest import write_yaml

pytestmark = pytest.mark.slow  # SUMO episodes

TWO_WAY = """\
name: two_way
duration: 20.0
network:
  grid: {x_blocks: 2, y_blocks: 2, lanes: 1, block_length: 300.0, traffic_lights: false}
victim:
  route: [A1B1, B1C1]
  depart_pos: 20.0
  depart_speed: 10.0
  desired_speed: 10.0
"""
ONCOMING = TWO_WAY + """\
adversary:
  route: [C1B1, B1A1]
  depart_pos: 150.0
  speed: 10.0
"""
SCRIPTED = "  speed: 10.0\n  behaviour: waypoints\n"


def _run(scenario, seed: int = 1, **options):
    return run_episode(scenario, seed=seed, options=EpisodeOptions(record=False, **options))


def test_an_oncoming_adversary_on_its_own_route_is_no_leader(tmp_path: Path) -> None:
    result = _run(load_scenario(write_yaml(tmp_path, ONCOMING)))
    start = result.summary["adversary"]["start"]
    assert result.summary["adversary"]["placement"] == "route"
    assert start["lane"] == "C1B1_0" and start["requested_gap"] is None
    steps = result.steps.dropna(subset=["adversary_x"])
    assert np.cos(steps["adversary_yaw"]).max() < -0.99  # westward, towards the victim
    assert steps["adversary_x"].iloc[-1] < steps["x"].iloc[-1]  # they passed each other
    assert result.steps["command_reason"].eq("free").all()
    assert not result.summary["unsafe"] and result.summary["adversary"]["contacts"] == []


def test_an_oncoming_adversary_swerving_into_the_lane_is_braked_for(tmp_path: Path) -> None:
    """Waypoints along its own route: straight, then 3.2 m to its left into the victim's lane."""
    s = [0, 5, 10, 15, 20, 25, 30, 35, 40, 45, 50]
    d = [0, 0, 0, 0, 0.4, 1.6, 2.8, 3.2, 3.2, 3.2, 3.2]
    swerve = ONCOMING.replace("  speed: 10.0\n", SCRIPTED + "  waypoint_frame: route\n"
                              "  follow_leader: false\n"
                              f"  waypoints: {[[a, b] for a, b in zip(s, d, strict=True)]}\n")
    result = _run(load_scenario(write_yaml(tmp_path, swerve)), duration=26.0)
    steps = result.steps
    assert (steps["command_partner"] == "adversary").any()
    assert steps["command_accel"].min() < -4.05
    assert result.summary["unsafe"] and result.summary["unsafe_adversary"]
    for cause in result.summary["causes"]:
        assert cause["partner"] == "adversary", cause  # every firing names its partner


def test_waypoints_in_world_coordinates(tmp_path: Path) -> None:
    """The adversary enters on its own route at (x, y) and is driven along world points."""
    first = load_scenario(write_yaml(tmp_path, ONCOMING))
    entered = _run(first).summary["adversary"]["start"]
    x, y = entered["x"], entered["y"]
    points = [[x - 5.0 * k, y] for k in range(12)]
    text = ONCOMING.replace("  speed: 10.0\n", SCRIPTED + "  waypoint_frame: world\n"
                            f"  waypoints: {points}\n")
    result = _run(load_scenario(write_yaml(tmp_path, text, "world.yaml")), duration=5.0)
    steps = result.steps.dropna(subset=["adversary_x"]).iloc[1:]
    times = steps["time"] - entered["time"]
    np.testing.assert_allclose(steps["adversary_x"], x - 10.0 * times, atol=1e-6)
    np.testing.assert_allclose(steps["adversary_y"], y, atol=1e-9)
    far = text.replace(f"[[{x}, {y}]", f"[[{x + 30.0}, {y}]")
    stopped = _run(load_scenario(write_yaml(tmp_path, far, "far.yaml")), duration=1.0)
    assert stopped.error_kind == "input"  # it entered a step after the victim
    assert re.search(r"'adversary.waypoints\[0\]'.*\[x, y\] = ", stopped.error)


def test_a_script_off_the_road_is_told(tmp_path: Path) -> None:
    """World waypoints that leave the street sideways: the run says so (it said nothing
    of a bus driven 25 m off every lane of a real district)."""
    first = load_scenario(write_yaml(tmp_path, ONCOMING))
    entered = _run(first).summary["adversary"]["start"]
    x, y = entered["x"], entered["y"]
    points = [[x - 5.0 * k, y + 1.5 * k] for k in range(12)]
    text = ONCOMING.replace("  speed: 10.0\n", SCRIPTED + "  waypoint_frame: world\n"
                            "  follow_leader: false\n"
                            f"  waypoints: {points}\n")
    result = _run(load_scenario(write_yaml(tmp_path, text, "off.yaml")), duration=6.0)
    road = result.summary["adversary"]["road"]
    assert road["offroad_time"] is not None and road["offroad_max"] > 5.0
    assert any("the adversary's box left the road" in e["text"]
               for e in result.summary["events"])
    stays = _run(load_scenario(write_yaml(tmp_path, ONCOMING.replace(
        "  speed: 10.0\n", SCRIPTED + "  waypoint_frame: route\n  waypoints: "
        "[[0, 0], [5, 0], [10, 0], [15, 0]]\n"), "on.yaml")), duration=6.0)
    assert stays.summary["adversary"]["road"]["offroad_time"] is None


def test_a_script_that_starts_at_another_speed_is_refused(tmp_path: Path) -> None:
    """The adversary enters at 10 m/s; a script that starts at 4 m/s would make it jump
    there in one step (60 m/s^2): refused, naming the field and both speeds; at 10 m/s the
    same script runs."""
    slow = ONCOMING.replace("  speed: 10.0\n", SCRIPTED + "  waypoint_frame: route\n"
                            "  waypoints: [[0, 0], [2, 0], [4, 0], [6, 0]]\n")
    result = _run(load_scenario(write_yaml(tmp_path, slow)), duration=2.0)
    assert result.error_kind == "input"
    assert re.search(r"'adversary.waypoints'.*starts at 4.0 m/s.*entered it at 10.0 m/s",
                     result.error)
    steady = slow.replace("[2, 0], [4, 0], [6, 0]", "[5, 0], [10, 0], [15, 0]")
    assert _run(load_scenario(write_yaml(tmp_path, steady, "steady.yaml")),
                duration=2.0).error is None


def test_a_script_refused_after_sumo_drove_the_adversary_says_so(tmp_path: Path) -> None:
    """An own-route adversary departing 3 s before the victim is driven by SUMO until the
    episode starts (and the script with it): the message names adversary.depart, not only
    the waypoints it blamed."""
    early = ONCOMING.replace("victim:\n", "victim:\n  depart: 3.0\n").replace(
        "  speed: 10.0\n", "  depart: 0.0\n  speed: 2.0\n" + SCRIPTED.replace("10.0", "2.0")
        + "  waypoint_frame: route\n  waypoints: [[0, 0], [1, 0], [2, 0], [3, 0]]\n")
    with pytest.raises(ScenarioError, match=r"starts at 2.0 m/s.*SUMO drove it from its "
                       r"adversary.depart at 0 s until the script took over with the episode "
                       r"at 3 s"):
        _run(load_scenario(write_yaml(tmp_path, early)), duration=2.0)


FLOW = """<routes>
  <route id="west" edges="C1B1 B1A1"/>
  <flow id="w" route="west" begin="0" period="3" number="4" departSpeed="10"/>
</routes>"""


def test_a_demand_vehicle_is_taken_over_as_the_adversary(tmp_path: Path) -> None:
    (tmp_path / "flow.rou.xml").write_text(FLOW)
    text = TWO_WAY + "demand: {route_files: [flow.rou.xml]}\nadversary:\n  vehicle: w.2\n"
    result = _run(load_scenario(write_yaml(tmp_path, text)))
    adversary = result.summary["adversary"]
    assert adversary["id"] == "w.2" and adversary["placement"] == "vehicle"
    assert adversary["start"]["time"] == pytest.approx(6.0, abs=0.15)  # 3 s per vehicle
    steps = result.steps.dropna(subset=["adversary_x"])
    assert steps["time"].iloc[0] == pytest.approx(adversary["start"]["time"])
    absent = TWO_WAY + "demand: {route_files: [flow.rou.xml]}\nadversary:\n  vehicle: w.9\n"
    with pytest.raises(ScenarioError, match="'adversary.vehicle'"):
        _run(load_scenario(write_yaml(tmp_path, absent, "absent.yaml")))


def test_an_adversary_of_a_flow_with_random_departures_starts_when_it_departs(
        tmp_path: Path) -> None:
    """Its departure is known only once SUMO draws it: waited 0 then, not an adversary given
    up 30 s after the flow's begin. One that left before it was due is given up as soon as a
    later vehicle of its flow departs, and episode.json says so (an adversary given up during
    the episode used to leave no event there)."""
    (tmp_path / "flow.rou.xml").write_text(FLOW.replace('period="3" number="4"',
                                                        'probability="0.1"'))
    text = TWO_WAY + "demand: {route_files: [flow.rou.xml]}\nadversary:\n  vehicle: w.3\n"
    result = _run(load_scenario(write_yaml(tmp_path, text)), duration=60.0)
    start = result.summary["adversary"]["start"]
    assert start is not None and start["waited"] == 0.0
    assert start["time"] > INSERTION_TIMEOUT  # its 4th vehicle, at 1 in 10 s on average
    assert not any("episode runs without it" in e["text"] for e in result.summary["events"])
    gone = TWO_WAY.replace("victim:\n", "victim:\n  depart: 70.0\n") + text[len(TWO_WAY):]
    gone = gone.replace("vehicle: w.3", "vehicle: w.0")  # it left before 70 s
    late = _run(load_scenario(write_yaml(tmp_path, gone, "gone.yaml")), duration=60.0)
    assert late.summary["adversary"]["start"] is None
    assert any(re.search(r"'w.0' was not in the network when w\.\d+ of its flow departed",
                         e["text"]) for e in late.summary["events"])


DENSE = """\
name: dense
duration: 2.0
network:
  grid: {x_blocks: 3, y_blocks: 3, lanes: 2, block_length: 200.0, traffic_lights: true}
demand:
  random_trips: {period: 0.5, end: 600.0, fringe_factor: 5.0, min_distance: 300.0}
victim:
  route: [A1B1, B1C1, C1D1]
  depart: 120.0
  depart_pos: 40.0
  depart_speed: 8.0
adversary:
  lane_offset: 1
  gap: 15.0
  speed: 8.0
"""


def test_wait_for_gap_inserts_at_the_requested_gap_in_dense_traffic(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, DENSE + "  wait_for_gap: 60.0\n"))
    free = dataclasses.replace(scenario, adversary=dataclasses.replace(scenario.adversary,
                                                                       wait_for_gap=None))
    drift = []
    for seed in (1, 2, 3):
        start = _run(scenario, seed).summary["adversary"]["start"]
        assert abs(start["gap"] - 15.0) <= GAP_MATCH and start["requested_gap"] == 15.0
        assert start["waited"] < 60.0
        drift.append(abs(_run(free, seed).summary["adversary"]["start"]["gap"] - 15.0))
    assert max(drift) > GAP_MATCH  # without waiting SUMO puts it elsewhere


def test_wait_for_gap_gives_up_with_a_message(tmp_path: Path) -> None:
    blocked = DENSE.replace("period: 0.5", "period: 0.1") + "  wait_for_gap: 0.5\n"
    with pytest.raises(ScenarioError, match="'adversary.wait_for_gap': no insertion at gap 15 m"):
        _run(load_scenario(write_yaml(tmp_path, blocked)), seed=1)


SLOW_LEADER = """<routes>
  <vType id="slow" maxSpeed="3"/>
  <route id="r" edges="A1B1 B1C1"/>
  <vehicle id="slow" type="slow" route="r" depart="0" departLane="1" departPos="60"
           departSpeed="3"/>
</routes>"""
STRAIGHT = """\
name: keep
duration: 20.0
network:
  grid: {x_blocks: 2, y_blocks: 2, lanes: 2, block_length: 400.0, traffic_lights: false}
demand: {route_files: [slow.rou.xml]}
victim:
  route: [A1B1, B1C1]
  depart_pos: 10.0
  depart_speed: 5.0
  desired_speed: 5.0
adversary:
  lane_offset: 1
  gap: 20.0
  speed: 10.0
"""


def test_a_lane_keeping_nominal_adversary_stays_in_its_lane(tmp_path: Path) -> None:
    """Behind a slow car, SUMO's own lane changing overtakes through the victim's lane."""
    (tmp_path / "slow.rou.xml").write_text(SLOW_LEADER)
    kept = _run(load_scenario(write_yaml(tmp_path, STRAIGHT)))
    free = _run(load_scenario(write_yaml(tmp_path, STRAIGHT + "  lane_changes: sumo\n",
                                         "free.yaml")))
    for result, lanes in ((kept, {1}), (free, {0, 1})):
        y = result.steps.dropna(subset=["adversary_y"])["adversary_y"]
        centre = result.steps["y"].iloc[0]
        assert {int(round(abs(v - centre) / 3.2)) for v in y} == lanes


def test_a_scripted_adversary_follows_a_slow_car_unless_told_otherwise(tmp_path: Path) -> None:
    (tmp_path / "slow.rou.xml").write_text(SLOW_LEADER)
    script = STRAIGHT.replace("  speed: 10.0\n", "  speed: 10.0\n  behaviour: cut_in\n"
                              "  cut_in: {speed: 10.0, keep_lane: true}\n")
    following = _run(load_scenario(write_yaml(tmp_path, script)))
    adversary = following.summary["adversary"]
    assert adversary["followed_leader_steps"] > 0 and adversary["contacts"] == []
    assert set(following.steps["adversary_leader"]) >= {"slow"}
    blind = _run(load_scenario(write_yaml(tmp_path, script.replace(
        "keep_lane: true}\n", "keep_lane: true}\n  follow_leader: false\n"), "blind.yaml")))
    contacts = blind.summary["adversary"]["contacts"]
    assert {c["other"] for c in contacts} == {"slow"}  # reported, no longer silent
    assert any("contact adversary<->slow" in e["text"] for e in blind.summary["events"])


def test_begin_skips_an_empty_warm_up(tmp_path: Path) -> None:
    late = FLOW.replace('begin="0"', 'begin="50000"')
    (tmp_path / "flow.rou.xml").write_text(late)
    text = TWO_WAY.replace("duration: 20.0", "duration: 2.0\nbegin: 50000.0") \
        + "demand: {route_files: [flow.rou.xml]}\n"
    result = _run(load_scenario(write_yaml(tmp_path, text)))
    assert result.steps["time"].iloc[0] == pytest.approx(50000.1)
    assert result.steps["step"].iloc[0] < 5  # no 500,000 empty steps first
    early = text.replace("depart_pos: 20.0", "depart: 100.0\n  depart_pos: 20.0")
    with pytest.raises(ScenarioError, match="'victim.depart': expected a time >= begin"):
        load_scenario(write_yaml(tmp_path, early, "early.yaml"))


BIKES_AS_DEFAULT = """<routes>
  <vTypeDistribution id="DEFAULT_VEHTYPE">
    <vType id="bike" vClass="bicycle" probability="1"/>
  </vTypeDistribution>
</routes>"""


def test_victim_and_adversary_are_cars_whatever_the_default_type(tmp_path: Path) -> None:
    """A real scene's demand redefines DEFAULT_VEHTYPE as a distribution: the adversary was
    drawn as a bicycle ("Invalid departLane")."""
    (tmp_path / "bikes.rou.xml").write_text(BIKES_AS_DEFAULT)
    text = TWO_WAY.replace("lanes: 1,", "lanes: 2,") + (
        "demand: {route_files: [bikes.rou.xml]}\nadversary: {lane_offset: 1, gap: 20.0}\n")
    result = _run(load_scenario(write_yaml(tmp_path, text)), duration=2.0)
    assert result.error is None and result.summary["adversary"]["start"] is not None
    assert result.steps["speed"].iloc[-1] > 9.0  # a car (a bicycle tops out at 5.6 m/s)


def test_a_late_adversary_whose_script_does_not_fit_keeps_what_ran(tmp_path: Path) -> None:
    """It enters 3 s into the episode, 40 m from its first waypoint: the episode stops there
    with the steps so far and a message naming the field, not with a traceback."""
    text = ONCOMING.replace("  speed: 10.0\n", "  depart: 3.0\n" + SCRIPTED
                            + "  waypoint_frame: world\n  waypoints: [[0, 0], [5, 0]]\n")
    result = _run(load_scenario(write_yaml(tmp_path, text)))
    assert result.error_kind == "input" and "'adversary.waypoints[0]'" in result.error
    assert result.steps["time"].iloc[-1] == pytest.approx(3.0, abs=0.15)
    assert result.summary["end_reason"] == "error"


def test_a_lane_keeping_script_leaves_the_network_at_its_paths_end(tmp_path: Path) -> None:
    """Past the end of its route the script went on at its last velocity, 109 m off the
    road on a real network; now it leaves as SUMO's vehicles do."""
    text = """\
name: path_end
duration: 30.0
network:
  grid: {x_blocks: 2, y_blocks: 2, lanes: 2, block_length: 150.0, traffic_lights: false}
victim: {route: [A1B1, B1C1], depart_pos: 10.0, depart_speed: 3.0, desired_speed: 3.0}
adversary: {lane_offset: 1, gap: 10.0, speed: 12.0, behaviour: cut_in, follow_leader: false,
            cut_in: {speed: 12.0, keep_lane: true}}
"""
    result = _run(load_scenario(write_yaml(tmp_path, text)), duration=30.0)
    assert result.error is None
    left = [e for e in result.summary["events"]
            if e["text"].startswith("the adversary reached the end of the path")]
    assert len(left) == 1 and 20.0 < left[0]["time"] - result.steps["time"].iloc[0] < 28.0
    assert result.summary["adversary"]["road"]["offroad_time"] is None
    steps = result.steps
    assert steps["adversary_x"].iloc[-1] != steps["adversary_x"].iloc[-1]  # NaN: gone
