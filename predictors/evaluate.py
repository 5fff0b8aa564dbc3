"""Accuracy of predictors on focal agents: ADE/FDE in metres.

``python -m predictors.evaluate --data D [--data-dir DIR] [--model M ...] [--out DIR]``
evaluates every shipped checkpoint trained on ``D`` (or the models ``--model``
names: registry names or ``.pt`` files) and constant velocity on the test
split of ``D`` (or on every window of the Apolloscape-format files in
``--data-dir``), prints the table and writes ``<out>/accuracy.csv`` (columns
model, data, cases, ADE, FDE) and ``accuracy.md``; ``<out>`` defaults to
``runs/accuracy/<data>[-<folder name>]/``: the stored table
(``benchmarks/results/accuracy.*``) changes only with an explicit
``--out benchmarks/results``. Rows of other datasets already in that CSV are kept, so
running it once per dataset builds the combined table.
"""

from __future__ import annotations

import argparse
import json
from collections.abc import Callable, Iterator
from pathlib import Path

import numpy as np
import pandas as pd
import torch

from predictors.base import Predictor, check_horizon
from predictors.cli import input_error, phase
from predictors.data import DATASETS, SceneWindows, horizon, load_windows
from predictors.registry import CHECKPOINT_DIR, load

COLUMNS: tuple[str, ...] = ("model", "data", "cases", "ADE", "FDE")
PROG = "predictors.evaluate"
"""The name of the command in its progress lines."""
DEFAULT_OUT = Path("runs") / "accuracy"
"""Where a run writes without ``--out`` (one folder per data set and data folder)."""


def batches(windows: SceneWindows, index: np.ndarray, batch_size: int) -> Iterator[dict]:
    """Tensors of the windows ``index`` in chunks, agents trimmed to the chunk's largest count.

    Yields dicts with ``history (B, A, P, 2)`` m, ``mask (B, A, P)``, ``future (B, A, F, 2)`` m,
    ``future_mask (B, A, F)``, ``focal (B, A)`` (torch; bool masks).
    """
    for start in range(0, len(index), batch_size):
        rows = index[start : start + batch_size]
        A = max(int((windows.agent_type[rows] > 0).sum(1).max()), 1)
        yield {
            "history": torch.from_numpy(windows.history[rows, :A]),
            "mask": torch.from_numpy(windows.history_mask[rows, :A]),
            "future": torch.from_numpy(windows.future[rows, :A]),
            "future_mask": torch.from_numpy(windows.future_mask[rows, :A]),
            "focal": torch.from_numpy(windows.focal[rows, :A]),
        }


@torch.no_grad()
def displacement_errors(
    model: Predictor, windows: SceneWindows, batch_size: int = 64
) -> tuple[np.ndarray, np.ndarray]:
    """Per focal case, in the order of ``windows.cases()``: (ADE ``(M,)``, FDE ``(M,)``) metres.

    Scenes are predicted whole (every agent as context), in eval mode.

    Raises:
        ValueError: the model's P/F differ from the windows'.
    """
    check_horizon(model, windows.P, windows.F, dt=windows.dt)
    was_training = model.training
    model.eval()
    ade, fde = [], []
    index = np.arange(len(windows))
    for batch in batches(windows, index, batch_size):
        predicted = model.predict(batch["history"], batch["mask"])
        error = torch.linalg.norm(predicted - batch["future"], dim=-1)[batch["focal"]]  # (m, F)
        ade.append(error.mean(-1).numpy())
        fde.append(error[:, -1].numpy())
    model.train(was_training)
    return np.concatenate(ade).astype(np.float64), np.concatenate(fde).astype(np.float64)


def accuracy(model: Predictor, windows: SceneWindows, batch_size: int = 64) -> dict:
    """``{"cases": M, "ADE": mean metres, "FDE": mean metres}`` over the focal cases."""
    ade, fde = displacement_errors(model, windows, batch_size)
    return {"cases": int(len(ade)), "ADE": float(ade.mean()), "FDE": float(fde.mean())}


def shipped_for(data: str) -> list[str]:
    """Names of shipped checkpoints whose model card says they were trained on ``data``."""
    names = []
    for card_path in sorted(CHECKPOINT_DIR.glob("*.json")):
        card = json.loads(card_path.read_text())
        if card.get("data") == data and card_path.with_suffix(".pt").is_file():
            names.append(card_path.stem)
    return names


