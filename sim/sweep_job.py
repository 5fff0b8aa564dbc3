"""One job of a sweep, run where a worker is: the episode (or pair) in a private temporary
folder, returned as its files' bytes and an outcome, so that only the sweep's driver writes
into the sweep folder (the same on a local process and on a Ray node without a shared disk).
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import shutil
import tempfile
import time
import traceback
from dataclasses import dataclass, field
from pathlib import Path

from sim.run import run_folder_contents
from sim.scenario import ScenarioError, load_scenario
from sim.sweep_spec import Job

EXIT_CRASHED = 70
"""Exit code of a job whose episode raised an unexpected exception (its traceback kept)."""


@dataclass
class JobOutcome:
    """What a worker sends back for one job.

    Attributes:
        key: the job's key.
        exit_code: as ``sim.run`` would exit (0 done, 1 SUMO failed, 2 invalid input,
            3 write failed), :data:`EXIT_CRASHED` for an exception, or a worker's exit code
            (negative: the signal that killed it) when it was ``lost``.
        files: path relative to the job's folder -> bytes (empty: nothing written).
        error: the run's last ``error:`` message, or the exception's text.
        traceback: the exception's traceback (None unless it crashed).
        log: everything the run printed.
        wall_seconds: time the job took on its worker.
        lost: the job's worker died or the backend failed while running it: no result of
            the episode (a resumed sweep runs it again).
    """

    key: str
    exit_code: int
    files: dict[str, bytes] = field(default_factory=dict)
    error: str | None = None
    traceback: str | None = None
    log: str = ""
    wall_seconds: float = 0.0
    lost: bool = False


def _never() -> bool:
    return False


def _last_error(log: str) -> str | None:
    errors = [line[len("error: "):] for line in log.splitlines() if line.startswith("error: ")]
    return errors[-1] if errors else None


def _prefix(pid: int) -> str:
    return f"ta4tp-job-{pid}-"


def remove_left_folders(pid: int) -> None:
    """The temporary folder of a job whose worker ``pid`` was killed (it cannot remove it)."""
    for left in Path(tempfile.gettempdir()).glob(f"{_prefix(pid)}*"):
        shutil.rmtree(left, ignore_errors=True)


WORKER_EXIT_GRACE = 15.0
"""s the folders of Ray workers still exiting after the shutdown are waited for (a loaded
machine took seconds to end them)."""


def _running(pid: int) -> bool:
    """Whether process ``pid`` runs (a zombie has ended)."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:  # another user's live process
        return True
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return True  # no /proc: trust the signal
    return stat.rpartition(")")[2].split()[0] != "Z"


def _ray_worker(pid: int) -> bool:
    """Whether process ``pid`` is a Ray worker (its command line is ``ray::...``)."""
    try:
        return Path(f"/proc/{pid}/cmdline").read_bytes().startswith(b"ray::")
    except OSError:
        return False


def remove_orphan_folders(grace: float = WORKER_EXIT_GRACE) -> None:
    """The temporary job folders of workers that are gone (a Ray task ended with its worker
    cannot remove its own), waiting up to ``grace`` s for Ray workers still exiting; those
    of other live processes stay."""
    deadline = time.monotonic() + grace
    pending = list(Path(tempfile.gettempdir()).glob("ta4tp-job-*-*"))
    while pending:
        waiting = []
        for left in pending:
            pid = left.name.removeprefix("ta4tp-job-").split("-", 1)[0]
            if not pid.isdigit():
                continue
            if not _running(int(pid)):
                shutil.rmtree(left, ignore_errors=True)
            elif _ray_worker(int(pid)):
                waiting.append(left)
        if not waiting or time.monotonic() >= deadline:
            return
        pending = waiting
        time.sleep(0.1)


def run_job(job: Job) -> JobOutcome:
    """Run ``job`` and collect its folder's files. Never raises for a failing episode: the
    failure is the outcome."""
    started = time.perf_counter()
    printed = io.StringIO()
    with tempfile.TemporaryDirectory(prefix=_prefix(os.getpid())) as tmp:
        folder = Path(tmp) / job.key
        folder.mkdir()
        trace = None
        try:
            with contextlib.redirect_stdout(printed), contextlib.redirect_stderr(printed):
                scenario = load_scenario(job.scenario_file, job.overrides)
                duration = scenario.duration if job.duration is None else job.duration
                args = argparse.Namespace(scenario=job.scenario_arg, pair=job.pair,
                                          no_record=not job.record, out=None,
                                          overrides=job.overrides)
                code, _ = run_folder_contents(scenario, args, job.seed, duration, folder,
                                              Path(job.key), _never)
        except ScenarioError as err:  # the scene changed since the sweep was validated
            code, trace = 2, None
            printed.write(f"error: {err}\n")
        except Exception as err:  # any failure of one episode is its outcome
            code, trace = EXIT_CRASHED, traceback.format_exc()
            printed.write(f"error: {type(err).__name__}: {err}\n")
        files = {path.relative_to(folder).as_posix(): path.read_bytes()
                 for path in sorted(folder.rglob("*")) if path.is_file()}
    log = printed.getvalue()
    return JobOutcome(key=job.key, exit_code=code, files=files,
                      error=_last_error(log) if code else None, traceback=trace, log=log,
                      wall_seconds=time.perf_counter() - started)
