"""Closed-loop episodes on real SUMO: shipped scenes, scripted cut-in, sideswipe."""

from __future__ import annotations

import dataclasses
import json
import subprocess
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import torch

import predictors
import predictors.registry
import sim.episode as sim_episode
from predictors.baselines import ConstantVelocity
from sim.episode import (
    EpisodeOptions,
    run_episode,
)
from sim.run import write_outputs
from sim.scenario import PredictorConfig, ScenarioError, load_scenario
from tests.sim.conftest import MINIMAL, SCENARIOS, write_yaml

pytestmark = pytest.mark.slow  # SUMO episodes

SIDESWIPE = """\
name: sideswipe
duration: 5.0
network:
  grid: {x_blocks: 2, y_blocks: 2, lanes: 2, block_length: 300.0, traffic_lights: false}
victim:
  route: [A1B1, B1C1]
  depart_pos: 20.0
  depart_speed: 10.0
  desired_speed: 10.0
adversary:
  lane_offset: 1
  gap: 0.0
  speed: 10.0
  behaviour: waypoints
  # beside the victim, drifting to 1.2 m left of the victim's lane centre: the adversary's
  # centre stays in its own lane (the boundary is at 1.6 m) while the boxes overlap
  waypoints: [[0, 3.2], [5, 3.2], [10, 3.2], [15, 2.6], [20, 1.9], [25, 1.2], [30, 1.2],
              [35, 1.2], [40, 1.2], [45, 1.2], [50, 1.2], [55, 1.2], [60, 1.2]]
"""


@pytest.mark.parametrize(("name", "seconds"), [("urban_grid", 3.0), ("bologna_acosta", 2.0),
                                               ("cut_in", 3.0), ("ingolstadt_intersection", 2.0)])
def test_shipped_scenarios_run_a_short_episode(name: str, seconds: float) -> None:
    scenario = load_scenario(SCENARIOS / f"{name}.yaml")
    result = run_episode(scenario, seed=1, options=EpisodeOptions(duration=seconds,
                                                                  record=False))
    assert result.error is None
    assert len(result.steps) == round(seconds / scenario.step_length) + 1
    assert result.summary["end_reason"] == "duration"
    assert np.isfinite(result.steps[["x", "y", "speed", "command_accel"]].to_numpy()).all()
    assert {"collision", "hard_braking", "min_ttc"} <= set(result.summary["metrics"])
    assert "unsafe" in result.summary
    assert result.summary["adversary_start_gap"] == pytest.approx(scenario.adversary.gap, abs=1.0)


def _cut_in(keep_lane: bool):
    scenario = load_scenario(SCENARIOS / "cut_in.yaml")
    cut = dataclasses.replace(scenario.adversary.cut_in, keep_lane=keep_lane)
    scenario = dataclasses.replace(
        scenario, adversary=dataclasses.replace(scenario.adversary, cut_in=cut))
    return run_episode(scenario, seed=1, options=EpisodeOptions(duration=6.0, record=False))


def test_scripted_cut_in_makes_the_victim_brake_hard() -> None:
    result = _cut_in(keep_lane=False)
    assert "hard_braking" in result.summary["fired"]
    assert result.steps["command_accel"].min() < -4.05
    cause = result.summary["metrics"]["hard_braking"]["first_cause"]
    assert cause["partner"] == "adversary" and cause["command_partner"] == "adversary"
    assert result.summary["unsafe_adversary"]
    assert "hard_braking" in result.summary["unsafe_adversary_metrics"]
    assert "adversary" in set(",".join(result.steps["intruders"]).split(","))
    assert not result.summary["metrics"]["collision"]["fired"]
    # the adversary ends in the victim's lane: same lateral position
    last = result.steps.iloc[-1]
    assert last["adversary_y"] == pytest.approx(last["y"], abs=0.05)


