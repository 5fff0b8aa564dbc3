"""The permissible sets C_n of the adversary's states (TA4TP eq. 1b).

Composable parts, each optional except the radius:

1. radius: every perturbed position within ``radius`` metres of its nominal (or of its own
   smaller ``state_radius``: the closed loop's states of a slow nominal);
2. kinematics: speed, longitudinal/lateral acceleration and jerk (SI units,
   :mod:`predictors.kinematics`) inside per-case bounds, by default the
   dataset's mu +/- 3 sigma widened per case to include the nominal values;
3. corridor: every position inside a lane corridor given as segments with a
   half width (metres), and outside obstacle polygons by a clearance;
4. frozen: states already driven in closed loop, whose C_n is one point.

Zero perturbation is feasible: every bound is widened at construction (per
case for kinematics, unless ``widen=False``; per state for corridor and
obstacles) to contain the nominal trajectory with a slack of :data:`WIDEN` in
the quantity's unit. The projection enforces every bound :data:`MARGIN` inside, so results pass an
exact re-check in another implementation.

All tensors are float64; ``B`` cases, ``P`` observed states.
"""

from __future__ import annotations

import functools
import math
from dataclasses import dataclass

import numpy as np
import torch

from predictors.kinematics import QUANTITIES, kinematics

WIDEN = 2e-3
MARGIN = 1e-3
MIN_BAND_STEP = 0.01  # of the radius: the smallest band step (band_step)
RADIUS_SHRINK = 1e-6  # relative: the projection clips to radius * (1 - RADIUS_SHRINK)

# Index of the last state each kinematic quantity depends on, relative to the
# quantity's own index i: speed[i] uses states i..i+1, acc i..i+2, jerk i..i+3.
LAST_STATE_OFFSET: dict[str, int] = {
    "speed": 1,
    "lon_acc": 2,
    "lat_acc": 2,
    "lon_jerk": 3,
    "lat_jerk": 3,
}


@dataclass(frozen=True)
class Corridor:
    """Drivable corridor: union of lane segments thickened by a half width.

    Attributes:
        segments: ``(B, S, 2, 2)`` metres, segment endpoints of lane centrelines.
        half_width: ``(B, S)`` metres; ``-inf`` marks padding segments (whose endpoints
            must still be finite numbers).
    """

    segments: torch.Tensor
    half_width: torch.Tensor


@dataclass(frozen=True)
class Obstacles:
    """Polygons to keep away from.

    Attributes:
        polygons: ``(B, O, V, 2)`` metres, vertices in order (open ring).
        valid: ``(B, O)`` bool, False for padding polygons (whose vertices must still be
            finite numbers).
        clearance: metres the adversary's centre must keep from every polygon.
    """

    polygons: torch.Tensor
    valid: torch.Tensor
    clearance: float


