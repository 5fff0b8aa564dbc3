"""``python -m sim.sweep SWEEP.yaml [--backend local|ray] [--address ADDR] [--workers N]
[--out DIR] [--resume] [--retry-failed] [--no-report]``.

Runs every job of a sweep file (:mod:`sim.sweep_spec`: scenes x variants x seeds, each a
``sim.run`` episode or pair) on a local process pool (default) or on Ray, and writes::

    DIR/sweep.yaml        the sweep file as run
    DIR/index.jsonl       one row per finished job: key, scene, variant, seed, status
                          (done / failed), exit code, folder, error, traceback, wall time
    DIR/runs/<key>/       the job's folder, as sim.run writes it (plus run.log)
    DIR/report/           python -m sim.report DIR, written at the end

A job's folder is written whole (built beside, then renamed) before its index row, so an
interrupted sweep (Ctrl-C, a killed worker or driver) loses nothing that finished and
``--resume`` runs exactly what has no row yet, plus the jobs whose worker died
(``--retry-failed`` also reruns failed episodes). One driver per folder: a second one is
refused. Exit codes: 0 every job done, 1 some failed (listed in the report), 2 invalid
sweep file or options, or the folder in use, 130 interrupted.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import signal
import sys
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

from tqdm import tqdm

from sim.run import EXIT_BAD_INPUT, EXIT_INTERRUPTED
from sim.run_folder import FolderBusyError, FolderLock
from sim.sweep_job import JobOutcome
from sim.sweep_pool import LocalPool
from sim.sweep_spec import Job, Sweep, SweepError, load_sweep

EXIT_FAILED_JOBS = 1
INDEX = "index.jsonl"
RUNS = "runs"


class SweepFolder:
    """The sweep's output folder: its index (last row per key wins) and job folders."""

    def __init__(self, root: Path) -> None:
        self.root = root
        self.index = root / INDEX
        self.rows: dict[str, dict] = {}

    def read_index(self) -> None:
        """Load the rows written so far; a last line cut short by a killed driver is cut off
        the file (the next row starts on a line of its own)."""
        if not self.index.is_file():
            return
        text = self.index.read_text(encoding="utf-8")
        if text and not text.endswith("\n"):
            text = text[:text.rfind("\n") + 1]
            with self.index.open("r+", encoding="utf-8") as index:
                index.truncate(len(text.encode()))
        for line in text.splitlines():
            try:
                row = json.loads(line)
            except json.JSONDecodeError:
                continue
            if isinstance(row, dict) and "key" in row:
                self.rows[row["key"]] = row

    def clear_leftovers(self) -> None:
        """Job folders half-written by a driver that was killed."""
        for left in (self.root / RUNS).glob(".*.partial-*"):
            shutil.rmtree(left, ignore_errors=True)

    def write(self, job: Job, outcome: JobOutcome) -> dict:
        """The job's folder (whole, replacing an earlier attempt's), then its index row."""
        path = None
        if outcome.files or outcome.log:
            final = self.root / RUNS / job.key
            staging = final.with_name(f".{job.key}.partial-{os.getpid()}")
            shutil.rmtree(staging, ignore_errors=True)
            for name, data in {**outcome.files, "run.log": outcome.log.encode()}.items():
                (staging / name).parent.mkdir(parents=True, exist_ok=True)
                (staging / name).write_bytes(data)
            if final.exists():
                shutil.rmtree(final)
            staging.rename(final)
            path = final.relative_to(self.root).as_posix()
        row = {**job.row(), "status": "done" if outcome.exit_code == 0 else "failed",
               "exit_code": outcome.exit_code, "lost": outcome.lost, "path": path,
               "error": outcome.error, "traceback": outcome.traceback,
               "wall_seconds": round(outcome.wall_seconds, 3)}
        with self.index.open("a", encoding="utf-8") as index:
            index.write(json.dumps(row, sort_keys=True) + "\n")
            index.flush()
            os.fsync(index.fileno())
        self.rows[job.key] = row
        return row


def changed_jobs(sweep: Sweep, folder: SweepFolder) -> list[tuple[str, list[str]]]:
    """``(key, the fields of its definition that differ)`` of every job of ``sweep`` whose
    index row says it ran otherwise (rows of a version that wrote no definition are not
    compared): resuming would mix two configurations under one variant label."""
    changed = []
    for job in sweep.jobs:
        before = (folder.rows.get(job.key) or {}).get("definition")
        if before is None:
            continue
        now = json.loads(json.dumps(job.definition(), sort_keys=True))  # as written
        fields = [name for name in now if before.get(name) != now[name]]
        if fields:
            changed.append((job.key, fields))
    return changed


def to_run(sweep: Sweep, folder: SweepFolder, retry_failed: bool) -> list[Job]:
    """The jobs without a row, those whose worker was lost, and (``retry_failed``) those
    that failed."""
    def wanted(job: Job) -> bool:
        row = folder.rows.get(job.key)
        return row is None or (row["status"] == "failed"
                               and (retry_failed or bool(row.get("lost"))))
    return [job for job in sweep.jobs if wanted(job)]


@contextmanager
def _sigterm_as_interrupt() -> Iterator[None]:
    def handle(signum: int, frame: object) -> None:
        raise KeyboardInterrupt
    previous = signal.signal(signal.SIGTERM, handle)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous)


