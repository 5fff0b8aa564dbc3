"""The one door to libsumo: start/step/close, snapshots, commands, route geometry, SSM.

SUMO reports the *front bumper* position and a *compass* angle (degrees,
clockwise from north). This module converts both once: every
:class:`~sim.state.WorldState` holds agent centres and math-convention yaw
(radians, counter-clockwise from +x), and :meth:`World.move_to` takes a centre
and a yaw. Snapshots hold every vehicle and every person on foot (ids
``person:<id>``), read through libsumo subscriptions made when each departs.
libsumo runs one simulation per process; :class:`World` closes it in all cases
(use it as a context manager) and a new one may start afterwards.
"""

from __future__ import annotations

import contextlib
import functools
import math
import os
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TypeVar

import libsumo
import numpy as np
from libsumo import constants as tc

from sim.lane_graph import Connection, LaneGraph, LaneInfo
from sim.path import clean_polyline
from sim.state import PEDESTRIAN, PERSON_PREFIX, Lane, RoadAhead, RoadMap, WorldState
from sim.sumo_inputs import SumoInputs, xml_error

SPEED_MODE_OBEY = 0
"""All of SUMO's safety checks off: the victim's commands are applied as given."""
LANE_CHANGE_MODE_OURS = 0
"""No lane change of SUMO's own; only ours (``change_lane``), executed as asked."""
LANE_CHANGE_MODE_ROUTE_ONLY = 0b10_0000_0001
"""SUMO lane changes only where the route needs them (strategic, respecting others' gaps):
no overtaking, no keeping right, no cooperative changes."""
KEEP_ROUTE_EXACT = 3
"""moveToXY bits: 1 = keep the route, 2 = keep the exact position (sub-lane offsets)."""
RED_STATES = frozenset("rRyYu")
LANE_CHANGE_NOTICE = 150.0
"""m: a lane that stops following the route farther ahead than this (and than
:data:`LANE_CHANGE_NOTICE_TIME` s of driving) asks for no lane change yet."""
LANE_CHANGE_NOTICE_TIME = 10.0
"""s of driving at the present speed within which a lane's end asks for a lane change."""
_VEHICLE_VARIABLES = (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_ACCELERATION,
                      tc.VAR_LANE_ID, tc.VAR_LANE_INDEX, tc.VAR_LANEPOSITION_LAT,
                      tc.VAR_LANEPOSITION)
_PERSON_VARIABLES = (tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED, tc.VAR_LANE_ID,
                     tc.VAR_VEHICLE, tc.VAR_LANEPOSITION)


class SumoError(RuntimeError):
    """SUMO failed (start, step or command); the message carries SUMO's text."""


_LIBSUMO_ERRORS = (libsumo.TraCIException, libsumo.FatalTraCIError)
_Method = TypeVar("_Method", bound=Callable)


def _translated(method: _Method) -> _Method:
    """Turn libsumo's exceptions raised inside a :class:`World` method into :class:`SumoError`."""

    @functools.wraps(method)
    def wrapper(self: World, *args: object, **kwargs: object) -> object:
        try:
            return method(self, *args, **kwargs)
        except _LIBSUMO_ERRORS as err:
            raise SumoError(f"SUMO failed in {method.__name__} at step {self.step_index}: "
                            f"{err}") from None

    return wrapper  # type: ignore[return-value]


@dataclass(frozen=True)
class WorldOptions:
    """How SUMO is started.

    Attributes:
        seed: SUMO's random seed.
        step_length: s.
        begin: s, SUMO's start time (a demand that starts later needs no empty warm-up).
        ssm_vehicles: ids that get the SSM device (a cross-check of our metrics).
        ssm_file: where SUMO writes its SSM output (``os.devnull`` when None).
        lateral_resolution: m, enables the sub-lane model when set.
        lane_change_duration: s a lane change takes without the sub-lane model
            (continuous lateral motion instead of a jump).
        log_file: SUMO's messages and warnings go there (None: warnings off).
        extra_args: further SUMO command-line arguments.
        scene_options: ``(name, value)`` of the options of the scene's own configuration
            (:mod:`sim.sumo_config`), each given unless this command line sets it itself.
    """

    seed: int = 0
    step_length: float = 0.1
    begin: float = 0.0
    ssm_vehicles: tuple[str, ...] = ()
    ssm_file: Path | None = None
    lateral_resolution: float | None = None
    lane_change_duration: float = 3.0
    log_file: Path | None = None
    extra_args: tuple[str, ...] = ()
    scene_options: tuple[tuple[str, str], ...] = ()


