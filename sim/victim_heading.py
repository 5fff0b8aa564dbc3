"""The victim's box keeps to its path's heading where SUMO's angle is an artefact.

A car cannot turn or slide sideways without rolling. SUMO's lane change (a lane-change
duration, no sub-lane model) moves a vehicle sideways even at speed 0 and turns its angle
with the sideways motion, and once the change is over a vehicle that stands, or creeps
off, keeps that angle for seconds. On a real street (a victim standing nose to nose with
an oncoming tram on a shared lane, then changing lanes) the victim's box stood 28 degrees
off its lane, its rear corner in the tram's lane, and our box check reported a collision
SUMO never had.

From the start of each lane change of the victim until SUMO's angle is back near its
path's heading, :class:`LaneChangeHeading` keeps the angle within :data:`HEADING_SLACK`
of that heading, more while it changes lanes at speed (:data:`LANE_CHANGE_SLACK_RATE`:
a car changing lanes does point across its lane), turning its box about SUMO's
front-bumper position (the point SUMO reports), for every consumer of the step's
snapshot: planner, metrics and recording. The bound grows with the speed and is applied
as a clamp, so the box turns continuously: no yaw-rate spike where it starts or stops.
Elsewhere SUMO's angle stands: entering a junction's curve SUMO's chord from rear to front
lags the path's tangent by 10 degrees and more, which is right.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from sim.path import PathFrame
from sim.state import WorldState
from sim.world import centre_from_front

HEADING_SLACK = math.radians(5.0)
"""rad the victim's angle may differ from its path's heading (curves: SUMO's angle is the
chord from rear to front, within a degree or two of the path's heading at the centre)."""
LANE_CHANGE_SLACK_RATE = math.radians(10.0)
"""rad more per m/s of speed while the victim changes lanes (25 degrees at 2 m/s)."""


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
    old = float(state.yaw[row])
    skew = math.remainder(old - heading, 2.0 * math.pi)
    if abs(skew) <= slack:
        return state, 0.0
    yaw_new = heading + math.copysign(slack, skew)
    half = 0.5 * float(state.length[row])
    front = state.xy[row] + half * np.array([math.cos(old), math.sin(old)])
    xy, yaw = state.xy.copy(), state.yaw.copy()
    xy[row] = centre_from_front(front, yaw_new, state.length[row])
    yaw[row] = math.remainder(yaw_new, 2.0 * math.pi)
    return dataclasses.replace(state, xy=xy, yaw=yaw, _index={}), skew - math.copysign(slack, skew)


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
