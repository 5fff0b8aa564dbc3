"""How long the victim stood, and behind what (sim.standstill)."""

from __future__ import annotations

import pytest

from sim.standstill import STANDSTILL_NOTICE, StandstillLog


def test_a_long_standstill_is_told_once_per_spell_and_summed() -> None:
    """The victim queued 30 s behind a parked delivery car; the run read plain "safe"."""
    log = StandstillLog()
    events = []
    for k in range(400):  # 0.1 s steps: moving, 30 s standing behind v_1, moving, 5 s standing
        t = 0.1 * k
        standing = 5.0 <= t < 35.0 or t >= 36.0
        events += log.update(t, 0.0 if standing else 8.0, "leader", "v_1")
    assert events == ["the victim has stood for 10 s (since 5 s; command: leader v_1)"]
    summary = log.summary()
    assert summary["longest"] == pytest.approx(29.9) and summary["longest_start"] == 5.0
    assert summary["longest_behind"] == "leader v_1"
    assert summary["seconds"] == pytest.approx(29.9 + 3.9)
    assert STANDSTILL_NOTICE == 10.0


def test_a_victim_that_never_stands_has_nothing_to_tell() -> None:
    log = StandstillLog()
    assert all(log.update(0.1 * k, 5.0, "free", "") == [] for k in range(100))
    assert log.summary() == {"seconds": 0.0, "longest": 0.0, "longest_start": None,
                             "longest_behind": ""}
