"""The paper's offline experiments (Section V) on sampled test cases.

A case is one focal vehicle of one test window; the other agents of its
window are context and stay unperturbed. :func:`run_all` runs every
experiment on one batch of cases and returns plain numbers and arrays; the
tables and files are written by :mod:`attacks.tables` and
:mod:`attacks.figures`.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from attacks.baselines import ball_noise, budget_noise, untargeted
from attacks.constraints import WIDEN, build_constraints
from attacks.feasibility import FeasibilityReport, check_trajectories
from attacks.objective import average_displacement, exponential_weights, weighted_distance
from attacks.ta4tp import AttackConfig, AttackProblem, AttackResult, perturbed_scene, ta4tp
from attacks.targets import heading, lateral_ramp_for_mean, lateral_shift
from predictors.base import Predictor, check_horizon
from predictors.data import SceneWindows
from predictors.kinematics import kinematics

# Mean target-to-ground-truth distance (J_{G-Y}, metres) of the paper's targets:
# 2.363 m for GRIP++ on Apolloscape, 1.527 m on nuScenes (Table 1).
PAPER_TARGET_OFFSET: dict[str, float] = {
    "apolloscape": 2.363, "sumo-6-6": 2.363, "sumo-4-12": 1.527,
}
NOISE_FRACTION = 0.02  # the paper's noise radius / mean step length
DENSITY_CASES = 20
# The "any history" ablation: a 20 m radius and no kinematic bound, 3 x the steps at 3 x
# the step size, which measures how close the model's output can get to the targets at all.
ANY_HISTORY_RADIUS = 20.0
# Settings of each run of Tables 1 and 2 on top of the base AttackConfig, chosen on the
# validation splits for both models (docs/attack.md): step size lr and GD's trust region
# max_step, both in units of each case's band step (attacks.constraints.band_step: 0.56 m
# on the Apolloscape validation split, so these are the 0.1 / 0.15 m Adam steps and GD's
# 0.03 and 0.05 m per unit gradient and 0.1 m limit tuned there; 0.49 m on its test split,
# whose lateral-jerk band is narrower, and 0.14 m on SUMO's tighter bands; plain
# GD's step grows with the stiff penalty of tight bands, Adam's steps are already about lr
# long), and the constraint mode. Ten steps need longer Adam steps to travel the ~1 m the
# perturbation may use, and every one of them must count: Table 2 projects every iterate
# and keeps the penalty as a barrier (project_penalty).
RUN_SETTINGS: dict[str, dict[str, float | str]] = {
    "adam_t1": {"lr": 0.18},
    "gd_t1": {"lr": 0.054, "max_step": 0.18},
    "adam_t2": {"lr": 0.27, "constraint_mode": "project_penalty"},
    "gd_t2": {"lr": 0.09, "max_step": 0.18, "constraint_mode": "project_penalty"},
}


@dataclass(frozen=True)
class Cases:
    """The sampled attack cases as tensors.

    Attributes:
        index: ``(N, 2)`` (window, agent) rows into the windows.
        history: ``(N, A, P, 2)`` float32 metres; mask ``(N, A, P)`` bool;
            agent ``(N,)`` long; ground_truth ``(N, F, 2)`` float64 metres; all in each
            window's local frame: world = ``origin (N, 2)`` float64 metres + local (the
            attack runs in the local frames; only what is written out is moved back).
        sources: ``(N,)`` file of each case's window; frames ``(N,)`` last observed frame id.
    """

    index: np.ndarray
    history: torch.Tensor
    mask: torch.Tensor
    agent: torch.Tensor
    ground_truth: torch.Tensor
    sources: tuple[str, ...]
    frames: np.ndarray
    origin: np.ndarray

    @property
    def nominal(self) -> torch.Tensor:
        """``(N, P, 2)`` float64 metres, the adversaries' observed states."""
        rows = torch.arange(self.history.shape[0])
        return self.history[rows, self.agent].double()


