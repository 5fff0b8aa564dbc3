"""``sim.episode_file``: episode.json written and read by one module, with a schema version."""

from __future__ import annotations

import json
import math
from pathlib import Path

import pytest

from sim.episode_file import (
    SCHEMA_VERSION,
    EpisodeFileError,
    EpisodeRecord,
    read_episode,
    write_episode,
)

SUMMARY = {"end_reason": "duration", "steps": 3, "unsafe": False, "unsafe_adversary": False,
           "fired": [], "metrics": {"min_ttc": {"min": math.inf}}}


def _record(**changes: object) -> EpisodeRecord:
    fields = {"scenario": "s", "scenario_file": "scenarios/s.yaml", "seed": 1,
              "predictor": "cv", "attack": "none", "summary": SUMMARY, **changes}
    return EpisodeRecord(**fields)


def test_a_record_round_trips_with_its_schema_version(tmp_path: Path) -> None:
    path = tmp_path / "episode.json"
    write_episode(path, _record())
    data = read_episode(path)
    assert data["schema_version"] == SCHEMA_VERSION and data["seed"] == 1
    assert data["metrics"]["min_ttc"]["min"] is None  # not finite: null in JSON
    assert set(data["versions"]) >= {"sumo", "torch", "ta4tp_closedloop"}
    assert [p.name for p in tmp_path.iterdir()] == ["episode.json"]


def test_a_file_from_before_the_version_field_reads_as_layout_1(tmp_path: Path) -> None:
    path = tmp_path / "episode.json"
    write_episode(path, _record())
    data = json.loads(path.read_text())
    del data["schema_version"]
    path.write_text(json.dumps(data))
    assert read_episode(path)["scenario"] == "s"


@pytest.mark.parametrize(("change", "message"), [
    ({"schema_version": 7}, "field 'schema_version': 7, but this version reads 1"),
    ({"unsafe": "no"}, "field 'unsafe': expected true or false, got \"no\""),
    ({"seed": True}, "field 'seed': expected an integer, got true"),
    ({"steps": None}, "field 'steps': expected an integer, got null"),
])
def test_a_wrong_field_is_named_with_the_file(tmp_path: Path, change: dict,
                                              message: str) -> None:
    path = tmp_path / "episode.json"
    write_episode(path, _record())
    path.write_text(json.dumps({**json.loads(path.read_text()), **change}))
    with pytest.raises(EpisodeFileError, match=f"^{path}: {message}"):
        read_episode(path)


def test_malformed_json_names_the_line(tmp_path: Path) -> None:
    path = tmp_path / "episode.json"
    path.write_text('{\n  "seed": 1,\n  oops\n}')
    with pytest.raises(EpisodeFileError, match=r"line 3: malformed JSON"):
        read_episode(path)


def test_an_incomplete_or_clashing_summary_is_not_written(tmp_path: Path) -> None:
    with pytest.raises(EpisodeFileError, match="field 'fired'"):
        write_episode(tmp_path / "a.json", _record(summary={**SUMMARY, "fired": None}))
    with pytest.raises(ValueError, match="repeats header fields: seed"):
        write_episode(tmp_path / "b.json", _record(summary={**SUMMARY, "seed": 2}))
    assert list(tmp_path.iterdir()) == []
