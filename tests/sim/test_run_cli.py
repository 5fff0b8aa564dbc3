"""``python -m sim.run``: outputs, exit codes, bit-for-bit determinism (real SUMO)."""

from __future__ import annotations

import io
import json
import os
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest

from sim.run import main
from tests.sim.conftest import MINIMAL, REPO, SCENARIOS, write_yaml


def run_cli(*args: str | Path, cache: Path) -> subprocess.CompletedProcess:
    return subprocess.run(
        [sys.executable, "-m", "sim.run", *map(str, args)], cwd=REPO, capture_output=True,
        text=True, env={**os.environ, "TA4TP_CACHE": str(cache)}, check=False, timeout=300,
    )


def test_bad_yaml_exits_2_naming_file_and_field(tmp_path: Path, sumo_cache: Path) -> None:
    bad = write_yaml(tmp_path, MINIMAL.replace("lanes: 2,", "lanes: two,"), "bad.yaml")
    done = run_cli(bad, "--out", tmp_path / "out", cache=sumo_cache)
    assert done.returncode == 2
    assert str(bad) in done.stderr and "network.grid.lanes" in done.stderr
    assert not (tmp_path / "out").exists()


def test_malformed_yaml_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    bad = write_yaml(tmp_path, "victim: [\n", "broken.yaml")
    assert main([str(bad)]) == 2
    assert "malformed YAML" in capsys.readouterr().err


def test_bad_option_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    path = write_yaml(tmp_path, MINIMAL)
    assert main([str(path), "--duration", "-3", "--out", str(tmp_path)]) == 2
    assert "--duration" in capsys.readouterr().err


def test_unknown_route_edge_exits_2_before_sumo(tmp_path: Path,
                                                capsys: pytest.CaptureFixture) -> None:
    path = write_yaml(tmp_path, MINIMAL.replace("[A1B1, B1C1]", "[A1B1, nowhere]"))
    assert main([str(path), "--out", str(tmp_path), "--no-record"]) == 2
    err = capsys.readouterr().err
    assert "'victim.route[1]'" in err and "'nowhere'" in err


def test_missing_lane_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    path = write_yaml(tmp_path, MINIMAL + "adversary: {lane_offset: 2}\n")
    assert main([str(path), "--out", str(tmp_path), "--no-record"]) == 2
    assert "'adversary.lane_offset'" in capsys.readouterr().err


def test_same_seed_gives_identical_files(tmp_path: Path, sumo_cache: Path) -> None:
    scene = SCENARIOS / "urban_grid.yaml"
    outputs = []
    for k in range(2):
        out = tmp_path / f"run{k}"
        done = run_cli(scene, "--out", out, "--seed", "4", "--duration", "3", "--no-record",
                       cache=sumo_cache)
        assert done.returncode == 0, done.stderr
        outputs.append(out / "urban_grid-seed4")
    for name in ("steps.parquet", "episode.json"):
        assert (outputs[0] / name).read_bytes() == (outputs[1] / name).read_bytes()
    assert not (outputs[0] / "recording.rrd").exists()  # --no-record
    steps = pd.read_parquet(outputs[0] / "steps.parquet")
    assert len(steps) == 31
    assert {"time", "x", "y", "speed", "accel", "command_accel", "collision",
            "collision_valid"} <= set(steps.columns)
    episode = json.loads((outputs[0] / "episode.json").read_text())
    assert episode["seed"] == 4 and episode["scenario"] == "urban_grid"
    assert episode["error"] is None and isinstance(episode["unsafe"], bool)
    assert set(episode["versions"]) >= {"sumo", "torch", "rerun", "ta4tp_closedloop"}
    assert "collision" in episode["metrics"]


def test_other_seed_gives_other_traffic(tmp_path: Path) -> None:
    steps = []
    for seed in (4, 5):
        assert main([str(SCENARIOS / "urban_grid.yaml"), "--out", str(tmp_path), "--seed",
                     str(seed), "--duration", "2", "--no-record"]) == 0
        steps.append(pd.read_parquet(tmp_path / f"urban_grid-seed{seed}" / "steps.parquet"))
    assert not steps[0][["time", "x"]].equals(steps[1][["time", "x"]])


def test_recording_is_written_and_removed_by_a_run_without(tmp_path: Path) -> None:
    args = [str(SCENARIOS / "cut_in.yaml"), "--out", str(tmp_path), "--duration", "2"]
    assert main(args) == 0
    recording = tmp_path / "cut_in-seed1" / "recording.rrd"
    assert recording.stat().st_size > 0
    assert main([*args, "--no-record"]) == 0
    assert not recording.exists()


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_progress_bar_only_on_a_terminal(tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                                         capsys: pytest.CaptureFixture) -> None:
    args = [str(SCENARIOS / "cut_in.yaml"), "--out", str(tmp_path), "--duration", "2",
            "--no-record"]
    assert main(args) == 0
    assert "sim s" not in capsys.readouterr().err  # not a TTY: no bar
    terminal = _Terminal()
    monkeypatch.setattr(sys, "stderr", terminal)
    assert main(args) == 0
    assert "2.0/2.0 sim s" in terminal.getvalue()


def test_episode_json_names_the_checkpoint_that_was_used(tmp_path: Path) -> None:
    checkpoint = Path(__file__).parents[2] / "predictors" / "checkpoints" / "lstm-apolloscape.pt"
    path = write_yaml(tmp_path, MINIMAL + f"predictor: {{checkpoint: {checkpoint.as_posix()}}}\n")
    assert main([str(path), "--out", str(tmp_path), "--duration", "0.5", "--no-record"]) == 0
    episode = json.loads(next(tmp_path.glob("*-seed*/episode.json")).read_text())
    assert episode["predictor"] == str(checkpoint)  # it said "cv", the name's default


def test_an_out_that_is_a_file_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    (tmp_path / "taken").write_text("")
    path = write_yaml(tmp_path, MINIMAL)
    assert main([str(path), "--out", str(tmp_path / "taken"), "--no-record"]) == 2
    assert "error: --out: cannot create" in capsys.readouterr().err


def test_a_scene_that_stops_mid_run_exits_2_with_its_partial_results(
        tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    text = MINIMAL.replace("lanes: 2,", "lanes: 1,") + (
        "adversary:\n  route: [B1A1]\n  depart: 2.0\n  behaviour: waypoints\n"
        "  waypoint_frame: world\n  waypoints: [[0, 0], [5, 0]]\n")
    scene = write_yaml(tmp_path, text)
    assert main([str(scene), "--out", str(tmp_path / "out"), "--no-record"]) == 2
    assert "stopped mid-run" in capsys.readouterr().err
    run = tmp_path / "out" / "minimal-seed0"
    episode = json.loads((run / "episode.json").read_text())
    assert episode["error_kind"] == "input" and "adversary.waypoints[0]" in episode["error"]
    assert len(pd.read_parquet(run / "steps.parquet")) > 10