@dataclass(frozen=True)
class Constraints:
    """Per-case permissible sets, already widened around the nominal.

    Attributes:
        nominal: ``(B, P, 2)`` metres.
        dt: seconds between states.
        radius: metres of allowed displacement per state.
        kin_lo, kin_hi: ``(B, Q)`` bounds per quantity of ``quantities``
            (SI units), or None for no kinematic limits.
        quantities: names of the bounded quantities (subset of QUANTITIES).
        frozen: ``(B, P)`` bool, states that must stay exactly nominal.
        corridor: lane corridor or None; ``corridor_slack (B, P)`` metres is how
            far outside the corridor each state may be (0 unless its nominal is).
        obstacles: obstacles or None; ``obstacle_need (B, P)`` metres is the
            signed distance each state must keep (the clearance unless the
            nominal is closer).
        state_radius: ``(B, P)`` metres, each state's own radius (at most ``radius``), or
            None: ``radius`` for every state.
    """

    nominal: torch.Tensor
    dt: float
    radius: float
    kin_lo: torch.Tensor | None
    kin_hi: torch.Tensor | None
    quantities: tuple[str, ...]
    frozen: torch.Tensor
    corridor: Corridor | None = None
    corridor_slack: torch.Tensor | None = None
    obstacles: Obstacles | None = None
    obstacle_need: torch.Tensor | None = None
    state_radius: torch.Tensor | None = None

    def limit(self) -> torch.Tensor | float:
        """Metres each state may move: ``(B, P)`` with ``state_radius``, else ``radius``."""
        return self.radius if self.state_radius is None else self.state_radius

    @property
    def B(self) -> int:  # noqa: N802 (the batch size's name in every docstring)
        return self.nominal.shape[0]

    @property
    def P(self) -> int:  # noqa: N802
        return self.nominal.shape[1]

    def select(self, index: torch.Tensor) -> Constraints:
        """The constraints of cases ``index`` ``(b,)`` long, in that order."""
        if index.numel() == self.B and bool((index == torch.arange(self.B)).all()):
            return self

        def pick(x):
            return None if x is None else x[index]

        corridor = obstacles = None
        if self.corridor is not None:
            corridor = Corridor(self.corridor.segments[index], self.corridor.half_width[index])
        if self.obstacles is not None:
            obstacles = Obstacles(
                self.obstacles.polygons[index], self.obstacles.valid[index],
                self.obstacles.clearance,
            )
        return Constraints(
            nominal=self.nominal[index], dt=self.dt, radius=self.radius,
            kin_lo=pick(self.kin_lo), kin_hi=pick(self.kin_hi), quantities=self.quantities,
            frozen=self.frozen[index], corridor=corridor,
            corridor_slack=pick(self.corridor_slack), obstacles=obstacles,
            obstacle_need=pick(self.obstacle_need), state_radius=pick(self.state_radius),
        )


def build_constraints(
    nominal: torch.Tensor,
    dt: float,
    bounds: dict[str, tuple[float, float]] | None,
    radius: float = 1.0,
    frozen: torch.Tensor | None = None,
    corridor: Corridor | None = None,
    obstacles: Obstacles | None = None,
    widen: bool = True,
    state_radius: torch.Tensor | None = None,
) -> Constraints:
    """Constraints for ``nominal (B, P, 2)`` metres, widened to contain it.

    Args:
        nominal: ``(B, P, 2)`` metres, finite.
        dt: seconds between states.
        bounds: quantity -> (lo, hi) in SI units (e.g. ``KinematicStats.bounds(3)``),
            any subset of QUANTITIES; None disables kinematic limits. A quantity that
            P states do not define (jerk needs 4, acceleration 3) is left out.
        radius: metres, > 0.
        frozen: ``(B, P)`` bool or None (nothing frozen).
        corridor, obstacles: optional geometric constraints.
        widen: widen the kinematic bounds per case to contain the nominal's own values
            (zero perturbation is then always feasible). False: the bounds are exactly
            ``bounds``; a caller whose nominal is a splice of driven and planned states
            (the closed-loop attack) passes bounds that already contain what the unperturbed
            motion does, and zero perturbation may be infeasible.
        state_radius: ``(B, P)`` metres >= 0, each state's own radius, capped at ``radius``
            (None: ``radius`` for all).

    Raises:
        ValueError: non-finite nominal, unknown quantity, bad radius or shapes.
    """
    nominal = _checked_nominal(nominal, dt, radius)
    B, P, _ = nominal.shape
    if frozen is None:
        frozen = torch.zeros(B, P, dtype=torch.bool)
    frozen = torch.as_tensor(frozen, dtype=torch.bool)
    if frozen.shape != (B, P):
        raise ValueError(f"frozen must be ({B}, {P}), got {tuple(frozen.shape)}")
    quantities, kin_lo, kin_hi = _kinematic_bounds(nominal, dt, bounds, widen)
    corridor_slack = obstacle_need = None
    if corridor is not None:
        corridor, corridor_slack = _checked_corridor(corridor, nominal)
    if obstacles is not None:
        obstacles, obstacle_need = _checked_obstacles(obstacles, nominal)
    if state_radius is not None:
        state_radius = torch.as_tensor(state_radius, dtype=torch.float64)
        if state_radius.shape != (B, P) or not bool(
                (torch.isfinite(state_radius) & (state_radius >= 0)).all()):
            raise ValueError(f"state_radius must be ({B}, {P}) finite metres >= 0, got "
                             f"{tuple(state_radius.shape)}")
        state_radius = state_radius.clamp(max=float(radius))
    return Constraints(
        nominal=nominal, dt=dt, radius=float(radius), kin_lo=kin_lo, kin_hi=kin_hi,
        quantities=quantities, frozen=frozen, corridor=corridor,
        corridor_slack=corridor_slack, obstacles=obstacles, obstacle_need=obstacle_need,
        state_radius=state_radius,
    )


