"""The local backend of a sweep: a pool of worker processes, one job at a time each.

libsumo holds one simulation per process, so every worker is its own process (started with
``spawn``: nothing of the driver's state is shared). A worker that dies (killed, out of
memory, a crash inside SUMO) costs only its current job, which is reported as failed with
``lost``; a fresh worker takes its place. Workers ignore Ctrl-C: the driver
decides, and on its way out terminates them (their temporary folders are removed). What a
job prints is in its ``run.log``; SUMO's messages are in its ``sumo.log``.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import sys
from collections import deque
from collections.abc import Callable, Sequence
from multiprocessing.connection import Connection, wait

from sim.isolated import died_text
from sim.sweep_job import JobOutcome, remove_left_folders, run_job
from sim.sweep_spec import Job

Deliver = Callable[[Job, JobOutcome], None]


def _serve(conn: Connection) -> None:
    """A worker: run the jobs the driver sends until it sends None."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(143))  # unwinds: temp folders removed
    quiet = os.open(os.devnull, os.O_WRONLY)  # SUMO's own echo of what its sumo.log holds
    os.dup2(quiet, 1)
    os.dup2(quiet, 2)
    while (job := conn.recv()) is not None:
        conn.send(run_job(job))


def died(job: Job, exit_code: int | None) -> JobOutcome:
    """The outcome of a job whose worker process ended while running it."""
    code = exit_code if exit_code is not None else -1
    return JobOutcome(key=job.key, exit_code=code,
                      error=f"the worker process running it died ({died_text(code)})", lost=True)


class _Worker:
    def __init__(self, context: multiprocessing.context.SpawnContext) -> None:
        self.conn, theirs = context.Pipe()
        self.process = context.Process(target=_serve, args=(theirs,), daemon=True)
        self.process.start()
        theirs.close()
        self.job: Job | None = None

    def give(self, job: Job) -> None:
        self.job = job
        self.conn.send(job)

    def stop(self) -> None:
        if self.process.is_alive():
            if self.job is None:
                self.conn.send(None)
            else:
                self.process.terminate()
        self.process.join(timeout=30)
        if self.process.is_alive():
            self.process.kill()
            self.process.join()
        self.conn.close()
        remove_left_folders(self.process.pid)  # stopped as it set up a job's folder


class LocalPool:
    """``workers`` processes on this machine."""

    def __init__(self, workers: int) -> None:
        self.workers = workers

    def run(self, jobs: Sequence[Job], deliver: Deliver) -> None:
        """Run every job, calling ``deliver(job, outcome)`` in the driver as each ends."""
        context = multiprocessing.get_context("spawn")
        pending = deque(jobs)
        pool = [_Worker(context) for _ in range(min(self.workers, len(pending)))]
        try:
            while pending or any(worker.job for worker in pool):
                for worker in pool:
                    if worker.job is None and pending:
                        worker.give(pending.popleft())
                busy = [worker for worker in pool if worker.job is not None]
                ready = set(wait([w.conn for w in busy] + [w.process.sentinel for w in busy]))
                for index, worker in enumerate(pool):
                    if worker.job is None or not {worker.conn, worker.process.sentinel} & ready:
                        continue
                    job = worker.job
                    try:
                        outcome = worker.conn.recv()
                    except (EOFError, ConnectionError):  # it died with the job
                        worker.process.join()
                        worker.job = None
                        deliver(job, died(job, worker.process.exitcode))
                        worker.stop()
                        pool[index] = _Worker(context)
                        continue
                    worker.job = None
                    deliver(job, outcome)
        finally:
            for worker in pool:
                worker.stop()
