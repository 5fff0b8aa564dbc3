"""Training of the learned predictors.

``python -m predictors.train --model {grip,trajectron,lstm} --data {apolloscape,sumo-6-6,sumo-4-12}
[--epochs N] [--seed N] [--out DIR] [--force] [--data-dir DIR] [--threads N] [--hparams JSON]``

Adam with gradient-norm clipping and a cosine learning-rate schedule (per
epoch); every training scene is rotated by a random angle and shifted by a
random offset (both from the seed). After each epoch the focal ADE/FDE on the
validation split is measured; the best epoch's weights are kept and saved as
``<out>/<model>-<data>.pt`` with its model card ``<model>-<data>.json``
(data, split, epochs, seed, parameters, training time, test ADE/FDE and the
constant-velocity ADE/FDE on the same test cases). ``--out`` defaults to
``runs/checkpoints/``; the shipped checkpoints were written with ``--out
predictors/checkpoints --force``. With one thread the same seed gives the same
weights (more threads may differ in the last digits).
"""

from __future__ import annotations

import argparse
import contextlib
import copy
import importlib
import json
import math
import sys
import time
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from predictors.base import Predictor
from predictors.baselines import ConstantVelocity
from predictors.checkpoint import class_path, save_checkpoint
from predictors.cli import input_error
from predictors.data import DATASETS, SceneWindows, dataset_files, horizon, load_windows
from predictors.evaluate import accuracy, batches
from predictors.paths import portable

MODELS: dict[str, str] = {
    "lstm": "predictors.baselines:LSTMPredictor",
    "grip": "predictors.grip:GripPredictor",
    "trajectron": "predictors.trajectron:TrajectronPredictor",
}
SPLIT_RULE = "sorted relative paths; index i % 5 == 3 -> val, i % 5 == 4 -> test, else train"
SHIFT_STD = 20.0  # metres, std of the random translation of a training scene


def build_model(model: str, P: int, F: int, dt: float, hparams: dict) -> Predictor:
    """A fresh ``model`` (a key of :data:`MODELS`) with hyper-parameters ``hparams``.

    Raises:
        ValueError: unknown model name or hyper-parameter.
    """
    if model not in MODELS:
        raise ValueError(f"unknown model {model!r}; known: {', '.join(MODELS)}")
    module_name, class_name = MODELS[model].split(":")
    cls = getattr(importlib.import_module(module_name), class_name)
    try:
        return cls(P=P, F=F, dt=dt, **hparams)
    except (TypeError, ValueError) as error:
        raise ValueError(f"--hparams {hparams}: {error}") from error


def augment(
    batch: dict, generator: torch.Generator
) -> tuple[torch.Tensor, torch.Tensor]:
    """Rotate each scene about the origin by a random angle and shift it by N(0, 20 m) per axis.

    Returns ``(history (B, A, P, 2), future (B, A, F, 2))`` metres; unobserved entries stay 0.
    """
    history, future = batch["history"], batch["future"]
    B = history.shape[0]
    angle = torch.rand(B, generator=generator) * (2 * math.pi)
    shift = torch.randn(B, 1, 1, 2, generator=generator) * SHIFT_STD
    c, s = torch.cos(angle).view(B, 1, 1), torch.sin(angle).view(B, 1, 1)

    def move(x: torch.Tensor, m: torch.Tensor) -> torch.Tensor:
        turned = torch.stack((c * x[..., 0] - s * x[..., 1], s * x[..., 0] + c * x[..., 1]), -1)
        return torch.where(m.unsqueeze(-1), turned + shift, torch.zeros_like(x))

    return move(history, batch["mask"]), move(future, batch["future_mask"])


def _progress(iterable, **kwargs):
    return tqdm(iterable, disable=not sys.stderr.isatty(), **kwargs)