def forward_radius(nominal: np.ndarray, radius: float, max_turn: float,
                   max_curvature: float | None = None) -> np.ndarray:
    """Each state's radius (m) such that no perturbation reverses a step of the nominal or
    turns it by much more than ``max_turn``: two neighbouring states then move at most
    ``tan(max_turn)`` x the shorter nominal step around them apart (turning a step by at
    most ``asin(tan(max_turn))``), capped at ``radius``; 0 for a state that does not move.
    With ``max_curvature`` (1/m) the turn is also at most ``max_curvature`` x that step's
    length: at walking pace a step of a few centimetres may then barely turn, as a car's
    cannot (without it, 30 degrees per step there is a curvature of several 1/m).

    Args:
        nominal: ``(..., T + 2, 2)`` metres, the states and one more before and after; NaN
            rows where the nominal is not known (a step to one counts as not there).
        radius: metres, the cap.
        max_turn: radians, in (0, pi / 4).
        max_curvature: 1/m, or None: the turn bound alone.

    Returns:
        ``(..., T)`` metres, of the inner T states (``radius`` for one without a known step).
    """
    nominal = np.asarray(nominal, dtype=np.float64)
    steps = np.linalg.norm(np.diff(nominal, axis=-2), axis=-1)  # (..., T + 1), NaN: unknown
    shorter = np.fmin(steps[..., :-1], steps[..., 1:])
    apart = math.tan(max_turn) * shorter
    if max_curvature is not None:
        turn = max_curvature * shorter
        apart = np.where(turn < max_turn, np.tan(np.fmin(turn, max_turn)) * shorter, apart)
    return np.fmin(0.5 * apart, radius)


def _checked_nominal(nominal: torch.Tensor, dt: float, radius: float) -> torch.Tensor:
    """``nominal`` as float64 ``(B, P, 2)`` metres.

    Raises:
        ValueError: another shape, NaN or inf, or ``dt`` / ``radius`` not finite and > 0.
    """
    nominal = torch.as_tensor(nominal, dtype=torch.float64)
    if nominal.ndim != 3 or nominal.shape[-1] != 2:
        raise ValueError(f"nominal must be (B, P, 2), got {tuple(nominal.shape)}")
    if not torch.isfinite(nominal).all():
        raise ValueError("nominal trajectory contains NaN or inf")
    if not (math.isfinite(radius) and radius > 0):
        raise ValueError(f"radius must be a finite number of metres > 0, got {radius}")
    if not (math.isfinite(dt) and dt > 0):
        raise ValueError(f"dt must be a finite number of seconds > 0, got {dt}")
    return nominal


