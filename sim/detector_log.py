"""What a detector defence (``predictor.defense.type: detector_fallback``) flagged in one
episode: per prediction tick the agents fed to the predictor and those flagged, summed into
the episode's ``defense`` record (``docs/defenses.md``, "In the closed loop")."""

from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass
class DetectorTally:
    """Counts over the prediction ticks of one episode.

    Attributes:
        victim_id: the victim (scored too, but never an attacker).
        adversary_id: the adversary, or None in a scene without one.
    """

    victim_id: str
    adversary_id: str | None
    ticks: int = 0
    scored: int = 0
    """(tick, agent) pairs scored, the victim excluded."""
    flagged: int = 0
    """Of those, flagged."""
    adversary_ticks: int = 0
    """Ticks the adversary was fed to the predictor."""
    adversary_flagged: int = 0
    first_adversary_flag: float = math.nan
    """s of simulation time of the first tick the adversary was flagged."""
    victim_flagged: int = 0

    def update(self, time: float, fed: tuple[str, ...], flagged: tuple[str, ...]) -> None:
        """One tick: the agents ``fed`` to the predictor and those ``flagged`` (ids)."""
        self.ticks += 1
        marked = set(flagged)
        others = [vid for vid in fed if vid != self.victim_id]
        self.scored += len(others)
        self.flagged += sum(vid in marked for vid in others)
        self.victim_flagged += self.victim_id in marked
        if self.adversary_id in fed:
            self.adversary_ticks += 1
            if self.adversary_id in marked:
                self.adversary_flagged += 1
                if math.isnan(self.first_adversary_flag):
                    self.first_adversary_flag = time

    def summary(self) -> dict:
        """The episode's ``defense`` record: counts and rates (None where undefined).

        ``false_alarm_rate``: flags of agents other than the adversary per such agent scored
        (the others are real traffic: every flag of one is a false alarm);
        ``adversary_flag_rate``: flags of the adversary per tick it was scored.
        """
        others_scored = self.scored - self.adversary_ticks
        others_flagged = self.flagged - self.adversary_flagged
        return {
            "ticks": self.ticks, "scored": self.scored,
            "flagged": self.flagged, "victim_flagged": self.victim_flagged,
            "adversary_ticks": self.adversary_ticks,
            "adversary_flagged": self.adversary_flagged,
            "adversary_flag_rate": (self.adversary_flagged / self.adversary_ticks
                                    if self.adversary_ticks else None),
            "first_adversary_flag_time": (None if math.isnan(self.first_adversary_flag)
                                          else self.first_adversary_flag),
            "false_alarm_rate": others_flagged / others_scored if others_scored else None,
        }
