"""Checks of a scenario against its network and demand before SUMO starts.

Everything SUMO would refuse late or silently change (an edge that does not exist, a
route that does not connect for a passenger car, a lane that forbids cars, a depart
position off the edge, a departure above the speed limit, a demand vehicle that is
not there) is raised as a :class:`~sim.scenario.ScenarioError` naming the field.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from sim.scenario import Scenario, ScenarioError
from sim.sumo_inputs import (
    NetworkFacts,
    RandomDeparture,
    SumoInputs,
    network_facts,
    vehicle_depart,
    xml_error,
)


@dataclass(frozen=True)
class DemandDepartures:
    """Departure times (s) of the demand vehicles the scenario takes over (None: not one;
    a :class:`~sim.sumo_inputs.RandomDeparture` for a vehicle of a flow whose departures are
    random: known once it departs)."""

    victim: float | RandomDeparture | None = None
    adversary: float | RandomDeparture | None = None


def check_inputs(scenario: Scenario, inputs: SumoInputs) -> DemandDepartures:
    """Check the victim and the adversary against the network and demand.

    Raises:
        ScenarioError: the network file is not a network; a demand file is not XML;
            a route, lane, position, speed or demand vehicle is not usable (see the
            module doc).
    """
    try:
        net = network_facts(inputs.net_file)
    except ValueError as err:
        raise ScenarioError(f"{scenario.file}: field 'network': {err}") from None
    for field_name in ("route_files", "additional_files"):
        for i, path in enumerate(getattr(scenario.demand, field_name)):
            error = xml_error(path)
            if error is not None:
                raise ScenarioError(f"{scenario.file}: field 'demand.{field_name}[{i}]': "
                                    f"{path} is not well-formed XML ({error})")
    scene = scenario.network.scene
    for path in (scene.route_files + scene.additional_files) if scene else ():
        error = xml_error(path)
        if error is not None:
            raise ScenarioError(f"{scenario.file}: field 'network.sumocfg': {path}, named by "
                                f"{scene.file.name}, is not well-formed XML ({error})")
    demand = inputs.route_files + inputs.additional_files
    victim, adversary = scenario.victim, scenario.adversary
    victim_depart = adversary_depart = None
    if victim.vehicle is not None:
        victim_depart = _demand_depart(scenario, demand, "victim.vehicle", victim.vehicle)
    else:
        lanes = {"victim.lane": victim.lane}
        if adversary is not None and adversary.placement == "relative":
            lanes["adversary.lane_offset"] = victim.lane + adversary.lane_offset
        positions = {"victim.depart_pos": (victim.depart_pos, f"{victim.depart_pos:g} m")}
        speeds = {"victim.depart_speed": (victim.depart_speed, victim.lane)}
        if adversary is not None and adversary.placement == "relative":
            position = victim.depart_pos + adversary.gap
            positions["adversary.gap"] = (position, f"victim.depart_pos + gap = {position:g} m")
            speeds["adversary.speed"] = (adversary.speed, lanes["adversary.lane_offset"])
        check_route(scenario, net, inputs, "victim.route", victim.route, lanes, positions,
                    speeds)
    if adversary is not None and adversary.placement == "vehicle":
        adversary_depart = _demand_depart(scenario, demand, "adversary.vehicle",
                                          adversary.vehicle)
    if adversary is not None and adversary.placement == "route":
        check_route(scenario, net, inputs, "adversary.route", adversary.route,
                    {"adversary.lane": adversary.lane},
                    {"adversary.depart_pos": (adversary.depart_pos,
                                              f"{adversary.depart_pos:g} m")},
                    {"adversary.speed": (adversary.speed, adversary.lane)})
    return DemandDepartures(victim_depart, adversary_depart)


def _demand_depart(scenario: Scenario, files: Sequence, where: str, vehicle: str
                   ) -> float | RandomDeparture:
    depart = vehicle_depart(tuple(files), vehicle)
    if depart is None:
        raise ScenarioError(f"{scenario.file}: field '{where}': expected the id of a "
                            f"vehicle or trip of the demand with a depart time (seconds or "
                            f"HH:MM:SS), or "
                            f"<flow id>.<n> of a flow (n below its number of vehicles), got "
                            f"{vehicle!r}")
    return depart


def check_route(scenario: Scenario, net: NetworkFacts, inputs: SumoInputs, where: str,
                route: Sequence[str], lanes: dict[str, int],
                positions: dict[str, tuple[float, str]],
                speeds: dict[str, tuple[float, int]]) -> None:
    """One route of the scenario (``where`` names its field) with the lanes, depart
    positions and departure speeds of the vehicles inserted on its first edge.

    Args:
        lanes: field -> lane index on the first edge.
        positions: field -> (m along the first edge, how the message shows it).
        speeds: field -> (m/s, lane index it departs on).
    """
    for i, edge in enumerate(route):
        if edge not in net.lanes:
            raise ScenarioError(f"{scenario.file}: field '{where}[{i}]': expected an edge "
                                f"of {inputs.net_file.name}, got {edge!r}")
    for i in range(1, len(route)):
        if route[i] not in net.successors.get(route[i - 1], set()):
            raise ScenarioError(f"{scenario.file}: field '{where}[{i}]': {route[i]!r} does "
                                f"not follow {route[i - 1]!r} for a passenger car (no connection "
                                f"between lanes it may use in {inputs.net_file.name}; SUMO would "
                                f"drive another route or refuse it)")
    first = net.lanes[route[0]]
    for field, lane in lanes.items():
        if not 0 <= lane < len(first):
            raise ScenarioError(f"{scenario.file}: field '{field}': the first route edge "
                                f"{route[0]!r} has lanes 0..{len(first) - 1}, "
                                f"so lane {lane} does not exist")
        if not first[lane]:
            raise ScenarioError(f"{scenario.file}: field '{field}': lane {lane} of the first "
                                f"route edge {route[0]!r} forbids passenger cars (allowed: "
                                f"{[i for i, ok in enumerate(first) if ok]})")
    length = net.lengths[route[0]]
    for field, (position, what) in positions.items():
        if not 0.0 <= position <= length:
            raise ScenarioError(f"{scenario.file}: field '{field}': {what} is not on the first "
                                f"route edge {route[0]!r} (0..{length:g} m), where it is inserted")
    for field, (speed, lane) in speeds.items():
        check_depart_speed(scenario, field, speed, net.speeds[route[0]][lane],
                           f"lane {lane} of the first route edge {route[0]!r}")


def check_depart_speed(scenario: Scenario, where: str, speed: float, limit: float,
                       lane: str) -> None:
    """A departure speed (m/s) must not exceed the ``limit`` (m/s) of the ``lane`` it departs on.

    Raises:
        ScenarioError: ``speed > limit``. SUMO would raise the vehicle's speed factor
            to match (an adversary driven by SUMO then keeps speeding), and the episode
            would start with the victim above the limit it obeys.
    """
    if speed > limit + 1e-9:
        raise ScenarioError(f"{scenario.file}: field '{where}': {speed:g} m/s is above the "
                            f"speed limit of {lane} ({limit:g} m/s); SUMO would raise the "
                            f"vehicle's speed factor to match")
