"""TA4TP (Algorithm 1): batched gradient attack on a predictor under the sets C_n.

B cases are optimised as one tensor batch. Each case has its own random
initialisation (its own seed), its own Adam moments and its own early stop
(feasible and J < tau); a stopped case leaves the batch, so the others run
unchanged and a batch gives the same numbers as the cases one at a time (exactly,
for a model whose float arithmetic does not depend on the batch size). The
returned perturbation is the best feasible iterate of each case (lowest J
seen, the unperturbed input and a warm start included), so every result
satisfies every constraint and is never worse than no perturbation. Where the
bands were built without widening (``build_constraints(widen=False)``) no
perturbation may be infeasible; a case without any feasible iterate returns
J = inf and Delta = 0.

Two ways to handle the kinematic, corridor and obstacle constraints
(``AttackConfig.constraint_mode``):

- ``project``: the paper's Algorithm 1, every iterate projected onto C_n by
  the per-state theta line search (:mod:`attacks.projection`);
- ``project_penalty``: every iterate projected as in ``project``, and the
  penalty added to the loss as well: a projected state sits on the edge of its
  band, inside the penalty's shrunk band, so the penalty's gradient pushes it
  back in and the next projection cuts less of the step (best for short runs);
- ``penalty`` (default): every iterate is kept in its radius disk exactly,
  the other constraints enter the loss as an exterior penalty whose weight
  grows geometrically over the run (:mod:`attacks.penalty`); only feasible
  iterates count as results, and the last iterate is projected (the paper's
  line search, toward the best feasible one) and evaluated once more.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np
import torch

from attacks.constraints import Constraints, band_step, is_feasible
from attacks.objective import check_weights, weighted_distance
from attacks.penalty import violation
from attacks.projection import clip_to_radius, project
from attacks.seeding import derive_seed
from predictors.base import Predictor

OPTIMIZERS = ("adam", "gd")
SCHEDULES = ("constant", "cosine")
ANCHORS = ("previous", "nominal")
BASES = ("positions", "smooth")
INITS = ("random", "rotate")
ADAM_SCALES = ("coordinate", "case")
CONSTRAINT_MODES = ("penalty", "project", "project_penalty")


@dataclass(frozen=True)
class AttackConfig:
    """Settings of the optimisation loop (why each default: ``docs/attack.md``).

    Attributes:
        optimizer: ``adam`` or ``gd`` (plain gradient descent, eq. 3).
        k_max: maximum gradient steps per case.
        tau: metres; a case stops once its loss is below.
        lr: step size in step scales (:meth:`AttackProblem.scale`, by default the band step)
            per coordinate (Adam) or per unit gradient (GD).
        schedule: ``constant``, or ``cosine`` decay from ``lr`` to ``lr * lr_min_ratio``.
        lr_min_ratio: final over initial step size of ``cosine``.
        init_radius: metres; Delta^0 is uniform in a disk of this radius per state.
        restarts: extra runs from other random Delta^0 for cases still >= tau.
        anchor: projection toward the ``previous`` feasible iterate or the ``nominal``.
        betas: Adam's moment decay rates.
        grid_size: theta values tried per state by the projection.
        init: ``random`` Delta^0, or ``rotate``: plus a rigid rotation toward the target.
        adam_scale: Adam's second moment per ``coordinate`` or one per ``case``.
        basis: optimise Delta itself (``positions``) or z with Delta = T z (``smooth``,
            :func:`smooth_basis`).
        constraint_mode: ``penalty``, ``project`` or ``project_penalty`` (module docstring).
        penalty_start, penalty_end: penalty weight at the first and last step (geometric).
        penalty_shrink: fraction of each band's width the penalty keeps clear on each side.
        max_step: step scales; each state's step is at most this long (None: no limit).
    """

    optimizer: str = "adam"
    k_max: int = 100
    tau: float = 0.02
    lr: float = 0.18
    schedule: str = "cosine"
    lr_min_ratio: float = 0.05
    init_radius: float = 0.1
    restarts: int = 0
    anchor: str = "previous"
    betas: tuple[float, float] = (0.5, 0.9)
    grid_size: int = 5
    basis: str = "positions"
    init: str = "rotate"
    adam_scale: str = "coordinate"
    constraint_mode: str = "penalty"
    penalty_start: float = 1.0
    penalty_end: float = 1000.0
    penalty_shrink: float = 0.01
    max_step: float | None = None

    def __post_init__(self) -> None:
        checks = {
            "optimizer": self.optimizer in OPTIMIZERS,
            "schedule": self.schedule in SCHEDULES,
            "anchor": self.anchor in ANCHORS,
            "basis": self.basis in BASES,
            "init": self.init in INITS,
            "adam_scale": self.adam_scale in ADAM_SCALES,
            "constraint_mode": self.constraint_mode in CONSTRAINT_MODES,
            "penalty_start": 0 < self.penalty_start <= self.penalty_end,
            "penalty_end": math.isfinite(self.penalty_end),
            "penalty_shrink": 0 <= self.penalty_shrink < 0.5,
            "max_step": self.max_step is None or self.max_step > 0,
            "k_max": isinstance(self.k_max, int) and self.k_max >= 0,
            "lr": math.isfinite(self.lr) and self.lr > 0,
            "tau": not math.isnan(self.tau),  # -inf: never stop early (the untargeted attack)
            "lr_min_ratio": 0 <= self.lr_min_ratio <= 1,
            "betas": all(0 <= b < 1 for b in self.betas),
            "init_radius": math.isfinite(self.init_radius) and self.init_radius >= 0,
            "restarts": self.restarts >= 0,
            "grid_size": self.grid_size >= 2,
        }
        bad = [name for name, ok in checks.items() if not ok]
        if bad:
            raise ValueError(f"invalid AttackConfig field(s) {bad}: {self}")

    def step_size(self, k: int) -> float:
        """Step size of step ``k`` (0-based)."""
        if self.schedule == "constant" or self.k_max <= 1:
            return self.lr
        progress = k / (self.k_max - 1)
        cosine = 0.5 * (1 + math.cos(math.pi * progress))
        ratio = self.lr_min_ratio + (1 - self.lr_min_ratio) * cosine
        return self.lr * ratio

    def penalty_weight(self, k: int) -> float:
        """Penalty weight rho of step ``k`` (0-based): geometric from start to end."""
        if self.k_max <= 1:
            return self.penalty_end
        progress = k / (self.k_max - 1)
        return self.penalty_start * (self.penalty_end / self.penalty_start) ** progress


@dataclass(frozen=True)
class AttackProblem:
    """B attack cases: the adversary's scene, target and permissible sets.

    Attributes:
        history: ``(B, A, P, 2)`` float32 metres, the scene (context agents stay
            unperturbed).
        mask: ``(B, A, P)`` bool.
        agent: ``(B,)`` long, the adversary's index in its scene.
        target: ``(B, F, 2)`` metres, Y.
        weights: ``(F,)`` w_m in [0, 1] summing to 1.
        constraints: the sets C_n; ``constraints.nominal`` is the adversary's
            nominal ``(B, P, 2)``.
        seeds: ``(B,)`` int, one seed per case (random Delta^0).
        step_scale: ``(B,)`` metres per unit of ``AttackConfig.lr`` and
            ``max_step``; None: :func:`attacks.constraints.band_step` of the
            constraints (steps sized to what the kinematic bands allow, so
            one setting serves loose and tight bands alike).
        initial: ``(B, P, 2)`` metres, Delta^0 of the first run (a warm start: the
            closed-loop attack's previous plan); None: Algorithm 1's random start
            (and ``AttackConfig.init``).
    """

    history: torch.Tensor
    mask: torch.Tensor
    agent: torch.Tensor
    target: torch.Tensor
    weights: torch.Tensor
    constraints: Constraints
    seeds: np.ndarray
    step_scale: torch.Tensor | None = None
    initial: torch.Tensor | None = None

    def __post_init__(self) -> None:
        nominal = self.constraints.nominal
        B, P = nominal.shape[:2]
        if self.history.ndim != 4 or self.history.shape[0] != B or self.history.shape[2:] != (P, 2):
            raise ValueError(f"history must be ({B}, A, {P}, 2) like the nominal, got "
                             f"{tuple(self.history.shape)}")
        if self.mask.shape != self.history.shape[:3]:
            raise ValueError(f"mask must be {tuple(self.history.shape[:3])}, got "
                             f"{tuple(self.mask.shape)}")
        if self.agent.shape != (B,) or not bool(((self.agent >= 0)
                                                 & (self.agent < self.history.shape[1])).all()):
            raise ValueError(f"agent must be ({B},) indices in [0, {self.history.shape[1]}), "
                             f"got {self.agent.tolist()}")
        if self.target.ndim != 3 or self.target.shape[0] != B or self.target.shape[2] != 2 \
                or not bool(torch.isfinite(self.target).all()):
            raise ValueError(f"target must be ({B}, F, 2) finite metres, got shape "
                             f"{tuple(self.target.shape)}")
        if len(self.seeds) != B:
            raise ValueError(f"seeds must hold one seed per case ({B}), got {len(self.seeds)}")
        rows = torch.arange(B)
        if not bool(self.mask[rows, self.agent].all()):
            raise ValueError("the adversary must be observed in every state (mask True), or "
                             "its perturbation has no effect")
        scene = self.history[rows, self.agent].double()
        if not bool(torch.allclose(scene, nominal, rtol=0.0, atol=1e-3)):
            raise ValueError("history[b, agent[b]] must be the constraints' nominal (within 1 "
                             "mm): the agent index points at another vehicle")
        check_weights(self.weights.detach().cpu().numpy(), self.target.shape[1])
        if self.step_scale is not None and not (
            self.step_scale.shape == (self.agent.numel(),) and bool((self.step_scale > 0).all())
        ):
            raise ValueError(f"step_scale must be (B,) = ({self.agent.numel()},) positive metres, "
                             f"got shape {tuple(self.step_scale.shape)}")
        if self.initial is not None and (self.initial.shape != nominal.shape
                                         or not bool(torch.isfinite(self.initial).all())):
            raise ValueError(f"initial must be {tuple(nominal.shape)} finite metres like the "
                             f"nominal, got shape {tuple(self.initial.shape)}")

    def scale(self) -> torch.Tensor:
        """``(B,)`` float64 metres per unit of step size (``step_scale`` or the band step)."""
        if self.step_scale is None:
            return band_step(self.constraints)
        return self.step_scale.double()

    def select(self, index: torch.Tensor) -> AttackProblem:
        """The problem of cases ``index`` ``(b,)`` long (itself if that is every case in order)."""
        everything = torch.arange(self.agent.numel())
        if index.numel() == everything.numel() and bool((index == everything).all()):
            return self
        return AttackProblem(
            self.history[index], self.mask[index], self.agent[index], self.target[index],
            self.weights, self.constraints.select(index), self.seeds[index.numpy()],
            None if self.step_scale is None else self.step_scale[index],
            None if self.initial is None else self.initial[index],
        )


@dataclass(frozen=True)
class AttackResult:
    """Outcome per case, at its best feasible iterate.

    Attributes:
        perturbed: ``(B, P, 2)`` float64 metres, X + Delta.
        delta: ``(B, P, 2)`` float64 metres.
        predicted: ``(B, F, 2)`` metres, the model's prediction at ``perturbed``.
        J: ``(B,)`` metres, the loss at ``perturbed``.
        iterations: ``(B,)`` gradient steps of the run kept (fewer than k_max if
            it stopped at J < tau).
        stop_seconds: ``(B,)`` wall seconds from the start until the case stopped.
        wall_seconds: wall seconds of the whole batch (all restarts).
    """

    perturbed: np.ndarray
    delta: np.ndarray
    predicted: np.ndarray
    J: np.ndarray
    iterations: np.ndarray
    stop_seconds: np.ndarray
    wall_seconds: float


LossFn = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]
"""(predicted (b, F, 2), case index (b,) long) -> loss (b,) to minimise."""
SceneLoss = Callable[[torch.Tensor, torch.Tensor], torch.Tensor]
"""(perturbed scene (b, A, P, 2) m, case index (b,) long) -> loss (b,) added to the LossFn's
(e.g. a detector's score of the perturbed input)."""


def perturbed_scene(problem: AttackProblem, delta: torch.Tensor) -> torch.Tensor:
    """The scene with the adversary moved: ``(B, P, 2)`` m -> ``(B, A, P, 2)`` float32."""
    rows = torch.arange(problem.history.shape[0])
    adversary = (problem.constraints.nominal + delta).to(problem.history.dtype)
    return problem.history.index_put((rows, problem.agent), adversary)


def random_init(problem: AttackProblem, radius: float, restart: int) -> torch.Tensor:
    """Delta^0: per case seeded, uniform in a disk per state, ``(B, P, 2)`` m."""
    B, P, _ = problem.constraints.nominal.shape
    out = torch.zeros(B, P, 2, dtype=torch.float64)
    for b in range(B):
        gen = torch.Generator().manual_seed(derive_seed(int(problem.seeds[b]), restart))
        u = torch.rand(P, 2, generator=gen, dtype=torch.float64)
        r, phi = radius * torch.sqrt(u[:, 0]), 2 * math.pi * u[:, 1]
        out[b] = torch.stack([r * torch.cos(phi), r * torch.sin(phi)], -1)
    return out


def rotation_init(problem: AttackProblem, fraction: float = 0.9) -> torch.Tensor:
    """Rigid rotation of each nominal about its last state toward the target: ``(B, P, 2)`` m.

    The angle turns the last observed displacement toward the target's last
    state, limited so that no state moves more than ``fraction`` x radius.
    """
    c = problem.constraints
    x = c.nominal
    pivot = x[:, -1:]
    heading = x[:, -1] - x[:, -2]
    goal = problem.target[:, -1] - x[:, -1]
    angle = torch.atan2(goal[:, 1], goal[:, 0]) - torch.atan2(heading[:, 1], heading[:, 0])
    angle = torch.remainder(angle + math.pi, 2 * math.pi) - math.pi
    reach = torch.linalg.norm(x - pivot, dim=-1).amax(-1).clamp(min=1e-6)  # (B,)
    limit = 2 * torch.asin((fraction * c.radius / (2 * reach)).clamp(max=1.0))
    angle = torch.maximum(torch.minimum(angle, limit), -limit)
    cos, sin = torch.cos(angle)[:, None], torch.sin(angle)[:, None]
    rel = x - pivot
    rotated = torch.stack([cos * rel[..., 0] - sin * rel[..., 1],
                           sin * rel[..., 0] + cos * rel[..., 1]], -1)
    delta = pivot + rotated - x
    return torch.where(c.frozen.any(-1)[:, None, None], torch.zeros_like(delta), delta)


def smooth_basis(P: int) -> torch.Tensor:
    """``(P, P)`` float64 invertible basis, columns scaled to max |.| = 1.

    Column 0 is 1 (translation), column 1 is n (linear drift), column k >= 2 is
    the hinge max(0, n - k + 1) (second difference: one impulse at state k - 1).
    """
    n = torch.arange(P, dtype=torch.float64)
    columns = [torch.ones(P, dtype=torch.float64), n]
    columns += [(n - k + 1).clamp(min=0.0) for k in range(2, P)]
    basis = torch.stack(columns[:P], 1)
    return basis / basis.abs().amax(0).clamp(min=1e-12)


def basis_matrix(config: AttackConfig, P: int) -> torch.Tensor:
    """T with Delta = T z: identity for ``positions``, :func:`smooth_basis` for ``smooth``."""
    return torch.eye(P, dtype=torch.float64) if config.basis == "positions" else smooth_basis(P)


def _optimizer_step(
    config: AttackConfig, k: int, grad: torch.Tensor, moment1: torch.Tensor,
    moment2: torch.Tensor, active: torch.Tensor,
) -> torch.Tensor:
    """Step ``(b, P, 2)`` to subtract at step ``k`` for the ``active (b,)`` cases.

    ``grad (b, P, 2)``; Adam's moments ``(B, P, 2)`` are updated in place for
    the active rows.
    """
    lr = config.step_size(k)
    if config.optimizer != "adam":
        return lr * grad
    b1, b2 = config.betas
    moment1[active] = b1 * moment1[active] + (1 - b1) * grad
    square = grad**2
    if config.adam_scale == "case":
        square = square.mean((1, 2), keepdim=True).expand_as(grad)
    moment2[active] = b2 * moment2[active] + (1 - b2) * square
    m_hat = moment1[active] / (1 - b1 ** (k + 1))
    v_hat = moment2[active] / (1 - b2 ** (k + 1))
    return lr * m_hat / (torch.sqrt(v_hat) + 1e-8)


def _limit(step: torch.Tensor, max_step: torch.Tensor | None) -> torch.Tensor:
    """Shorten each state's step ``(b, P, 2)`` m to at most ``max_step (b,)`` m (None: no limit)."""
    if max_step is None:
        return step
    norm = torch.linalg.norm(step, dim=-1, keepdim=True)
    return step * torch.clamp(max_step[:, None, None] / norm.clamp(min=1e-300), max=1.0)


def _case_loss(
    model: Predictor, sub: AttackProblem, x: torch.Tensor, index: torch.Tensor,
    loss_fn: LossFn, scene_loss: SceneLoss | None,
) -> tuple[torch.Tensor, torch.Tensor]:
    """Prediction ``(b, F, 2)`` and loss ``(b,)`` of cases ``index (b,)`` (the rows of
    ``sub``) at perturbation ``x (b, P, 2)`` m."""
    scene = perturbed_scene(sub, x)
    pred = model.predict_agent(scene, sub.mask, sub.agent)
    loss = loss_fn(pred.double(), index)
    if scene_loss is not None:
        loss = loss + scene_loss(scene, index).double()
    return pred, loss


def _initial_delta(problem: AttackProblem, config: AttackConfig, restart: int) -> torch.Tensor:
    """Delta^0 of ``restart`` (the warm start, else seeded random, plus the rotation),
    projected onto the sets: ``(B, P, 2)`` m."""
    c = problem.constraints
    if problem.initial is not None and restart == 0:
        initial = problem.initial.double()
    else:
        initial = random_init(problem, config.init_radius, restart)
        if config.init == "rotate":
            initial = initial + rotation_init(problem)
    delta, _ = project(c, torch.zeros_like(c.nominal), initial, config.grid_size)
    return delta


class _Best:
    """Each case's best feasible iterate: ``delta (B, P, 2)`` m, its loss ``J (B,)`` m and
    prediction ``pred (B, F, 2)`` m (``J`` inf until one is recorded)."""

    def __init__(self, problem: AttackProblem) -> None:
        self.delta = torch.zeros_like(problem.constraints.nominal)
        self.J = torch.full((problem.constraints.B,), math.inf, dtype=torch.float64)
        self.pred = torch.zeros_like(problem.target)

    def record(self, index: torch.Tensor, x: torch.Tensor, pred: torch.Tensor,
               loss: torch.Tensor, feasible: torch.Tensor) -> None:
        """Keep, for cases ``index (b,)``, the iterates ``x (b, P, 2)`` m with predictions
        ``pred (b, F, 2)`` m that are ``feasible (b,)`` and lower ``loss (b,)`` m."""
        better = feasible & (loss < self.J[index])
        self.J[index] = torch.where(better, loss, self.J[index])
        self.delta[index] = torch.where(better[:, None, None], x, self.delta[index])
        self.pred[index] = torch.where(better[:, None, None], pred.double(), self.pred[index])


def _descend(config: AttackConfig, k: int, c: Constraints, active: torch.Tensor,
             x: torch.Tensor, grad: torch.Tensor, T: torch.Tensor, scale: torch.Tensor,
             moments: tuple[torch.Tensor, torch.Tensor], delta: torch.Tensor) -> None:
    """Write the next iterate of cases ``active (b,)`` into ``delta (B, P, 2)`` m: a step of
    the optimiser along ``grad (b, P, 2)`` from ``x (b, P, 2)`` m, in the basis ``T (P, P)``
    (Delta = T z), ``scale (B,)`` m per unit, clipped to the radius (penalty) or projected
    onto the sets."""
    grad = torch.einsum("pq,bpc->bqc", T, grad)  # gradient w.r.t. z, Delta = T z
    dz = _optimizer_step(config, k, grad, *moments, active)
    step = torch.einsum("pq,bqc->bpc", T, dz) * scale[active][:, None, None]
    candidate = x - _limit(step, None if config.max_step is None
                           else config.max_step * scale[active])
    sub_c = c.select(active)
    if config.constraint_mode == "penalty":
        delta[active] = clip_to_radius(sub_c, candidate)
    else:
        anchor = x if config.anchor == "previous" else torch.zeros_like(x)
        delta[active], _ = project(sub_c, anchor, candidate, config.grid_size)


def _run_once(
    model: Predictor, problem: AttackProblem, loss_fn: LossFn, config: AttackConfig, restart: int,
    scene_loss: SceneLoss | None = None,
) -> dict[str, torch.Tensor]:
    """One run of Algorithm 1 from the Delta^0 of ``restart``; fields as AttackResult (tensors)."""
    c = problem.constraints
    penalty = config.constraint_mode == "penalty"  # iterates may leave the bands
    delta = _initial_delta(problem, config, restart)
    best = _Best(problem)
    moments = (torch.zeros_like(delta), torch.zeros_like(delta))
    T = basis_matrix(config, c.P)
    scale = problem.scale()  # (B,) metres per unit of lr and max_step
    iterations = torch.full((c.B,), config.k_max, dtype=torch.long)
    stop_seconds = torch.zeros(c.B, dtype=torch.float64)
    active = torch.arange(c.B)
    start = time.perf_counter()
    with torch.no_grad():  # zero perturbation (feasible unless the bands were not widened)
        zero = torch.zeros_like(c.nominal)
        pred, loss = _case_loss(model, problem, zero, active, loss_fn, scene_loss)
        best.record(active, zero, pred, loss, is_feasible(c, zero))
    for k in range(config.k_max + 1):
        sub = problem.select(active)
        last = k == config.k_max
        x = delta[active].clone().requires_grad_(not last)
        with torch.set_grad_enabled(not last):
            pred, loss = _case_loss(model, sub, x, active, loss_fn, scene_loss)
        if not torch.isfinite(loss).all():
            raise FloatingPointError(f"attack loss is not finite at step {k} for cases {active}")
        feasible = (is_feasible(sub.constraints, x.detach()) if penalty
                    else torch.ones_like(active, dtype=torch.bool))
        best.record(active, x.detach(), pred.detach(), loss.detach(), feasible)
        done = best.J[active] < config.tau  # a feasible iterate (or Delta = 0) is good enough
        iterations[active[done]] = k
        stop_seconds[active[done]] = time.perf_counter() - start
        if last:
            if penalty and not bool(feasible.all()):
                _repair(model, problem, loss_fn, config, active[~feasible], x[~feasible],
                        best.delta, best.record, scene_loss)
            stop_seconds[active[~done]] = time.perf_counter() - start
            break
        objective = loss
        if config.constraint_mode != "project":  # the loss carries the penalty
            objective = loss + config.penalty_weight(k) * violation(
                sub.constraints, x, config.penalty_shrink)
        (grad,) = torch.autograd.grad(objective.sum(), x)
        keep = ~done
        active, grad, x = active[keep], grad[keep], x.detach()[keep]
        if active.numel() == 0:
            break
        _descend(config, k, c, active, x, grad, T, scale, moments, delta)
    return {
        "delta": best.delta, "J": best.J, "predicted": best.pred,
        "iterations": iterations, "stop_seconds": stop_seconds,
    }


@torch.no_grad()
def _repair(
    model: Predictor, problem: AttackProblem, loss_fn: LossFn, config: AttackConfig,
    index: torch.Tensor, last: torch.Tensor,
    best_delta: torch.Tensor, record: Callable[..., None], scene_loss: SceneLoss | None,
) -> None:
    """Penalty mode: project the infeasible last iterates ``last (b, P, 2)`` of cases
    ``index (b,)`` toward their best feasible iterate (eq. 4's line search) and keep
    them where that lowers J."""
    sub = problem.select(index)
    repaired, _ = project(sub.constraints, best_delta[index], last, config.grid_size)
    pred, loss = _case_loss(model, sub, repaired, index, loss_fn, scene_loss)
    # feasible when the anchor is: always, unless no feasible iterate was found at all
    record(index, repaired, pred, loss, is_feasible(sub.constraints, repaired))


def minimise(
    model: Predictor, problem: AttackProblem, loss_fn: LossFn, config: AttackConfig,
    scene_loss: SceneLoss | None = None,
) -> AttackResult:
    """Gradient minimisation of ``loss_fn`` over feasible perturbations (penalty or
    projection, ``config.constraint_mode``).

    Restart r runs again, from another random Delta^0, only the cases whose
    loss is still >= tau; each case keeps its best run.

    Args:
        model: a differentiable predictor (``predict_agent`` is called).
        problem: B cases.
        loss_fn: per-case loss of the adversary's prediction (metres), given
            the predictions and the case indices into ``problem``.
        config: loop settings; a case stops once its loss < ``config.tau``.
        scene_loss: a loss of the perturbed scene added to ``loss_fn``'s (the result's
            ``J`` is the sum); None: none.

    Returns:
        The best feasible iterate of each case over all restarts.

    Raises:
        ValueError: the constraints' dt differs from the model's (the kinematic bands
            would be measured at another frame rate than the model's input).
    """
    if abs(problem.constraints.dt - model.dt) > 1e-9:
        raise ValueError(f"the constraints were built with dt={problem.constraints.dt:g} s, "
                         f"but the model's frames are {model.dt:g} s apart")
    start = time.perf_counter()
    best = _run_once(model, problem, loss_fn, config, 0, scene_loss)
    for restart in range(1, config.restarts + 1):
        todo = torch.nonzero(best["J"] >= config.tau).squeeze(-1)
        if todo.numel() == 0:
            break
        offset = time.perf_counter() - start

        def sub_loss(pred: torch.Tensor, index: torch.Tensor, todo=todo) -> torch.Tensor:
            return loss_fn(pred, todo[index])

        def sub_scene(scene: torch.Tensor, index: torch.Tensor, todo=todo) -> torch.Tensor:
            return scene_loss(scene, todo[index])

        run = _run_once(model, problem.select(todo), sub_loss, config, restart,
                        None if scene_loss is None else sub_scene)
        better = run["J"] < best["J"][todo]
        for key in ("delta", "J", "predicted", "iterations"):
            shape = (-1,) + (1,) * (run[key].ndim - 1)
            best[key][todo] = torch.where(better.view(shape), run[key], best[key][todo])
        best["stop_seconds"][todo] = run["stop_seconds"] + offset
    nominal = problem.constraints.nominal
    return AttackResult(
        perturbed=(nominal + best["delta"]).numpy(),
        delta=best["delta"].numpy(),
        predicted=best["predicted"].numpy(),
        J=best["J"].numpy(),
        iterations=best["iterations"].numpy(),
        stop_seconds=best["stop_seconds"].numpy(),
        wall_seconds=time.perf_counter() - start,
    )


def ta4tp(model: Predictor, problem: AttackProblem, config: AttackConfig) -> AttackResult:
    """The targeted attack: minimise J = sum_m w_m ||P~_m - Y_m||_2 per case."""
    target = problem.target.double()
    weights = problem.weights.double()

    def loss(pred: torch.Tensor, index: torch.Tensor) -> torch.Tensor:
        return weighted_distance(pred, target[index], weights)

    return minimise(model, problem, loss, config)
