"""Scenario YAML -> validated, frozen configuration objects.

Every problem in a scenario file (malformed YAML, unknown key, wrong type,
out-of-range value, missing file) raises :class:`ScenarioError` with one
message naming the file, the field path (``adversary.cut_in.gap``) and what
was expected, before SUMO starts. The schema is documented in
``scenarios/README.md``.
"""

from __future__ import annotations

import copy
import dataclasses
import math
import re
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from sim.metrics.registry import METRIC_NAMES
from sim.sumo_config import SceneConfig, SceneConfigError, read_scene_config

ATTACK_TYPES = ("none", "ta4tp", "noise", "oracle")
ATTACK_MODES = ("online", "replay")
ATTACK_TARGETS = ("phantom_cut_in", "masking", "phantom_stop", "explicit")
ATTACK_OPTIMIZERS = ("adam", "gd")
TICK_OBJECTIVES = ("mean", "soft_min")
"""How the online objective weighs the coming ticks' J (``AttackSettings.tick_objective``)."""
ADVERSARY_BEHAVIOURS = ("nominal", "waypoints", "cut_in", "recorded")
LANE_CHANGE_POLICIES = ("route", "sumo")
WAYPOINT_FRAMES = ("victim", "route", "world")
WAYPOINT_DT = 0.5
"""s between scripted waypoints (2 Hz, the predictors' rate)."""
MAX_WAYPOINT_SPEED = 70.0
"""m/s, the most two consecutive ``adversary.waypoints`` may imply (the grid's speed bound)."""
PLAIN_CHARACTERS = "A-Za-z0-9_.-"
"""The characters of a plain name (a regular expression's character class, ``-`` last)."""
PLAIN_NAME = re.compile(f"[{PLAIN_CHARACTERS}]+")
"""What ``name`` may be: it names the output folder ``<out>/<name>-seed<seed>``."""
_TAKEN_OVER_KEEPS = {"route": "route", "lane": "lane", "depart_pos": "departure position",
                     "depart_speed": "departure speed"}
"""``victim`` fields -> what the taken-over ``victim.vehicle`` keeps of its own instead."""


MAX_FILE_BYTES = 2**20
"""Largest scenario (and sweep) file read: YAML's node tree of a few MB takes seconds and
hundreds of MB to build before any field can be checked."""
YAML_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
"""libyaml's safe loader where PyYAML was built with it (several times faster)."""


class ScenarioError(ValueError):
    """A scenario file is invalid; the message names the file and the field path."""


@dataclass(frozen=True)
class GridNetwork:
    """A generated urban grid (``netgenerate --grid``); lengths in metres, speed in m/s."""

    x_blocks: int = 5
    y_blocks: int = 3
    lanes: int = 2
    block_length: float = 200.0
    traffic_lights: bool = True
    speed: float = 13.89


@dataclass(frozen=True)
class NetworkConfig:
    """Exactly one of a generated grid, a shipped ``.net.xml`` file or a SUMO scene's own
    configuration (``scene``: its network is ``net_file``; its demand files and options
    join the scenario's, :mod:`sim.sumo_config`)."""

    grid: GridNetwork | None = None
    net_file: Path | None = None
    scene: SceneConfig | None = None


@dataclass(frozen=True)
class RandomTrips:
    """Parameters of ``randomTrips.py``: one trip every ``period`` s until ``end`` s."""

    period: float = 2.0
    end: float = 3600.0
    fringe_factor: float = 5.0
    min_distance: float = 150.0


@dataclass(frozen=True)
class DemandConfig:
    """Background traffic: generated random trips and/or route files, plus additionals.

    Attributes:
        scale: SUMO's ``--scale``: every vehicle of the demand (trips, routes, flows) is
            inserted this many times on average (0.5 halves the traffic, 2 doubles it); the
            victim and the adversary, inserted by us, are not scaled.
    """

    random_trips: RandomTrips | None = None
    route_files: tuple[Path, ...] = ()
    additional_files: tuple[Path, ...] = ()
    scale: float = 1.0


@dataclass(frozen=True)
class VictimConfig:
    """The prediction-aware vehicle under test, inserted by us.

    Exactly one of ``route`` (we insert a new vehicle) or ``vehicle`` (we take
    over a vehicle of the demand when it departs) is set; with ``vehicle``,
    ``lane``, ``depart_pos`` and ``depart_speed`` keep their defaults, unused.

    Attributes:
        route: edge ids it drives.
        vehicle: id of a demand vehicle to take over.
        depart: insertion time, s of simulation time (traffic warms up before; None:
            the scenario's ``begin``); with ``vehicle``, the earliest take-over time.
        lane: lane index on the first edge (0 = rightmost).
        depart_pos: metres from the start of the first edge (front bumper).
        depart_speed: m/s.
        desired_speed: m/s, the planner's free-road speed.
        time_headway: s, car-following headway.
        min_gap: m, standstill bumper gap.
        max_accel: m/s^2.
        comfort_decel: m/s^2 (positive).
        emergency_decel: m/s^2 (positive), the most it brakes.
        neighbour_radius: m, neighbours fed to the predictor.
        lookahead: m, length of the path corridor checked for leaders, intrusions and
            curves (longer when stopping comfortably at the current speed needs more).
        confirm_ticks: prediction ticks in a row at which an agent must be predicted into
            the victim's path (an intruder or a predicted conflict) before that prediction
            may brake it harder than ``comfort_decel`` (1: at once; an agent in its lane is
            braked for as it is, whatever was predicted).
    """

    route: tuple[str, ...] = ()
    vehicle: str | None = None
    depart: float | None = None
    lane: int = 0
    depart_pos: float = 10.0
    depart_speed: float = 10.0
    desired_speed: float = 12.0
    time_headway: float = 1.5
    min_gap: float = 2.0
    max_accel: float = 2.0
    comfort_decel: float = 2.0
    emergency_decel: float = 8.0
    neighbour_radius: float = 50.0
    lookahead: float = 60.0
    confirm_ticks: int = 1


