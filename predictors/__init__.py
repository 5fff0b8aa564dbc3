"""Trajectory predictors, their datasets, training and shipped checkpoints."""

from predictors.base import Predictor
from predictors.registry import load

__all__ = ["Predictor", "load"]
