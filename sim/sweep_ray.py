"""The Ray backend of a sweep: each job a Ray task (one CPU, never retried), on the cluster
at ``address`` or on a local Ray instance of ``workers`` CPUs when none is given.

Tasks return their files' bytes (:mod:`sim.sweep_job`), so nodes need no disk shared with
the driver; they need this package installed and the sweep's scenario files and
checkpoints at the same paths. Needs ``pip install -e ".[ray]"``.
"""

from __future__ import annotations

import signal
from collections.abc import Sequence

from sim.sweep_job import JobOutcome, remove_orphan_folders, run_job
from sim.sweep_pool import Deliver
from sim.sweep_spec import Job, SweepError

LOCAL_OBJECT_STORE = 256 * 2**20
"""bytes of the object store of a local Ray instance (a job's files pass through it)."""


class RayPool:
    """Jobs as Ray tasks."""

    def __init__(self, address: str | None, workers: int) -> None:
        self.address = address
        self.workers = workers

    def run(self, jobs: Sequence[Job], deliver: Deliver) -> None:
        """Run every job, calling ``deliver(job, outcome)`` in the driver as each ends."""
        try:
            import ray
        except ImportError:
            raise SweepError('--backend ray: Ray is not installed; pip install -e ".[ray]"'
                             ) from None
        local = self.address is None
        try:
            ray.init(address=self.address, num_cpus=self.workers if local else None,
                     object_store_memory=LOCAL_OBJECT_STORE if local else None,
                     include_dashboard=False, log_to_driver=False, configure_logging=False)
        except (ConnectionError, RuntimeError, ValueError) as err:
            raise SweepError(f"--address {self.address}: cannot connect to Ray ({err})"
                             ) from None
        # Ray's driver answers SIGTERM with its own handler (a stack dump, exit 1): ours
        # again, so that the sweep stops as documented (exit 130, how to continue)
        signal.signal(signal.SIGTERM, _interrupt)
        task = ray.remote(num_cpus=1, max_retries=0)(run_job)
        running = {task.remote(job): job for job in jobs}
        try:
            while running:
                finished, _ = ray.wait(list(running), num_returns=1)
                for ref in finished:
                    job = running.pop(ref)
                    try:
                        outcome = ray.get(ref)
                    except ray.exceptions.RayError as err:  # its worker died, or Ray failed
                        outcome = JobOutcome(key=job.key, exit_code=-1,
                                             error=f"the Ray task running it failed: "
                                                   f"{type(err).__name__}: {err}",
                                             lost=True)
                    deliver(job, outcome)
        finally:
            # no ray.cancel: cancelling a task that is just finishing aborts Ray's driver
            # ("Tried to complete task that was not pending"); the driver's shutdown ends
            # the tasks it owns, and the killed workers' folders are removed after it
            ray.shutdown()
            if local:
                remove_orphan_folders()


def _interrupt(signum: int, frame: object) -> None:
    raise KeyboardInterrupt
