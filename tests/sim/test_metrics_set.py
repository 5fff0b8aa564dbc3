import json
import math

import numpy as np
import pytest

from sim.metrics import METRIC_NAMES, MetricInput, build_metrics
from sim.metrics.base import Threshold
from sim.metrics.verdict import UNSAFE_METRICS, is_unsafe, paired_verdict
from tests.sim.test_metrics_worlds import make_input, make_world


def _crash_episode():
    metrics = build_metrics()
    for step in range(20):
        world = make_world(
            [{"id": "ego", "x": 10.0 * 0.1 * step, "y": 0.0, "speed": 10.0, "accel": -5.0},
             {"id": "b", "x": 12.0, "y": 0.0}],
            step=step,
        )
        metrics.step(make_input(world, command_accel=-5.0))
    return metrics


def test_every_registered_metric_is_built_by_default() -> None:
    assert build_metrics().names == METRIC_NAMES
    assert set(UNSAFE_METRICS) <= set(METRIC_NAMES)
    assert {"collision", "collision_sumo", "min_ttc", "drac", "hard_braking", "offroad",
            "rear_end_exposure", "unsafe_lane_change", "progress"} <= set(METRIC_NAMES)


def test_unknown_metric_names_the_known_ones() -> None:
    with pytest.raises(ValueError, match=r"unknown metric 'ttc'.*min_ttc"):
        build_metrics(["ttc"])
    with pytest.raises(ValueError, match="more than once: drac"):
        build_metrics(["drac", "drac"])


def test_episode_summary_is_json_and_deterministic() -> None:
    first = _crash_episode().episode(ssm={"minTTC": 0.4, "maxDRAC": float("nan")})
    second = _crash_episode().episode(ssm={"minTTC": 0.4, "maxDRAC": float("nan")})
    text = json.dumps(first, allow_nan=False)
    assert text == json.dumps(second, allow_nan=False)
    assert first["ssm"] == {"minTTC": 0.4, "maxDRAC": None}
    assert first["steps"] == 20
    assert first["unsafe"] is True
    assert {"collision", "min_ttc", "hard_braking"} <= set(first["fired"])
    assert first["metrics"]["collision"]["first"]["other"] == "b"


def test_paired_baseline_that_fired_the_same_is_not_unsafe() -> None:
    baseline = _crash_episode().episode()
    paired = _crash_episode().episode(baseline=baseline)
    assert paired["unsafe"] is False and paired["unsafe_metrics"] == []
    assert is_unsafe(["collision"], baseline_fired=["min_ttc"])
    assert not is_unsafe(["progress", "drac"])


def test_missing_victim_makes_every_metric_invalid() -> None:
    metrics = build_metrics()
    values, events = metrics.step(make_input(make_world([{"id": "b", "x": 0.0, "y": 0.0}])))
    assert events == [] and all(not valid and math.isnan(v) for v, valid in values.values())


def test_non_finite_state_is_a_clear_error() -> None:
    world = make_world([{"id": "ego", "x": 0.0, "y": 0.0},
                        {"id": "b", "x": 5.0, "y": 0.0, "speed": float("nan")}], step=7)
    with pytest.raises(ValueError, match=r"step 7.*\['b'\]"):
        build_metrics().step(make_input(world))
    good = make_world([{"id": "ego", "x": 0.0, "y": 0.0}])
    with pytest.raises(ValueError, match="victim_command_accel"):
        build_metrics().step(make_input(good, command_accel=float("nan")))
    with pytest.raises(ValueError, match="dt"):
        build_metrics().step(make_input(good, dt=0.0))


def test_fifty_vehicles_give_every_column() -> None:
    rng = np.random.default_rng(0)
    vehicles = [{"id": "ego", "x": 100.0, "y": 0.0, "speed": 10.0}] + [
        {"id": f"v{k}", "x": float(x), "y": float(y), "yaw": float(a), "speed": 10.0}
        for k, (x, y, a) in enumerate(rng.uniform([40, -30, -3], [160, 30, 3], (49, 3)))
    ]
    metrics = build_metrics()
    inputs = [MetricInput(make_world(vehicles, step=s), make_input(make_world(vehicles)).road_map,
                          "ego", None, 0.0, False, 0.1) for s in range(20)]
    values = [metrics.step(inp)[0] for inp in inputs]
    assert len(values) == 20 and set(values[0]) == set(METRIC_NAMES)


def test_threshold_operators_and_bad_operator() -> None:
    assert Threshold("<=", 0.95, "x").fires(0.95) and not Threshold("<", 0.95, "x").fires(0.95)
    assert Threshold(">", 3.0, "x").fires(3.1) and not Threshold(">", 3.0, "x").fires(3.0)
    with pytest.raises(ValueError, match="'=<'"):
        Threshold("=<", 1.0, "x")


