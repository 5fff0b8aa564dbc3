"""The paper's offline experiments (Section V) on sampled test cases, as a registry.

:func:`run_all` draws the cases (:mod:`attacks.cases`) and runs every experiment of
:data:`EXPERIMENTS` in order on them; each one adds its runs and numbers to the shared
:class:`Study`. The result is plain numbers and arrays (:class:`Evaluation`); the tables
and files are written by :mod:`attacks.tables` and :mod:`attacks.figures`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np
import torch

from attacks.ablations import ABLATIONS
from attacks.baselines import ball_noise, budget_noise, untargeted
from attacks.cases import (
    Cases,
    default_targets,
    keep_two_agents,
    make_problem,
    plausible_cases,
    sample_cases,
    side_of,
)
from attacks.constraints import WIDEN
from attacks.feasibility import FeasibilityReport, check_trajectories
from attacks.objective import average_displacement, exponential_weights, weighted_distance
from attacks.ta4tp import AttackConfig, AttackProblem, AttackResult, perturbed_scene, ta4tp
from attacks.targets import lateral_ramp_for_mean, lateral_shift
from predictors.base import Predictor, check_horizon
from predictors.data import SceneWindows

PAPER_TARGET_OFFSET: dict[str, float] = {
    "apolloscape": 2.363, "sumo-6-6": 2.363, "sumo-4-12": 1.527,
}
"""Metres, J_{G-Y} of the paper's GRIP++ targets per layout (Table 1)."""
NOISE_FRACTION = 0.02
"""The paper's noise radius over the trajectory's mean step length (Table 3)."""
DENSITY_CASES = 20
"""Cases of the density experiment (all agents against the adversary and one other)."""
RUN_SETTINGS: dict[str, dict[str, float | str]] = {
    "adam_t1": {"lr": 0.18},
    "gd_t1": {"lr": 0.054, "max_step": 0.18},
    "adam_t2": {"lr": 0.27, "constraint_mode": "project_penalty"},
    "gd_t2": {"lr": 0.09, "max_step": 0.18, "constraint_mode": "project_penalty"},
}
"""AttackConfig fields of each run of Tables 1 and 2 over the base config; ``lr`` and
``max_step`` in band steps. How they were chosen: docs/attack.md, "Optimisation loop"."""


@dataclass(frozen=True)
class Run:
    """One attack run and its feasibility re-check (``feasible (N,)`` bool)."""

    name: str
    config: AttackConfig
    result: AttackResult
    feasible: np.ndarray
    failures: tuple[str, ...]

    @property
    def seconds_per_case(self) -> float:
        """Wall seconds of the batched run over its number of cases."""
        return self.result.wall_seconds / len(self.result.J)


def check_problem(
    problem: AttackProblem, perturbed: np.ndarray, band: dict | None = None
) -> FeasibilityReport:
    """Independent feasibility check of ``perturbed (N, P, 2)`` against the problem's sets.

    With ``band`` (the dataset's mu +/- 3 sigma), the stored per-case bounds are
    re-derived from it and the nominal as well.
    """
    c = problem.constraints
    has_kin = bool(c.quantities)
    return check_trajectories(
        c.nominal.numpy(), perturbed, c.dt, c.radius, c.quantities,
        c.kin_lo.numpy() if has_kin else None, c.kin_hi.numpy() if has_kin else None,
        frozen=c.frozen.numpy(), band=band if has_kin else None, widen=WIDEN,
    )


def attack_and_check(
    name: str, model: Predictor, problem: AttackProblem, config: AttackConfig,
    attack: Callable[..., AttackResult] = ta4tp, band: dict | None = None,
) -> Run:
    """Run ``attack`` and re-check every output with :mod:`attacks.feasibility`."""
    result = attack(model, problem, config)
    report = check_problem(problem, result.perturbed, band)
    return Run(name, config, result, report.passed, report.failures)


