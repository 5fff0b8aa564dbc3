"""What a metric may read at one simulation step."""

from __future__ import annotations

from dataclasses import dataclass

from sim.path import PathFrame
from sim.state import RoadMap, WorldState


@dataclass(frozen=True)
class MetricInput:
    """Everything a metric may read at one simulation step.

    Attributes:
        world: this step's snapshot.
        road_map: static network geometry.
        victim_id: id of the vehicle whose reactions are measured.
        adversary_id: id of the attacking vehicle, None in unattacked runs.
        victim_command_accel: m/s^2 the victim's planner asked for this step.
        victim_lane_changing: whether the victim is executing a lane change.
        dt: s, simulation step length.
        victim_command_reason: what limited the command (``sim.victim.Command.reason``).
        victim_command_partner: who or what (``sim.victim.Command.partner``).
        victim_path: the victim's path along its route, which projections of its motion
            follow (None: its lane's straightest continuation).
    """

    world: WorldState
    road_map: RoadMap
    victim_id: str
    adversary_id: str | None
    victim_command_accel: float
    victim_lane_changing: bool
    dt: float
    victim_command_reason: str = ""
    victim_command_partner: str = ""
    victim_path: PathFrame | None = None
