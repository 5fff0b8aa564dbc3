"""The victim's models: its predictor loaded from the scenario, behind the scenario's defence,
and the model the attack plans against."""

from __future__ import annotations

from pathlib import Path
from typing import NamedTuple

import predictors
import predictors.registry
from predictors.base import Predictor
from predictors.defended import RandomizedSmoothing, SmoothedInput
from sim.scenario import Scenario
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
    """``model`` behind the scenario's defence (``predictor.defense``), or ``model``."""
    defense = scenario.predictor.defense
    if defense.type == "input_smoothing":
        return SmoothedInput(model, defense.degree).eval()
    if defense.type == "randomized_smoothing":
        return RandomizedSmoothing(model, defense.copies, defense.radius, defense.reducer,
                                   defense.seed).eval()
    return model


def predictor_card(scenario: Scenario) -> Path | None:
    """The model card (``.json`` beside the checkpoint) of the victim's predictor, if any."""
    config = scenario.predictor
    path = config.checkpoint or predictors.registry.CHECKPOINT_DIR / f"{config.name}.pt"
    card = Path(path).with_suffix(".json")
    return card if card.is_file() else None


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