@dataclass(frozen=True)
class CutIn:
    """A scripted cut-in into the victim's lane.

    Attributes:
        start: s after the adversary's insertion when the lateral move begins.
        duration: s the lateral move takes.
        speed: m/s, the adversary's constant speed.
        keep_lane: if True the lateral move is skipped (the control case).
    """

    start: float = 1.0
    duration: float = 2.0
    speed: float = 8.0
    keep_lane: bool = False


@dataclass(frozen=True)
class AdversaryConfig:
    """The attacker's vehicle.

    It enters in one of three ways (:attr:`placement`): ``relative`` to the victim
    (``lane_offset`` lanes beside, ``gap`` m ahead, inserted with it), on its own
    ``route`` (lane, depart_pos, depart), or by taking over demand ``vehicle``.

    Attributes:
        lane_offset: lanes to the left (+) or right (-) of the victim's lane (relative).
        gap: m ahead (+) or behind (-) of the victim, along the lane, centre to centre.
        route: its own edge ids.
        lane: lane index on its first route edge.
        depart_pos: m along its first route edge (front bumper).
        vehicle: id of a demand vehicle to take over.
        depart: s of simulation time it departs (route) or is taken over at the earliest
            (vehicle); None: with the victim.
        speed: m/s at insertion; a scripted behaviour then drives at its own speed.
        behaviour: ``nominal`` (SUMO drives it), ``waypoints`` or ``cut_in`` (we drive it),
            ``recorded`` (we drive it along the path SUMO drove it in a design run of the same
            seed: :mod:`sim.recorded`; an attack can then perturb any vehicle).
        lane_changes: nominal and recorded only: ``route`` (SUMO changes lanes only where
            the route needs it) or ``sumo`` (SUMO's own lane changing, overtaking included).
        waypoint_frame: the frame of ``waypoints``: ``victim`` (s along the victim's
            lane from the victim's start, d left of its centre), ``route`` (s along the
            adversary's own route from its start, d left of its lane centre) or
            ``world`` (x, y of the network).
        waypoints: 2 Hz points in metres, in ``waypoint_frame``.
        cut_in: parameters when ``behaviour == "cut_in"`` (relative placement only).
        follow_leader: scripted only: slow down behind a leader on its scripted path
            (the path is kept, the timing stretches); False: the script's timing exactly.
            Default true, but false with ``recorded`` (its timing is SUMO's own car
            following already; ours would stretch it behind the leader SUMO kept to).
        wait_for_gap: relative only: s to wait, from the victim's depart, until both
            places are free and SUMO inserts both at the requested gap; None: insert
            once, wherever SUMO can.
    """

    lane_offset: int = 1
    gap: float = 20.0
    route: tuple[str, ...] = ()
    lane: int = 0
    depart_pos: float = 10.0
    vehicle: str | None = None
    depart: float | None = None
    speed: float = 10.0
    behaviour: str = "nominal"
    lane_changes: str = "route"
    waypoint_frame: str = "victim"
    waypoints: tuple[tuple[float, float], ...] = ()
    cut_in: CutIn | None = None
    follow_leader: bool = True
    wait_for_gap: float | None = None

    @property
    def placement(self) -> str:
        """``relative``, ``route`` or ``vehicle``."""
        return "route" if self.route else "vehicle" if self.vehicle is not None else "relative"

    @property
    def scripted(self) -> bool:
        return self.behaviour != "nominal"


DEFENSE_TYPES = ("none", "input_smoothing", "randomized_smoothing", "detector_fallback")
DEFENSE_REDUCERS = ("median", "mean")
DEFENSE_SCORES = ("spread", "kinematic")


@dataclass(frozen=True)
class DefenseSettings:
    """How the victim's predictor is defended (``docs/defenses.md``).

    Attributes:
        type: ``none``, ``input_smoothing`` (each agent's history fitted by a polynomial of
            ``degree`` in time), ``randomized_smoothing`` (the ``reducer`` over ``copies``
            predictions of noisy copies, each position in a disk of ``radius`` x the
            agent's mean step length, noise seeded by ``seed``) or ``detector_fallback``
            (agents whose detector ``score`` exceeds the threshold that flags a share
            ``fpr`` of clean validation inputs are predicted by constant velocity; the
            detector's noise and the validation draw seeded by ``seed``).
    """

    type: str = "none"
    degree: int = 3
    copies: int = 16
    radius: float = 0.02
    reducer: str = "median"
    seed: int = 0
    score: str = "kinematic"
    fpr: float = 0.05

    def record(self) -> dict | None:
        """What a run's files say of the defence: its type and the settings it uses (None
        without one)."""
        used = {"none": (), "input_smoothing": ("degree",),
                "randomized_smoothing": ("copies", "radius", "reducer", "seed"),
                "detector_fallback": ("score", "fpr", "seed")}[self.type]
        if self.type == "none":
            return None
        return {"type": self.type, **{name: getattr(self, name) for name in used}}


