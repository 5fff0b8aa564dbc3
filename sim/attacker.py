"""The closed-loop attack: TA4TP (or its random-noise baseline) against the victim's predictor.

The adversary's behaviour is one policy, called at every 2 Hz prediction tick with what it
may know (:class:`TickView`): :class:`Unperturbed` (SUMO's or the scripted path as planned)
or :class:`OnlineAttack` (``attack.type`` ``ta4tp`` or ``noise``, ``attack.mode: online``).

Online attack, at tick k (the adversary has just been observed at state k):

- the states up to k are driven: frozen (their set C_n is one point);
- the free states are the next H ticks' (``attack.ticks``, default the predictor's P);
- the scene is the victim's own predictor input (:meth:`AgentHistory.build` with the
  agents the victim fed its predictor this tick), the other agents' positions at the
  coming ticks forecast at constant velocity (their forecast error is logged the tick
  after);
- the objective is the weighted mean over the H coming ticks of TA4TP's J of the
  prediction the victim would make there (:class:`attacks.horizon.SlidingWindows`), or
  their soft minimum (``attack.tick_objective``); K iterations per tick
  (``attack.iterations``), warm-started from the previous tick's plan;
- the constraints are the paper's: ``radius`` m of the nominal (the script as planned),
  and speed, longitudinal/lateral acceleration and jerk inside mu +/- sigma std of the
  predictor's training data, widened once per episode to contain what the nominal does
  over the attack; every window of P states that the victim will observe must satisfy
  them (the optimisation spans all of them). A plan is driven only if its last offset can
  then fade back to the nominal inside the sets (:func:`return_offsets`): the receding
  horizon's terminal condition, the nominal being inside the sets for good. TA4TP starts
  from the last plan, its last offset held (:func:`held_start`); a plan that cannot return
  is shortened toward the fallback (:data:`BACKOFF_SCALES`), the rest of the last plan
  driven and of its return, then the nominal (:func:`continuation`); a tick without one
  drives the fallback, which was checked, return included, when it was planned: every
  state driven stays inside the sets, however the sets shrink later (a nominal coming to a
  stop).

The perturbed states become the adversary's waypoints (:meth:`Adversary.replace_waypoints`,
C1 across the replan), so the victim observes exactly the states the check approved.
"""

from __future__ import annotations

import json
import math
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import NamedTuple

import numpy as np
import torch

from attacks.baselines import ball_noise
from attacks.constraints import WIDEN, Constraints, build_constraints, is_feasible
from attacks.feasibility import check_trajectories, numpy_kinematics
from attacks.horizon import SlidingWindows, ticks_objective, tiled_weights
from attacks.objective import exponential_weights, weighted_distance
from attacks.projection import project
from attacks.seeding import derive_seed
from attacks.ta4tp import AttackConfig, AttackProblem, minimise
from predictors.base import Predictor
from predictors.kinematics import QUANTITIES
from sim.adversary import Adversary, smoothstep
from sim.attack_sets import LaneCorridor, lane_corridor, lane_half_width, state_radius
from sim.history import AgentHistory
from sim.path import PathFrame
from sim.scenario import WAYPOINT_DT, AttackSettings
from sim.state import SUMO_LANE_WIDTH, WorldState
from sim.victim_models import band_stats

TICK_DECAY = 0.7
"""Weight of each later tick's J relative to the one before in the online objective: tick h
weighs ``TICK_DECAY ** h`` (why: docs/attack.md, "In the closed loop")."""
CUT_IN_TIME = 1.5
"""s the phantom cut-in's target takes to move sideways into the victim's lane."""
RETURN_TICKS = 4
"""Ticks over which a plan's last offset must be able to fade to none (a smoothstep)."""
TERMINAL_TICKS = 3
"""Ticks of no offset after the return (jerk spans 4 states: after 3 of them every
constraint involves nominal states only, inside the sets by construction)."""
EXTENSION = RETURN_TICKS + TERMINAL_TICKS
"""Ticks a plan is checked (and driven) beyond its horizon: its return to the nominal."""
BACKOFF_SCALES = (1.0, 0.5, 0.25, 0.125, 0.0625)
"""Fractions of a move from the fallback tried, largest first, when the move itself is
not permissible: the noise baseline's random draw (:meth:`OnlineAttack._noise`), and a
TA4TP plan whose last offset cannot return (:meth:`OnlineAttack._returnable`)."""


