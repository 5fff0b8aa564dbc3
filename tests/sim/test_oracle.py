"""The target oracle: the victim shown the attack's target, on real SUMO."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import rerun.chunk as rc

from sim.episode import EpisodeOptions, EpisodeResult, run_episode
from sim.pair import run_scenario
from sim.run import main, outcome_text
from sim.scenario import ScenarioError, load_scenario
from tests.sim.conftest import SCENARIOS

PHANTOM = SCENARIOS / "phantom_cut_in.yaml"


@pytest.fixture(scope="module")
def runs() -> dict[str, EpisodeResult]:
    """The shipped phantom cut-in (6 s, seed 2) nominal and with the oracle."""
    scenario = dataclasses.replace(load_scenario(PHANTOM), duration=6.0)
    return {name: run_episode(run_scenario(scenario, name), 2, EpisodeOptions(record=False))
            for name in ("nominal", "oracle")}


def _ticks(result: EpisodeResult) -> pd.DataFrame:
    return result.steps[result.steps["attack_J"].notna()]


@pytest.mark.slow
def test_the_victim_predicts_the_target_and_its_predictor_did_not(runs) -> None:
    ticks = _ticks(runs["oracle"])
    assert len(ticks) >= 10
    np.testing.assert_allclose(ticks["attack_J"], 0.0, atol=1e-5)  # what the victim used
    assert ticks["attack_J_unattacked"].median() > 0.5  # what its predictor said
    run = runs["oracle"].summary["attack_run"]
    assert run["type"] == "oracle" and run["ticks"] == len(ticks)
    assert run["J_unattacked_median"] == pytest.approx(ticks["attack_J_unattacked"].median())


@pytest.mark.slow
def test_the_victim_reacts_to_the_target_while_the_adversary_drives_its_nominal(runs) -> None:
    nominal, oracle = runs["nominal"].steps, runs["oracle"].steps
    assert len(nominal) == len(oracle)
    for column in ("adversary_x", "adversary_y", "adversary_speed"):
        np.testing.assert_array_equal(nominal[column], oracle[column])
    shown = (oracle["command_reason"] == "intruder") & (oracle["command_partner"] == "adversary")
    assert shown.any() and not (nominal["command_reason"] == "intruder").any()
    assert np.abs(nominal["speed"].to_numpy() - oracle["speed"].to_numpy()).max() > 0.1


@pytest.mark.slow
def test_the_run_line_says_the_victim_was_shown_the_target(runs) -> None:
    text = outcome_text(runs["oracle"], 1.0)
    assert f"oracle: the victim shown the target at {len(_ticks(runs['oracle']))} ticks" in text


def test_the_oracle_runs_online_only(tmp_path) -> None:
    text = PHANTOM.read_text().replace("type: ta4tp", "type: oracle\n  mode: replay\n  time: 4.0")
    path = tmp_path / "oracle.yaml"
    path.write_text(text.replace("route_files: [attack_street",
                                 f"route_files: [{SCENARIOS}/attack_street")
                    .replace("additional_files: [attack_street",
                             f"additional_files: [{SCENARIOS}/attack_street"))
    with pytest.raises(ScenarioError, match="field 'attack.mode'.*type oracle runs online"):
        load_scenario(path)


@pytest.mark.slow
def test_the_recording_has_the_target_and_both_predictions_at_the_oracle_ticks(
        tmp_path: Path) -> None:
    assert main([str(PHANTOM), "--out", str(tmp_path), "--duration", "4",
                 "--set", "attack.type=oracle"]) == 0
    run = next(tmp_path.iterdir())
    steps = pd.read_parquet(run / "steps.parquet")
    ticks = set(steps.loc[steps["attack_J"].notna(), "step"])
    found: dict[str, set[int]] = {}
    for chunk in rc.RrdReader(run / "recording.rrd").stream():
        entity = str(chunk.entity_path)
        if entity.startswith("/world/attack/") and not chunk.is_static:
            steps_logged = chunk.to_record_batch().column("step").to_pylist()
            found.setdefault(entity, set()).update(steps_logged)
    assert ticks and set(found) == {f"/world/attack/{name}"
                                    for name in ("target", "prediction", "unattacked")}
    assert all(logged == ticks for logged in found.values())
