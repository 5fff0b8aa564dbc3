"""Scenario YAML validation: every class of bad input names the file and the field path."""

from __future__ import annotations

from pathlib import Path

import pytest

from sim.scenario import MAX_WAYPOINT_SPEED, CutIn, ScenarioError, load_scenario
from tests.sim.conftest import MINIMAL, SCENARIOS, write_yaml


@pytest.mark.parametrize("name", ["urban_grid", "bologna_acosta", "cut_in",
                                  "ingolstadt_intersection"])
def test_shipped_scenarios_load(name: str) -> None:
    scenario = load_scenario(SCENARIOS / f"{name}.yaml")
    assert scenario.name == name
    assert scenario.victim.route
    assert scenario.step_length == pytest.approx(0.1)


def test_minimal_scenario_gets_defaults(tmp_path: Path) -> None:
    scenario = load_scenario(write_yaml(tmp_path, MINIMAL))
    assert scenario.adversary is None
    assert scenario.attack.type == "none"
    assert scenario.predictor.name == "cv"
    assert scenario.metrics is None
    assert scenario.network.grid.lanes == 2


def test_cut_in_behaviour_without_parameters_gets_default_cut_in(tmp_path: Path) -> None:
    path = write_yaml(tmp_path, MINIMAL + "adversary: {behaviour: cut_in}\n")
    assert load_scenario(path).adversary.cut_in == CutIn()


def _error(tmp_path: Path, text: str) -> str:
    path = write_yaml(tmp_path, text)
    with pytest.raises(ScenarioError) as info:
        load_scenario(path)
    message = str(info.value)
    assert str(path) in message
    return message


def test_malformed_yaml(tmp_path: Path) -> None:
    assert "malformed YAML" in _error(tmp_path, "name: [unclosed\n")


def test_unknown_key_names_the_nested_path(tmp_path: Path) -> None:
    message = _error(tmp_path, MINIMAL.replace("lanes: 2,", "lanes: 2, lane_count: 2,"))
    assert "'network.grid.lane_count'" in message
    assert "no such key" in message


def test_unknown_top_level_key(tmp_path: Path) -> None:
    assert "'victimm'" in _error(tmp_path, MINIMAL + "victimm: {}\n")


def test_wrong_type(tmp_path: Path) -> None:
    message = _error(tmp_path, MINIMAL + "  depart_speed: fast\n")
    assert "'victim.depart_speed'" in message
    assert "'fast'" in message


def test_boolean_is_not_a_number(tmp_path: Path) -> None:
    assert "'duration'" in _error(tmp_path, MINIMAL + "duration: true\n")


def test_out_of_range(tmp_path: Path) -> None:
    message = _error(tmp_path, MINIMAL.replace("lanes: 2,", "lanes: 9,"))
    assert "'network.grid.lanes'" in message
    assert "[1, 5]" in message


def test_step_length_must_divide_the_prediction_period(tmp_path: Path) -> None:
    assert "'step_length'" in _error(tmp_path, MINIMAL + "step_length: 0.3\n")


def test_missing_file(tmp_path: Path) -> None:
    text = MINIMAL + "demand: {route_files: [nowhere.rou.xml]}\n"
    message = _error(tmp_path, text)
    assert "'demand.route_files[0]'" in message
    assert "does not exist" in message


def test_missing_net_file(tmp_path: Path) -> None:
    text = "network: {net_file: missing.net.xml}\nvictim: {route: [a]}\n"
    assert "'network.net_file'" in _error(tmp_path, text)


def test_network_needs_exactly_one_source(tmp_path: Path) -> None:
    net = tmp_path / "x.net.xml"
    net.write_text("<net/>")
    text = MINIMAL.replace("network:\n", "network:\n  net_file: x.net.xml\n")
    assert "exactly one of" in _error(tmp_path, text)


def test_unknown_metric_name(tmp_path: Path) -> None:
    message = _error(tmp_path, MINIMAL + "metrics: [collision, wobble]\n")
    assert "'metrics[1]'" in message
    assert "'wobble'" in message


def test_a_metric_named_twice_is_refused(tmp_path: Path) -> None:
    message = _error(tmp_path, MINIMAL + "metrics: [collision, min_ttc, collision]\n")
    assert "'metrics[2]': expected each name once, but 'collision' is also metrics[0]" in message