def test_a_cut_in_at_the_victims_own_speed_is_answered_calmly() -> None:
    """10 m ahead (bumper to bumper) at the victim's 10 m/s: nothing closes in. IDM braked
    at -7.3 m/s^2 for it (UNSAFE); the ACC law brakes about comfortably."""
    scenario = load_scenario(SCENARIOS / "cut_in.yaml")
    cut = dataclasses.replace(scenario.adversary.cut_in, speed=10.0)
    adversary = dataclasses.replace(scenario.adversary, gap=15.0, speed=10.0, cut_in=cut)
    result = run_episode(dataclasses.replace(scenario, adversary=adversary), seed=1,
                         options=EpisodeOptions(duration=6.0, record=False))
    assert "adversary" in set(",".join(result.steps["intruders"]).split(","))
    assert result.steps["command_reason"].isin(["intruder", "leader"]).any()
    assert result.steps["hard_braking"].min() > -3.0
    assert not result.summary["unsafe"]


def test_adversary_kept_in_its_lane_fires_nothing() -> None:
    result = _cut_in(keep_lane=True)
    assert result.summary["fired"] == []
    assert not result.summary["unsafe"]
    assert result.steps["command_reason"].eq("free").all()


def test_adversary_kinematics_are_those_of_its_smooth_trajectory() -> None:
    steps = _cut_in(keep_lane=False).steps
    chord = np.hypot(np.diff(steps["adversary_x"]), np.diff(steps["adversary_y"])) / 0.1
    # row 0 is where SUMO inserted it; the first placement moves it onto its script
    assert abs(chord[0] - steps["adversary_speed"].iloc[1]) * 0.1 < 0.5  # m, a small jump
    np.testing.assert_allclose(steps["adversary_speed"].iloc[2:], chord[1:], atol=0.1)
    assert steps["adversary_accel"].abs().max() < 3.0  # no spikes from re-mapping


def test_sideswipe_across_lanes_is_a_collision_of_our_boxes(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, SIDESWIPE))
    result = run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
    collision = result.summary["metrics"]["collision"]
    assert collision["fired"]
    assert result.summary["unsafe"]
    hit = result.steps[result.steps["collision"] > 0].iloc[0]
    assert abs(hit["adversary_y"] - hit["y"]) > 1.5  # centres still in different lanes
    assert "sumo_collisions" in result.summary  # SUMO's own list, reported beside ours


def test_episode_ends_when_the_victim_leaves_the_network(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, MINIMAL + "duration: 120.0\n"))
    result = run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
    assert result.summary["end_reason"] == "victim left the network"
    assert result.error is None
    assert 20.0 < result.steps["time"].iloc[-1] < 120.0
    assert result.steps["x"].iloc[-1] > 350.0


def test_scripted_cut_in_causes_no_sumo_warning(tmp_path: Path) -> None:
    scenario = load_scenario(SCENARIOS / "cut_in.yaml")
    run_episode(scenario, seed=1, options=EpisodeOptions(out_dir=tmp_path, record=False))
    log = (tmp_path / "sumo.log").read_text()
    assert "Simulation ended" in log
    assert "Warning" not in log.replace("does not supply vehicle parameter", "")
    assert "emergency" not in log.lower()


TAKE_OVER = """\
name: take_over
duration: 3.0
network:
  grid: {x_blocks: 3, y_blocks: 3, lanes: 2, block_length: 200.0, traffic_lights: true}
demand:
  random_trips: {period: 1.0, end: 100.0}
victim:
  vehicle: "12"
  depart: 5.0
"""


def test_victim_can_be_a_vehicle_of_the_demand(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, TAKE_OVER))
    result = run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
    assert result.error is None and result.summary["victim_id"] == "12"
    assert result.steps["time"].iloc[0] == pytest.approx(12.0, abs=0.15)  # one trip per period
    assert len(result.steps) == 31


FLOW_ROUTES = """<routes>
  <route id="r" edges="A0B0 B0C0"/>
  <flow id="f" route="r" begin="0" period="2" number="5" departSpeed="8"/>
</routes>"""


def _flow_scene(tmp_path: Path, block_length: float, victim: str, extra: str = "",
                routes: str = FLOW_ROUTES):
    """A 2x2 grid whose only traffic is a flow: ``routes``, by default flow ``f`` (one car
    every 2 s from 0 s)."""
    (tmp_path / "flow.rou.xml").write_text(routes)
    return load_scenario(write_yaml(tmp_path, f"""\
name: flow_take_over
duration: 1.0
network:
  grid: {{x_blocks: 2, y_blocks: 2, lanes: 2, block_length: {block_length},
         traffic_lights: false}}
demand: {{route_files: [flow.rou.xml]}}
victim: {victim}
{extra}"""))


