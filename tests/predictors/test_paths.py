"""Paths written into result files carry no absolute path of the machine."""

from __future__ import annotations

from pathlib import Path

from predictors.paths import REPOSITORY, portable


def test_inside_the_repository_relative_outside_only_the_name(tmp_path: Path) -> None:
    assert portable(REPOSITORY / "predictors" / "data" / "sumo") == "predictors/data/sumo"
    assert portable(tmp_path / "held_out") == "held_out"


def test_no_stored_result_names_a_machines_absolute_path() -> None:
    import re

    absolute = re.compile(r"(?<![\w.:])/(?:home|root|work|tmp|Users|opt|mnt|srv|var)/")
    stored = [path for folder in ("benchmarks/results", "predictors/checkpoints", "docs")
              for path in (REPOSITORY / folder).rglob("*")
              if path.suffix in {".json", ".md", ".csv"}]
    assert stored
    offending = [path.relative_to(REPOSITORY).as_posix() for path in stored
                 if absolute.search(path.read_text(errors="replace"))]
    assert offending == []
