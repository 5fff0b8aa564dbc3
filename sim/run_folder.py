"""A run's output folder: owned by one writer, built aside, moved into place whole.

``RunFolder(final)`` takes an exclusive lock on ``final`` (a ``.<name>.lock`` file beside
it; a second writer gets :class:`FolderBusyError`), gives the run a fresh staging folder
``.<name>.partial-<pid>`` beside ``final`` to write into, and :meth:`RunFolder.publish`
replaces ``final`` by it, so every file of a run folder belongs to one run. Leaving
without publishing removes the staging folder and leaves ``final`` as it was. Staging
folders of runs that were killed are removed by the next writer of the same name.
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import os
import shutil
import warnings
from pathlib import Path
from types import TracebackType

from rerun.chunk import RrdReader


class FolderBusyError(RuntimeError):
    """Another process is writing the same run folder."""


class WriteFailedError(OSError):
    """The results could not be written whole (disk full, permissions, ...)."""


def _owner(lock: Path) -> str:
    with contextlib.suppress(OSError, ValueError):
        return f" (pid {int(lock.read_text().strip())})"
    return ""


class FolderLock:
    """An exclusive lock on ``path`` (a lock file holding the owner's pid), taken without
    waiting; removed when released.

    Raises:
        FolderBusyError: on entry, when another process holds it; ``what`` names the
            folder in the message.
    """

    def __init__(self, path: Path, what: Path) -> None:
        self.path = path
        self.what = what
        self._fd: int | None = None

    def __enter__(self) -> FolderLock:
        while True:  # retried when the file was replaced while we took it
            fd = os.open(self.path, os.O_RDWR | os.O_CREAT, 0o644)
            try:
                fcntl.flock(fd, fcntl.LOCK_EX | fcntl.LOCK_NB)
            except BlockingIOError:
                os.close(fd)
                raise FolderBusyError(f"{self.what} is being written by another run"
                                      f"{_owner(self.path)}; wait for it to end or choose "
                                      "another output folder") from None
            try:
                same = os.stat(self.path).st_ino == os.fstat(fd).st_ino
            except FileNotFoundError:  # its holder removed it as we took it
                same = False
            if same:
                os.ftruncate(fd, 0)
                os.write(fd, f"{os.getpid()}\n".encode())
                self._fd = fd
                return self
            os.close(fd)

    def __exit__(self, *exc: object) -> None:
        if self._fd is None:
            return
        with contextlib.suppress(FileNotFoundError):
            self.path.unlink()
        os.close(self._fd)
        self._fd = None


class RunFolder:
    """The folder ``final`` of one run, see the module docstring.

    Attributes:
        final: the run folder as readers see it.
        staging: where the run writes until :meth:`publish`.
    """

    def __init__(self, final: Path) -> None:
        self.final = final
        self.staging = final.with_name(f".{final.name}.partial-{os.getpid()}")
        self._lock = FolderLock(final.with_name(f".{final.name}.lock"), final)
        self._published = False

    def __enter__(self) -> RunFolder:
        self.final.parent.mkdir(parents=True, exist_ok=True)
        self._lock.__enter__()
        try:
            self._clear_leftovers()
            self.staging.mkdir()
        except BaseException:
            self._lock.__exit__()
            raise
        return self

    def __exit__(self, kind: type[BaseException] | None, error: BaseException | None,
                 trace: TracebackType | None) -> None:
        try:
            if not self._published:
                shutil.rmtree(self.staging, ignore_errors=True)
        finally:
            self._lock.__exit__()

    def publish(self) -> None:
        """Replace ``final`` (if any) by the staging folder.

        Raises:
            WriteFailedError: a recording in it is truncated (the disk filled up while it was
                written), or the rename failed.
        """
        for recording in self.staging.rglob("recording.rrd"):
            if not recording_complete(recording):
                raise WriteFailedError(errno.EIO, "the recording is truncated (was the disk full?)",
                                  str(recording.relative_to(self.staging)))
        old = self.final.with_name(f".{self.final.name}.old-{os.getpid()}")
        try:
            if self.final.exists():
                self.final.rename(old)
            self.staging.rename(self.final)
        except OSError as err:
            if old.exists() and not self.final.exists():
                old.rename(self.final)
            raise WriteFailedError(err.errno, err.strerror, str(self.final)) from None
        self._published = True
        shutil.rmtree(old, ignore_errors=True)

    def _clear_leftovers(self) -> None:
        """Staging and old folders of earlier writers of this name (dead: we hold the lock)."""
        for pattern in (f".{self.final.name}.partial-*", f".{self.final.name}.old-*"):
            for left in self.final.parent.glob(pattern):
                shutil.rmtree(left, ignore_errors=True)


def recording_complete(path: Path) -> bool:
    """True when the Rerun file at ``path`` was closed whole (it ends with its footer); a file
    cut short, e.g. by a full disk, has none."""
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        try:
            RrdReader(path)
        except (RuntimeError, OSError):
            return False
    return not any("no footer" in str(warning.message) for warning in caught)