def test_a_vehicle_of_a_flow_can_be_taken_over(tmp_path: Path) -> None:
    scenario = _flow_scene(tmp_path, 300.0, "{vehicle: f.3}")
    result = run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
    assert result.summary["victim_id"] == "f.3"
    assert result.steps["time"].iloc[0] == pytest.approx(6.0, abs=0.15)


RANDOM_FLOW_ROUTES = """<routes>
  <route id="r" edges="A0B0 B0C0"/>
  <flow id="p" route="r" begin="0" end="600" probability="0.2" departSpeed="8"/>
</routes>"""


def test_a_vehicle_of_a_flow_with_random_departures_is_taken_over_when_it_departs(
        tmp_path: Path) -> None:
    """SUMO's own scenes (its game folder's corridor and grid6) draw departures at random
    (``probability``, ``period="exp(...)"``): such a vehicle was refused (exit 2)."""
    scenario = _flow_scene(tmp_path, 300.0, "{vehicle: p.4}", routes=RANDOM_FLOW_ROUTES)
    first = run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
    start = first.summary["victim_start"]
    assert first.summary["victim_id"] == "p.4" and first.error is None
    assert start["waited"] < 0.15 < start["entered"]  # found at its (random) departure
    again = run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
    assert again.summary["victim_start"] == start  # the same seed, the same draw
    late = _flow_scene(tmp_path, 300.0, "{vehicle: p.0, depart: 200.0}",
                       routes=RANDOM_FLOW_ROUTES)
    with pytest.raises(ScenarioError, match=r"'victim.vehicle': 'p.0', of flow 'p' whose "
                                            r"departures are random, is not in the network "
                                            r"at .* and p\.\d+ departed"):
        run_episode(late, seed=1, options=EpisodeOptions(record=False))


def test_a_vehicle_taken_over_inside_a_junction_gets_no_adversary(tmp_path: Path) -> None:
    """A junction's lanes are not the route edge's: the adversary's lane, position and speed
    limit were read from the junction (a valid speed was refused)."""
    scenario = _flow_scene(tmp_path, 100.0, "{vehicle: f.0, depart: 7.0}",
                           "adversary: {gap: 10.0}\n")
    with pytest.raises(ScenarioError, match="'victim.depart': the taken-over vehicle 'f.0' is "
                                            "inside a junction"):
        run_episode(scenario, seed=0)


def test_adversary_off_the_taken_over_vehicles_lane_is_a_scenario_error(tmp_path: Path) -> None:
    behind = TAKE_OVER + "adversary:\n  gap: -500.0\n"  # SUMO would read it from the lane's end
    scenario = load_scenario(write_yaml(tmp_path, behind))
    with pytest.raises(ScenarioError, match="'adversary.gap': the taken-over vehicle '12'"):
        run_episode(scenario, seed=1)


def test_unknown_demand_vehicle_is_a_scenario_error(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, TAKE_OVER.replace('"12"', "nobody")))
    with pytest.raises(ScenarioError, match="'victim.vehicle'"):
        run_episode(scenario, seed=1)


SHORT_EDGE = """\
name: short_edge
duration: 2.0
network:
  grid: {x_blocks: 2, y_blocks: 2, lanes: 2, block_length: 100.0, traffic_lights: false}
victim:
  route: [A0B0]
  depart_pos: 10.0
adversary:
  gap: 120.0
"""


@pytest.mark.parametrize(("old", "new", "field"), [
    ("gap: 120.0", "gap: 120.0", "'adversary.gap'"),
    ("gap: 120.0", "gap: -20.0", "'adversary.gap'"),
    ("depart_pos: 10.0", "depart_pos: 95.0", "'victim.depart_pos'"),
])
def test_insertion_beyond_the_first_edge_is_a_scenario_error(tmp_path: Path, old, new,
                                                             field) -> None:
    scenario = load_scenario(write_yaml(tmp_path, SHORT_EDGE.replace(old, new)))
    with pytest.raises(ScenarioError, match=f"{field}.*not on the first route edge 'A0B0'"):
        run_episode(scenario, seed=1)


