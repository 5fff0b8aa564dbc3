"""Shared fixtures of the closed-loop tests: a private cache for generated SUMO files."""

from __future__ import annotations

from pathlib import Path

import pytest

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