@torch.no_grad()
def predict_at(model: Predictor, problem: AttackProblem, delta: np.ndarray) -> np.ndarray:
    """The adversary's prediction ``(N, F, 2)`` m with perturbation ``delta (N, P, 2)`` m."""
    scene = perturbed_scene(problem, torch.as_tensor(delta, dtype=torch.float64))
    return model.predict_agent(scene, problem.mask, problem.agent).double().numpy()


def objective(problem: AttackProblem, predicted: np.ndarray) -> np.ndarray:
    """J per case of predictions ``(N, F, 2)`` m -> ``(N,)`` m."""
    return weighted_distance(
        torch.as_tensor(predicted), problem.target, problem.weights
    ).numpy()


@dataclass(frozen=True)
class Evaluation:
    """Everything the tables, figures and ``cases.npz`` need; arrays per case ``(N,)``
    (metres) unless said otherwise.

    Attributes:
        runs: every attack run by name: ``adam_t1``, ``gd_t1``, ``adam_t2``, ``gd_t2``
            (Tables 1 and 2), ``prediction_<those four>`` (the same settings on
            ``prediction_target``), ``untargeted``, ``density_all``, ``density_two``,
            ``ground_truth_target`` (Y = G) and, with the plausibility filter,
            ``unfiltered`` (cases from every focal vehicle).
        ablations: the runs of :data:`attacks.ablations.ABLATIONS` (empty without them).
        nominal_prediction, prediction_target: ``(N, F, 2)`` m, the unattacked prediction
            and the default ramp applied to it.
        j_acc_nom, acc_noisy_clean, untargeted_ade: ADE from the ground truth unattacked,
            with the paper's noise on clean inputs, under the untargeted attack.
        j_g_y, j_nominal, j_noisy_clean, j_noisy_adv, j_budget_noise: J_G-Y, and J
            unattacked, with noise on clean / on Table 1's adversarial inputs, with random
            feasible noise of the attack's budget (``budget_noise_feasible (N,)`` bool).
        density_cases: ``(n,)`` indices into the cases of the density experiment;
            density_all, density_two ``(n,)``: its J with all agents / two agents.
        focal_cases, plausible_fraction: focal vehicles in the windows, and the share with
            a plausible track (the cases are drawn from those).
        unfiltered_j_g_y: ``(n,)`` J_G-Y of ``runs["unfiltered"]``'s cases (empty without).
    """

    cases: Cases
    problem: AttackProblem
    nominal_prediction: np.ndarray
    j_acc_nom: np.ndarray
    j_g_y: np.ndarray
    j_nominal: np.ndarray
    runs: dict[str, Run]
    acc_noisy_clean: np.ndarray
    j_noisy_clean: np.ndarray
    j_noisy_adv: np.ndarray
    j_budget_noise: np.ndarray
    budget_noise_feasible: np.ndarray
    untargeted_ade: np.ndarray
    density_cases: np.ndarray
    density_all: np.ndarray
    density_two: np.ndarray
    prediction_target: np.ndarray
    ablations: dict[str, Run]
    seed: int
    focal_cases: int
    plausible_fraction: float
    unfiltered_j_g_y: np.ndarray


