"""Reader of the Apolloscape trajectory text format.

ApolloScape trajectory dataset (Baidu), as used by TrafficPredict (Ma et al.,
AAAI 2019); non-commercial research licence. One file is one recording, one
line one object in one frame, space separated, no header::

    frame_id object_id object_type x y z length width height heading

Frames are 0.5 s apart (2 Hz); positions in metres (world frame); heading in
radians. Types: 1 small vehicle, 2 big vehicle, 3 pedestrian,
4 motorcyclist/bicyclist, 5 others. The SUMO-derived tracks of this project
use the same format. Files may be gzip-compressed (``.txt.gz``).
"""

from __future__ import annotations

import gzip
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

FIELDS: tuple[str, ...] = (
    "frame_id", "object_id", "object_type", "x", "y", "z", "length", "width", "height", "heading",
)
VEHICLE_TYPES: tuple[int, ...] = (1, 2)
OBJECT_TYPES: tuple[int, ...] = (1, 2, 3, 4, 5)
DT: float = 0.5


class TrackFormatError(ValueError):
    """A line of an Apolloscape-format file cannot be read; the message names file and line."""


@dataclass(frozen=True)
class Tracks:
    """The rows of one file, sorted by (frame, object id).

    Attributes:
        frame: ``(R,)`` int64 frame ids (0.5 s apart).
        object_id: ``(R,)`` int64 object ids.
        object_type: ``(R,)`` int8 Apolloscape types 1-5.
        xy: ``(R, 2)`` float64 positions in metres, world frame.
        source: the file the rows came from.
    """

    frame: np.ndarray
    object_id: np.ndarray
    object_type: np.ndarray
    xy: np.ndarray
    source: str


def _open_text(path: Path) -> list[str]:
    """The file's lines (gunzipped for ``.gz``, any case; a UTF-8 byte-order mark is dropped).

    Raises:
        TrackFormatError: not UTF-8 text, or a broken gzip stream (the message names the file).
    """
    try:
        if path.name.lower().endswith(".gz"):
            with gzip.open(path, "rt", encoding="utf-8-sig") as handle:
                return handle.read().splitlines()
        return path.read_text(encoding="utf-8-sig").splitlines()
    except UnicodeDecodeError as err:
        raise TrackFormatError(f"{path}: not UTF-8 text ({err})") from None
    except (OSError, EOFError) as err:  # gzip.BadGzipFile is an OSError
        raise TrackFormatError(f"{path}: not a readable gzip file ({err})") from None


def _integer(value: float, name: str, where: str) -> int:
    if not value.is_integer():
        raise TrackFormatError(f"{where}: field {name} must be an integer, got {value!r}")
    return int(value)


def _parse_line(parts: list[str], where: str) -> tuple[int, int, int, float, float]:
    """(frame, object id, object type, x, y) of one data line split into its fields.

    Raises:
        TrackFormatError: not the 10 finite numbers of :data:`FIELDS`, a negative or
            non-integer id, or a type outside 1-5; the message starts with ``where``.
    """
    if len(parts) != len(FIELDS):
        raise TrackFormatError(
            f"{where}: expected {len(FIELDS)} fields ({' '.join(FIELDS)}), got {len(parts)}"
        )
    values: list[float] = []
    for name, text in zip(FIELDS, parts, strict=True):
        try:
            value = float(text)
        except ValueError:
            raise TrackFormatError(f"{where}: field {name} is not a number: {text!r}") from None
        if not math.isfinite(value):
            raise TrackFormatError(f"{where}: field {name} is not finite: {text!r}")
        values.append(value)
    frame = _integer(values[0], "frame_id", where)
    object_id = _integer(values[1], "object_id", where)
    object_type = _integer(values[2], "object_type", where)
    if frame < 0 or object_id < 0:
        raise TrackFormatError(f"{where}: frame_id and object_id must be >= 0")
    if object_type not in OBJECT_TYPES:
        raise TrackFormatError(f"{where}: field object_type must be 1-5, got {object_type}")
    return frame, object_id, object_type, values[3], values[4]


def read_tracks(path: Path) -> Tracks:
    """Read and validate one Apolloscape-format file (``.txt`` or ``.txt.gz``).

    Blank lines and comment lines (starting with ``#``) are skipped. Every other
    line must hold the 10 numeric, finite fields of :data:`FIELDS`, integer
    non-negative frame and object ids, a type in 1-5, and no (frame, object)
    pair may repeat.

    Raises:
        FileNotFoundError: the file does not exist.
        TrackFormatError: a malformed line; the message names the file, the
            line number (1-based) and the field.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"track file not found: {path}")
    rows: list[tuple[int, int, int, float, float]] = []
    seen: dict[tuple[int, int], int] = {}
    for number, line in enumerate(_open_text(path), start=1):
        parts = line.split()
        if not parts or parts[0].startswith("#"):
            continue
        where = f"{path}:{number}"
        row = _parse_line(parts, where)
        frame, object_id = row[0], row[1]
        key = (frame, object_id)
        if key in seen:
            raise TrackFormatError(
                f"{where}: object {object_id} appears twice in frame {frame} "
                f"(first on line {seen[key]})"
            )
        seen[key] = number
        rows.append(row)
    if not rows:
        raise TrackFormatError(f"{path}: no data lines")
    frames = np.unique([row[0] for row in rows])
    if len(frames) > 1 and np.diff(frames).min() > 1:
        raise TrackFormatError(
            f"{path}: frame ids step by at least {np.diff(frames).min()} (e.g. {frames[0]}, "
            f"{frames[1]}); expected consecutive frame ids, one every {DT} s")
    rows.sort(key=lambda row: (row[0], row[1]))
    table = np.array([row[:3] for row in rows], dtype=np.int64)
    return Tracks(
        frame=table[:, 0],
        object_id=table[:, 1],
        object_type=table[:, 2].astype(np.int8),
        xy=np.array([row[3:] for row in rows], dtype=np.float64),
        source=str(path),
    )