@pytest.mark.parametrize(("field", "text"), [
    ("victim.depart_speed", "depart_pos: 10.0\n  depart_speed: 30.0"),
    ("adversary.speed", "depart_pos: 10.0\nadversary:\n  gap: 30.0\n  speed: 40.0"),
])
def test_a_departure_above_the_speed_limit_is_a_scenario_error(tmp_path: Path, field,
                                                               text) -> None:
    """SUMO raised the speed factor to match and the victim braked at once: a false UNSAFE."""
    fast = SHORT_EDGE.replace("depart_pos: 10.0\nadversary:\n  gap: 120.0", text)
    scenario = load_scenario(write_yaml(tmp_path, fast))
    with pytest.raises(ScenarioError, match=f"'{field}': .* m/s is above the speed limit of lane "
                                            "[01] of the first route edge 'A0B0' \\(13.89 m/s\\)"):
        run_episode(scenario, seed=1)


def test_a_taken_over_vehicles_adversary_above_the_speed_limit(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, TAKE_OVER + "adversary:\n  speed: 20.0\n"))
    with pytest.raises(ScenarioError, match="'adversary.speed': 20 m/s is above the speed limit "
                                            "of lane [01] of the taken-over vehicle's edge"):
        run_episode(scenario, seed=1)


def test_a_route_whose_edges_do_not_connect_is_a_scenario_error(tmp_path: Path) -> None:
    broken = SHORT_EDGE.replace("route: [A0B0]", "route: [A0B0, A1B1]").replace("120.0", "30.0")
    scenario = load_scenario(write_yaml(tmp_path, broken))
    with pytest.raises(ScenarioError, match="'victim.route\\[1\\]': 'A1B1' does not follow"):
        run_episode(scenario, seed=1)


def test_a_first_waypoint_away_from_the_insertion_is_a_scenario_error(tmp_path: Path) -> None:
    """The adversary was inserted at gap/lane_offset and moved to waypoint 0 in one step
    (52 m through the victim's lane): a fake UNSAFE with exit 0."""
    text = SHORT_EDGE.replace("block_length: 100.0", "block_length: 300.0").replace(
        "gap: 120.0", "gap: 60.0\n  lane_offset: 1\n  behaviour: waypoints\n"
                      "  waypoints: WAYPOINTS")
    far = load_scenario(write_yaml(tmp_path, text.replace("WAYPOINTS", "[[7, 0], [11, 0]]")))
    with pytest.raises(ScenarioError, match=r"'adversary.waypoints\[0\]': \[7, 0\] is 5\d\.\d m "
                                            r"from where the adversary entered, \[s, d\] = "
                                            r"\[60\.0, 3\.\d\]"):
        run_episode(far, seed=1)
    near = load_scenario(write_yaml(tmp_path, text.replace("WAYPOINTS", "[[60, 3.2], [65, 3.2]]")))
    assert run_episode(near, seed=1, options=EpisodeOptions(record=False)).error is None


def test_the_start_gap_check_allows_one_step_of_relative_motion(tmp_path: Path) -> None:
    """A 25 m/s victim and a standing adversary drift 2.5 m apart in the one step before both
    are on the road: that is no delayed insertion."""
    text = """\
name: highway_stop
duration: 1.0
network:
  grid: {x_blocks: 2, y_blocks: 2, lanes: 2, block_length: 750.0, traffic_lights: false,
         speed: 30.0}
victim: {route: [A0B0], depart_pos: 20.0, depart_speed: 25.0, desired_speed: 25.0}
adversary: {lane_offset: 0, gap: 150.0, speed: 0.0, behaviour: cut_in,
            cut_in: {keep_lane: true, speed: 0.0}}
"""
    result = run_episode(load_scenario(write_yaml(tmp_path, text)), seed=1,
                         options=EpisodeOptions(record=False))
    assert result.error is None and result.summary["adversary_start_gap"] == pytest.approx(
        147.5, abs=0.3)