def test_cut_in_speed_is_bounded_like_waypoints(tmp_path: Path) -> None:
    text = MINIMAL + "adversary: {behaviour: cut_in, cut_in: {speed: %s}}\n"
    assert load_scenario(write_yaml(tmp_path, text % MAX_WAYPOINT_SPEED)).adversary.cut_in.speed \
        == MAX_WAYPOINT_SPEED
    for bad in ("700", ".nan", "-1"):
        message = _error(tmp_path, text % bad)
        assert f"'adversary.cut_in.speed': expected a number in [0, {MAX_WAYPOINT_SPEED:g}] m/s" \
            in message


def test_unknown_attack_type(tmp_path: Path) -> None:
    assert "'attack.type'" in _error(tmp_path, MINIMAL + "attack: {type: magic}\n")


ATTACKER = """\
adversary:
  lane_offset: 1
  behaviour: cut_in
  follow_leader: false
  cut_in: {keep_lane: true}
"""


@pytest.mark.parametrize("attack", ["ta4tp", "noise"])
def test_attack_types_validate(tmp_path: Path, attack: str) -> None:
    text = MINIMAL + ATTACKER + f"attack: {{type: {attack}, target: phantom_cut_in}}\n"
    config = load_scenario(write_yaml(tmp_path, text)).attack
    assert (config.type, config.mode, config.k_max) == (attack, "online", 10)
    assert config.max_curvature is None
    bound = text.replace("target: phantom_cut_in}", "target: phantom_cut_in, max_curvature: 0.2}")
    assert load_scenario(write_yaml(tmp_path, bound)).attack.max_curvature == 0.2


@pytest.mark.parametrize(("given", "objective", "temperature"), [
    ("", "mean", 0.1), (", tick_objective: soft_min", "soft_min", 0.1),
    (", tick_objective: soft_min, tick_temperature: 0.5", "soft_min", 0.5),
])
def test_the_online_objective_weighs_the_ticks_as_asked(
        tmp_path: Path, given: str, objective: str, temperature: float) -> None:
    text = MINIMAL + ATTACKER + f"attack: {{type: ta4tp, target: phantom_cut_in{given}}}\n"
    config = load_scenario(write_yaml(tmp_path, text)).attack
    assert (config.tick_objective, config.tick_temperature) == (objective, temperature)


@pytest.mark.parametrize(("attack", "field"), [
    ("{type: ta4tp}", "'attack.target'"),
    ("{type: ta4tp, target: phantom_stop, lateral: 1.0}", "'attack.lateral'"),
    ("{type: ta4tp, target: explicit}", "'attack.points'"),
    ("{type: ta4tp, target: masking, time: 3.0}", "'attack.time'"),
    ("{type: ta4tp, target: masking, mode: replay, start: 3.0}", "'attack.start'"),
    ("{type: noise, target: masking, mode: replay}", "'attack.mode'"),
    ("{type: none, target: masking}", "'attack.target'"),
    ("{type: noise, target: masking, optimizer: lbfgs}", "'attack.optimizer'"),
    # no iteration at all: labelled ta4tp, it moved nothing (max shift 3e-13 m)
    ("{type: ta4tp, target: masking, iterations: 0}", "'attack.iterations'"),
    ("{type: ta4tp, target: masking, tick_objective: max}", "'attack.tick_objective'"),
    ("{type: ta4tp, target: masking, tick_temperature: 0.2}", "'attack.tick_temperature'"),
    ("{type: ta4tp, target: phantom_stop, tick_objective: soft_min, tick_temperature: 0}",
     "'attack.tick_temperature'"),
    ("{type: ta4tp, target: masking, mode: replay, tick_objective: mean}",
     "'attack.tick_objective'"),
    ("{type: ta4tp, target: masking, max_curvature: 0}", "'attack.max_curvature'"),
])
def test_attack_fields_that_do_not_fit_are_refused(tmp_path: Path, attack: str,
                                                   field: str) -> None:
    assert field in _error(tmp_path, MINIMAL + ATTACKER + f"attack: {attack}\n")


