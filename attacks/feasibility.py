"""Independent feasibility check of adversarial trajectories.

A separate code path from :mod:`attacks.constraints`: plain numpy float64
kinematics written again from their definition, and shapely geometry for the
corridor and obstacles. It checks the *stored* bounds (the ones written to
``cases.npz``) exactly, without the projection's inner margin, and says per
case which constraint failed.
"""

from __future__ import annotations

import argparse
import sys
import zipfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import shapely

_STILL = 1e-5  # m/s; below this the direction of motion falls back to the x axis


def numpy_kinematics(positions: np.ndarray, dt: float) -> dict[str, np.ndarray]:
    """Speed, lon/lat acceleration and jerk of ``(N, T, 2)`` metres.

    Returns ``speed (N, T-1)`` m/s, ``lon_acc``/``lat_acc (N, T-2)`` m/s^2 (on the
    unit vector of the sum of the two velocities and its left normal) and
    ``lon_jerk``/``lat_jerk (N, T-3)`` m/s^3.
    """
    p = np.asarray(positions, dtype=np.float64)
    v = (p[:, 1:] - p[:, :-1]) / dt
    a = (v[:, 1:] - v[:, :-1]) / dt
    s = v[:, 1:] + v[:, :-1]
    n = np.hypot(s[..., 0], s[..., 1])
    ux = np.where(n > _STILL, s[..., 0] / np.maximum(n, _STILL), 1.0)
    uy = np.where(n > _STILL, s[..., 1] / np.maximum(n, _STILL), 0.0)
    lon = a[..., 0] * ux + a[..., 1] * uy
    lat = ux * a[..., 1] - uy * a[..., 0]
    return {
        "speed": np.hypot(v[..., 0], v[..., 1]),
        "lon_acc": lon,
        "lat_acc": lat,
        "lon_jerk": np.diff(lon, axis=1) / dt,
        "lat_jerk": np.diff(lat, axis=1) / dt,
    }


@dataclass(frozen=True)
class FeasibilityReport:
    """Result of :func:`check_trajectories`.

    Attributes:
        passed: ``(N,)`` bool.
        failures: one line per failed (case, constraint), e.g.
            ``"case 3: lat_acc 4.71 outside [-4.02, 4.02] m/s^2"``.
    """

    passed: np.ndarray
    failures: tuple[str, ...]

    @property
    def pass_rate(self) -> float:
        """Fraction of cases that pass (1.0 for an empty set)."""
        return float(self.passed.mean()) if self.passed.size else 1.0


Failure = tuple[int, str]
"""(case index, what failed) of :func:`check_trajectories`."""