def return_offsets(last: np.ndarray) -> np.ndarray:
    """``(EXTENSION, 2)`` m: the offset ``last (2,)`` m from the nominal faded to none over
    :data:`RETURN_TICKS` ticks (a smoothstep: no jump in speed), then none for
    :data:`TERMINAL_TICKS` ticks: the receding horizon's terminal condition is that a plan
    followed by these offsets is inside the sets. A hold of the last offset instead is not
    enough: behind a nominal that brakes to a stop the sets shrink to its position, and a
    held offset of 0.45 m left a Berlin adversary (Doerpfeldstrasse, 12.8 m/s to a stop)
    no feasible continuation; 6 of its 26 observed windows failed the check."""
    fade = 1.0 - smoothstep(np.arange(1, RETURN_TICKS + 1) / RETURN_TICKS)
    return np.vstack([fade[:, None] * np.asarray(last, dtype=float)[None],
                      np.zeros((TERMINAL_TICKS, 2))])


@dataclass(frozen=True)
class TickView:
    """What the adversary may know at one prediction tick.

    Attributes:
        state: the tick's snapshot.
        history: the victim's observation history (this tick pushed).
        agents: the agents the victim fed its predictor this tick (besides itself).
        victim_path: the victim's path ahead (the frame of the targets).
        prediction: the victim's prediction of the adversary this tick, ``(F, 2)`` m, or
            None when the victim did not predict it.
        lane_width: m, the width of the adversary's lane.
        replaced: the predictor's own prediction of the adversary, ``(F, 2)`` m, where the
            victim's was put in place from outside (the target oracle), else None.
    """

    state: WorldState
    history: AgentHistory
    agents: tuple[str, ...]
    victim_path: PathFrame
    prediction: np.ndarray | None
    lane_width: float = SUMO_LANE_WIDTH
    replaced: np.ndarray | None = None


class Unperturbed:
    """The adversary drives as configured (SUMO's driving or its script): nothing to do."""

    name = "none"
    entities: dict[str, np.ndarray] | None = None
    seconds = 0.0
    finished = False

    def begin(self, now: float) -> None:
        return None

    def tick(self, view: TickView) -> dict[str, float] | None:
        return None

    def summary(self) -> dict | None:
        return None


def training_band(predictor_card: Path | None, P: int, F: int,
                  sigma: float) -> dict[str, tuple[float, float]]:
    """mu +/- ``sigma`` std of the predictor's training data (its model card's own statistics,
    else the shipped ones of its ``data``), or of the simulation's own data of that layout
    (``sumo-P-F``) for a predictor without either (:func:`sim.victim_models.band_stats`).

    Raises:
        ValueError: no statistics for either.
    """
    found = band_stats(predictor_card, P, F)
    if found is None:
        named = json.loads(predictor_card.read_text()).get("data") if predictor_card else None
        raise ValueError(f"no kinematic statistics for the attack's bands: neither the "
                         f"predictor's model card nor its training data ({named!r}) nor "
                         f"sumo-{P}-{F} in predictors/stats/ has them")
    return found[0].bounds(sigma)


def widened_band(band: dict[str, tuple[float, float]], nominal: np.ndarray, dt: float
                 ) -> dict[str, tuple[float, float]]:
    """``band`` widened to contain the kinematics of ``nominal (T, 2)`` m (every quantity
    it defines), so that the unperturbed motion is always permissible."""
    values = numpy_kinematics(nominal[None], dt)
    out = {}
    for q in QUANTITIES:
        lo, hi = band[q]
        v = values[q]
        if v.size:
            lo, hi = min(lo, float(v.min()) - WIDEN), max(hi, float(v.max()) + WIDEN)
        out[q] = (lo, hi)
    return out


def target_future(kind: str, config: AttackSettings, path: PathFrame, reference: np.ndarray,
                  origin: np.ndarray, lane_offset: float, victim: tuple[float, float]
                  ) -> np.ndarray:
    """``(F, 2)`` world metres: the future the victim should predict for the adversary.

    Args:
        kind: ``phantom_cut_in``, ``masking``, ``phantom_stop`` or ``explicit``.
        config: the attack (``lateral``, ``ahead``, ``decel``, ``points``).
        path: the victim's path (its frame: s along, d left of its lane centre).
        reference: ``(F, 2)`` m, the adversary's nominal future after the tick.
        origin: ``(2,)`` m, the adversary's nominal position at the tick.
        lane_offset: m, the adversary's d at the attack's start (masking: its lane).
        victim: the victim's ``s`` (m, centre) on ``path`` and speed (m/s) at the tick.
    """
    sd = path.to_frame(reference)
    F = len(sd)
    times = np.arange(1, F + 1) * WAYPOINT_DT
    s0 = float(path.to_frame(origin)[0, 0])
    if kind == "phantom_cut_in":
        # the cut-in is complete when the adversary is `ahead` m in front of the victim
        lead = sd[:, 0] - (victim[0] + victim[1] * times)
        inside = np.flatnonzero(lead <= config.ahead)
        entry = times[inside[0]] if len(inside) else math.inf
        blend = smoothstep((times - entry + CUT_IN_TIME) / CUT_IN_TIME)
        sd[:, 1] += (config.lateral - sd[:, 1]) * blend
    elif kind == "masking":
        sd[:, 1] = lane_offset
    elif kind == "phantom_stop":
        speed = max((sd[0, 0] - s0) / WAYPOINT_DT, 0.0)
        t = np.minimum(times, speed / config.decel)
        sd[:, 0] = s0 + speed * t - 0.5 * config.decel * t**2
    else:
        points = np.asarray(config.points, dtype=float)
        sd = np.stack([s0 + points[:, 0], points[:, 1]], axis=1)
    return path.to_xy(sd)[0]


