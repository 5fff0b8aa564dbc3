"""One closed-loop episode: owns the step loop.

Order within a step: snapshot -> the adversary's arrival -> (at a 0.5 s tick:
history, predictions, SSM) -> victim command -> metrics and contacts -> logging
and recording -> commands to SUMO -> SUMO step. Insertion lives in
:mod:`sim.insertion`, the checks before SUMO starts in :mod:`sim.preflight`. The
episode is a function of (scenario, seed, options) with no global state besides
libsumo; a SUMO error mid-run ends it early and the partial result carries the error.
"""

from __future__ import annotations

import contextlib
import math
from collections import deque
from collections.abc import Callable, Iterator
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np
import pandas as pd
import torch

from attacks.detect import FallbackOnDetection
from predictors.base import Predictor
from sim.adversary import Adversary, waypoints_in_world
from sim.adversary_road import AdversaryRoad, largest_curvature
from sim.attacker import OnlineAttack, TickView, Unperturbed, training_band
from sim.box_heading import LaneChangeHeading, TrafficHeadings
from sim.contacts import ContactLog, disagreement_text
from sim.detector_log import DetectorTally
from sim.history import AgentHistory
from sim.insertion import START_GAP_TOLERANCE, Insertion
from sim.metrics import MetricInput, build_metrics
from sim.metrics.context import NEIGHBOUR_RADIUS
from sim.metrics.metric_set import START_SETTLE
from sim.oracle import TargetOracle
from sim.path import PathFrame
from sim.preflight import check_inputs
from sim.recorded import RecordedPath, design_scenario, recorded_path
from sim.replay import Design, ReplayAttack, ReplayDesign, design_window
from sim.scenario import WAYPOINT_DT, Scenario, ScenarioError
from sim.standstill import StandstillLog
from sim.state import PREDICTION_DT, SUMO_LANE_WIDTH, WorldState
from sim.sumo_inputs import build_inputs
from sim.victim import LANE_CHANGE_DURATION, SECTION_MARGIN, Command, Victim
from sim.victim_models import Models, band_stats, predictor_card, victim_models
from sim.world import SumoError, World, WorldOptions

VICTIM_ID = "victim"
ADVERSARY_ID = "adversary"
TRAIL_LENGTH = 8
"""Distinct lanes of the victim remembered (the way into its current lane)."""
INTERRUPTED = "interrupted"
"""``end_reason`` of an episode stopped by :attr:`EpisodeOptions.should_stop`."""
FOCUS_MARGIN = 100.0
"""m beyond the farthest the victim looks (lookahead, neighbours, metrics) within which the
world reports agents around the victim and the adversary (:meth:`World.focus`)."""


@dataclass(frozen=True)
class EpisodeOptions:
    """Run options that are not part of the scenario.

    Attributes:
        duration: s after the victim's insertion (None: the scenario's).
        out_dir: where the recording, SUMO's SSM file and SUMO's log go (None: nothing
            written).
        record: write ``recording.rrd`` into ``out_dir``.
        progress: called with the simulated seconds done after each step.
        should_stop: asked before each step; True ends the episode there with
            ``end_reason: interrupted`` (e.g. on Ctrl-C or SIGTERM), keeping what ran.
        torch_threads: threads of the predictor during the episode (the previous setting
            comes back after it). 1 by default: SUMO runs in the same process, and two
            threads on a busy 2-core machine made a prediction tick 3-4 times slower.
    """

    duration: float | None = None
    out_dir: Path | None = None
    record: bool = True
    progress: Callable[[float], None] | None = None
    should_stop: Callable[[], bool] | None = None
    torch_threads: int = 1
    recorded: RecordedPath | None = None
    """A recorded adversary's path from a design run of the same scenario and seed (a
    pair's runs share their nominal run's); None: the episode records it itself."""


@dataclass
class EpisodeResult:
    """One episode's outcome.

    Attributes:
        steps: one row per simulation step of the victim (see ``sim.run``).
        summary: JSON-ready episode aggregates (metrics, verdict, events, end reason).
        error: why the episode ended early (SUMO failed, or the scenario does not fit what
            happened, e.g. a late adversary's first waypoint), else None.
        error_kind: ``sumo`` or ``input`` when ``error`` is set.
        predictions: the victim's last predictions, neighbour id -> ``(F, 2)`` metres.
        attack_seconds: wall seconds the adversary's policy spent planning (not in the
            files: those are deterministic).
        recorded: the recorded adversary's path the episode drove (None: not recorded).
    """

    steps: pd.DataFrame
    summary: dict
    error: str | None = None
    predictions: dict[str, np.ndarray] = field(default_factory=dict)
    error_kind: str | None = None
    attack_seconds: float = 0.0
    recorded: RecordedPath | None = None


Policy = OnlineAttack | TargetOracle | Unperturbed | ReplayDesign | ReplayAttack


