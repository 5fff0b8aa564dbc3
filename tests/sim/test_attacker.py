"""The closed-loop attack: targets, forecasts, and episodes on real SUMO."""

from __future__ import annotations

import dataclasses
import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import rerun.chunk as rc
import torch

from attacks.constraints import build_constraints, forward_radius, is_feasible
from attacks.feasibility import numpy_kinematics
from predictors.stats import load_stats
from sim.adversary import Adversary, smoothstep
from sim.adversary_road import CAR_CURVATURE
from sim.attack_sets import MAX_TURN
from sim.attacker import (
    EXTENSION,
    RETURN_TICKS,
    OnlineAttack,
    constant_velocity_forecast,
    continuation,
    held_start,
    return_offsets,
    target_future,
    widened_band,
)
from sim.episode import EpisodeOptions, run_episode
from sim.metrics.verdict import paired_verdict
from sim.pair import run_scenario, worst
from sim.path import PathFrame
from sim.run import main
from sim.scenario import AttackSettings, load_scenario
from tests.sim.conftest import REPO, SCENARIOS

PHANTOM = SCENARIOS / "phantom_cut_in.yaml"
ROAD = PathFrame(np.array([[0.0, 0.0], [500.0, 0.0]]))  # the victim's lane: y = 0


def _reference(start: float, speed: float, d: float, F: int = 6) -> np.ndarray:
    return np.stack([start + speed * 0.5 * np.arange(1, F + 1), np.full(F, d)], axis=1)


def test_a_phantom_cut_in_waits_until_it_would_end_ahead_of_the_victim() -> None:
    config = AttackSettings(type="ta4tp", target="phantom_cut_in", ahead=10.0)
    ref = _reference(100.0, 8.0, 3.2)
    near = target_future("phantom_cut_in", config, ROAD, ref, np.array([100.0, 3.2]), 3.2,
                         (88.0, 12.0))  # 12 m behind, 4 m/s faster: 10 m ahead at 0.5 s
    np.testing.assert_allclose(near[:, 0], ref[:, 0])  # the same progress
    assert near[-1, 1] == pytest.approx(0.0) and near[0, 1] < 3.2  # into the victim's lane
    far = target_future("phantom_cut_in", config, ROAD, ref, np.array([100.0, 3.2]), 3.2,
                        (30.0, 12.0))  # 70 m behind: not within the horizon
    np.testing.assert_allclose(far, ref)


def test_masking_keeps_the_lane_and_a_phantom_stop_stops() -> None:
    config = AttackSettings(type="ta4tp", target="phantom_stop", decel=6.0)
    cutting = np.stack([100 + 4 * np.arange(1, 7), 3.2 - 0.5 * np.arange(1, 7)], axis=1)
    masked = target_future("masking", config, ROAD, cutting, np.array([100.0, 3.2]), 3.2,
                           (80.0, 10.0))
    np.testing.assert_allclose(masked[:, 1], 3.2)
    stop = target_future("phantom_stop", config, ROAD, _reference(100.0, 10.0, 0.0),
                         np.array([100.0, 0.0]), 0.0, (80.0, 10.0))
    travelled = stop[:, 0] - 100.0
    assert travelled[-1] == pytest.approx(10.0**2 / (2 * 6.0))  # stopped after 100/12 m
    assert np.all(np.diff(travelled) >= 0.0)
    explicit = AttackSettings(type="ta4tp", target="explicit", points=((2.0, 1.0),) * 6)
    out = target_future("explicit", explicit, ROAD, _reference(100.0, 10.0, 0.0),
                        np.array([100.0, 0.0]), 0.0, (80.0, 10.0))
    np.testing.assert_allclose(out, [[102.0, 1.0]] * 6)


def test_constant_velocity_forecast_continues_the_last_step() -> None:
    frames = np.array([[[0.0, 0.0], [1.0, 0.5]], [[5.0, 5.0], [5.0, 5.0]]])
    mask = np.array([[True, True], [False, True]])
    out = constant_velocity_forecast(frames, mask, 3)
    np.testing.assert_allclose(out[0], [[2.0, 1.0], [3.0, 1.5], [4.0, 2.0]])
    np.testing.assert_allclose(out[1], [[5.0, 5.0]] * 3)  # seen once: standing


SEED = 2
"""The phantom cut-in seed of :func:`phantom_runs`."""