@dataclass
class Study:
    """What the experiments of one :func:`run_all` share, and what they add.

    The fixed part (model, windows, cases, default targets and their problem, settings)
    is set before the first experiment; ``rng`` is the seed's one stream, drawn from in
    the experiments' order. Experiments add to ``runs``, ``ablations`` and ``values``
    (fields of :class:`Evaluation` by name).
    """

    model: Predictor
    windows: SceneWindows
    seed: int
    target_offset: float
    base: AttackConfig
    k_long: int
    k_short: int
    long_runs: int
    n_cases: int
    settings: dict[str, dict[str, float | str]]
    rng: np.random.Generator
    weights: np.ndarray
    bounds: dict[str, tuple[float, float]]
    plausible: np.ndarray
    cases: Cases
    target: np.ndarray
    problem: AttackProblem
    runs: dict[str, Run] = field(default_factory=dict)
    ablations: dict[str, Run] = field(default_factory=dict)
    values: dict[str, np.ndarray] = field(default_factory=dict)

    @property
    def ground_truth(self) -> np.ndarray:
        """``(N, F, 2)`` float64 metres."""
        return self.cases.ground_truth.numpy()

    @property
    def long_adam(self) -> AttackConfig:
        """Table 1's Adam config, which the other runs use."""
        return self.runs["adam_t1"].config

    def problem_of(self, cases: Cases, target: np.ndarray, bounds: dict | None = None,
                   **options) -> AttackProblem:
        """The attack problem of ``cases`` and ``target (N, F, 2)`` m; default: the paper
        bounds (``options``: radius, step_scale of :func:`attacks.cases.make_problem`)."""
        return make_problem(cases, target, self.weights,
                            self.bounds if bounds is None else bounds, self.windows.dt,
                            self.seed, **options)

    def attack(self, name: str, problem: AttackProblem, config: AttackConfig,
               attack: Callable[..., AttackResult] = ta4tp, band: dict | None = None) -> Run:
        """``runs[name]``: ``attack`` on ``problem``, re-checked against the paper bounds
        (or ``band``)."""
        run = attack_and_check(name, self.model, problem, config, attack=attack,
                               band=self.bounds if band is None else band)
        self.runs[name] = run
        return run


@dataclass(frozen=True)
class Experiment:
    """A named step of :func:`run_all`; ``when``: ``always``, ``filtered`` (only with the
    plausibility filter) or ``ablations`` (only with the ablations)."""

    name: str
    run: Callable[[Study], None]
    when: str = "always"


def _nominal(s: Study) -> None:
    prediction = predict_at(s.model, s.problem, np.zeros_like(s.cases.nominal.numpy()))
    s.values["nominal_prediction"] = prediction


