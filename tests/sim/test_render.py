"""``python -m sim.render``: headless pictures of a real SUMO episode's recording, framed on
the victim, checked on the pixels of the real Rerun viewer's screenshots."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import rerun as rr
import rerun.chunk as rc
from PIL import Image

from sim.blueprint import map_only
from sim.record import ADVERSARY_COLOR, LANE_COLOR, VICTIM_COLOR, EpisodeRecorder
from sim.render import (
    DEFAULT_RADIUS,
    FRAME_SIZE,
    MapRenderer,
    frame_origins,
    key_moments,
    main,
    read_recording,
)
from tests.sim.conftest import REPO, SCENARIOS
from tests.sim.test_metrics_worlds import make_world, straight_road
from tests.sim.test_viewer import REQUIRE_VIEWER, _viewer_missing

pytestmark = pytest.mark.slow  # a SUMO episode rendered by the viewer

DURATION = 8.0  # s: the attack's first tick at 2.7 s, the victim's braking at 5.3-5.6 s
BACKGROUND = (13, 13, 13)
needs_viewer = pytest.mark.skipif(_viewer_missing() is not None
                                  and not os.environ.get(REQUIRE_VIEWER),
                                  reason=_viewer_missing() or "")


@pytest.fixture(scope="session")
def episode(tmp_path_factory: pytest.TempPathFactory, sumo_cache: Path) -> Path:
    """The run folder of a real phantom cut-in episode (``recording.rrd``, ``episode.json``,
    ``steps.parquet``), written by ``python -m sim.run``."""
    out = tmp_path_factory.mktemp("render")
    done = subprocess.run(
        [sys.executable, "-m", "sim.run", str(SCENARIOS / "phantom_cut_in.yaml"), "--out",
         str(out), "--duration", str(DURATION)], cwd=REPO, capture_output=True, text=True,
        env={**os.environ, "TA4TP_CACHE": str(sumo_cache)}, check=False, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    return out / "phantom_cut_in-seed1"


@pytest.fixture(scope="session")
def steps(episode: Path) -> pd.DataFrame:
    return pd.read_parquet(episode / "steps.parquet")


def render_cli(*args: str | Path, env: dict[str, str] | None = None
               ) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sim.render", *map(str, args)], cwd=REPO,
                          capture_output=True, text=True, env=env, check=False, timeout=300)


def colour_mask(image: np.ndarray, colour: tuple[int, int, int], tolerance: int = 8
                ) -> np.ndarray:
    return np.abs(image.astype(int) - np.array(colour)).max(axis=-1) <= tolerance


def pixel_of(xy: np.ndarray, centre: np.ndarray, scale: float, size: tuple[int, int]
             ) -> np.ndarray:
    """Where world ``xy`` (m) lands in a view ``size`` px centred on ``centre``, ``scale``
    px per m (the view's y axis points down)."""
    return np.array([size[0] / 2 + (xy[0] - centre[0]) * scale,
                     size[1] / 2 - (xy[1] - centre[1]) * scale])


def box_region(image: np.ndarray, pixel: np.ndarray, scale: float) -> np.ndarray:
    """Mask of a 5 x 1.8 m vehicle's box around ``pixel``, with 0.6 m to spare (yaw, lines)."""
    rows, cols = np.indices(image.shape[:2])
    return ((np.abs(cols - pixel[0]) <= 3.1 * scale) & (np.abs(rows - pixel[1]) <= 1.5 * scale))


def centroid(mask: np.ndarray) -> np.ndarray:
    rows, cols = np.nonzero(mask)
    return np.array([cols.mean(), rows.mean()])


def assert_victim_centred(image: np.ndarray, scale: float) -> None:
    """The victim's box (its colour, in the box-sized window at the centre) is at the centre."""
    size = (image.shape[1], image.shape[0])
    middle = np.array(size) / 2
    inside = colour_mask(image, VICTIM_COLOR) & box_region(image, middle, scale)
    assert inside.sum() > 10 * scale, inside.sum()  # an outline of 14 m, lines 0.6 m wide
    np.testing.assert_allclose(centroid(inside), middle, atol=3.0)


def row_at(steps: pd.DataFrame, t: float) -> pd.Series:
    return steps.loc[(steps["time"] - t).abs().idxmin()]


# -- reading the recording (no viewer) ----------------------------------------------------


def test_the_victims_position_is_read_from_the_recording(episode: Path, steps) -> None:
    recording = read_recording(episode / "recording.rrd")
    assert recording.name == "phantom_cut_in-seed1"
    np.testing.assert_allclose(recording.times, steps["time"], atol=1e-9)
    for _, row in steps.iloc[:-1:10].iterrows():
        # the box centre, float32 in the file; between two steps the viewer shows the earlier
        np.testing.assert_allclose(recording.victim_at(row["time"]), [row["x"], row["y"]],
                                   atol=1e-3)
        np.testing.assert_allclose(recording.victim_at(row["time"] + 0.05),
                                   [row["x"], row["y"]], atol=1e-3)


def test_key_moments_are_the_episodes_events(episode: Path, steps) -> None:
    summary = json.loads((episode / "episode.json").read_text())
    moments = key_moments(read_recording(episode / "recording.rrd"))
    by_time = {round(m.time, 6): m.captions for m in moments}
    assert list(by_time) == sorted(by_time)  # one frame per time, in order
    start = summary["adversary"]["start"]["time"]
    attack = steps.loc[steps["attack_J"].notna(), "time"].min()
    ttc = summary["metrics"]["min_ttc"]["min"]
    ttc_time = steps.loc[steps["min_ttc"] == ttc, "time"].min()
    assert "adversary enters" in by_time[round(start, 6)]
    assert "first attack tick" in by_time[round(attack, 6)]
    assert f"min TTC {ttc:.1f} s" in by_time[round(ttc_time, 6)]
    assert by_time[round(steps["time"].max(), 6)][-1] == "end"
    # every metric that fired, at its first firing (episode.json), named as in the event log
    assert summary["fired"]
    for name in summary["fired"]:
        first = round(summary["metrics"][name]["first_fire_time"], 6)
        assert any(c.startswith(name.replace("_", " ")) for c in by_time[first]), (name, by_time)
    # nothing else; hard and emergency braking fire at one step: one frame with both
    fired = [summary["metrics"][name]["first_fire_time"] for name in summary["fired"]]
    assert set(by_time) == {round(t, 6) for t in
                            [start, attack, ttc_time, steps["time"].max(), *fired]}


def test_moments_of_a_recording_without_events(tmp_path: Path) -> None:
    recorder = EpisodeRecorder(tmp_path / "quiet.rrd", straight_road(), "quiet", [])
    for step in range(5):
        world = make_world([{"id": "ego", "x": 10.0 + step, "y": 0.0}], step=step)
        recorder.log_step(world, "ego", None, None, None, None, {}, [])
    recorder.close()
    (moment,) = key_moments(read_recording(tmp_path / "quiet.rrd"))
    assert moment.captions == ("end",) and moment.time == pytest.approx(0.4)


def test_map_only_keeps_the_map_view_framed_on_the_bounds() -> None:
    """On the viewer-control form of a blueprint (as ``ViewerClient.get_blueprint`` reads
    it): the map alone in the root container, the panels kept, the y range mirrored."""
    map_view, plot, tabs = "/view/m", "/view/p", "/container/t"
    blueprint = {
        "/viewport": {"ViewportBlueprint": {"root_container": "r"}},
        "/container/r": {"ContainerBlueprint": {"container_kind": "Horizontal",
                                                "contents": ["view/m", "container/t"]}},
        tabs: {"ContainerBlueprint": {"container_kind": "Tabs", "contents": ["view/p"]}},
        map_view: {"ViewBlueprint": {"class_identifier": "2D", "display_name": "map"}},
        f"{map_view}/ViewContents": {"ViewContents": {"query": "/world/**"}},
        plot: {"ViewBlueprint": {"class_identifier": "TimeSeries", "display_name": "TTC (s)"}},
        f"{plot}/TimeAxis": {"TimeAxis": {}},
        "/time_panel": {"TimePanelBlueprint": {"state": "Collapsed"}},
    }
    framed = map_only(blueprint, (10.0, 700.0, 90.0, 745.0))
    assert framed["/container/r"]["ContainerBlueprint"]["contents"] == ["view/m"]
    assert not {tabs, plot, f"{plot}/TimeAxis"} & set(framed)
    assert framed["/time_panel"] == blueprint["/time_panel"]
    assert framed[f"{map_view}/ViewContents"] == blueprint[f"{map_view}/ViewContents"]
    assert framed[f"{map_view}/VisualBounds2D"] == {"VisualBounds2D": {"range": {
        "x_range": [10.0, 90.0], "y_range": [-745.0, -700.0]}}}
    with pytest.raises(ValueError, match="no view named 'map'"):
        map_only({key: value for key, value in blueprint.items() if key != map_view},
                 (0.0, 0.0, 1.0, 1.0))


# -- errors: exit 2 before the viewer starts -----------------------------------------------


def expect_exit_2(capsys: pytest.CaptureFixture, *args: str | Path, says: str) -> None:
    assert main([str(a) for a in args]) == 2
    captured = capsys.readouterr()
    assert says in captured.err and not captured.out, captured.err


def test_a_missing_recording_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    expect_exit_2(capsys, tmp_path / "nope.rrd", "--strip", says="nope.rrd does not exist")
    assert not list(tmp_path.iterdir())


def test_a_corrupt_recording_exits_2(episode: Path, tmp_path: Path,
                                     capsys: pytest.CaptureFixture) -> None:
    garbage = tmp_path / "garbage.rrd"
    garbage.write_bytes(b"not a recording" * 100)
    expect_exit_2(capsys, garbage, "--time", "1", says="cannot read recording")
    # a file cut short inside a message, as by a crash while writing: 60 bytes end inside
    # the first one (12 bytes of file header, 16 of message header, then its payload of
    # about 100). A cut at half the file once fell where the reader took what came before
    # as a whole recording, and the strip of it was drawn (exit 0): cuts between messages
    # are valid shorter recordings
    cut = tmp_path / "cut.rrd"
    cut.write_bytes((episode / "recording.rrd").read_bytes()[:60])
    expect_exit_2(capsys, cut, "--strip", says="cannot read recording")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cut.rrd", "garbage.rrd"]


def test_a_time_outside_the_recording_exits_2(episode: Path, tmp_path: Path,
                                              capsys: pytest.CaptureFixture) -> None:
    rrd = episode / "recording.rrd"
    for t in ("99", "0.1", "-3"):
        expect_exit_2(capsys, rrd, "--time", t, "--out", tmp_path / "x.png",
                      says=f"time {float(t):g} s is outside the recording (0.2 to 8.2 s")
    assert not (tmp_path / "x.png").exists()


def test_a_recording_without_a_victim_exits_2(tmp_path: Path,
                                              capsys: pytest.CaptureFixture) -> None:
    other = rr.RecordingStream("someone-else", recording_id="other")
    other.save(tmp_path / "other.rrd")
    other.log("world/map/lanes", rr.LineStrips2D([[[0, 0], [10, 0]]]), static=True)
    other.flush()
    other.disconnect()
    expect_exit_2(capsys, tmp_path / "other.rrd", "--strip", says="holds no victim")
    recorder = EpisodeRecorder(tmp_path / "absent.rrd", straight_road(), "absent", [])
    for step in range(3):
        world = make_world([{"id": "v0", "x": 10.0, "y": 0.0}], step=step)
        recorder.log_step(world, "ego", None, None, None, None, {}, [])
    recorder.close()
    expect_exit_2(capsys, tmp_path / "absent.rrd", "--time", "0.1",
                  says="holds no victim (it is never on the road)")


def test_a_time_with_the_victim_off_the_road_exits_2(tmp_path: Path,
                                                     capsys: pytest.CaptureFixture) -> None:
    recorder = EpisodeRecorder(tmp_path / "gone.rrd", straight_road(), "gone", [])
    for step in range(10):  # the victim arrives and leaves the road after 0.4 s
        world = make_world([{"id": "ego" if step < 5 else "v0", "x": 10.0, "y": 0.0}],
                           step=step)
        recorder.log_step(world, "ego", None, None, None, None, {}, [])
    recorder.close()
    expect_exit_2(capsys, tmp_path / "gone.rrd", "--time", "0.8",
                  says="the victim is not on the road at 0.8 s (it is from 0 to 0.4 s)")


@pytest.mark.parametrize("option", [["--size", "10x10"], ["--size", "wide"],
                                    ["--radius", "0"], ["--radius", "nan"], ["--time", "inf"],
                                    []])
def test_bad_options_exit_2(episode: Path, option: list[str],
                            capsys: pytest.CaptureFixture) -> None:
    args = [str(episode / "recording.rrd"), *option]
    if "--time" not in option:
        args.append("--strip" if option else "")  # [] alone: neither --time nor --strip
    with pytest.raises(SystemExit) as exited:
        main([a for a in args if a])
    assert exited.value.code == 2
    assert "error:" in capsys.readouterr().err


def test_an_output_under_a_file_exits_3(episode: Path, tmp_path: Path,
                                        capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "file").write_text("")
    assert main([str(episode / "recording.rrd"), "--strip", "--out",
                 str(tmp_path / "file" / "strip.png")]) == 3
    assert "cannot create" in capsys.readouterr().err


# -- rendered by the real viewer -------------------------------------------------------------


@needs_viewer
def test_the_view_at_a_time_is_centred_on_the_victim(episode: Path, steps) -> None:
    """Default size and radius, written beside the recording; the victim at the centre, the
    adversary where the recording has it relative to the victim, the road, two labels apart."""
    done = render_cli(episode / "recording.rrd", "--time", "5.6")
    assert done.returncode == 0, done.stderr[-2000:]
    png = episode / "render-5.6.png"
    assert done.stdout.strip() == str(png)
    image = np.asarray(Image.open(png).convert("RGB"))
    assert (image.shape[1], image.shape[0]) == FRAME_SIZE and image.std() > 10
    assert colour_mask(image, LANE_COLOR).mean() > 0.1  # the 4-lane street crosses the view
    scale = max(FRAME_SIZE) / (2 * DEFAULT_RADIUS)  # 16 px/m
    assert_victim_centred(image, scale)
    row = row_at(steps, 5.6)
    victim = np.array([row["x"], row["y"]])
    adversary = pixel_of(np.array([row["adversary_x"], row["adversary_y"]]), victim, scale,
                         FRAME_SIZE)
    red = colour_mask(image, ADVERSARY_COLOR)
    adversary_box = box_region(image, adversary, scale)
    assert (red & adversary_box).sum() > 10 * scale
    np.testing.assert_allclose(centroid(red & adversary_box), adversary, atol=4.0)
    # label text: the roles' colours outside their boxes; each label's box (text + 6 px)
    victim_box = box_region(image, np.array(FRAME_SIZE) / 2, scale)
    labels = []
    for mask in (colour_mask(image, VICTIM_COLOR) & ~victim_box, red & ~adversary_box):
        rows, cols = np.nonzero(mask)
        assert 20 < len(rows) < 2000  # a word, not a line
        labels.append((cols.min() - 6, rows.min() - 6, cols.max() + 6, rows.max() + 6))
    (vx0, vy0, vx1, vy1), (ax0, ay0, ax1, ay1) = labels
    assert vx1 < ax0 or ax1 < vx0 or vy1 < ay0 or ay1 < vy0, labels  # apart
    assert vy0 > image.shape[0] / 2 and ay1 < adversary[1]  # victim's below, adversary's above


@needs_viewer
def test_views_follow_the_victim(episode: Path) -> None:
    """At the first and the last step, 64 m apart, the victim is at the centre of both."""
    size = (480, 270)
    with MapRenderer(episode / "recording.rrd", size) as renderer:
        first, last = renderer.recording.times[[0, -1]]
        images = [np.asarray(renderer.render(t)) for t in (first, last)]
        moved = renderer.recording.victim_at(last) - renderer.recording.victim_at(first)
    assert np.linalg.norm(moved) > DEFAULT_RADIUS  # out of a frame that stayed at the first
    for image in images:
        assert (image.shape[1], image.shape[0]) == size
        assert_victim_centred(image, max(size) / (2 * DEFAULT_RADIUS))
    assert np.abs(images[0].astype(int) - images[1]).mean() > 1.0


@needs_viewer
def test_the_strip_holds_one_frame_per_key_moment(episode: Path, tmp_path: Path) -> None:
    """``--strip --radius 20 --size 400x225``: the episode's moments (4 to 6 here: the
    adversary's entry, the first attack tick, the braking, the smallest TTC, the end; some
    may share a time) in a 3 x 2 grid, the cells past them empty; each frame centred on the
    victim at 10 px/m, twice the default zoom."""
    out = tmp_path / "nested" / "strip.png"
    done = render_cli(episode / "recording.rrd", "--strip", "--radius", "20", "--size",
                      "400x225", "--out", out)
    assert done.returncode == 0, done.stderr[-2000:]
    assert done.stdout.strip() == str(out)
    moments = key_moments(read_recording(episode / "recording.rrd"))
    count = len(moments)
    assert 4 <= count <= 6
    image = np.asarray(Image.open(out).convert("RGB"))
    size, scale = (400, 225), 400 / (2 * 20)
    assert image.shape[1] == 3 * (size[0] + 12) + 12
    cells = frame_origins(6, size)
    assert image.shape[0] > cells[-1][1] + size[1] + 30  # the legend below the grid
    length = victim_length(episode / "recording.rrd")
    for x, y in cells[:count]:
        frame = image[y:y + size[1], x:x + size[0]]
        assert_victim_centred(frame, scale)
        middle = colour_mask(frame, VICTIM_COLOR) & box_region(frame, np.array(size) / 2, scale)
        cols = np.nonzero(middle)[1]
        assert cols.max() - cols.min() == pytest.approx((length + 0.6) * scale, abs=3)
        caption = image[y - 30:y - 4, x:x + size[0]]
        assert (caption.max(axis=-1) > 150).sum() > 50  # a caption's text
    for x, y in cells[count:]:
        assert (image[y:y + size[1], x:x + size[0]] == BACKGROUND).all()


def victim_length(rrd: Path) -> float:
    """m, the victim's box length in the recording (its first row)."""
    for chunk in rc.RrdReader(rrd).stream():
        if str(chunk.entity_path) == "/world/victim" and not chunk.is_static:
            (box,) = chunk.to_record_batch().column("LineStrips2D:strips")[0].as_py()
            return float(np.linalg.norm(np.subtract(box[0], box[1])))
    raise AssertionError("no victim")


@needs_viewer
def test_a_viewer_without_a_graphics_adapter_exits_1_naming_the_driver(
        episode: Path, tmp_path: Path) -> None:
    """The real viewer, with Vulkan as its only backend and no Vulkan driver to load."""
    env = {**os.environ, "WGPU_BACKEND": "vulkan",
           "VK_ICD_FILENAMES": str(tmp_path / "none.json")}
    done = render_cli(episode / "recording.rrd", "--time", "1", "--out", tmp_path / "x.png",
                      env=env)
    assert done.returncode == 1
    assert "apt-get install mesa-vulkan-drivers" in done.stderr
    assert "No graphics adapter" in done.stderr
    assert not (tmp_path / "x.png").exists()