def _kinematic_bounds(
    nominal: torch.Tensor, dt: float, bounds: dict[str, tuple[float, float]] | None,
    widen: bool,
) -> tuple[tuple[str, ...], torch.Tensor | None, torch.Tensor | None]:
    """(quantities, ``kin_lo (B, Q)``, ``kin_hi (B, Q)``) of :func:`build_constraints`;
    ``((), None, None)`` when no quantity is bounded.

    Raises:
        ValueError: an unknown quantity, or bounds not finite with lo <= hi.
    """
    if not bounds:
        return (), None, None
    unknown = set(bounds) - set(QUANTITIES)
    if unknown:
        raise ValueError(f"unknown kinematic quantities {sorted(unknown)}; known {QUANTITIES}")
    values = kinematics(nominal, dt)
    # a quantity P states cannot define (jerk needs 4) bounds nothing: it is left out
    quantities = tuple(q for q in QUANTITIES if q in bounds and values[q].shape[-1] > 0)
    for q in quantities:
        lo, hi = bounds[q]
        if not (lo <= hi) or not torch.isfinite(torch.tensor([lo, hi])).all():
            raise ValueError(f"bounds[{q!r}] must be finite with lo <= hi, got {(lo, hi)}")
    if not quantities:
        return (), None, None
    B = nominal.shape[0]
    lo = torch.tensor([bounds[q][0] for q in quantities], dtype=torch.float64)
    hi = torch.tensor([bounds[q][1] for q in quantities], dtype=torch.float64)
    kin_lo, kin_hi = lo.expand(B, -1).clone(), hi.expand(B, -1).clone()
    if widen:
        nom_min = torch.stack([values[q].amin(-1) for q in quantities], -1)
        nom_max = torch.stack([values[q].amax(-1) for q in quantities], -1)
        kin_lo = torch.minimum(kin_lo, nom_min - WIDEN)
        kin_hi = torch.maximum(kin_hi, nom_max + WIDEN)
    return quantities, kin_lo, kin_hi


def _checked_corridor(corridor: Corridor, nominal: torch.Tensor) -> tuple[Corridor, torch.Tensor]:
    """(the corridor in float64, ``corridor_slack (B, P)`` metres the nominal needs).

    Raises:
        ValueError: shapes that do not fit ``nominal (B, P, 2)``, or non-finite segments or
            NaN half widths.
    """
    B = nominal.shape[0]
    corridor = Corridor(corridor.segments.double(), corridor.half_width.double())
    if corridor.segments.shape[:1] != (B,) or corridor.segments.shape[2:] != (2, 2) \
            or corridor.half_width.shape != corridor.segments.shape[:2]:
        raise ValueError(f"corridor must be segments ({B}, S, 2, 2) and half_width "
                         f"({B}, S), got {tuple(corridor.segments.shape)} and "
                         f"{tuple(corridor.half_width.shape)}")
    if not torch.isfinite(corridor.segments).all() or torch.isnan(corridor.half_width).any():
        raise ValueError("corridor segments must be finite and half widths not NaN (pad "
                         "with any finite segment and half_width -inf)")
    return corridor, (corridor_excess(corridor, nominal) + WIDEN).clamp(min=0.0)


def _checked_obstacles(
    obstacles: Obstacles, nominal: torch.Tensor
) -> tuple[Obstacles, torch.Tensor]:
    """(the obstacles in float64, ``obstacle_need (B, P)`` metres of clearance asked).

    Raises:
        ValueError: shapes that do not fit ``nominal (B, P, 2)``, non-finite polygons or a
            clearance that is not a finite number >= 0.
    """
    B = nominal.shape[0]
    obstacles = Obstacles(obstacles.polygons.double(), obstacles.valid, obstacles.clearance)
    if obstacles.polygons.shape[:1] != (B,) or obstacles.polygons.shape[-1] != 2 \
            or obstacles.valid.shape != obstacles.polygons.shape[:2]:
        raise ValueError(f"obstacles must be polygons ({B}, O, V, 2) and valid ({B}, O), "
                         f"got {tuple(obstacles.polygons.shape)} and "
                         f"{tuple(obstacles.valid.shape)}")
    if not torch.isfinite(obstacles.polygons).all() or not (
            math.isfinite(obstacles.clearance) and obstacles.clearance >= 0):
        raise ValueError("obstacle polygons must be finite (pad with any finite polygon "
                         "and valid False) and the clearance a finite number >= 0 m")
    nominal_sd = obstacle_distance(obstacles, nominal)
    need = torch.minimum(torch.full_like(nominal_sd, obstacles.clearance), nominal_sd - WIDEN)
    return obstacles, need


