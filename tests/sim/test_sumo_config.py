"""A SUMO scene's own ``.sumocfg`` as the scenario's network, demand and SUMO options."""

from __future__ import annotations

import json
from pathlib import Path

import libsumo
import pytest

from sim.episode import scene_options
from sim.run import main, scene_config_text
from sim.scenario import ScenarioError, load_scenario
from sim.sumo_config import SceneConfigError, read_scene_config
from sim.sumo_inputs import build_inputs
from sim.world import World, WorldOptions, sumo_command
from tests.sim.conftest import SCENARIOS, write_yaml

FKK = SCENARIOS / "ingolstadt_fkk"

CONFIG = f"""<?xml version="1.0" encoding="UTF-8"?>
<configuration>
    <input>
        <n value="{FKK / 'ingolstadt.net.xml.gz'}"/>
        <route-files value="{FKK / 'fkk_in.rou.xml'}"/>
        <additional-files value="outputs.add.xml"/>
        <weight-files value="weights/edges.xml"/>
    </input>
    <time>
        <begin value="0:00:50"/>
        <end value="3600"/>
        <step-length value="1"/>
    </time>
    <output><tripinfo-output value="tripinfo.xml"/></output>
    <processing>
        <ignore-route-errors value="true"/>
        <time-to-teleport value="300"/>
        <lateral-resolution value="0.8"/>
    </processing>
    <report><verbose value="true"/></report>
    <random_number><seed value="42"/></random_number>
    <device.rerouting.output value="rerouting.xml"/>
    <default.speeddev value="0.05"/>
</configuration>
"""

SCENE = """\
name: fkk_from_config
duration: 5.0
network:
  sumocfg: fkk.sumocfg
victim:
  route: ["737320747#3", "737320747#4", "737320747#4.146", "28639688#1"]
  depart: 60.0
  lane: 2
  depart_speed: 8.0
"""


OUTPUTS = """<additional>
    <timedEvent type="SaveTLSSwitchStates" dest="tlsstate.xml"/>
    <edgeData id="dump" file="netstate.xml" excludeEmpty="true"/>
</additional>
"""
"""Outputs of the scene's own (SUMO's tools/game/input_additional.add.xml): written beside it."""


def write_config(folder: Path, text: str = CONFIG, name: str = "fkk.sumocfg") -> Path:
    (folder / "outputs.add.xml").write_text(OUTPUTS)
    path = folder / name
    path.write_text(text)
    return path


def test_config_gives_files_begin_and_the_options_that_shape_the_simulation(
        tmp_path: Path) -> None:
    """Options in sections or not, synonyms (``n``) read as SUMO does; relative file values
    made absolute against the config's folder; outputs, reports, the time frame and the
    seed not carried."""
    scene = read_scene_config(write_config(tmp_path))
    assert scene.net_file == FKK / "ingolstadt.net.xml.gz"
    assert scene.route_files == (FKK / "fkk_in.rou.xml",)
    assert scene.additional_files == (tmp_path / "outputs.add.xml",)
    assert scene.begin == 50.0
    assert scene.options == (
        ("weight-files", str(tmp_path / "weights" / "edges.xml")),
        ("ignore-route-errors", "true"), ("time-to-teleport", "300"),
        ("lateral-resolution", "0.8"), ("default.speeddev", "0.05"),
    )
    assert scene.not_carried == ("begin", "end", "step-length", "tripinfo-output", "verbose",
                                 "seed", "device.rerouting.output")


@pytest.mark.parametrize(("text", "message"), [
    ("<configuration><input><net-file value='{net}'/></input><no-such value='1'/>"
     "</configuration>", "option 'no-such': not an option of this SUMO"),
    ("<configuration><input><net-file value='{net}'/></input>"
     "<mesoscopic><mesosim value='true'/></mesoscopic></configuration>", "option 'mesosim'"),
    ("<configuration><route-files value='{net}'/></configuration>",
     "option 'net-file': expected one network file, got 0"),
    ("<configuration><input><net-file value='{net}'/><route-files value='a.rou.xml, b.rou.xml'/>"
     "</input></configuration>", "a.rou.xml does not exist"),
    ("<configuration><input><net-file value='{net}'/></input><begin value='noon'/>"
     "</configuration>", "option 'begin': expected seconds or HH:MM:SS, got 'noon'"),
    ("<configuration><input>", "not a readable SUMO configuration"),
])
def test_unusable_config_names_the_file_and_option(tmp_path: Path, text: str,
                                                   message: str) -> None:
    path = write_config(tmp_path, text.format(net=FKK / "ingolstadt.net.xml.gz"))
    with pytest.raises(SceneConfigError, match=message) as caught:
        read_scene_config(path)
    assert str(path) in str(caught.value)


