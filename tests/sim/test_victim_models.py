"""The victim's models: the predictor behind the scenario's defence, and the attack's model."""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from attacks.detect import FallbackOnDetection
from predictors.defended import RandomizedSmoothing, SmoothedInput
from sim.episode import EpisodeOptions, run_episode
from sim.scenario import ScenarioError, load_scenario
from sim.victim_models import victim_models
from tests.sim.conftest import MINIMAL, SCENARIOS, write_yaml

ATTACKER = """\
adversary: {lane_offset: 1, behaviour: cut_in, follow_leader: false, cut_in: {keep_lane: true}}
"""


def _models(tmp_path: Path, defense: str, attack: str = ""):
    text = MINIMAL + f"predictor: {{name: cv, defense: {defense}}}\n"
    if attack:
        text += ATTACKER + f"attack: {attack}\n"
    return victim_models(load_scenario(write_yaml(tmp_path, text)))


def test_no_defence_is_the_bare_model(tmp_path: Path) -> None:
    models = _models(tmp_path, "{type: none}")
    assert models.victim is models.attack
    assert models.victim.name.startswith("cv")


@pytest.mark.parametrize(("defense", "kind"), [
    ("{type: input_smoothing, degree: 1}", SmoothedInput),
    ("{type: randomized_smoothing, copies: 4, reducer: mean}", RandomizedSmoothing),
])
def test_the_victim_is_defended_and_the_attack_knows_it_by_default(
        tmp_path: Path, defense: str, kind: type) -> None:
    models = _models(tmp_path, defense, "{type: ta4tp, target: masking}")
    assert isinstance(models.victim, kind)
    assert models.attack is models.victim


def test_a_degree_the_history_cannot_smooth_is_refused(tmp_path: Path) -> None:
    text = MINIMAL + ("predictor: {name: cv-4-12, defense: {type: input_smoothing, "
                      "degree: 3}}\n")
    with pytest.raises(ValueError, match=r"'predictor.defense.degree'.*at most 2"):
        victim_models(load_scenario(write_yaml(tmp_path, text)))


def test_an_attack_that_does_not_know_the_defence_plans_against_the_bare_model(
        tmp_path: Path) -> None:
    models = _models(tmp_path, "{type: input_smoothing}",
                     "{type: ta4tp, target: masking, knows_defense: false}")
    assert isinstance(models.victim, SmoothedInput)
    assert models.attack is models.victim.model


@pytest.mark.slow
def test_a_defended_victim_drives_by_the_defended_predictions() -> None:
    """Phantom cut-in, 6 s: the defence changes the victim's predictions and the attack's
    planned J, and so does whether the attack knows the defence."""
    scenario = SCENARIOS / "phantom_cut_in.yaml"
    runs = {}
    for name, overrides in {
        "bare": {},
        "defended": {"predictor.defense.type": "input_smoothing"},
        "unknown": {"predictor.defense.type": "input_smoothing", "attack.knows_defense": False},
    }.items():
        runs[name] = run_episode(load_scenario(scenario, overrides), 1,
                                 EpisodeOptions(record=False, duration=6.0))
    bare, defended, unknown = (runs[k] for k in ("bare", "defended", "unknown"))
    assert bare.summary["defense"] is None  # the files name the defence the run had
    assert defended.summary["defense"] == {"type": "input_smoothing", "degree": 3,
                                           "attack_knows_it": True}
    assert unknown.summary["defense"]["attack_knows_it"] is False
    adversary = "adversary"
    assert not np.allclose(bare.predictions[adversary], defended.predictions[adversary])
    planned = {k: r.steps["attack_J"].dropna().to_numpy() for k, r in runs.items()}
    assert all(len(p) > 2 for p in planned.values())
    assert not np.allclose(planned["defended"][:2], planned["unknown"][:2])