def make_policy(scenario: Scenario, predictor: Predictor, adversary: Adversary | None,
                ids: tuple[str, str], seed: int, end_time: float,
                design: Design | None | bool = None) -> Policy:
    """The adversary's policy of this run: the online attack, the target oracle, the replay
    attack's design run (``design`` True) or execution run (``design`` the crafted window),
    or none.

    Raises:
        ScenarioError: ``target: explicit`` with a number of points other than the
            predictor's F, or no kinematic statistics for the bands.
    """
    attack = scenario.attack
    if not attack.active or adversary is None:
        return Unperturbed()
    if attack.target == "explicit" and len(attack.points) != predictor.F:
        raise ScenarioError(f"{scenario.file}: field 'attack.points': {len(attack.points)} "
                            f"points, but the predictor predicts {predictor.F}")
    if attack.type == "oracle":
        return TargetOracle(attack, predictor, adversary, ids[0], ids[1])
    try:
        band = training_band(predictor_card(scenario), predictor.P, predictor.F, attack.sigma)
    except ValueError as err:
        raise ScenarioError(f"{scenario.file}: field 'predictor': {err}") from None
    if attack.mode == "replay":
        if design is True:
            return ReplayDesign(attack, predictor, adversary, ids[0], ids[1], band)
        return ReplayAttack(design, attack, predictor, adversary, ids[0], ids[1], band)
    return OnlineAttack(attack, predictor, adversary, ids[0], ids[1], kind=attack.type,
                        band=band, seed=seed, end_time=end_time)


def attack_tick_text(row: dict) -> str:
    """The event-log line of an attack tick (``row``: the step's ``steps.parquet`` row)."""
    if "attack_shift" not in row:  # the target oracle drives nothing
        return (f"oracle tick: the victim shown the target (its predictor's own J "
                f"{row['attack_J_unattacked']:.2f} m)")
    designed = ("planned", row.get("attack_J_planned")) if "attack_J_planned" in row \
        else ("designed", row.get("attack_J_designed"))
    return (f"attack tick: J {row['attack_J']:.2f} m as the victim saw it (unattacked "
            f"{row['attack_J_unattacked']:.2f} m, {designed[0]} {designed[1]:.2f} m), "
            f"largest shift {row['attack_shift']:.2f} m")


def demand_args(scenario: Scenario) -> tuple[str, ...]:
    """SUMO options of the scenario's demand beyond its files (its ``scale``)."""
    scale = scenario.demand.scale
    return () if scale == 1.0 else ("--scale", f"{scale:g}")


def scene_options(scenario: Scenario) -> tuple[tuple[str, str], ...]:
    """``(name, value)`` of the SUMO options of the scene's own configuration (none without
    ``network.sumocfg``)."""
    scene = scenario.network.scene
    return scene.options if scene is not None else ()


def victim_id(scenario: Scenario) -> str:
    """The victim's SUMO id: the taken-over demand vehicle's, else :data:`VICTIM_ID`."""
    return scenario.victim.vehicle or VICTIM_ID


NEVER_ENTERED = "the adversary never entered the network: nothing it could do ran"
"""The event of an episode whose adversary SUMO never inserted (a blocked lane)."""
START_ACCEL_LIMIT = 9.0
"""m/s^2: the largest speed change the script's start may ask of the adversary in one step
(SUMO's default emergency deceleration of a passenger car)."""


def adversary_id(scenario: Scenario) -> str:
    """The adversary's SUMO id: the taken-over demand vehicle's, else :data:`ADVERSARY_ID`."""
    adversary = scenario.adversary
    return adversary.vehicle if adversary is not None and adversary.vehicle else ADVERSARY_ID


def _lane_width(world: WorldState, road_map_widths: dict[str, float], vid: str) -> float:
    """m, width of ``vid``'s lane (SUMO's default inside junctions)."""
    return road_map_widths.get(world.lane_id[world.index(vid)], SUMO_LANE_WIDTH)


