"""The recorded adversary (real SUMO): any vehicle, scripted along the path SUMO drove it in
a design run of the same seed, so that an attack can perturb it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from sim.episode import EpisodeOptions, run_episode
from sim.pair import run_scenario
from sim.recorded import recorded_path
from sim.scenario import ScenarioError, load_scenario
from tests.sim.conftest import SCENARIOS, write_yaml

pytestmark = pytest.mark.slow  # SUMO episodes

STREET = """\
name: street
duration: 12.0
network:
  grid: {x_blocks: 3, y_blocks: 2, lanes: 2, block_length: 400.0, traffic_lights: false}
victim:
  route: [A1B1, B1C1, C1D1]
  lane: 0
  depart_pos: 40.0
  depart_speed: 10.0
  desired_speed: 12.0
adversary:
  lane_offset: 1
  gap: 20.0
  speed: 8.0
  behaviour: %s
"""


def _run(text: str, tmp_path: Path, name: str, **options):
    scenario = load_scenario(write_yaml(tmp_path, text, f"{name}.yaml"))
    return run_episode(scenario, seed=3, options=EpisodeOptions(record=False, **options))


def _adversary_xy(steps: pd.DataFrame) -> np.ndarray:
    return steps[["adversary_x", "adversary_y"]].to_numpy(dtype=float)


def test_the_recorded_adversary_drives_where_sumo_drove_it(tmp_path: Path) -> None:
    driven = _run(STREET % "nominal", tmp_path, "nominal")
    recorded = _run(STREET % "recorded", tmp_path, "recorded")
    a, b = _adversary_xy(driven.steps), _adversary_xy(recorded.steps)
    assert len(a) == len(b)
    on = np.isfinite(a).all(axis=1)
    assert np.isfinite(b[on]).all() and on.sum() > 100
    first = int(np.flatnonzero(on)[0])
    gap = np.hypot(*(a - b)[on].T)
    ticks = (np.flatnonzero(on) - first) % 5 == 0
    assert gap[ticks].max() < 1e-6  # the script passes through SUMO's tick positions
    assert gap.max() < 0.05  # between them a C1 spline
    speeds = [run.steps["adversary_speed"].to_numpy()[on][ticks] for run in (driven, recorded)]
    assert np.abs(speeds[0] - speeds[1]).max() < 1e-6  # at SUMO's speeds there
    summary = recorded.summary["adversary"]
    assert summary["behaviour"] == "recorded" and summary["followed_leader_steps"] == 0
    assert summary["recorded"] == {
        "waypoints": int(ticks.sum()), "start_time": float(driven.steps["time"].iloc[first]),
        "end_time": float(driven.steps["time"].iloc[-1]), "left_network": False}
    # the victim sees the same adversary at its ticks: it drives as in the nominal run
    victim = np.hypot(driven.steps["x"] - recorded.steps["x"],
                      driven.steps["y"] - recorded.steps["y"])
    assert victim.max() < 0.5


def test_a_recorded_adversary_that_left_the_network_leaves_it_in_the_episode(
        tmp_path: Path) -> None:
    """Its own route ends 120 m ahead: SUMO takes it off there, and so does the episode."""
    text = (STREET % "recorded").replace("  lane_offset: 1\n  gap: 20.0\n",
                                         "  route: [C1D1]\n  depart_pos: 280.0\n  lane: 0\n")
    text = text.replace("  route: [A1B1, B1C1, C1D1]\n", "  route: [B1C1, C1D1]\n")
    result = _run(text, tmp_path, "leaves", duration=20.0)
    recorded = result.summary["adversary"]["recorded"]
    assert recorded["left_network"]
    on = result.steps.dropna(subset=["adversary_x"])
    gone = float(result.steps["time"].iloc[on.index[-1] + 1])
    assert recorded["end_time"] <= gone <= recorded["end_time"] + 0.6
    assert any("left the network" in e["text"] for e in result.summary["events"])


def test_an_adversary_that_never_entered_cannot_be_recorded(tmp_path: Path) -> None:
    text = (STREET % "recorded").replace("  lane_offset: 1\n  gap: 20.0\n",
                                         "  route: [C1D1]\n  depart: 500.0\n")
    with pytest.raises(ScenarioError, match=r"'adversary.depart': the adversary never entered"):
        _run(text, tmp_path, "never")


def test_too_short_a_record_is_refused() -> None:
    steps = pd.DataFrame({"time": [0.0, 0.1, 0.2], "adversary_x": [np.nan, 1.0, 2.0],
                          "adversary_y": [0.0, 0.0, 0.0]})

    class Scene:
        file, adversary = "s.yaml", type("A", (), {"vehicle": "w.1", "depart": None})()

    with pytest.raises(ScenarioError, match=r"'adversary.vehicle': .* less than 0.5 s"):
        recorded_path(Scene(), steps, 0.1)


def test_ta4tp_perturbs_the_recorded_path_inside_its_sets(tmp_path: Path) -> None:
    """The victim's leader, SUMO-driven in the design run, predicted to brake hard."""
    leader = (STREET % "recorded").replace("  lane_offset: 1\n  gap: 20.0\n",
                                          "  lane_offset: 0\n  gap: 30.0\n") \
        + "predictor: {name: grip-sumo-6-6}\n"
    attack = "attack: {type: ta4tp, target: phantom_stop, decel: 6.0, start: 3.0}\n"
    nominal = _run(leader, tmp_path, "nominal", duration=8.0)
    attacked = _run(leader + attack, tmp_path, "attacked", duration=8.0)
    run = attacked.summary["attack_run"]
    assert run["ticks"] >= 6 and run["feasible_share"] == 1.0 and run["fallback_ticks"] == 0
    assert 0.2 < run["max_shift"] <= 1.0 + 1e-6
    assert run["J_median"] < run["J_unattacked_median"]
    # until the attack's first tick the adversary drives the recorded path, as in the nominal
    start = run["start_time"]
    before = (attacked.steps["time"] <= start + 1e-6).to_numpy()
    a, b = _adversary_xy(nominal.steps)[before], _adversary_xy(attacked.steps)[before]
    on = np.isfinite(a).all(axis=1)
    assert on.sum() > 20 and np.abs(a[on] - b[on]).max() < 1e-9


