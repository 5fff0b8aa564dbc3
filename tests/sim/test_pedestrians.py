"""Persons on foot are agents of the closed loop: seen, predicted, followed, measured."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from sim.episode import EpisodeOptions, run_episode
from sim.scenario import load_scenario
from sim.sumo_tools import sumo_binary
from tests.sim.conftest import write_yaml

pytestmark = pytest.mark.slow  # SUMO episodes

# A person walks from the south sidewalk of A0B0 across it at B0, over a crossing where
# pedestrians have priority, while the victim drives east on A0B0 towards it.
WALKER = """<routes>
  <person id="walker" depart="2" departPos="135">
    <walk from="A0B0" to="B0A0" arrivalPos="20"/>
  </person>
</routes>"""
SCENE = """\
name: crossing
duration: 12.0
network: {net_file: crossing.net.xml}
demand: {route_files: [walker.rou.xml]}
victim:
  route: [A0B0, B0C0]
  lane: 1
  depart_pos: 75.0
  depart_speed: 10.0
  desired_speed: 10.0
"""


@pytest.fixture(scope="module")
def crossing_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """1-lane streets with sidewalks; one prioritised crossing over A0B0 at B0."""
    folder = tmp_path_factory.mktemp("crossing")
    base = folder / "base.net.xml"
    subprocess.run([str(sumo_binary("netgenerate")), "--grid", "--grid.x-number", "3",
                    "--grid.y-number", "2", "--grid.length", "150", "--default.lanenumber", "1",
                    "--sidewalks.guess", "--no-turnarounds", "true", "--tls.guess", "false",
                    "-o", str(base)], check=True, capture_output=True)
    crossing = folder / "crossing.con.xml"
    crossing.write_text('<connections><crossing node="B0" edges="A0B0 B0A0" priority="true"/>'
                        '</connections>')
    net = folder / "crossing.net.xml"
    subprocess.run([str(sumo_binary("netconvert")), "--sumo-net-file", str(base),
                    "--connection-files", str(crossing), "-o", str(net)],
                   check=True, capture_output=True)
    return net


def _scene(tmp_path: Path, net: Path, walker: bool = True):
    (tmp_path / "crossing.net.xml").write_bytes(net.read_bytes())
    (tmp_path / "walker.rou.xml").write_text(WALKER if walker else "<routes/>")
    return load_scenario(write_yaml(tmp_path, SCENE))


def test_a_pedestrian_crossing_ahead_stops_the_victim(tmp_path: Path, crossing_net: Path) -> None:
    result = run_episode(_scene(tmp_path, crossing_net), seed=1,
                         options=EpisodeOptions(record=False))
    steps = result.steps
    assert steps["speed"].min() < 0.1  # it stops ...
    assert steps.loc[steps["speed"].idxmin(), "x"] < 145.2 - 2.5  # ... before the walker
    assert not result.summary["metrics"]["collision"]["fired"]
    assert (steps["command_partner"] == "person:walker").any()
    assert "person:walker" in set(",".join(steps["intruders"]).split(","))  # predicted too
    for cause in result.summary["causes"]:
        if cause["metric"] in ("hard_braking", "min_ttc"):
            assert cause["partner"] == "person:walker"


def test_without_the_pedestrian_the_victim_drives_on(tmp_path: Path, crossing_net: Path) -> None:
    result = run_episode(_scene(tmp_path, crossing_net, walker=False), seed=1,
                         options=EpisodeOptions(record=False))
    assert result.steps["speed"].min() == pytest.approx(10.0)
    assert result.summary["fired"] == []