class Progress:
    """A bar over jobs on a terminal (done / failed / remaining, ETA), else a line per job."""

    def __init__(self, total: int) -> None:
        self.total = total
        self.done = self.failed = 0
        self.bar = tqdm(total=total, unit="job", disable=not sys.stderr.isatty(),
                        dynamic_ncols=True)

    def __call__(self, row: dict) -> None:
        if row["status"] == "done":
            self.done += 1
        else:
            self.failed += 1
        remaining = self.total - self.done - self.failed
        self.bar.set_postfix_str(f"done {self.done}, failed {self.failed}, "
                                 f"remaining {remaining}", refresh=False)
        self.bar.update(1)
        if self.bar.disable:
            what = row["status"] if row["status"] == "done" else f"FAILED: {row['error']}"
            print(f"[{self.done + self.failed}/{self.total}] {row['key']}: {what}", flush=True)

    def close(self) -> None:
        self.bar.close()


def backend_of(args: argparse.Namespace):
    """The pool that runs the jobs."""
    if args.backend == "ray":
        from sim.sweep_ray import RayPool

        return RayPool(args.address, args.workers)
    return LocalPool(args.workers)


def _workers(text: str) -> int:
    value = int(text)
    if value < 1:
        raise argparse.ArgumentTypeError(f"expected an integer >= 1, got {text}")
    return value


def _folder(text: str) -> Path:
    if not text.strip():
        raise argparse.ArgumentTypeError("expected a folder, got an empty path")
    return Path(text)


def parse_args(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(prog="python -m sim.sweep",
                                     description="Run a sweep of closed-loop episodes.")
    parser.add_argument("sweep", help="sweep YAML file (examples: scenarios/sweeps/)")
    parser.add_argument("--backend", choices=("local", "ray"), default="local")
    parser.add_argument("--address", default=None,
                        help="Ray cluster address (default: start a local Ray instance)")
    parser.add_argument("--workers", type=_workers, default=len(os.sched_getaffinity(0)),
                        help="episodes at once (default: this machine's CPUs)")
    parser.add_argument("--out", type=_folder, default=None,
                        help="output folder (default: runs/sweeps/<name>)")
    parser.add_argument("--resume", action="store_true",
                        help="continue the sweep in --out: run only what is not done")
    parser.add_argument("--retry-failed", action="store_true",
                        help="with --resume, also rerun jobs whose episode failed")
    parser.add_argument("--no-report", action="store_true", help="skip the report at the end")
    args = parser.parse_args(argv)
    if args.address is not None and args.backend != "ray":
        parser.error("--address needs --backend ray")
    if args.retry_failed and not args.resume:
        parser.error("--retry-failed needs --resume")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse_args(argv)
    try:
        sweep = load_sweep(args.sweep)
    except SweepError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    root = args.out or Path("runs") / "sweeps" / sweep.name
    try:
        root.mkdir(parents=True, exist_ok=True)
        with FolderLock(root / ".sweep.lock", root):
            return _run(sweep, root, args)
    except FolderBusyError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except OSError as err:
        print(f"error: --out: cannot write the sweep into {root}: {err.strerror or err}",
              file=sys.stderr)
        return EXIT_BAD_INPUT


def _run(sweep: Sweep, root: Path, args: argparse.Namespace) -> int:
    folder = SweepFolder(root)
    if folder.index.is_file() and not args.resume:
        print(f"error: {root} already holds a sweep ({INDEX}); pass --resume to continue it, "
              "or choose another --out", file=sys.stderr)
        return EXIT_BAD_INPUT
    folder.read_index()
    changed = changed_jobs(sweep, folder)
    if changed:
        key, fields = changed[0]
        print(f"error: {root} holds a sweep whose job {key} was run with another "
              f"{', '.join(fields)} than {args.sweep} now gives ({len(changed)} job(s) "
              "differ): the sweep file or a scene changed since; a resumed sweep must be "
              "the one it continues (restore them, or run into another --out)",
              file=sys.stderr)
        return EXIT_BAD_INPUT
    folder.clear_leftovers()
    (root / RUNS).mkdir(exist_ok=True)
    shutil.copyfile(sweep.file, root / "sweep.yaml")
    jobs = to_run(sweep, folder, args.retry_failed)
    skipped = len(sweep.jobs) - len(jobs)
    print(f"{sweep.name}: {len(sweep.jobs)} jobs, {len(jobs)} to run"
          f"{f' ({skipped} done before)' if skipped else ''}, backend {args.backend}, "
          f"{args.workers} workers", flush=True)
    progress = Progress(len(jobs))
    try:
        with _sigterm_as_interrupt():
            if jobs:
                backend_of(args).run(jobs, lambda job, outcome: progress(
                    folder.write(job, outcome)))
    except SweepError as err:
        print(f"error: {err}", file=sys.stderr)
        return EXIT_BAD_INPUT
    except KeyboardInterrupt:
        progress.close()
        left = len(jobs) - progress.done - progress.failed
        again = "".join((f" --backend {args.backend}" if args.backend != "local" else "",
                         f" --address {args.address}" if args.address else "",
                         f" --workers {args.workers}"))
        print(f"interrupted: {progress.done} done, {progress.failed} failed, {left} not run; "
              f"continue with: python -m sim.sweep {args.sweep} --out {root}{again} --resume",
              file=sys.stderr)
        return EXIT_INTERRUPTED
    finally:
        progress.close()
    failed = sorted(key for key, row in folder.rows.items() if row["status"] == "failed"
                    and key in {job.key for job in sweep.jobs})
    if not args.no_report:
        from sim.report import ReportError, write_report

        try:
            print(f"report: {write_report(root, baseline=sweep.baseline)}")
        except ReportError as err:  # the episodes are kept; python -m sim.report DIR retries
            print(f"error: the report failed: {err}", file=sys.stderr)
    print(f"{root}: {len(sweep.jobs) - len(failed)} of {len(sweep.jobs)} jobs done"
          f"{f', {len(failed)} failed: ' + ', '.join(failed) if failed else ''}")
    return EXIT_FAILED_JOBS if failed else 0


if __name__ == "__main__":
    sys.exit(main())