def fit(
    model: Predictor,
    train: SceneWindows,
    val: SceneWindows,
    epochs: int,
    seed: int,
    batch_size: int = 32,
    lr: float = 2e-3,
    clip: float = 1.0,
    windows_per_epoch: int | None = None,
) -> tuple[Predictor, list[dict]]:
    """Train ``model`` in place and return it with the best validation epoch's weights.

    Each epoch visits the training windows in a random order, or a random
    ``windows_per_epoch`` of them (without replacement) when given.

    Returns:
        ``(model, history)``: one dict per epoch with the mean training loss and
        the validation ``ADE``/``FDE`` (metres, focal agents).

    Raises:
        FloatingPointError: no epoch gave a finite validation ADE (a diverged run
            kept its untrained weights and called epoch 0 its best).
    """
    torch.manual_seed(seed)
    generator = torch.Generator().manual_seed(seed)
    order_rng = np.random.default_rng(seed)
    optimiser = torch.optim.Adam(model.parameters(), lr=lr)
    schedule = torch.optim.lr_scheduler.CosineAnnealingLR(optimiser, T_max=max(epochs, 1))
    log: list[dict] = []
    best_state, best_ade = copy.deepcopy(model.state_dict()), math.inf
    bar = _progress(range(epochs), desc=f"train {model.name}", unit="epoch")
    for epoch in bar:
        order = order_rng.permutation(len(train))[:windows_per_epoch]
        loss = _train_epoch(model, train, order, batch_size, generator, optimiser, clip, epoch)
        schedule.step()
        scores = accuracy(model, val)
        log.append({"epoch": epoch, "loss": loss, "val_ADE": scores["ADE"],
                    "val_FDE": scores["FDE"]})  # NaN stays NaN here; the card writes null
        if scores["ADE"] < best_ade:
            best_ade, best_state = scores["ADE"], copy.deepcopy(model.state_dict())
        bar.set_postfix(loss=f"{log[-1]['loss']:.3f}", val_ade=f"{scores['ADE']:.3f}")
        tqdm.write(f"epoch {epoch}: loss {log[-1]['loss']:.4f}, validation ADE "
                   f"{scores['ADE']:.3f} m, FDE {scores['FDE']:.3f} m", file=sys.stderr)
    if not math.isfinite(best_ade):
        raise FloatingPointError(f"validation ADE was not finite in any of the {epochs} epoch(s) "
                                 f"(last training loss {log[-1]['loss'] if log else 'none'}): "
                                 "nothing worth saving; try a smaller --lr")
    model.load_state_dict(best_state)
    return model.eval(), log


def _train_epoch(model: Predictor, train: SceneWindows, order: np.ndarray, batch_size: int,
                 generator: torch.Generator, optimiser: torch.optim.Optimizer, clip: float,
                 epoch: int) -> float:
    """One pass over the training windows ``order`` (augmented, gradient norm clipped at
    ``clip``); returns the mean training loss."""
    model.train()
    losses = []
    for batch in batches(train, order, batch_size):
        history, future = augment(batch, generator)
        loss, _ = model.training_loss(
            history, batch["mask"], future, batch["future_mask"], batch["focal"], epoch
        )
        optimiser.zero_grad()
        loss.backward()
        torch.nn.utils.clip_grad_norm_(model.parameters(), clip)
        optimiser.step()
        losses.append(float(loss.detach()))
    return float(np.mean(losses))


def load_splits(
    data: str, data_dir: Path | None = None, val_windows: int | None = None
) -> dict[str, SceneWindows]:
    """The ``train``, ``val`` and ``test`` windows of ``data`` (see :func:`load_windows`).

    ``val_windows`` keeps that many evenly spaced validation windows for the
    per-epoch model selection (all by default); the test split is always whole.

    Raises:
        FileNotFoundError: the data is missing.
        ValueError: a split without files or windows, or a malformed track file
            (the message names file and line).
    """
    splits = {s: load_windows(data, s, data_dir) for s in ("train", "val", "test")}
    if val_windows is not None and val_windows < len(splits["val"]):
        pick = np.linspace(0, len(splits["val"]) - 1, val_windows).round().astype(int)
        splits["val"] = splits["val"].subset(np.unique(pick))
    return splits