def evaluate(data: str, windows: SceneWindows, models: list[str] | None = None,
             progress: Callable[[str], None] = lambda label: None) -> pd.DataFrame:
    """Table (columns :data:`COLUMNS`) of ``models`` (registry names or ``.pt`` paths;
    default: every shipped model for ``data``) and constant velocity.

    ``windows`` are the scene windows to score (e.g. the test split of ``data``);
    ``progress`` is called with each model's label before it is scored.
    """
    P, F = horizon(data)
    rows = []
    names = shipped_for(data) if models is None else models
    for name in [*names, *([] if f"cv-{P}-{F}" in names else [f"cv-{P}-{F}"])]:
        label = _label(name)
        progress(label)
        rows.append({"model": label, "data": data, **accuracy(load(name), windows)})
    return pd.DataFrame(rows, columns=list(COLUMNS))


def _label(name: str) -> str:
    """A model's row name: a registry name as given; a checkpoint file by its stem, or by
    the path as given where the stem is a shipped model's name and the file another (one's
    own ``grip-sumo-6-6.pt`` beside the shipped one read as two rows ``grip-sumo-6-6``)."""
    if not name.endswith(".pt"):
        return name
    stem, shipped = Path(name).stem, CHECKPOINT_DIR / f"{Path(name).stem}.pt"
    if shipped.is_file() and Path(name).resolve() != shipped.resolve():
        return name
    return stem


def existing_table(out: Path) -> pd.DataFrame | None:
    """``out/accuracy.csv`` if it exists (None if not).

    Raises:
        ValueError: it is not an accuracy table of this tool (other columns, unreadable).
    """
    path = out / "accuracy.csv"
    if not path.is_file():
        return None
    try:
        old = pd.read_csv(path)
    except (ValueError, pd.errors.ParserError) as err:
        raise ValueError(f"{path}: not a readable CSV ({err})") from None
    if list(old.columns) != list(COLUMNS):
        raise ValueError(f"{path}: columns {list(old.columns)}, expected {list(COLUMNS)}")
    return old


def write_table(table: pd.DataFrame, out: Path) -> Path:
    """Merge ``table`` into ``out/accuracy.csv`` (replacing rows of its datasets); write a .md."""
    out.mkdir(parents=True, exist_ok=True)
    path = out / "accuracy.csv"
    old = existing_table(out)
    if old is not None:
        table = pd.concat([old[~old["data"].isin(table["data"])], table], ignore_index=True)
    table = table.sort_values(["data", "model"], kind="stable").reset_index(drop=True)
    table.to_csv(path, index=False, float_format="%.4f")
    lines = ["| model | data | cases | ADE (m) | FDE (m) |", "|---|---|---:|---:|---:|"]
    lines += [
        f"| {r.model} | {r.data} | {r.cases} | {r.ADE:.3f} | {r.FDE:.3f} |"
        for r in table.itertuples()
    ]
    (out / "accuracy.md").write_text("\n".join(lines) + "\n")
    return path


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m predictors.evaluate", description=__doc__)
    parser.add_argument("--data", choices=DATASETS, required=True)
    parser.add_argument("--data-dir", type=Path, default=None,
                        help="evaluate on every window of these Apolloscape-format files")
    parser.add_argument("--model", action="append", default=None, metavar="NAME_OR_PT",
                        help="a registry name or a .pt checkpoint to score (repeatable; default: "
                             "every shipped model trained on --data)")
    parser.add_argument("--out", type=Path, default=None,
                        help="default: runs/accuracy/<data>[-<folder name>]/ (the stored table "
                             "is benchmarks/results)")
    args = parser.parse_args(argv)
    if args.out is None:  # a README command must not change tracked files
        args.out = DEFAULT_OUT / (args.data if args.data_dir is None
                                  else f"{args.data}-{args.data_dir.resolve().name}")
    P, F = horizon(args.data)
    args.model = [f"cv-{P}-{F}" if name == "cv" else name for name in args.model or []] or None
    for name in args.model or []:  # before the data is read
        try:
            check_horizon(load(name), P, F, what=f"--data {args.data}")
        except (ValueError, FileNotFoundError) as error:
            input_error(f"--model {name}: {error}")
    try:  # before the evaluation: the table it would merge into must be ours
        existing_table(args.out)
    except ValueError as error:
        input_error(f"--out {args.out}: {error}")
    phase(PROG, f"reading the windows of {args.data}")
    try:  # a missing folder, a malformed track file (file:line in the message), no window
        windows = load_windows(args.data, "all" if args.data_dir is not None else "test",
                               args.data_dir)
    except (FileNotFoundError, ValueError) as error:
        input_error(f"--data {args.data}: {error}")
    table = evaluate(args.data, windows, args.model,
                     lambda label: phase(PROG, f"scoring {label} on {len(windows)} windows"))
    print(table.to_string(index=False, float_format=lambda v: f"{v:.3f}"))
    write_table(table, args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