@pytest.mark.parametrize(("adversary", "field"), [
    ("", "'adversary'"),
    ("adversary: {lane_offset: 1}\n", "'adversary.behaviour'"),
    ("adversary: {behaviour: cut_in}\n", "'adversary.follow_leader'"),
])
def test_an_attack_needs_an_adversary_driven_on_its_own_timing(tmp_path: Path, adversary: str,
                                                               field: str) -> None:
    text = MINIMAL + adversary + "attack: {type: ta4tp, target: phantom_cut_in}\n"
    assert field in _error(tmp_path, text)


def test_waypoints_must_be_pairs(tmp_path: Path) -> None:
    text = MINIMAL + "adversary: {behaviour: waypoints, waypoints: [[1, 2, 3], [4, 5, 6]]}\n"
    assert "'adversary.waypoints'" in _error(tmp_path, text)


@pytest.mark.parametrize(("adversary", "field"), [
    ("{waypoints: [[0, 0], [5, 0]]}", "waypoints"),  # behaviour nominal by default
    ("{behaviour: cut_in, waypoints: [[0, 0], [5, 0]]}", "waypoints"),
    ("{cut_in: {speed: 7.0}}", "cut_in"),
    ("{behaviour: waypoints, waypoints: [[0, 0], [5, 0]], cut_in: {speed: 7.0}}", "cut_in"),
])
def test_parameters_of_another_behaviour_are_refused(tmp_path: Path, adversary: str,
                                                     field: str) -> None:
    message = _error(tmp_path, MINIMAL + f"adversary: {adversary}\n")
    assert f"'adversary.{field}': only used with behaviour: {field}" in message


def test_waypoints_faster_than_the_speed_bound_are_refused(tmp_path: Path) -> None:
    text = MINIMAL + "adversary: {behaviour: waypoints, waypoints: [[0, 0], %s]}\n"
    ok = write_yaml(tmp_path, text % "[35, 0]")  # 35 m in 0.5 s: exactly the bound
    assert load_scenario(ok).adversary.waypoints[1] == (35.0, 0.0)
    message = _error(tmp_path, text % "[1986, 0], [1990, 0]")
    assert ("'adversary.waypoints[1]': implies 3972 m/s from the previous point (0.5 s apart); "
            f"at most {MAX_WAYPOINT_SPEED:g} m/s") in message


def test_empty_metrics_list_is_refused(tmp_path: Path) -> None:
    message = _error(tmp_path, MINIMAL + "metrics: []\n")
    assert "'metrics': expected at least one name of sim.metrics.METRIC_NAMES" in message


@pytest.mark.parametrize("name", ["../escaped", "a/b", "a\\b", "..", ".", "my scene"])
def test_name_must_be_a_plain_file_name(tmp_path: Path, name: str) -> None:
    message = _error(tmp_path, MINIMAL.replace("name: minimal", f"name: '{name}'"))
    assert "'name': expected a plain file name" in message


TAKE_OVER = MINIMAL.replace("  route: [A1B1, B1C1]\n", '  vehicle: "12"\n  depart: 5.0\n')


@pytest.mark.parametrize(("key", "value", "kept"), [
    ("route", "[A1B1]", "route"), ("route", "[]", "route"), ("lane", "1", "lane"),
    ("depart_pos", "5.0", "departure position"), ("depart_speed", "3.0", "departure speed"),
])
def test_taken_over_vehicle_refuses_what_it_keeps_of_its_own(tmp_path: Path, key: str,
                                                              value: str, kept: str) -> None:
    assert load_scenario(write_yaml(tmp_path, TAKE_OVER)).victim.vehicle == "12"
    message = _error(tmp_path, TAKE_OVER + f"  {key}: {value}\n")
    assert f"'victim.{key}': not used with 'victim.vehicle'" in message
    assert f"(the taken-over vehicle keeps its own {kept}); remove it" in message


def test_missing_victim(tmp_path: Path) -> None:
    assert "'victim'" in _error(tmp_path, MINIMAL.split("victim:")[0])


def test_missing_scenario_file(tmp_path: Path) -> None:
    with pytest.raises(ScenarioError, match="does not exist"):
        load_scenario(tmp_path / "nope.yaml")