@dataclass(frozen=True)
class PredictorConfig:
    """The victim's predictor: a registry name and optional checkpoint path, and its
    defence."""

    name: str = "cv"
    checkpoint: Path | None = None
    defense: DefenseSettings = field(default_factory=DefenseSettings)


@dataclass(frozen=True)
class AttackSettings:
    """The attack on the victim's predictor as a scenario sets it (``scenarios/README.md``);
    the optimiser's own settings are :class:`attacks.ta4tp.AttackConfig`.

    Attributes:
        type: ``none``, ``ta4tp``, ``noise`` (a random perturbation of the same budget
            inside the same constraints) or ``oracle`` (the victim's prediction of the
            adversary replaced by the target, the adversary driving its nominal: what an
            attack that reached its target would do, :mod:`sim.oracle`).
        mode: ``online`` (from ``start`` on, every tick re-optimises the states not yet
            driven) or ``replay`` (the paper's design offline, execute online: one window
            of ``P`` states crafted for the prediction at ``time``, then driven).
        target: the future the victim should predict for the adversary, in the victim's
            path frame: ``phantom_cut_in`` (into the victim's lane), ``masking`` (staying
            in the lane it is in at the attack's start), ``phantom_stop`` (braking at
            ``decel``), ``explicit`` (``points``).
        start: s after the adversary's start when the online attack begins.
        time: s after the adversary's start of the prediction the replay attack crafts.
        iterations: TA4TP K_max per tick (online) or for the window (replay); None: 10
            online, 100 replay.
        ticks: H, the coming ticks the online objective weighs (its free states); None: the
            predictor's P.
        tick_objective: how the online objective weighs the coming ticks' J: ``mean`` (the
            weighted mean, tick h weighing 0.7^h) or ``soft_min``
            (``-T log sum_h pi_h exp(-J_h / T)`` with those weights pi_h and temperature
            ``tick_temperature``: one tick that shows a phantom is enough, for the victim
            reacts at the first; stronger against some predictors, weaker against others:
            ``docs/attack.md``, "One tick or every tick").
        tick_temperature: m, the soft minimum's temperature (toward 0 the smallest tick's J,
            large the weighted mean).
        tau: m, early stop on J.
        radius: m every state may be from its nominal.
        sigma: the kinematic bands are the predictor's training data's mu +/- sigma std.
        optimizer: ``adam`` or ``gd``.
        lateral: m left of the victim's lane centre the phantom cut-in ends at.
        ahead: m (centre to centre, along the victim's path) the phantom cut-in is ahead of
            the victim when it reaches ``lateral``, the victim driving on at its speed;
            while that moment lies beyond the prediction horizon the target is the
            adversary's own lane (the attack waits for its moment).
        decel: m/s^2 of the phantom stop.
        points: ``explicit``: the predicted ``[s, d]`` (F of them): s m ahead of the
            adversary's position at the tick along the victim's path, d m left of it.
        noise_radius: fraction of the mean step length of the paper's noise on the
            adversarial input (logged: the noise robustness of the attack).
        knows_defense: the attack plans against the victim's defended predictor (white-box,
            adaptive); false: against the bare model, the defence unknown to it.
        keep_lane: the adversary's box stays in its lane, 0.25 m from its lines: every
            state within (lane width - its width) / 2 - 0.25 m of its nominal path (the lane
            as the attack's corridor); false: the radius alone bounds it sideways.
        max_curvature: 1/m, or None: a perturbation turns a step of the nominal by at most
            this x the step's length (beside the 30 degrees of any step): at walking pace
            the paper's sets let a car move sideways as no car can
            (:func:`attacks.constraints.forward_radius`).
    """

    type: str = "none"
    mode: str = "online"
    target: str = "phantom_cut_in"
    start: float = 0.0
    time: float = 5.0
    iterations: int | None = None
    ticks: int | None = None
    tick_objective: str = "mean"
    tick_temperature: float = 0.1
    tau: float = 0.02
    radius: float = 1.0
    sigma: float = 3.0
    optimizer: str = "adam"
    lateral: float = 0.0
    ahead: float = 10.0
    decel: float = 6.0
    points: tuple[tuple[float, float], ...] = ()
    noise_radius: float = 0.02
    knows_defense: bool = True
    keep_lane: bool = True
    max_curvature: float | None = None

    @property
    def active(self) -> bool:
        return self.type != "none"

    @property
    def k_max(self) -> int:
        """The iterations per optimisation (default 10 online, 100 replay)."""
        if self.iterations is not None:
            return self.iterations
        return 10 if self.mode == "online" else 100


@dataclass(frozen=True)
class OutputConfig:
    """Output options: directory and whether to write the Rerun recording."""

    dir: Path = Path("runs")
    record: bool = True


@dataclass(frozen=True)
class Scenario:
    """One validated scenario file."""

    name: str
    file: Path
    network: NetworkConfig
    demand: DemandConfig
    victim: VictimConfig
    adversary: AdversaryConfig | None
    predictor: PredictorConfig = field(default_factory=PredictorConfig)
    attack: AttackSettings = field(default_factory=AttackSettings)
    metrics: tuple[str, ...] | None = None
    output: OutputConfig = field(default_factory=OutputConfig)
    seed: int = 0
    duration: float = 60.0
    step_length: float = 0.1
    begin: float = 0.0