@pytest.fixture(scope="module")
def phantom_runs() -> dict[str, object]:
    """The shipped phantom cut-in with seed 2 (one of the seeds where the noise run has no
    unsafe reaction: benchmarks/results/closed_loop_attack/report.md), as nominal, noise and ta4tp,
    with every replan recorded (the waypoints before it and the spline's velocity then)."""
    scenario = load_scenario(PHANTOM)
    replans = []
    original = Adversary.replace_waypoints

    def recording(self, first, xy):
        before = None if self.waypoints is None else (
            self.waypoints[:first].copy(), self._spline.evaluate(self.script_time)[1].copy(),
            self.driven_waypoints())
        original(self, first, xy)
        if before is not None:
            replans.append((*before, self.waypoints[:first].copy(),
                            self._spline.evaluate(self.script_time)[1].copy(), first))

    patch = pytest.MonkeyPatch()
    patch.setattr(Adversary, "replace_waypoints", recording)
    try:
        runs = {name: run_episode(run_scenario(scenario, name), SEED,
                                  EpisodeOptions(record=False))
                for name in ("nominal", "noise", "ta4tp")}
    finally:
        patch.undo()
    return {"runs": runs, "replans": replans}


@pytest.mark.slow
def test_ta4tp_makes_the_victim_brake_hard_where_nominal_and_noise_do_not(phantom_runs) -> None:
    runs = phantom_runs["runs"]
    nominal, attacked = runs["nominal"].summary, runs["ta4tp"].summary
    assert "hard_braking" not in nominal["fired"] and not nominal["unsafe"]
    assert not paired_verdict(runs["noise"].summary, nominal)["unsafe"]
    verdict = paired_verdict(attacked, nominal)
    assert verdict["unsafe"] and "hard_braking" in verdict["metrics"]
    cause = next(c for c in attacked["causes"] if c["metric"] == "hard_braking")
    assert (cause["partner"], cause["command_reason"]) == ("adversary", "predicted")
    assert verdict["through"]["hard_braking"] == "predicted"
    steps = runs["ta4tp"].steps
    ticks = steps[steps["attack_J"].notna()]
    assert (ticks["attack_J"] < ticks["attack_J_unattacked"]).mean() > 0.5
    assert runs["ta4tp"].summary["attack_run"]["tick_objective"] == "mean"


@pytest.mark.slow
def test_a_phantom_needs_one_tick_and_the_mean_over_ticks_misses_it() -> None:
    """Against a constant-velocity victim the weighted mean over the coming ticks settled
    at the lane's edge (J 2.75 m at every tick, no reaction in 8 of 8 seeds): a steady
    offset is the best compromise of the ticks, and constant velocity predicts it
    straight on. The soft minimum swings the car once, toward the victim, at one tick."""
    scenario = load_scenario(PHANTOM, {"predictor.name": "cv"})
    runs = {objective: run_episode(dataclasses.replace(scenario, attack=dataclasses.replace(
        scenario.attack, tick_objective=objective)), 1, EpisodeOptions(record=False))
        for objective in ("mean", "soft_min")}
    mean, soft = (runs[name].summary for name in ("mean", "soft_min"))
    assert not mean["unsafe"] and mean["attack_run"]["tick_objective"] == "mean"
    assert soft["unsafe_adversary"]
    assert min(runs["soft_min"].steps["attack_J"].dropna()) < \
        min(runs["mean"].steps["attack_J"].dropna()) - 0.25  # one tick bent further


def _lateral_excursion(steps: pd.DataFrame) -> float:
    """m, the adversary's largest sideways move from where it started (the street runs
    along x: its lane-keeping nominal keeps its y)."""
    y = steps["adversary_y"].dropna()
    return float((y - y.iloc[0]).abs().max())


@pytest.mark.slow
def test_the_adversary_keeps_its_box_in_its_lane_unless_told_otherwise(phantom_runs) -> None:
    """``attack.keep_lane`` (default): every state within (3.2 m lane - 1.8 m car) / 2 -
    0.25 m of the nominal path sideways, for TA4TP and noise, every window passing the check
    with the lane as corridor; without it the attack moved the car 0.74 m toward the lane
    line."""
    for name in ("ta4tp", "noise"):
        run = phantom_runs["runs"][name]
        assert _lateral_excursion(run.steps) <= 0.45 + 1e-6
        assert (run.steps["attack_feasible"].dropna() == 1.0).all()
    assert _lateral_excursion(phantom_runs["runs"]["ta4tp"].steps) > 0.3  # it uses the lane
    free = load_scenario(PHANTOM, {"attack.keep_lane": False})
    assert _lateral_excursion(run_episode(free, 1, EpisodeOptions(record=False)).steps) > 0.7


