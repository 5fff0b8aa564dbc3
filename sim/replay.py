"""The replay attack (``attack.mode: replay``): the paper's "design offline, execute online".

1. A design run drives the episode nominally up to the prediction tick at ``attack.time``
   s after the adversary's start and captures the victim's predictor input there
   (:class:`ReplayDesign`).
2. :func:`design_window` crafts the adversary's whole observed window (its last P states)
   against that input with :func:`attacks.ta4tp.ta4tp` (1 m of nominal, mu +/- sigma std
   of the predictor's training data widened to the nominal, K = ``attack.iterations``).
3. The episode runs again with the same seed (:class:`ReplayAttack`): the adversary drives
   nominal + Delta over the window. Before the window the victim observes what it did in the
   design run (the adversary's 10 Hz motion bends toward the window between its last two
   nominal ticks: C1). At ``attack.time`` the victim's own prediction is compared with the
   target: J as designed and J as the victim saw it (the scene moves once the victim reacts
   to the perturbed states) are both reported.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass

import numpy as np
import torch

from attacks.constraints import WIDEN, build_constraints
from attacks.feasibility import check_trajectories
from attacks.objective import exponential_weights, weighted_distance
from attacks.ta4tp import AttackConfig, AttackProblem, ta4tp
from predictors.base import Predictor
from sim.adversary import Adversary
from sim.attack_sets import LaneCorridor, lane_corridor, lane_half_width, state_radius
from sim.attacker import TickView, tick_target
from sim.scenario import AttackSettings


@dataclass(frozen=True)
class Capture:
    """The victim's predictor input at the attack tick of the design run.

    Attributes:
        time: s of simulation time of the tick.
        history: ``(1, A, P, 2)`` float32 m, the victim's input (the adversary included).
        mask: ``(1, A, P)`` bool.
        agent: the adversary's index in it.
        nominal: ``(P, 2)`` float64 m, the adversary's observed (nominal) window.
        target: ``(F, 2)`` m, the tick's target.
        radius: ``(P,)`` m, each state's radius (:func:`sim.attacker.state_radius`).
        lane: the adversary's lane around the window (``attack.keep_lane``), or None.
    """

    time: float
    history: torch.Tensor
    mask: torch.Tensor
    agent: int
    nominal: np.ndarray
    target: np.ndarray
    radius: np.ndarray
    lane: LaneCorridor | None = None


@dataclass(frozen=True)
class Design:
    """The crafted window: ``perturbed (P, 2)`` m at the ``times (P,)`` s of its ticks, J (m)
    as designed, unattacked, the iterations and the wall seconds of the crafting."""

    capture: Capture
    times: np.ndarray
    perturbed: np.ndarray
    J: float
    J_unattacked: float
    iterations: int
    seconds: float


class ReplayDesign:
    """Design run policy: drives nothing, captures the input at the attack tick."""

    name = "replay-design"
    entities = None
    seconds = 0.0

    def __init__(self, config: AttackSettings, predictor: Predictor, adversary: Adversary,
                 victim_id: str, adversary_id: str, band: dict[str, tuple[float, float]]
                 ) -> None:
        self.config, self.predictor, self.adversary = config, predictor, adversary
        self.victim_id, self.adversary_id = victim_id, adversary_id
        self.band = band
        self.first_tick: float | None = None
        """s: the adversary's first tick (the execution run re-grids its script there)."""
        self.attack_time: float | None = None
        self.lane_offset = 0.0
        self.gridded = False
        self.capture: Capture | None = None

    @property
    def finished(self) -> bool:
        return self.capture is not None

    def begin(self, now: float) -> None:
        self.attack_time = now + self.config.time

    def tick(self, view: TickView) -> None:
        if self.attack_time is None or self.capture is not None:
            return None
        if not self.gridded:  # as the execution run does: the script's waypoints on the ticks
            here = view.state.xy[view.state.index(self.adversary_id)]
            self.lane_offset = float(view.victim_path.to_frame(here)[0, 1])
            self.adversary.rebase(view.state.time)
            self.gridded, self.first_tick = True, view.state.time
        if view.state.time < self.attack_time - 1e-6:
            return None
        agents = tuple(view.agents) + ((self.adversary_id,) if self.adversary_id
                                       not in view.agents else ())
        history, mask, ids = view.history.build(self.victim_id, agents)
        agent = ids.index(self.adversary_id)
        if not bool(mask[0, agent].all()):
            raise ValueError(f"attack.time: the adversary has not been observed for its whole "
                             f"window of {self.predictor.P} ticks at {view.state.time:g} s")
        nominal = view.history.positions(self.adversary_id, self.predictor.P)
        target = tick_target(self.config, view, self.adversary, self.victim_id,
                             self.lane_offset, view.state.time, self.predictor.F)
        P, dt = self.predictor.P, self.predictor.dt
        first = view.state.time - (P - 1) * dt
        radius = state_radius(self.adversary, first, P, dt, self.config.radius,
                              self.config.max_curvature)
        lane = None
        if self.config.keep_lane:
            width = float(view.state.width[view.state.index(self.adversary_id)])
            lane = lane_corridor(self.adversary, first, P, dt,
                                 lane_half_width(view.lane_width, width))
        self.capture = Capture(view.state.time, history, mask, agent, nominal, target, radius,
                               lane)
        return None

    def summary(self) -> None:
        return None


