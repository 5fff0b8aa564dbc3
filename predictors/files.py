"""Writing files whole: a reader sees the old file or the new one, never a part.

The one home of atomic writes for every package (``predictors`` is the bottom layer;
``sim`` and ``attacks`` import it).
"""

from __future__ import annotations

import os
from collections.abc import Callable
from pathlib import Path


def write_atomic(path: Path, write: Callable[[Path], object]) -> None:
    """Call ``write(tmp)`` on a temporary file beside ``path``, then rename it onto ``path``.

    The temporary file is in the same folder (so the rename is atomic), hidden, named
    after this process and keeps ``path``'s suffix (writers such as ``numpy.savez``
    go by it). The folder must exist.

    Raises:
        Whatever ``write`` or the rename raises; ``path`` is then unchanged and no
        temporary file is left.
    """
    path = Path(path)
    tmp = path.with_name(f".{path.stem}.tmp{os.getpid()}{path.suffix}")
    try:
        write(tmp)
        os.replace(tmp, path)
    finally:
        tmp.unlink(missing_ok=True)


def write_text_atomic(path: Path, text: str) -> None:
    """``text`` into ``path`` by :func:`write_atomic`."""
    write_atomic(path, lambda tmp: tmp.write_text(text))
