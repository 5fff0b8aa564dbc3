"""Attack your own predictor with TA4TP: a worked example of the Python API.

Run it from the repository root (it needs only what ships with the package):

    python docs/examples/attack_your_predictor.py [--cases 5] [--seed 0]

What it does:
1. defines a predictor of its own (constant acceleration, differentiable, no
   training) behind the :class:`predictors.base.Predictor` interface;
2. takes a few vehicles of the shipped SUMO test split (``sumo-6-6``: 6 observed
   and 6 predicted states at 2 Hz) with their scenes;
3. asks for a chosen future: the vehicle's own predicted path shifted 1.5 m to
   the left by its last state (``attacks.targets``);
4. runs TA4TP under the paper's constraints (1 m of nominal, speed, acceleration
   and jerk inside mu +/- 3 sigma of the data) against that predictor and
   against the shipped GRIP-style model;
5. re-checks every adversarial history with the independent feasibility check.

It prints, per model, J (the weighted distance of the prediction from the target,
metres) before and after the attack, and the feasibility pass rate.
"""

from __future__ import annotations

import argparse

import numpy as np
import torch

import predictors
from attacks.constraints import WIDEN, build_constraints
from attacks.feasibility import check_trajectories
from attacks.objective import exponential_weights, weighted_distance
from attacks.ta4tp import AttackConfig, AttackProblem, ta4tp
from attacks.targets import lateral_shift, ramp
from predictors.base import Predictor
from predictors.data import load_windows

LEFT_SHIFT = 1.5  # m to the left of the unattacked prediction at its last state


class ConstantAcceleration(Predictor):
    """Extrapolates each agent's last velocity and acceleration (per 0.5 s step).

    Positions ``(B, A, P, 2)`` m in, ``(B, A, F, 2)`` m out; differentiable in the
    input, as every attacked model must be. Unobserved states are ignored only in
    the sense that padding agents give meaningless (finite) outputs.
    """

    P, F, dt = 6, 6, 0.5
    name = "constant-acceleration"

    def predict(self, history: torch.Tensor, mask: torch.Tensor) -> torch.Tensor:
        velocity = history[..., -1, :] - history[..., -2, :]  # m per step
        accel = history[..., -1, :] - 2 * history[..., -2, :] + history[..., -3, :]
        m = torch.arange(1, self.F + 1, dtype=history.dtype)[:, None]
        return (history[..., -1:, :] + m * velocity[..., None, :]
                + 0.5 * m * (m + 1) * accel[..., None, :])


def sample(windows, n: int, rng: np.random.Generator):
    """``n`` focal vehicles and their scenes: history ``(n, A, P, 2)`` float32 m, mask, agent."""
    cases = windows.cases()
    pick = cases[np.sort(rng.choice(len(cases), size=min(n, len(cases)), replace=False))]
    w, a = pick[:, 0], pick[:, 1]
    return (torch.from_numpy(windows.history[w]), torch.from_numpy(windows.history_mask[w]),
            torch.from_numpy(a))


def attack(model: Predictor, history, mask, agent, bounds, seed: int) -> dict[str, float]:
    """TA4TP on ``model``: J before / after (m, mean over cases) and the feasibility pass rate."""
    nominal = history[torch.arange(len(agent)), agent].double()  # (B, P, 2) m
    with torch.no_grad():
        predicted = model.predict_agent(history, mask, agent).double().numpy()  # (B, F, 2) m
    offsets = ramp(model.F, LEFT_SHIFT)[None].repeat(len(agent), 0)  # (B, F) m, + = left
    target = torch.from_numpy(lateral_shift(predicted, nominal.numpy(), offsets))
    weights = torch.from_numpy(exponential_weights(model.F))
    constraints = build_constraints(nominal, model.dt, bounds, radius=1.0)
    problem = AttackProblem(history, mask, agent, target, weights, constraints,
                            seeds=seed + np.arange(len(agent)))
    result = ta4tp(model, problem, AttackConfig(k_max=100))
    before = weighted_distance(torch.from_numpy(predicted), target, weights).numpy()
    # The independent check (a separate code path from the attack's): the 1 m radius, and
    # every kinematic quantity inside the case's bounds, which must be the dataset's band
    # widened no further than the nominal itself needs (a nominal outside the band stays
    # feasible: zero perturbation is always a solution).
    report = check_trajectories(
        nominal.numpy(), result.perturbed, model.dt, radius=1.0,
        quantities=constraints.quantities, bounds_lo=constraints.kin_lo.numpy(),
        bounds_hi=constraints.kin_hi.numpy(), band=bounds, widen=WIDEN)
    return {"J before": float(before.mean()), "J after": float(result.J.mean()),
            "feasible": report.pass_rate}


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", type=int, default=5)
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    torch.manual_seed(args.seed)
    windows = load_windows("sumo-6-6", "test")  # shipped with the package
    history, mask, agent = sample(windows, args.cases, np.random.default_rng(args.seed))
    bounds = windows.stats.bounds(3.0)  # quantity -> (mu - 3 sigma, mu + 3 sigma), SI units
    for model in (ConstantAcceleration(), predictors.load("grip-sumo-6-6")):
        numbers = attack(model.eval(), history, mask, agent, bounds, args.seed)
        print(f"{model.name:>22}: J {numbers['J before']:.3f} m -> {numbers['J after']:.3f} m "
              f"({len(agent)} cases), feasible {numbers['feasible']:.0%}")


if __name__ == "__main__":
    main()