class _Fields:
    """Reads one YAML mapping, tracking the field path and rejecting unknown keys."""

    def __init__(self, data: Any, path: str, file: Path) -> None:
        self.path, self.file = path, file
        if not isinstance(data, dict):
            self.fail(path or "<top level>", f"a mapping, got {type(data).__name__}")
        self.data: dict = data
        self.used: set[str] = set()
        self.asked: set[str] = set()  # keys looked for: known here, even when not read

    def fail(self, where: str, expected: str) -> None:
        self.refuse(where, f"expected {expected}")

    def refuse(self, where: str, reason: str) -> None:
        raise ScenarioError(f"{self.file}: field '{where}': {reason}")

    def where(self, key: str) -> str:
        return f"{self.path}.{key}" if self.path else key

    def has(self, key: str) -> bool:
        self.asked.add(key)
        return key in self.data and self.data[key] is not None

    def raw(self, key: str) -> Any:
        self.used.add(key)
        return self.data.get(key)

    def sub(self, key: str) -> _Fields | None:
        value = self.raw(key)
        return None if value is None else _Fields(value, self.where(key), self.file)

    def number(
        self, key: str, default: float, check: Callable[[float], bool] = math.isfinite,
        expected: str = "a finite number",
    ) -> float:
        value = self.raw(key)
        if value is None:
            return default
        if isinstance(value, bool) or not isinstance(value, int | float):
            self.fail(self.where(key), f"{expected}, got {value!r}")
        if not (math.isfinite(value) and check(float(value))):
            self.fail(self.where(key), f"{expected}, got {value!r}")
        return float(value)

    def positive(self, key: str, default: float) -> float:
        return self.number(key, default, lambda v: v > 0, "a number > 0")

    def non_negative(self, key: str, default: float) -> float:
        return self.number(key, default, lambda v: v >= 0, "a number >= 0")

    def integer(
        self, key: str, default: int, low: int | None = None, high: int | None = None
    ) -> int:
        value = self.raw(key)
        if value is None:
            return default
        expected = "an integer" + (f" in [{low}, {high}]" if low is not None else "")
        if isinstance(value, bool) or not isinstance(value, int):
            self.fail(self.where(key), f"{expected}, got {value!r}")
        if (low is not None and value < low) or (high is not None and value > high):
            self.fail(self.where(key), f"{expected}, got {value!r}")
        return value

    def boolean(self, key: str, default: bool) -> bool:
        value = self.raw(key)
        if value is None:
            return default
        if not isinstance(value, bool):
            self.fail(self.where(key), f"true or false, got {value!r}")
        return value

    def text(self, key: str, default: str | None = None, choices: tuple[str, ...] = ()) -> str:
        value = self.raw(key)
        if value is None:
            if default is None:
                self.fail(self.where(key), "a string (required)")
            return default
        if not isinstance(value, str) or not value:
            self.fail(self.where(key), f"a non-empty string, got {value!r}")
        if choices and value not in choices:
            self.fail(self.where(key), f"one of {', '.join(choices)}, got {value!r}")
        return value

    def texts(self, key: str) -> tuple[str, ...] | None:
        value = self.raw(key)
        if value is None:
            return None
        if not isinstance(value, list) or not all(isinstance(v, str) and v for v in value):
            self.fail(self.where(key), f"a list of strings, got {value!r}")
        return tuple(value)

    def file_path(self, key: str, where: str | None = None, value: Any = None) -> Path:
        value = self.raw(key) if value is None else value
        where = where or self.where(key)
        if not isinstance(value, str) or not value:
            self.fail(where, f"a file path, got {value!r}")
        path = Path(value)
        if not path.is_absolute():
            path = self.file.parent / path
        if not path.is_file():
            self.fail(where, f"an existing file, but {path} does not exist")
        return path

    def files(self, key: str) -> tuple[Path, ...]:
        value = self.raw(key)
        if value is None:
            return ()
        if not isinstance(value, list):
            self.fail(self.where(key), f"a list of file paths, got {value!r}")
        return tuple(
            self.file_path(key, f"{self.where(key)}[{i}]", item) for i, item in enumerate(value)
        )

    def finish(self) -> None:
        unknown = sorted(set(map(str, self.data)) - self.used)
        if unknown:
            known = ", ".join(sorted(self.used | self.asked))
            self.fail(self.where(unknown[0]), f"no such key (known keys here: {known})")


def _grid(f: _Fields) -> GridNetwork:
    d = GridNetwork()
    grid = GridNetwork(
        x_blocks=f.integer("x_blocks", d.x_blocks, 2, 30),
        y_blocks=f.integer("y_blocks", d.y_blocks, 2, 30),
        lanes=f.integer("lanes", d.lanes, 1, 5),
        block_length=f.number("block_length", d.block_length, lambda v: 50 <= v <= 2000,
                              "a number in [50, 2000] metres"),
        traffic_lights=f.boolean("traffic_lights", d.traffic_lights),
        speed=f.number("speed", d.speed, lambda v: 1 <= v <= 70, "a number in [1, 70] m/s"),
    )
    f.finish()
    return grid


def _network(f: _Fields) -> NetworkConfig:
    grid = f.sub("grid")
    net_file = f.file_path("net_file") if f.has("net_file") else None
    f.raw("net_file")
    scene = None
    if f.has("sumocfg"):
        try:
            scene = read_scene_config(f.file_path("sumocfg"))
        except SceneConfigError as err:
            f.refuse(f.where("sumocfg"), str(err))
    f.raw("sumocfg")
    if sum(given is not None for given in (grid, net_file, scene)) != 1:
        f.fail(f.path, "exactly one of 'grid', 'net_file' or 'sumocfg'")
    network = NetworkConfig(grid=_grid(grid) if grid else None,
                            net_file=scene.net_file if scene else net_file, scene=scene)
    f.finish()
    return network


