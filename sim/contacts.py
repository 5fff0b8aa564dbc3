"""Contacts of the tracked agents (victim, adversary) with anyone, and where our boxes and
SUMO's collision list disagree.

The victim's collisions are a metric (:mod:`sim.metrics.collision`); this log also
covers the adversary, whose contacts with third parties are no reaction of the
victim but say whether a scripted or attacking adversary drove through traffic.
A contact is a pair whose oriented boxes overlap (``source: boxes``) or that SUMO
lists as a collision (``source: sumo``), recorded on its first step; a contact one
source saw and the other did not within :data:`AGREEMENT_WINDOW` s is a
disagreement (SUMO misses lateral contacts across lanes; our boxes miss nothing
SUMO reports between two steps unless the vehicles passed through each other). Boxes of
agents on roads that do not meet (one crossing the other on a bridge:
:func:`sim.meeting.may_meet`) never touch.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from sim.lane_graph import LaneGraph
from sim.meeting import may_meet
from sim.metrics.boxes import box_corners, boxes_overlap
from sim.state import WorldState

AGREEMENT_WINDOW = 1.0
"""s: the other source must report the same pair this close in time to agree."""


@dataclass(frozen=True)
class Contact:
    """The start of a contact of ``tracked`` with ``other`` at ``time`` s seen by ``source``."""

    time: float
    tracked: str
    other: str
    source: str

    def as_dict(self) -> dict:
        return {"time": self.time, "tracked": self.tracked, "other": self.other,
                "source": self.source}


class ContactLog:
    """Feed every snapshot to :meth:`update`; read :meth:`summary` at the end."""

    def __init__(self, tracked: tuple[str, ...], graph: LaneGraph | None = None) -> None:
        """``graph``: the network's lanes, which say whose roads meet (None: everyone's)."""
        self.tracked, self.graph = tracked, graph
        self.contacts: list[Contact] = []
        self._touching: dict[str, set[tuple[str, str]]] = {"boxes": set(), "sumo": set()}

    def update(self, world: WorldState) -> list[str]:
        """Record the contacts starting at this step; returns their event texts."""
        now = {"boxes": self._box_pairs(world), "sumo": self._sumo_pairs(world)}
        events = []
        for source, pairs in now.items():
            for tracked, other in sorted(pairs - self._touching[source]):
                self.contacts.append(Contact(world.time, tracked, other, source))
                if source == "boxes" and tracked != self._victim:
                    events.append(f"contact {tracked}<->{other} (boxes)")
            self._touching[source] = pairs
        return events

    @property
    def _victim(self) -> str:
        return self.tracked[0]

    def _box_pairs(self, world: WorldState) -> set[tuple[str, str]]:
        pairs = set()
        for tracked in self.tracked:
            if not world.has(tracked):
                continue
            me = world.index(tracked)
            radius = 0.5 * np.hypot(world.length, world.width)  # circumscribed circles
            near = np.hypot(*(world.xy - world.xy[me]).T) < radius + radius[me]
            near[me] = False
            rows = np.flatnonzero(near)
            rows = rows[may_meet(world, self.graph, me, rows)]
            if not len(rows):
                continue
            mine = box_corners(world.xy[me], world.yaw[me], world.length[me], world.width[me])
            theirs = box_corners(world.xy[rows], world.yaw[rows], world.length[rows],
                                 world.width[rows])
            hit = boxes_overlap(mine[None], theirs)
            pairs |= {(tracked, world.ids[i]) for i in rows[hit]}
        return pairs

    def _sumo_pairs(self, world: WorldState) -> set[tuple[str, str]]:
        pairs = set()
        for collider, victim in world.sumo_collisions:
            for tracked, other in ((collider, victim), (victim, collider)):
                if tracked in self.tracked:
                    pairs.add((tracked, other))
        return pairs

    def disagreements(self) -> list[dict]:
        """Contacts one source saw and the other did not (within the window)."""
        found = []
        for contact in self.contacts:
            other_source = "sumo" if contact.source == "boxes" else "boxes"
            agreed = any(c.source == other_source and c.tracked == contact.tracked
                         and c.other == contact.other
                         and abs(c.time - contact.time) <= AGREEMENT_WINDOW
                         for c in self.contacts)
            if not agreed:
                found.append({**contact.as_dict(), "missed_by": other_source})
        return found

    def of(self, tracked: str | None) -> list[dict]:
        """The contacts of ``tracked`` (the adversary), as JSON-ready dicts."""
        return [c.as_dict() for c in self.contacts if c.tracked == tracked]


def disagreement_text(entry: dict) -> str:
    """The event text of a disagreement."""
    seen = "our boxes" if entry["source"] == "boxes" else "SUMO"
    missed = "SUMO's collision list" if entry["missed_by"] == "sumo" else "our boxes"
    return (f"collision sources disagree: {seen} saw {entry['tracked']}<->{entry['other']}, "
            f"{missed} did not")
