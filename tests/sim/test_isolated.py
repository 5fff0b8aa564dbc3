"""A run in a child process: its exit code, its write errors, a crash, a stop."""

from __future__ import annotations

import errno
import os
import signal
import time
from pathlib import Path

import pytest

from sim import run as run_module
from sim.isolated import CRASH_STATUS, can_fork, died_text, run_in_child
from tests.sim.conftest import SCENARIOS

pytestmark = pytest.mark.skipif(not can_fork(), reason="runs in this process without fork")


def _never() -> bool:
    return False


def test_the_childs_exit_code_comes_back() -> None:
    assert run_in_child(lambda: 7, _never, "the run", Path("x")) == 7


def test_a_write_error_in_the_child_is_raised_here() -> None:
    def full() -> int:
        raise OSError(errno.ENOSPC, "No space left on device", "steps.parquet")

    with pytest.raises(OSError) as caught:
        run_in_child(full, _never, "the run", Path("x"))
    assert (caught.value.errno, caught.value.filename) == (errno.ENOSPC, "steps.parquet")


def test_a_child_that_dies_is_an_error_naming_the_run_and_the_signal(capsys) -> None:
    def crash() -> int:
        os.kill(os.getpid(), signal.SIGSEGV)
        return 0

    assert run_in_child(crash, _never, "the ta4tp run", Path("out/ta4tp")) == CRASH_STATUS
    err = capsys.readouterr().err
    assert "the ta4tp run's process died (signal 11 (SIGSEGV))" in err and "out/ta4tp" in err
    assert died_text(3) == "exit code 3"


def test_a_stop_request_reaches_the_child_once() -> None:
    """The child (default SIGINT handling: KeyboardInterrupt) is sent one SIGINT when the
    stop is requested; it does not sleep on for its 30 s."""
    started = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        run_in_child(lambda: time.sleep(30) or 0, lambda: True, "the run", Path("x"))
    assert time.perf_counter() - started < 10


@pytest.mark.slow
def test_a_pair_whose_run_crashes_keeps_its_other_runs(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, capsys) -> None:
    """The ta4tp run dies inside (as SUMO did on an Ingolstadt scene): the nominal and noise
    runs are published, no pair.json, exit 1 and a message naming the run."""
    original = run_module.run_one

    def crashing(scenario, args, seed, duration, run_dir, shown, stop, recorded=None):
        if run_dir.name == "ta4tp":
            os.kill(os.getpid(), signal.SIGSEGV)
        return original(scenario, args, seed, duration, run_dir, shown, stop, recorded)

    monkeypatch.setattr(run_module, "run_one", crashing)
    status = run_module.main([str(SCENARIOS / "phantom_cut_in.yaml"), "--out", str(tmp_path),
                              "--duration", "2", "--pair", "--no-record"])
    assert status == CRASH_STATUS
    folder = tmp_path / "phantom_cut_in-seed1"
    assert (folder / "nominal" / "episode.json").is_file()
    assert (folder / "noise" / "episode.json").is_file()
    assert not (folder / "pair.json").exists()
    assert "the ta4tp run's process died (signal 11 (SIGSEGV))" in capsys.readouterr().err
