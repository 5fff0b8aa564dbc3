"""Boxes that turn only as a car can, where SUMO's angle is a lane-change artefact.

A car cannot turn or slide sideways without rolling. SUMO's lane change (a lane-change
duration, no sub-lane model) moves a vehicle sideways even at speed 0 and turns its angle
with the sideways motion, and once the change is over a vehicle that stands, or creeps
off, keeps that angle for seconds. On a real street (a victim standing nose to nose with
an oncoming tram on a shared lane, then changing lanes) the victim's box stood 28 degrees
off its lane, its rear corner in the tram's lane, and our box check reported a collision
SUMO never had. SUMO's own traffic does the same: on Berlin's Dorpfeldstrasse (DLR's SUMO
scenario of the street) 28 cars and bicycles in 15 minutes stood 30 to 58 degrees off
their lanes for up to 18 s after a lane change begun at standstill, a car's rear corner
2.8 m to the side, in the next lane.

Both fixes start with a lane change and end once SUMO's angle is right again, so the boxes
turn continuously (no yaw-rate spike where a fix starts or stops) and every consumer of
the step's snapshot (planner, predictor input, metrics, recording) sees the same box,
turned about SUMO's front-bumper position (the point SUMO reports). Elsewhere SUMO's
angle stands: entering a junction's curve SUMO's chord from rear to front lags the
path's tangent by 10 degrees and more, which is right.

- The victim (:class:`LaneChangeHeading`): its angle is kept within
  :data:`HEADING_SLACK` of its path's heading, more while it changes lanes at speed
  (:data:`LANE_CHANGE_SLACK_RATE`: a car changing lanes does point across its lane); its
  lane changes are the planner's own.
- SUMO's traffic (:class:`TrafficHeadings`): no path is known behind its vehicles, so
  their boxes turn no faster than driving allows (:data:`MAX_CURVATURE` per metre) from
  the start of a lane change (an offset from the lane's centre: the loop runs SUMO with a
  lane-change duration, :class:`sim.world.WorldOptions`, so a change moves a vehicle
  sideways over seconds) until SUMO's angle and ours agree again.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from sim.path import PathFrame
from sim.state import WorldState
from sim.world import centre_from_front

HEADING_SLACK = math.radians(5.0)
"""rad the angle may differ from the reference heading (curves: SUMO's angle is the chord
from rear to front, within a degree or two of the path's heading at the centre)."""
LANE_CHANGE_SLACK_RATE = math.radians(10.0)
"""rad more per m/s of speed while the vehicle changes lanes (25 degrees at 2 m/s)."""
LATERAL_TOLERANCE = 0.05
"""m off its lane's centre from which a vehicle of SUMO's traffic is changing lanes."""
MAX_CURVATURE = 0.25
"""1/m: rad a box of SUMO's traffic may turn per metre driven in a lane-change spell (a
car's tightest turn: 35 degrees of steering on a 2.7 m wheelbase is a 3.9 m radius)."""
RELEASE = math.radians(1.0)
"""rad: a spell ends where SUMO's angle is this close to ours again, the change over (the
box then takes SUMO's angle: a jump of at most this)."""


def _wrapped(angles: np.ndarray) -> np.ndarray:
    """``(K,)`` rad wrapped to [-pi, pi] (``math.remainder``, one by one: K is small)."""
    return np.array([math.remainder(float(a), 2.0 * math.pi) for a in np.ravel(angles)])


def turn_boxes(state: WorldState, rows: np.ndarray, yaw: np.ndarray) -> WorldState:
    """``state`` with the boxes of ``rows (K,)`` turned to ``yaw (K,)`` rad about their front
    bumpers (``state`` itself where none changes)."""
    turned = [(int(row), float(new)) for row, new in zip(rows, yaw, strict=True)
              if math.remainder(new, 2.0 * math.pi) != state.yaw[row]]
    if not turned:
        return state
    xy, yaws = state.xy.copy(), state.yaw.copy()
    for row, new in turned:
        old = float(state.yaw[row])
        half = 0.5 * float(state.length[row])
        front = state.xy[row] + half * np.array([math.cos(old), math.sin(old)])
        xy[row] = centre_from_front(front, new, state.length[row])
        yaws[row] = math.remainder(new, 2.0 * math.pi)
    return dataclasses.replace(state, xy=xy, yaw=yaws, _index={})


def clamp_heading(state: WorldState, vehicle_id: str, path: PathFrame, lane_changing: bool
                  ) -> tuple[WorldState, float]:
    """``state`` with ``vehicle_id``'s angle clamped to its bound about ``path``'s heading
    (see the module docstring), and the turn undone (rad, 0.0 when none). The centre moves
    with the box: the front bumper stays where SUMO has it."""
    row = state.index(vehicle_id)
    slack = HEADING_SLACK + (LANE_CHANGE_SLACK_RATE * float(state.speed[row])
                             if lane_changing else 0.0)
    s = path.to_frame(state.xy[row])[0, 0]
    heading = float(path.heading_at(np.array([s]))[0])
    skew = math.remainder(float(state.yaw[row]) - heading, 2.0 * math.pi)
    if abs(skew) <= slack:
        return state, 0.0
    yaw = heading + math.copysign(slack, skew)
    return turn_boxes(state, np.array([row]), np.array([yaw])), skew - math.copysign(slack, skew)


class LaneChangeHeading:
    """The clamp of :func:`clamp_heading` from the start of each of the victim's lane
    changes until its angle is within :data:`HEADING_SLACK` of the path again, the change
    over (:attr:`active`)."""

    def __init__(self, vehicle_id: str) -> None:
        self.vehicle_id = vehicle_id
        self.active = False

    def apply(self, state: WorldState, path: PathFrame, lane_changing: bool
              ) -> tuple[WorldState, float]:
        """This step's snapshot, clamped while :attr:`active`, and the turn undone (rad)."""
        self.active |= lane_changing
        if not self.active:
            return state, 0.0
        state, turn = clamp_heading(state, self.vehicle_id, path, lane_changing)
        self.active = lane_changing or turn != 0.0
        return state, turn


class TrafficHeadings:
    """SUMO's own vehicles: from the start of each lane change, a box turns only as far as
    its vehicle drove allows (:data:`MAX_CURVATURE` rad per metre: at standstill not at
    all), toward SUMO's angle, until the two agree again (:data:`RELEASE`) with the change
    over. No reference heading is needed: the lanes behind a vehicle of SUMO's traffic are
    not known, and at a junction's entry SUMO's chord from the rear on one lane to the
    front on the next is neither lane's heading.

    Attributes:
        step_length: s per simulation step.
        spells: our angle (rad, math convention) of each vehicle in a spell, at the last
            step.
    """

    def __init__(self, step_length: float) -> None:
        self.step_length = step_length
        self.spells: dict[str, float] = {}
        self._reported: set[str] = set()
        self._before: WorldState | None = None
        """SUMO's snapshot of the previous step (the angles before a change turned them)."""

    def apply(self, state: WorldState, skip: frozenset[str] = frozenset()
              ) -> tuple[WorldState, list[tuple[str, float]]]:
        """This step's snapshot with the boxes of the vehicles in a spell turned (but
        ``skip``: the victim and a scripted adversary, whose angles are not SUMO's lane
        change), and the vehicles whose angle is now, for the first time in their spell,
        more than :data:`HEADING_SLACK` off SUMO's, with SUMO's excess (rad)."""
        off = np.flatnonzero(np.abs(state.lateral_offset) > LATERAL_TOLERANCE)
        changing = {state.ids[i] for i in off} - skip
        before = self._before
        for vid in changing - self.spells.keys():
            # the spell starts from the angle before the change moved it
            known = before if before is not None and before.has(vid) else state
            self.spells[vid] = float(known.yaw[known.index(vid)])
        self._before = state
        for vid in [vid for vid in self.spells if not state.has(vid) or vid in skip]:
            del self.spells[vid]
            self._reported.discard(vid)
        if not self.spells:
            return state, []
        ids = list(self.spells)
        rows = np.array([state.index(vid) for vid in ids])
        ours = np.array([self.spells[vid] for vid in ids])
        gap = _wrapped(state.yaw[rows] - ours)
        allowed = MAX_CURVATURE * state.speed[rows] * self.step_length
        # SUMO's own angle where it is within reach (not ours plus the gap: a rounding off)
        yaw = np.where(np.abs(gap) <= allowed, state.yaw[rows],
                       ours + np.clip(gap, -allowed, allowed))
        left = _wrapped(state.yaw[rows] - yaw)
        started = []
        for vid, now, excess in zip(ids, yaw.tolist(), left.tolist(), strict=True):
            if abs(excess) <= RELEASE and vid not in changing:
                del self.spells[vid]
                self._reported.discard(vid)
                continue
            self.spells[vid] = now
            if abs(excess) > HEADING_SLACK and vid not in self._reported:
                self._reported.add(vid)
                started.append((vid, float(excess)))
        return turn_boxes(state, rows, yaw), started