def test_on_a_left_hand_network_the_cut_in_starts_where_the_adversary_is(tmp_path: Path) -> None:
    """Lane 1 is the victim's right in left-hand traffic; the cut-in assumed left and moved the
    adversary 6.4 m sideways in one step, off the carriageway."""
    net = tmp_path / "lefthand.net.xml"
    subprocess.run(["netgenerate", "--grid", "--grid.x-number", "3", "--grid.y-number", "3",
                    "--grid.length", "300", "-L", "2", "--no-turnarounds", "true",
                    "--tls.guess", "false", "--lefthand", "-o", str(net)],
                   check=True, capture_output=True)
    text = f"""\
name: lefthand_cut_in
duration: 6.0
network: {{net_file: {net.as_posix()}}}
victim: {{route: [A1B1, B1C1], depart_pos: 20.0, depart_speed: 8.0, desired_speed: 8.0}}
adversary: {{lane_offset: 1, gap: 12.0, speed: 7.0, behaviour: cut_in,
            cut_in: {{start: 1.0, duration: 2.0, speed: 7.0}}}}
"""
    result = run_episode(load_scenario(write_yaml(tmp_path, text)), seed=1,
                         options=EpisodeOptions(record=False))
    steps = result.steps
    lateral = steps["adversary_y"].to_numpy() - steps["y"].to_numpy()  # the road runs along x
    assert np.abs(np.diff(lateral)).max() < 0.3  # no sideways jump, ever
    assert abs(lateral[0]) > 2.5 and abs(lateral[-1]) < 0.3  # from its lane into the victim's


@pytest.mark.parametrize(("duration", "rows"), [(0.05, 2), (0.25, 4), (0.3, 4)])
def test_the_duration_is_rounded_up_to_whole_steps(tmp_path: Path, duration: float,
                                                   rows: int) -> None:
    """0.25 s simulated 0.2 s and 0.05 s simulated nothing (one row), both with exit 0."""
    scenario = load_scenario(write_yaml(tmp_path, SHORT_EDGE.replace("gap: 120.0", "gap: 30.0")))
    result = run_episode(scenario, seed=1,
                         options=EpisodeOptions(duration=duration, record=False))
    assert len(result.steps) == rows  # the start and every 0.1 s step after it


def test_insertion_on_the_first_edge_runs(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, SHORT_EDGE.replace("gap: 120.0", "gap: 30.0")))
    result = run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
    assert result.error is None and result.summary["adversary_start_gap"] == pytest.approx(
        30.0, abs=0.5)


TURN = """\
name: turn
duration: 30.0
network:
  grid: {x_blocks: 2, y_blocks: 2, lanes: 2, block_length: 200.0, traffic_lights: false}
victim:
  route: [A1B1, B1B0]
  lane: 1   # the right turn needs lane 0: one lane change, by our command
"""


def test_route_forced_lane_change_and_a_comfortable_turn(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, TURN))
    result = run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
    steps = result.steps
    assert steps["command_lane_change"].tolist().count(-1) == 1
    lanes = steps["lane_id"].drop_duplicates().tolist()
    assert lanes[:2] == ["A1B1_1", "A1B1_0"] and lanes[-1] == "B1B0_0"
    changing = steps[steps["lane_changing"]]
    assert np.ptp(changing["y"]) > 2.0  # gradual lateral motion over the lane change
    assert "turn" in set(steps["command_reason"])
    assert result.summary["fired"] == []  # slowed for the curve: no lat_acc / yaw_rate


def test_sumo_failure_mid_run_keeps_the_steps_so_far(tmp_path: Path) -> None:
    import libsumo

    def lose_sumo(seconds: float) -> None:  # SUMO goes away under the running episode
        if seconds >= 1.0 - 1e-9:
            libsumo.close()

    scenario = load_scenario(SCENARIOS / "cut_in.yaml")
    result = run_episode(scenario, seed=1, options=EpisodeOptions(record=False,
                                                                  progress=lose_sumo))
    assert result.error is not None and "SUMO failed" in result.error
    assert result.summary["end_reason"] == "error"
    assert len(result.steps) == 10  # 0.0 .. 0.9 s after the start; SUMO gone at 1.0 s
    write_outputs(tmp_path, scenario, "cut_in.yaml", 1, result)
    episode = json.loads((tmp_path / "episode.json").read_text())
    assert episode["error"] == result.error
    assert len(pd.read_parquet(tmp_path / "steps.parquet")) == 10