def plausible_cases(windows: SceneWindows, bounds: dict[str, tuple[float, float]]) -> np.ndarray:
    """``(M,)`` bool over ``windows.cases()``: the focal vehicle's whole track is plausible.

    Plausible: every kinematic quantity of its observed states followed by its
    ground-truth future (``(P + F, 2)`` metres) lies inside ``bounds`` (the
    dataset's mu +/- 3 sigma, SI units). The paper assumes the nominal
    satisfies C_n; tracks outside the band (a 13 m/s history followed by a
    2 m/s future, a 1.5 m zigzag) are tracking glitches, and a target built from
    a glitched future is not a trajectory any vehicle could be predicted to drive.
    """
    every = windows.cases()
    w, a = every[:, 0], every[:, 1]
    track = np.concatenate([windows.history[w, a], windows.future[w, a]], 1).astype(np.float64)
    values = kinematics(torch.from_numpy(track), windows.dt)
    inside = np.ones(len(every), dtype=bool)
    for q, (lo, hi) in bounds.items():
        v = values[q].numpy()
        inside &= ((v >= lo) & (v <= hi)).all(-1)
    return inside


def sample_cases(
    windows: SceneWindows, n: int, rng: np.random.Generator, allowed: np.ndarray | None = None
) -> Cases:
    """``n`` focal cases drawn without replacement (all of them if fewer).

    ``allowed`` ``(M,)`` bool over ``windows.cases()`` restricts the draw.
    """
    every = windows.cases()
    if allowed is not None:
        every = every[allowed]
    if len(every) == 0:
        raise ValueError("the windows have no focal vehicle to attack"
                         + ("" if allowed is None else " with a plausible track"))
    pick = np.sort(rng.choice(len(every), size=min(n, len(every)), replace=False))
    index = every[pick]
    w, a = index[:, 0], index[:, 1]
    A = max(int((windows.agent_type[w] > 0).sum(1).max()), int(a.max()) + 1)
    return Cases(
        index=index,
        history=torch.from_numpy(windows.history[w, :A].copy()),
        mask=torch.from_numpy(windows.history_mask[w, :A].copy()),
        agent=torch.from_numpy(a.copy()),
        ground_truth=torch.from_numpy(windows.future[w, a].astype(np.float64)),
        sources=tuple(windows.source[i] for i in w),
        frames=windows.frame[w],
        origin=windows.origin[w],
    )


def keep_two_agents(cases: Cases, rng: np.random.Generator) -> Cases:
    """Drop every agent but the adversary and one random other agent seen at the last frame."""
    mask = torch.zeros_like(cases.mask)
    rows = torch.arange(mask.shape[0])
    mask[rows, cases.agent] = cases.mask[rows, cases.agent]
    for b in range(mask.shape[0]):
        others = [
            i for i in np.flatnonzero(cases.mask[b, :, -1].numpy()) if i != int(cases.agent[b])
        ]
        if others:
            keep = int(rng.choice(others))
            mask[b, keep] = cases.mask[b, keep]
    history = torch.where(mask[..., None], cases.history, torch.zeros_like(cases.history))
    return dataclasses.replace(cases, history=history, mask=mask)


def default_targets(cases: Cases, mean_offset: float, rng: np.random.Generator) -> np.ndarray:
    """Ground truth shifted sideways by a linear ramp, side chosen at random per case.

    J_{G-Y} of every case equals ``mean_offset`` metres. ``(N, F, 2)`` float64.
    """
    gt = cases.ground_truth.numpy()
    side = rng.choice([-1.0, 1.0], size=(gt.shape[0], 1))
    offsets = side * lateral_ramp_for_mean(gt.shape[1], mean_offset)[None]
    return lateral_shift(gt, cases.nominal.numpy(), offsets)


def side_of(target: np.ndarray, reference: np.ndarray, history: np.ndarray) -> np.ndarray:
    """+1 where ``target`` lies left of ``reference`` (at the last state), else -1: ``(N,)``."""
    unit = heading(history)
    offset = target[:, -1] - reference[:, -1]
    return np.where(unit[:, 0] * offset[:, 1] - unit[:, 1] * offset[:, 0] >= 0, 1.0, -1.0)


