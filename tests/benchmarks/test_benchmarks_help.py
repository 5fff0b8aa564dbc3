"""``python benchmarks/<script>.py --help`` imports neither torch, SUMO nor pandas."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from predictors.data import DATASETS

REPO = Path(__file__).resolve().parents[2]
SCRIPTS = ("bench_attack", "bench_models", "bench_episode", "bench_sweep", "bench_defenses",
           "bench_detect", "bench_replay_reach", "bench_foreign_scenes")
HEAVY = {"torch", "libsumo", "pandas"}


def help_of(script: str) -> tuple[str, set[str]]:
    """The ``--help`` text of ``script`` and the top-level modules its process imported."""
    done = subprocess.run(
        [sys.executable, "-X", "importtime", str(REPO / "benchmarks" / f"{script}.py"), "--help"],
        cwd=REPO, capture_output=True, text=True, check=False, timeout=60,
    )
    assert done.returncode == 0, done.stderr
    imported = {line.rsplit("|", 1)[-1].strip().split(".")[0]
                for line in done.stderr.splitlines() if line.startswith("import time:")}
    return done.stdout, imported


@pytest.mark.parametrize("script", SCRIPTS)
def test_help_exits_0_without_heavy_imports(script: str) -> None:
    text, imported = help_of(script)
    assert "usage:" in text
    assert "argparse" in imported  # the import log was read
    assert not imported & HEAVY, sorted(imported & HEAVY)


def test_attack_help_lists_the_datasets_of_predictors_data() -> None:
    text, _ = help_of("bench_attack")
    assert "{" + ",".join(DATASETS) + "}" in text
