"""The offline evaluation's attack cases: drawing them, their targets, their attack problems.

A case is one focal vehicle of one test window; the other agents of its window are
context and stay unperturbed.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np
import torch

from attacks.constraints import build_constraints
from attacks.seeding import derive_seed
from attacks.ta4tp import AttackProblem
from attacks.targets import heading, lateral_ramp_for_mean, lateral_shift
from predictors.data import SceneWindows
from predictors.kinematics import kinematics


@dataclass(frozen=True)
class Cases:
    """The sampled attack cases as tensors.

    Attributes:
        index: ``(N, 2)`` (window, agent) rows into the windows.
        history: ``(N, A, P, 2)`` float32 metres; mask ``(N, A, P)`` bool;
            agent ``(N,)`` long; ground_truth ``(N, F, 2)`` float64 metres; all in each
            window's local frame: world = ``origin (N, 2)`` float64 metres + local.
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

    def select(self, rows: np.ndarray) -> Cases:
        """The cases ``rows`` ``(n,)`` int, in that order."""
        return dataclasses.replace(
            self, index=self.index[rows], history=self.history[rows], mask=self.mask[rows],
            agent=self.agent[rows], ground_truth=self.ground_truth[rows],
            sources=tuple(self.sources[i] for i in rows), frames=self.frames[rows],
            origin=self.origin[rows],
        )


def plausible_cases(windows: SceneWindows, bounds: dict[str, tuple[float, float]]) -> np.ndarray:
    """``(M,)`` bool over ``windows.cases()``: the focal vehicle's whole track is plausible.

    Plausible: every kinematic quantity of its observed states followed by its
    ground-truth future (``(P + F, 2)`` metres) lies inside ``bounds`` (SI units;
    the evaluation passes the dataset's mu +/- 3 sigma). Why: docs/attack.md, "Cases".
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

    Raises:
        ValueError: no focal vehicle (that is allowed) to draw from.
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
    seeds = np.array([derive_seed(seed, int(window), int(agent))
                      for window, agent in cases.index], dtype=np.int64)
    return AttackProblem(
        history=cases.history, mask=cases.mask, agent=cases.agent,
        target=torch.as_tensor(target, dtype=torch.float64),
        weights=torch.as_tensor(weights, dtype=torch.float64),
        constraints=constraints, seeds=seeds, step_scale=step_scale,
    )
