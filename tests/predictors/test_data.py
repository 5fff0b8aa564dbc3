"""Scene windows, split rule, kinematic stats and the dataset cache."""

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from predictors import data as data_module
from predictors.apolloscape import read_tracks
from predictors.data import (
    APOLLOSCAPE_DIR,
    KinematicStats,
    load_stats,
    load_windows,
    split_files,
)
from predictors.kinematics import QUANTITIES

EXCERPT_DIR = Path(__file__).parent / "data"
EXCERPT = EXCERPT_DIR / "result_9055_4_frame.txt"


@pytest.fixture(scope="module")
def windows():
    return load_windows("apolloscape", "all", EXCERPT_DIR, cache_dir=None)


def test_shapes_dtypes_and_padding(windows):
    N, A, P, _ = windows.history.shape
    assert (P, windows.F, windows.dt) == (6, 6, 0.5) and N == len(windows) > 0
    assert windows.history.dtype == np.float32 and windows.future.shape == (N, A, 6, 2)
    assert windows.history_mask.shape == (N, A, P) and windows.future_mask.shape == (N, A, 6)
    assert windows.agent_type.shape == windows.focal.shape == (N, A)
    assert len(windows.source) == N and windows.frame.shape == (N,)
    padding = windows.agent_type == 0
    assert not windows.history_mask[padding].any() and not windows.future_mask[padding].any()
    assert (windows.history[~windows.history_mask] == 0).all()
    assert (windows.future[~windows.future_mask] == 0).all()
    # every agent of a window is present at the last observed frame
    assert (windows.history_mask[..., -1] == ~padding).all()


def test_windows_match_the_raw_file(windows):
    tracks = read_tracks(EXCERPT)
    for n in (0, len(windows) - 1):
        t = windows.frame[n]
        ids = np.sort(tracks.object_id[tracks.frame == t])
        assert (windows.agent_type[n] > 0).sum() == len(ids)
        for a, object_id in enumerate(ids):
            for k in range(6):
                rows = np.flatnonzero((tracks.frame == t - 5 + k) & (tracks.object_id == object_id))
                assert windows.history_mask[n, a, k] == (len(rows) == 1)
                if len(rows):
                    np.testing.assert_allclose(windows.history[n, a, k] + windows.origin[n],
                                               tracks.xy[rows[0]], 1e-4)


def test_focal_agents_are_moving_fully_observed_vehicles(windows):
    focal = windows.focal
    assert focal.any(axis=1).all()
    assert np.isin(windows.agent_type[focal], (1, 2)).all()
    assert windows.history_mask[focal].all() and windows.future_mask[focal].all()
    path = np.concatenate([windows.history, windows.future], axis=2)[focal]
    mean_speed = np.linalg.norm(np.diff(path, axis=1), axis=-1).sum(-1) / (11 * 0.5)
    assert (mean_speed >= 0.5).all()
    full = windows.history_mask.all(-1) & windows.future_mask.all(-1)
    moving_vehicles = full & np.isin(windows.agent_type, (1, 2))
    assert (moving_vehicles & ~focal).any()  # parked vehicles are context, not targets


def test_cases_fixed_order_and_subset(windows):
    cases = windows.cases()
    assert cases.shape == (int(windows.focal.sum()), 2)
    assert np.array_equal(cases, cases[np.lexsort((cases[:, 1], cases[:, 0]))])
    part = windows.subset(np.array([2, 0]))
    assert len(part) == 2 and part.source == (windows.source[2], windows.source[0])
    assert np.array_equal(part.history[1], windows.history[0])
    assert len(windows.subset(windows.frame > windows.frame[0])) == len(windows) - 1


def test_same_input_gives_identical_windows(windows, tmp_path):
    again = load_windows("apolloscape", "all", EXCERPT_DIR, cache_dir=tmp_path)
    cached = load_windows("apolloscape", "all", EXCERPT_DIR, cache_dir=tmp_path)
    assert len(list(tmp_path.glob("*.npz"))) == 1
    for other in (again, cached):
        for field in ("history", "history_mask", "future", "future_mask", "agent_type", "focal"):
            assert np.array_equal(getattr(other, field), getattr(windows, field)), field
        assert other.source == windows.source and other.stats == windows.stats