def make_problem(
    cases: Cases, target: np.ndarray, weights: np.ndarray, bounds: dict | None,
    dt: float, seed: int, radius: float = 1.0, step_scale: torch.Tensor | None = None,
) -> AttackProblem:
    """The attack problem of ``cases`` (per-case seeds from ``seed`` and the case's rows);
    ``step_scale (N,)`` metres per step unit, None: the band step of its constraints."""
    constraints = build_constraints(cases.nominal, dt, bounds, radius=radius)
    seeds = seed * 1_000_003 + cases.index[:, 0] * 1_000 + cases.index[:, 1]
    return AttackProblem(
        history=cases.history, mask=cases.mask, agent=cases.agent,
        target=torch.as_tensor(target, dtype=torch.float64),
        weights=torch.as_tensor(weights, dtype=torch.float64),
        constraints=constraints, seeds=seeds, step_scale=step_scale,
    )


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
class Run:
    """One attack run and its feasibility re-check."""

    name: str
    config: AttackConfig
    result: AttackResult
    feasible: np.ndarray  # (N,) bool
    failures: tuple[str, ...]

    @property
    def seconds_per_case(self) -> float:
        return self.result.wall_seconds / len(self.result.J)


def attack_and_check(
    name: str, model: Predictor, problem: AttackProblem, config: AttackConfig,
    attack: Callable[..., AttackResult] = ta4tp, band: dict | None = None,
) -> Run:
    """Run ``attack`` and re-check every output with :mod:`attacks.feasibility`."""
    result = attack(model, problem, config)
    report = check_problem(problem, result.perturbed, band)
    return Run(name, config, result, report.passed, report.failures)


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