@pytest.mark.slow
def test_the_detector_is_calibrated_once_and_cached(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Kinematic score (cheap): the threshold is the validation quantile of the stated FPR,
    written to the cache, read back unchanged; another FPR is another entry."""
    monkeypatch.setenv("TA4TP_CACHE", str(tmp_path / "cache"))
    scenario = SCENARIOS / "phantom_cut_in.yaml"
    overrides = {"predictor.defense.type": "detector_fallback",
                 "predictor.defense.score": "kinematic"}
    first = victim_models(load_scenario(scenario, overrides)).victim
    assert isinstance(first, FallbackOnDetection)
    assert first.detector.score == "kinematic" and math.isfinite(first.detector.threshold)
    assert first.fallback.name.startswith("cv") and first.fallback.P == first.model.P
    cached = list((tmp_path / "cache" / "detector").glob("*.json"))
    assert len(cached) == 1
    again = victim_models(load_scenario(scenario, overrides)).victim
    assert again.detector == first.detector
    stricter = victim_models(load_scenario(scenario, {**overrides,
                                                      "predictor.defense.fpr": 0.01})).victim
    assert stricter.detector.threshold > first.detector.threshold
    assert len(list((tmp_path / "cache" / "detector").glob("*.json"))) == 2


def test_detector_fields_parse_and_belong_to_the_fallback(tmp_path: Path) -> None:
    text = MINIMAL + ("predictor: {name: cv, defense: {type: detector_fallback, "
                      "score: kinematic, fpr: 0.01}}\n")
    defense = load_scenario(write_yaml(tmp_path, text)).predictor.defense
    assert (defense.type, defense.score, defense.fpr) == ("detector_fallback", "kinematic", 0.01)
    for bad, field in (("{type: input_smoothing, score: spread}", "score"),
                       ("{type: detector_fallback, fpr: 0.9}", "fpr"),
                       ("{type: detector_fallback, score: vibes}", "score")):
        path = write_yaml(tmp_path, MINIMAL + f"predictor: {{name: cv, defense: {bad}}}\n")
        with pytest.raises(ScenarioError, match=f"'predictor.defense.{field}'"):
            load_scenario(path)


def test_the_scenario_names_the_defences_choices_as_their_modules_do() -> None:
    """sim.scenario spells them out (it loads without torch); these pin the copies."""
    from attacks.detect import SCORES
    from predictors.defended import REDUCERS
    from sim.scenario import DEFENSE_REDUCERS, DEFENSE_SCORES

    assert DEFENSE_SCORES == SCORES and DEFENSE_REDUCERS == REDUCERS


@pytest.mark.slow
def test_the_detector_flags_are_logged_per_tick_and_summed_in_the_episode(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """Phantom cut-in under TA4TP with the kinematic detector: the steps name the flagged
    agents at the prediction ticks only, and the episode's ``defense`` record sums them
    (the victim's own flags apart)."""
    monkeypatch.setenv("TA4TP_CACHE", str(tmp_path / "cache"))
    overrides = {"predictor.defense.type": "detector_fallback",
                 "predictor.defense.score": "kinematic"}
    run = run_episode(load_scenario(SCENARIOS / "phantom_cut_in.yaml", overrides), 2,
                      EpisodeOptions(record=False, duration=10.0))
    steps, defense = run.steps, run.summary["defense"]
    ticks = np.arange(len(steps)) % 5 == 0  # the loop predicts every fifth 0.1 s step
    assert (steps.loc[~ticks, "detector_flagged"] == "").all()
    flags = [name for text in steps.loc[ticks, "detector_flagged"] if text
             for name in text.split(",")]
    assert defense["ticks"] == int(ticks.sum())
    assert defense["flagged"] == sum(name != "victim" for name in flags)
    assert defense["victim_flagged"] == flags.count("victim")
    assert defense["adversary_flagged"] == flags.count("adversary")
    assert defense["adversary_ticks"] == defense["ticks"]  # fed at every tick of this scene
    assert flags  # the victim's hard braking and its follower's are flagged here
    bare = run_episode(load_scenario(SCENARIOS / "phantom_cut_in.yaml"), 2,
                       EpisodeOptions(record=False, duration=2.0))
    assert bare.summary["defense"] is None and "detector_flagged" not in bare.steps


def test_the_attack_bands_come_from_the_checkpoints_own_training_data(tmp_path: Path) -> None:
    """A checkpoint trained on one's own tracks got the bands of the shipped SUMO data, and
    nothing said which."""
    import json

    from predictors.stats import SHIPPED_DIR, load_stats
    from sim.victim_models import band_stats

    shipped = load_stats("sumo-6-6")
    own = {**shipped.to_json(), "mean": {**shipped.mean, "speed": 3.0}}
    card = tmp_path / "mine.json"
    card.write_text(json.dumps({"data": "sumo-6-6", "kinematic_stats": own}))
    stats, source = band_stats(card, 6, 6)
    assert stats.mean["speed"] == 3.0 and source == "model card mine.json"
    card.write_text(json.dumps({"data": "sumo-6-6"}))  # a card written before: the shipped
    stats, source = band_stats(card, 6, 6)
    assert stats == shipped and source == "predictors/stats/sumo-6-6.json"
    assert (SHIPPED_DIR / "sumo-6-6.json").is_file()
    assert band_stats(None, 6, 6)[1] == "predictors/stats/sumo-6-6.json"
    card.write_text(json.dumps({"kinematic_stats": {"mean": {}}}))
    with pytest.raises(ValueError, match="mine.json: field 'kinematic_stats'"):
        band_stats(card, 6, 6)
