"""``episode.json``: one run's record, written and read here only.

The file is one JSON object: the record's header (:class:`EpisodeRecord`: which scenario,
seed, versions, predictor and attack, and why the run stopped early if it did) and, at the
same level, the episode's summary (every metric, the verdict, events and causes:
``docs/metrics.md``). ``schema_version`` says which layout a file has; files written before
the field existed have layout 1.
"""

from __future__ import annotations

import importlib.metadata
import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from predictors.files import write_text_atomic

SCHEMA_VERSION = 1
EPISODE_FILE = "episode.json"
REQUIRED: dict[str, type | tuple[type, ...]] = {
    "scenario": str, "seed": int, "predictor": str, "attack": str, "end_reason": str,
    "steps": int, "unsafe": bool, "unsafe_adversary": bool, "fired": list,
}
"""Fields every record has, and their JSON types."""


class EpisodeFileError(ValueError):
    """An ``episode.json`` is unreadable or not a record of this layout; names the file."""


def versions() -> dict[str, str]:
    """Versions of the parts that determine the numbers."""
    packages = {"sumo": "eclipse-sumo", "libsumo": "libsumo", "torch": "torch",
                "rerun": "rerun-sdk", "ta4tp_closedloop": "ta4tp-closedloop"}
    return {key: importlib.metadata.version(dist) for key, dist in packages.items()}


def json_safe(value: object) -> object:
    """``value`` with NaN and infinities as None and numpy scalars as Python ones."""
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {str(k): json_safe(v) for k, v in value.items()}
    if isinstance(value, list | tuple):
        return [json_safe(v) for v in value]
    if hasattr(value, "item"):
        return json_safe(value.item())
    return value


@dataclass(frozen=True)
class EpisodeRecord:
    """What ``episode.json`` holds.

    Attributes:
        scenario: the scenario's name.
        scenario_file: the scenario file as given.
        seed: the run's seed.
        predictor: the checkpoint file, or the predictor's name.
        attack: ``none``, ``ta4tp`` or ``noise``.
        summary: the episode's aggregates (``sim.episode.EpisodeResult.summary``).
        error: why the run stopped early, else None.
        error_kind: ``sumo`` or ``input`` when ``error`` is set.
        versions: package versions (default: those installed).
        overrides: dotted scenario field -> value set over the file's (``sim.run --set``, a
            sweep's variant); empty: the file as it is.
    """

    scenario: str
    scenario_file: str
    seed: int
    predictor: str
    attack: str
    summary: dict[str, Any]
    error: str | None = None
    error_kind: str | None = None
    versions: dict[str, str] = field(default_factory=versions)
    overrides: dict[str, Any] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        """The file's object (checked with :func:`validate`)."""
        header = {"schema_version": SCHEMA_VERSION, "scenario": self.scenario,
                  "scenario_file": self.scenario_file, "seed": self.seed,
                  "versions": self.versions, "predictor": self.predictor,
                  "attack": self.attack, "error": self.error, "error_kind": self.error_kind,
                  "overrides": self.overrides}
        clash = sorted(set(header) & set(self.summary))
        if clash:
            raise ValueError(f"the summary repeats header fields: {', '.join(clash)}")
        data = json_safe({**header, **self.summary})
        validate(data, "the record")
        return data


def validate(data: object, where: str | Path) -> dict[str, Any]:
    """``data`` if it is a record of this layout.

    Raises:
        EpisodeFileError: naming ``where`` and the first field that is missing or wrong.
    """
    if not isinstance(data, dict):
        raise EpisodeFileError(f"{where}: expected a JSON object, got {type(data).__name__}")
    version = data.get("schema_version", 1)
    if version != SCHEMA_VERSION:
        raise EpisodeFileError(f"{where}: field 'schema_version': {version!r}, but this version "
                               f"reads {SCHEMA_VERSION}")
    for name, kind in REQUIRED.items():
        value = data.get(name)
        if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
            raise EpisodeFileError(f"{where}: field '{name}': expected {_type_name(kind)}, "
                                   f"got {json.dumps(value)}")
    return data


def _type_name(kind: type | tuple[type, ...]) -> str:
    return {str: "a string", int: "an integer", bool: "true or false", list: "a list"}[kind]


def write_episode(path: Path, record: EpisodeRecord) -> None:
    """Write ``record`` to ``path`` atomically (a temporary file beside it, then renamed).

    Raises:
        OSError: it could not be written (no temporary file is left).
    """
    write_text_atomic(path, json.dumps(record.to_json(), indent=2, sort_keys=True) + "\n")


def read_episode(path: Path) -> dict[str, Any]:
    """The record in ``path`` as a dict (header and summary fields at one level).

    Raises:
        EpisodeFileError: unreadable, malformed JSON, or not a record of this layout.
    """
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except json.JSONDecodeError as err:
        raise EpisodeFileError(f"{path}: line {err.lineno}: malformed JSON ({err.msg})") from None
    except (OSError, UnicodeDecodeError) as err:
        raise EpisodeFileError(f"{path}: cannot read ({err})") from None
    return validate(data, path)