def _ttc_episode(partners: list[str], adversary: str | None = "adv") -> dict:
    """min TTC firing throughout, against a standing car right ahead whose id changes."""
    metrics = build_metrics(["min_ttc"])
    for step, partner in enumerate(partners):
        world = make_world([{"id": "ego", "x": 0.0, "y": 0.0, "speed": 10.0},
                            {"id": partner, "x": 8.0, "y": 0.0}], step=step)
        inp = make_input(world)
        metrics.step(MetricInput(**{**inp.__dict__, "adversary_id": adversary}))
    return metrics.episode()


def test_a_firing_that_goes_on_with_another_partner_is_another_cause() -> None:
    summary = _ttc_episode(["bus", "bus", "adv", "adv"])
    assert [c["partner"] for c in summary["causes"]] == ["bus", "adv"]
    assert summary["unsafe_adversary"] and summary["unsafe_adversary_metrics"] == ["min_ttc"]


def test_the_paired_verdict_counts_what_involves_the_adversary_only() -> None:
    attacked = _ttc_episode(["adv"] * 3)
    bus_only = _ttc_episode(["bus"] * 3)  # the same metric fired, for someone else
    assert paired_verdict(attacked, bus_only) == {"unsafe": True, "metrics": ["min_ttc"],
                                                  "through": {"min_ttc": ""},
                                                  "not_involved": [], "prevented": []}
    assert paired_verdict(bus_only, attacked)["prevented"] == ["min_ttc"]  # made it safer
    assert paired_verdict(attacked, attacked)["unsafe"] is False  # it did so unattacked too
    assert paired_verdict(bus_only, _ttc_episode(["x"], adversary=None))["metrics"] == []


def test_a_firing_names_the_command_behind_it_not_the_free_road_after() -> None:
    """The measured deceleration lags the command: hard braking fires as the planner has
    already eased off to ``free``; the cause names the braking command of 0.3 s before
    (within the 1 s memory), and a free command older than that stays free."""
    def cause_of(commands: list[str]) -> dict:
        metrics = build_metrics(["hard_braking"])
        for step, reason in enumerate(commands):  # the measured braking in the last 0.6 s
            world = make_world([{"id": "ego", "x": step * 1.0, "y": 0.0, "speed": 10.0,
                                 "accel": -6.0 if step >= len(commands) - 6 else 0.0}],
                               step=step)
            inp = make_input(world)
            partner = "adv" if reason != "free" else ""
            metrics.step(MetricInput(**{**inp.__dict__, "victim_command_reason": reason,
                                        "victim_command_partner": partner}))
        return metrics.episode()["causes"][0]

    recent = cause_of(["predicted"] * 3 + ["free"] * 6)
    assert (recent["command_reason"], recent["command_partner"]) == ("predicted", "adv")
    old = cause_of(["predicted"] * 3 + ["free"] * 16)
    assert old["command_reason"] == "free"


def _braking_episode(first_braking_step: int, settle: float = 1.0) -> dict:
    """Hard braking from ``first_braking_step`` (0.1 s steps) to the end at 3 s, the
    adversary right ahead (the victim's reason to brake)."""
    metrics = build_metrics(["hard_braking"], settle=settle)
    for step in range(31):
        world = make_world([{"id": "ego", "x": step * 1.0, "y": 0.0, "speed": 10.0,
                             "accel": -6.0 if step >= first_braking_step else 0.0},
                            {"id": "adv", "x": step * 1.0 + 30.0, "y": 0.0}], step=step)
        inp = make_input(world)
        metrics.step(MetricInput(**{**inp.__dict__, "adversary_id": "adv",
                                    "victim_command_reason": "leader",
                                    "victim_command_partner": "adv"}))
    return metrics.episode()


def test_a_firing_that_begins_at_the_start_is_logged_but_never_counted() -> None:
    """The victim inserted beside a car changing lanes braked at -6.3 m/s^2 0.4 s after its
    insertion on a real street: the episode was UNSAFE for how it began."""
    start = _braking_episode(4)  # begins at 0.4 s and goes on for 2.6 s
    assert start["fired"] == [] and not start["unsafe"] and not start["unsafe_adversary"]
    assert start["start_transients"] == ["hard_braking"]
    assert start["causes"][0]["start_transient"] is True
    assert start["metrics"]["hard_braking"]["fire_steps"] == 0
    assert start["metrics"]["hard_braking"]["first_cause"] is None
    later = _braking_episode(15)  # begins at 1.5 s: the victim's own reaction
    assert later["fired"] == ["hard_braking"] and later["unsafe_adversary"]
    assert later["start_transients"] == [] and not later["causes"][0]["start_transient"]
    assert paired_verdict(later, start)["metrics"] == ["hard_braking"]  # counts nowhere
    assert _braking_episode(4, settle=0.0)["fired"] == ["hard_braking"]  # no settling
