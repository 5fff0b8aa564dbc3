"""The worked example in docs/examples runs and does what it says."""

from __future__ import annotations

import re
import runpy
from pathlib import Path

import pytest

EXAMPLE = Path(__file__).parents[2] / "docs" / "examples" / "attack_your_predictor.py"


def test_attack_your_predictor_example(capsys: pytest.CaptureFixture,
                                       monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr("sys.argv", [str(EXAMPLE), "--cases", "3"])
    runpy.run_path(str(EXAMPLE), run_name="__main__")
    lines = capsys.readouterr().out.strip().splitlines()
    assert [line.split(":")[0].strip() for line in lines] == ["constant-acceleration", "grip"]
    for line in lines:
        before, after, feasible = re.search(
            r"J ([\d.]+) m -> ([\d.]+) m \(3 cases\), feasible (\d+)%", line).groups()
        assert float(after) < 0.3 * float(before) and feasible == "100"
