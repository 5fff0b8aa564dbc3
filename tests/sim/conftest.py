"""Shared fixtures of the closed-loop tests: a private cache for generated SUMO files."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from sim.sumo_inputs import SumoInputs
from sim.sumo_tools import sumo_binary

REPO = Path(__file__).resolve().parents[2]
SCENARIOS = REPO / "scenarios"


@pytest.fixture(autouse=True, scope="session")
def sumo_cache(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Generated networks and trips of the test session go to a temporary cache."""
    cache = tmp_path_factory.mktemp("sumo-cache")
    patch = pytest.MonkeyPatch()
    patch.setenv("TA4TP_CACHE", str(cache))
    yield cache
    patch.undo()


def write_yaml(tmp_path: Path, text: str, name: str = "scene.yaml") -> Path:
    """Write a scenario file into ``tmp_path`` and return its path."""
    path = tmp_path / name
    path.write_text(text)
    return path


MINIMAL = """\
name: minimal
network:
  grid: {x_blocks: 2, y_blocks: 2, lanes: 2, block_length: 200.0, traffic_lights: false}
victim:
  route: [A1B1, B1C1]
"""


def netconvert(folder: Path, nodes: str, edges: str, connections: str | None = None,
               name: str = "n.net.xml") -> Path:
    """``folder/name`` built by netconvert from plain-XML ``nodes``, ``edges`` and (optional)
    ``connections`` texts."""
    files = {"-n": ("n.nod.xml", nodes), "-e": ("n.edg.xml", edges)}
    if connections is not None:
        files["-x"] = ("n.con.xml", connections)
    command = [str(sumo_binary("netconvert"))]
    for flag, (file, text) in files.items():
        (folder / file).write_text(text)
        command += [flag, str(folder / file)]
    subprocess.run([*command, "-o", str(folder / name)], check=True, capture_output=True)
    return folder / name


@pytest.fixture(scope="session")
def lane_drop(tmp_path_factory: pytest.TempPathFactory) -> SumoInputs:
    """A 2-lane edge ``a`` of 1000 m whose left lane ends where it joins the 1-lane ``b``."""
    net = netconvert(
        tmp_path_factory.mktemp("lane_drop"),
        '<nodes><node id="0" x="0" y="0"/><node id="1" x="1000" y="0"/>'
        '<node id="2" x="1200" y="0"/></nodes>',
        '<edges><edge id="a" from="0" to="1" numLanes="2" speed="20"/>'
        '<edge id="b" from="1" to="2" numLanes="1" speed="20"/></edges>',
        '<connections><connection from="a" to="b" fromLane="0" toLane="0"/></connections>')
    return SumoInputs(net, (), ())
