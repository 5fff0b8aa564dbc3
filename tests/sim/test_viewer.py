"""Playback in the real Rerun viewer, headless (software Vulkan), checked on the pixels."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from sim.record import (
    ADVERSARY_COLOR,
    LANE_COLOR,
    VICTIM_COLOR,
    EpisodeRecorder,
    render_loaded_screenshot,
    render_screenshot,
    rerun_executable,
)
from sim.state import RoadMap
from tests.sim.test_record import scene_world, write_scene

pytestmark = pytest.mark.skipif(rerun_executable() is None, reason="rerun CLI not installed")


def count_colour(png: Path, colour: tuple[int, int, int], tolerance: int = 8) -> int:
    """Pixels of ``png`` within ``tolerance`` of ``colour`` on every channel."""
    image = np.asarray(Image.open(png).convert("RGB")).astype(int)
    return int((np.abs(image - np.array(colour)).max(axis=-1) <= tolerance).sum())


@pytest.fixture(scope="module")
def scene_rrd(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("viewer") / "scene.rrd"
    write_scene(path)
    return path


def test_viewer_renders_the_map_and_both_roles(scene_rrd: Path, tmp_path: Path) -> None:
    png = tmp_path / "scene.png"
    render_screenshot(scene_rrd, png)
    assert Image.open(png).size == (3200, 1800)  # 1600x900 logical at 2x
    assert count_colour(png, LANE_COLOR) > 50_000  # three 200 m lanes fill the map view
    assert count_colour(png, VICTIM_COLOR) > 50
    assert count_colour(png, ADVERSARY_COLOR) > 50


def test_a_recording_without_lanes_has_no_lane_pixels(tmp_path: Path) -> None:
    empty = RoadMap(lanes=(), junctions=(), bounds=(0.0, 0.0, 1.0, 1.0))
    recorder = EpisodeRecorder(tmp_path / "empty.rrd", empty, "empty", [])
    recorder.log_step(scene_world(0), "ego", "adv", None, None, None, {}, [])
    recorder.close()
    png = tmp_path / "empty.png"
    render_screenshot(tmp_path / "empty.rrd", png)
    assert count_colour(png, LANE_COLOR) == 0
    assert count_colour(png, VICTIM_COLOR) > 50


def test_loaded_screenshot_waits_for_the_whole_file(scene_rrd: Path, tmp_path: Path) -> None:
    png = tmp_path / "loaded.png"
    render_loaded_screenshot(scene_rrd, png)
    assert count_colour(png, LANE_COLOR) > 50_000
    assert count_colour(png, VICTIM_COLOR) > 50


def test_missing_recording_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="nope.rrd"):
        render_screenshot(tmp_path / "nope.rrd", tmp_path / "x.png")
