"""One closed-loop episode: owns the step loop.

Order within a step: snapshot -> (at a 0.5 s tick: history, predictions,
SSM) -> victim command -> metrics -> recording -> commands to SUMO ->
SUMO step. The episode is a function of (scenario, seed, options) with no
global state besides libsumo; a SUMO error mid-run ends it early and the
partial result carries the error.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd

import predictors
from predictors.base import Predictor
from sim.adversary import Adversary
from sim.history import AgentHistory
from sim.metrics import MetricInput, build_metrics
from sim.path import PathFrame
from sim.scenario import Scenario, ScenarioError
from sim.state import WorldState
from sim.sumo_inputs import (
    SumoInputs,
    build_inputs,
    network_facts,
    vehicle_depart,
    xml_error,
)
from sim.victim import LANE_CHANGE_DURATION, RoadAhead, Victim
from sim.world import SumoError, World, WorldOptions

VICTIM_ID = "victim"
ADVERSARY_ID = "adversary"
PREDICTION_DT = 0.5
"""s between prediction ticks (2 Hz, the predictors' rate)."""
DEFAULT_LANE_WIDTH = 3.2
"""m, SUMO's default lane width, used where a lane is not in the road map (junctions)."""
INSERTION_TIMEOUT = 30.0
"""s of simulated time to wait for the victim's insertion."""
START_GAP_TOLERANCE = 2.0
"""m: how far the adversary's lane position minus the victim's, when both are first on the
road, may be from ``adversary.gap`` (that is what was asked of SUMO; a delayed insertion,
while the other vehicle drives on, changes it a lot)."""


class AttackNotImplementedError(NotImplementedError):
    """The scenario asks for an attack that does not run in closed loop yet."""


@dataclass(frozen=True)
class EpisodeOptions:
    """Run options that are not part of the scenario.

    Attributes:
        duration: s after the victim's insertion (None: the scenario's).
        out_dir: where the recording, SUMO's SSM file and SUMO's log go (None: nothing
            written).
        record: write ``recording.rrd`` into ``out_dir``.
        progress: called with the simulated seconds done after each step.
    """

    duration: float | None = None
    out_dir: Path | None = None
    record: bool = True
    progress: Callable[[float], None] | None = None


@dataclass
class EpisodeResult:
    """One episode's outcome.

    Attributes:
        steps: one row per simulation step of the victim (see ``sim.run``).
        summary: JSON-ready episode aggregates (metrics, verdict, events, end reason).
        error: SUMO's error when the episode ended early, else None.
        predictions: the victim's last predictions, neighbour id -> ``(F, 2)`` metres.
    """

    steps: pd.DataFrame
    summary: dict
    error: str | None = None
    predictions: dict[str, np.ndarray] = field(default_factory=dict)


def load_predictor(scenario: Scenario) -> Predictor:
    """The victim's predictor (checkpoint path when given, else the registry name)."""
    config = scenario.predictor
    try:
        model = predictors.load(str(config.checkpoint) if config.checkpoint else config.name)
    except (ValueError, FileNotFoundError) as err:
        raise ValueError(f"{scenario.file}: field 'predictor': {err}") from None
    if abs(model.dt - PREDICTION_DT) > 1e-9:
        raise ValueError(f"{scenario.file}: field 'predictor': the model predicts frames "
                         f"{model.dt:g} s apart, but the victim observes every {PREDICTION_DT:g} s")
    return model


def check_attack(scenario: Scenario) -> None:
    """Raise :class:`AttackNotImplementedError` for attacks that do not run in closed loop yet."""
    if scenario.attack.type != "none":
        raise AttackNotImplementedError(
            f"{scenario.file}: field 'attack.type': {scenario.attack.type!r} is validated but "
            "not implemented in closed loop yet; use 'none'"
        )


def victim_id(scenario: Scenario) -> str:
    """The victim's SUMO id: the taken-over demand vehicle's, else :data:`VICTIM_ID`."""
    return scenario.victim.vehicle or VICTIM_ID


def check_route(scenario: Scenario, inputs: SumoInputs) -> float | None:
    """Check the victim against the network and demand before SUMO starts.

    Returns:
        The departure time (s) of the taken-over demand vehicle, or None.

    Raises:
        ScenarioError: the network file is not a network; the route's edges do not exist
            or do not connect for a passenger car; a lane does not exist or forbids
            passenger cars; a depart position is off the first edge; the demand vehicle
            does not exist.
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
    if scenario.victim.vehicle is not None:
        depart = vehicle_depart(inputs.route_files + inputs.additional_files,
                                scenario.victim.vehicle)
        if depart is None:
            raise ScenarioError(f"{scenario.file}: field 'victim.vehicle': expected the id of a "
                                f"vehicle or trip of the demand with a numeric depart, or "
                                f"<flow id>.<n> of a flow with period, vehsPerHour or number, got "
                                f"{scenario.victim.vehicle!r}")
        return depart
    route = scenario.victim.route
    for i, edge in enumerate(route):
        if edge not in net.lanes:
            raise ScenarioError(f"{scenario.file}: field 'victim.route[{i}]': expected an edge "
                                f"of {inputs.net_file.name}, got {edge!r}")
    for i in range(1, len(route)):
        if route[i] not in net.successors.get(route[i - 1], set()):
            raise ScenarioError(f"{scenario.file}: field 'victim.route[{i}]': {route[i]!r} does "
                                f"not follow {route[i - 1]!r} for a passenger car (no connection "
                                f"between lanes it may use in {inputs.net_file.name}; SUMO would "
                                f"drive another route or refuse it)")
    first = net.lanes[route[0]]
    wanted = {"victim.lane": scenario.victim.lane}
    if scenario.adversary is not None:
        wanted["adversary.lane_offset"] = scenario.victim.lane + scenario.adversary.lane_offset
    for where, lane in wanted.items():
        if not 0 <= lane < len(first):
            raise ScenarioError(f"{scenario.file}: field '{where}': the first route edge "
                                f"{route[0]!r} has lanes 0..{len(first) - 1}, "
                                f"so lane {lane} does not exist")
        if not first[lane]:
            raise ScenarioError(f"{scenario.file}: field '{where}': lane {lane} of the first "
                                f"route edge {route[0]!r} forbids passenger cars (allowed: "
                                f"{[i for i, ok in enumerate(first) if ok]})")
    check_depart_positions(scenario, net.lengths[route[0]])
    speeds = {"victim.depart_speed": (scenario.victim.depart_speed, scenario.victim.lane)}
    if scenario.adversary is not None:
        speeds["adversary.speed"] = (scenario.adversary.speed, wanted["adversary.lane_offset"])
    for where, (speed, lane) in speeds.items():
        check_depart_speed(scenario, where, speed, net.speeds[route[0]][lane],
                           f"lane {lane} of the first route edge {route[0]!r}")
    return None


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


def check_depart_positions(scenario: Scenario, length: float) -> None:
    """Victim and adversary must be inserted on the first route edge, ``length`` m long.

    Raises:
        ScenarioError: ``victim.depart_pos`` or ``victim.depart_pos + adversary.gap``
            lies outside [0, length] (SUMO would never insert the vehicle).
    """
    victim = scenario.victim
    edge = victim.route[0]
    places = {"victim.depart_pos": (victim.depart_pos, f"{victim.depart_pos:g} m")}
    if scenario.adversary is not None:
        position = victim.depart_pos + scenario.adversary.gap
        places["adversary.gap"] = (position, f"victim.depart_pos + gap = {position:g} m")
    for where, (position, what) in places.items():
        if not 0.0 <= position <= length:
            raise ScenarioError(f"{scenario.file}: field '{where}': {what} is not on the first "
                                f"route edge {edge!r} (0..{length:g} m), where it is inserted")


def _lane_width(world: WorldState, road_map_widths: dict[str, float], vid: str) -> float:
    """m, width of ``vid``'s lane (SUMO's default 3.2 m inside junctions)."""
    return road_map_widths.get(world.lane_id[world.index(vid)], DEFAULT_LANE_WIDTH)


class _Loop:
    """The state of one running episode (used only by :func:`run_episode`)."""

    def __init__(self, scenario: Scenario, world: World, predictor: Predictor,
                 options: EpisodeOptions, duration: float) -> None:
        self.scenario, self.world, self.options = scenario, world, options
        self.step_length = scenario.step_length
        self.steps_per_tick = round(PREDICTION_DT / self.step_length)
        self.duration = duration
        self.vid = victim_id(scenario)
        self.victim = Victim(self.vid, scenario.victim, predictor, self.step_length)
        self.history = AgentHistory(predictor.P, scenario.victim.neighbour_radius)
        config = scenario.adversary
        self.adversary = Adversary(ADVERSARY_ID, config) if config is not None else None
        self.metrics = build_metrics(scenario.metrics)
        self.widths = {lane.id: lane.width for lane in world.road_map.lanes}
        self.rows: list[dict] = []
        self.events: list[dict] = []
        self.ssm: dict[str, float] | None = None
        self.recorder = None
        self._path_points: np.ndarray | None = None
        self._path: PathFrame | None = None
        self.end_reason = "duration"
        self.adversary_start_gap: float | None = None
        """m along the victim's path from victim to adversary centre when both are on the road
        (SUMO may delay an insertion, so it can differ from ``adversary.gap``)."""

    def _wait_for(self, ids: tuple[str, ...], what: str,
                  hint: str = "lane or position occupied?") -> WorldState:
        deadline = self.world.time + INSERTION_TIMEOUT
        state = self.world.step()
        while not all(state.has(vid) for vid in ids):
            if self.world.time > deadline:
                raise SumoError(f"{what} not in the network within {INSERTION_TIMEOUT} s of "
                                f"its departure ({hint})")
            state = self.world.step()
        return state

    def _lane_gap(self, state: WorldState) -> float | None:
        """m, the adversary's lane position minus the victim's when both are on one edge
        (lane positions of one edge are comparable, even on curves); None otherwise."""
        edges = {state.lane_id[state.index(vid)].rsplit("_", 1)[0]
                 for vid in (self.vid, ADVERSARY_ID)}
        if len(edges) != 1:
            return None
        return self.world.lane_position(ADVERSARY_ID) - self.world.lane_position(self.vid)

    def _hold_victim(self, state: WorldState) -> None:
        """Keep the victim at its current speed from the moment it is on the road until the
        episode starts (SUMO otherwise accelerates it while the adversary is inserted). SUMO's
        safety checks stay on meanwhile: an insertion delayed by traffic must not make it
        drive blind; :meth:`insert` takes it over once the adversary is in."""
        self.world.set_speed(self.vid, float(state.speed[state.index(self.vid)]))

    def insert(self, vehicle_depart: float | None) -> WorldState:
        """Warm up, insert (or take over) the victim and insert the adversary.

        Args:
            vehicle_depart: s, departure of the taken-over demand vehicle (None: we insert
                a new victim on its route).

        Returns:
            The snapshot with the victim (and adversary) on the road.
        """
        v = self.scenario.victim
        start = max(v.depart, vehicle_depart or 0.0)
        while self.world.time < start - self.step_length - 1e-9:
            self.world.advance()
        a = self.scenario.adversary
        if v.vehicle is None:  # both inserted together at the configured places
            self.world.add_vehicle(self.vid, v.route, v.lane, v.depart_pos, v.depart_speed)
            if a is not None:
                self.world.add_vehicle(ADVERSARY_ID, v.route, v.lane + a.lane_offset,
                                       v.depart_pos + a.gap, a.speed)
            state = self._wait_for((self.vid,), f"victim on {v.route[0]!r}")
            self._hold_victim(state)
        else:
            state = self._wait_for(
                (self.vid,), f"demand vehicle {self.vid!r}",
                "it may have left the network before victim.depart, or its route files list "
                "vehicles out of departure order, or its place is occupied")
            self._hold_victim(state)
            if a is not None:  # relative to where the taken-over vehicle is now
                lane_id = state.lane_id[state.index(self.vid)]
                if lane_id.startswith(":"):  # a junction's lanes are not its route edge's
                    raise ScenarioError(
                        f"{self.scenario.file}: field 'victim.depart': the taken-over vehicle "
                        f"{self.vid!r} is inside a junction (lane {lane_id!r}) at "
                        f"{state.time:.1f} s, where the adversary cannot be placed beside it; "
                        "choose a victim.depart when it is on a road")
                lane = int(state.lane_index[state.index(self.vid)])
                lanes = self.world.lane_count(self.vid)
                if not 0 <= lane + a.lane_offset < lanes:
                    raise ScenarioError(
                        f"{self.scenario.file}: field 'adversary.lane_offset': the taken-over "
                        f"vehicle {self.vid!r} is in lane {lane} of {lanes} at "
                        f"{state.time:.1f} s, so lane {lane + a.lane_offset} does not exist")
                position = self.world.lane_position(self.vid) + a.gap
                length = self.world.lane_length(self.vid)
                if not 0.0 <= position <= length:  # SUMO reads a negative position from the end
                    raise ScenarioError(
                        f"{self.scenario.file}: field 'adversary.gap': the taken-over vehicle "
                        f"{self.vid!r} is at {position - a.gap:.1f} m of its {length:.1f} m lane "
                        f"at {state.time:.1f} s, so the adversary {a.gap:g} m from it would not "
                        f"be on that lane, where it is inserted")
                check_depart_speed(self.scenario, "adversary.speed", a.speed,
                                   self.world.speed_limit(self.vid, lane + a.lane_offset),
                                   f"lane {lane + a.lane_offset} of the taken-over vehicle's "
                                   f"edge at {state.time:.1f} s")
                self.world.add_vehicle(ADVERSARY_ID, self.world.route_ahead(self.vid),
                                       lane + a.lane_offset, position, a.speed)
        if a is None:
            self.world.take_control(self.vid)
            return state
        state = self._wait_for((self.vid, ADVERSARY_ID), "adversary")
        self.world.take_control(self.vid)
        path = PathFrame(self.world.path_ahead(self.vid))
        (s_victim, _), (s_adversary, d_adversary) = path.to_frame(
            state.xy[[state.index(self.vid), state.index(ADVERSARY_ID)]])
        self.adversary_start_gap = float(s_adversary - s_victim)
        speeds = state.speed[[state.index(self.vid), state.index(ADVERSARY_ID)]]
        tolerance = START_GAP_TOLERANCE + abs(float(speeds[1] - speeds[0])) * self.step_length
        lane_gap = self._lane_gap(state)
        if lane_gap is None or abs(lane_gap - a.gap) > tolerance:
            moved = (f"victim and adversary entered {self.adversary_start_gap:.1f} m apart "
                     f"instead of adversary.gap = {a.gap:g} m (SUMO delays a vehicle whose "
                     "place is taken, and the other drives on meanwhile)")
            if self.adversary.scripted:  # its first waypoint would be a jump through traffic
                raise ScenarioError(f"{self.scenario.file}: field 'adversary.gap': {moved}; "
                                    "choose another gap, lane_offset or victim.depart")
            self.events.append({"time": state.time, "text": moved})
        if self.adversary.scripted:
            start = (self.adversary_start_gap, float(d_adversary))
            if a.behaviour == "waypoints":
                self._check_first_waypoint(start, tolerance)
            self.world.take_control(ADVERSARY_ID)
            self.adversary.plan(path, s_victim, start, state.time, self.duration + 1.0)
            self._place_adversary(state.time)
            state = self.world.snapshot()
        return state

    def _check_first_waypoint(self, start: tuple[float, float], tolerance: float) -> None:
        """The first waypoint must be where the adversary was inserted, ``start`` ``(s, d)`` m.

        Raises:
            ScenarioError: it is more than ``tolerance`` m away (the adversary would be
                moved there in one step, through whatever is between).
        """
        first = self.scenario.adversary.waypoints[0]
        jump = math.dist(first, start)
        if jump > tolerance:
            raise ScenarioError(
                f"{self.scenario.file}: field 'adversary.waypoints[0]': [{first[0]:g}, "
                f"{first[1]:g}] is "
                f"{jump:.1f} m from where the adversary entered, [s, d] = [{start[0]:.1f}, "
                f"{start[1]:.1f}] (adversary.gap and lane_offset place it; d is left of the "
                f"victim's lane centre); it would jump there in one step. Start the waypoints "
                f"there")

    def _neighbours(self, state: WorldState) -> tuple[str, ...]:
        """Ids within the victim's neighbour radius (the predictor's agents)."""
        near = (np.linalg.norm(state.xy - state.xy[state.index(self.vid)], axis=1)
                <= self.scenario.victim.neighbour_radius)
        return tuple(vid for vid, ok in zip(state.ids, near, strict=True) if ok and vid != self.vid)

    def _path_frame(self) -> PathFrame:
        """The victim's path ahead; a new frame only when the world gives a new path."""
        points = self.world.path_ahead(self.vid)  # cached by the world: same array, same path
        if points is not self._path_points:
            self._path_points, self._path = points, PathFrame(points)
        return self._path

    def _place_adversary(self, time: float) -> None:
        centre, yaw, speed, _ = self.adversary.state_at(time)
        self.world.move_to(ADVERSARY_ID, centre, yaw, speed)

    def _adversary_row(self, state: WorldState) -> dict[str, float]:
        if self.adversary is None or not state.has(ADVERSARY_ID):
            return dict.fromkeys(("x", "y", "yaw", "speed", "accel"), math.nan)
        # moveToXY acts with the next step: at the first state the world still has the
        # adversary where SUMO inserted it, and that is what the metrics see
        if self.adversary.scripted and state.time > self.adversary.start_time + 1e-9:
            centre, yaw, speed, accel = self.adversary.state_at(state.time)
            return {"x": centre[0], "y": centre[1], "yaw": yaw, "speed": speed, "accel": accel}
        i = state.index(ADVERSARY_ID)
        return {"x": state.xy[i, 0], "y": state.xy[i, 1], "yaw": state.yaw[i],
                "speed": state.speed[i], "accel": state.accel[i]}

    def run(self, state: WorldState) -> None:
        """Step until the duration is over, the victim leaves, or SUMO fails (raises)."""
        start = state.time
        total = max(1, math.ceil(self.duration / self.step_length - 1e-9))  # whole steps, up
        before = [event["text"] for event in self.events]  # insertion: before the recording
        for n in range(total + 1):
            if not state.has(self.vid):
                self.end_reason = "victim left the network"
                return
            tick = n % self.steps_per_tick == 0
            path = self._path_frame()
            self.victim.lane_width = _lane_width(state, self.widths, self.vid)
            if tick:
                self.history.push(state)
                self.victim.predict(self.history, state, path,
                                    self.world.stopping_at_red(self._neighbours(state)))
                self.ssm = self.world.ssm(self.vid)
                if self.adversary is not None and state.has(ADVERSARY_ID):
                    self.adversary.record_tick(state.xy[state.index(ADVERSARY_ID)])
            road = RoadAhead(
                red_light=self.world.red_light_distance(self.vid),
                lane_change_needed=self.world.lane_change_needed(self.vid),
                speed_limit=self.world.speed_limit(self.vid),
                turn=self.world.next_junction(self.vid),
            )
            command = self.victim.command(state, path, road)
            changing = self.victim.lane_changing(state.time)
            values, events = self.metrics.step(MetricInput(
                world=state, road_map=self.world.road_map, victim_id=self.vid,
                adversary_id=ADVERSARY_ID if self.adversary else None,
                victim_command_accel=command.accel, victim_lane_changing=changing,
                dt=self.step_length,
            ))
            self.events += [{"time": state.time, "text": text} for text in events]
            self._log(state, command, changing, values)
            if self.recorder is not None:
                self._record(state, tick, values, before + events if n == 0 else events)
            if n == total:
                return
            self._apply(state, command)
            state = self.world.step()
            if self.options.progress is not None:
                self.options.progress(state.time - start)

    def _log(self, state: WorldState, command, changing: bool,
             values: dict[str, tuple[float, bool]]) -> None:
        i = state.index(self.vid)
        row = {
            "step": state.step, "time": state.time,
            "x": state.xy[i, 0], "y": state.xy[i, 1], "yaw": state.yaw[i],
            "speed": state.speed[i], "accel": state.accel[i], "lane_id": state.lane_id[i],
            "command_accel": command.accel, "command_speed": command.speed,
            "command_lane_change": command.lane_change, "command_reason": command.reason,
            "lane_changing": changing, "intruders": ",".join(self.victim.intruders),
            "sumo_collisions": ";".join(f"{a}>{b}" for a, b in state.sumo_collisions),
        }
        row.update({f"adversary_{k}": v for k, v in self._adversary_row(state).items()})
        for name, (value, valid) in values.items():
            row[name] = value
            row[f"{name}_valid"] = valid
        self.rows.append(row)

    def _record(self, state: WorldState, tick: bool, values, events) -> None:
        adversary = self.adversary
        nominal = executed = None
        if adversary is not None:
            nominal = np.array(adversary.nominal).reshape(-1, 2)
            executed = np.array(adversary.executed).reshape(-1, 2)
        self.recorder.log_step(
            state, self.vid, ADVERSARY_ID if adversary else None,
            self.victim.predictions if tick else None, nominal, executed, values, events,
        )

    def _apply(self, state: WorldState, command) -> None:
        self.world.set_speed(self.vid, command.speed)
        if command.lane_change:
            lane = int(state.lane_index[state.index(self.vid)]) + command.lane_change
            self.world.change_lane(self.vid, lane, LANE_CHANGE_DURATION)
        if self.adversary is not None and self.adversary.scripted and state.has(ADVERSARY_ID):
            self._place_adversary(state.time + self.step_length)

    def summary(self, error: str | None) -> dict:
        aggregates = self.metrics.episode(self.ssm)
        collisions = sorted({row["sumo_collisions"] for row in self.rows} - {""})
        return {
            "victim_id": self.vid,
            "adversary_start_gap": self.adversary_start_gap,
            "end_reason": "error" if error else self.end_reason,
            "steps": len(self.rows),
            "simulated_seconds": (self.rows[-1]["time"] - self.rows[0]["time"]) if self.rows
            else 0.0,
            "events": self.events,
            "sumo_collisions": collisions,
            **aggregates,
        }


