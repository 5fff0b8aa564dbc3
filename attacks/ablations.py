"""The ablations of Table 1's Adam run: named variants of its constraints and settings.

Every variant attacks the same cases and targets with the paper constraints' step
scale (so that only the constraint or the setting changes); what each one shows:
docs/attack.md, "Ablations".
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from dataclasses import dataclass

from attacks.ta4tp import AttackConfig

Bounds = dict[str, tuple[float, float]]

ANY_HISTORY_RADIUS = 20.0
"""Metres: the radius of the ``any_history`` ablation (which has no kinematic bound)."""


@dataclass(frozen=True)
class Ablation:
    """One variant of Table 1's Adam run.

    Attributes:
        bounds: the paper bounds (quantity -> (lo, hi), SI units) -> the variant's
            (None: no kinematic bound).
        config: (Table 1's Adam config, Table 1's K_max in total) -> the variant's config.
        radius: metres, the variant's radius.
    """

    bounds: Callable[[Bounds], Bounds | None]
    config: Callable[[AttackConfig, int], AttackConfig]
    radius: float = 1.0


def _paper(bounds: Bounds) -> Bounds:
    return bounds


def _none(bounds: Bounds) -> None:
    return None


def _no_lateral(bounds: Bounds) -> Bounds:
    return {q: v for q, v in bounds.items() if not q.startswith("lat")}


def _same(config: AttackConfig, k_long: int) -> AttackConfig:
    return config


def _changed(**fields: object) -> Callable[[AttackConfig, int], AttackConfig]:
    """The config with ``fields`` replaced."""
    return lambda config, k_long: dataclasses.replace(config, **fields)


def _projected(config: AttackConfig, k_long: int) -> AttackConfig:
    """Algorithm 1's projection on every step, per-case Adam, 4 runs of ``k_long / 4`` steps."""
    return dataclasses.replace(config, constraint_mode="project", adam_scale="case",
                               k_max=max(k_long // 4, 1), restarts=3)


ABLATIONS: dict[str, Ablation] = {
    "no_kinematic_limits": Ablation(_none, _same),
    "any_history": Ablation(
        _none, lambda c, k: dataclasses.replace(c, k_max=3 * c.k_max, lr=3 * c.lr),
        radius=ANY_HISTORY_RADIUS),
    "no_lateral_limits": Ablation(_no_lateral, _same),
    "k_x10": Ablation(_paper, lambda c, k: dataclasses.replace(c, k_max=10 * c.k_max)),
    "projection_every_step": Ablation(_paper, _projected),
    "projection_toward_nominal": Ablation(
        _paper, lambda c, k: dataclasses.replace(_projected(c, k), anchor="nominal")),
    "project_penalty": Ablation(_paper, _changed(constraint_mode="project_penalty")),
    "four_runs": Ablation(
        _paper, lambda c, k: dataclasses.replace(c, k_max=max(k // 4, 1), restarts=3)),
    "smooth_basis": Ablation(_paper, _changed(basis="smooth")),
    "random_init": Ablation(_paper, _changed(init="random")),
    "per_case_adam": Ablation(_paper, _changed(adam_scale="case")),
    "adam_betas_0.9_0.999": Ablation(_paper, _changed(betas=(0.9, 0.999))),
}
"""Every ablation, in the order it runs and is tabled."""
