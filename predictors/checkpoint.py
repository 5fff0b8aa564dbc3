"""Saving and loading trained predictors: ``<name>.pt`` + ``<name>.json`` model card.

The ``.pt`` file holds ``{"class": "module:Class", "config": model.config(),
"state_dict": ...}`` and is read with ``torch.load(weights_only=True)``; only
classes of the ``predictors`` package are rebuilt.
"""

from __future__ import annotations

import importlib
import io
import json
from pathlib import Path

import torch

from predictors.base import Predictor
from predictors.files import write_atomic, write_text_atomic


class CheckpointError(ValueError):
    """A checkpoint file cannot be turned into a predictor; the message names the file."""


def class_path(model: Predictor) -> str:
    """``"module:Class"`` of ``model``."""
    return f"{type(model).__module__}:{type(model).__qualname__}"


def save_checkpoint(model: Predictor, path: Path, card: dict) -> None:
    """Write ``path`` (``<name>.pt``: class, config, state_dict) and ``<name>.json`` (``card``).

    Both files are written atomically (temporary file, then rename).
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {
        "class": class_path(model),
        "config": model.config(),
        "state_dict": {k: v.detach().cpu().clone() for k, v in model.state_dict().items()},
    }
    buffer = io.BytesIO()  # saved to a path, the archive's entries carry the temporary name
    torch.save(payload, buffer)
    write_atomic(path, lambda tmp: tmp.write_bytes(buffer.getvalue()))
    write_text_atomic(path.with_suffix(".json"), json.dumps(card, indent=2) + "\n")


def _resolve(name: str, source: Path) -> type[Predictor]:
    module_name, _, class_name = name.partition(":")
    if not (module_name == "predictors" or module_name.startswith("predictors.")) or not class_name:
        raise CheckpointError(f"{source}: class {name!r} is not a predictors.* class")
    try:
        cls = getattr(importlib.import_module(module_name), class_name)
    except (ImportError, AttributeError) as error:
        raise CheckpointError(f"{source}: cannot import class {name!r}: {error}") from error
    if not (isinstance(cls, type) and issubclass(cls, Predictor)):
        raise CheckpointError(f"{source}: {name!r} is not a Predictor")
    return cls


def _load_failure(error: Exception) -> str:
    """One line saying why ``torch.load`` failed, without its ``weights_only`` advice.

    For a refused unpickling the line is the unpickler's own reason (what
    follows ``WeightsUnpickler error:``), else the first sentence of the
    error's first non-empty line; the exception type leads
    (``UnpicklingError: Unsupported operand 110``, ``EOFError``).
    """
    text = str(error)
    _, marker, reason = text.partition("WeightsUnpickler error:")
    lines = [line.strip() for line in (reason if marker else text).splitlines() if line.strip()]
    if not lines:
        return type(error).__name__
    return f"{type(error).__name__}: {lines[0].split('. ')[0].removesuffix('.')}"


def load_checkpoint(path: Path) -> Predictor:
    """Rebuild the predictor saved at ``path``, in eval mode.

    Raises:
        FileNotFoundError: no such file.
        CheckpointError: unreadable file, missing field, unknown class, or a
            state_dict that does not fit the class built from the config.
    """
    path = Path(path)
    if not path.is_file():
        raise FileNotFoundError(f"checkpoint not found: {path}")
    try:
        payload = torch.load(path, map_location="cpu", weights_only=True)
    except Exception as error:  # torch raises several types for corrupt files
        raise CheckpointError(
            f"{path}: not a predictor checkpoint (torch.load failed: {_load_failure(error)})"
        ) from error
    if not isinstance(payload, dict):
        raise CheckpointError(f"{path}: not a checkpoint dictionary")
    missing = [k for k in ("class", "config", "state_dict") if k not in payload]
    if missing:
        raise CheckpointError(f"{path}: missing fields {missing}")
    cls = _resolve(payload["class"], path)
    try:
        model = cls(**payload["config"])
        model.load_state_dict(payload["state_dict"])
    except (TypeError, ValueError, RuntimeError) as error:
        raise CheckpointError(
            f"{path}: config/state_dict do not fit {cls.__name__}: {error}"
        ) from error
    return model.eval()
