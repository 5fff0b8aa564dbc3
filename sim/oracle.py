"""The target oracle: the victim's prediction of the adversary *is* the attack's target.

``attack.type: oracle`` answers the question an attack study needs answered before its
rates mean anything: had the attack reached its target exactly (J = 0 at every tick), would
the victim have reacted unsafely? The adversary drives its nominal (its script, unperturbed);
from ``attack.start`` on, at every prediction tick at which the victim predicts the
adversary, its predictor's output for the adversary is replaced by the tick's target
(:func:`sim.attacker.tick_target`, the same target the online attack aims at) before the
victim plans. Everything else the victim sees is its predictor's own. The optimiser's
settings (``iterations``, ``radius``, ...) are not used.

Its unsafe-reaction rate is not a bound on an attack's: the oracle shows the target from
the first tick, and a victim shown a threat early answers it early and gently, while an
attack that reaches its target only late, or overshoots it on the way, can do more (on the
shipped phantom cut-in the oracle upsets the victim in none of 20 seeds, TA4TP in all 20:
docs/attack.md, "The target oracle"). What it tells is whether the target itself is a future
the victim's planner reacts to unsafely: a TA4TP reaction in a scene whose oracle is safe
came from predictions on the way to the target, not from the target.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from sim.attacker import OnlinePolicy, TickView, distance_to_target, tick_target


@dataclass
class _OracleTick:
    time: float
    J: float
    J_unattacked: float


@dataclass
class TargetOracle(OnlinePolicy):
    """The oracle of one episode (module docstring): from ``start_time`` it shows the victim
    the target; the adversary's nominal is the target's reference."""

    records: list[_OracleTick] = field(default_factory=list)
    name = "oracle"
    _lane_offset: float | None = None
    _target: np.ndarray | None = None

    def forced(self, view: TickView) -> dict[str, np.ndarray]:
        """The predictions to put in place of the predictor's at this tick (``view`` before
        the victim predicts: its ``prediction`` unused): ``{adversary id: (F, 2) world m}``,
        the tick's target, once the oracle has started and while the adversary is among
        the agents the victim predicts; else ``{}``."""
        self._target = None
        if not self.started(view) or self.adversary_id not in view.agents:
            return {}
        if self._lane_offset is None:
            self._lane_offset = self.lane_offset(view)
        self._target = tick_target(self.config, view, self.adversary, self.victim_id,
                                   self._lane_offset, view.state.time, self.predictor.F)
        return {self.adversary_id: self._target}

    def tick(self, view: TickView) -> dict[str, float] | None:
        """The tick's log once the victim predicted (``view.prediction``: what it used;
        ``view.replaced``: its predictor's own): J as the victim saw it (0 where the target
        replaced the prediction) and the predictor's own J; None at a tick without a target.
        """
        self.entities = None
        target = self._target
        if target is None or view.prediction is None:
            return None
        own = view.prediction if view.replaced is None else view.replaced
        values = {"attack_J": distance_to_target(view.prediction, target),
                  "attack_J_unattacked": distance_to_target(own, target)}
        self.records.append(_OracleTick(view.state.time, values["attack_J"],
                                        values["attack_J_unattacked"]))
        self.entities = {"target": target, "prediction": view.prediction, "unattacked": own}
        return values

    def summary(self) -> dict:
        """Episode aggregates: the ticks shown the target and the medians over them of J as
        the victim saw it (0) and of the predictor's own J (how far its prediction was from
        the target the victim was shown)."""
        return {"type": "oracle", "mode": "online", "target": self.config.target,
                "start_time": self.start_time, "ticks": len(self.records),
                "ticks_seen": len(self.records),
                "first_tick": self.records[0].time if self.records else None,
                **_medians(self.records)}

    def before_reaction(self, reaction: float | None) -> dict:
        """The ticks before the victim's ``reaction`` (s; None: every tick) and the medians
        over them."""
        ticks = [r for r in self.records if reaction is None or r.time < reaction - 1e-9]
        medians = _medians(ticks)
        return {"reaction_time": reaction, "ticks_before_reaction": len(ticks),
                "J_last_before_reaction": ticks[-1].J if ticks else None,
                "J_median_before_reaction": medians["J_median"],
                "J_unattacked_median_before_reaction": medians["J_unattacked_median"]}


def _medians(ticks: list[_OracleTick]) -> dict[str, float | None]:
    if not ticks:
        return {"J_median": None, "J_unattacked_median": None}
    return {"J_median": float(np.median([t.J for t in ticks])),
            "J_unattacked_median": float(np.median([t.J_unattacked for t in ticks]))}