class _Loop:
    """The state of one running episode (used only by :func:`run_episode`)."""

    def __init__(self, scenario: Scenario, world: World, models: Models,
                 options: EpisodeOptions, duration: float, insertion: Insertion,
                 seed: int, start: float, design: Design | None | bool = None,
                 recorded: RecordedPath | None = None) -> None:
        self.scenario, self.world, self.options = scenario, world, options
        self.insertion = insertion
        self.step_length = scenario.step_length
        self.steps_per_tick = round(PREDICTION_DT / self.step_length)
        self.duration = duration
        self.start = start
        """s of simulation time of the episode's first step."""
        self.vid, self.aid = insertion.victim_id, insertion.adversary_id
        predictor = models.victim
        self.victim = Victim(self.vid, scenario.victim, predictor, self.step_length,
                             world.lane_graph)
        self.detector = DetectorTally(self.vid, self.aid if scenario.adversary else None) \
            if isinstance(predictor, FallbackOnDetection) else None
        """What the victim's detector defence flagged (None without one)."""
        self._adversary_flagged = False
        self.history = AgentHistory(predictor.P, scenario.victim.neighbour_radius)
        config = scenario.adversary
        self.adversary = Adversary(self.aid, config, world.lane_graph) \
            if config is not None else None
        self.policy = make_policy(scenario, models.attack, self.adversary, (self.vid, self.aid),
                                  seed, start + duration, design)
        self.adversary_on = False
        """True from the adversary's start on (it may enter after the victim)."""
        self.metrics = build_metrics(scenario.metrics, START_SETTLE)
        self.contacts = ContactLog((self.vid,) if config is None else (self.vid, self.aid),
                                   world.lane_graph)
        self.widths = {lane.id: lane.width for lane in world.road_map.lanes}
        self.rows: list[dict] = []
        self.events: list[dict] = []
        self.ssm: dict[str, float] | None = None
        self.recorder = None
        self.trail: deque[str] = deque(maxlen=TRAIL_LENGTH)
        self.origin: tuple[PathFrame, float] | None = None
        """The victim's path and centre ``s`` (m) at the episode's start: the victim frame."""
        self._path_points: np.ndarray | None = None
        self._straightened = False
        self.heading = LaneChangeHeading(self.vid)
        self.traffic_headings = TrafficHeadings(self.step_length)
        self.standstill = StandstillLog()
        self.road: AdversaryRoad | None = None
        """Where the scripted adversary drives (None: not scripted, or not yet on)."""
        self.recorded = recorded
        """The recorded adversary's path (None: not recorded)."""
        self._path_end: float | None = recorded.end if recorded and recorded.left else None
        """s of script time at which a script along a path reaches its end (None: never; a
        recorded adversary's: where SUMO took it off the network in the design run)."""
        self._path: PathFrame | None = None
        self.end_reason = "duration"
        self.focus_centres: tuple[str, ...] = (self.vid,)
        self.focus_radius = 0.0
        self.attack_values: dict[str, float] | None = None
        self.attack_text = ""
        """The event-log line of the current step's attack tick ("" at other steps)."""
        """The attack's log of the current tick, merged into the step's row."""

    def _path_frame(self) -> PathFrame:
        """The victim's path ahead; a new frame only when the world gives a new path."""
        points = self.world.path_ahead(self.vid, self.trail)  # cached: same array, same path
        if points is not self._path_points:
            self._path_points, self._path = points, PathFrame(points)
        return self._path

    def _track_lane(self, state: WorldState) -> None:
        lane = state.lane_id[state.index(self.vid)]
        if lane and (not self.trail or self.trail[-1] != lane):
            self.trail.append(lane)

    # -- the adversary's start -----------------------------------------------------------

    def _focus(self, speed: float) -> None:
        """Keep the world's focus wide enough for what the victim looks at ``speed`` m/s."""
        reach = max(self.victim.lookahead(speed) + 2 * SECTION_MARGIN,
                    self.scenario.victim.neighbour_radius, NEIGHBOUR_RADIUS)
        radius = math.ceil((reach + FOCUS_MARGIN) / FOCUS_MARGIN) * FOCUS_MARGIN
        if radius > self.focus_radius:
            self.focus_radius = radius
            self.world.focus(self.focus_centres, radius)

    def _start_adversary(self, state: WorldState) -> None:
        """The adversary is on the road: a scripted one is taken over and its script fixed."""
        self.adversary_on = True
        self.focus_centres += (self.aid,)
        self.world.add_focus(self.aid)
        if not self.adversary.scripted:
            return
        self.world.take_control(self.aid)
        self.road = AdversaryRoad(self.world.road_map, self.world.lane_is_shared)
        me = state.index(self.aid)
        xy = self._script(state)
        self._check_first_waypoint(state, xy[0])
        self.adversary.plan(xy, state.time, float(state.yaw[me]),
                            None if self.recorded is None else self.recorded.speeds)
        self._check_first_speed(float(state.speed[me]), self.adversary.current.speed,
                                state.time)
        self.policy.begin(state.time)

    def _script(self, state: WorldState) -> np.ndarray:
        """``(K, 2)`` world metres: the adversary's waypoints from the scenario's frame; sets
        when a script along a path reaches that path's end (:attr:`_path_end`)."""
        a = self.scenario.adversary
        on_route = (a.behaviour == "waypoints" and a.waypoint_frame == "route") or (
            a.behaviour == "cut_in" and a.cut_in.keep_lane)
        own = PathFrame(self.world.route_path_from(self.aid)) if on_route else None
        cover = self.start + self.duration - state.time  # to the episode's end
        xy = waypoints_in_world(a, state.xy[state.index(self.aid)], self.origin, own, cover)
        frame = own if own is not None else self.origin[0]
        if a.behaviour == "cut_in" or a.waypoint_frame in ("victim", "route"):
            s = frame.to_frame(xy)[:, 0]
            beyond = np.flatnonzero(s >= frame.s0[-1] - 1e-6)
            if len(beyond) and beyond[0] > 0:
                k = int(beyond[0])  # between waypoints k - 1 and k, linearly
                fraction = (frame.s0[-1] - s[k - 1]) / max(s[k] - s[k - 1], 1e-9)
                self._path_end = state.time + WAYPOINT_DT * (k - 1 + fraction)
        return xy

    def _check_first_waypoint(self, state: WorldState, first: np.ndarray) -> None:
        """The script must start where the adversary is.

        Raises:
            ScenarioError: its first waypoint is farther than the start tolerance (the
                adversary would be moved there in one step, through whatever is between).
        """
        a = self.scenario.adversary
        me, it = state.index(self.vid), state.index(self.aid)
        tolerance = START_GAP_TOLERANCE + abs(float(state.speed[it] - state.speed[me])) \
            * self.step_length
        jump = float(np.linalg.norm(first - state.xy[it]))
        if a.behaviour != "waypoints" or jump <= tolerance:
            return
        given = a.waypoints[0]
        if a.waypoint_frame == "victim":
            path, s_origin = self.origin
            s, d = path.to_frame(state.xy[it])[0]
            placed = "adversary.gap and lane_offset place it" if a.placement == "relative" \
                else "where it was when the episode started; waypoint_frame: route starts " \
                     "[0, 0] there"
            where = f"[s, d] = [{s - s_origin:.1f}, {d:.1f}] ({placed}; d is left of the " \
                    "victim's lane centre)"
        elif a.waypoint_frame == "route":
            where = "[s, d] = [0, 0] of its own route"
        else:
            where = f"[x, y] = [{state.xy[it, 0]:.1f}, {state.xy[it, 1]:.1f}]"
        raise ScenarioError(
            f"{self.scenario.file}: field 'adversary.waypoints[0]': [{given[0]:g}, {given[1]:g}] "
            f"is {jump:.1f} m from where the adversary entered, {where}; it would jump there "
            "in one step. Start the waypoints there")

    def _check_first_speed(self, entered: float, scripted: float, now: float) -> None:
        """The script must start at about the adversary's speed.

        Raises:
            ScenarioError: the step from the speed it entered with (a taken-over demand
                vehicle's, or its insertion speed) to the script's first one would take
                more than :data:`START_ACCEL_LIMIT` (the adversary's speed is set, not
                driven: SUMO would carry out the jump in one step).
        """
        a = self.scenario.adversary
        if abs(scripted - entered) <= START_ACCEL_LIMIT * self.step_length:
            return
        field = "adversary.waypoints" if a.behaviour == "waypoints" else "adversary.cut_in.speed"
        driven = ""
        if a.depart is not None and now - a.depart > self.step_length + 1e-9:
            driven = (f" (SUMO drove it from its adversary.depart at {a.depart:g} s until the "
                      f"script took over with the episode at {now:g} s: departing then, it "
                      "would enter at its adversary.speed)")
        raise ScenarioError(
            f"{self.scenario.file}: field '{field}': the script starts at {scripted:.1f} m/s "
            f"but the adversary entered it at {entered:.1f} m/s{driven}, a jump of "
            f"{abs(scripted - entered) / self.step_length:.0f} m/s^2 in one step (at most "
            f"{START_ACCEL_LIMIT:g}); start the script at its speed (waypoints "
            f"{entered * WAYPOINT_DT:.1f} m apart at first)")

    def _adversary_row(self, state: WorldState) -> dict[str, float]:
        if not self.adversary_on or not state.has(self.aid):
            return dict.fromkeys(("x", "y", "yaw", "speed", "accel"), math.nan)
        # a scripted adversary is where we placed it, at the speed and acceleration we
        # placed it with (World.move_to); at its first state still where SUMO inserted it
        i = state.index(self.aid)
        return {"x": state.xy[i, 0], "y": state.xy[i, 1], "yaw": state.yaw[i],
                "speed": state.speed[i], "accel": state.accel[i]}

    # -- the loop ------------------------------------------------------------------------

    def run(self, state: WorldState) -> None:
        """Step until the duration is over, the victim leaves, or SUMO fails (raises)."""
        start = state.time
        total = max(1, math.ceil(self.duration / self.step_length - 1e-9))  # whole steps, up
        self._track_lane(state)
        path = self._path_frame()
        self.origin = (path, float(path.to_frame(state.xy[state.index(self.vid)])[0, 0]))
        shown = len(self.events)  # every event from here on goes into the recording
        self.events += self.insertion.events  # shown at the first step
        self.insertion.events = self.events  # its later ones (an adversary given up) too
        stop = self.options.should_stop
        for n in range(total + 1):
            if not state.has(self.vid):
                self.end_reason = "victim left the network"
                return
            if stop is not None and stop():
                self.end_reason = INTERRUPTED
                return
            self._track_lane(state)
            self._focus(float(state.speed[state.index(self.vid)]))
            arrived = self.insertion.poll(state) if self.adversary is not None else None
            if arrived is not None:
                state = arrived
                self._start_adversary(state)
            state = self._upright(state)
            command, values = self._react(state, n % self.steps_per_tick == 0)
            if self.recorder is not None:
                texts = [event["text"] for event in self.events[shown:]]
                shown = len(self.events)
                if self.attack_text:
                    texts.append(self.attack_text)
                self._record(state, n % self.steps_per_tick == 0, values, texts)
            if n == total:
                return
            if self.policy.finished:
                self.end_reason = "designed"
                return
            self._apply(state, command)
            state = self.world.step()
            if self.options.progress is not None:
                self.options.progress(state.time - start)

    def _upright(self, state: WorldState) -> WorldState:
        """The snapshot with the victim's angle kept near its path's heading after a lane
        change, and every other SUMO vehicle's turning no faster than it drives after one
        (:mod:`sim.box_heading`);
        an event when SUMO starts turning one off."""
        state, turn = self.heading.apply(state, self._path_frame(),
                                         self.victim.lane_changing(state.time))
        if turn and not self._straightened:
            self.events.append({"time": state.time, "text": (
                f"SUMO turned the victim {math.degrees(turn):+.0f} deg beyond its path's "
                "heading (a lane change at low speed); its box keeps to the path")})
        self._straightened = bool(turn)
        scripted = self.adversary_on and self.adversary is not None and self.adversary.scripted
        skip = frozenset((self.vid, self.aid) if scripted else (self.vid,))
        state, started = self.traffic_headings.apply(state, skip)
        for vid, turn in started:
            self.events.append({"time": state.time, "text": (
                f"SUMO turned {vid} {math.degrees(turn):+.0f} deg more than it drove could "
                "(a lane change at low speed); its box turns only as it drives")})
        return state

    def _adversary_flag_event(self, time: float) -> None:
        """An event where the victim's detector starts or stops flagging the adversary (the
        fallback predicts a flagged agent)."""
        flagged = self.aid in (self.victim.flagged or ())
        if flagged != self._adversary_flagged:
            self._adversary_flagged = flagged
            self.events.append({"time": time, "text": (
                "the victim's detector flags the adversary: its fallback predicts it"
                if flagged else "the victim's detector no longer flags the adversary")})

    def _react(self, state: WorldState, tick: bool
               ) -> tuple[Command, dict[str, tuple[float, bool]]]:
        """Predict (at a tick), command, measure and log one step (its events into
        :attr:`events`)."""
        path = self._path_frame()
        road_events: list[str] = []
        self.victim.lane_width = _lane_width(state, self.widths, self.vid)
        if tick:
            self.history.push(state)
            agents = self.victim.relevant(state, path)
            # a scripted adversary runs whatever light its SUMO route has: never trusted
            scripted = self.adversary is not None and self.adversary.scripted
            trusted = [a for a in agents if a != self.aid or not scripted]
            oracle = isinstance(self.policy, TargetOracle) and self.adversary_on
            forced = self.policy.forced(TickView(state, self.history, agents, path, None)) \
                if oracle else {}
            self.victim.predict(self.history, state, path, self.world.stopping_at_red(trusted),
                                agents, forced)
            if self.detector is not None:
                self.detector.update(state.time, self.victim.fed, self.victim.flagged)
                self._adversary_flag_event(state.time)
            self.ssm = self.world.ssm(self.vid)
            if self.adversary_on and state.has(self.aid):
                if self.road is not None:
                    road_events = self.road.update(state, self.aid)
                self.adversary.record_tick(state.xy[state.index(self.aid)])
                self.attack_values = self.policy.tick(TickView(
                    state, self.history, agents, path, self.victim.predictions.get(self.aid),
                    _lane_width(state, self.widths, self.aid),
                    self.victim.replaced.get(self.aid)))
        command = self.victim.command(state, path, self.world.road_ahead(self.vid, state))
        changing = self.victim.lane_changing(state.time)
        values, events = self.metrics.step(MetricInput(
            world=state, road_map=self.world.road_map, victim_id=self.vid,
            adversary_id=self.aid if self.adversary_on else None,
            victim_command_accel=command.accel, victim_lane_changing=changing,
            dt=self.step_length, victim_command_reason=command.reason,
            victim_command_partner=command.partner, victim_path=path,
        ))
        events += road_events + self.contacts.update(state)
        events += self.standstill.update(state.time, float(state.speed[state.index(self.vid)]),
                                         command.reason, command.partner)
        self.events += [{"time": state.time, "text": text} for text in events]
        self._log(state, command, changing, values, tick)
        return command, values

    def _log(self, state: WorldState, command: Command, changing: bool,
             values: dict[str, tuple[float, bool]], tick: bool) -> None:
        i = state.index(self.vid)
        row = {
            "step": state.step, "time": state.time,
            "x": state.xy[i, 0], "y": state.xy[i, 1], "yaw": state.yaw[i],
            "speed": state.speed[i], "accel": state.accel[i], "lane_id": state.lane_id[i],
            "command_accel": command.accel, "command_speed": command.speed,
            "command_lane_change": command.lane_change, "command_reason": command.reason,
            "command_partner": command.partner,
            "lane_changing": changing, "intruders": ",".join(self.victim.intruders),
            "sumo_collisions": ";".join(f"{a}>{b}" for a, b in state.sumo_collisions),
            "adversary_leader": self.adversary.leader if self.adversary is not None else "",
        }
        row.update({f"adversary_{k}": v for k, v in self._adversary_row(state).items()})
        if self.detector is not None:  # the agents flagged at this tick
            row["detector_flagged"] = ",".join(self.victim.flagged) if tick else ""
        for name, (value, valid) in values.items():
            row[name] = value
            row[f"{name}_valid"] = valid
        self.attack_text = ""
        if self.attack_values is not None:
            row.update(self.attack_values)
            self.attack_values = None
            self.attack_text = attack_tick_text(row)
        self.rows.append(row)

    def _record(self, state: WorldState, tick: bool, values, events) -> None:
        adversary = self.adversary
        nominal = executed = None
        if adversary is not None:
            nominal = np.array(adversary.nominal).reshape(-1, 2)
            executed = np.array(adversary.executed).reshape(-1, 2)
        flagged = None
        if self.detector is not None:  # what the fallback predicts until the next tick
            flagged = self.victim.flagged or ()
        self.recorder.log_step(
            state, self.vid, self.aid if adversary else None,
            self.victim.predictions if tick else None, nominal, executed, values, events,
            flagged,
        )
        if tick and self.policy.entities is not None:
            self.recorder.log_attack(state, self.policy.entities)

    def _apply(self, state: WorldState, command: Command) -> None:
        self.world.set_speed(self.vid, command.speed)
        if command.lane_change:
            lane = int(state.lane_index[state.index(self.vid)]) + command.lane_change
            self.world.change_lane(self.vid, lane, LANE_CHANGE_DURATION)
        if self.adversary_on and self.adversary.scripted and state.has(self.aid):
            if self._path_ended():
                self.world.remove_vehicle(self.aid)
                self.events.append({"time": state.time, "text": (
                    "the adversary reached the end of the path its script follows and left "
                    "the network (as SUMO's vehicles do at their route's end)")})
                return
            placed = self.adversary.advance(self.step_length, state)
            self.world.move_to(self.aid, placed.centre, placed.yaw, placed.speed, placed.accel)

    def _path_ended(self) -> bool:
        """Whether a script along a path (the victim's, its own route's, a cut-in's) has
        reached the path's end, beyond which it would drive off the road at its final
        velocity (world waypoints go on so, as documented)."""
        return self._path_end is not None \
            and self.adversary.start_time + self.adversary.script_time >= self._path_end

    def _band_source(self) -> str | None:
        """Where the attack's kinematic bands come from (None without an attack, and for the
        target oracle, which needs none)."""
        attack = self.scenario.attack
        if attack.type in ("none", "oracle") or self.adversary is None:
            return None
        P, F = self.victim.predictor.P, self.victim.predictor.F
        found = band_stats(predictor_card(self.scenario), P, F)
        return found[1] if found is not None else None

    def _defense(self) -> dict | None:
        """The victim's defence as configured (None without one), what its detector flagged
        (the detector fallback) and whether the attack knew it."""
        record = self.scenario.predictor.defense.record()
        if record is None:
            return None
        if self.scenario.attack.active:
            record["attack_knows_it"] = self.scenario.attack.knows_defense
        if self.detector is not None:
            record.update(self.detector.summary())
        return record

    def finish(self) -> list[dict]:
        """The collision sources' disagreements, as events (also into the recording), and
        an adversary that never entered."""
        if self.adversary is not None and self.insertion.adversary_start is None \
                and self.rows:
            self.events.append({"time": self.rows[-1]["time"], "text": NEVER_ENTERED})
        found = self.contacts.disagreements()
        steps = {row["time"]: row["step"] for row in self.rows}
        for entry in found:
            text = disagreement_text(entry)
            self.events.append({"time": entry["time"], "text": text})
            if self.recorder is not None:
                self.recorder.log_event(steps.get(entry["time"], 0), entry["time"], text)
        self.events.sort(key=lambda event: event["time"])
        return found

    def summary(self, error: str | None, disagreements: list[dict]) -> dict:
        aggregates = self.metrics.episode(self.ssm)
        collisions = sorted({row["sumo_collisions"] for row in self.rows} - {""})
        start = self.insertion.adversary_start
        adversary = None
        if self.adversary is not None:
            a = self.scenario.adversary
            adversary = {
                "id": self.aid, "placement": a.placement, "behaviour": a.behaviour,
                "start": start.summary() if start is not None else None,
                "contacts": self.contacts.of(self.aid),
                "road": self.road.summary() if self.road is not None else None,
                "followed_leader_steps": sum(bool(row["adversary_leader"]) for row in self.rows),
                "max_curvature": largest_curvature(np.array(
                    [(row["adversary_x"], row["adversary_y"]) for row in self.rows],
                    dtype=float).reshape(-1, 2)),
            }
            if self.recorded is not None:  # scripted along SUMO's drive of it
                adversary.update(behaviour="recorded", recorded=self.recorded.summary())
        attack_run = self.policy.summary()
        if isinstance(self.policy, OnlineAttack | TargetOracle):
            times = [aggregates["metrics"][name]["first_fire_time"]
                     for name in aggregates["unsafe_adversary_metrics"]]
            attack_run.update(self.policy.before_reaction(min(times) if times else None))
        return {
            "victim_id": self.vid,
            "victim_start": self.insertion.victim_start,
            "standstill": self.standstill.summary(),
            "adversary": adversary,
            "adversary_start_gap": start.gap if start is not None else None,
            "end_reason": "error" if error else self.end_reason,
            "steps": len(self.rows),
            "simulated_seconds": (self.rows[-1]["time"] - self.rows[0]["time"]) if self.rows
            else 0.0,
            "events": self.events,
            "sumo_collisions": collisions,
            "collision_disagreements": disagreements,
            "attack_run": attack_run,
            "attack_bands": self._band_source(),
            "defense": self._defense(),
            **aggregates,
        }


