"""What the command-line tools of every package share: bad input and progress lines."""

from __future__ import annotations

import sys
from typing import NoReturn


def input_error(message: str) -> NoReturn:
    """Bad input of a CLI: print ``error: message`` on stderr and exit with status 2.

    Raises:
        SystemExit: always, with code 2.
    """
    print(f"error: {message}", file=sys.stderr)
    raise SystemExit(2)


def phase(prog: str, message: str) -> None:
    """One progress line ``<prog>: <message>`` on stderr, flushed (shows in a log file)."""
    print(f"{prog}: {message}", file=sys.stderr, flush=True)
