"""``benchmarks/bench_episode.py``'s arguments: shipped scene names pass, others do not."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path

import pytest

SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_episode.py"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("bench_episode", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_default_scenes_and_an_attack_scene_are_accepted(bench, monkeypatch) -> None:
    monkeypatch.setattr(sys, "argv", ["bench_episode.py", "--attack-scene", "phantom_cut_in"])
    args = bench.parse_args()
    assert args.scenes == list(bench.SCENES)
    assert args.attack_scene == "phantom_cut_in"


def test_an_unknown_scene_is_refused(bench, monkeypatch, capsys) -> None:
    monkeypatch.setattr(sys, "argv", ["bench_episode.py", "--scenes", "urban_grid", "nowhere"])
    with pytest.raises(SystemExit):
        bench.parse_args()
    assert "nowhere" in capsys.readouterr().err