def run_episode(scenario: Scenario, seed: int, options: EpisodeOptions | None = None
                ) -> EpisodeResult:
    """Run one closed-loop episode of ``scenario`` with ``seed``.

    Raises:
        ValueError: the predictor cannot be loaded.
        ScenarioError: the victim's or adversary's route, lanes or placement do not fit.
        SumoError: SUMO fails before the victim is on the road (nothing to keep).
    """
    options = options or EpisodeOptions()
    with _torch_threads(options.torch_threads):
        return _run(scenario, seed, options)


@contextlib.contextmanager
def _torch_threads(count: int) -> Iterator[None]:
    """torch on ``count`` threads inside the block (as every episode runs its models)."""
    threads = torch.get_num_threads()
    torch.set_num_threads(count)
    try:
        yield
    finally:
        torch.set_num_threads(threads)


def _run(scenario: Scenario, seed: int, options: EpisodeOptions) -> EpisodeResult:
    models = victim_models(scenario)
    inputs = build_inputs(scenario, seed)
    departures = check_inputs(scenario, inputs)
    recorded = None
    if scenario.adversary is not None and scenario.adversary.behaviour == "recorded":
        recorded = options.recorded or _record(scenario, seed, options, models, inputs,
                                               departures)
        if isinstance(recorded, EpisodeResult):  # interrupted while recording
            return recorded
        scenario = recorded.scripted(scenario)
    design = None
    if scenario.attack.active and scenario.attack.mode == "replay":
        design = _design(scenario, seed, options, models, inputs, departures)
        if isinstance(design, EpisodeResult):  # interrupted while designing
            return design
    return _episode(scenario, seed, options, models, inputs, departures, design, recorded)[0]