RUN_SETTINGS = (
    ("collision.action", "warn"), ("collision.mingap-factor", "0"),
    ("collision.check-junctions", "true"), ("time-to-teleport", "-1"), ("threads", "1"),
    ("no-step-log", "true"), ("duration-log.disable", "true"),
    ("aggregate-warnings", "5"),  # a real net repeated one SSM warning thousands of times
)
"""SUMO options every run sets (collisions only warned, no teleports, one thread; see
``docs/metrics.md``), over a scene configuration's."""


def _own_arguments(inputs: SumoInputs, options: WorldOptions) -> list[str]:
    """The run's own part of its SUMO command line (:data:`RUN_SETTINGS` and the options'
    files, seed, time, logging, SSM device, lane changing and extra arguments)."""
    args = [
        "sumo", "--net-file", str(inputs.net_file),
        "--seed", str(options.seed), "--step-length", str(options.step_length),
        "--begin", str(options.begin),
        *(arg for name, value in RUN_SETTINGS for arg in (f"--{name}", value)),
    ]
    if options.log_file is None:
        args += ["--no-warnings", "true"]
    else:
        args += ["--log", str(options.log_file)]
    if inputs.route_files:
        args += ["--route-files", ",".join(map(str, inputs.route_files))]
    if inputs.additional_files:
        args += ["--additional-files", ",".join(map(str, inputs.additional_files))]
    if options.ssm_vehicles:
        args += [
            "--device.ssm.explicit", ",".join(options.ssm_vehicles),
            "--device.ssm.measures", "TTC DRAC PET",
            "--device.ssm.thresholds", "3.0 3.0 2.0",
            "--device.ssm.trajectories", "false",
            "--device.ssm.file", str(options.ssm_file or os.devnull),
        ]
    if options.lateral_resolution is not None:
        args += ["--lateral-resolution", str(options.lateral_resolution)]
    elif "lateral-resolution" not in dict(options.scene_options):  # a sub-lane scene keeps it
        args += ["--lanechange.duration", str(options.lane_change_duration)]
    return args + list(options.extra_args)


def overruled_scene_options(options: WorldOptions) -> dict[str, str]:
    """Name -> the run's own value, of the scene's options that the run sets itself (its
    setting wins, :func:`sumo_command`)."""
    own = _own_arguments(SumoInputs(Path("scene.net.xml"), (), ()), options)[1:]
    values = dict(zip((flag[2:] for flag in own[::2]), own[1::2], strict=True))
    return {name: values[name] for name, _ in options.scene_options if name in values}


def sumo_command(inputs: SumoInputs, options: WorldOptions) -> list[str]:
    """The SUMO command line of one run: its own part, then the scene's own options it does
    not set itself."""
    args = _own_arguments(inputs, options)
    ours = {arg[2:] for arg in args if arg.startswith("--")}
    return args + [arg for name, value in options.scene_options if name not in ours
                   for arg in (f"--{name}", value)]


INVALID = -1073741824.0
"""SUMO's marker of an invalid value (a lane position of a vehicle off every lane)."""


def _valid(values: Sequence[float]) -> np.ndarray:
    """``(N,)`` floats with SUMO's invalid markers as NaN."""
    array = np.array(values, dtype=float)
    array[array <= INVALID + 1.0] = np.nan
    return array


def centre_from_front(front: np.ndarray, yaw: np.ndarray, length: np.ndarray) -> np.ndarray:
    """``(N, 2)`` front-bumper positions -> ``(N, 2)`` centres (metres), yaw in rad."""
    half = 0.5 * np.asarray(length)
    centre = np.empty(np.broadcast_shapes(np.shape(front), np.shape(half) + (2,)))
    centre[..., 0] = front[..., 0] - half * np.cos(yaw)
    centre[..., 1] = front[..., 1] - half * np.sin(yaw)
    return centre


def yaw_from_compass(angle_deg: np.ndarray) -> np.ndarray:
    """SUMO angle (deg, clockwise from north) -> yaw (rad, counter-clockwise from +x, [-pi, pi])."""
    yaw = np.radians(90.0 - np.asarray(angle_deg, dtype=float))
    return np.arctan2(np.sin(yaw), np.cos(yaw))


def compass_from_yaw(yaw: float) -> float:
    """Yaw (rad, math convention) -> SUMO angle (deg, clockwise from north, [0, 360))."""
    return (90.0 - math.degrees(yaw)) % 360.0


