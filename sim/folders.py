"""The simulation's cache folders, and folders built aside and renamed into place, so that a
reader never sees half of one."""

from __future__ import annotations

import os
import secrets
import shutil
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path


def cache_dir(kind: str) -> Path:
    """``$TA4TP_CACHE/<kind>/`` (default ``./data_cache/<kind>/``, relative to the working
    folder): where generated SUMO inputs (``sumo-net``) and detector thresholds
    (``detector``) are kept."""
    return Path(os.environ.get("TA4TP_CACHE", "data_cache")) / kind


@contextmanager
def built_aside(target: Path) -> Iterator[Path]:
    """A fresh folder beside ``target`` to build ``target`` in.

    When the block ends without error the folder is renamed to ``target``; if another
    process finished ``target`` first, that one stays (the content is the same: the name
    is a content hash or a parameter set) and ours is removed. On error it is removed.
    """
    target.parent.mkdir(parents=True, exist_ok=True)
    # a unique name made with mkdir, not mkdtemp: its 0700 would outlive the rename
    work = target.parent / f".{target.name}-{os.getpid()}-{secrets.token_hex(6)}"
    work.mkdir()
    try:
        yield work
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    try:
        work.rename(target)
    except OSError:  # another process finished the same folder first
        shutil.rmtree(work, ignore_errors=True)