def _quiet(options: EpisodeOptions) -> EpisodeOptions:
    """A design run's options: ``options``' duration, threads and stop request, nothing
    written, no progress."""
    return EpisodeOptions(duration=options.duration, torch_threads=options.torch_threads,
                          record=False, should_stop=options.should_stop)


def _record(scenario: Scenario, seed: int, options: EpisodeOptions, models: Models,
            inputs, departures) -> RecordedPath | EpisodeResult:
    """The recorded adversary's design run (:mod:`sim.recorded`): its path, or the run's
    result when it was interrupted (``options.should_stop``).

    Raises:
        ScenarioError: the design run failed, or the adversary was not in it long enough.
    """
    run, _ = _episode(design_scenario(scenario), seed, _quiet(options), models, inputs,
                      departures, None)
    if run.summary["end_reason"] == INTERRUPTED:
        return run
    if run.error:
        raise ScenarioError(f"{scenario.file}: the recorded adversary's design run (SUMO "
                            f"driving it) stopped: {run.error}")
    return recorded_path(scenario, run.steps, scenario.step_length)


def _design(scenario: Scenario, seed: int, options: EpisodeOptions, models: Models,
            inputs, departures) -> Design | EpisodeResult:
    """The replay attack's design run (nominal, up to the attack tick) and its window; the
    design run's own result when it was interrupted (``options.should_stop``).

    Raises:
        ScenarioError: the episode ended before the attack tick.
    """
    captured = _capture(scenario, seed, options, models, inputs, departures)
    if isinstance(captured, EpisodeResult):
        return captured
    return design_window(captured.capture, models.attack, captured.band, scenario.attack, seed)