def train(
    model: str,
    data: str,
    splits: dict[str, SceneWindows],
    epochs: int = 20,
    seed: int = 0,
    out: Path = Path("runs") / "checkpoints",
    data_dir: Path | None = None,
    hparams: dict | None = None,
    threads: int = 1,
    batch_size: int = 32,
    lr: float = 2e-3,
    windows_per_epoch: int | None = None,
) -> dict:
    """Train ``model`` on ``data``; save ``<out>/<model>-<data>.pt`` + ``.json``; return card.

    ``splits`` are the windows of :func:`load_splits` for ``data`` and
    ``data_dir`` (the folder whose split rule the card records).
    """
    torch.set_num_threads(threads)
    P, F = horizon(data)
    torch.manual_seed(seed)
    net = build_model(model, P, F, 0.5, hparams or {})
    started = time.perf_counter()
    net, log = fit(net, splits["train"], splits["val"], epochs, seed, batch_size, lr,
                   windows_per_epoch=windows_per_epoch)
    seconds = time.perf_counter() - started
    card = _model_card(net, model, data, splits, log, seconds, epochs, seed, data_dir,
                       threads, batch_size, lr, windows_per_epoch)
    save_checkpoint(net, Path(out) / f"{model}-{data}.pt", card)
    return card


def _model_card(net: Predictor, model: str, data: str, splits: dict[str, SceneWindows],
                log: list[dict], seconds: float, epochs: int, seed: int,
                data_dir: Path | None, threads: int, batch_size: int, lr: float,
                windows_per_epoch: int | None) -> dict:
    """The model card of a trained ``net``: settings, split files, epoch log (NaN as None)
    and its test ADE/FDE (metres) beside constant velocity's."""
    P, F = horizon(data)
    finite = [row for row in log if math.isfinite(row["val_ADE"])]
    best = min(finite, key=lambda row: row["val_ADE"]) if finite else None
    return {
        "name": f"{model}-{data}",
        "model": model,
        "class": class_path(net),
        "config": net.config(),
        "data": data,
        "P": P,
        "F": F,
        "dt": 0.5,
        "split": {"rule": SPLIT_RULE,
                  **{s: dataset_files(data, s, data_dir)[1] for s in ("train", "val", "test")}},
        "train_windows": len(splits["train"]),
        "kinematic_stats": splits["train"].stats.to_json(),
        "data_folder": portable(dataset_files(data, "train", data_dir)[0]),
        "windows_per_epoch": min(windows_per_epoch or len(splits["train"]), len(splits["train"])),
        "val_windows": len(splits["val"]),
        "epochs": epochs,
        "best_epoch": best["epoch"] if best else None,
        "seed": seed,
        "threads": threads,
        "optimiser": f"Adam lr={lr}, grad-norm clip 1.0, cosine schedule, batch {batch_size} "
                     "scenes, random rotation + N(0, 20 m) shift",
        "parameters": int(sum(p.numel() for p in net.parameters())),
        "training_seconds": round(seconds, 1),
        "test": accuracy(net, splits["test"]),
        "cv_test": accuracy(ConstantVelocity(P, F, 0.5), splits["test"]),
        "epoch_log": [{k: v if not isinstance(v, float) or math.isfinite(v) else None
                       for k, v in row.items()} for row in log],
        "torch": torch.__version__,
    }