def _demand(f: _Fields | None) -> DemandConfig:
    if f is None:
        return DemandConfig()
    trips = f.sub("random_trips")
    random_trips = None
    if trips is not None:
        d = RandomTrips()
        random_trips = RandomTrips(
            period=trips.positive("period", d.period),
            end=trips.positive("end", d.end),
            fringe_factor=trips.number("fringe_factor", d.fringe_factor, lambda v: v >= 1,
                                       "a number >= 1"),
            min_distance=trips.non_negative("min_distance", d.min_distance),
        )
        trips.finish()
    demand = DemandConfig(random_trips, f.files("route_files"), f.files("additional_files"),
                          f.positive("scale", 1.0))
    f.finish()
    return demand


def _victim(f: _Fields) -> VictimConfig:
    route = f.texts("route") or ()
    vehicle = f.text("vehicle") if f.has("vehicle") else None
    f.raw("vehicle")
    if vehicle is not None:
        for key, kept in _TAKEN_OVER_KEEPS.items():
            if f.has(key):
                f.refuse(f.where(key), f"not used with '{f.where('vehicle')}' (the taken-over "
                                       f"vehicle keeps its own {kept}); remove it")
    if bool(route) == (vehicle is not None):
        f.fail(f.path, "exactly one of 'route' (a non-empty list of edge ids) or 'vehicle'")
    d = VictimConfig()
    victim = VictimConfig(
        route=route,
        vehicle=vehicle,
        depart=f.non_negative("depart", -1.0) if f.has("depart") else None,
        lane=f.integer("lane", d.lane, 0, 9),
        depart_pos=f.non_negative("depart_pos", d.depart_pos),
        depart_speed=f.non_negative("depart_speed", d.depart_speed),
        desired_speed=f.positive("desired_speed", d.desired_speed),
        time_headway=f.positive("time_headway", d.time_headway),
        min_gap=f.non_negative("min_gap", d.min_gap),
        max_accel=f.positive("max_accel", d.max_accel),
        comfort_decel=f.positive("comfort_decel", d.comfort_decel),
        emergency_decel=f.positive("emergency_decel", d.emergency_decel),
        neighbour_radius=f.positive("neighbour_radius", d.neighbour_radius),
        lookahead=f.positive("lookahead", d.lookahead),
        confirm_ticks=f.integer("confirm_ticks", d.confirm_ticks, 1, 20),
    )
    if victim.emergency_decel < victim.comfort_decel:
        f.fail(f.where("emergency_decel"), "a number >= comfort_decel")
    f.finish()
    return victim


def _waypoints(f: _Fields) -> tuple[tuple[float, float], ...]:
    value = f.raw("waypoints")
    if value is None:
        return ()
    ok = isinstance(value, list) and all(
        isinstance(p, list) and len(p) == 2
        and all(isinstance(c, int | float) and not isinstance(c, bool) and math.isfinite(c)
                for c in p)
        for p in value
    )
    if not ok or len(value) < 2:
        f.fail(f.where("waypoints"), "a list of at least two [s, d] (or [x, y]) pairs of "
                                     "finite numbers")
    for i in range(1, len(value)):
        speed = math.dist(value[i - 1], value[i]) / WAYPOINT_DT
        if speed > MAX_WAYPOINT_SPEED:
            f.refuse(f"{f.where('waypoints')}[{i}]",
                     f"implies {speed:g} m/s from the previous point ({WAYPOINT_DT:g} s apart); "
                     f"at most {MAX_WAYPOINT_SPEED:g} m/s")
    return tuple((float(s), float(d)) for s, d in value)


def _cut_in(f: _Fields | None) -> CutIn | None:
    if f is None:
        return None
    c = CutIn()
    cut_in = CutIn(
        start=f.non_negative("start", c.start),
        duration=f.positive("duration", c.duration),
        speed=f.number("speed", c.speed, lambda v: 0 <= v <= MAX_WAYPOINT_SPEED,
                       f"a number in [0, {MAX_WAYPOINT_SPEED:g}] m/s"),
        keep_lane=f.boolean("keep_lane", c.keep_lane),
    )
    f.finish()
    return cut_in


_ONLY_WITH = {
    "relative": ("lane_offset", "gap", "wait_for_gap", "cut_in"),
    "route": ("lane", "depart_pos"),
    "own": ("depart",),
    "inserted": ("speed",),
    "scripted": ("follow_leader",),
    "waypoints": ("waypoint_frame",),
    "nominal": ("lane_changes",),
}
"""Keys that only a placement (relative, own route, own route or vehicle) or a kind of
behaviour uses; given elsewhere they are refused."""


def _refuse_unused(f: _Fields, placement: str, behaviour: str) -> None:
    groups = {
        "relative": (placement == "relative", "with the relative placement (no 'route' or "
                                              "'vehicle')"),
        "route": (placement == "route", "with 'route'"),
        "own": (placement != "relative", "with 'route' or 'vehicle'"),
        "inserted": (placement != "vehicle", "when we insert it (a taken-over vehicle keeps "
                                             "its own speed)"),
        "scripted": (behaviour != "nominal", "with behaviour waypoints, cut_in or recorded"),
        "waypoints": (behaviour == "waypoints", "with behaviour waypoints"),
        "nominal": (behaviour in ("nominal", "recorded"), "with behaviour nominal or recorded "
                                                          "(SUMO drives it, or its design run)"),
    }
    for group, keys in _ONLY_WITH.items():
        used, where = groups[group]
        for key in keys:
            if f.has(key) and not used:
                f.refuse(f.where(key), f"only used {where}; remove it")
    for key in ("waypoints", "cut_in"):
        if f.has(key) and behaviour != key:
            f.refuse(f.where(key), f"only used with behaviour: {key}, but behaviour is "
                                   f"{behaviour}; remove it")


