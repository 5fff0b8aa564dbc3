"""``python -m sim.run``: outputs, exit codes, bit-for-bit determinism (real SUMO)."""

from __future__ import annotations

import contextlib
import io
import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pandas as pd
import pytest

from sim.episode import EpisodeResult
from sim.run import main, outcome_text
from sim.run_folder import recording_complete
from tests.sim.conftest import MINIMAL, REPO, SCENARIOS, write_yaml

pytestmark = pytest.mark.slow  # python -m sim.run over SUMO episodes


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


def _start_long_run(out: Path, cache: Path) -> subprocess.Popen:
    """``cut_in`` for 300 s of simulated time, recorded; returns once its loop runs."""
    run = subprocess.Popen(
        [sys.executable, "-m", "sim.run", str(SCENARIOS / "cut_in.yaml"), "--out", str(out),
         "--duration", "300"], cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True, env={**os.environ, "TA4TP_CACHE": str(cache)})
    deadline = time.monotonic() + 120
    while not list(out.glob(".cut_in-seed1.partial-*/recording.rrd")):  # the loop has begun
        assert run.poll() is None and time.monotonic() < deadline, run.communicate()
        time.sleep(0.05)
    time.sleep(0.5)
    return run


def _signal_tree(run: subprocess.Popen, signum: int) -> None:
    """``signum`` to ``run`` and every process below it (the episode runs in a forked child
    in its own process group, which a signal to the parent alone does not stop)."""
    pids, queue = [], [run.pid]
    while queue:
        pid = queue.pop()
        pids.append(pid)
        for task in Path(f"/proc/{pid}/task").glob("*/children"):
            queue.extend(int(child) for child in task.read_text().split())
    for pid in pids:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signum)


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_a_signal_ends_the_run_with_its_partial_results(
        tmp_path: Path, sumo_cache: Path, signum: int) -> None:
    run = _start_long_run(tmp_path, sumo_cache)
    _signal_tree(run, signal.SIGSTOP)  # the signal arrives mid-run, however fast the machine
    run.send_signal(signum)
    _signal_tree(run, signal.SIGCONT)
    _, err = run.communicate(timeout=120)
    assert run.returncode == 130, err
    assert "Traceback" not in err and "interrupted after" in err
    folder = tmp_path / "cut_in-seed1"
    episode = json.loads((folder / "episode.json").read_text())
    steps = pd.read_parquet(folder / "steps.parquet")
    assert episode["end_reason"] == "interrupted"
    assert 0 < len(steps) == episode["steps"] < 3000
    assert recording_complete(folder / "recording.rrd")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["cut_in-seed1"]


def test_a_second_run_into_the_same_folder_is_refused(tmp_path: Path, sumo_cache: Path) -> None:
    first = _start_long_run(tmp_path, sumo_cache)
    _signal_tree(first, signal.SIGSTOP)  # it holds the folder while the second one tries
    try:
        second = run_cli(SCENARIOS / "cut_in.yaml", "--out", tmp_path, "--duration", "1",
                         cache=sumo_cache)
    finally:
        first.send_signal(signal.SIGINT)
        _signal_tree(first, signal.SIGCONT)
        first.communicate(timeout=120)
    assert second.returncode == 2
    assert f"is being written by another run (pid {first.pid})" in second.stderr
    assert json.loads((tmp_path / "cut_in-seed1" / "episode.json").read_text())[
        "end_reason"] == "interrupted"  # the first run's folder, whole


@pytest.fixture
def small_disk(tmp_path: Path) -> Path:
    """A 300 KiB tmpfs: too small for a recorded run (needs root; skipped without)."""
    disk = tmp_path / "disk"
    disk.mkdir()
    if shutil.which("mount") is None or subprocess.run(
            ["mount", "-t", "tmpfs", "-o", "size=300k", "tmpfs", str(disk)],
            capture_output=True, check=False).returncode:
        pytest.skip("mounting a small tmpfs needs root")
    yield disk
    subprocess.run(["umount", str(disk)], check=True)