def check_trajectories(
    nominal: np.ndarray,
    perturbed: np.ndarray,
    dt: float,
    radius: float | np.ndarray,
    quantities: tuple[str, ...] = (),
    bounds_lo: np.ndarray | None = None,
    bounds_hi: np.ndarray | None = None,
    frozen: np.ndarray | None = None,
    corridors: list | None = None,
    corridor_slack: np.ndarray | None = None,
    obstacles: list | None = None,
    obstacle_need: np.ndarray | None = None,
    band: dict[str, tuple[float, float]] | None = None,
    widen: float = 0.0,
) -> FeasibilityReport:
    """Check every perturbed trajectory against its permissible sets.

    Args:
        nominal, perturbed: ``(N, P, 2)`` metres.
        dt: seconds between states.
        radius: metres of allowed displacement per state, or ``(N, P)`` metres, each
            state's own.
        quantities: names of the bounded kinematic quantities.
        bounds_lo, bounds_hi: ``(N, len(quantities))`` SI units, per case.
        frozen: ``(N, P)`` bool, states that must equal the nominal exactly.
        corridors: per case a shapely geometry of the drivable corridor, or None.
        corridor_slack: ``(N, P)`` metres allowed outside the corridor.
        obstacles: per case a list of shapely polygons.
        obstacle_need: ``(N, P)`` metres of signed distance each state must keep.
        band: the dataset's bounds (e.g. mu +/- 3 sigma) per quantity; if given,
            the stored per-case bounds must be exactly that band widened only
            as far as the nominal's own values +/- ``widen`` need.
    """
    nominal = np.asarray(nominal, dtype=np.float64)
    perturbed = np.asarray(perturbed, dtype=np.float64)
    limits = {"radius": np.asarray(radius, dtype=np.float64), "bounds_lo": bounds_lo,
              "bounds_hi": bounds_hi, "corridor_slack": corridor_slack,
              "obstacle_need": obstacle_need}
    for name, value in limits.items():  # NaN compares False: it would pass everything
        if value is not None and not np.isfinite(np.asarray(value, dtype=np.float64)).all():
            raise ValueError(f"{name} must be finite, got NaN or inf")
    found = _motion_failures(nominal, perturbed, radius, frozen)
    if quantities:
        found += _kinematic_failures(perturbed, dt, quantities, bounds_lo, bounds_hi)
    if band is not None:
        found += _band_failures(nominal, dt, quantities, bounds_lo, bounds_hi, band, widen)
    if corridors is not None:
        found += _corridor_failures(perturbed, corridors, corridor_slack)
    if obstacles is not None:
        found += _obstacle_failures(perturbed, obstacles, obstacle_need)
    passed = np.ones(nominal.shape[0], dtype=bool)
    for case, _ in found:
        passed[case] = False
    return FeasibilityReport(passed=passed,
                             failures=tuple(f"case {case}: {text}" for case, text in found))


def _motion_failures(nominal: np.ndarray, perturbed: np.ndarray, radius: float | np.ndarray,
                     frozen: np.ndarray | None) -> list[Failure]:
    """Non-finite positions, states moved more than ``radius`` metres, moved frozen states."""
    found: list[Failure] = []
    if not np.isfinite(perturbed).all():
        for case in np.nonzero(~np.isfinite(perturbed).all(axis=(1, 2)))[0]:
            found.append((int(case), "non-finite position"))
    shift = np.hypot(*(perturbed - nominal).transpose(2, 0, 1))
    limit = np.broadcast_to(np.asarray(radius, dtype=np.float64), shift.shape)
    for case, state in zip(*np.nonzero(shift > limit), strict=True):
        found.append((int(case), f"state {state} moved {shift[case, state]:.4f} m > "
                                 f"{limit[case, state]:g} m"))
    if frozen is not None:
        moved = np.asarray(frozen) & (perturbed != nominal).any(-1)
        for case, state in zip(*np.nonzero(moved), strict=True):
            found.append((int(case), f"frozen state {state} moved"))
    return found


def _kinematic_failures(perturbed: np.ndarray, dt: float, quantities: tuple[str, ...],
                        bounds_lo: np.ndarray, bounds_hi: np.ndarray) -> list[Failure]:
    """Cases with a kinematic value outside their ``(N, Q)`` bounds (the first such value)."""
    found: list[Failure] = []
    values = numpy_kinematics(perturbed, dt)
    for j, q in enumerate(quantities):
        lo, hi = bounds_lo[:, j, None], bounds_hi[:, j, None]
        out = (values[q] < lo) | (values[q] > hi)
        for case in np.nonzero(out.any(-1))[0]:
            worst = values[q][case][out[case]][0]
            found.append((int(case),
                          f"{q} {worst:.3f} outside [{lo[case, 0]:.3f}, {hi[case, 0]:.3f}]"))
    return found


def _band_failures(nominal: np.ndarray, dt: float, quantities: tuple[str, ...],
                   bounds_lo: np.ndarray, bounds_hi: np.ndarray,
                   band: dict[str, tuple[float, float]], widen: float) -> list[Failure]:
    """Cases whose stored bounds are not ``band`` widened to the nominal (1e-6 tolerance)."""
    found: list[Failure] = []
    nominal_values = numpy_kinematics(nominal, dt)
    for j, q in enumerate(quantities):
        lo = np.minimum(band[q][0], nominal_values[q].min(-1) - widen)
        hi = np.maximum(band[q][1], nominal_values[q].max(-1) + widen)
        wrong = ~(np.isclose(bounds_lo[:, j], lo, rtol=0, atol=1e-6)
                  & np.isclose(bounds_hi[:, j], hi, rtol=0, atol=1e-6))
        for case in np.nonzero(wrong)[0]:
            found.append((int(case), f"stored {q} bounds are not the band widened to the nominal"))
    return found


