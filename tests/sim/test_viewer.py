"""Playback in the real Rerun viewer, headless (software Vulkan), checked on the pixels."""

from __future__ import annotations

import io
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest
from PIL import Image

from sim.record import (
    ADVERSARY_COLOR,
    LANE_COLOR,
    VICTIM_COLOR,
    EpisodeRecorder,
    free_port,
    headless_viewer,
    open_recording,
    render_screenshot,
    rerun_executable,
    viewer_env,
)
from sim.state import RoadMap
from tests.sim.test_metrics_worlds import straight_road
from tests.sim.test_record import scene_world, write_scene

VULKAN_DRIVERS = [Path("/usr/share/vulkan/icd.d"), Path("/etc/vulkan/icd.d")]
"""Where Vulkan loaders find the drivers (ICD files); software rendering needs Mesa's."""
REQUIRE_VIEWER = "TA4TP_REQUIRE_VIEWER"
"""Set (by ``.ci/run``, which installs the drivers) to make these tests run, not skip."""


def vulkan_driver_installed() -> bool:
    return any(folder.is_dir() and any(folder.glob("*.json")) for folder in VULKAN_DRIVERS)


def _viewer_missing() -> str | None:
    if rerun_executable() is None:
        return "the rerun CLI is not installed (pip install rerun-sdk)"
    if not vulkan_driver_installed():
        return ("no Vulkan driver for the headless viewer: apt-get install mesa-vulkan-drivers "
                "(software rendering)")
    return None


pytestmark = [pytest.mark.slow, pytest.mark.skipif(  # slow: the Rerun viewer
    _viewer_missing() is not None and not os.environ.get(REQUIRE_VIEWER),
    reason=_viewer_missing() or "")]


def test_the_viewer_can_run_where_it_is_required() -> None:
    """In CI the drivers are installed: the viewer tests must run there, not skip."""
    assert _viewer_missing() is None, _viewer_missing()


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
    assert Image.open(png).size == (1920, 1080)
    assert count_colour(png, LANE_COLOR) > 20_000  # three 200 m lanes fill the map view
    assert count_colour(png, VICTIM_COLOR) > 30
    assert count_colour(png, ADVERSARY_COLOR) > 30


def test_a_recording_without_lanes_has_no_lane_pixels(tmp_path: Path) -> None:
    empty = RoadMap(lanes=(), junctions=(), bounds=(0.0, 0.0, 1.0, 1.0))
    recorder = EpisodeRecorder(tmp_path / "empty.rrd", empty, "empty", [])
    recorder.log_step(scene_world(0), "ego", "adv", None, None, None, {}, [])
    recorder.close()
    png = tmp_path / "empty.png"
    render_screenshot(tmp_path / "empty.rrd", png)
    assert count_colour(png, LANE_COLOR) == 0
    assert count_colour(png, VICTIM_COLOR) > 30


def test_screenshot_at_a_chosen_time(tmp_path: Path) -> None:
    recorder = EpisodeRecorder(tmp_path / "late.rrd", straight_road(lanes=3), "late", [])
    for step in range(20):  # the victim enters at step 10
        victim = "ego" if step >= 10 else "not-yet"
        recorder.log_step(scene_world(step), victim, "adv", None, None, None, {}, [])
    recorder.close()
    before = tmp_path / "before.png"
    render_screenshot(tmp_path / "late.rrd", before, at_time=0.5)
    # Rendered (the map is there), but at 0.5 s the victim is not on the road yet;
    # without at_time the viewer follows to the end and shows it (the test above).
    assert count_colour(before, LANE_COLOR) > 20_000
    assert count_colour(before, VICTIM_COLOR) == 0


def test_cli_screenshot_command_renders_the_map(scene_rrd: Path, tmp_path: Path) -> None:
    """``rerun FILE --headless --renderer vulkan --screenshot-to PNG``, the plain CLI.

    It paints after a fixed number of frames, so only the static map is
    checked (the rest may still be loading on a busy machine).
    """
    png = tmp_path / "cli.png"
    command = [str(rerun_executable()), str(scene_rrd), "--headless", "--renderer", "vulkan",
               "--window-size", "1600x900", "--screenshot-to", str(png), "--port", str(free_port())]
    done = subprocess.run(command, capture_output=True, text=True, timeout=120, env=viewer_env(),
                          check=False)
    assert done.returncode == 0, (done.stdout + done.stderr)[-2000:]
    image = np.asarray(Image.open(png).convert("RGB"))
    assert image.shape == (1800, 3200, 3) and image.std() > 10  # not blank
    assert count_colour(png, LANE_COLOR) > 20_000


def test_a_headless_viewer_has_the_window_size_asked_for(scene_rrd: Path) -> None:
    with headless_viewer((640, 400)) as viewer:
        store = open_recording(viewer, scene_rrd)
        assert store.endswith(":test-scene")
        shot = Image.open(io.BytesIO(viewer.take_screenshot()))
    assert shot.size == (640, 400)


def _viewers(window: str) -> list[int]:
    """Pids of running rerun viewers started with ``--window-size window``."""
    pids = []
    for entry in Path("/proc").iterdir():
        try:
            words = (entry / "cmdline").read_bytes().split(b"\0")
        except OSError:
            continue
        if b"--headless" in words and window.encode() in words:
            pids.append(int(entry.name))
    return pids


def test_no_viewer_process_outlives_its_block() -> None:
    """The rerun script runs the viewer binary as its child; terminating the script left
    the viewer running (260-400 MB each, one per render)."""
    window = "641x401"  # a size no other test asks for
    with headless_viewer((641, 401)):
        assert _viewers(window)
    assert _viewers(window) == []


def test_missing_recording_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(FileNotFoundError, match="nope.rrd"):
        render_screenshot(tmp_path / "nope.rrd", tmp_path / "x.png")
