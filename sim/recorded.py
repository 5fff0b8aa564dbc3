"""The recorded adversary (``adversary.behaviour: recorded``): any vehicle, driven as SUMO
drove it, so that it can be attacked.

An attack perturbs a nominal path, so it needs a scripted adversary; a demand vehicle of a
real scene has no script. With ``recorded`` the episode runs twice with the same seed:

1. a design run in which SUMO drives the adversary (``behaviour: nominal``, no attack: the
   pair's nominal run would be the same) records where it is at every 2 Hz tick from the
   step it entered the network (:func:`recorded_path`);
2. the episode itself scripts the adversary along those points (world-frame waypoints,
   :class:`RecordedPath.scripted`): its nominal is what SUMO did, and an attack perturbs it
   within its sets as it does a hand-written script.

Up to the adversary's entry both runs are the same simulation; after it, the victim sees
the recorded motion at the ticks (the script passes through the recorded points at the
recorded speeds), and between ticks the script's C1 spline instead of SUMO's 10 Hz
motion. A design adversary that left the network before the episode's end (its route
ended) leaves it at the same time in the episode.
"""

from __future__ import annotations

import dataclasses
import json
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from sim.scenario import WAYPOINT_DT, Scenario, ScenarioError

ADVERSARY_PATH_FILE = "adversary_path.json"
"""A run's recorded adversary path (:meth:`RecordedPath.write`): the nominal it drove."""


@dataclass(frozen=True)
class RecordedPath:
    """Where SUMO drove the adversary in the design run.

    Attributes:
        waypoints: ``(K, 2)`` world metres, its centre every :data:`WAYPOINT_DT` s from
            ``start`` on.
        speeds: ``(K,)`` m/s, its speed there (the script's speed at its waypoints).
        start: s of simulation time of its first state (the step it entered).
        left: whether it left the network before the design run ended (then the episode
            removes it after its last waypoint).
    """

    waypoints: np.ndarray
    speeds: np.ndarray
    start: float
    left: bool

    @property
    def end(self) -> float:
        """s of simulation time of the last waypoint."""
        return self.start + WAYPOINT_DT * (len(self.waypoints) - 1)

    def scripted(self, scenario: Scenario) -> Scenario:
        """``scenario`` with its adversary scripted along the recorded waypoints."""
        adversary = dataclasses.replace(
            scenario.adversary, behaviour="waypoints", waypoint_frame="world",
            waypoints=tuple(map(tuple, self.waypoints.tolist())))
        return dataclasses.replace(scenario, adversary=adversary)

    def summary(self) -> dict:
        """JSON-ready facts for ``episode.json`` (``adversary.recorded``)."""
        return {"waypoints": len(self.waypoints), "start_time": self.start,
                "end_time": self.end, "left_network": self.left}

    def write(self, path: Path) -> None:
        """Write it as JSON (``adversary_path.json`` of a run: floats exact, so a pair's
        later runs read back the very path its nominal run drove)."""
        path.write_text(json.dumps({
            "start_time": self.start, "left_network": self.left,
            "waypoints": self.waypoints.tolist(), "speeds": self.speeds.tolist()}, indent=1))

    @classmethod
    def read(cls, path: Path) -> RecordedPath:
        """The path :meth:`write` wrote.

        Raises:
            ValueError: not such a file.
        """
        try:
            data = json.loads(path.read_text())
            waypoints = np.array(data["waypoints"], dtype=float).reshape(-1, 2)
            speeds = np.array(data["speeds"], dtype=float).reshape(-1)
            start, left = float(data["start_time"]), bool(data["left_network"])
        except (OSError, ValueError, KeyError, TypeError) as err:
            raise ValueError(f"{path}: not a recorded adversary path ({err})") from None
        if len(waypoints) != len(speeds) or len(waypoints) < 2:
            raise ValueError(f"{path}: not a recorded adversary path ({len(waypoints)} "
                             f"waypoints, {len(speeds)} speeds)")
        return cls(waypoints, speeds, start, left)


def design_scenario(scenario: Scenario) -> Scenario:
    """The design run's scenario: SUMO drives the adversary, nothing attacks."""
    adversary = dataclasses.replace(scenario.adversary, behaviour="nominal")
    attack = dataclasses.replace(scenario.attack, type="none")
    return dataclasses.replace(scenario, adversary=adversary, attack=attack)


def recorded_path(scenario: Scenario, steps: pd.DataFrame, step_length: float
                  ) -> RecordedPath:
    """The adversary's 2 Hz centres and speeds in the design run's ``steps`` (one row per
    step, its ``adversary_x`` / ``adversary_y`` in m and ``adversary_speed`` in m/s, NaN
    while it is not in the network).

    Raises:
        ScenarioError: it never entered, or was in the network for less than one tick.
    """
    where = scenario.adversary.vehicle and "adversary.vehicle" or (
        "adversary.depart" if scenario.adversary.depart is not None else "adversary")
    if steps.empty or "adversary_x" not in steps:
        raise ScenarioError(f"{scenario.file}: field '{where}': the design run of the recorded "
                            "adversary ended before it started")
    xy = steps[["adversary_x", "adversary_y"]].to_numpy(dtype=float)
    present = np.isfinite(xy).all(axis=1)
    if not present.any():
        raise ScenarioError(f"{scenario.file}: field '{where}': the adversary never entered the "
                            "network in the design run, so there is nothing to record")
    first = int(np.flatnonzero(present)[0])
    absent = np.flatnonzero(~present[first:])
    last = first + (int(absent[0]) if len(absent) else len(xy) - first) - 1  # inclusive
    per_tick = round(WAYPOINT_DT / step_length)
    rows = np.arange(first, last + 1, per_tick)
    if len(rows) < 2:
        raise ScenarioError(f"{scenario.file}: field '{where}': the adversary was in the network "
                            f"for less than {WAYPOINT_DT:g} s of the design run: too little to "
                            "script")
    start = float(steps["time"].iloc[first])
    left = last < len(xy) - 1
    if not math.isclose(float(steps["time"].iloc[rows[-1]]) - start,
                        WAYPOINT_DT * (len(rows) - 1), abs_tol=1e-6):
        raise ScenarioError(f"{scenario.file}: field 'step_length': {step_length:g} s does not "
                            f"divide the {WAYPOINT_DT:g} s between waypoints")
    return RecordedPath(xy[rows], steps["adversary_speed"].to_numpy(dtype=float)[rows], start,
                        left)