def _segment_distance(points: torch.Tensor, segments: torch.Tensor) -> torch.Tensor:
    """``(B, N, 2)`` points, ``(B, S, 2, 2)`` segments -> ``(B, N, S)`` metres."""
    a = segments[:, None, :, 0]
    d = segments[:, None, :, 1] - a
    rel = points[:, :, None] - a
    t = ((rel * d).sum(-1) / (d * d).sum(-1).clamp(min=1e-12)).clamp(0.0, 1.0)
    return torch.linalg.norm(rel - t[..., None] * d, dim=-1)


def corridor_excess(corridor: Corridor, points: torch.Tensor) -> torch.Tensor:
    """How far outside the corridor: ``(B, N, 2)`` -> ``(B, N)`` m (<= 0 inside)."""
    distance = _segment_distance(points, corridor.segments) - corridor.half_width[:, None]
    return distance.amin(-1)


def obstacle_distance(obstacles: Obstacles, points: torch.Tensor) -> torch.Tensor:
    """Signed distance to the nearest obstacle: ``(B, N, 2)`` -> ``(B, N)`` m.

    Positive outside every polygon, negative inside one; +inf without obstacles.
    """
    poly = obstacles.polygons  # (B, O, V, 2)
    start, end = poly, torch.roll(poly, -1, dims=2)
    B, n_poly, V, _ = poly.shape
    segments = torch.stack([start, end], dim=-2).reshape(B, n_poly * V, 2, 2)
    edge_distance = _segment_distance(points, segments).reshape(B, -1, n_poly, V).amin(-1)
    px, py = points[..., 0][:, :, None, None], points[..., 1][:, :, None, None]
    x0, y0 = start[..., 0][:, None], start[..., 1][:, None]
    x1, y1 = end[..., 0][:, None], end[..., 1][:, None]
    straddles = (y0 > py) != (y1 > py)
    x_cross = x0 + (py - y0) * (x1 - x0) / torch.where(y1 == y0, torch.ones_like(y1), y1 - y0)
    inside = ((straddles & (px < x_cross)).sum(-1) % 2) == 1  # (B, N, O)
    signed = torch.where(inside, -edge_distance, edge_distance)
    signed = torch.where(obstacles.valid[:, None], signed, torch.full_like(signed, float("inf")))
    return signed.amin(-1)