def _corridor_failures(perturbed: np.ndarray, corridors: list,
                       corridor_slack: np.ndarray) -> list[Failure]:
    """States farther outside their case's corridor than ``corridor_slack (N, P)`` metres."""
    found: list[Failure] = []
    for case, geometry in enumerate(corridors):
        for state, point in enumerate(shapely.points(perturbed[case])):
            excess = geometry.distance(point)
            if excess > corridor_slack[case, state]:
                found.append((case, f"state {state} {excess:.4f} m outside the corridor"))
    return found


def _obstacle_failures(perturbed: np.ndarray, obstacles: list,
                       obstacle_need: np.ndarray) -> list[Failure]:
    """States whose signed distance to a polygon is below ``obstacle_need (N, P)`` metres."""
    found: list[Failure] = []
    for case, polygons in enumerate(obstacles):
        for state, point in enumerate(shapely.points(perturbed[case])):
            for polygon in polygons:
                inside = polygon.contains(point)
                sd = -polygon.exterior.distance(point) if inside else polygon.distance(point)
                if sd < obstacle_need[case, state]:
                    found.append((case, f"state {state} {sd:.4f} m from an obstacle"))
    return found


def check_cases_file(path: Path) -> FeasibilityReport:
    """Re-check a ``cases.npz`` written by ``python -m attacks.evaluate``."""
    try:
        cases = np.load(path)
        arrays = {key: cases[key] for key in (
            "nominal", "perturbed", "dt", "radius", "quantities", "bounds_lo", "bounds_hi")}
    except (OSError, KeyError, ValueError, zipfile.BadZipFile, EOFError) as error:
        raise ValueError(f"{path}: not a cases.npz of attacks.evaluate ({error})") from error
    for key in ("nominal", "perturbed", "dt", "radius", "bounds_lo", "bounds_hi"):
        if not np.all(np.isfinite(arrays[key])):  # NaN compares False: it would pass every check
            raise ValueError(f"{path}: field {key!r} holds NaN or inf")
    N, P = arrays["nominal"].shape[:2]
    Q = len(arrays["quantities"])
    expected = {"nominal": (N, P, 2), "perturbed": (N, P, 2), "bounds_lo": (N, Q),
                "bounds_hi": (N, Q)}
    for key, shape in expected.items():
        if arrays[key].shape != shape:
            raise ValueError(f"{path}: field {key!r} has shape {arrays[key].shape}, expected "
                             f"{shape} (from nominal and quantities)")
    return check_trajectories(
        arrays["nominal"], arrays["perturbed"], float(arrays["dt"]), float(arrays["radius"]),
        tuple(str(q) for q in arrays["quantities"]), arrays["bounds_lo"], arrays["bounds_hi"],
    )


def main(argv: list[str] | None = None) -> int:
    """``python -m attacks.feasibility CASES.npz ...``: pass rate per file; every file is
    checked; exit 2 if a file is not a readable cases.npz, else 1 if any case fails."""
    parser = argparse.ArgumentParser(prog="python -m attacks.feasibility", description=main.__doc__)
    parser.add_argument("files", type=Path, nargs="+")
    args = parser.parse_args(argv)
    unreadable = infeasible = False
    for path in args.files:
        try:
            report = check_cases_file(path)
        except ValueError as error:
            print(f"error: {error}", file=sys.stderr)
            unreadable = True
            continue
        print(f"{path}: {report.passed.sum()}/{report.passed.size} feasible "
              f"({100 * report.pass_rate:.1f} %)")
        for line in report.failures:
            print(f"  {line}")
        infeasible |= report.pass_rate < 1.0
    return 2 if unreadable else int(infeasible)


if __name__ == "__main__":
    sys.exit(main())