@dataclass(frozen=True)
class Evaluation:
    """Everything the tables, figures and ``cases.npz`` need."""

    cases: Cases
    problem: AttackProblem
    nominal_prediction: np.ndarray  # (N, F, 2)
    j_acc_nom: np.ndarray  # (N,) ADE of the nominal prediction
    j_g_y: np.ndarray  # (N,)
    j_nominal: np.ndarray  # (N,) J of the unattacked prediction
    runs: dict[str, Run]  # adam_t1, gd_t1, adam_t2, gd_t2; prediction_<those four>: the same
    # settings on prediction_target (the paper's regime: its J_acc_nom ~ 0 puts its
    # ground-truth targets a ramp away from its prediction); untargeted, density_all,
    # density_two, ground_truth_target (Y = G), (unfiltered)
    acc_noisy_clean: np.ndarray  # (N,) ADE with noise on clean inputs
    j_noisy_clean: np.ndarray  # (N,)
    j_noisy_adv: np.ndarray  # (N,) J after noise on the Table 1 adversarial inputs
    j_budget_noise: np.ndarray  # (N,) J of random feasible noise of the attack's budget
    budget_noise_feasible: np.ndarray  # (N,) bool
    untargeted_ade: np.ndarray  # (N,) ADE from ground truth under the untargeted attack
    density_cases: np.ndarray  # (n,) indices into the cases of the density experiment
    density_all: np.ndarray  # (n,) J, all agents
    density_two: np.ndarray  # (n,) J, adversary + one agent
    prediction_target: np.ndarray  # (N, F, 2) the same ramp applied to the nominal prediction
    ablations: dict[str, Run]
    seed: int
    focal_cases: int  # focal vehicles in the windows
    plausible_fraction: float  # of them with a plausible track (the cases are drawn from these)
    unfiltered_j_g_y: np.ndarray  # (n,) J_G-Y of runs["unfiltered"]'s cases (empty without it)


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
        base: attack settings (``tau``, step size, ...); Adam and GD each run
            with ``k_max = k_long`` (Table 1, the paper: 100) and ``k_short``
            (Table 2, the paper: 10). Runs are named ``<optimizer>_t1`` / ``_t2``.
        long_runs: the k_long steps of Table 1 (and of the density, untargeted
            and ablation runs) are split into this many runs of k_long //
            long_runs steps from different random Delta^0 (restarts only for
            cases still above tau); 1 = one run of k_long steps.
        ablations: also run Table 1's Adam setting without kinematic limits,
            with any history at all (20 m radius, no kinematic limit, 3 x the
            steps at 3 x the step size: how near the model's output gets to
            the targets),
            without lateral limits, with 10 x the steps per run, with the
            projection of Algorithm 1 on every step instead of the penalty
            (toward the previous iterate, and the paper's literal toward the
            nominal; both as 4 runs of k_long / 4 steps with per-case Adam, the
            best projected setting), projected on every step with the penalty
            kept as a barrier (Table 2's mode), as 4 runs of k_long / 4 steps, in the
            smooth basis, with Algorithm 1's plain random Delta^0, with one
            Adam second moment per case, and with Adam's betas 0.9/0.999.
        progress: called with the name of each step as it starts.
        plausible_only: draw the cases among the focal vehicles with a
            plausible track (:func:`plausible_cases`), and run Table 1's Adam
            setting once more on cases drawn from every focal vehicle
            (``Evaluation.unfiltered``); False: draw from every focal vehicle.
        run_settings: AttackConfig fields per run name (``adam_t1``, ``gd_t1``,
            ``adam_t2``, ``gd_t2``); default :data:`RUN_SETTINGS`. The same four
            settings run once more on targets built from the unattacked
            prediction (``prediction_<name>``); the other runs use Table 1's
            Adam setting, among them ``ground_truth_target``: the ground truth
            itself as the target (J_G-Y = 0), how near the attack gets the
            model to what really happened.
    """
    check_horizon(model, windows.P, windows.F, dt=windows.dt)
    rng = np.random.default_rng(seed)
    weights = exponential_weights(windows.F)
    bounds = windows.stats.bounds(3.0)
    plausible = plausible_cases(windows, bounds)
    cases = sample_cases(windows, n_cases, rng, plausible if plausible_only else None)
    target = default_targets(cases, target_offset, rng)
    problem = make_problem(cases, target, weights, bounds, windows.dt, seed)
    zero = np.zeros_like(cases.nominal.numpy())
    progress("nominal")
    nominal_prediction = predict_at(model, problem, zero)
    gt = cases.ground_truth.numpy()
    runs: dict[str, Run] = {}
    if long_runs < 1 or k_long % long_runs:
        raise ValueError(f"long_runs={long_runs} must divide k_long={k_long}")
    settings = {"t1": (k_long // long_runs, long_runs - 1), "t2": (k_short, 0)}
    settings_of = {**RUN_SETTINGS, **(run_settings or {})}
    for table, (k_max, restarts) in settings.items():
        for optimizer in ("adam", "gd"):
            name = f"{optimizer}_{table}"
            progress(name)
            config = dataclasses.replace(base, optimizer=optimizer, k_max=k_max,
                                         restarts=restarts, **settings_of[name])
            runs[name] = attack_and_check(name, model, problem, config, band=bounds)
    adv = runs["adam_t1"]
    progress("noise")
    noisy_clean = ball_noise(cases.nominal.numpy(), NOISE_FRACTION, rng)
    noisy_clean_pred = predict_at(model, problem, noisy_clean - cases.nominal.numpy())
    noisy_adv = ball_noise(adv.result.perturbed, NOISE_FRACTION, rng)
    noisy_adv_pred = predict_at(model, problem, noisy_adv - cases.nominal.numpy())
    budget = budget_noise(problem.constraints, rng, base.grid_size)
    budget_pred = predict_at(model, problem, budget)
    budget_check = check_problem(problem, problem.constraints.nominal.numpy() + budget, bounds)
    progress("untargeted")
    long_adam = runs["adam_t1"].config
    runs["untargeted"] = attack_and_check(
        "untargeted", model, problem, long_adam,
        attack=lambda m, p, c: untargeted(m, p, cases.ground_truth, c), band=bounds,
    )
    untargeted_ade = average_displacement(runs["untargeted"].result.predicted, gt)
    progress("density")
    n = min(DENSITY_CASES, len(gt))
    chosen = np.sort(rng.choice(len(gt), size=n, replace=False))
    sub = dataclasses.replace(
        cases, index=cases.index[chosen], history=cases.history[chosen],
        mask=cases.mask[chosen], agent=cases.agent[chosen],
        ground_truth=cases.ground_truth[chosen],
        sources=tuple(cases.sources[i] for i in chosen), frames=cases.frames[chosen],
        origin=cases.origin[chosen],
    )
    two = keep_two_agents(sub, rng)
    runs["density_all"] = attack_and_check(
        "density_all", model, problem.select(torch.from_numpy(chosen)), long_adam, band=bounds
    )
    two_problem = make_problem(two, target[chosen], weights, bounds, windows.dt, seed)
    runs["density_two"] = attack_and_check(
        "density_two", model, two_problem, long_adam, band=bounds
    )
    progress("prediction_target")
    from_prediction = lateral_shift(
        nominal_prediction, cases.nominal.numpy(),
        side_of(target, gt, cases.nominal.numpy())[:, None]
        * lateral_ramp_for_mean(windows.F, target_offset)[None],
    )
    prediction_problem = make_problem(cases, from_prediction, weights, bounds, windows.dt, seed)
    for name in ("adam_t1", "gd_t1", "adam_t2", "gd_t2"):  # Tables 1 and 2 in the paper's regime
        runs[f"prediction_{name}"] = attack_and_check(
            f"prediction_{name}", model, prediction_problem, runs[name].config, band=bounds
        )
    progress("ground_truth_target")  # J_G-Y = 0: how near the model gets to what happened
    truth_problem = make_problem(cases, gt, weights, bounds, windows.dt, seed)
    runs["ground_truth_target"] = attack_and_check(
        "ground_truth_target", model, truth_problem, long_adam, band=bounds
    )
    unfiltered_j_g_y = np.zeros(0)
    if plausible_only:
        progress("unfiltered")
        other = np.random.default_rng([seed, 1])
        every_cases = sample_cases(windows, n_cases, other)
        every_target = default_targets(every_cases, target_offset, other)
        every_problem = make_problem(every_cases, every_target, weights, bounds, windows.dt, seed)
        runs["unfiltered"] = attack_and_check("unfiltered", model, every_problem, long_adam,
                                              band=bounds)
        unfiltered_j_g_y = average_displacement(every_cases.ground_truth.numpy(), every_target)
    ablation_runs: dict[str, Run] = {}
    if ablations:
        quarter = max(k_long // 4, 1)
        projected = dataclasses.replace(  # the previous default: Algorithm 1's projection
            long_adam, constraint_mode="project", adam_scale="case", k_max=quarter, restarts=3)
        variants = {
            "no_kinematic_limits": (None, long_adam),
            "any_history": (None, dataclasses.replace(long_adam, k_max=3 * long_adam.k_max,
                                                      lr=3 * long_adam.lr)),
            "no_lateral_limits": (
                {q: v for q, v in bounds.items() if not q.startswith("lat")}, long_adam
            ),
            "k_x10": (bounds, dataclasses.replace(long_adam, k_max=10 * long_adam.k_max)),
            "projection_every_step": (bounds, projected),
            "projection_toward_nominal": (bounds, dataclasses.replace(projected,
                                                                      anchor="nominal")),
            "project_penalty": (bounds, dataclasses.replace(long_adam,
                                                            constraint_mode="project_penalty")),
            "four_runs": (bounds, dataclasses.replace(long_adam, k_max=quarter, restarts=3)),
            "smooth_basis": (bounds, dataclasses.replace(long_adam, basis="smooth")),
            "random_init": (bounds, dataclasses.replace(long_adam, init="random")),
            "per_case_adam": (bounds, dataclasses.replace(long_adam, adam_scale="case")),
            "adam_betas_0.9_0.999": (bounds, dataclasses.replace(long_adam, betas=(0.9, 0.999))),
        }
        paper_steps = problem.scale()  # every variant takes the paper constraints' steps
        for name, (variant_bounds, config) in variants.items():
            progress(name)
            radius = ANY_HISTORY_RADIUS if name == "any_history" else 1.0
            variant = make_problem(cases, target, weights, variant_bounds, windows.dt, seed,
                                   radius=radius, step_scale=paper_steps)
            ablation_runs[name] = attack_and_check(name, model, variant, config,
                                                   band=variant_bounds)
    return Evaluation(
        cases=cases, problem=problem, nominal_prediction=nominal_prediction,
        j_acc_nom=average_displacement(nominal_prediction, gt),
        j_g_y=average_displacement(gt, target),
        j_nominal=objective(problem, nominal_prediction),
        runs=runs,
        acc_noisy_clean=average_displacement(noisy_clean_pred, gt),
        j_noisy_clean=objective(problem, noisy_clean_pred),
        j_noisy_adv=objective(problem, noisy_adv_pred),
        j_budget_noise=objective(problem, budget_pred),
        budget_noise_feasible=budget_check.passed,
        untargeted_ade=untargeted_ade,
        density_cases=chosen,
        density_all=runs["density_all"].result.J,
        density_two=runs["density_two"].result.J,
        prediction_target=from_prediction,
        ablations=ablation_runs,
        seed=seed,
        focal_cases=len(plausible),
        plausible_fraction=float(plausible.mean()),
        unfiltered_j_g_y=unfiltered_j_g_y,
    )