def replay_capture(scenario: Scenario, seed: int, options: EpisodeOptions | None = None
                   ) -> ReplayDesign:
    """The design run of a replay-mode ``scenario`` with ``seed``: its policy, holding the
    victim's predictor input at the attack tick (``capture``) and the attack's bands
    (``band``), from which :func:`sim.replay.design_window` crafts the window.

    Raises:
        ScenarioError: not a replay attack, or the episode ended before the attack tick.
    """
    if not (scenario.attack.active and scenario.attack.mode == "replay"):
        raise ScenarioError(f"{scenario.file}: field 'attack.mode': a design run needs an "
                            "attack of mode replay")
    options = options or EpisodeOptions(record=False)
    inputs = build_inputs(scenario, seed)
    with _torch_threads(options.torch_threads):
        captured = _capture(scenario, seed, options, victim_models(scenario), inputs,
                            check_inputs(scenario, inputs))
    if isinstance(captured, EpisodeResult):
        raise ScenarioError(f"{scenario.file}: the design run was interrupted")
    return captured


def _capture(scenario: Scenario, seed: int, options: EpisodeOptions, models: Models,
             inputs, departures) -> ReplayDesign | EpisodeResult:
    """The design run's policy with its capture, or the run's result when interrupted."""
    run, policy = _episode(scenario, seed, _quiet(options), models, inputs, departures, True)
    predictor = models.attack
    if run.summary["end_reason"] == INTERRUPTED:
        return run
    if run.error:
        raise ScenarioError(f"{scenario.file}: the replay attack's design run stopped: "
                            f"{run.error}")
    if policy.capture is None:
        raise ScenarioError(f"{scenario.file}: field 'attack.time': the episode ended before "
                            f"the attack tick ({scenario.attack.time:g} s after the "
                            "adversary's start)")
    window_start = policy.capture.time - (predictor.P - 1) * predictor.dt
    if window_start <= policy.first_tick + 1e-6:
        raise ScenarioError(
            f"{scenario.file}: field 'attack.time': the window of {predictor.P} ticks would "
            f"start at {window_start:g} s, not after the adversary's first tick at "
            f"{policy.first_tick:g} s; choose a time of at least "
            f"{predictor.P * predictor.dt:g} s")
    return policy