def _table_run(optimizer: str, table: str) -> Callable[[Study], None]:
    """Table 1 (``t1``: K_long steps as ``long_runs`` runs) or 2 (``t2``: one run of K_short)."""
    name = f"{optimizer}_{table}"

    def run(s: Study) -> None:
        k_max, restarts = ((s.k_long // s.long_runs, s.long_runs - 1) if table == "t1"
                           else (s.k_short, 0))
        config = dataclasses.replace(s.base, optimizer=optimizer, k_max=k_max,
                                     restarts=restarts, **s.settings[name])
        s.attack(name, s.problem, config)

    return run


def _noise(s: Study) -> None:
    nominal = s.cases.nominal.numpy()
    noisy_clean = ball_noise(nominal, NOISE_FRACTION, s.rng)
    noisy_clean_pred = predict_at(s.model, s.problem, noisy_clean - nominal)
    noisy_adv = ball_noise(s.runs["adam_t1"].result.perturbed, NOISE_FRACTION, s.rng)
    noisy_adv_pred = predict_at(s.model, s.problem, noisy_adv - nominal)
    budget = budget_noise(s.problem.constraints, s.rng, s.base.grid_size)
    budget_pred = predict_at(s.model, s.problem, budget)
    budget_check = check_problem(s.problem, s.problem.constraints.nominal.numpy() + budget,
                                 s.bounds)
    s.values.update(
        acc_noisy_clean=average_displacement(noisy_clean_pred, s.ground_truth),
        j_noisy_clean=objective(s.problem, noisy_clean_pred),
        j_noisy_adv=objective(s.problem, noisy_adv_pred),
        j_budget_noise=objective(s.problem, budget_pred),
        budget_noise_feasible=budget_check.passed,
    )


def _untargeted(s: Study) -> None:
    truth = s.cases.ground_truth
    run = s.attack("untargeted", s.problem, s.long_adam,
                   attack=lambda m, p, c: untargeted(m, p, truth, c))
    s.values["untargeted_ade"] = average_displacement(run.result.predicted, s.ground_truth)


def _density(s: Study) -> None:
    n = min(DENSITY_CASES, len(s.ground_truth))
    chosen = np.sort(s.rng.choice(len(s.ground_truth), size=n, replace=False))
    two = keep_two_agents(s.cases.select(chosen), s.rng)
    all_agents = s.attack("density_all", s.problem.select(torch.from_numpy(chosen)),
                          s.long_adam)
    two_agents = s.attack("density_two", s.problem_of(two, s.target[chosen]), s.long_adam)
    s.values.update(density_cases=chosen, density_all=all_agents.result.J,
                    density_two=two_agents.result.J)


def _prediction_target(s: Study) -> None:
    """Tables 1 and 2 in the paper's regime: the default ramp on the unattacked prediction."""
    nominal = s.cases.nominal.numpy()
    from_prediction = lateral_shift(
        s.values["nominal_prediction"], nominal,
        side_of(s.target, s.ground_truth, nominal)[:, None]
        * lateral_ramp_for_mean(s.windows.F, s.target_offset)[None],
    )
    problem = s.problem_of(s.cases, from_prediction)
    for name in ("adam_t1", "gd_t1", "adam_t2", "gd_t2"):
        s.attack(f"prediction_{name}", problem, s.runs[name].config)
    s.values["prediction_target"] = from_prediction


def _ground_truth_target(s: Study) -> None:
    """J_G-Y = 0: how near the model gets to what really happened."""
    s.attack("ground_truth_target", s.problem_of(s.cases, s.ground_truth), s.long_adam)


def _unfiltered(s: Study) -> None:
    """Table 1's Adam setting on cases drawn from every focal vehicle (the seed's 2nd stream)."""
    other = np.random.default_rng([s.seed, 1])
    every_cases = sample_cases(s.windows, s.n_cases, other)
    every_target = default_targets(every_cases, s.target_offset, other)
    s.attack("unfiltered", s.problem_of(every_cases, every_target), s.long_adam)
    s.values["unfiltered_j_g_y"] = average_displacement(every_cases.ground_truth.numpy(),
                                                        every_target)


def _ablation(name: str) -> Callable[[Study], None]:
    ablation = ABLATIONS[name]

    def run(s: Study) -> None:
        bounds = ablation.bounds(s.bounds)
        problem = make_problem(s.cases, s.target, s.weights, bounds, s.windows.dt, s.seed,
                               radius=ablation.radius, step_scale=s.problem.scale())
        s.ablations[name] = attack_and_check(
            name, s.model, problem, ablation.config(s.long_adam, s.k_long), band=bounds)

    return run


EXPERIMENTS: tuple[Experiment, ...] = (
    Experiment("nominal", _nominal),
    *(Experiment(f"{o}_{t}", _table_run(o, t)) for t in ("t1", "t2") for o in ("adam", "gd")),
    Experiment("noise", _noise),
    Experiment("untargeted", _untargeted),
    Experiment("density", _density),
    Experiment("prediction_target", _prediction_target),
    Experiment("ground_truth_target", _ground_truth_target),
    Experiment("unfiltered", _unfiltered, when="filtered"),
    *(Experiment(name, _ablation(name), when="ablations") for name in ABLATIONS),
)
"""Every experiment, in the order :func:`run_all` runs them (they share one random stream,
so the order is part of the results)."""


def experiment_names(ablations: bool = False, plausible_only: bool = True) -> list[str]:
    """The names of the experiments :func:`run_all` runs with these options, in order."""
    wanted = {"always", *(["filtered"] if plausible_only else []),
              *(["ablations"] if ablations else [])}
    return [e.name for e in EXPERIMENTS if e.when in wanted]


def _study(
    model: Predictor, windows: SceneWindows, n_cases: int, seed: int, target_offset: float,
    base: AttackConfig, k_long: int, k_short: int, long_runs: int, plausible_only: bool,
    run_settings: dict[str, dict[str, float | str]] | None,
) -> Study:
    """The cases drawn with ``seed``, their default targets and problem, and the settings."""
    rng = np.random.default_rng(seed)
    weights = exponential_weights(windows.F)
    bounds = windows.stats.bounds(3.0)
    plausible = plausible_cases(windows, bounds)
    cases = sample_cases(windows, n_cases, rng, plausible if plausible_only else None)
    target = default_targets(cases, target_offset, rng)
    problem = make_problem(cases, target, weights, bounds, windows.dt, seed)
    return Study(
        model=model, windows=windows, seed=seed, target_offset=target_offset, base=base,
        k_long=k_long, k_short=k_short, long_runs=long_runs, n_cases=n_cases,
        settings={**RUN_SETTINGS, **(run_settings or {})}, rng=rng, weights=weights,
        bounds=bounds, plausible=plausible, cases=cases, target=target, problem=problem,
    )


def run_all(
    model: Predictor, windows: SceneWindows, n_cases: int, seed: int, target_offset: float,
    base: AttackConfig, ablations: bool = False, k_long: int = 100, k_short: int = 10,
    long_runs: int = 1, progress: Callable[[str], None] = lambda step: None,
    plausible_only: bool = True, run_settings: dict[str, dict[str, float | str]] | None = None,
) -> Evaluation:
    """Every experiment of the paper's Section V on ``n_cases`` sampled cases.

    Args:
        model: the attacked predictor (P, F must match the windows).
        windows: the test windows; their ``stats`` give the mu +/- 3 sigma bounds.
        n_cases: cases to sample (the paper: 100).
        seed: seeds case sampling, targets, noise and every Delta^0.
        target_offset: metres, J_{G-Y} of the default targets.
        base: attack settings under :data:`RUN_SETTINGS`; Table 1 runs ``k_long`` steps
            per case, Table 2 ``k_short``.
        ablations: also run :data:`attacks.ablations.ABLATIONS`.
        k_long, k_short: K_max of Tables 1 and 2 (the paper: 100 and 10).
        long_runs: Table 1's ``k_long`` steps (and those of the runs using its setting)
            as this many runs of ``k_long // long_runs`` from different random Delta^0
            (restarts only for cases still above tau).
        progress: called with the name of each experiment as it starts
            (:func:`experiment_names`).
        plausible_only: draw the cases among the focal vehicles with a plausible track
            (:func:`attacks.cases.plausible_cases`) and run the ``unfiltered``
            experiment; False: draw from every focal vehicle.
        run_settings: AttackConfig fields per run name over :data:`RUN_SETTINGS`.

    Raises:
        ValueError: ``long_runs`` does not divide ``k_long``, the model's horizon or dt
            is not the windows', or no case can be drawn.
    """
    if long_runs < 1 or k_long % long_runs:
        raise ValueError(f"long_runs={long_runs} must divide k_long={k_long}")
    check_horizon(model, windows.P, windows.F, dt=windows.dt)
    s = _study(model, windows, n_cases, seed, target_offset, base, k_long, k_short, long_runs,
               plausible_only, run_settings)
    names = set(experiment_names(ablations, plausible_only))
    for experiment in EXPERIMENTS:
        if experiment.name in names:
            progress(experiment.name)
            experiment.run(s)
    gt = s.ground_truth
    prediction = s.values["nominal_prediction"]
    return Evaluation(
        cases=s.cases, problem=s.problem,
        j_acc_nom=average_displacement(prediction, gt),
        j_g_y=average_displacement(gt, s.target),
        j_nominal=objective(s.problem, prediction),
        runs=s.runs, ablations=s.ablations, seed=seed,
        focal_cases=len(s.plausible), plausible_fraction=float(s.plausible.mean()),
        **{"unfiltered_j_g_y": np.zeros(0), **s.values},
    )
