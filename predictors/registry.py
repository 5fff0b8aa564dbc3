"""Names -> ready predictors: ``predictors.load(name_or_path)``."""

from __future__ import annotations

import re

from predictors.base import Predictor
from predictors.baselines import ConstantVelocity

_CV_NAME = re.compile(r"^cv(?:-(\d+)-(\d+))?$")


def load(name_or_path: str) -> Predictor:
    """Return a predictor in eval mode.

    Names: ``cv`` (P=6, F=6, dt=0.5 s) or ``cv-P-F``.

    Raises:
        ValueError: the name is unknown; the message lists the known names.
    """
    match = _CV_NAME.match(name_or_path)
    if match:
        P, F = (int(match[1]), int(match[2])) if match[1] else (6, 6)
        return ConstantVelocity(P=P, F=F, dt=0.5).eval()
    raise ValueError(f"unknown predictor {name_or_path!r}; known: cv, cv-P-F")