def band_step(constraints: Constraints) -> torch.Tensor:
    """``(B,)`` float64 metres: how far one state may move alone before a kinematic band stops it.

    Moving one state by d changes a k-th finite difference of the positions by
    at most C(k, floor(k/2)) d / dt^k (speed k = 1, accelerations 2, jerks 3:
    1, 2 and 3 d / dt^k), so a band of half width h allows about
    d = h dt^k / C(k, floor(k/2)); the smallest over the bounded quantities, at
    most the radius (the radius alone without kinematic bounds) and at least
    ``MIN_BAND_STEP`` of it (a band of nearly zero width, e.g. data without any
    lateral jerk, would otherwise stop every step). A yardstick for step sizes
    (the attack's steps are given in this unit), not a constraint: the
    quantities are magnitudes in a moving frame, so the move that really breaks
    a band can be longer.
    """
    radius = float(constraints.radius)
    step = torch.full((constraints.B,), radius, dtype=torch.float64)
    if not constraints.quantities:
        return step
    half_width = (constraints.kin_hi - constraints.kin_lo).double() / 2  # (B, Q)
    for j, q in enumerate(constraints.quantities):
        k = LAST_STATE_OFFSET[q]
        step = torch.minimum(step, half_width[:, j] * constraints.dt**k / math.comb(k, k // 2))
    return step.clamp(min=MIN_BAND_STEP * radius)


@functools.cache
def _charge_maps(quantities: tuple[str, ...], P: int) -> tuple[torch.Tensor, torch.Tensor]:
    """``(Q (P-1), P)`` 0/1 maps from quantity values to the newest / oldest state involved."""
    T = P - 1
    newest = torch.zeros(len(quantities), T, P, dtype=torch.float32)
    oldest = torch.zeros_like(newest)
    for j, q in enumerate(quantities):
        offset = LAST_STATE_OFFSET[q]
        for i in range(P - offset):
            newest[j, i, i + offset] = 1.0
            oldest[j, i, i] = 1.0
    return newest.reshape(-1, P), oldest.reshape(-1, P)


def charged_violations(
    constraints: Constraints, delta: torch.Tensor
) -> tuple[torch.Tensor, torch.Tensor]:
    """Which states break a constraint, charged to the newest and to the oldest state it involves.

    Args:
        constraints: the sets C_n.
        delta: ``(..., B, P, 2)`` metres, perturbations (leading dims broadcast).

    Returns:
        ``(newest, oldest)``, each ``(..., B, P)`` bool: True at n where a
        constraint whose newest (resp. oldest) state is n fails, with the
        projection's inner :data:`MARGIN`. Per-state constraints (radius,
        frozen, corridor, obstacles) appear in both.
    """
    c = constraints
    positions = c.nominal + delta
    bad = torch.linalg.norm(delta, dim=-1) > c.limit()
    bad = bad | (c.frozen & (delta != 0).any(-1))
    if c.corridor is not None or c.obstacles is not None:
        lead = positions.shape[:-3]
        flat = positions.reshape(-1, c.B, c.P, 2).transpose(0, 1).reshape(c.B, -1, 2)
        geo_bad = torch.zeros(flat.shape[:2], dtype=torch.bool)
        reps = flat.shape[1] // c.P
        if c.corridor is not None:
            slack = c.corridor_slack.repeat(1, reps)
            geo_bad |= corridor_excess(c.corridor, flat) > slack - MARGIN
        if c.obstacles is not None:
            need = c.obstacle_need.repeat(1, reps)
            geo_bad |= obstacle_distance(c.obstacles, flat) < need + MARGIN
        geo_bad = geo_bad.reshape(c.B, -1, c.P).transpose(0, 1).reshape(*lead, c.B, c.P)
        bad = bad | geo_bad
    if not c.quantities:
        return bad, bad
    values = kinematics(positions, c.dt)
    T = c.P - 1
    # (..., B, Q, P-1), NaN-padded (NaN never counts as a violation)
    stacked = torch.stack(
        [torch.nn.functional.pad(values[q], (0, T - values[q].shape[-1]), value=float("nan"))
         for q in c.quantities], -2,
    )
    out = (stacked < c.kin_lo[..., None] + MARGIN) | (stacked > c.kin_hi[..., None] - MARGIN)
    to_newest, to_oldest = _charge_maps(c.quantities, c.P)
    out = out.to(to_newest.dtype).flatten(-2)
    return bad | (out @ to_newest > 0), bad | (out @ to_oldest > 0)


def state_violations(
    constraints: Constraints, delta: torch.Tensor, charge: str = "newest"
) -> torch.Tensor:
    """``(..., B, P)`` bool: :func:`charged_violations` for one ``charge`` (newest/oldest)."""
    newest, oldest = charged_violations(constraints, delta)
    return newest if charge == "newest" else oldest


def is_feasible(constraints: Constraints, delta: torch.Tensor) -> torch.Tensor:
    """``(..., B, P, 2)`` perturbations -> ``(..., B)`` bool, every state permissible."""
    return ~state_violations(constraints, delta).any(-1)