def tick_target(config: AttackSettings, view: TickView, adversary: Adversary, victim_id: str,
                lane_offset: float, at: float, F: int) -> np.ndarray:
    """``(F, 2)`` world metres: :func:`target_future` for the prediction at ``at`` s (this
    tick's time or a coming one's), from the adversary's nominal there and the victim driving
    on from this tick at its speed."""
    reference = adversary.nominal_at(at + WAYPOINT_DT * np.arange(1, F + 1))
    origin = adversary.nominal_at(np.array([at]))[0]
    me = view.state.index(victim_id)
    speed = float(view.state.speed[me])
    s_victim = float(view.victim_path.to_frame(view.state.xy[me])[0, 0]) \
        + speed * (at - view.state.time)
    return target_future(config.target, config, view.victim_path, reference, origin,
                         lane_offset, (s_victim, speed))


def distance_to_target(prediction: np.ndarray | torch.Tensor | None, target: np.ndarray) -> float:
    """TA4TP's J (m) of one prediction ``(F, 2)`` m against ``target (F, 2)`` m: the
    weighted distance with weights rising toward the last state (NaN without a
    prediction)."""
    if prediction is None:
        return math.nan
    weights = torch.as_tensor(exponential_weights(len(target)))
    batch = torch.as_tensor(np.asarray(prediction, dtype=float)[None])
    return float(weighted_distance(batch, torch.as_tensor(target[None]), weights)[0])


def _backed_off(start: np.ndarray, end: np.ndarray, scales: tuple[float, ...],
                returns: Callable[[np.ndarray], bool]) -> np.ndarray | None:
    """``start + scale (end - start)`` ``(L, 2)`` m for the first of ``scales`` at which it
    ``returns`` (inside the sets, its return to the nominal included: the terminal
    condition); None when at none."""
    for scale in scales:
        candidate = start + scale * (end - start)
        if returns(candidate):
            return candidate
    return None


def continuation(approved: np.ndarray | None, approved_time: float, now: float, dt: float,
                 nominal_future: np.ndarray) -> np.ndarray:
    """``(K, 2)`` m: the offsets from ``nominal_future (K, 2)`` m (the nominal at the K ticks
    after ``now`` s) of the plan ``approved (M, 2)`` m made at ``approved_time`` s (its states
    from the tick after that on, its return to the nominal included), from the next tick
    on: the rest of it, then none; all none without a plan (None). It was checked inside the
    sets when it was planned, and the states after it are the nominal's: it is inside them
    now, the warm start and the fallback of a receding horizon."""
    if approved is None:
        return np.zeros_like(nominal_future)
    used = round((now - approved_time) / dt)
    rest = approved[used:used + len(nominal_future)]
    offsets = np.zeros_like(nominal_future)
    offsets[:len(rest)] = rest - nominal_future[:len(rest)]
    return offsets


def held_start(warm: np.ndarray, planned: int) -> np.ndarray:
    """``(H, 2)`` m: TA4TP's starting point at a tick: the fallback ``warm (H, 2)`` m over the
    ``planned`` ticks the last plan still covers, its last offset there held after them (the
    plan's push goes on; the fallback's return to the nominal is only its certificate);
    ``warm`` itself when the last plan covers none (0)."""
    if planned <= 0:
        return warm.copy()
    return np.vstack([warm[:planned], np.repeat(warm[planned - 1:planned], len(warm) - planned,
                                                 axis=0)])