def test_scenario_takes_network_demand_and_begin_from_the_config(tmp_path: Path) -> None:
    write_config(tmp_path)
    scenario = load_scenario(write_yaml(tmp_path, SCENE))
    assert scenario.network.net_file == FKK / "ingolstadt.net.xml.gz"
    assert scenario.begin == 50.0  # the config's
    inputs = build_inputs(scenario, seed=1)
    assert inputs.route_files == (FKK / "fkk_in.rou.xml",)
    assert [p.name for p in inputs.additional_files] == ["outputs.add.xml", "types.add.xml"]
    assert inputs.additional_files[0].parent != tmp_path  # a copy that writes no outputs
    later = load_scenario(write_yaml(tmp_path, SCENE + "begin: 55.0\n"))
    assert later.begin == 55.0  # the scenario's own begin wins


def test_scenario_refuses_config_beside_a_net_file_and_a_broken_config(tmp_path: Path) -> None:
    write_config(tmp_path)
    both = SCENE.replace("  sumocfg: fkk.sumocfg",
                         f"  sumocfg: fkk.sumocfg\n  net_file: {FKK / 'ingolstadt.net.xml.gz'}")
    with pytest.raises(ScenarioError, match="exactly one of 'grid', 'net_file' or 'sumocfg'"):
        load_scenario(write_yaml(tmp_path, both))
    write_config(tmp_path, "<configuration><input><net-file value='none.net.xml'/></input>"
                           "</configuration>")
    with pytest.raises(ScenarioError, match=r"field 'network.sumocfg': .*none.net.xml does not "
                                            "exist"):
        load_scenario(write_yaml(tmp_path, SCENE))


def test_command_line_keeps_the_runs_own_options_over_the_scenes(tmp_path: Path) -> None:
    """No teleports stays ours; the scene's sub-lane model replaces our lane-change
    duration (SUMO refuses both); the scene's other options follow."""
    write_config(tmp_path)
    scenario = load_scenario(write_yaml(tmp_path, SCENE))
    args = sumo_command(build_inputs(scenario, 1), WorldOptions(
        scene_options=scene_options(scenario)))
    assert args.count("--time-to-teleport") == 1
    assert args[args.index("--time-to-teleport") + 1] == "-1"
    assert "--lanechange.duration" not in args
    assert args[args.index("--lateral-resolution") + 1] == "0.8"
    assert args[args.index("--ignore-route-errors") + 1] == "true"
    plain = sumo_command(build_inputs(scenario, 1), WorldOptions())
    assert "--lanechange.duration" in plain and "--lateral-resolution" not in plain


def test_sumo_runs_with_the_scenes_options(tmp_path: Path) -> None:
    """Real SUMO: the carried options are SUMO's settings of the run; ours win."""
    write_config(tmp_path, CONFIG.replace('        <weight-files value="weights/edges.xml"/>\n',
                                          ""))
    scenario = load_scenario(write_yaml(tmp_path, SCENE))
    options = WorldOptions(begin=scenario.begin, scene_options=scene_options(scenario))
    with World(build_inputs(scenario, 1), options):
        assert libsumo.simulation.getOption("ignore-route-errors") == "true"
        assert float(libsumo.simulation.getOption("lateral-resolution")) == 0.8
        assert float(libsumo.simulation.getOption("default.speeddev")) == 0.05
        assert float(libsumo.simulation.getOption("time-to-teleport")) == -1.0
        assert libsumo.simulation.getTime() == 50.0


def test_episode_from_a_config_writes_nothing_into_the_scenes_folder(
        tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    scene_folder = tmp_path / "scene"
    scene_folder.mkdir()
    write_config(scene_folder, CONFIG.replace(
        '        <weight-files value="weights/edges.xml"/>\n', ""))
    path = write_yaml(scene_folder, SCENE)
    out = tmp_path / "runs"
    assert main([str(path), "--out", str(out), "--no-record", "--seed", "1"]) == 0
    record = json.loads((out / "fkk_from_config-seed1" / "episode.json").read_text())
    assert record["steps"] == 51
    assert sorted(p.name for p in scene_folder.iterdir()) == ["fkk.sumocfg", "outputs.add.xml",
                                                              "scene.yaml"]
    said = capsys.readouterr().out
    assert ("fkk.sumocfg: network ingolstadt.net.xml.gz, 1 route and 1 additional files; SUMO "
            "options carried: ignore-route-errors, lateral-resolution, default.speeddev; "
            "time-to-teleport -1 (the run's own); not carried") in said


def test_the_run_line_names_every_scene_option_the_run_overrules(tmp_path: Path) -> None:
    """Our lane-change duration and the scenario's demand scale win over the scene's as
    the command line does (a scene without the sub-lane model)."""
    write_config(tmp_path, CONFIG.replace('<lateral-resolution value="0.8"/>',
                                          '<lanechange.duration value="1"/><scale value="3"/>'))
    scenario = load_scenario(write_yaml(tmp_path, SCENE + "demand: {scale: 2.0}\n"))
    line = scene_config_text(scenario)
    assert "SUMO options carried: weight-files, ignore-route-errors, default.speeddev;" in line
    assert ("time-to-teleport -1 (the run's own); lanechange.duration 3.0 (the run's own); "
            "scale 2 (the run's own)") in line
    args = sumo_command(build_inputs(scenario, 1), WorldOptions(
        extra_args=("--scale", "2"), scene_options=scene_options(scenario)))
    assert args.count("--lanechange.duration") == 1 and args.count("--scale") == 1