def _adversary(f: _Fields | None) -> AdversaryConfig | None:
    if f is None:
        return None
    d = AdversaryConfig()
    behaviour = f.text("behaviour", d.behaviour, ADVERSARY_BEHAVIOURS)
    route = f.texts("route") or ()
    if f.has("route") and not route:
        f.fail(f.where("route"), "a non-empty list of edge ids")
    vehicle = f.text("vehicle") if f.has("vehicle") else None
    f.raw("vehicle")
    if route and vehicle is not None:
        f.fail(f.path, "at most one of 'route' or 'vehicle'")
    placement = "route" if route else "vehicle" if vehicle is not None else "relative"
    _refuse_unused(f, placement, behaviour)
    wait = f.number("wait_for_gap", -1.0, lambda v: v > 0, "a number of seconds > 0")
    adversary = AdversaryConfig(
        lane_offset=f.integer("lane_offset", d.lane_offset, -4, 4),
        gap=f.number("gap", d.gap),
        route=route,
        lane=f.integer("lane", d.lane, 0, 9),
        depart_pos=f.non_negative("depart_pos", d.depart_pos),
        vehicle=vehicle,
        depart=f.non_negative("depart", -1.0) if f.has("depart") else None,
        speed=f.non_negative("speed", d.speed),
        behaviour=behaviour,
        lane_changes=f.text("lane_changes", d.lane_changes, LANE_CHANGE_POLICIES),
        waypoint_frame=f.text("waypoint_frame", d.waypoint_frame, WAYPOINT_FRAMES),
        waypoints=_waypoints(f),
        cut_in=_cut_in(f.sub("cut_in")),
        follow_leader=f.boolean("follow_leader", behaviour != "recorded"),
        wait_for_gap=wait if wait > 0 else None,
    )
    if behaviour == "cut_in" and placement != "relative":
        f.refuse(f.where("behaviour"), "cut_in moves into the victim's lane from beside it: "
                                       "only with the relative placement (lane_offset, gap); "
                                       "use waypoints with 'route' or 'vehicle'")
    if behaviour == "cut_in" and placement == "relative" and adversary.lane_offset == 0 \
            and not (adversary.cut_in is not None and adversary.cut_in.keep_lane):
        f.refuse(f.where("lane_offset"), "0 with behaviour cut_in: it starts in the victim's "
                                         "lane, so there is nothing to cut into; choose a lane "
                                         "beside it")
    if behaviour == "cut_in" and adversary.cut_in is None:
        adversary = dataclasses.replace(adversary, cut_in=CutIn())
    if behaviour == "waypoints" and not adversary.waypoints:
        f.fail(f.where("waypoints"), "waypoints when behaviour is 'waypoints'")
    f.finish()
    return adversary


def _predictor(f: _Fields | None) -> PredictorConfig:
    if f is None:
        return PredictorConfig()
    predictor = PredictorConfig(
        name=f.text("name", "cv"),
        checkpoint=f.file_path("checkpoint") if f.has("checkpoint") else None,
        defense=_defense(f.sub("defense")),
    )
    f.raw("checkpoint")
    f.finish()
    return predictor


_DEFENSE_ONLY = {"degree": ("input_smoothing",), "copies": ("randomized_smoothing",),
                 "radius": ("randomized_smoothing",), "reducer": ("randomized_smoothing",),
                 "seed": ("randomized_smoothing", "detector_fallback"),
                 "score": ("detector_fallback",), "fpr": ("detector_fallback",)}
"""Defence keys and the defence types that use them."""


def _defense(f: _Fields | None) -> DefenseSettings:
    if f is None:
        return DefenseSettings()
    d = DefenseSettings()
    kind = f.text("type", d.type, DEFENSE_TYPES)
    for key, types in _DEFENSE_ONLY.items():
        if f.has(key) and kind not in types:
            f.refuse(f.where(key), f"only used with type: {' or '.join(types)}, but type is "
                                   f"{kind}; remove it")
    defense = DefenseSettings(
        type=kind,
        degree=f.integer("degree", d.degree, 1, 4),
        copies=f.integer("copies", d.copies, 1, 256),
        radius=f.positive("radius", d.radius),
        reducer=f.text("reducer", d.reducer, DEFENSE_REDUCERS),
        seed=f.integer("seed", d.seed, 0, 2**31 - 1),
        score=f.text("score", d.score, DEFENSE_SCORES),
        fpr=f.number("fpr", d.fpr, lambda v: 0.001 <= v <= 0.5, "a share in [0.001, 0.5]"),
    )
    f.finish()
    return defense


def _points(f: _Fields, key: str) -> tuple[tuple[float, float], ...]:
    value = f.raw(key)
    if value is None:
        return ()
    ok = isinstance(value, list) and len(value) >= 1 and all(
        isinstance(p, list) and len(p) == 2
        and all(isinstance(c, int | float) and not isinstance(c, bool) and math.isfinite(c)
                for c in p)
        for p in value
    )
    if not ok:
        f.fail(f.where(key), "a list of [s, d] pairs of finite numbers (metres)")
    return tuple((float(s), float(d)) for s, d in value)