@pytest.mark.parametrize("name", ["cv-4-12", *predictors.registry.shipped()])
def test_the_victim_runs_with_every_shipped_predictor(name: str, tmp_path: Path) -> None:
    scenario = load_scenario(SCENARIOS / "cut_in.yaml")
    scenario = dataclasses.replace(scenario, predictor=PredictorConfig(name=name))
    result = run_episode(scenario, seed=1, options=EpisodeOptions(duration=3.0, record=False))
    assert result.error is None
    predictor = predictors.load(name)
    assert list(result.predictions) == ["adversary"]  # the only neighbour on the empty road
    logged = result.predictions["adversary"]
    assert logged.shape == (predictor.F, 2) and np.isfinite(logged).all()
    # the last tick (3.0 s) predicted from the last P ticks, 0.5 s = 5 steps apart, of the
    # victim (agent 0) and the adversary (agent 1), both seen in every frame
    ticks = result.steps.iloc[len(result.steps) - 1 - 5 * np.arange(predictor.P)[::-1]]
    assert np.allclose(np.diff(ticks["time"]), 0.5)
    history = torch.tensor(np.stack([ticks[["x", "y"]].to_numpy(),
                                     ticks[["adversary_x", "adversary_y"]].to_numpy()]),
                           dtype=torch.float32)[None]
    mask = torch.ones(1, 2, predictor.P, dtype=torch.bool)
    with torch.no_grad():
        expected = predictor.predict(history, mask)[0, 1].double().numpy()
        constant = ConstantVelocity(predictor.P, predictor.F, 0.5).predict(history, mask)
    np.testing.assert_allclose(logged, expected, atol=1e-4)  # this predictor, this history
    if not name.startswith("cv"):  # a learned model is not constant velocity in disguise
        assert np.abs(logged - constant[0, 1].double().numpy()).max() > 0.1
    write_outputs(tmp_path, scenario, "cut_in.yaml", 1, result)
    assert json.loads((tmp_path / "episode.json").read_text())["predictor"] == name


BLOCKED = """\
name: blocked
duration: 2.0
network:
  grid: {x_blocks: 3, y_blocks: 2, lanes: 2, block_length: 200.0, traffic_lights: false}
demand:
  route_files: [blocker.rou.xml]
victim:
  route: [A0B0, B0C0]
  depart: 1.0
  depart_pos: 10.0
  depart_speed: 10.0
adversary:
  lane_offset: 1
  gap: 30.0
  behaviour: BEHAVIOUR
"""
BLOCKER = """\
<routes>
  <route id="r" edges="A0B0 B0C0"/>
  <vehicle id="blocker" route="r" depart="0" departLane="1" departPos="40" departSpeed="0">
    <stop lane="A0B0_1" endPos="41" duration="4"/>
  </vehicle>
</routes>
"""


@pytest.mark.parametrize("behaviour", ["cut_in", "nominal"])
def test_a_delayed_adversary_is_refused_when_scripted_and_reported_when_nominal(
        tmp_path: Path, behaviour: str) -> None:
    """A car stands where the adversary should enter: SUMO inserts it seconds late."""
    (tmp_path / "blocker.rou.xml").write_text(BLOCKER)
    scenario = load_scenario(write_yaml(tmp_path, BLOCKED.replace("BEHAVIOUR", behaviour)))
    if behaviour == "cut_in":  # its first waypoint would be a jump through the victim
        with pytest.raises(ScenarioError, match="'adversary.gap': victim and adversary "
                                                "entered -?[0-9.]+ m apart instead of"):
            run_episode(scenario, seed=1, options=EpisodeOptions(record=False))
        return
    out = tmp_path / "out"
    out.mkdir()
    result = run_episode(scenario, seed=1, options=EpisodeOptions(out_dir=out, duration=1.0))
    assert result.summary["adversary_start_gap"] < 0  # behind the victim, not 30 m ahead
    event = result.summary["events"][0]["text"]
    assert "instead of adversary.gap = 30 m" in event
    from rerun.chunk import RrdReader  # the event happened before the recording began

    texts = [t for chunk in RrdReader(out / "recording.rrd").stream()
             if str(chunk.entity_path) == "/events"
             for (t,) in chunk.to_record_batch().column("TextLog:text").to_pylist()]
    assert event in texts


