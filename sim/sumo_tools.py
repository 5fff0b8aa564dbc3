"""Facts about the installed SUMO shared by the modules that build and read its files: its
version, where its programs are, how it writes times."""

from __future__ import annotations

import gzip
from pathlib import Path
from typing import IO

import sumo

SUMO_VERSION = "1.28.0"


class BuildError(RuntimeError):
    """A SUMO tool failed while building a network or demand; names the tool and its output."""


def sumo_binary(name: str) -> Path:
    """The path of SUMO's program ``name`` (``netgenerate``, ``sumo``, ...) in the installed
    ``eclipse-sumo`` package, whatever the ``PATH``.

    Raises:
        BuildError: the program is not there (``eclipse-sumo`` missing or broken).
    """
    path = Path(sumo.SUMO_HOME) / "bin" / name
    if not path.is_file():
        raise BuildError(f"SUMO's {name} is not at {path}; reinstall eclipse-sumo "
                         f"({SUMO_VERSION})")
    return path


def sumo_time(text: str) -> float:
    """Seconds of a SUMO time value: a number, or clock time ``HH:MM:SS`` / ``D:HH:MM:SS``
    (seconds may have a fraction), as SUMO reads departs, begins and ends.

    Raises:
        ValueError: neither.
    """
    parts = text.strip().split(":")
    if len(parts) == 1:
        return float(parts[0])
    if len(parts) not in (3, 4) or not all(part.strip() for part in parts):
        raise ValueError(f"not a SUMO time: {text!r}")
    *whole, seconds = parts
    scale = (86400.0, 3600.0, 60.0)[-len(whole):]
    return sum(float(int(part)) * unit for part, unit in zip(whole, scale, strict=True)) \
        + float(seconds)


def open_xml(path: Path) -> IO[bytes]:
    """A SUMO XML file for reading, gunzipped when it is gzip (SUMO reads ``.xml.gz`` too)."""
    with open(path, "rb") as handle:
        gzipped = handle.read(2) == b"\x1f\x8b"
    return gzip.open(path, "rb") if gzipped else open(path, "rb")  # the caller closes it