def check_xml(paths: Sequence[Path]) -> None:
    """Raise :class:`SumoError` naming the first file that is not well-formed XML.

    libsumo crashes the whole process on malformed XML, so inputs are checked first.
    """
    for path in paths:
        error = xml_error(path)
        if error is not None:
            raise SumoError(f"{path}: not a readable SUMO XML file: {error}")


class World:
    """A running SUMO simulation. Use as ``with World(inputs, options) as world: ...``.

    libsumo holds one simulation per process: a second World while one is open
    raises :class:`SumoError`.
    """

    _running = False

    def __init__(self, inputs: SumoInputs, options: WorldOptions) -> None:
        self.inputs, self.options = inputs, options
        self.step_index = 0
        self.departed: tuple[str, ...] = ()
        """Vehicles that entered the network at the last step."""
        self._open = False
        self._paths: dict[tuple, np.ndarray] = {}
        self._routes_added = 0
        self._placed: dict[str, tuple[float, float]] = {}
        """id -> (speed, acceleration) of a vehicle we place (move_to)."""
        self._subscribed = False
        """Whether every agent is subscribed (from the first unfocused snapshot on)."""
        self._focus: dict[str, float] = {}
        """centre id -> radius (m) of its context subscription; empty: every agent."""
        self._static: dict[str, tuple[float, float, str]] = {}
        """id -> (length m, width m, kind) of every subscribed agent."""
        self._lane_facts: dict[tuple[str, int],
                               tuple[int, float, float | None, float, bool]] = {}
        self._bidi: dict[str, bool] = {}
        if World._running:
            raise SumoError("a SUMO simulation is already running in this process (libsumo "
                            "allows one); close it first")
        check_xml([inputs.net_file, *inputs.route_files, *inputs.additional_files])
        try:
            libsumo.start(sumo_command(inputs, options))
        except libsumo.TraCIException as err:
            raise SumoError(f"SUMO failed to start on {inputs.net_file}: {err}") from None
        self._open = World._running = True
        self.lane_graph = self._read_lane_graph()
        self.road_map = self._read_road_map()

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def close(self) -> None:
        """Close SUMO (idempotent)."""
        if self._open:
            self._open = World._running = False
            with contextlib.suppress(*_LIBSUMO_ERRORS):  # already closed underneath us
                libsumo.close()

    @property
    @_translated
    def time(self) -> float:
        """Current simulation time, s."""
        return libsumo.simulation.getTime()

    @_translated
    def _read_lane_graph(self) -> LaneGraph:
        lane = libsumo.lane
        lanes: dict[str, LaneInfo] = {}
        successors: dict[str, list[tuple[str, str]]] = {}
        junctions: dict[str, frozenset[str]] = {}
        for lane_id in lane.getIDList():
            edge = lane.getEdgeID(lane_id)
            if edge not in junctions:
                junctions[edge] = frozenset((libsumo.edge.getFromJunction(edge),
                                             libsumo.edge.getToJunction(edge)))
            lanes[lane_id] = LaneInfo(
                edge=edge, index=int(lane_id.rsplit("_", 1)[1]),
                shape=np.array(lane.getShape(lane_id), dtype=float),
                allowed=frozenset(lane.getAllowed(lane_id)),
                disallowed=frozenset(lane.getDisallowed(lane_id)),
                length=lane.getLength(lane_id), junctions=junctions[edge],
            )
            successors[lane_id] = [(link[0], link[4]) for link in lane.getLinks(lane_id)]
        connections: dict[str, list[Connection]] = {}
        for lane_id, links in successors.items():
            if lane_id.startswith(":"):  # an internal lane leads on to one lane
                connections[lane_id] = [Connection(target, ()) for target, _ in links]
                continue
            for target, via in links:
                chain = []
                while via and via not in chain:
                    chain.append(via)
                    via = next((t for t, _ in successors.get(via, []) if t.startswith(":")), "")
                connections.setdefault(lane_id, []).append(Connection(target, tuple(chain)))
        return LaneGraph(lanes, connections)

    @_translated
    def _read_road_map(self) -> RoadMap:
        lanes, internal = [], []
        for lane_id, info in self.lane_graph.lanes.items():
            (internal if lane_id.startswith(":") else lanes).append(Lane(
                id=lane_id, edge_id=info.edge, index=info.index, shape=info.shape,
                width=libsumo.lane.getWidth(lane_id), allows_passenger=info.allows("passenger"),
            ))
        junctions = tuple(
            np.array(libsumo.junction.getShape(j), dtype=float)
            for j in libsumo.junction.getIDList()
            if not j.startswith(":") and len(libsumo.junction.getShape(j)) >= 3
        )
        (xmin, ymin), (xmax, ymax) = libsumo.simulation.getNetBoundary()
        return RoadMap(tuple(lanes), junctions, (xmin, ymin, xmax, ymax), self.lane_graph,
                       tuple(internal))

    def _subscribe(self, vehicles: Sequence[str], persons: Sequence[str]) -> None:
        """Subscribe agents and note their size and kind (nothing before the first snapshot:
        a warm-up without snapshots needs no subscriptions; no vehicles while focused).
        Persons always have subscriptions of their own: merged into a vehicle's context
        results, a person named like a vehicle (randomTrips numbers both 0, 1, ...) hid it."""
        if not self._subscribed:
            return
        v, p = libsumo.vehicle, libsumo.person
        for vid in vehicles if not self._focus else ():
            v.subscribe(vid, _VEHICLE_VARIABLES)
            self._static[vid] = (v.getLength(vid), v.getWidth(vid), v.getVehicleClass(vid))
        for pid in persons:
            p.subscribe(pid, _PERSON_VARIABLES)
            self._static[PERSON_PREFIX + pid] = (p.getLength(pid), p.getWidth(pid), PEDESTRIAN)

    @_translated
    def focus(self, centres: Sequence[str], radius: float) -> None:
        """From now on snapshots hold only the agents within ``radius`` m of the vehicles
        ``centres`` (and the centres): libsumo context subscriptions, so the cost of a
        step no longer grows with the network's traffic. Call again with a centre that
        entered later or a larger radius; centres not in the network are skipped."""
        v = libsumo.vehicle
        if not self._focus:
            self._results()  # every agent subscribed once (persons keep theirs)
            for vid in list(v.getAllSubscriptionResults()):
                v.unsubscribe(vid)
        present = set(v.getIDList())
        for centre in centres:
            if centre in present and self._focus.get(centre, 0.0) < radius:
                # its own values too: a vehicle placed off every lane (a scripted adversary
                # swerving onto a lane not on its route) has no context results at all
                v.subscribe(centre, _VEHICLE_VARIABLES)
                v.subscribeContext(centre, tc.CMD_GET_VEHICLE_VARIABLE, radius,
                                   _VEHICLE_VARIABLES)
                self._focus[centre] = radius

    def add_focus(self, centre: str) -> None:
        """Focus also on ``centre`` with the present radius (nothing when not focused)."""
        if self._focus:
            self.focus((centre,), max(self._focus.values()))

    def _results(self) -> tuple[dict, dict]:
        """(vehicle id -> variables, our person id -> variables) of this step."""
        if not self._focus and not self._subscribed:
            self._subscribed = True
            self._subscribe(libsumo.vehicle.getIDList(), libsumo.person.getIDList())
        if not self._focus:
            vehicles = libsumo.vehicle.getAllSubscriptionResults()
            persons = libsumo.person.getAllSubscriptionResults()
            if self.step_index == 0:  # libsumo keeps an earlier simulation's results
                vehicles = {vid: r for vid, r in vehicles.items() if vid in self._static}
                persons = {pid: r for pid, r in persons.items()
                           if PERSON_PREFIX + pid in self._static}
            return vehicles, {PERSON_PREFIX + pid: r for pid, r in persons.items()
                              if not r[tc.VAR_VEHICLE]}  # one riding a vehicle is that vehicle
        vehicles: dict = {}
        for centre in self._focus:
            vehicles.update(libsumo.vehicle.getContextSubscriptionResults(centre))
        centres = libsumo.vehicle.getAllSubscriptionResults()  # the centres' own values
        vehicles.update(centres)
        for vid in vehicles.keys() - self._static.keys():
            v = libsumo.vehicle
            self._static[vid] = (v.getLength(vid), v.getWidth(vid), v.getVehicleClass(vid))
        return vehicles, self._persons_near(centres)

    def _persons_near(self, centres: dict) -> dict:
        """Our person id -> variables of the persons on foot within the focus of ``centres``
        (their vehicle variables)."""
        persons = {pid: r for pid, r in libsumo.person.getAllSubscriptionResults().items()
                   if not r[tc.VAR_VEHICLE]}
        if not persons or not centres:
            return {}
        where = np.array([r[tc.VAR_POSITION] for r in persons.values()], dtype=float)
        near = np.zeros(len(persons), dtype=bool)
        for centre, values in centres.items():
            reach = self._focus.get(centre, 0.0)
            near |= np.hypot(*(where - np.array(values[tc.VAR_POSITION])).T) <= reach
        return {PERSON_PREFIX + pid: r for (pid, r), ok in zip(persons.items(), near,
                                                              strict=True) if ok}

    @_translated
    def advance(self) -> None:
        """Advance one step without taking a snapshot."""
        try:
            libsumo.simulationStep()
        except libsumo.TraCIException as err:
            raise SumoError(f"SUMO step {self.step_index + 1} failed: {err}") from None
        self.step_index += 1
        self.departed = tuple(libsumo.simulation.getDepartedIDList())
        self._subscribe(self.departed, libsumo.simulation.getDepartedPersonIDList())

    @_translated
    def step(self) -> WorldState:
        """Advance one step and return the new snapshot."""
        self.advance()
        return self.snapshot()

    @_translated
    def snapshot(self) -> WorldState:
        """Every vehicle and every person on foot now (or those near the focus, see
        :meth:`focus`): centres, math yaw, sizes, lanes."""
        vehicles, persons = self._results()
        ids = (*vehicles, *persons)
        rows = (*vehicles.values(), *persons.values())
        static = [self._static[vid] for vid in ids]
        sizes = np.array([fact[:2] for fact in static], dtype=float).reshape(-1, 2)
        length = sizes[:, 0]
        # one pass over SUMO's values: x, y of the front, compass angle, speed, lane position
        common = np.array([(*r[tc.VAR_POSITION], r[tc.VAR_ANGLE], r[tc.VAR_SPEED],
                            r[tc.VAR_LANEPOSITION]) for r in rows], dtype=float).reshape(-1, 5)
        own = np.array([(r[tc.VAR_ACCELERATION], r[tc.VAR_LANE_INDEX], r[tc.VAR_LANEPOSITION_LAT])
                        for r in vehicles.values()], dtype=float).reshape(-1, 3)
        if persons:  # on foot: no acceleration, lane index or lateral offset of their own
            own = np.concatenate([own, np.tile([0.0, -1.0, 0.0], (len(persons), 1))])
        yaw = yaw_from_compass(common[:, 2])
        collisions = tuple(
            (self._agent_id(c.collider, vehicles), self._agent_id(c.victim, vehicles))
            for c in libsumo.simulation.getCollisions())
        speed, accel = common[:, 3].copy(), own[:, 0].copy()
        for vid, (placed_speed, placed_accel) in self._placed.items():
            if vid in vehicles:
                i = ids.index(vid)
                speed[i], accel[i] = placed_speed, placed_accel
        lane_index = own[:, 1].astype(int)
        return WorldState(
            step=self.step_index,
            time=self.time,
            ids=ids,
            xy=centre_from_front(common[:, :2], yaw, length),
            yaw=yaw,
            speed=speed,
            accel=accel,
            length=length,
            width=sizes[:, 1],
            lane_id=tuple(r[tc.VAR_LANE_ID] for r in rows),
            lane_index=np.where(lane_index < 0, -1, lane_index),
            lateral_offset=_valid(own[:, 2]),
            sumo_collisions=collisions,
            kind=tuple(fact[2] for fact in static),
            lane_position=_valid(common[:, 4]),
        )

    def _agent_id(self, sumo_id: str, vehicles: dict) -> str:
        """Our id of an agent SUMO names (persons get :data:`~sim.state.PERSON_PREFIX`)."""
        if sumo_id in vehicles or PERSON_PREFIX + sumo_id not in self._static:
            return sumo_id
        return PERSON_PREFIX + sumo_id

    @_translated
    def vehicle_class(self, vehicle_id: str) -> str:
        """SUMO vehicle class of an agent (``passenger``, ``bus``, ``bicycle``, ...,
        :data:`~sim.state.PEDESTRIAN` for a person on foot)."""
        if vehicle_id in self._static:
            return self._static[vehicle_id][2]
        return libsumo.vehicle.getVehicleClass(vehicle_id)

    @_translated
    def vehicle_height(self, vehicle_id: str) -> float:
        """Height of an agent (a vehicle, or a person ``person:<id>``), metres."""
        if vehicle_id.startswith(PERSON_PREFIX):
            person = vehicle_id.removeprefix(PERSON_PREFIX)
            return libsumo.vehicletype.getHeight(libsumo.person.getTypeID(person))
        return libsumo.vehicle.getHeight(vehicle_id)

    @_translated
    def departed_ids(self) -> tuple[str, ...]:
        """Ids of the vehicles inserted in the last step."""
        return tuple(libsumo.simulation.getDepartedIDList())

    @_translated
    def set_driver_imperfection(self, vehicle_id: str, sigma: float, lc_sigma: float) -> None:
        """Car-following imperfection ``sigma`` (0..1) and lateral wandering ``lcSigma`` (m)."""
        libsumo.vehicle.setImperfection(vehicle_id, float(sigma))
        libsumo.vehicle.setParameter(vehicle_id, "laneChangeModel.lcSigma", str(float(lc_sigma)))

    @_translated
    def add_vehicle(
        self, vehicle_id: str, edges: Sequence[str], lane: int, pos: float, speed: float,
        vehicle_type: str = "DEFAULT_VEHTYPE",
    ) -> None:
        """Insert a vehicle of ``vehicle_type`` now on ``edges`` (front bumper ``pos`` m along
        the first edge)."""
        self._routes_added += 1
        route_id = f"route_{vehicle_id}_{self._routes_added}"
        try:
            libsumo.route.add(route_id, list(edges))
            libsumo.vehicle.add(vehicle_id, route_id, typeID=vehicle_type, depart="now",
                                departLane=str(lane),
                                departPos=f"{pos:.3f}", departSpeed=f"{speed:.3f}")
        except libsumo.TraCIException as err:
            raise SumoError(f"cannot add vehicle {vehicle_id!r} on {list(edges)}: {err}") from None

    @_translated
    def route_ahead(self, vehicle_id: str) -> tuple[str, ...]:
        """The edges of the vehicle's route from its current edge on."""
        route = libsumo.vehicle.getRoute(vehicle_id)
        return tuple(route[max(libsumo.vehicle.getRouteIndex(vehicle_id), 0):])

    @_translated
    def lane_length(self, vehicle_id: str) -> float:
        """Metres, length of the vehicle's current lane."""
        return libsumo.lane.getLength(libsumo.vehicle.getLaneID(vehicle_id))

    @_translated
    def lane_count(self, vehicle_id: str) -> int:
        """Lanes of the vehicle's current edge."""
        return libsumo.edge.getLaneNumber(libsumo.vehicle.getRoadID(vehicle_id))

    @_translated
    def present(self, vehicle_id: str) -> bool:
        """Whether a vehicle is in the network now (focused snapshots may not show it)."""
        return vehicle_id in libsumo.vehicle.getIDList()

    @_translated
    def remove_vehicle(self, vehicle_id: str) -> None:
        """Take a vehicle out of the network (or out of SUMO's insertion queue), and out of
        the focus when it is one of its centres."""
        known = self._static.pop(vehicle_id, None) is not None
        if self._focus.pop(vehicle_id, None) is not None:  # else the next step fails on it
            libsumo.vehicle.unsubscribeContext(vehicle_id, tc.CMD_GET_VEHICLE_VARIABLE, 0.0)
            libsumo.vehicle.unsubscribe(vehicle_id)
        elif known and not self._focus:
            libsumo.vehicle.unsubscribe(vehicle_id)
        libsumo.vehicle.remove(vehicle_id)

    @_translated
    def set_lane_change_mode(self, vehicle_id: str, mode: int) -> None:
        """SUMO's lane-change mode bits for a vehicle SUMO drives."""
        libsumo.vehicle.setLaneChangeMode(vehicle_id, int(mode))

    @_translated
    def take_control(self, vehicle_id: str) -> None:
        """From now on SUMO obeys our speed commands and changes no lane by itself."""
        libsumo.vehicle.setSpeedMode(vehicle_id, SPEED_MODE_OBEY)
        libsumo.vehicle.setLaneChangeMode(vehicle_id, LANE_CHANGE_MODE_OURS)

    @_translated
    def set_speed(self, vehicle_id: str, speed: float) -> None:
        """Speed in m/s the vehicle has after the next step."""
        libsumo.vehicle.setSpeed(vehicle_id, max(0.0, float(speed)))

    @_translated
    def change_lane(self, vehicle_id: str, lane_index: int, duration: float) -> None:
        """Change to ``lane_index`` of the current edge over ``duration`` s."""
        libsumo.vehicle.changeLane(vehicle_id, int(lane_index), float(duration))

    @_translated
    def move_to(self, vehicle_id: str, centre: np.ndarray, yaw: float, speed: float,
                accel: float = 0.0) -> None:
        """Place a vehicle with its *centre* at ``centre`` (m) heading ``yaw`` (rad), exactly;
        the next snapshots report it at ``speed`` (m/s) and ``accel`` (m/s^2) (SUMO's own
        values spike after a placement: 70 m/s^2 at the first)."""
        self._placed[vehicle_id] = (max(0.0, float(speed)), float(accel))
        length = libsumo.vehicle.getLength(vehicle_id)
        fx = float(centre[0]) + 0.5 * length * math.cos(yaw)
        fy = float(centre[1]) + 0.5 * length * math.sin(yaw)
        libsumo.vehicle.setSpeed(vehicle_id, max(0.0, float(speed)))
        try:
            libsumo.vehicle.moveToXY(vehicle_id, "", -1, fx, fy, compass_from_yaw(yaw),
                                     KEEP_ROUTE_EXACT)
        except libsumo.TraCIException as err:
            raise SumoError(f"moveToXY of {vehicle_id!r} to ({fx:.2f}, {fy:.2f}): {err}") from None

    @_translated
    def path_ahead(self, vehicle_id: str, trail: Sequence[str] = ()) -> np.ndarray:
        """``(K, 2)`` metres: the centre line the vehicle drives along its route ahead.

        Starts on the lane it came from (the previous route edge's lane and the internal
        lanes into the current one, so a curve the car's rear is still in stays on the
        path): the lane of ``trail`` (the lanes it drove, newest last) when it is there,
        else one its vehicle class may use (:meth:`sim.lane_graph.LaneGraph.way_in`);
        then its current lane and on along the route
        (:meth:`sim.lane_graph.LaneGraph.route_path`). Vertices closer than
        :data:`sim.path.MIN_SEGMENT` are dropped. Paths are cached: the same array comes
        back while lane, route position and way in stay the same.
        """
        v = libsumo.vehicle
        lane_id = v.getLaneID(vehicle_id)
        if not lane_id:
            return np.array([v.getPosition(vehicle_id)], dtype=float)
        route_index, route = v.getRouteIndex(vehicle_id), v.getRoute(vehicle_id)
        # inside a junction the route index is the edge before it
        back = route_index if lane_id.startswith(":") else route_index - 1
        previous = route[back] if 0 <= back < len(route) else None
        graph = self.lane_graph
        came_from = next((lane for lane in reversed(trail)
                          if lane in graph.lanes and graph.lanes[lane].edge == previous), None)
        key = (lane_id, route_index, route, came_from)
        if key not in self._paths:
            vclass = self.vehicle_class(vehicle_id)
            self._paths[key] = clean_polyline(np.concatenate([
                graph.way_in(previous, lane_id, (came_from,) if came_from else (), vclass
                             ).reshape(-1, 2),
                graph.route_path(lane_id, route[max(route_index, 0) + 1:],
                                 max(v.getLaneIndex(vehicle_id), 0), vclass),
            ]))
        return self._paths[key]

    @_translated
    def route_left(self, vehicle_id: str) -> float:
        """m the vehicle has left to drive along its route (to its last edge's end)."""
        v = libsumo.vehicle
        last = v.getRoute(vehicle_id)[-1]
        distance = v.getDrivingDistance(vehicle_id, last, libsumo.lane.getLength(f"{last}_0"))
        return max(distance, 0.0) if distance > INVALID + 1.0 else 0.0

    @_translated
    def next_edge(self, vehicle_id: str) -> str | None:
        """The edge of the vehicle's route after the one it is on (None on its last)."""
        v = libsumo.vehicle
        route, index = v.getRoute(vehicle_id), v.getRouteIndex(vehicle_id)
        return route[index + 1] if 0 <= index < len(route) - 1 else None

    @_translated
    def route_path_from(self, vehicle_id: str) -> np.ndarray:
        """``(K, 2)`` metres: the centre line of the vehicle's route from where it is now
        (its current lane on, no way in); the frame of waypoints along its own route."""
        v = libsumo.vehicle
        lane_id = v.getLaneID(vehicle_id)
        route_index, route = v.getRouteIndex(vehicle_id), v.getRoute(vehicle_id)
        return clean_polyline(self.lane_graph.route_path(
            lane_id, route[max(route_index, 0) + 1:], max(v.getLaneIndex(vehicle_id), 0),
            self.vehicle_class(vehicle_id)))

    def _route_facts(self, vehicle_id: str, lane_id: str
                     ) -> tuple[int, float, float | None, float, bool]:
        """Cached per (lane, route position) of the vehicle on ``lane_id``: the lane indices
        to move (+ = higher) to the lane SUMO finds best for the route, the lane's length
        (m), the speed (m/s) SUMO allows through the next junction (None inside a junction
        or before none), how far (m from the lane's start) the route goes on from this lane
        without a lane change, and whether the lane is shared with the opposite direction
        (a bidirectional lane, e.g. a tram track cars may use)."""
        v = libsumo.vehicle
        key = (lane_id, v.getRouteIndex(vehicle_id))
        if key not in self._lane_facts:
            best = next((best for best in v.getBestLanes(vehicle_id) if best[0] == lane_id),
                        None)
            offset, continuation = (int(best[3]), float(best[1])) if best else (0, math.inf)
            links = v.getNextLinks(vehicle_id)
            through = None
            if links and links[0][4] and not lane_id.startswith(":"):
                through = libsumo.lane.getMaxSpeed(links[0][4])
            bidi = not lane_id.startswith(":") and self.lane_is_shared(lane_id)
            self._lane_facts[key] = (offset, libsumo.lane.getLength(lane_id), through,
                                     continuation, bidi)
        return self._lane_facts[key]

    @_translated
    def road_ahead(self, vehicle_id: str, state: WorldState) -> RoadAhead:
        """What the network says about the vehicle's road ahead now, ``state`` being this
        step's snapshot (it has the lane and the lane position; what depends on lane and
        route position only is cached)."""
        row = state.index(vehicle_id)
        lane_id, position = state.lane_id[row], float(state.lane_position[row])
        offset, length, through, continuation, bidi = self._route_facts(vehicle_id, lane_id)
        remaining = continuation - position
        notice = max(LANE_CHANGE_NOTICE, LANE_CHANGE_NOTICE_TIME * float(state.speed[row]))
        # SUMO's best lane may differ where the present one goes on along the route (it
        # prefers lanes by occupancy and the distance they continue): only a lane that
        # stops following the route soon, or one shared with oncoming traffic, is left
        if not (bidi or remaining <= notice):
            offset = 0
        return RoadAhead(
            red_light=self.red_light_distance(vehicle_id),
            lane_change_needed=offset,
            speed_limit=libsumo.lane.getMaxSpeed(lane_id),  # variable speed signs change it
            turn=None if through is None else (length - position, through),
            lane_end=remaining if offset and math.isfinite(continuation) else None,
            index_side=self.lane_graph.index_side(self.lane_graph.lanes[lane_id].edge)
            if lane_id in self.lane_graph.lanes else 1,
        )

    @_translated
    def lane_is_shared(self, lane_id: str) -> bool:
        """Whether ``lane_id`` is shared with the opposite direction (a bidirectional lane)."""
        if lane_id not in self._bidi:
            self._bidi[lane_id] = bool(libsumo.lane.getBidiLane(lane_id))
        return self._bidi[lane_id]

    @_translated
    def red_light_distance(self, vehicle_id: str) -> float | None:
        """Metres to the next red/yellow traffic light ahead, or None."""
        for _, _, distance, state in libsumo.vehicle.getNextTLS(vehicle_id):
            if state in RED_STATES:
                return float(distance)
            return None
        return None

    @_translated
    def stopping_at_red(self, vehicle_ids: Sequence[str]) -> frozenset[str]:
        """The vehicles (persons are skipped) whose next traffic light is red or yellow and
        still far enough away for them to stop at their own deceleration (SUMO's drivers
        then stop there)."""
        v = libsumo.vehicle
        stopping = set()
        for vid in vehicle_ids:
            if vid.startswith(PERSON_PREFIX):
                continue
            distance = self.red_light_distance(vid)
            if distance is not None and v.getSpeed(vid) ** 2 < 2.0 * v.getDecel(vid) * distance:
                stopping.add(vid)
        return frozenset(stopping)

    @_translated
    def speed_limit(self, vehicle_id: str, lane_index: int | None = None) -> float:
        """m/s allowed on the vehicle's current lane, or on lane ``lane_index`` of its edge."""
        lane_id = libsumo.vehicle.getLaneID(vehicle_id)
        if lane_index is not None:
            lane_id = f"{libsumo.lane.getEdgeID(lane_id)}_{lane_index}"
        return libsumo.lane.getMaxSpeed(lane_id)

    @_translated
    def ssm(self, vehicle_id: str) -> dict[str, float]:
        """SUMO's SSM device values so far: minTTC, maxDRAC, minPET (NaN when none)."""
        values = {}
        for key in ("minTTC", "maxDRAC", "minPET"):
            try:
                text = libsumo.vehicle.getParameter(vehicle_id, f"device.ssm.{key}")
                values[key] = float(text) if text not in ("", "NA") else math.nan
            except (libsumo.TraCIException, ValueError):
                values[key] = math.nan
        return values