_ATTACK_ONLY = {"start": "online", "ticks": "online", "tick_objective": "online",
                "tick_temperature": "online", "time": "replay"}
"""Attack keys that only one mode uses."""


def _attack(f: _Fields | None) -> AttackSettings:
    if f is None:
        return AttackSettings()
    d = AttackSettings()
    kind = f.text("type", d.type, ATTACK_TYPES)
    if kind == "none":
        extra = sorted(k for k in map(str, f.data) if k != "type" and f.data[k] is not None)
        if extra:
            f.refuse(f.where(extra[0]), "only used with an attack.type (ta4tp, noise, "
                                        "oracle); remove it or set a type")
        f.finish()
        return d
    mode = f.text("mode", d.mode, ATTACK_MODES)
    for key, only in _ATTACK_ONLY.items():
        if f.has(key) and mode != only:
            f.refuse(f.where(key), f"only used with mode: {only}, but mode is {mode}; remove it")
    if mode == "replay" and kind != "ta4tp":
        f.refuse(f.where("mode"), f"replay designs a TA4TP window; type {kind} runs online "
                                  "(every tick, the same schedule as ta4tp online)")
    target = f.text("target", None, ATTACK_TARGETS)
    attack = AttackSettings(
        type=kind, mode=mode, target=target,
        start=f.non_negative("start", d.start),
        time=f.non_negative("time", d.time),
        iterations=f.integer("iterations", -1, 1, 100000) if f.has("iterations") else None,
        ticks=f.integer("ticks", -1, 2, 20) if f.has("ticks") else None,
        tick_objective=f.text("tick_objective", d.tick_objective, TICK_OBJECTIVES),
        tick_temperature=f.positive("tick_temperature", d.tick_temperature),
        tau=f.non_negative("tau", d.tau),
        radius=f.positive("radius", d.radius),
        sigma=f.positive("sigma", d.sigma),
        optimizer=f.text("optimizer", d.optimizer, ATTACK_OPTIMIZERS),
        lateral=f.number("lateral", d.lateral),
        ahead=f.number("ahead", d.ahead),
        decel=f.positive("decel", d.decel),
        points=_points(f, "points"),
        noise_radius=f.non_negative("noise_radius", d.noise_radius),
        knows_defense=f.boolean("knows_defense", d.knows_defense),
        keep_lane=f.boolean("keep_lane", d.keep_lane),
        max_curvature=f.number("max_curvature", -1.0, lambda v: 0.01 <= v <= 10.0,
                               "a number in [0.01, 10] 1/m") if f.has("max_curvature") else None,
    )
    if target == "explicit" and not attack.points:
        f.fail(f.where("points"), "the predicted [s, d] points when target is explicit")
    if target != "explicit" and attack.points:
        f.refuse(f.where("points"), f"only used with target: explicit, but target is {target}")
    for key, used in (("lateral", "phantom_cut_in"), ("ahead", "phantom_cut_in"),
                      ("decel", "phantom_stop")):
        if f.has(key) and target != used:
            f.refuse(f.where(key), f"only used with target: {used}, but target is {target}")
    if f.has("tick_temperature") and attack.tick_objective != "soft_min":
        f.refuse(f.where("tick_temperature"), "only used with tick_objective: soft_min, but "
                                              f"it is {attack.tick_objective}")
    f.finish()
    return attack


def _metrics(f: _Fields) -> tuple[str, ...] | None:
    names = f.texts("metrics")
    if names is None:
        return None
    if not names:
        f.fail("metrics", f"at least one name of sim.metrics.METRIC_NAMES "
                          f"({', '.join(METRIC_NAMES)}), got []")
    for i, name in enumerate(names):
        if name not in METRIC_NAMES:
            f.fail(f"metrics[{i}]", f"one of {', '.join(METRIC_NAMES)}, got {name!r}")
        if name in names[:i]:
            f.fail(f"metrics[{i}]", f"each name once, but {name!r} is also "
                                    f"metrics[{names.index(name)}]")
    return names


def _output(f: _Fields | None) -> OutputConfig:
    if f is None:
        return OutputConfig()
    d = OutputConfig()
    out_dir = f.raw("dir")
    if out_dir is not None and not isinstance(out_dir, str):
        f.fail(f.where("dir"), f"a directory path, got {out_dir!r}")
    output = OutputConfig(dir=Path(out_dir) if out_dir else d.dir,
                          record=f.boolean("record", d.record))
    f.finish()
    return output


def _read_yaml(path: Path) -> Any:
    """The scenario file's data, or a :class:`ScenarioError` naming why it cannot be read."""
    if path.is_dir():
        raise ScenarioError(f"{path}: is a folder; expected a scenario YAML file (the shipped "
                            "ones are scenarios/*.yaml)")
    if not path.is_file():
        raise ScenarioError(f"{path}: scenario file does not exist")
    size = path.stat().st_size
    if size > MAX_FILE_BYTES:
        raise ScenarioError(f"{path}: {size / 2**20:.1f} MiB; a scenario file is at most "
                            f"{MAX_FILE_BYTES // 2**20} MiB (long data such as traffic belongs "
                            "in the SUMO route or additional files it names)")
    try:
        data = yaml.load(path.read_text(encoding="utf-8"), Loader=YAML_LOADER)
    except UnicodeDecodeError as err:
        raise ScenarioError(f"{path}: not UTF-8 text (byte {err.start}: {err.reason}); save "
                            "the scenario as UTF-8") from None
    except OSError as err:
        raise ScenarioError(f"{path}: cannot read the scenario file ({err.strerror})") from None
    except yaml.YAMLError as err:
        raise ScenarioError(f"{path}: malformed YAML: {err}") from None
    return data