def constant_velocity_forecast(frames: np.ndarray, mask: np.ndarray, ticks: int) -> np.ndarray:
    """``(A, ticks, 2)`` m: each agent's next positions at its last observed velocity.

    Args:
        frames: ``(A, P, 2)`` m, the observed history (its last frame is now).
        mask: ``(A, P)`` bool.
        ticks: how many coming ticks.
    """
    last = frames[:, -1]
    step = np.where((mask[:, -1] & mask[:, -2])[:, None], frames[:, -1] - frames[:, -2], 0.0)
    return last[:, None] + step[:, None] * np.arange(1, ticks + 1)[None, :, None]


class _Scene(NamedTuple):
    """One tick's attack scene.

    Attributes:
        history: ``(1, A, L, 2)`` float32 m, the victim's input without its oldest frame,
            then H forecast frames (L = P - 1 + H).
        mask: ``(1, A, L)`` bool.
        ids: ``(A,)`` agent ids, the victim first.
        agent: the adversary's index.
        past: ``(P - 1, 2)`` float64 m, the adversary's driven states in the window.
        frames, frame_mask: the victim's input of this tick itself, ``(1, A, P, 2)`` float32
            m and ``(1, A, P)`` bool.
    """

    history: torch.Tensor
    mask: torch.Tensor
    ids: tuple[str, ...]
    agent: int
    past: np.ndarray
    frames: torch.Tensor
    frame_mask: torch.Tensor


@dataclass
class _TickRecord:
    """What one attack tick planned and saw (for the episode's aggregates)."""

    time: float
    target: np.ndarray
    values: dict[str, float]
    observed: np.ndarray


@dataclass
class OnlinePolicy:
    """What the policies acting from ``attack.start`` on (the online attack, the target
    oracle) share.

    Attributes:
        config: the scenario's attack.
        predictor: the victim's predictor (white box).
        adversary: the scripted adversary.
        victim_id, adversary_id: SUMO ids.
        start_time: s of simulation time from which the policy acts (``attack.start``
            after the adversary's start; None: not yet known).
        entities: the recording's ``world/attack/<name>`` strips of the last tick (None:
            none).
        seconds: wall seconds spent planning (never written to the run's files: they are
            deterministic).
    """

    config: AttackSettings
    predictor: Predictor
    adversary: Adversary
    victim_id: str
    adversary_id: str
    start_time: float | None = field(default=None, kw_only=True)
    entities: dict[str, np.ndarray] | None = field(default=None, kw_only=True)
    seconds: float = field(default=0.0, kw_only=True)

    finished = False

    def begin(self, now: float) -> None:
        """Fix the start: the first tick at or after ``attack.start`` s from now."""
        self.start_time = now + self.config.start

    def started(self, view: TickView) -> bool:
        """Whether the policy acts at this tick: its start has come and the adversary is on
        the road."""
        return self.start_time is not None and view.state.time >= self.start_time - 1e-6 \
            and view.state.has(self.adversary_id)

    def lane_offset(self, view: TickView) -> float:
        """m: the adversary's offset from the victim's path now (its lane at the start:
        ``masking`` keeps it there)."""
        me = view.state.index(self.adversary_id)
        return float(view.victim_path.to_frame(view.state.xy[me])[0, 1])


