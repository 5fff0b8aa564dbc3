"""``python -m sim.sweep``: local pool and Ray give the same files; kills, Ctrl-C, a second
driver and failing episodes lose and duplicate nothing (real SUMO episodes)."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import pytest

from sim.sweep import SweepFolder, main
from sim.sweep_job import EXIT_CRASHED, JobOutcome, remove_orphan_folders, run_job
from sim.sweep_spec import load_sweep
from tests.sim.conftest import MINIMAL, REPO

pytestmark = pytest.mark.slow  # sweeps of SUMO episodes in subprocesses, Ray

SUMO_FAILS = MINIMAL.replace("name: minimal", "name: sumo_fails") + (
    "demand: {route_files: [late.rou.xml]}\n")
LATE_VEHICLE = ('<routes><vehicle id="late" depart="1"><route edges="A1B1 A0B0"/></vehicle>'
                "</routes>\n")
"""A demand vehicle whose route is broken: SUMO fails when it loads it, 1 s into the run
(partial results, exit 1)."""


def _write_sweep(folder: Path, text: str) -> Path:
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "good.yaml").write_text(MINIMAL)
    (folder / "sumo_fails.yaml").write_text(SUMO_FAILS)
    (folder / "late.rou.xml").write_text(LATE_VEHICLE)
    path = folder / "sweep.yaml"
    path.write_text(text)
    return path


def _rows(out: Path) -> list[dict]:
    return [json.loads(line) for line in (out / "index.jsonl").read_text().splitlines()]


def _last_rows(out: Path) -> dict[str, dict]:
    return {row["key"]: row for row in _rows(out)}


def _exactly_once(out: Path, sweep: Path) -> None:
    """Every job of ``sweep`` done, its folder there once, nothing half-written left."""
    keys = {job.key for job in load_sweep(sweep).jobs}
    last = _last_rows(out)
    assert set(last) == keys and all(row["status"] == "done" for row in last.values())
    assert {p.name for p in (out / "runs").iterdir()} == keys
    for key in keys:
        assert json.loads((out / "runs" / key / "episode.json").read_text())["error"] is None


@pytest.fixture(scope="module")
def local_sweep(tmp_path_factory: pytest.TempPathFactory) -> tuple[Path, Path, int]:
    """Two scenes x two seeds on two local workers: the good scene and one where SUMO fails."""
    folder = tmp_path_factory.mktemp("sweep")
    sweep = _write_sweep(folder, "scenes: [good.yaml, sumo_fails.yaml]\nseeds: [1, 2]\n"
                                 "duration: 2\n")
    out = folder / "out"
    status = main([str(sweep), "--out", str(out), "--workers", "2"])
    return sweep, out, status


def test_a_failing_episode_is_recorded_and_the_sweep_goes_on(local_sweep) -> None:
    _, out, status = local_sweep
    assert status == 1
    last = _last_rows(out)
    assert sorted(last) == ["minimal-seed1", "minimal-seed2", "sumo_fails-seed1",
                            "sumo_fails-seed2"]
    failed = last["sumo_fails-seed1"]
    assert (failed["status"], failed["exit_code"], failed["lost"]) == ("failed", 1, False)
    assert "SUMO failed mid-run" in failed["error"] and "No connection" in failed["error"]
    partial = json.loads((out / failed["path"] / "episode.json").read_text())
    assert partial["end_reason"] == "error"  # its partial results are kept
    assert last["minimal-seed1"]["status"] == "done"
    assert "sumo_fails-seed1" in (out / "report" / "report.md").read_text()  # listed


def test_resume_runs_nothing_twice_and_a_plain_rerun_is_refused(
        local_sweep, capsys: pytest.CaptureFixture) -> None:
    sweep, out, _ = local_sweep
    assert main([str(sweep), "--out", str(out)]) == 2
    assert "already holds a sweep (index.jsonl); pass --resume" in capsys.readouterr().err
    rows = len(_rows(out))
    assert main([str(sweep), "--out", str(out), "--resume", "--no-report"]) == 1
    assert "4 jobs, 0 to run (4 done before)" in capsys.readouterr().out
    assert len(_rows(out)) == rows
    assert main([str(sweep), "--out", str(out), "--resume", "--retry-failed",
                 "--no-report"]) == 1
    assert len(_rows(out)) == rows + 2  # the two failed ones ran again, nothing else
    assert len(_last_rows(out)) == 4


def test_resume_refuses_a_sweep_file_that_changed_what_its_jobs_are(
        local_sweep, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    """A resume after the duration was changed ran the new variant at 8 s beside the old
    at 15 s, under one sweep, and the report read the difference as the defence's."""
    sweep, out, _ = local_sweep
    copy = tmp_path / "out"
    shutil.copytree(out, copy)
    longer = sweep.with_name("longer.yaml")
    longer.write_text(sweep.read_text().replace("duration: 2\n", "duration: 3\n"))
    assert main([str(longer), "--out", str(copy), "--resume", "--no-report"]) == 2
    err = capsys.readouterr().err
    assert "job minimal-seed1 was run with another duration" in err and "(4 job(s)" in err
    more = sweep.with_name("more.yaml")  # more seeds: the jobs that ran are the same ones
    more.write_text(sweep.read_text().replace("seeds: [1, 2]", "seeds: [1, 2, 3]"))
    assert main([str(more), "--out", str(copy), "--resume", "--no-report"]) == 1
    assert "6 jobs, 2 to run (4 done before)" in capsys.readouterr().out


