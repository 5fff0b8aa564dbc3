"""Contacts of the victim and the adversary, and where the collision sources disagree."""

from __future__ import annotations

from sim.contacts import ContactLog, disagreement_text
from tests.sim.test_metrics_worlds import make_world


def _step(log: ContactLog, step: int, adversary_x: float, sumo=()) -> list[str]:
    world = make_world([{"id": "victim", "x": 0.0, "y": 0.0},
                        {"id": "adversary", "x": 50.0, "y": 0.0},
                        {"id": "bus", "x": adversary_x, "y": 0.0, "length": 12.0}],
                       step=step, sumo_collisions=sumo)
    return log.update(world)


def test_a_contact_is_recorded_once_when_it_starts() -> None:
    log = ContactLog(("victim", "adversary"))
    assert _step(log, 0, 70.0) == []
    assert _step(log, 1, 55.0) == ["contact adversary<->bus (boxes)"]  # 8.5 m < 2.5 + 6
    assert _step(log, 2, 55.0) == []  # the same contact goes on
    assert [(c.tracked, c.other, c.source) for c in log.contacts] == [
        ("adversary", "bus", "boxes")]
    assert log.of("adversary")[0]["time"] == 0.1 and log.of("victim") == []


def test_a_contact_one_source_saw_alone_is_a_disagreement() -> None:
    log = ContactLog(("victim", "adversary"))
    _step(log, 0, 55.0, sumo=(("bus", "adversary"),))  # both saw it
    _step(log, 1, 80.0, sumo=(("victim", "bus"),))  # SUMO alone (the bus is far)
    (entry,) = log.disagreements()
    assert (entry["tracked"], entry["other"], entry["missed_by"]) == ("victim", "bus", "boxes")
    assert disagreement_text(entry) == ("collision sources disagree: SUMO saw victim<->bus, "
                                        "our boxes did not")
