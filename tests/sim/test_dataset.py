"""SUMO -> Apolloscape track files: format, lateral motion, determinism, cache."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from sim.dataset import DatasetParams, count_windows, generate, main
from tests.sim.conftest import SCENARIOS

SCENE = SCENARIOS / "urban_grid.yaml"
PARAMS = DatasetParams(seed=2, duration=40.0, warmup=30.0, chunk=15.0)


@pytest.fixture(scope="module")
def generated(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, dict]:
    return generate(SCENE, PARAMS, tmp_path_factory.mktemp("tracks"))


def _rows(folder: Path, meta: dict) -> np.ndarray:
    return np.concatenate([np.loadtxt(folder / name, ndmin=2) for name in meta["files"]])


@pytest.mark.slow
def test_apolloscape_format(generated: tuple[Path, dict]) -> None:
    folder, meta = generated
    assert folder.name.startswith("urban_grid-seed2-")
    assert meta["files"] == ["part-000.txt", "part-001.txt", "part-002.txt"]  # 15 s + 15 s + 10 s
    rows = _rows(folder, meta)
    assert rows.shape[1] == 10
    frames = np.unique(rows[:, 0])
    np.testing.assert_array_equal(frames, np.arange(80))  # consecutive at 2 Hz
    assert np.all(rows[:, 1] == np.round(rows[:, 1])) and rows[:, 1].min() == 1
    assert set(np.unique(rows[:, 2])) <= {1.0, 2.0}
    assert np.all(np.abs(rows[:, 9]) <= np.pi + 1e-3)
    first = (folder / "part-000.txt").read_text().splitlines()[0].split()
    assert first[0] == "0" and len(first) == 10


@pytest.mark.slow
def test_heading_matches_the_motion(generated: tuple[Path, dict]) -> None:
    folder, meta = generated
    rows = _rows(folder, meta)
    errors = []
    for oid in np.unique(rows[:, 1])[:30]:
        track = rows[rows[:, 1] == oid]
        step = np.diff(track[:, 3:5], axis=0)
        moving = np.linalg.norm(step, axis=1) > 2.0
        direction = np.arctan2(step[moving, 1], step[moving, 0])
        errors += list(np.angle(np.exp(1j * (direction - track[1:][moving, 9]))))
    errors = np.abs(errors)
    assert len(errors) > 50
    assert np.median(errors) < 0.02  # straight driving: heading = direction of motion
    assert np.percentile(errors, 95) < 0.5  # turns at junctions differ by the chord


@pytest.mark.slow
def test_there_is_lateral_motion_within_lanes(generated: tuple[Path, dict]) -> None:
    folder, meta = generated
    rows = _rows(folder, meta)
    # grid streets run along x or y: the lateral coordinate of a straight-driving car wanders
    lateral = []
    for oid in np.unique(rows[:, 1]):
        track = rows[rows[:, 1] == oid]
        east_west = np.abs(np.cos(track[:, 9])) > 0.999
        if east_west.sum() > 6:
            lateral.append(np.ptp(track[east_west, 4]))
    assert max(lateral) > 0.2
    assert meta["moving_windows_12"] > 500


@pytest.mark.slow
def test_same_seed_same_bytes_and_cache_reuse(generated: tuple[Path, dict],
                                              tmp_path: Path) -> None:
    folder, meta = generated
    again, meta_again = generate(SCENE, PARAMS, tmp_path)
    assert again.name == folder.name and meta_again == meta
    for name in [*meta["files"], "meta.json"]:
        assert (again / name).read_bytes() == (folder / name).read_bytes()
    (again / "part-000.txt").write_text("cached\n")
    assert generate(SCENE, PARAMS, tmp_path)[0] == again
    assert (again / "part-000.txt").read_text() == "cached\n"  # reused, not regenerated
    for damage in ("part-001.txt", "meta.json"):  # damaged: generated again, not reused
        (again / damage).unlink()
        generate(SCENE, PARAMS, tmp_path)
        for name in [*meta["files"], "meta.json"]:
            assert (again / name).read_bytes() == (folder / name).read_bytes()


@pytest.mark.slow
def test_other_seed_other_folder(tmp_path: Path) -> None:
    other = DatasetParams(seed=3, duration=2.0, warmup=5.0, chunk=15.0)
    folder, meta = generate(SCENE, other, tmp_path)
    assert folder.name.startswith("urban_grid-seed3-") and meta["frames"] == 4


def test_count_windows_needs_consecutive_moving_frames() -> None:
    moving = {1: [(k, 2.0 * k, 0.0) for k in range(13)]}
    assert count_windows(moving) == 2
    standing = {1: [(k, 0.0, 0.0) for k in range(13)]}
    assert count_windows(standing) == 0
    gap = {1: [(k, 2.0 * k, 0.0) for k in range(13) if k != 6]}
    assert count_windows(gap) == 0


def test_cli_rejects_bad_options(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main(["--scene", str(SCENE), "--duration", "-1", "--out", str(tmp_path)]) == 2
    assert "--duration" in capsys.readouterr().err
    bad = tmp_path / "bad.yaml"
    bad.write_text("network: {}\n")
    assert main(["--scene", str(bad), "--out", str(tmp_path)]) == 2


@pytest.mark.slow
def test_cli_writes_meta(tmp_path: Path) -> None:
    assert main(["--scene", str(SCENE), "--seed", "2", "--duration", "1", "--warmup", "2",
                 "--out", str(tmp_path)]) == 0
    (meta,) = tmp_path.glob("urban_grid-seed2-*/meta.json")
    assert json.loads(meta.read_text())["frames"] == 2