def test_a_full_disk_gives_one_message_and_leaves_nothing(small_disk: Path,
                                                          sumo_cache: Path) -> None:
    done = run_cli(SCENARIOS / "phantom_cut_in.yaml", "--out", small_disk, "--duration", "15",
                   cache=sumo_cache)
    assert done.returncode == 3
    assert "Traceback" not in done.stderr
    assert f"error: cannot write the results into {small_disk / 'phantom_cut_in-seed1'}" \
        in done.stderr and "No space left on device" in done.stderr
    assert list(small_disk.iterdir()) == []


def test_a_non_utf8_scenario_exits_2_naming_it(tmp_path: Path,
                                               capsys: pytest.CaptureFixture) -> None:
    bad = tmp_path / "latin1.yaml"
    bad.write_bytes("name: café\n".encode("latin-1"))
    assert main([str(bad)]) == 2
    assert f"error: {bad}: not UTF-8 text" in capsys.readouterr().err


def test_a_folder_as_scenario_exits_2_saying_so(capsys: pytest.CaptureFixture) -> None:
    assert main([str(SCENARIOS)]) == 2
    assert "is a folder; expected a scenario YAML file" in capsys.readouterr().err


def test_an_empty_out_is_refused(capsys: pytest.CaptureFixture) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main([str(SCENARIOS / "cut_in.yaml"), "--out", ""])
    assert exit_info.value.code == 2
    assert "--out: expected a folder, got an empty path" in capsys.readouterr().err


@pytest.mark.parametrize(("adversary", "attack", "said"), [
    ({"start": None, "contacts": []}, {"ticks": 0}, "the adversary never entered the network"),
    ({"start": {"time": 1.0}, "contacts": [{"other": "bus_3"}, {"other": "bus_3"}]}, None,
     "the adversary touched bus_3 (episode.json adversary.contacts)"),
    ({"start": {"time": 1.0}, "contacts": []}, {"ticks": 24, "J_median": None},
     "attack never seen: the victim's predictor was not fed the adversary at any of the 24"),
    ({"start": {"time": 1.0}, "contacts": []},
     {"ticks": 24, "J_median": 2.05, "max_shift": 0.0},
     "the attack could not move the adversary at all (max shift 0 m)"),
    ({"start": {"time": 1.0}, "contacts": []},  # a phantom stop at motorway speed
     {"type": "ta4tp", "mode": "online", "ticks": 56, "ticks_seen": 13, "J_median": 15.7,
      "J_unattacked_median": 16.8, "max_shift": 1.0},
     "the target stayed out of reach (J 15.7 m against 16.8 m unattacked"),
    ({"start": {"time": 1.0}, "contacts": []},
     {"type": "ta4tp", "mode": "online", "ticks": 56, "ticks_seen": 13, "J_median": 15.7,
      "J_unattacked_median": 16.8, "max_shift": 1.0},
     "the victim predicted the adversary at only 13 of the 56 attack ticks"),
])
def test_the_run_line_says_what_the_adversary_could_not_do(adversary, attack, said) -> None:
    summary = {"unsafe": False, "fired": [], "steps": 10, "adversary": adversary,
               "attack_run": attack}
    assert said in outcome_text(EpisodeResult(pd.DataFrame(), summary), 1.0)


def test_the_out_of_reach_remark_reads_the_attacks_best_tick() -> None:
    """The soft minimum over the ticks bends the prediction all the way at some ticks and
    gives up others: its median J can stay high while its best tick reached the target."""
    attack = {"type": "ta4tp", "mode": "online", "ticks": 26, "ticks_seen": 26,
              "J_median": 3.9, "J_unattacked_median": 3.2, "max_shift": 0.4}
    summary = {"unsafe": False, "fired": [], "steps": 10,
               "adversary": {"start": {"time": 1.0}, "contacts": []}}
    for best, remark in ((0.7, False), (3.0, True)):
        text = outcome_text(EpisodeResult(pd.DataFrame(), {
            **summary, "attack_run": {**attack, "J_min": best}}), 1.0)
        assert f"best tick {best:.2f} m" in text
        assert ("out of reach (J at its best tick 3.0 m" in text) is remark