@pytest.mark.parametrize(("adversary", "field", "reason"), [
    ("{vehicle: w.1, speed: 5.0}", "adversary.speed", "a taken-over vehicle keeps"),
    ("{behaviour: cut_in, waypoint_frame: world}", "adversary.waypoint_frame",
     "only used with behaviour waypoints"),
    ("{behaviour: cut_in, lane_offset: 0}", "adversary.lane_offset", "nothing to cut into"),
    ("{vehicle: victim}", "adversary.vehicle", "another vehicle than the victim"),
    ("{route: [A1B1], lane_offset: 1}", "adversary.lane_offset",
     "only used with the relative placement"),
    ("{route: [A1B1], vehicle: x}", "adversary", "at most one of 'route' or 'vehicle'"),
    ("{behaviour: nominal, follow_leader: false}", "adversary.follow_leader",
     "only used with behaviour waypoints, cut_in or recorded"),
    ("{behaviour: cut_in, lane_changes: sumo}", "adversary.lane_changes",
     "only used with behaviour nominal or recorded"),
    ("{behaviour: recorded, waypoints: [[0, 0], [5, 0]]}", "adversary.waypoints",
     "only used with behaviour: waypoints, but behaviour is recorded"),
    ("{behaviour: recorded, waypoint_frame: world}", "adversary.waypoint_frame",
     "only used with behaviour waypoints"),
    ("{behaviour: recorded, cut_in: {speed: 7.0}}", "adversary.cut_in",
     "only used with behaviour: cut_in, but behaviour is recorded"),
    ("{route: [A1B1], behaviour: cut_in}", "adversary.behaviour", "only with the relative"),
    ("{wait_for_gap: 0}", "adversary.wait_for_gap", "a number of seconds > 0"),
])
def test_adversary_fields_that_do_not_fit_are_refused(tmp_path: Path, adversary: str,
                                                      field: str, reason: str) -> None:
    message = _error(tmp_path, MINIMAL + f"adversary: {adversary}\n")
    assert f"'{field}'" in message and reason in message


def test_an_adversary_of_its_own_gets_its_fields(tmp_path: Path) -> None:
    text = MINIMAL + ("adversary: {route: [B1A1], lane: 0, depart_pos: 30.0, depart: 5.0,\n"
                      "            behaviour: waypoints, waypoint_frame: route,\n"
                      "            waypoints: [[0, 0], [5, 0]], follow_leader: false}\n")
    adversary = load_scenario(write_yaml(tmp_path, text)).adversary
    assert adversary.placement == "route" and adversary.depart == 5.0
    assert adversary.waypoint_frame == "route" and not adversary.follow_leader
    begin = MINIMAL + "begin: 100.0\n"
    assert load_scenario(write_yaml(tmp_path, begin, "b.yaml")).victim.depart == 100.0


def test_a_recorded_adversary_keeps_sumo_s_timing_and_may_be_attacked(tmp_path: Path) -> None:
    """``recorded``: SUMO's lane changing for its design run, no leader following of ours by
    default (SUMO's car following is in its timing), and an attack may perturb it."""
    text = MINIMAL + ('adversary: {vehicle: "7", behaviour: recorded, lane_changes: sumo}\n'
                      "attack: {type: ta4tp, target: phantom_cut_in}\n")
    adversary = load_scenario(write_yaml(tmp_path, text)).adversary
    assert adversary.scripted and adversary.behaviour == "recorded"
    assert adversary.lane_changes == "sumo" and not adversary.follow_leader
    waypoints = MINIMAL + "adversary: {behaviour: waypoints, waypoints: [[0, 0], [5, 0]]}\n"
    assert load_scenario(write_yaml(tmp_path, waypoints, "w.yaml")).adversary.follow_leader
    following = text.replace("lane_changes: sumo", "follow_leader: true")
    assert "'adversary.follow_leader'" in _error(tmp_path, following)


def test_a_file_too_large_for_a_scenario_is_refused_before_it_is_parsed(tmp_path: Path) -> None:
    points = ", ".join(f"[{0.5 * i:.1f}, 0.0]" for i in range(80_000))
    big = write_yaml(tmp_path, MINIMAL + f"adversary:\n  waypoints: [{points}]\nbogus: 1\n")
    assert big.stat().st_size > 2**20
    with pytest.raises(ScenarioError, match=r"MiB; a scenario file is at most 1 MiB"):
        load_scenario(big)