def run_episode(scenario: Scenario, seed: int, options: EpisodeOptions | None = None
                ) -> EpisodeResult:
    """Run one closed-loop episode of ``scenario`` with ``seed``.

    Raises:
        AttackNotImplementedError: the scenario's attack does not run in closed loop yet.
        ValueError: the predictor cannot be loaded.
        ScenarioError: the victim's route or lanes are not in the network.
        SumoError: SUMO fails before the victim is on the road (nothing to keep).
    """
    options = options or EpisodeOptions()
    check_attack(scenario)
    predictor = load_predictor(scenario)
    inputs = build_inputs(scenario, seed)
    demand_depart = check_route(scenario, inputs)
    duration = options.duration if options.duration is not None else scenario.duration
    out = options.out_dir
    world_options = WorldOptions(seed=seed, step_length=scenario.step_length,
                                 ssm_vehicles=(victim_id(scenario),),
                                 ssm_file=out / "sumo-ssm.xml" if out else None,
                                 log_file=out / "sumo.log" if out else None)
    with World(inputs, world_options) as world:
        loop = _Loop(scenario, world, predictor, options, duration)
        state = loop.insert(demand_depart)
        error = None
        try:
            if options.record and options.out_dir is not None:
                from sim.record import EpisodeRecorder

                loop.recorder = EpisodeRecorder(
                    options.out_dir / "recording.rrd", world.road_map,
                    f"{scenario.name}-seed{seed}", loop.metrics.names,
                )
            loop.run(state)
        except SumoError as err:
            error = str(err)
        finally:
            if loop.recorder is not None:
                loop.recorder.close()
        return EpisodeResult(pd.DataFrame(loop.rows), loop.summary(error), error,
                             dict(loop.victim.predictions))