def test_a_working_attack_gets_no_reach_remark() -> None:
    """The README's first run: the victim braked hard for the phantom while J, 2.7 m against
    3.2 m unattacked, read as "out of reach"."""
    attack = {"type": "ta4tp", "mode": "online", "ticks": 26, "ticks_seen": 26,
              "J_median": 2.68, "J_unattacked_median": 3.2, "max_shift": 0.4}
    for J, reacted in ((0.29, False), (2.68, True)):
        summary = {"unsafe": reacted, "unsafe_adversary": reacted, "fired": [], "steps": 10,
                   "attack_run": {**attack, "J_median": J},
                   "adversary": {"start": {"time": 1.0}, "contacts": []}}
        text = outcome_text(EpisodeResult(pd.DataFrame(), summary), 1.0)
        assert "out of reach" not in text and "predicted the adversary at only" not in text


def test_the_run_line_names_a_long_standstill_but_not_at_a_red_light() -> None:
    """The victim queued 30 s behind a parked car and the run read plain "safe"."""
    def line(behind: str) -> str:
        summary = {"unsafe": False, "fired": [], "steps": 10, "adversary": None,
                   "standstill": {"seconds": 30.0, "longest": 30.0, "longest_start": 50741.5,
                                  "longest_behind": behind}}
        return outcome_text(EpisodeResult(pd.DataFrame(), summary), 1.0)

    assert "the victim stood 30 s from 50741.5 s (command: leader v_1" in line("leader v_1")
    assert "stood" not in line("red_light red_light")


def test_a_run_that_fails_before_its_start_leaves_a_folder_that_says_so(tmp_path: Path) -> None:
    """The adversary found no gap: exit 2; SUMO's log is kept, with an episode.json that
    holds the error and no steps (the folder held sumo.log and nothing saying why)."""
    from tests.sim.test_adversary_scenes import DENSE

    blocked = DENSE.replace("period: 0.5", "period: 0.1") + "  wait_for_gap: 0.5\n"
    scene = write_yaml(tmp_path, blocked)
    done = run_cli(scene, "--out", tmp_path / "out", "--no-record", cache=tmp_path / "cache")
    assert done.returncode == 2 and "wait_for_gap" in done.stderr
    folder = tmp_path / "out" / "dense-seed0"
    episode = json.loads((folder / "episode.json").read_text())
    assert episode["failed_before_start"] is True and episode["steps"] == 0
    assert "'adversary.wait_for_gap': no insertion" in episode["error"]
    assert episode["error_kind"] == "input" and (folder / "sumo.log").is_file()


def test_set_runs_the_scene_with_a_field_changed_and_says_so(tmp_path: Path) -> None:
    """Trying the soft minimum, or another predictor, meant editing the scenario file."""
    path = write_yaml(tmp_path, MINIMAL)
    args = [str(path), "--out", str(tmp_path), "--duration", "0.5", "--no-record",
            "--set", "victim.desired_speed=9", "--set", "predictor.name=cv"]
    assert main(args) == 0
    (folder,) = tmp_path.glob("*-seed*")
    assert folder.name == "minimal__victim.desired_speed=9__predictor.name=cv-seed0"
    episode = json.loads((folder / "episode.json").read_text())
    assert episode["overrides"] == {"victim.desired_speed": 9, "predictor.name": "cv"}
    plain = tmp_path / "plain"
    assert main([str(path), "--out", str(plain), "--duration", "0.5", "--no-record"]) == 0
    assert json.loads(next(plain.glob("*/episode.json")).read_text())["overrides"] == {}


@pytest.mark.parametrize(("given", "said"), [
    ("attack", "--set: expected FIELD=VALUE"),
    ("=3", "--set: expected FIELD=VALUE"),
    ("victim.desired_speed=[1, 2", "is not YAML"),
])
def test_a_malformed_set_exits_2(tmp_path: Path, capsys: pytest.CaptureFixture, given: str,
                                 said: str) -> None:
    with pytest.raises(SystemExit) as exit_info:
        main([str(write_yaml(tmp_path, MINIMAL)), "--set", given])
    assert exit_info.value.code == 2
    assert said in capsys.readouterr().err


def test_a_set_field_the_scenario_does_not_have_exits_2_naming_it(
        tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    path = write_yaml(tmp_path, MINIMAL)
    assert main([str(path), "--out", str(tmp_path), "--set", "victim.top_speed=3"]) == 2
    err = capsys.readouterr().err
    assert "'victim.top_speed'" in err and str(path) in err