def test_cache_key_follows_file_content(tmp_path):
    folder = tmp_path / "d"
    folder.mkdir()
    shutil.copy(EXCERPT, folder)
    load_windows("apolloscape", "all", folder, cache_dir=tmp_path / "c")
    lines = EXCERPT.read_text().splitlines()
    (folder / EXCERPT.name).write_text("\n".join(lines[:-20]) + "\n")
    fewer = load_windows("apolloscape", "all", folder, cache_dir=tmp_path / "c")
    assert len(list((tmp_path / "c").glob("*.npz"))) == 2
    assert fewer.history.size > 0


def test_split_rule_is_fixed_and_disjoint():
    names = [f"f{i:02d}.txt" for i in range(12)]
    split = split_files(list(reversed(names)))
    assert split["val"] == ["f03.txt", "f08.txt"] and split["test"] == ["f04.txt", "f09.txt"]
    parts = [set(split[s]) for s in ("train", "val", "test")]
    assert sum(map(len, parts)) == 12 and set().union(*parts) == set(names)
    assert not (parts[0] & parts[1] or parts[0] & parts[2] or parts[1] & parts[2])


@pytest.mark.skipif(not APOLLOSCAPE_DIR.is_dir(), reason="shared Apolloscape data not present")
def test_apolloscape_split_matches_the_docstring():
    _, test_files = data_module.dataset_files("apolloscape", "test")
    _, val_files = data_module.dataset_files("apolloscape", "val")
    _, train_files = data_module.dataset_files("apolloscape", "train")
    assert len(train_files) == 27 and len(val_files) == len(test_files) == 9
    for name in test_files + val_files:
        assert name.removeprefix("result_").removesuffix("_frame.txt") in data_module.__doc__


def test_stats_sane_and_json_round_trip(windows):
    stats = windows.stats
    for q in QUANTITIES:
        assert np.isfinite(stats.mean[q]) and stats.std[q] > 0 and stats.count[q] > 0
    low, high = stats.bounds(3.0)["speed"]
    assert low < stats.mean["speed"] < high
    assert high - low == pytest.approx(6 * stats.std["speed"])
    assert KinematicStats.from_json(json.loads(json.dumps(stats.to_json()))) == stats
    with pytest.raises(ValueError, match="'std'"):
        KinematicStats.from_json({"mean": stats.mean, "count": stats.count})


def test_shipped_apolloscape_stats():
    stats = load_stats("apolloscape")
    assert 0 < stats.mean["speed"] < 20 and stats.std["lon_acc"] > stats.std["lat_acc"] > 0
    with pytest.raises(FileNotFoundError, match="shipped"):
        load_stats("nope")


def test_bad_names_and_missing_data(tmp_path, monkeypatch):
    with pytest.raises(ValueError, match="unknown dataset 'kitti'"):
        load_windows("kitti", "all", EXCERPT_DIR)
    with pytest.raises(ValueError, match="unknown split 'dev'"):
        load_windows("apolloscape", "dev", EXCERPT_DIR)
    with pytest.raises(FileNotFoundError, match="no .*track files"):
        load_windows("apolloscape", "all", tmp_path)
    monkeypatch.setattr(data_module, "SHIPPED_SUMO_DIR", tmp_path / "a")
    monkeypatch.setattr(data_module, "SUMO_TRACKS_DIR", tmp_path / "b")
    with pytest.raises(FileNotFoundError, match="python -m sim.dataset"):
        load_windows("sumo-6-6", "test")
    monkeypatch.setattr(data_module, "APOLLOSCAPE_DIR", tmp_path / "c")
    with pytest.raises(FileNotFoundError, match="--data-dir"):
        load_windows("apolloscape", "test")


def test_malformed_file_surfaces_through_load_windows(tmp_path):
    (tmp_path / "x.txt").write_text("0 1 1 1 2 0 4 2 1 0\n0 2 1 1 2 0 4 2 1\n")
    with pytest.raises(ValueError, match=r"x.txt:2"):
        load_windows("apolloscape", "all", tmp_path, cache_dir=None)


