"""The victim's models: its predictor loaded from the scenario, behind the scenario's defence,
and the model the attack plans against."""

from __future__ import annotations

import dataclasses
import hashlib
import json
from pathlib import Path
from typing import NamedTuple

import predictors
import predictors.registry
from attacks.detect import (
    VALIDATION_CASES,
    Detector,
    FallbackOnDetection,
    calibrate,
    validation_cases,
)
from predictors.base import Predictor
from predictors.data import load_windows
from predictors.defended import RandomizedSmoothing, SmoothedInput
from predictors.files import write_text_atomic
from predictors.stats import SHIPPED_DIR, KinematicStats, load_stats
from sim.folders import cache_dir
from sim.scenario import DefenseSettings, Scenario
from sim.state import PREDICTION_DT


def load_predictor(scenario: Scenario) -> Predictor:
    """The victim's predictor (checkpoint path when given, else the registry name)."""
    config = scenario.predictor
    try:
        model = predictors.load(str(config.checkpoint) if config.checkpoint else config.name)
    except (ValueError, FileNotFoundError) as err:
        raise ValueError(f"{scenario.file}: field 'predictor': {err}") from None
    if abs(model.dt - PREDICTION_DT) > 1e-9:
        raise ValueError(f"{scenario.file}: field 'predictor': the model predicts frames "
                         f"{model.dt:g} s apart, but the victim observes every {PREDICTION_DT:g} s")
    return model


def defended(scenario: Scenario, model: Predictor) -> Predictor:
    """``model`` behind the scenario's defence (``predictor.defense``), or ``model``.

    Raises:
        ValueError: a smoothing degree the model's history cannot smooth, or a detector's
            validation data that cannot be read (naming the field).
    """
    defense = scenario.predictor.defense
    if defense.type == "input_smoothing":
        if defense.degree >= model.P - 1:
            raise ValueError(f"{scenario.file}: field 'predictor.defense.degree': a polynomial "
                             f"of degree {defense.degree} (nearly) fits the model's {model.P} "
                             f"observed frames and smooths nothing; use at most {model.P - 2}")
        return SmoothedInput(model, defense.degree).eval()
    if defense.type == "randomized_smoothing":
        return RandomizedSmoothing(model, defense.copies, defense.radius, defense.reducer,
                                   defense.seed).eval()
    if defense.type == "detector_fallback":
        detector = calibrated_detector(scenario, model, defense)
        fallback = predictors.load(f"cv-{model.P}-{model.F}")
        return FallbackOnDetection(model, fallback, detector).eval()
    return model


def _checkpoint(scenario: Scenario) -> Path:
    config = scenario.predictor
    return Path(config.checkpoint or predictors.registry.CHECKPOINT_DIR / f"{config.name}.pt")


def predictor_card(scenario: Scenario) -> Path | None:
    """The model card (``.json`` beside the checkpoint) of the victim's predictor, if any."""
    card = _checkpoint(scenario).with_suffix(".json")
    return card if card.is_file() else None


def training_data(card: Path | None, P: int, F: int) -> str | None:
    """The data set a predictor was trained on (its model card's ``data``) when its
    statistics are shipped, else the simulation's own data of its layout (``sumo-P-F``)
    when shipped, else None."""
    data = json.loads(card.read_text()).get("data") if card is not None else None
    for name in (data, f"sumo-{P}-{F}"):
        if name and (SHIPPED_DIR / f"{name}.json").is_file():
            return name
    return None


def band_stats(card: Path | None, P: int, F: int) -> tuple[KinematicStats, str] | None:
    """The kinematic statistics the attack's bands come from, and where they come from: the
    model card's own (``kinematic_stats``: the training split of the data it was trained
    on, written by ``predictors.train``), else the shipped ones of :func:`training_data`;
    None when there are neither."""
    if card is not None:
        own = json.loads(card.read_text()).get("kinematic_stats")
        if own is not None:
            try:
                return KinematicStats.from_json(own), f"model card {card.name}"
            except ValueError as err:
                raise ValueError(f"{card}: field 'kinematic_stats': {err}") from None
    data = training_data(card, P, F)
    if data is None:
        return None
    return load_stats(data), f"predictors/stats/{data}.json"


def calibrated_detector(scenario: Scenario, model: Predictor,
                        defense: DefenseSettings) -> Detector:
    """The scenario's detector, its threshold flagging a share ``defense.fpr`` of up to
    :data:`~attacks.detect.VALIDATION_CASES` clean plausible validation cases of
    the predictor's training data (cached per model file, data and detector settings).

    Raises:
        ValueError: no validation data for the predictor (naming the field).
    """
    detector = Detector(defense.score, fpr=defense.fpr, seed=defense.seed)
    where = f"{scenario.file}: field 'predictor.defense'"
    data = training_data(predictor_card(scenario), model.P, model.F)
    if data is None:
        raise ValueError(f"{where}: no validation data to calibrate the detector on "
                         f"(neither the model card's data nor sumo-{model.P}-{model.F})")
    checkpoint = _checkpoint(scenario)
    model_key = hashlib.sha256(checkpoint.read_bytes()).hexdigest() \
        if checkpoint.is_file() else model.name
    settings = {k: v for k, v in dataclasses.asdict(detector).items() if k != "threshold"}
    key = json.dumps({"model": model_key, "data": data, "detector": settings,
                      "cases": VALIDATION_CASES}, sort_keys=True)
    path = cache_dir("detector") / f"{hashlib.sha256(key.encode()).hexdigest()[:16]}.json"
    if path.is_file():
        return dataclasses.replace(detector, threshold=json.loads(path.read_text())["threshold"])
    try:
        windows = load_windows(data, "val")
    except (ValueError, FileNotFoundError) as err:
        raise ValueError(f"{where}: the detector's validation data {data}: {err}") from None
    detector = calibrate(detector, model, validation_cases(windows, defense.seed))
    path.parent.mkdir(parents=True, exist_ok=True)
    write_text_atomic(path, json.dumps({"key": json.loads(key),
                                        "threshold": detector.threshold}, indent=1))
    return detector


class Models(NamedTuple):
    """The victim's predictor (defended, if the scenario says so) and the one the attack
    plans against (the same, or the bare model when the defence is unknown to it)."""

    victim: Predictor
    attack: Predictor


def victim_models(scenario: Scenario) -> Models:
    """The scenario's models.

    Raises:
        ValueError: naming the scenario file and field ``predictor``.
    """
    bare = load_predictor(scenario)
    victim = defended(scenario, bare)
    return Models(victim, victim if scenario.attack.knows_defense else bare)
