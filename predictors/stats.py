"""Kinematic statistics (mu, sigma) of a dataset's vehicles.

The attack's constraint sets are mu -/+ k sigma of each quantity of
:data:`predictors.kinematics.QUANTITIES` (TA4TP: k = 3). Values are pooled
over every contiguous run (no missing frame) of at least 4 frames of every
vehicle track (types 1-2), parked vehicles included, computed with
:func:`predictors.kinematics.kinematics` in SI units (m/s, m/s^2, m/s^3).
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from predictors.apolloscape import VEHICLE_TYPES, Tracks
from predictors.kinematics import QUANTITIES, UNITS, kinematics

SHIPPED_DIR = Path(__file__).resolve().parent / "stats"
_MIN_RUN = 4


@dataclass(frozen=True)
class KinematicStats:
    """Mean, standard deviation and sample count of each kinematic quantity (SI units)."""

    mean: dict[str, float]
    std: dict[str, float]
    count: dict[str, int]

    def bounds(self, k: float = 3.0) -> dict[str, tuple[float, float]]:
        """Quantity -> (mu - k sigma, mu + k sigma), SI units."""
        return {
            q: (self.mean[q] - k * self.std[q], self.mean[q] + k * self.std[q]) for q in self.mean
        }

    def to_json(self) -> dict:
        """JSON-serialisable form (also records the units)."""
        return {"mean": self.mean, "std": self.std, "count": self.count, "units": dict(UNITS)}

    @classmethod
    def from_json(cls, d: dict) -> KinematicStats:
        """Inverse of :meth:`to_json`.

        Raises:
            ValueError: a field or quantity is missing or a value is not finite.
        """
        for field in ("mean", "std", "count"):
            if not isinstance(d.get(field), dict):
                raise ValueError(f"kinematic stats: field {field!r} missing or not a mapping")
            missing = [q for q in QUANTITIES if q not in d[field]]
            if missing:
                raise ValueError(f"kinematic stats: field {field!r} lacks {missing}")
        mean = {q: float(d["mean"][q]) for q in QUANTITIES}
        std = {q: float(d["std"][q]) for q in QUANTITIES}
        bad = [q for q in QUANTITIES if not (np.isfinite(mean[q]) and np.isfinite(std[q]))]
        if bad:
            raise ValueError(f"kinematic stats: non-finite mean/std for {bad}")
        return cls(mean=mean, std=std, count={q: int(d["count"][q]) for q in QUANTITIES})


def _vehicle_runs(tracks: Tracks) -> Iterable[np.ndarray]:
    """Yield ``(T, 2)`` metres: contiguous runs (T >= 4) of every vehicle track."""
    is_vehicle = np.isin(tracks.object_type, VEHICLE_TYPES)
    for object_id in np.unique(tracks.object_id[is_vehicle]):
        rows = np.flatnonzero((tracks.object_id == object_id) & is_vehicle)
        frames = tracks.frame[rows]
        breaks = np.flatnonzero(np.diff(frames) != 1) + 1
        for run in np.split(rows, breaks):
            if len(run) >= _MIN_RUN:
                yield tracks.xy[run]


def compute_stats(all_tracks: Iterable[Tracks], dt: float) -> KinematicStats:
    """Pool the kinematics of every vehicle run of ``all_tracks``.

    Raises:
        ValueError: no vehicle run of at least 4 frames.
    """
    pooled: dict[str, list[np.ndarray]] = {q: [] for q in QUANTITIES}
    for tracks in all_tracks:
        for run in _vehicle_runs(tracks):
            values = kinematics(torch.from_numpy(run), dt)
            for q in QUANTITIES:
                pooled[q].append(values[q].numpy())
    if not pooled["speed"]:
        raise ValueError("kinematic stats: no vehicle track of at least 4 consecutive frames")
    arrays = {q: np.concatenate(pooled[q]) for q in QUANTITIES}
    return KinematicStats(
        mean={q: float(arrays[q].mean()) for q in QUANTITIES},
        std={q: float(arrays[q].std()) for q in QUANTITIES},
        count={q: int(arrays[q].size) for q in QUANTITIES},
    )


def load_stats(data: str) -> KinematicStats:
    """The shipped statistics of dataset ``data`` (``predictors/stats/<data>.json``, test split).

    Raises:
        FileNotFoundError: nothing shipped for ``data``; the message lists what is.
    """
    path = SHIPPED_DIR / f"{data}.json"
    if not path.is_file():
        known = sorted(p.stem for p in SHIPPED_DIR.glob("*.json"))
        raise FileNotFoundError(f"no shipped kinematic stats {path}; shipped: {known}")
    try:
        return KinematicStats.from_json(json.loads(path.read_text()))
    except (ValueError, json.JSONDecodeError) as error:
        raise ValueError(f"{path}: {error}") from error