@dataclass
class OnlineAttack(OnlinePolicy):
    """The receding-horizon attack of one episode (module docstring); its first tick is the
    first one after ``start_time`` at which the adversary's whole window is observed.

    Attributes:
        kind: ``ta4tp`` or ``noise``.
        band: mu +/- sigma std of the training data per quantity (SI units).
        seed: the episode's seed (random starts and noise).
        end_time: s, the episode's end (the nominal's kinematics are taken up to there).
    """

    kind: str
    band: dict[str, tuple[float, float]]
    seed: int
    end_time: float
    records: list[_TickRecord] = field(default_factory=list)
    _approved: np.ndarray | None = None
    _approved_time: float = math.nan
    _bounds: dict[str, tuple[float, float]] | None = None
    _lane_offset: float = 0.0
    _half_width: float | None = None
    """m the states may be from the nominal path sideways (``attack.keep_lane``), or None."""
    _forecast: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def name(self) -> str:
        return self.kind

    @property
    def ticks(self) -> int:
        return self.config.ticks or self.predictor.P

    def tick(self, view: TickView) -> dict[str, float] | None:
        """Plan the next states at this tick; returns the tick's attack log (or None before
        the attack starts or while the adversary is not observed)."""
        now = view.state.time
        self.entities = None
        if not self.started(view):
            return None
        if self._bounds is None:
            self._first_tick(view)
        started = time.perf_counter()
        H, dt = self.ticks, self.predictor.dt
        # (H + EXTENSION, 2): the nominal at the plan's ticks, then at its return's
        nominal_future = self.adversary.nominal_at(now + dt * np.arange(1, H + EXTENSION + 1))
        scene = self._scene(view, nominal_future[:H])
        if scene is None:
            return None
        history, mask, ids, agent, past, _, _ = scene
        targets = np.stack([self._target(view, now + dt * j) for j in range(1, H + 1)])
        first = now - (len(past) - 1) * dt
        nominal = np.vstack([past, nominal_future])  # driven states, the plan's, its return's
        frozen = np.arange(len(nominal)) < len(past)
        constraints = self._constraints(first, nominal[:len(past) + H], frozen[:len(past) + H])
        extended = self._constraints(first, nominal, frozen)
        warm = continuation(self._approved, self._approved_time, now, dt, nominal_future)
        planned = 0 if self._approved is None \
            else max(H - round((now - self._approved_time) / dt), 0)
        initial = np.vstack([np.zeros_like(past), held_start(warm[:H], planned)])
        anchor = np.vstack([np.zeros_like(past), warm[:H]])

        def returns(d: np.ndarray) -> bool:
            """Whether ``d (L, 2)`` m can return to the nominal (the terminal condition)."""
            offsets = np.vstack([d, return_offsets(d[-1])])
            return bool(is_feasible(extended, torch.as_tensor(offsets[None]))[0])

        delta, planned_J, iterations = self._optimise(
            history, mask, agent, targets, constraints, initial, anchor, returns)
        fallback = delta is None
        if fallback:  # the warm start: checked, return included, when it was planned
            offsets = warm
        else:
            offsets = np.vstack([delta[len(past):], return_offsets(delta[-1])])
            self._approved, self._approved_time = nominal_future + offsets, now
        tail = self.adversary.nominal_after(now + (H + EXTENSION) * dt)  # the script on
        self.adversary.replace_waypoints(self.adversary.driven_waypoints(),
                                         np.vstack([nominal_future + offsets, tail]))
        self.seconds += time.perf_counter() - started
        values = self._measure(view, scene, self._target(view, now))
        values.update({
            "attack_J_planned": planned_J, "attack_iterations": float(iterations),
            "attack_fallback": float(fallback),
        })
        self._record(view, values)
        self._forecast = {vid: history[0, a, len(past)].numpy().astype(float)
                          for a, vid in enumerate(ids)}
        return values

    # -- the pieces of a tick -------------------------------------------------------------

    def _first_tick(self, view: TickView) -> None:
        """Put the script's waypoints on the ticks; fix the bands and the adversary's lane."""
        now = view.state.time
        self.adversary.rebase(now)
        P, dt = self.predictor.P, self.predictor.dt
        # on the victim's ticks (the states it observes), from the script's start on, to the
        # episode's end or shortly after the script's (past it the motion is uniform)
        end = min(self.end_time, self.adversary.nominal_end + (P + self.ticks) * dt)
        times = now + dt * np.arange(-(P - 1),
                                     math.ceil((end - now) / dt) + self.ticks + EXTENSION + 2)
        times = times[times >= self.adversary.nominal_start - 1e-9]
        self._bounds = widened_band(self.band, self.adversary.nominal_at(times), dt)
        self._lane_offset = self.lane_offset(view)
        me = view.state.index(self.adversary_id)
        if self.config.keep_lane:
            self._half_width = lane_half_width(view.lane_width, float(view.state.width[me]))

    def _scene(self, view: TickView, nominal_future: np.ndarray) -> _Scene | None:
        """The L-state scene: the victim's input of this tick without its oldest frame,
        then H frames forecast (the adversary at ``nominal_future (H, 2)`` m); None while
        the adversary's window is not fully observed."""
        agents = tuple(view.agents) + ((self.adversary_id,) if self.adversary_id
                                       not in view.agents else ())
        frames, mask, ids = view.history.build(self.victim_id, agents)
        agent = ids.index(self.adversary_id)
        observed = frames[0].double().numpy()[:, 1:]  # (A, P - 1, 2)
        seen = mask[0].numpy()[:, 1:]
        if not bool(mask[0, agent].all()):  # its whole window observed (P frames)
            return None
        # float64, as the constraints check them
        observed[agent] = view.history.positions(self.adversary_id, self.predictor.P - 1)
        future = constant_velocity_forecast(observed, seen, self.ticks)
        history = np.concatenate([observed, future], axis=1)
        full_mask = np.concatenate([seen, np.repeat(seen[:, -1:], self.ticks, axis=1)], axis=1)
        past = observed[agent]
        history[agent, len(past):] = nominal_future
        return _Scene(torch.as_tensor(history[None], dtype=torch.float32),
                      torch.as_tensor(full_mask[None]), ids, agent, past, frames, mask)

    def _constraints(self, first: float, nominal: np.ndarray, frozen: np.ndarray
                     ) -> Constraints:
        """The sets of the states at ``first`` s and the ticks after it: ``nominal (n, 2)``
        m (driven states, then the script's), ``frozen (n,)`` the driven ones; their radii,
        the bands and (``keep_lane``) the lane."""
        corridor = self._corridor(first, len(nominal))
        return build_constraints(
            torch.as_tensor(nominal[None]), self.predictor.dt, self._bounds,
            radius=self.config.radius, frozen=torch.as_tensor(frozen[None]), widen=False,
            state_radius=self._state_radius(first, len(nominal))[None],
            corridor=None if corridor is None else corridor.constraint())

    def _corridor(self, first: float, count: int) -> LaneCorridor | None:
        if self._half_width is None:
            return None
        return lane_corridor(self.adversary, first, count, self.predictor.dt, self._half_width)

    def _state_radius(self, first: float, count: int) -> np.ndarray:
        """``(count,)`` m: the radius of the states at ``first`` s and the ``count - 1``
        ticks after it (:func:`sim.attack_sets.state_radius`, from the nominal around them)."""
        return state_radius(self.adversary, first, count, self.predictor.dt,
                            self.config.radius, self.config.max_curvature)

    def _target(self, view: TickView, at: float) -> np.ndarray:
        return tick_target(self.config, view, self.adversary, self.victim_id,
                           self._lane_offset, at, self.predictor.F)

    def _optimise(self, history: torch.Tensor, mask: torch.Tensor, agent: int,
                  targets: np.ndarray, constraints: Constraints, initial: np.ndarray,
                  anchor: np.ndarray, returns: Callable[[np.ndarray], bool]):
        """The free states' perturbation ``(L, 2)`` m (None: nothing feasible, or nothing that
        ``returns`` to the nominal inside the sets, the terminal condition: not driven), the
        planned J (m, mean over the coming ticks) and the iterations run. TA4TP starts from
        ``initial (L, 2)`` m; a plan that does not return, and the noise's draw, are backed
        off toward ``anchor (L, 2)`` m, the fallback (:func:`continuation`)."""
        H, tick = self.ticks, len(self.records)
        weights = tiled_weights(exponential_weights(self.predictor.F), H, TICK_DECAY)
        problem = AttackProblem(
            history=history, mask=mask, agent=torch.tensor([agent]),
            target=torch.as_tensor(targets.reshape(1, -1, 2)),
            weights=torch.as_tensor(weights), constraints=constraints,
            seeds=np.array([derive_seed(self.seed, tick)]),
            initial=torch.as_tensor(initial[None]))
        model = SlidingWindows(self.predictor, H)
        objective = ticks_objective(self.config.tick_objective, problem.weights, H,
                                    self.config.tick_temperature)
        if self.kind == "noise":
            delta = self._noise(constraints, anchor, tick, returns)
            if delta is None:
                return None, math.nan, 0
            with torch.no_grad():
                scene = history.clone()
                scene[0, agent] = (constraints.nominal[0] + torch.as_tensor(delta)).float()
                predicted = model.predict_agent(scene, mask, torch.tensor([agent])).double()
            return delta, float(objective(predicted, problem.target.double())[0]), 0
        config = AttackConfig(k_max=self.config.k_max, tau=self.config.tau,
                                 optimizer=self.config.optimizer, init="random")
        target = problem.target.double()
        result = minimise(model, problem, lambda pred, index: objective(pred, target[index]),
                          config)
        J = float(result.J[0])
        iterations = int(result.iterations[0])
        if not math.isfinite(J):
            return None, math.nan, iterations
        driven = self._returnable(result.delta[0], anchor, returns)
        if driven is None:
            return None, J, iterations
        if driven is not result.delta[0]:  # backed off toward the fallback: its own J
            with torch.no_grad():
                scene = history.clone()
                scene[0, agent] = (constraints.nominal[0] + torch.as_tensor(driven)).float()
                predicted = model.predict_agent(scene, mask, torch.tensor([agent])).double()
            J = float(objective(predicted, target)[0])
        return driven, J, iterations

    @staticmethod
    def _returnable(delta: torch.Tensor, anchor: np.ndarray,
                    returns: Callable[[np.ndarray], bool]) -> torch.Tensor | np.ndarray | None:
        """The plan to drive of TA4TP's best ``delta (L, 2)`` m: itself if it ``returns`` to
        the nominal inside the sets (the terminal condition), else the largest of
        :data:`BACKOFF_SCALES` of its move from the fallback ``anchor (L, 2)`` m that does
        (a plan ending with momentum toward the edge of a shrinking set, behind a car that
        stops, is shortened rather than dropped); None when none does (the fallback is
        driven)."""
        if returns(np.asarray(delta, dtype=float)):
            return delta
        return _backed_off(anchor, np.asarray(delta, dtype=float), BACKOFF_SCALES[1:], returns)

    def _noise(self, constraints: Constraints, anchor: np.ndarray, tick: int,
               returns: Callable[[np.ndarray], bool]) -> np.ndarray | None:
        """A random perturbation ``(L, 2)`` m, or None when none is permissible: each state
        drawn once, uniform in its disk around the nominal, when it enters the plan (at the
        first attack tick every free state; later the one added at the end, the others kept
        as drawn); the draw is taken whole if it ``returns`` to the nominal inside the sets
        (the terminal condition), else the largest of :data:`BACKOFF_SCALES` of its move from
        the fallback ``anchor (L, 2)`` m that does, each projected (the paper's per-state line
        search) toward it. So the noise spends as much of its budget as the sets let it, as
        TA4TP does."""
        rng = np.random.default_rng([self.seed, tick])
        free = np.flatnonzero(~constraints.frozen[0].numpy())
        drawn = free if self._approved is None else free[-1:]
        limit = np.broadcast_to(np.asarray(constraints.limit(), dtype=float),
                                constraints.frozen.shape)[0]
        r = limit[drawn] * np.sqrt(rng.uniform(size=len(drawn)))
        phi = rng.uniform(0.0, 2 * math.pi, size=len(drawn))
        raw = anchor.copy()
        raw[drawn] = np.stack([r * np.cos(phi), r * np.sin(phi)], axis=1)
        start = torch.as_tensor(anchor[None])
        for scale in BACKOFF_SCALES:
            candidate = torch.as_tensor((anchor + scale * (raw - anchor))[None])
            delta, _ = project(constraints, start, candidate, grid_size=9)
            if returns(delta[0].numpy()):
                return delta[0].numpy()
        return None

    @torch.no_grad()
    def _measure(self, view: TickView, scene: _Scene, target: np.ndarray) -> dict[str, float]:
        """The tick's offline metrics: J as the victim saw it, without the attack, under the
        paper's noise, with only the victim and the adversary (all NaN at a tick the victim
        did not predict the adversary: there is no prediction of it to compare), the
        forecast's error and the independent feasibility check of the window the victim
        just observed."""
        def objective(prediction: np.ndarray | torch.Tensor | None) -> float:
            return distance_to_target(prediction, target)

        frames, mask, agent = scene.frames, scene.frame_mask, scene.agent
        P, dt = self.predictor.P, self.predictor.dt
        now = view.state.time
        nominal = self.adversary.nominal_at(now - dt * np.arange(P - 1, -1, -1))
        observed = view.history.positions(self.adversary_id, P)

        def predict(scene: torch.Tensor, scene_mask: torch.Tensor, index: int) -> np.ndarray:
            out = self.predictor.predict_agent(scene, scene_mask, torch.tensor([index]))
            return out[0].double().numpy()

        clean = frames.clone()
        clean[0, agent] = torch.as_tensor(nominal).float()
        unattacked = predict(clean, mask, agent)
        rng = np.random.default_rng([self.seed, len(self.records), 1])
        noisy = frames.clone()
        noisy[0, agent] = torch.as_tensor(
            ball_noise(observed[None], self.config.noise_radius, rng)[0]).float()
        two = frames[:, [0, agent]]
        q = tuple(self._bounds)
        low = np.array([[self._bounds[k][0] for k in q]])
        high = np.array([[self._bounds[k][1] for k in q]])
        first = now - (P - 1) * dt
        corridor = self._corridor(first, P)
        lane = {} if corridor is None else corridor.check_args(first + dt * np.arange(P))
        report = check_trajectories(nominal[None], observed[None], dt,
                                    self._state_radius(first, P)[None], q, low, high, **lane)
        errors = [float(np.linalg.norm(view.state.xy[view.state.index(vid)] - xy))
                  for vid, xy in self._forecast.items()
                  if vid != self.adversary_id and view.state.has(vid)]
        self.entities = {"target": target, "history": observed,
                         "unattacked": unattacked}
        if view.prediction is not None:
            self.entities["prediction"] = view.prediction
        seen = view.prediction is not None  # else what it "would have seen" is no one's
        return {
            "attack_J": objective(view.prediction),
            "attack_J_unattacked": objective(unattacked) if seen else math.nan,
            "attack_J_noisy": objective(predict(noisy, mask, agent)) if seen else math.nan,
            "attack_J_two_agents": objective(predict(two, mask[:, [0, agent]], 1))
            if seen else math.nan,
            "attack_feasible": float(bool(report.passed[0])),
            "attack_forecast_error": float(np.mean(errors)) if errors else math.nan,
            "attack_shift": float(np.linalg.norm(observed - nominal, axis=1).max()),
        }

    def _record(self, view: TickView, values: dict[str, float]) -> None:
        here = view.state.xy[view.state.index(self.adversary_id)].copy()
        self.records.append(_TickRecord(view.state.time, self.entities["target"],
                                        dict(values), here))

    # -- the episode's aggregates ---------------------------------------------------------

    def j_driven(self) -> list[float]:
        """Per attack tick, J_G-Y: what the adversary actually drove over the next F ticks
        (``G``) against that tick's target (NaN when the episode ended before)."""
        F, dt = self.predictor.F, self.predictor.dt
        if not self.records:
            return []
        first = self.records[0].time
        by_time = {round((r.time - first) / dt): r.observed for r in self.records}
        weights = exponential_weights(F)
        out = []
        for r in self.records:
            k = round((r.time - first) / dt)
            later = [by_time.get(k + m) for m in range(1, F + 1)]
            if any(x is None for x in later):
                out.append(math.nan)
                continue
            out.append(float((np.linalg.norm(np.array(later) - r.target, axis=1) * weights).sum()))
        return out

    def summary(self) -> dict:
        """Episode aggregates of the attack ticks: medians of what the victim's prediction
        would have been (J as seen, unattacked, under noise, with two agents) over the ticks
        it predicted the adversary, so that they compare; of the attacker's own planning
        (planned J, iterations, forecast error) over every tick."""
        seen = ("attack_J", "attack_J_unattacked", "attack_J_noisy", "attack_J_two_agents")
        planning = ("attack_J_planned", "attack_iterations", "attack_forecast_error")

        def median(values: list[float]) -> float | None:
            values = [v for v in values if math.isfinite(v)]
            return float(np.median(values)) if values else None

        predicted = [r for r in self.records if math.isfinite(r.values["attack_J"])]
        columns = {name: [r.values[name] for r in predicted] for name in seen}
        columns.update({name: [r.values[name] for r in self.records] for name in planning})
        out = {"type": self.kind, "mode": "online", "target": self.config.target,
               "start_time": self.start_time, "ticks": len(self.records),
               "horizon_ticks": self.ticks, "iterations_per_tick": self.config.k_max,
               "tick_objective": self.config.tick_objective,
               "tick_temperature": self.config.tick_temperature
               if self.config.tick_objective == "soft_min" else None}
        out.update({f"{name.removeprefix('attack_')}_median": median(values)
                    for name, values in columns.items()})
        out["J_G-Y_median"] = median(self.j_driven())
        out["J_min"] = min((r.values["attack_J"] for r in predicted), default=None)
        feasible = [r.values["attack_feasible"] for r in self.records]
        out["feasible_share"] = float(np.mean(feasible)) if feasible else None
        out["fallback_ticks"] = int(sum(r.values["attack_fallback"] for r in self.records))
        out["max_shift"] = max((r.values["attack_shift"] for r in self.records), default=None)
        out["ticks_seen"] = len(predicted)
        return out

    def before_reaction(self, reaction: float | None) -> dict:
        """J as seen at the last tick before the victim's ``reaction`` (s of simulation time
        of its first unsafe metric with the adversary involved; None: after every tick),
        and the medians of J as seen and without the attack over the ticks before it: what
        made it react, unmixed with the ticks after, when the scene has changed (a braking
        victim makes many targets easy)."""
        ticks = [r for r in self.records if reaction is None or r.time < reaction - 1e-9]
        predicted = [r for r in ticks if math.isfinite(r.values["attack_J"])]

        def median(name: str) -> float | None:
            values = [r.values[name] for r in predicted]
            return float(np.median(values)) if values else None

        last = ticks[-1].values["attack_J"] if ticks else math.nan
        return {"reaction_time": reaction, "ticks_before_reaction": len(ticks),
                "J_last_before_reaction": last if math.isfinite(last) else None,
                "J_median_before_reaction": median("attack_J"),
                "J_unattacked_median_before_reaction": median("attack_J_unattacked")}