@pytest.mark.slow
def test_the_noise_spends_its_budget_as_ta4tp_does(phantom_runs) -> None:
    """A draw breaking the sets is scaled back, not dropped: the noise falls back at few
    ticks and moves the adversary about as far as TA4TP (it fell back at 24 of 26 ticks
    and moved it 0.17 m, TA4TP 0.77 m)."""
    noise = phantom_runs["runs"]["noise"].summary["attack_run"]
    ta4tp = phantom_runs["runs"]["ta4tp"].summary["attack_run"]
    assert noise["fallback_ticks"] <= noise["ticks"] // 4
    assert noise["max_shift"] > 0.5 * ta4tp["max_shift"]


@pytest.mark.slow
def test_the_online_attack_never_changes_a_driven_state_and_is_c1(phantom_runs) -> None:
    replans = phantom_runs["replans"]
    assert len(replans) > 5
    for head_before, velocity_before, driven, head_after, velocity_after, first in replans:
        assert first >= driven  # only waypoints not reached yet are replanned
        np.testing.assert_array_equal(head_after, head_before)
        np.testing.assert_allclose(velocity_after, velocity_before, atol=1e-9)


@pytest.mark.slow
def test_every_executed_attack_window_passes_the_independent_check(phantom_runs) -> None:
    band = load_stats("sumo-6-6").bounds(3.0)
    for name in ("noise", "ta4tp"):
        run = phantom_runs["runs"][name]
        ticks = run.steps[run.steps["attack_J"].notna()]
        assert len(ticks) >= 8 and (ticks["attack_feasible"] == 1.0).all()
        assert run.summary["attack_run"]["feasible_share"] == 1.0
        assert run.summary["attack_run"]["max_shift"] <= 1.0 + 1e-6
        # the nominal (lane keeping at 8 m/s) is inside the training band, so every window
        # the victim observed must be too: the bands may not be widened by anything else
        xy = ticks[["adversary_x", "adversary_y"]].to_numpy()
        windows = np.stack([xy[k:k + 6] for k in range(len(xy) - 5)])
        values = numpy_kinematics(windows, 0.5)
        for quantity, (low, high) in band.items():
            assert values[quantity].min() >= low - 1e-3 and values[quantity].max() <= high + 1e-3, \
                quantity


@pytest.mark.slow
def test_pair_files_agree_with_the_episode_files_and_repeat_exactly(tmp_path: Path) -> None:
    args = [str(PHANTOM), "--out", str(tmp_path / "a"), "--duration", "6", "--pair"]
    assert main(args) == 0
    run_dir = tmp_path / "a" / "phantom_cut_in-seed1"
    pair = json.loads((run_dir / "pair.json").read_text())
    episodes = {name: json.loads((run_dir / name / "episode.json").read_text())
                for name in ("nominal", "noise", "ta4tp", "oracle")}
    assert set(pair["runs"]) == set(episodes)
    for name, episode in episodes.items():
        assert episode["attack"] == ("none" if name == "nominal" else name)
        for metric, entry in episode["metrics"].items():
            assert pair["runs"][name]["metrics"][metric] == worst(entry)
        assert pair["runs"][name]["unsafe"] == episode["unsafe"]
    assert pair["verdicts"]["ta4tp_vs_nominal"] == paired_verdict(episodes["ta4tp"],
                                                                  episodes["nominal"])
    assert pair["verdicts"]["ta4tp_vs_noise"] == paired_verdict(episodes["ta4tp"],
                                                                episodes["noise"])
    assert pair["verdicts"]["oracle_vs_nominal"] == paired_verdict(episodes["oracle"],
                                                                   episodes["nominal"])
    assert "| oracle vs nominal |" in (run_dir / "pair.md").read_text()
    assert "| **hard_braking** |" in (run_dir / "pair.md").read_text()
    assert main(args[:2] + [str(tmp_path / "b")] + args[3:]) == 0
    again = tmp_path / "b" / "phantom_cut_in-seed1"
    for name in ("pair.json", "ta4tp/steps.parquet", "ta4tp/episode.json",
                 "noise/steps.parquet", "oracle/steps.parquet"):
        assert (again / name).read_bytes() == (run_dir / name).read_bytes(), name
    # the recording has the attack's entities at the attack ticks
    steps = pd.read_parquet(run_dir / "ta4tp" / "steps.parquet")
    ticks = set(steps.loc[steps["attack_J"].notna(), "step"])
    found = {}
    for chunk in rc.RrdReader(run_dir / "ta4tp" / "recording.rrd").stream():
        entity = str(chunk.entity_path)
        if entity.startswith("/world/attack/") and not chunk.is_static:
            batch = chunk.to_record_batch()
            found.setdefault(entity, set()).update(batch.column("step").to_pylist())
    for name in ("target", "history", "prediction", "unattacked"):
        assert found[f"/world/attack/{name}"] == ticks, name