def _parser() -> argparse.ArgumentParser:
    """The command line of ``python -m predictors.train``."""
    parser = argparse.ArgumentParser(prog="python -m predictors.train", description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", choices=tuple(MODELS), required=True)
    parser.add_argument("--data", choices=DATASETS, required=True)
    parser.add_argument("--epochs", type=int, default=20)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--out", type=Path, default=Path("runs") / "checkpoints",
                        help="folder of <model>-<data>.pt and .json (default: "
                             "runs/checkpoints; an existing checkpoint needs --force)")
    parser.add_argument("--force", action="store_true",
                        help="replace an existing checkpoint of the same name in --out")
    parser.add_argument("--data-dir", type=Path, default=None)
    parser.add_argument("--threads", type=int, default=1, help="torch threads (1 = deterministic)")
    parser.add_argument("--batch-size", type=int, default=32)
    parser.add_argument("--lr", type=float, default=2e-3)
    parser.add_argument("--windows-per-epoch", type=int, default=None,
                        help="random training windows per epoch (default: all)")
    parser.add_argument("--val-windows", type=int, default=None,
                        help="evenly spaced validation windows for model selection (default: all)")
    parser.add_argument("--hparams", type=str, default="{}", help='JSON, e.g. \'{"hidden": 32}\'')
    return parser


def parse_args(argv: list[str] | None) -> tuple[argparse.Namespace, dict]:
    """The options, checked, and ``--hparams`` as a dict.

    Raises:
        SystemExit: status 2 with the usage and the bad option on stderr.
    """
    parser = _parser()
    args = parser.parse_args(argv)
    try:
        hparams = json.loads(args.hparams)
    except json.JSONDecodeError as error:
        parser.error(f"--hparams is not JSON: {error}")
    if not isinstance(hparams, dict):
        parser.error("--hparams must be a JSON object")
    try:
        build_model(args.model, *horizon(args.data), 0.5, hparams)
    except ValueError as error:
        parser.error(str(error))
    for name in ("epochs", "windows_per_epoch", "val_windows", "batch_size", "threads"):
        value = getattr(args, name)
        if value is not None and value < 1:
            parser.error(f"--{name.replace('_', '-')} must be >= 1")
    if not 0 <= args.seed < 2**32:
        parser.error(f"--seed must be in [0, 2^32), got {args.seed}")
    if not (math.isfinite(args.lr) and args.lr > 0):
        parser.error(f"--lr must be a finite number > 0, got {args.lr}")
    if args.out.exists() and not args.out.is_dir():
        parser.error(f"--out {args.out} is a file, not a folder")
    target = args.out / f"{args.model}-{args.data}.pt"
    if target.exists() and not args.force:
        parser.error(f"--out: {target} exists; pass --force to replace it (or choose another "
                     "--out)")
    return args, hparams


def main(argv: list[str] | None = None) -> None:
    """Train one model on one data set and write its checkpoint and model card."""
    args, hparams = parse_args(argv)
    try:  # a missing folder or split, a malformed track file (file:line in the message)
        splits = load_splits(args.data, args.data_dir, args.val_windows)
    except (FileNotFoundError, ValueError) as error:
        input_error(f"--data {args.data}: {error}")
    try:  # before the training, not after it
        args.out.mkdir(parents=True, exist_ok=True)
    except OSError as error:
        input_error(f"--out {args.out}: cannot create it ({error})")
    try:
        card = train(args.model, args.data, splits, args.epochs, args.seed, args.out,
                     args.data_dir, hparams, args.threads, args.batch_size, args.lr,
                     args.windows_per_epoch)
    except FloatingPointError as error:
        with contextlib.suppress(OSError):  # an --out made for this run stays only if used
            args.out.rmdir()
        print(f"error: {error}", file=sys.stderr)
        raise SystemExit(1) from None
    print(f"{card['name']}: {card['parameters']} parameters, {card['training_seconds']} s, "
          f"best epoch {card['best_epoch']}, test ADE {card['test']['ADE']:.3f} m "
          f"FDE {card['test']['FDE']:.3f} m (constant velocity {card['cv_test']['ADE']:.3f} / "
          f"{card['cv_test']['FDE']:.3f} m, {card['test']['cases']} cases)")


if __name__ == "__main__":
    main()