def test_lanes_that_forbid_passenger_cars_are_scenario_errors(tmp_path: Path) -> None:
    net = (SCENARIOS / "bologna_acosta" / "acosta_buslanes.net.xml").as_posix()
    base = f"name: bus\nnetwork: {{net_file: {net}}}\nvictim:\n  route: ROUTE\n  lane: LANE\n"
    cases = [("['109[1][0]+20003']", "0", "'victim.lane': lane 0 of the first route edge "
              "'109[1][0]+20003' forbids passenger cars (allowed: [1])"),
             ("['110', '185']", "0", "'victim.route[1]': '185' does not follow '110' for "
              "a passenger car")]
    for route, lane, message in cases:
        scenario = load_scenario(write_yaml(tmp_path, base.replace("ROUTE", route)
                                            .replace("LANE", lane)))
        with pytest.raises(ScenarioError) as error:
            run_episode(scenario, seed=1)
        assert message in str(error.value)


def test_a_network_file_that_is_not_a_network_is_a_scenario_error(tmp_path: Path) -> None:
    (tmp_path / "demand.rou.xml").write_text("<routes/>")
    text = "name: wrong\nnetwork: {net_file: demand.rou.xml}\nvictim: {route: [a]}\n"
    with pytest.raises(ScenarioError, match="field 'network': .*not a SUMO network"):
        run_episode(load_scenario(write_yaml(tmp_path, text)), seed=1)


def test_take_over_with_an_adversary_lane_that_does_not_exist(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, TAKE_OVER + "adversary:\n  lane_offset: 3\n"))
    with pytest.raises(ScenarioError, match="'adversary.lane_offset': the taken-over vehicle "
                                            "'12' is in lane [01] of 2"):
        run_episode(scenario, seed=1)


def test_a_truncated_route_file_is_a_scenario_error(tmp_path: Path) -> None:
    (tmp_path / "blocker.rou.xml").write_text(BLOCKER[:60])  # cut off mid-file
    scenario = load_scenario(write_yaml(tmp_path, BLOCKED.replace("BEHAVIOUR", "nominal")))
    with pytest.raises(ScenarioError, match=r"'demand.route_files\[0\]': .*blocker.rou.xml is "
                                            "not well-formed XML"):
        run_episode(scenario, seed=1)


def test_a_demand_vehicle_that_already_left_is_explained(tmp_path: Path) -> None:
    late = TAKE_OVER.replace("depart: 5.0", "depart: 300.0")  # vehicle 12 left long before
    with pytest.raises(ScenarioError, match="field 'victim.vehicle': demand vehicle '12' not in "
                                            "the network .*may have left the network before "
                                            "victim.depart"):
        run_episode(load_scenario(write_yaml(tmp_path, late)), seed=1)


