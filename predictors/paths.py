"""Paths as written into result files: never an absolute path of the machine they ran on."""

from __future__ import annotations

from pathlib import Path

REPOSITORY = Path(__file__).resolve().parents[1]
"""The checkout this package runs from."""


def portable(path: Path) -> str:
    """``path`` relative to the repository (posix) when inside it, else only its name (a
    folder of one's own, such as ``--data-dir``, is named by its last component)."""
    resolved = Path(path).resolve()
    try:
        return resolved.relative_to(REPOSITORY).as_posix()
    except ValueError:
        return resolved.name