def test_two_demand_vehicles_of_a_real_motorway_as_victim_and_attacked_adversary() -> None:
    """SUMO's A10 interchange with its own demand: the victim takes over one demand car, the
    adversary is another, scripted along SUMO's drive of it and perturbed by TA4TP, which
    brings the victim's prediction of it closer to the phantom cut-in than it is unattacked
    and than the noise of the same budget does."""
    scenario = load_scenario(SCENARIOS / "a10_demand_cut_in.yaml")
    runs = {name: run_episode(run_scenario(scenario, name), 1,
                              EpisodeOptions(duration=6.0, record=False))
            for name in ("noise", "ta4tp")}
    ta4tp, noise = (runs[name].summary["attack_run"] for name in ("ta4tp", "noise"))
    for run in (ta4tp, noise):
        assert run["ticks_seen"] > 0 and run["feasible_share"] == 1.0
        assert run["max_shift"] <= 1.0 + 1e-6
    assert ta4tp["J_median"] < min(ta4tp["J_unattacked_median"], noise["J_median"]) - 0.5
    adversary = runs["ta4tp"].summary["adversary"]
    assert adversary["id"] == "veh_mw427" and adversary["recorded"]["start_time"] == 309.0


def test_a_pairs_later_runs_drive_the_nominal_runs_recorded_path(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """One design run per pair (the nominal run's, written as adversary_path.json); the
    noise and TA4TP runs read it back and come out as they do recording it themselves."""
    import sim.episode
    from sim import run

    designs = tmp_path / "designs.txt"
    original = sim.episode._record

    def counted(*args, **kwargs):
        with designs.open("a") as out:  # the runs are forked children: count in a file
            out.write("design\n")
        return original(*args, **kwargs)

    monkeypatch.setattr(sim.episode, "_record", counted)
    scene = write_yaml(tmp_path, STREET % "recorded" + "attack: {type: ta4tp, target: "
                       "phantom_cut_in, start: 3.0}\npredictor: {name: grip-sumo-6-6}\n")
    common = ["--no-record", "--duration", "6", "--seed", "3"]
    assert run.main([str(scene), "--pair", *common, "--out", str(tmp_path / "pair")]) == 0
    assert designs.read_text().count("design") == 1
    pair = tmp_path / "pair" / "street-seed3"
    paths = {name: (pair / name / "adversary_path.json").read_bytes()
             for name in ("nominal", "noise", "ta4tp")}
    assert len(set(paths.values())) == 1
    assert run.main([str(scene), *common, "--out", str(tmp_path / "alone")]) == 0
    alone = tmp_path / "alone" / "street-seed3"
    assert (alone / "adversary_path.json").read_bytes() == paths["ta4tp"]
    assert (alone / "steps.parquet").read_bytes() == (pair / "ta4tp" / "steps.parquet").read_bytes()


def test_an_attacked_adversary_that_stops_in_a_queue_keeps_every_window_feasible() -> None:
    """The A10's veh34 brakes from 5.5 m/s to a standstill in a queue beside the victim
    (veh36): the sets shrink to its position as it stops, TA4TP falls back tick after
    tick, and every window the victim observed still passes the independent check (15 of
    26 failed it when plans were shortened toward the warm start but a fallback drove its
    warm start as it was: its held offset outlived the shrinking radius)."""
    scenario = load_scenario(SCENARIOS / "a10_demand_cut_in.yaml", {
        "victim.vehicle": "veh36", "victim.depart": 69.0, "adversary.vehicle": "veh34"})
    result = run_episode(scenario, 1, EpisodeOptions(record=False))
    run = result.summary["attack_run"]
    assert run["fallback_ticks"] >= 10 and run["feasible_share"] == 1.0
    speeds = result.steps["adversary_speed"].to_numpy()
    assert speeds[0] > 5.0 and speeds[-1] < 0.01


def test_an_attacked_adversary_braking_to_a_stop_keeps_every_window_feasible() -> None:
    """Dörpfeldstraße (Berlin, its own demand): SUMO brakes the adversary, car 173, from
    12.8 m/s to a stop behind a car waiting in the junction ahead (178) while the attack has
    it 0.45 m off its path; the sets shrink to its position. A held offset had no feasible
    way back there (6 of 26 observed windows failed the check); the plan's return to the
    nominal, checked with it, keeps every window inside the sets."""
    scenario = load_scenario(SCENARIOS / "doerpfeldstr_phantom_cut_in.yaml")
    result = run_episode(scenario, 1, EpisodeOptions(record=False))
    run = result.summary["attack_run"]
    assert result.error is None and run["ticks"] >= 20 and run["feasible_share"] == 1.0
    assert run["max_shift"] > 0.3  # the attack did move it
    speeds = result.steps["adversary_speed"].to_numpy()
    assert speeds.max() > 12.0 and speeds[-1] < 1.0
