"""Names -> ready predictors: ``predictors.load(name_or_path)``."""

from __future__ import annotations

import re
from pathlib import Path

from predictors.base import Predictor
from predictors.baselines import ConstantVelocity
from predictors.checkpoint import load_checkpoint

CHECKPOINT_DIR = Path(__file__).resolve().parent / "checkpoints"
_CV_NAME = re.compile(r"^cv(?:-(\d+)-(\d+))?$")


def shipped() -> list[str]:
    """Names of the checkpoints shipped in ``predictors/checkpoints/``, sorted."""
    return sorted(p.stem for p in CHECKPOINT_DIR.glob("*.pt"))


def load(name_or_path: str | Path) -> Predictor:
    """Return a predictor in eval mode.

    Names: ``cv`` (P=6, F=6, dt=0.5 s), ``cv-P-F``, a shipped checkpoint
    (``grip-apolloscape``, ``trajectron-sumo-4-12``, ``lstm-apolloscape``, ...:
    see :func:`shipped`), or a path to a ``.pt`` file.

    Raises:
        ValueError: the name is unknown (the message lists the known names), or a
            ``cv-P-F`` with P < 2 or F < 1.
        FileNotFoundError: a ``.pt`` path that does not exist.
    """
    text = str(name_or_path)
    match = _CV_NAME.match(text)
    if match:
        P, F = (int(match[1]), int(match[2])) if match[1] else (6, 6)
        return ConstantVelocity(P=P, F=F, dt=0.5).eval()  # ValueError for P < 2 or F < 1
    if text.endswith(".pt") or Path(text).is_file():
        return load_checkpoint(Path(text))
    if (CHECKPOINT_DIR / f"{text}.pt").is_file():
        return load_checkpoint(CHECKPOINT_DIR / f"{text}.pt")
    known = ", ".join(["cv", *shipped()])
    raise ValueError(f"unknown predictor {text!r}; known: {known}, cv-<P>-<F> with integers "
                     "(e.g. cv-4-12) or a path to a .pt file")