def design_problem(capture: Capture, predictor: Predictor, band: dict,
                   config: AttackSettings, seed: int) -> AttackProblem:
    """TA4TP's problem of the window of ``capture``: its states within their radii of the
    nominal, the training data's bands widened to the nominal window, the tick's target."""
    constraints = build_constraints(
        torch.as_tensor(capture.nominal[None]), predictor.dt, band, radius=config.radius,
        state_radius=capture.radius[None],
        corridor=None if capture.lane is None else capture.lane.constraint())
    return AttackProblem(
        history=capture.history, mask=capture.mask, agent=torch.tensor([capture.agent]),
        target=torch.as_tensor(capture.target[None]),
        weights=torch.as_tensor(exponential_weights(predictor.F)), constraints=constraints,
        seeds=np.array([seed]))


def design_window(capture: Capture, predictor: Predictor, band: dict, config: AttackSettings,
                  seed: int) -> Design:
    """Craft the window of ``capture`` (the paper's TA4TP on one case)."""
    started = time.perf_counter()
    problem = design_problem(capture, predictor, band, config, seed)
    result = ta4tp(predictor, problem, AttackConfig(k_max=config.k_max, tau=config.tau,
                                                       optimizer=config.optimizer))
    with torch.no_grad():
        clean = predictor.predict_agent(capture.history, capture.mask,
                                        torch.tensor([capture.agent])).double()
    unattacked = float(weighted_distance(clean, problem.target, problem.weights)[0])
    times = capture.time - predictor.dt * np.arange(predictor.P - 1, -1, -1)
    return Design(capture, times, result.perturbed[0], float(result.J[0]), unattacked,
                  int(result.iterations[0]), time.perf_counter() - started)


class ReplayAttack:
    """Execution run policy: at the first tick, the window's waypoints become nominal +
    Delta; at the attack tick, J as the victim saw it is measured."""

    name = "ta4tp"
    entities: dict[str, np.ndarray] | None = None
    finished = False

    def __init__(self, design: Design, config: AttackSettings, predictor: Predictor,
                 adversary: Adversary, victim_id: str, adversary_id: str, band: dict) -> None:
        self.design, self.config, self.predictor = design, config, predictor
        self.adversary, self.victim_id, self.adversary_id = adversary, victim_id, adversary_id
        self.band = band
        self.seconds = design.seconds
        self.planted = False
        self.values: dict[str, float] | None = None

    def begin(self, now: float) -> None:
        return None

    def tick(self, view: TickView) -> dict[str, float] | None:
        self.entities = None
        now = view.state.time
        if not self.planted:
            self.adversary.rebase(now)  # the design run's first tick: the window is after it
            dt = self.predictor.dt
            # the script to its end and past the window, the window planted in it
            xy = self.adversary.nominal_after(now, until=self.design.times[-1])
            index = np.rint((self.design.times - now) / dt).astype(int) - 1
            xy[index] = self.design.perturbed
            self.adversary.replace_waypoints(1, xy)
            self.planted = True
        if abs(now - self.design.capture.time) > 1e-6:
            return None
        seen = view.prediction
        target = torch.as_tensor(self.design.capture.target[None])
        weights = torch.as_tensor(exponential_weights(self.predictor.F))
        J_seen = math.nan if seen is None else float(weighted_distance(
            torch.as_tensor(seen[None]), target, weights)[0])
        observed = view.history.positions(self.adversary_id, self.predictor.P)
        q = tuple(self.band)
        capture = self.design.capture
        constraints = build_constraints(torch.as_tensor(capture.nominal[None]),
                                        self.predictor.dt, self.band, radius=self.config.radius)
        lane = {} if capture.lane is None else capture.lane.check_args(self.design.times)
        report = check_trajectories(
            capture.nominal[None], observed[None], self.predictor.dt,
            capture.radius[None], constraints.quantities, constraints.kin_lo.numpy(),
            constraints.kin_hi.numpy(), band={k: self.band[k] for k in q}, widen=WIDEN, **lane)
        self.values = {"attack_J": J_seen, "attack_J_designed": self.design.J,
                       "attack_J_unattacked": self.design.J_unattacked,
                       "attack_feasible": float(bool(report.passed[0])),
                       "attack_shift": float(np.linalg.norm(
                           observed - self.design.capture.nominal, axis=1).max())}
        self.entities = {"target": self.design.capture.target, "history": observed}
        if seen is not None:
            self.entities["prediction"] = seen
        return dict(self.values)

    def summary(self) -> dict:
        values = self.values or {}
        return {"type": "ta4tp", "mode": "replay", "target": self.config.target,
                "attack_time": self.design.capture.time, "iterations": self.design.iterations,
                "J_designed": self.design.J, "J_seen": values.get("attack_J"),
                "J_unattacked": self.design.J_unattacked,
                "feasible": values.get("attack_feasible"),
                "max_shift": values.get("attack_shift")}