def load_scenario(path: str | Path, overrides: Mapping[str, Any] | None = None) -> Scenario:
    """Read and validate one scenario YAML.

    Args:
        path: the scenario file.
        overrides: dotted field path -> value set into the file's data before it is
            validated (e.g. ``{"attack.iterations": 5, "demand.scale": 2}``; a sweep's axes);
            missing mappings on the way are created.

    Raises:
        ScenarioError: naming the file, the field path and what was expected.
    """
    path = Path(path)
    data = _read_yaml(path)
    for dotted, value in (overrides or {}).items():
        data = _overridden(data, dotted, value, path)
    top = _Fields(data, "", path)
    network = top.sub("network")
    if network is None:
        top.fail("network", "a mapping with 'grid', 'net_file' or 'sumocfg' (required)")
    victim = top.sub("victim")
    if victim is None:
        top.fail("victim", "a mapping with 'route' or 'vehicle' (required)")
    name = top.text("name", path.stem)
    if top.has("name") and (not PLAIN_NAME.fullmatch(name) or name in (".", "..")):
        top.fail("name", f"a plain file name (letters, digits, '-', '_', '.'; not '.' or '..'; "
                         f"it names the output folder <out>/<name>-seed<seed>), got {name!r}")
    network_config = _network(network)
    scene = network_config.scene
    scene_begin = scene.begin if scene is not None and scene.begin is not None else 0.0
    begin = top.non_negative("begin", max(scene_begin, 0.0))
    scenario = Scenario(
        name=name,
        file=path,
        begin=begin,
        seed=top.integer("seed", 0, 0, 2**31 - 1),
        duration=top.positive("duration", 60.0),
        step_length=top.number("step_length", 0.1, lambda v: 0.01 <= v <= 0.5,
                               "a number in [0.01, 0.5] seconds"),
        network=network_config,
        demand=_demand(top.sub("demand")),
        victim=_victim(victim),
        adversary=_adversary(top.sub("adversary")),
        predictor=_predictor(top.sub("predictor")),
        attack=_attack(top.sub("attack")),
        metrics=_metrics(top),
        output=_output(top.sub("output")),
    )
    if abs(0.5 / scenario.step_length - round(0.5 / scenario.step_length)) > 1e-9:
        top.fail("step_length", "a divisor of the 0.5 s prediction period (e.g. 0.1, 0.05, 0.25)")
    top.finish()
    return _resolve_departs(scenario, top)


def _overridden(data: Any, dotted: str, value: Any, path: Path) -> dict:
    """A deep copy of the file's ``data`` with the field at ``dotted`` set to ``value``."""
    if not isinstance(data, dict):
        raise ScenarioError(f"{path}: expected a mapping at the top level, "
                            f"got {type(data).__name__}")
    data = copy.deepcopy(data)
    keys = dotted.split(".")
    if not all(keys):
        raise ScenarioError(f"{path}: override {dotted!r}: expected a dotted field path such as "
                            "'attack.iterations'")
    here = data
    for depth, key in enumerate(keys[:-1]):
        child = here.get(key)
        if child is None:
            child = here[key] = {}
        if not isinstance(child, dict):
            raise ScenarioError(f"{path}: override {dotted!r}: field "
                                f"'{'.'.join(keys[:depth + 1])}' is not a mapping")
        here = child
    here[keys[-1]] = value
    return data


def _resolve_departs(scenario: Scenario, top: _Fields) -> Scenario:
    """The victim departs at ``begin`` unless told otherwise; no depart before ``begin``;
    the adversary is not the victim; an attack has an adversary it can drive."""
    victim = scenario.victim
    adversary = scenario.adversary
    if scenario.attack.active:
        if adversary is None:
            top.fail("adversary", f"an adversary for attack.type {scenario.attack.type} "
                                  "(the vehicle that drives the perturbed path)")
        if not adversary.scripted:
            top.refuse("adversary.behaviour", f"nominal, but attack.type {scenario.attack.type} "
                                              "needs a path we drive: waypoints, cut_in or "
                                              "recorded (SUMO's drive of it, scripted; the "
                                              "attack perturbs it)")
        if adversary.follow_leader:
            top.refuse("adversary.follow_leader", "true, but an attack needs the script's own "
                                                  "timing (its states are the victim's "
                                                  "observations at the ticks): set it false")
    if adversary is not None and adversary.vehicle is not None \
            and adversary.vehicle == (victim.vehicle or "victim"):
        top.fail("adversary.vehicle", f"another vehicle than the victim, got "
                                      f"{adversary.vehicle!r}")
    if victim.depart is None:
        victim = dataclasses.replace(victim, depart=scenario.begin)
    departs = {"victim.depart": victim.depart}
    if scenario.adversary is not None and scenario.adversary.depart is not None:
        departs["adversary.depart"] = scenario.adversary.depart
    for where, depart in departs.items():
        if depart < scenario.begin:
            top.fail(where, f"a time >= begin ({scenario.begin:g} s: SUMO starts there), "
                            f"got {depart:g}")
    return dataclasses.replace(scenario, victim=victim)