def test_the_victim_is_held_and_the_adversary_is_logged_where_it_is(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """SUMO drove the victim while the adversary was inserted (an acceleration spike and a
    false jerk alarm), and the first row logged the script's adversary, not the world's."""
    scenario = load_scenario(write_yaml(tmp_path, SIDESWIPE))
    logged_states = []
    original = sim_episode._Loop._log

    def log(self, state, *args, **kwargs):
        logged_states.append(state)
        return original(self, state, *args, **kwargs)

    monkeypatch.setattr(sim_episode._Loop, "_log", log)
    result = run_episode(scenario, seed=1, options=EpisodeOptions(duration=1.0, record=False))
    first = result.steps.iloc[0]
    assert first["speed"] == pytest.approx(10.0) and first["accel"] == pytest.approx(0.0)
    world = logged_states[0]
    np.testing.assert_allclose(world.xy[world.index("adversary")],
                               [first["adversary_x"], first["adversary_y"]], atol=1e-3)
    assert (result.steps["lon_jerk"].dropna().abs() < 1e-6).all()  # constant speed throughout


def test_ticks_sample_the_adversary_at_its_waypoints(monkeypatch: pytest.MonkeyPatch) -> None:
    seen = []
    original = sim_episode.Adversary.record_tick

    def record_tick(self, position):
        seen.append(self)
        return original(self, position)

    monkeypatch.setattr(sim_episode.Adversary, "record_tick", record_tick)
    _cut_in(keep_lane=False)
    adversary = seen[-1]
    executed = np.array(adversary.executed)
    # tick k is waypoint k (tick 0 is where SUMO inserted it, before the first placement);
    # past the last waypoint the script goes on at its final velocity
    ticks = adversary.start_time + 0.5 * np.arange(1, len(executed))
    expected = np.array([adversary.state_at(t).centre for t in ticks])
    np.testing.assert_allclose(executed[1:], expected, atol=1e-3)
    np.testing.assert_allclose(expected[:len(adversary.waypoints) - 1], adversary.waypoints[1:],
                               atol=1e-9)


STOPPED_AHEAD = BLOCKER.replace("</routes>", """\
  <vehicle id="stopped" route="r" depart="0" departLane="0" departPos="70" departSpeed="0">
    <stop lane="A0B0_0" endPos="71" duration="100"/>
  </vehicle>
</routes>""")


def test_the_victim_keeps_sumos_safety_checks_while_the_adversary_waits(tmp_path: Path) -> None:
    """The adversary's place is taken for seconds; a car stands in the victim's lane."""
    (tmp_path / "blocker.rou.xml").write_text(STOPPED_AHEAD)
    scenario = load_scenario(write_yaml(tmp_path, BLOCKED.replace("BEHAVIOUR", "nominal")))
    out = tmp_path / "out"
    out.mkdir()
    result = run_episode(scenario, seed=1, options=EpisodeOptions(out_dir=out, record=False))
    assert result.steps["time"].iloc[0] > 5.0  # the adversary was late
    log = (out / "sumo.log").read_text()
    assert "Simulation ended" in log and "collision" not in log.lower()  # held blind, it hit
    assert not result.summary["metrics"]["collision"]["fired"]


def test_demand_scale_scales_the_background_traffic() -> None:
    """``demand.scale`` reaches SUMO as ``--scale``: twice the scale, about twice the cars."""
    from sim.sumo_inputs import build_inputs
    from sim.world import World, WorldOptions

    counts = []
    for scale in (0.5, 2.0):
        scenario = load_scenario(SCENARIOS / "urban_grid.yaml", {"demand.scale": scale})
        assert sim_episode.demand_args(scenario) == ("--scale", f"{scale:g}")
        with World(build_inputs(scenario, 1), WorldOptions(
                seed=1, extra_args=sim_episode.demand_args(scenario))) as world:
            for _ in range(600):
                state = world.step()
            counts.append(len(state.ids))
    assert 3.0 < counts[1] / counts[0] < 5.5
    assert sim_episode.demand_args(load_scenario(SCENARIOS / "urban_grid.yaml")) == ()


def test_the_victims_start_says_when_sumo_held_it_back() -> None:
    """In dense traffic SUMO inserts the victim when its place is free: episode.json said
    nothing of a victim that entered 12.5 s after its depart on a real street."""
    scenario = load_scenario(SCENARIOS / "phantom_cut_in_dense.yaml")
    held = run_episode(scenario, seed=4, options=EpisodeOptions(duration=0.2, record=False))
    start = held.summary["victim_start"]
    assert start["requested"] == scenario.victim.depart
    assert start["waited"] == pytest.approx(start["entered"] - start["requested"])
    assert start["waited"] > 1.0
    assert any("the victim entered 1.2 s after its depart" in event["text"]
               for event in held.summary["events"])
    on_time = run_episode(load_scenario(SCENARIOS / "cut_in.yaml"), seed=1,
                          options=EpisodeOptions(duration=0.2, record=False))
    assert on_time.summary["victim_start"]["waited"] < 1.0
    assert not any("the victim entered" in e["text"] for e in on_time.summary["events"])
