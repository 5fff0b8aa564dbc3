"""The in-loop attack's permissible sets beyond the paper's (``docs/attack.md``, "In the
closed loop"): each state's radius shrinks with the nominal's progress (a car cannot be
driven sideways or backwards), and the adversary's lane is the attack's corridor
(``attack.keep_lane``). Used by the online attack, the replay attack and the independent
check of every executed window."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import shapely
import torch

from attacks.constraints import Corridor, forward_radius
from sim.adversary import Adversary

MAX_TURN = math.radians(30.0)
"""How far a perturbation may turn a step of the nominal (about, :func:`attacks.constraints.
forward_radius`): each state's radius shrinks with the nominal's progress, so that a slow or
standing adversary is not moved sideways or backwards, which no car can drive."""

LANE_MARGIN = 0.25
"""m the adversary's box keeps from its lane's lines under ``attack.keep_lane``: the 2 Hz
states are checked, the 10 Hz motion between them may bulge by millimetres on a curve, and
the victim's planner counts a box touching its lane line as in its lane (``leader``)."""
CORRIDOR_SAMPLES = 5
"""Points per tick of the lane corridor's centre line (10 Hz at 2 Hz ticks)."""


def state_radius(adversary: Adversary, first: float, count: int, dt: float,
                 radius: float, max_curvature: float | None = None) -> np.ndarray:
    """``(count,)`` m: each state's radius at ``first`` s and the ``count - 1`` ticks of
    ``dt`` s after it, from ``adversary``'s nominal around them (:data:`MAX_TURN`, and
    ``max_curvature`` 1/m when given: ``attack.max_curvature``; before the script's start
    the nominal is not known)."""
    times = first + dt * np.arange(-1, count + 1)
    nominal = adversary.nominal_at(times)
    nominal[times < adversary.nominal_start - 1e-9] = np.nan
    return forward_radius(nominal, radius, MAX_TURN, max_curvature)


@dataclass(frozen=True)
class LaneCorridor:
    """The adversary's lane around a run of its states, as the attack's corridor.

    Attributes:
        centre: ``(K, 2)`` m, its nominal path at 10 Hz from a tick before the first state
            to a tick after the last (from the script's start on).
        half_width: m each state may be from ``centre`` (:func:`lane_half_width`).
        start: s of simulation time the script starts at (states before it are not the
            script's: no corridor).
    """

    centre: np.ndarray
    half_width: float
    start: float

    def constraint(self) -> Corridor:
        """The corridor of :func:`attacks.constraints.build_constraints` (one case)."""
        segments = np.stack([self.centre[:-1], self.centre[1:]], axis=1)[None]
        return Corridor(torch.as_tensor(segments),
                        torch.full(segments.shape[:2], self.half_width, dtype=torch.float64))

    def check_args(self, times: np.ndarray) -> dict:
        """``corridors`` and ``corridor_slack`` of :func:`attacks.feasibility.check_trajectories`
        for one case of states at ``times (P,)`` s: within ``half_width`` of the centre line
        (anywhere before the script's start)."""
        slack = np.where(times >= self.start - 1e-9, self.half_width, np.inf)
        return {"corridors": [shapely.LineString(self.centre)], "corridor_slack": slack[None]}


def lane_half_width(lane_width: float, width: float) -> float:
    """m a ``width`` m wide car's centre may be from its lane's centre line, its box keeping
    :data:`LANE_MARGIN` from both lines of a ``lane_width`` m lane (0 at least)."""
    return max(0.0, 0.5 * (lane_width - width) - LANE_MARGIN)


def lane_corridor(adversary: Adversary, first: float, count: int, dt: float,
                  half_width: float) -> LaneCorridor:
    """The :class:`LaneCorridor` of the states at ``first`` s and the ``count - 1`` ticks of
    ``dt`` s after it."""
    times = np.arange(-1, count + 1e-9, 1.0 / CORRIDOR_SAMPLES) * dt + first
    times = times[times >= adversary.nominal_start - 1e-9]
    centre = adversary.nominal_at(times)
    if len(centre) < 2:
        centre = np.vstack([centre, centre])
    return LaneCorridor(centre, half_width, adversary.nominal_start)