def test_ray_gives_the_same_files_as_the_local_pool(local_sweep, tmp_path: Path) -> None:
    sweep, local, _ = local_sweep
    out = tmp_path / "ray"
    assert main([str(sweep), "--out", str(out), "--backend", "ray", "--workers", "2",
                 "--no-report"]) == 1
    assert _last_rows(out).keys() == _last_rows(local).keys()
    for key, row in _last_rows(local).items():
        assert _last_rows(out)[key]["status"] == row["status"]
        for name in ("episode.json", "steps.parquet"):
            assert (out / "runs" / key / name).read_bytes() == \
                (local / "runs" / key / name).read_bytes(), (key, name)


def _default_sigint() -> None:
    """In the child: SIGINT as a terminal delivers it (a suite started in the background by
    a shell inherits it ignored, and Python then never raises KeyboardInterrupt)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _start_sweep(sweep: Path, out: Path, tmp: Path, *extra: str) -> subprocess.Popen:
    return subprocess.Popen(
        [sys.executable, "-m", "sim.sweep", str(sweep), "--out", str(out), "--workers", "1",
         "--no-report", *extra], cwd=REPO, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
        text=True, env={**os.environ, "TMPDIR": str(tmp)}, preexec_fn=_default_sigint)


def _wait_for(condition, process: subprocess.Popen, seconds: float = 120) -> None:
    deadline = time.monotonic() + seconds
    while not condition():
        assert process.poll() is None and time.monotonic() < deadline, process.communicate()
        time.sleep(0.02)


def test_a_killed_worker_then_resume_gives_every_episode_once(tmp_path: Path) -> None:
    sweep = _write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: [1, 2, 3]\nduration: 25\n")
    out, tmp = tmp_path / "out", tmp_path / "tmp"
    tmp.mkdir()
    driver = _start_sweep(sweep, out, tmp)
    _wait_for(lambda: list(tmp.glob("ta4tp-job-*")), driver)
    worker = int(next(tmp.glob("ta4tp-job-*")).name.split("-")[2])
    os.kill(worker, signal.SIGKILL)
    _, err = driver.communicate(timeout=300)
    assert driver.returncode == 1, err
    lost = [row for row in _rows(out) if row["lost"]]
    assert len(lost) == 1 and "died (signal 9 (SIGKILL))" in lost[0]["error"]
    assert sum(row["status"] == "done" for row in _rows(out)) == 2  # the others ran on
    again = _start_sweep(sweep, out, tmp, "--resume")
    assert again.wait(timeout=300) == 0
    _exactly_once(out, sweep)
    assert list(tmp.iterdir()) == []  # no worker's temporary folder left


def test_ctrl_c_stops_the_sweep_and_resume_finishes_it(tmp_path: Path) -> None:
    sweep = _write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: [1, 2, 3, 4, 5, 6]\n"
                                   "duration: 25\n")
    out, tmp = tmp_path / "out", tmp_path / "tmp"
    tmp.mkdir()
    driver = _start_sweep(sweep, out, tmp)
    _wait_for(lambda: (out / "index.jsonl").is_file(), driver)
    driver.send_signal(signal.SIGINT)
    _, err = driver.communicate(timeout=120)
    assert driver.returncode == 130, err
    assert "Traceback" not in err and "--resume" in err
    finished = _rows(out)
    assert finished and len(finished) < 6 and all(row["status"] == "done" for row in finished)
    assert list(tmp.iterdir()) == []  # the worker was stopped and cleaned up after itself
    assert main([str(sweep), "--out", str(out), "--resume", "--no-report"]) == 0
    _exactly_once(out, sweep)
    assert len(_rows(out)) == 6


def test_a_second_driver_on_the_same_folder_is_refused(
        tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    sweep = _write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: [1]\nduration: 2\n")
    out = tmp_path / "out"
    driver = _start_sweep(sweep, out, tmp_path)
    _wait_for(lambda: (out / ".sweep.lock").is_file(), driver)
    driver.send_signal(signal.SIGSTOP)
    try:
        assert main([str(sweep), "--out", str(out)]) == 2
    finally:
        driver.send_signal(signal.SIGCONT)
        driver.communicate(timeout=120)
    assert f"is being written by another run (pid {driver.pid})" in capsys.readouterr().err
    assert driver.returncode == 0


def test_an_exception_in_an_episode_is_its_outcome_with_traceback(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    sweep = _write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: [1]\n")

    def crash(*args: object) -> None:
        raise RuntimeError("the predictor returned NaN")

    monkeypatch.setattr("sim.sweep_job.run_folder_contents", crash)
    outcome = run_job(load_sweep(sweep).jobs[0])
    assert outcome.exit_code == EXIT_CRASHED and not outcome.lost
    assert outcome.error == "RuntimeError: the predictor returned NaN"
    assert "Traceback" in outcome.traceback and "crash" in outcome.traceback


def test_a_variants_episode_json_records_what_it_set(tmp_path: Path) -> None:
    sweep = _write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: [1]\nduration: 0.5\n"
                                   "vary: {victim.desired_speed: [9]}\n")
    (job,) = load_sweep(sweep).jobs
    outcome = run_job(job)
    assert outcome.exit_code == 0, outcome.error
    episode = json.loads(outcome.files["episode.json"])
    assert episode["overrides"] == {"victim.desired_speed": 9}


@pytest.mark.parametrize(("args", "message"), [
    (["--address", "x:1"], "--address needs --backend ray"),
    (["--retry-failed"], "--retry-failed needs --resume"),
    (["--workers", "0"], "expected an integer >= 1"),
    (["--out", ""], "expected a folder, got an empty path"),
])
def test_bad_options_exit_2(tmp_path: Path, args: list[str], message: str,
                            capsys: pytest.CaptureFixture) -> None:
    sweep = _write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: [1]\n")
    with pytest.raises(SystemExit) as exit_info:
        main([str(sweep), *args])
    assert exit_info.value.code == 2 and message in capsys.readouterr().err


def test_a_bad_sweep_file_exits_2_naming_it(tmp_path: Path,
                                            capsys: pytest.CaptureFixture) -> None:
    sweep = _write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: many\n")
    assert main([str(sweep), "--out", str(tmp_path / "out")]) == 2
    assert f"error: {sweep}: field 'seeds'" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()


def test_a_row_cut_short_by_a_killed_driver_is_dropped_and_the_next_one_is_whole(
        tmp_path: Path) -> None:
    job = load_sweep(_write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: [1, 2]\n")).jobs
    folder = SweepFolder(tmp_path / "out")
    folder.root.mkdir()
    folder.write(job[0], JobOutcome(key=job[0].key, exit_code=0))
    with folder.index.open("a") as index:
        index.write('{"key": "minimal-seed2", "sta')  # the driver died writing this row
    again = SweepFolder(folder.root)
    again.read_index()
    assert list(again.rows) == ["minimal-seed1"]
    again.write(job[1], JobOutcome(key=job[1].key, exit_code=0))
    assert [row["key"] for row in _rows(folder.root)] == ["minimal-seed1", "minimal-seed2"]


def test_sigterm_stops_a_ray_sweep_as_documented(tmp_path: Path) -> None:
    """Ray's own handler answered SIGTERM with a stack dump and exit 1, and the cancelled
    tasks' job folders stayed in the temporary folder."""
    sweep = _write_sweep(tmp_path, "scenes: [good.yaml]\nseeds: [1, 2, 3, 4, 5, 6]\n"
                                   "duration: 25\n")
    out = tmp_path / "out"
    tmp = Path(tempfile.mkdtemp(prefix="rt", dir="/tmp"))  # Ray's sockets need a short path
    try:
        driver = _start_sweep(sweep, out, tmp, "--backend", "ray")
        _wait_for(lambda: (out / "index.jsonl").is_file(), driver, seconds=300)
        driver.send_signal(signal.SIGTERM)
        _, err = driver.communicate(timeout=180)
        assert driver.returncode == 130, err
        assert "SIGTERM received" not in err and "--backend ray --workers 1 --resume" in err
        assert list(tmp.glob("ta4tp-job-*")) == []
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def test_orphan_job_folders_of_ended_workers_go_and_live_ones_stay(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """A Ray worker killed at the shutdown cannot remove its job folder; on a loaded machine
    one was still exiting (a zombie, or not yet ended) when the driver looked, and its folder
    stayed behind in the temporary folder."""
    monkeypatch.setattr(tempfile, "tempdir", str(tmp_path))
    ended = subprocess.Popen([sys.executable, "-c", "pass"])
    ended.wait()
    zombie = subprocess.Popen([sys.executable, "-c", "pass"])
    deadline = time.monotonic() + 30
    while Path(f"/proc/{zombie.pid}/stat").read_text().rpartition(")")[2].split()[0] != "Z":
        assert time.monotonic() < deadline
        time.sleep(0.05)
    folders = {name: tmp_path / f"ta4tp-job-{pid}-x" for name, pid in
               (("ended", ended.pid), ("zombie", zombie.pid), ("live", os.getpid()))}
    for folder in folders.values():
        folder.mkdir()
    remove_orphan_folders(grace=0.0)
    assert {name for name, folder in folders.items() if folder.exists()} == {"live"}
    zombie.wait()