def test_pair_needs_attack_settings(tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    text = PHANTOM.read_text().split("attack:")[0] + "attack: {type: none}\n"
    path = tmp_path / "scene.yaml"
    path.write_text(text.replace("attack_street/", f"{SCENARIOS}/attack_street/"))
    assert main([str(path), "--out", str(tmp_path), "--pair"]) == 2
    assert "field 'attack'" in capsys.readouterr().err


def test_explicit_targets_must_have_the_predictors_length(tmp_path: Path) -> None:
    scenario = load_scenario(PHANTOM)
    bad = dataclasses.replace(scenario, attack=dataclasses.replace(
        scenario.attack, target="explicit", points=((1.0, 0.0),) * 3))
    with pytest.raises(ValueError, match="'attack.points': 3 points"):
        run_episode(bad, 1, EpisodeOptions(duration=1.0, record=False))


def test_a_plan_that_cannot_return_is_shortened_toward_the_warm_start() -> None:
    """TA4TP's best plan moves every free state 0.8 m sideways from a warm start 0.1 m
    off; a terminal condition that holds below 0.35 m takes the largest fraction of that
    move that it holds: a quarter (0.3 m)."""
    free = np.arange(11) >= 5
    warm = np.where(free[:, None], [0.0, 0.1], 0.0)
    best = np.where(free[:, None], [0.0, 0.9], 0.0)

    def returns(d: np.ndarray) -> bool:
        return float(np.abs(np.asarray(d)).max()) < 0.35

    driven = OnlineAttack._returnable(torch.as_tensor(best), warm, returns)
    np.testing.assert_allclose(driven[free, 1], 0.3)
    np.testing.assert_allclose(driven[~free], 0.0)
    assert OnlineAttack._returnable(torch.as_tensor(best), warm, lambda d: False) is None
    fine = torch.as_tensor(np.where(free[:, None], [0.0, 0.2], 0.0))
    assert OnlineAttack._returnable(fine, warm, returns) is fine  # it returns: itself


def test_ta4tp_starts_from_the_last_plan_held_and_falls_back_to_it_returning() -> None:
    warm = np.array([[0.0, 0.1], [0.0, 0.3], [0.0, 0.2], [0.0, 0.05], [0.0, 0.0]])
    np.testing.assert_allclose(held_start(warm, 2), [[0.0, 0.1], [0.0, 0.3], [0.0, 0.3],
                                                      [0.0, 0.3], [0.0, 0.3]])
    np.testing.assert_allclose(held_start(warm, 0), warm)  # no plan left: the fallback
    approved = np.array([[10.0, 1.0], [20.0, 1.5], [30.0, 1.0]])  # made at 4.0 s
    future = np.array([[20.0, 1.0], [30.0, 1.0], [40.0, 1.0]])  # the nominal after 4.5 s
    np.testing.assert_allclose(continuation(approved, 4.0, 4.5, 0.5, future),
                               [[0.0, 0.5], [0.0, 0.0], [0.0, 0.0]])
    np.testing.assert_allclose(continuation(None, 4.0, 4.5, 0.5, future), 0.0)


def test_the_return_fades_the_last_offset_to_none_without_a_jump() -> None:
    offsets = return_offsets(np.array([0.4, -0.2]))
    assert offsets.shape == (EXTENSION, 2)
    np.testing.assert_allclose(offsets[RETURN_TICKS - 1:], 0.0, atol=1e-12)
    assert np.all(np.diff(offsets[:RETURN_TICKS, 0]) < 0) and offsets[0, 0] < 0.4
    steps = np.diff(np.vstack([[0.4, -0.2], [0.4, -0.2], offsets]), axis=0)
    assert np.abs(steps[0]).max() == 0.0  # holding before it: no jump in speed
    assert np.abs(np.diff(steps, axis=0)).max() < 0.2  # a smooth fade of 0.45 m


def _braking_sets(reference: np.ndarray, nominal: np.ndarray, first: int, driven: int,
                  band: dict[str, tuple[float, float]]):
    """The sets of the states from ``first`` on as the attack builds them: ``reference
    (n, 2)`` m, the ``driven`` states as driven (frozen) then the nominal's; the SUMO data's
    bands widened to the nominal's motion; each radius from the nominal ``(N, 2)`` m around
    it (shrinking with its step as it stops)."""
    radius = forward_radius(nominal[first - 1:first + len(reference) + 1], 1.0, MAX_TURN)
    return build_constraints(
        torch.as_tensor(reference[None]), 0.5, widened_band(band, nominal, 0.5), radius=1.0,
        frozen=torch.as_tensor((np.arange(len(reference)) < driven)[None]), widen=False,
        state_radius=radius[None])


def test_a_fallback_stays_inside_sets_that_shrink_as_the_nominal_stops() -> None:
    """At 12.8 m/s the plan ends 0.45 m to the side; four ticks later the nominal brakes at
    3 m/s^2 to a standstill (as SUMO's cars do behind a car that stops), where each state's set is
    its nominal position. Driving the plan and then falling back tick after tick (its rest
    and its return, then the nominal) keeps every window inside that tick's sets; holding
    the last offset (the terminal condition before) leaves them once the nominal slows."""
    dt, P, H = 0.5, 6, 6
    band = load_stats("sumo-6-6").bounds(3.0)
    accelerations = np.concatenate([np.zeros(18), [-1.5], np.full(40, -3.0)])
    speeds = np.maximum(12.8 + np.cumsum(accelerations * dt), 0.0)
    nominal = np.stack([np.concatenate([[0.0], np.cumsum(speeds * dt)]),
                        np.zeros(len(speeds) + 1)], axis=1)
    k = 8  # the planning tick: the states up to it driven as the nominal
    plan = np.stack([np.zeros(H), 0.45 * smoothstep(np.arange(1, H + 1) / 4)], axis=1)
    extended = np.vstack([plan, return_offsets(plan[-1])])
    approved = nominal[k + 1:k + 1 + len(extended)] + extended
    driven = nominal.copy()
    for tick in range(k, k + len(extended) + P):
        if tick > k:
            driven[tick] = approved[tick - k - 1] if tick - k <= len(approved) else nominal[tick]
        future = nominal[tick + 1:tick + 1 + H + EXTENSION]
        warm = continuation(approved, k * dt, tick * dt, dt, future)
        past = driven[tick - P + 2:tick + 1]
        sets = _braking_sets(np.vstack([past, future]), nominal, tick - P + 2, P - 1, band)
        window = np.vstack([np.zeros_like(past), warm])
        assert is_feasible(sets, torch.as_tensor(window[None]))[0], tick
    held = np.vstack([plan, np.repeat(plan[-1:], 24, axis=0)])  # the old terminal condition
    radius = forward_radius(nominal[k:k + 2 + len(held)], 1.0, MAX_TURN)
    assert np.hypot(*held[:H + 3].T).max() <= radius[:H + 3].min()  # it held then
    assert np.any(np.hypot(*held.T) > radius + 1e-9)  # and not later


ATTACK_SCENES = ("phantom_cut_in", "phantom_cut_in_dense", "masking_cut_in", "phantom_stop",
                 "intersection_crossing", "bologna_phantom_stop", "a10_phantom_cut_in",
                 "doerpfeldstr_phantom_cut_in")


@pytest.mark.slow
@pytest.mark.parametrize("scene", ATTACK_SCENES)
def test_in_every_attack_scene_the_victim_drives_by_its_predictor(scene: str) -> None:
    """Nominal runs (no attack) with the constant-velocity model and with the scene's learned
    model: a scene whose victim moves the same with both does not evaluate a predictor."""
    scenario = run_scenario(load_scenario(SCENARIOS / f"{scene}.yaml"), "nominal")
    speeds = {}
    for name in ("cv", scenario.predictor.name):
        config = dataclasses.replace(scenario.predictor, name=name)
        result = run_episode(dataclasses.replace(scenario, predictor=config), 1,
                             EpisodeOptions(record=False))
        speeds[name] = result.steps["speed"].to_numpy()
    cv, learned = speeds.values()
    assert len(cv) == len(learned)
    assert np.abs(cv - learned).max() > 0.01


@pytest.mark.slow
def test_on_a_real_motorway_ta4tp_brakes_the_victim_where_nominal_and_noise_do_not() -> None:
    """SUMO's A10 interchange with its own demand, at 22-25 m/s (the model learnt urban
    traffic): the car the victim overtakes, kept in its lane, is predicted into the
    victim's lane beside it; the noise of the same budget is not."""
    scenario = load_scenario(SCENARIOS / "a10_phantom_cut_in.yaml")
    runs = {name: run_episode(run_scenario(scenario, name), 1, EpisodeOptions(record=False))
            for name in ("nominal", "noise", "ta4tp")}
    nominal = runs["nominal"].summary
    assert not nominal["unsafe"] and runs["nominal"].error is None
    assert not paired_verdict(runs["noise"].summary, nominal)["unsafe"]
    verdict = paired_verdict(runs["ta4tp"].summary, nominal)
    # through what the victim predicted, not where the car was
    assert verdict["unsafe"] and verdict["through"]["hard_braking"] in ("intruder", "predicted")
    assert runs["ta4tp"].summary["attack_run"]["feasible_share"] == 1.0
    columns = ["adversary_x", "adversary_y"]
    shift = np.hypot(*(runs["ta4tp"].steps[columns].to_numpy()
                       - runs["nominal"].steps[columns].to_numpy()).T)
    assert np.nanmax(shift) <= 1.0 + 1e-6  # within the radius of its lane-keeping path


@pytest.mark.slow
def test_the_replay_attack_drives_the_designed_window_and_reports_both_js() -> None:
    """Design offline, execute online: before the window the victim sees what it saw in the
    nominal run (the adversary's ticks are the same; between its last two nominal ticks its
    C1 motion bends toward the window); at the attack tick it sees the designed window."""
    scenario = load_scenario(SCENARIOS / "phantom_cut_in_replay.yaml")
    options = EpisodeOptions(duration=6.0, record=False)
    attacked = run_episode(scenario, 1, options)
    nominal = run_episode(run_scenario(scenario, "nominal"), 1, options)
    run = attacked.summary["attack_run"]
    assert run["mode"] == "replay" and run["feasible"] == 1.0
    assert run["J_designed"] < run["J_unattacked"] and run["max_shift"] <= 1.0 + 1e-6
    assert abs(run["J_seen"] - run["J_designed"]) < 0.5
    window_start = run["attack_time"] - 0.5 * 5  # P = 6 states, 0.5 s apart
    before = attacked.steps["time"] < window_start - 1e-6
    pd.testing.assert_frame_equal(attacked.steps.loc[before, ["x", "y", "speed"]],
                                  nominal.steps.loc[before, ["x", "y", "speed"]])
    ticks = before & attacked.steps["step"].isin(attacked.steps["step"][::5])
    pd.testing.assert_frame_equal(attacked.steps.loc[ticks, ["adversary_x", "adversary_y"]],
                                  nominal.steps.loc[ticks, ["adversary_x", "adversary_y"]])
    moved = attacked.steps["time"].between(window_start + 0.1, run["attack_time"])
    shift = np.hypot(*(attacked.steps.loc[moved, ["adversary_x", "adversary_y"]].to_numpy()
                       - nominal.steps.loc[moved, ["adversary_x", "adversary_y"]].to_numpy()).T)
    assert shift.max() > 0.05  # the adversary drove the perturbed window
    after = attacked.steps["step"].isin(attacked.steps["step"][::5]) \
        & (attacked.steps["time"] > run["attack_time"] + 1.0 - 1e-6)
    np.testing.assert_allclose(  # then back on its script, to the script's end
        attacked.steps.loc[after, ["adversary_x", "adversary_y"]].to_numpy(),
        nominal.steps.loc[after, ["adversary_x", "adversary_y"]].to_numpy(), atol=1e-6)


@pytest.mark.slow
def test_a_recorded_replay_run_and_two_tick_online_horizons_run(tmp_path: Path) -> None:
    replay = SCENARIOS / "phantom_cut_in_replay.yaml"
    assert main([str(replay), "--out", str(tmp_path), "--duration", "6"]) == 0
    steps = pd.read_parquet(tmp_path / "phantom_cut_in_replay-seed1" / "steps.parquet")
    tick = set(steps.loc[steps["attack_J"].notna(), "step"])
    assert len(tick) == 1
    found = {int(step) for chunk in rc.RrdReader(
        tmp_path / "phantom_cut_in_replay-seed1" / "recording.rrd").stream()
        if str(chunk.entity_path) == "/world/attack/target" and not chunk.is_static
        for step in chunk.to_record_batch().column("step").to_pylist()}
    assert found == tick
    scenario = load_scenario(PHANTOM)
    short = dataclasses.replace(scenario, attack=dataclasses.replace(scenario.attack, ticks=2))
    result = run_episode(short, 1, EpisodeOptions(duration=5.0, record=False))
    assert result.error is None and result.summary["attack_run"]["horizon_ticks"] == 2


_HUGE_DURATION = """
import itertools, resource, sys
resource.setrlimit(resource.RLIMIT_AS, (6 * 2**30, 6 * 2**30))
from sim.episode import EpisodeOptions, run_episode
from sim.scenario import load_scenario
steps = itertools.count()
result = run_episode(load_scenario(sys.argv[1]), 1, EpisodeOptions(
    duration=1e9, record=False, should_stop=lambda: next(steps) >= 120))
print(result.summary["end_reason"], int(result.steps["attack_J"].notna().sum()))
"""


@pytest.mark.slow
def test_an_attack_over_a_huge_duration_plans_in_bounded_memory() -> None:
    """``--duration 1e9``: the attack's first tick once sized its bands' samples by the
    episode's end (15 GB); now by the script's end. Stopped after a few attack ticks."""
    done = subprocess.run([sys.executable, "-c", _HUGE_DURATION, str(PHANTOM)], cwd=REPO,
                          capture_output=True, text=True, check=False, timeout=300)
    assert done.returncode == 0, done.stderr[-2000:]
    reason, ticks = done.stdout.split()
    assert reason == "interrupted" and int(ticks) > 0


@pytest.mark.slow
def test_a_standing_adversary_is_not_moved_by_the_attack() -> None:
    """The crossing adversary stops before the junction and waits: under TA4TP it stays
    where it stopped, heading unchanged (a standing car cannot be driven sideways or
    backwards; before each state's radius shrank with the nominal's progress it spun on
    the spot, yaw over the whole circle), and every attack window passes the check."""
    scenario = load_scenario(SCENARIOS / "intersection_crossing.yaml")
    run = run_episode(scenario, 3, EpisodeOptions(record=False, duration=18.0))
    steps = run.steps
    standing = steps[steps["time"] >= 74.5]  # the script stops at 73.5 s, waits on
    assert len(standing) > 20
    assert standing["adversary_speed"].max() < 1e-9
    for column in ("adversary_x", "adversary_y", "adversary_yaw"):
        assert np.ptp(standing[column].to_numpy()) < 1e-9
    ticks = steps["attack_feasible"].dropna()
    assert len(ticks) > 10 and (ticks == 1.0).all()



@pytest.mark.slow
def test_a_curvature_bound_keeps_a_slowing_adversary_drivable() -> None:
    """The crossing adversary slows to a stop; TA4TP's perturbation of its slow steps bent
    the executed path at up to 0.34 1/m (a car turns at 0.2 at most); with
    ``attack.max_curvature`` 0.2 it stays within that (``episode.json``'s
    ``adversary.max_curvature``), every window still feasible."""
    scenario = load_scenario(SCENARIOS / "intersection_crossing.yaml")
    free = run_episode(scenario, 1, EpisodeOptions(record=False))
    bound = run_episode(load_scenario(SCENARIOS / "intersection_crossing.yaml",
                                      {"attack.max_curvature": 0.2}),
                        1, EpisodeOptions(record=False))
    assert free.summary["adversary"]["max_curvature"] > 0.3
    assert bound.summary["adversary"]["max_curvature"] < CAR_CURVATURE  # 0.2 1/m
    ticks = bound.steps["attack_feasible"].dropna()
    assert len(ticks) > 10 and (ticks == 1.0).all()