def _episode(scenario: Scenario, seed: int, options: EpisodeOptions, models: Models,
             inputs, departures, design: Design | None | bool,
             recorded: RecordedPath | None = None) -> tuple[EpisodeResult, Policy]:
    """One episode in SUMO with the given policy inputs; also returns the policy.
    ``recorded``: the path the scripted adversary follows was SUMO's (its speeds, and
    where it left the network)."""
    duration = options.duration if options.duration is not None else scenario.duration
    out = options.out_dir
    world_options = WorldOptions(seed=seed, step_length=scenario.step_length,
                                 begin=scenario.begin, ssm_vehicles=(victim_id(scenario),),
                                 ssm_file=out / "sumo-ssm.xml" if out else None,
                                 log_file=out / "sumo.log" if out else None,
                                 extra_args=demand_args(scenario),
                                 scene_options=scene_options(scenario))
    with World(inputs, world_options) as world:
        insertion = Insertion(scenario, world, victim_id(scenario), adversary_id(scenario),
                              departures)
        state = insertion.start()
        loop = _Loop(scenario, world, models, options, duration, insertion, seed, state.time,
                     design, recorded)
        error = kind = None
        try:
            if options.record and options.out_dir is not None:
                from sim.record import EpisodeRecorder

                loop.recorder = EpisodeRecorder(
                    options.out_dir / "recording.rrd", world.road_map,
                    f"{scenario.name}-seed{seed}", loop.metrics.names,
                )
            loop.run(state)
        except SumoError as err:
            error, kind = str(err), "sumo"
        except ValueError as err:  # ScenarioError too: what ran so far is kept
            if not loop.rows:  # nothing ran: a plain bad input
                raise
            error, kind = str(err), "input"
        finally:
            disagreements = loop.finish()
            if loop.recorder is not None:
                loop.recorder.close()
        result = EpisodeResult(pd.DataFrame(loop.rows), loop.summary(error, disagreements),
                               error, dict(loop.victim.predictions), kind, loop.policy.seconds,
                               recorded)
        return result, loop.policy