def test_shipped_sumo_tracks_give_the_same_windows(tmp_path):
    source = tmp_path / "sumo-tracks" / "scene-seed1-abc"
    source.mkdir(parents=True)
    shutil.copy(EXCERPT, source / "tracks.txt")
    (source / "meta.json").write_text("{}")
    (tmp_path / "sumo-tracks" / "other-seed1-def").mkdir()
    shutil.copy(EXCERPT, tmp_path / "sumo-tracks" / "other-seed1-def" / "tracks.txt")
    target = tmp_path / "shipped"
    assert data_module.ship_sumo_tracks(tmp_path / "sumo-tracks", target, "scene-*") == 1
    assert (target / "scene-seed1-abc" / "meta.json").is_file()
    assert not (target / "other-seed1-def").exists()
    packed = target / "scene-seed1-abc" / "tracks.txt.gz"
    first = packed.read_bytes()
    data_module.ship_sumo_tracks(tmp_path / "sumo-tracks", target, "scene-*")
    assert packed.read_bytes() == first  # reproducible bytes
    a = load_windows("sumo-4-12", "all", source, cache_dir=None)
    b = load_windows("sumo-4-12", "all", target, cache_dir=None)
    assert (a.P, a.F) == (4, 12) and a.history.shape[2] == 4 and a.future.shape[2] == 12
    assert np.array_equal(a.history, b.history) and np.array_equal(a.focal, b.focal)
    with pytest.raises(FileNotFoundError, match="python -m sim.dataset"):
        data_module.ship_sumo_tracks(tmp_path / "empty", target)


def test_hidden_files_and_folders_are_not_data(tmp_path):
    shutil.copy(EXCERPT_DIR / "result_9055_4_frame.txt", tmp_path / "a.txt")
    (tmp_path / ".ipynb_checkpoints").mkdir()
    shutil.copy(tmp_path / "a.txt", tmp_path / ".ipynb_checkpoints" / "a-checkpoint.txt")
    (tmp_path / "._a.txt").write_bytes(b"\x00\x05\x16\x07 mac resource fork \xb0")
    _, files = data_module.dataset_files("apolloscape", "all", tmp_path)
    assert files == ["a.txt"]


def test_far_coordinates_give_the_same_windows_in_their_local_frames(tmp_path):
    """UTM-like coordinates lost up to 0.25 m in float32 windows: ADEs, the plausible cases
    and the attack's inputs changed with a translation of the data."""
    lines = [line.split() for line in (EXCERPT_DIR / "result_9055_4_frame.txt").read_text()
             .splitlines() if line.strip()]
    shift = np.array([450_000.0, 4_400_000.0])
    shifted = "".join(" ".join(p[:3] + [repr(float(p[3]) + float(shift[0])),
                                        repr(float(p[4]) + float(shift[1]))] + p[5:]) + "\n"
                      for p in lines)
    (tmp_path / "utm").mkdir()
    (tmp_path / "utm" / "result_9055_4_frame.txt").write_text(shifted)
    near = load_windows("apolloscape", "all", EXCERPT_DIR, cache_dir=None)
    for cache in (tmp_path / "cache", tmp_path / "cache"):  # computed, then from the cache
        far = load_windows("apolloscape", "all", tmp_path / "utm", cache_dir=cache)
        np.testing.assert_allclose(far.origin, near.origin + shift, atol=1.0)  # whole metres
        local = far.history + (far.origin - near.origin - shift)[:, None, None, :].astype(
            np.float32)
        np.testing.assert_allclose(np.where(far.history_mask[..., None], local, 0.0),
                                   near.history, atol=1e-4)
        assert np.abs(far.history).max() < 1000.0


def test_stats_errors_name_the_folder_and_split(tmp_path):
    lines = (EXCERPT_DIR / "result_9055_4_frame.txt").read_text().splitlines()
    pedestrians = "".join(" ".join(p[:2] + ["3"] + p[3:]) + "\n"
                          for p in (line.split() for line in lines if line.strip()))
    (tmp_path / "peds.txt").write_text(pedestrians)
    with pytest.raises(ValueError, match=r"all split: 1 file\(s\), peds.txt\): kinematic stats"):
        load_windows("apolloscape", "all", tmp_path, cache_dir=None)