def test_overrides_set_fields_before_validation(tmp_path: Path) -> None:
    path = write_yaml(tmp_path, MINIMAL)
    scenario = load_scenario(path, {"demand.scale": 2.5, "victim.lane": 1})
    assert (scenario.demand.scale, scenario.victim.lane) == (2.5, 1)
    with pytest.raises(ScenarioError, match=r"field 'victim\.lanez': expected no such key"):
        load_scenario(path, {"victim.lanez": 1})
    with pytest.raises(ScenarioError, match=r"override 'name\.x': field 'name' is not a mapping"):
        load_scenario(path, {"name.x": 1})
    with pytest.raises(ScenarioError, match=r"field 'demand\.scale': expected a number > 0"):
        load_scenario(path, {"demand.scale": 0})


def test_a_defence_parses_with_its_defaults(tmp_path: Path) -> None:
    text = MINIMAL + "predictor: {name: cv, defense: {type: randomized_smoothing, copies: 8}}\n"
    defense = load_scenario(write_yaml(tmp_path, text)).predictor.defense
    assert (defense.type, defense.copies, defense.radius, defense.reducer) == (
        "randomized_smoothing", 8, 0.02, "median")
    assert load_scenario(write_yaml(tmp_path, MINIMAL)).predictor.defense.type == "none"


@pytest.mark.parametrize(("defense", "field"), [
    ("{type: blur}", "'predictor.defense.type'"),
    ("{type: input_smoothing, copies: 4}", "'predictor.defense.copies'"),
    ("{type: randomized_smoothing, degree: 3}", "'predictor.defense.degree'"),
    ("{type: randomized_smoothing, reducer: mode}", "'predictor.defense.reducer'"),
    ("{type: randomized_smoothing, radius: -0.1}", "'predictor.defense.radius'"),
    ("{type: input_smoothing, degree: 9}", "'predictor.defense.degree'"),
    ("{type: input_smoothing, window: 3}", "'predictor.defense.window'"),
])
def test_defence_fields_that_do_not_fit_are_refused(tmp_path: Path, defense: str,
                                                    field: str) -> None:
    assert field in _error(tmp_path, MINIMAL + f"predictor: {{name: cv, defense: {defense}}}\n")


def test_knows_defense_is_a_boolean(tmp_path: Path) -> None:
    text = MINIMAL + ATTACKER + "attack: {type: ta4tp, target: masking, knows_defense: false}\n"
    assert load_scenario(write_yaml(tmp_path, text)).attack.knows_defense is False
    text = MINIMAL + ATTACKER + "attack: {type: ta4tp, target: masking, knows_defense: 1}\n"
    assert "'attack.knows_defense'" in _error(tmp_path, text)


def test_keep_lane_is_a_boolean_and_on_by_default(tmp_path: Path) -> None:
    text = MINIMAL + ATTACKER + "attack: {type: ta4tp, target: masking}\n"
    assert load_scenario(write_yaml(tmp_path, text)).attack.keep_lane is True
    text = MINIMAL + ATTACKER + "attack: {type: ta4tp, target: masking, keep_lane: false}\n"
    assert load_scenario(write_yaml(tmp_path, text)).attack.keep_lane is False
    text = MINIMAL + ATTACKER + "attack: {type: ta4tp, target: masking, keep_lane: maybe}\n"
    assert "'attack.keep_lane'" in _error(tmp_path, text)


def test_victim_confirm_ticks_defaults_to_one_and_is_checked(tmp_path: Path) -> None:
    assert load_scenario(write_yaml(tmp_path, MINIMAL)).victim.confirm_ticks == 1
    two = load_scenario(write_yaml(tmp_path, MINIMAL + "  confirm_ticks: 2\n", "two.yaml"))
    assert two.victim.confirm_ticks == 2
    message = _error(tmp_path, MINIMAL + "  confirm_ticks: 0\n")
    assert "'victim.confirm_ticks'" in message and "an integer in [1, 20]" in message
