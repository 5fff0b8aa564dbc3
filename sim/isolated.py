"""One run of ``sim.run`` in a child process, so that a crash inside SUMO costs that run only.

libsumo runs SUMO inside the Python process: a fault in SUMO (a signal such as SIGSEGV)
kills the process, and with it every result it held, a pair's finished runs included.
:func:`run_in_child` runs one episode's function in a forked child: the child writes its
files and prints its lines as before; the parent waits, forwards a stop request (Ctrl-C or
SIGTERM: the child sits in its own process group, so a terminal's Ctrl-C reaches the parent
only and the child gets exactly one), and turns a child that died into an exit code and a
message naming the run. Where the platform cannot fork, the function runs in this process.
"""

from __future__ import annotations

import io
import multiprocessing
import os
import signal
import sys
import traceback
from collections.abc import Callable
from multiprocessing.connection import Connection
from pathlib import Path

CRASH_STATUS = 1
"""Exit code of a run whose process died (``sim.run``'s "SUMO failed")."""
POLL_SECONDS = 0.1
"""How often the parent looks for a stop request while the child runs."""


def can_fork() -> bool:
    """Whether this platform runs children by forking."""
    return "fork" in multiprocessing.get_all_start_methods()


class _Forward(io.TextIOBase):
    """The child's ``sys.stdout`` / ``sys.stderr``: what it prints goes to the parent, which
    writes it to its own streams (whatever they are: a terminal, a file, a test's capture);
    ``isatty`` answers as the parent's stream did (a progress bar only on a terminal)."""

    def __init__(self, conn: Connection, stream: str, original: io.TextIOBase) -> None:
        super().__init__()
        self._conn, self._stream = conn, stream
        self._tty = bool(getattr(original, "isatty", lambda: False)())

    def write(self, text: str) -> int:
        self._conn.send(("write", self._stream, text))
        return len(text)

    def isatty(self) -> bool:
        return self._tty


def _child(run: Callable[[], int], conn: Connection) -> None:
    os.setpgrp()  # the terminal's Ctrl-C goes to the parent, which forwards it once
    sys.stdout = _Forward(conn, "stdout", sys.stdout)
    sys.stderr = _Forward(conn, "stderr", sys.stderr)
    try:
        conn.send(("status", run()))
    except OSError as err:
        conn.send(("oserror", (err.errno, err.strerror, err.filename, str(err))))
    except KeyboardInterrupt:
        conn.send(("interrupt", None))
    except BaseException:  # noqa: BLE001 (reported in the parent, whatever it was)
        conn.send(("error", traceback.format_exc()))


def _relay(receive: Connection, process: multiprocessing.process.BaseProcess,
           stop: Callable[[], bool]) -> tuple[str, object] | None:
    """Print what the child prints, forward one stop, until its last message (None: it
    died without one)."""
    forwarded = False
    while True:
        if receive.poll(POLL_SECONDS):
            try:
                kind, *rest = receive.recv()
            except EOFError:  # it ended without a word: it died
                return None
            if kind != "write":
                return kind, rest[0]
            getattr(sys, rest[0]).write(rest[1])
            continue
        if not forwarded and stop():
            os.kill(process.pid, signal.SIGINT)
            forwarded = True


def died_text(exitcode: int | None) -> str:
    """How a child process ended, in words (``signal 11 (SIGSEGV)``, ``exit code 3``)."""
    if exitcode is not None and exitcode < 0 and -exitcode in signal.valid_signals():
        return f"signal {-exitcode} ({signal.Signals(-exitcode).name})"
    return f"exit code {exitcode}"


def run_in_child(run: Callable[[], int], stop: Callable[[], bool], name: str,
                 shown: Path) -> int:
    """``run()``'s exit code, run in a forked child.

    Args:
        run: writes the run's files and returns its exit code.
        stop: true once a stop was requested (forwarded to the child as one SIGINT).
        name: the run, for messages (``the ta4tp run``).
        shown: its folder, for messages.

    Returns:
        The child's exit code, or :data:`CRASH_STATUS` when it died (the message says how).

    Raises:
        OSError: the child could not write its results (raised there, re-raised here).
        KeyboardInterrupt: a second Ctrl-C (the child is stopped first).
        RuntimeError: the child failed otherwise (its traceback in the message).
    """
    if not can_fork():
        return run()
    context = multiprocessing.get_context("fork")
    receive, send = context.Pipe(duplex=False)
    process = context.Process(target=_child, args=(run, send), daemon=False)
    process.start()
    send.close()
    try:
        message = _relay(receive, process, stop)
    except KeyboardInterrupt:  # a second Ctrl-C: the child aborts too
        if process.is_alive():
            os.kill(process.pid, signal.SIGINT)
        process.join()
        raise
    finally:
        receive.close()
    process.join()
    if message is None:
        print(f"error: {name}'s process died ({died_text(process.exitcode)}), a crash inside "
              f"SUMO; what it had done is lost, SUMO's log is in {shown}", file=sys.stderr)
        return CRASH_STATUS
    kind, value = message
    if kind == "oserror":
        errno, strerror, filename, text = value
        raise OSError(errno, strerror, filename) if errno is not None else OSError(text)
    if kind == "interrupt":
        raise KeyboardInterrupt
    if kind == "error":
        raise RuntimeError(f"{name} failed:\n{value}")
    return value