@pytest.mark.slow
def test_window_cache_follows_ta4tp_cache(tmp_path):
    code = "import predictors.data as d; print(d.CACHE_DIR)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         env={**os.environ, "TA4TP_CACHE": str(tmp_path)}).stdout
    assert out.strip() == str(tmp_path / "windows")


def _windows_of(path: Path):
    from predictors.windows import file_windows

    return file_windows(read_tracks(path), 6, 6, 0.5)


def test_a_gap_in_frame_ids_windows_each_run_alone(tmp_path):
    lines = EXCERPT.read_text().splitlines()
    frames = sorted({int(line.split()[0]) for line in lines if line.strip()})
    cut = frames[len(frames) // 2]
    first_half = [line for line in lines if line.strip() and int(line.split()[0]) < cut]
    second_half = [line for line in lines if line.strip() and int(line.split()[0]) >= cut]
    shift = 10**9 - cut  # the second run starts near frame 1e9
    moved = [" ".join([str(int(line.split()[0]) + shift), *line.split()[1:]])
             for line in second_half]
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    (tmp_path / "gapped").mkdir()
    (tmp_path / "a" / "result_1_1_frame.txt").write_text("\n".join(first_half) + "\n")
    (tmp_path / "b" / "result_1_1_frame.txt").write_text("\n".join(second_half) + "\n")
    gapped = tmp_path / "gapped" / "result_1_1_frame.txt"
    gapped.write_text("\n".join(first_half + moved) + "\n")

    whole = _windows_of(gapped)
    a = _windows_of(tmp_path / "a" / "result_1_1_frame.txt")
    b = _windows_of(tmp_path / "b" / "result_1_1_frame.txt")
    assert len(a.frame) > 0 and len(b.frame) > 0
    assert whole.frame == a.frame + [f + shift for f in b.frame]
    for field in ("history", "future", "history_mask", "future_mask", "agent_type", "focal",
                  "origin"):
        wanted = getattr(a, field) + getattr(b, field)
        for got, want in zip(getattr(whole, field), wanted, strict=True):
            np.testing.assert_array_equal(got, want)


def test_folder_variants_are_read_and_odd_files_are_named(tmp_path):
    """*.TXT and symlinked folders were skipped silently, duplicates counted twice unnoticed,
    and a byte-order mark or a comment line aborted the run."""
    lines = EXCERPT.read_text()
    (tmp_path / "real").mkdir()
    (tmp_path / "data").mkdir()
    (tmp_path / "real" / "result_2_1_frame.txt").write_text(
        "\ufeff# exported by a tool\n" + lines, encoding="utf-8")
    (tmp_path / "data" / "result_1_1_frame.TXT").write_text(lines)
    (tmp_path / "data" / "linked").symlink_to(tmp_path / "real", target_is_directory=True)
    (tmp_path / "data" / "loop").symlink_to(tmp_path / "data", target_is_directory=True)
    (tmp_path / "data" / "zlink").symlink_to(tmp_path / "real", target_is_directory=True)
    (tmp_path / "data" / "notes.csv").write_text("a,b\n")
    (tmp_path / "data" / "README.txt").write_text("Recorded in Beijing, 2 Hz.\n")
    with pytest.warns(UserWarning) as caught:
        folder, files = data_module.dataset_files("apolloscape", "all", tmp_path / "data")
    # the first link in name order is kept, whatever order the file system lists them in
    assert files == ["linked/result_2_1_frame.txt", "result_1_1_frame.TXT"]
    messages = " ".join(str(w.message) for w in caught)
    assert "1 file(s) skipped, not *.txt or *.txt.gz: notes.csv" in messages
    assert read_tracks(folder / files[0]).frame.size == read_tracks(EXCERPT).frame.size
    (tmp_path / "data" / "copy.txt").write_text(lines)
    with pytest.warns(UserWarning, match="result_1_1_frame.TXT is identical to copy.txt"):
        data_module.dataset_files("apolloscape", "all", tmp_path / "data")
