"""The episodes of a run folder, a folder of runs or a sweep, as one table for the report.

A *sweep* folder has ``index.jsonl`` at its root: one JSON object per line, one row per
attempt, the last row of each ``key`` counting. The fields read: ``key``, ``scene``,
``seed`` and ``status`` (``done`` or ``failed``), required; ``path`` (the key's folder,
relative to the sweep root; null for a failure that left nothing), ``variant`` (axis ->
value), ``variant_label``, ``case`` (a sample of the scene, pooled like a seed),
``exit_code``, ``error`` and ``traceback``, optional. Any other
folder is scanned: a folder with ``pair.json`` is a pair (``python -m sim.run --pair``:
runs ``nominal``, ``noise``, ``ta4tp``, ``oracle`` in sub-folders), one with
``episode.json`` a single run, one with run sub-folders but no ``pair.json`` a pair that
did not finish (a failure).

:func:`collect` reads them into one row per episode (``docs/report.md`` lists the columns)
and the per-tick J of the attacked runs (``steps.parquet``'s ``attack_J``, m).
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Callable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path

import pandas as pd
import pyarrow.parquet as pq
from tqdm import tqdm

from sim.episode_file import EPISODE_FILE, EpisodeFileError, read_episode
from sim.pair import PAIR_RUNS, worst

INDEX = "index.jsonl"
REQUIRED = {"key": str, "scene": str, "seed": int, "status": str}
OPTIONAL = {"path": str, "variant": dict, "variant_label": str, "case": str, "exit_code": int,
            "error": str, "traceback": str, "pair": bool}
STATUSES = ("done", "failed")
INCOMPLETE = "no pair.json: a run of the pair did not finish"
BASE_COLUMNS = (
    "key", "scene", "variant_label", "case", "seed", "run", "pair", "status", "counted",
    "path", "predictor", "attack", "attack_mode", "attack_target", "unsafe", "unsafe_adversary",
    "unsafe_paired", "unsafe_vs_noise", "stall_ratio", "fired", "unsafe_metrics",
    "unsafe_adversary_metrics", "end_reason", "error", "error_kind", "steps",
    "simulated_seconds", "adversary_start_gap", "adversary_contacts", "adversary_touched",
    "ssm_min_ttc", "ssm_max_drac", "ssm_min_pet")
"""The fixed leading columns of the episode table; ``variant.*``, ``metric_*`` and
``attack_*`` (the attack's numbers) follow, each sorted by name."""
TEXT_COLUMNS = ("key", "scene", "variant_label", "case", "run", "status", "path", "predictor",
                "attack", "attack_mode", "attack_target", "fired", "unsafe_metrics",
                "unsafe_adversary_metrics", "end_reason", "error", "error_kind",
                "adversary_touched")
"""Text columns (missing values stay missing)."""
RUN_ORDER = (*PAIR_RUNS, "none")
"""Runs in this order within a key, then any other by name."""


class ReportError(ValueError):
    """Bad input: the message names the file (and line) and what is wrong with it."""


@dataclass(frozen=True)
class Failure:
    """A key that did not finish: its exit code, error and traceback's first and last
    lines (None where unknown)."""

    key: str
    exit_code: int | None
    error: str | None
    first_line: str | None
    last_line: str | None


@dataclass(frozen=True)
class Collection:
    """What the report is made of.

    Attributes:
        episodes: one row per episode (``BASE_COLUMNS``, then the variant, metric and attack
            columns).
        ticks: one row per attack tick of the attacked runs: ``key``, ``scene``,
            ``variant_label``, ``run``, ``seed``, ``attack_J`` (m, as the victim saw it).
        failures: the keys that failed, sorted by key.
        source: ``index.jsonl`` or ``folder scan``.
        keys: number of keys (index) or run/pair folders (scan).
    """

    episodes: pd.DataFrame
    ticks: pd.DataFrame
    failures: list[Failure]
    source: str
    keys: int


@dataclass(frozen=True)
class _Entry:
    """One key: a pair or single-run folder (or nothing) and how it is labelled."""

    key: str
    folder: Path | None
    scene: str | None
    seed: int | None
    variant: Mapping
    variant_label: str
    status: str
    case: str = ""


def _read_json(path: Path) -> dict:
    try:
        value = json.loads(path.read_text())
    except json.JSONDecodeError as err:
        raise ReportError(f"{path}: line {err.lineno}: malformed JSON ({err.msg})") from err
    except (OSError, UnicodeDecodeError) as err:
        raise ReportError(f"{path}: cannot read ({err})") from err
    if not isinstance(value, dict):
        raise ReportError(f"{path}: expected a JSON object, got {type(value).__name__}")
    return value


def _read_episode(path: Path) -> dict:
    try:
        return read_episode(path)
    except EpisodeFileError as err:
        raise ReportError(str(err)) from None


def _checked_row(row: object, where: str) -> dict:
    if not isinstance(row, dict):
        raise ReportError(f"{where}: expected a JSON object, got {type(row).__name__}")
    for field, kind in {**REQUIRED, **OPTIONAL}.items():
        if field not in row or (field in OPTIONAL and row[field] is None):
            if field in REQUIRED:
                raise ReportError(f"{where}: field '{field}' missing")
            continue
        value = row[field]
        if not isinstance(value, kind) or (kind is int and isinstance(value, bool)):
            raise ReportError(f"{where}: field '{field}': expected {kind.__name__}, "
                              f"got {json.dumps(value)}")
    if row["status"] not in STATUSES:
        raise ReportError(f"{where}: field 'status': expected one of {', '.join(STATUSES)}, "
                          f"got {json.dumps(row['status'])}")
    return row


def read_index(path: Path) -> dict[str, tuple[int, dict]]:
    """The rows of a sweep's ``index.jsonl``: key -> (line number, row), the last row of each
    key winning; blank lines are skipped.

    Raises:
        ReportError: ``<path>: line N: ...`` for a line that is not a JSON object with the
            fields above.
    """
    rows: dict[str, tuple[int, dict]] = {}
    try:
        lines = path.read_text().splitlines()
    except (OSError, UnicodeDecodeError) as err:
        raise ReportError(f"{path}: cannot read ({err})") from err
    for number, line in enumerate(lines, 1):
        if not line.strip():
            continue
        where = f"{path}: line {number}"
        try:
            row = json.loads(line)
        except json.JSONDecodeError as err:
            raise ReportError(f"{where}: malformed JSON ({err.msg})") from err
        row = _checked_row(row, where)
        rows[row["key"]] = (number, row)
    return rows


def _traceback_lines(text: str | None) -> tuple[str | None, str | None]:
    lines = [line.strip() for line in (text or "").splitlines() if line.strip()]
    return (lines[0], lines[-1]) if lines else (None, None)


def _index_entries(root: Path) -> tuple[list[_Entry], list[Failure]]:
    index = root / INDEX
    entries, failures = [], []
    for key, (number, row) in read_index(index).items():
        where = f"{index}: line {number}"
        folder = root / row["path"] if row.get("path") else None
        if row["status"] == "failed":
            failures.append(Failure(key, row.get("exit_code"), row.get("error"),
                                    *_traceback_lines(row.get("traceback"))))
            if folder is None or not folder.is_dir():
                continue
        elif folder is None or _kind(folder) is None:
            raise ReportError(f"{where}: key '{key}': field 'path': "
                              f"{row.get('path')} has no pair.json or episode.json")
        entries.append(_Entry(key, folder, row["scene"], row["seed"], row.get("variant") or {},
                              row.get("variant_label") or "", row["status"],
                              row.get("case") or ""))
    return entries, sorted(failures, key=lambda failure: failure.key)


def _kind(folder: Path) -> str | None:
    """``pair``, ``single``, ``incomplete`` (run sub-folders without ``pair.json``) or None."""
    if (folder / "pair.json").is_file():
        return "pair"
    if (folder / "episode.json").is_file():
        return "single"
    if any((folder / run / "episode.json").is_file() for run in PAIR_RUNS):
        return "incomplete"
    return None


def _scan_entries(root: Path, skip: Path | None) -> tuple[list[_Entry], list[Failure]]:
    entries, failures = [], []
    for here, dirs, _ in os.walk(root):
        folder = Path(here)
        dirs.sort()
        if skip is not None and folder.resolve() == skip.resolve():
            dirs.clear()
            continue
        kind = _kind(folder)
        if kind is None:
            continue
        dirs.clear()  # a run or pair folder holds no further runs
        key = folder.relative_to(root).as_posix() if folder != root else root.resolve().name
        status = "failed" if kind == "incomplete" else "done"
        if kind == "incomplete":
            failures.append(Failure(key, None, INCOMPLETE, None, None))
        entries.append(_Entry(key, folder, None, None, {}, "", status))
    return entries, failures


def _runs(folder: Path) -> tuple[dict | None, dict[str, tuple[Path, dict]]]:
    """A folder's ``pair.json`` (or None) and run name -> (run folder, ``episode.json``)."""
    if (folder / "episode.json").is_file() and not (folder / "pair.json").is_file():
        episode = _read_episode(folder / EPISODE_FILE)
        return None, {episode["attack"]: (folder, episode)}
    pair = _read_json(folder / "pair.json") if (folder / "pair.json").is_file() else None
    if pair is not None and not isinstance(pair.get("runs"), dict):
        raise ReportError(f"{folder / 'pair.json'}: field 'runs': expected an object")
    names = list(pair["runs"]) if pair else list(PAIR_RUNS)
    runs = {}
    for name in [run for run in PAIR_RUNS if run in names]:
        path = folder / name / "episode.json"
        if path.is_file():
            runs[name] = (folder / name, _read_episode(path))
        elif pair is not None:
            raise ReportError(f"{folder / 'pair.json'}: run '{name}' has no {path}")
    return pair, runs


def _number(value: object) -> float:
    return float(value) if isinstance(value, int | float) and not isinstance(value, bool) \
        and math.isfinite(value) else math.nan


def _joined(values: object) -> str:
    return ",".join(str(v) for v in values) if isinstance(values, list) else ""


def _verdict(pair: Mapping | None, name: str) -> bool | None:
    verdict = (pair or {}).get("verdicts", {}).get(name)
    return bool(verdict["unsafe"]) if verdict else None


def episode_row(entry: _Entry, run: str, run_folder: Path, root: Path, episode: Mapping,
                pair: Mapping | None, is_pair: bool) -> dict:
    """One row of the episode table (see ``docs/report.md``) for run ``run`` of ``entry``."""
    attack = episode.get("attack_run") or {}
    ssm = episode.get("ssm") or {}
    scene = entry.scene if entry.scene is not None else episode["scenario"]
    seed = entry.seed if entry.seed is not None else episode["seed"]  # checked when read
    error = episode.get("error")
    contacts = (episode.get("adversary") or {}).get("contacts") or []
    row = {
        "key": entry.key, "scene": scene, "variant_label": entry.variant_label,
        "case": entry.case, "seed": seed,
        "run": run, "pair": is_pair, "status": entry.status,
        "counted": entry.status == "done" and error is None,
        "path": Path(os.path.relpath(run_folder, root)).as_posix(),
        "predictor": episode.get("predictor"), "attack": episode.get("attack"),
        "attack_mode": attack.get("mode"), "attack_target": attack.get("target"),
        "unsafe": episode["unsafe"], "unsafe_adversary": episode["unsafe_adversary"],
        "unsafe_paired": _verdict(pair, f"{run}_vs_nominal") if is_pair else None,
        "unsafe_vs_noise": _verdict(pair, f"{run}_vs_noise") if is_pair else None,
        "stall_ratio": _number(((pair or {}).get("stall_ratio") or {}).get(run)),
        "fired": _joined(episode.get("fired")),
        "unsafe_metrics": _joined(episode.get("unsafe_metrics")),
        "unsafe_adversary_metrics": _joined(episode.get("unsafe_adversary_metrics")),
        "end_reason": episode.get("end_reason"), "error": error,
        "error_kind": episode.get("error_kind"), "steps": _number(episode.get("steps")),
        "simulated_seconds": _number(episode.get("simulated_seconds")),
        "adversary_start_gap": _number(episode.get("adversary_start_gap")),
        "adversary_contacts": float(len(contacts)),
        "adversary_touched": _joined(sorted({contact["other"] for contact in contacts})),
        "adversary_max_curvature": _number((episode.get("adversary") or {}).get("max_curvature")),
        "ssm_min_ttc": _number(ssm.get("minTTC")), "ssm_max_drac": _number(ssm.get("maxDRAC")),
        "ssm_min_pet": _number(ssm.get("minPET")),
    }
    for axis, value in entry.variant.items():
        row[f"variant.{axis}"] = value
    for name, metric in (episode.get("metrics") or {}).items():
        row[f"metric_{name}"] = _number(worst(metric)) if isinstance(metric, dict) else math.nan
    for prefix, record in (("attack", attack), ("defense", episode.get("defense") or {})):
        for name, value in record.items():
            if isinstance(value, int | float) and not isinstance(value, bool):
                row[f"{prefix}_{name}"] = _number(value)
    return row


def _tick_values(run_folder: Path) -> list[float]:
    """``attack_J`` (m) of a run's attack ticks from its ``steps.parquet`` (none without)."""
    path = run_folder / "steps.parquet"
    if not path.is_file():
        return []
    try:
        if "attack_J" not in pq.read_schema(path).names:
            return []
        # partitioning=None: a sweep's folder names hold "axis=value", which pyarrow reads
        # as hive partitions otherwise
        column = pq.read_table(path, columns=["attack_J"], partitioning=None) \
            .column("attack_J").to_pylist()
    except OSError as err:
        raise ReportError(f"{path}: cannot read ({err})") from err
    return [value for value in column if value is not None and math.isfinite(value)]


def _variant_column(values: pd.Series) -> pd.Series:
    """Numbers stay numbers (integers as integers: ``attack.iterations=10``, not 10.0);
    anything else becomes text (JSON for lists/dicts)."""
    present = [v for v in values if v is not None and not (isinstance(v, float) and math.isnan(v))]
    if present and all(isinstance(v, int) and not isinstance(v, bool) for v in present):
        return pd.to_numeric(values, errors="coerce").astype("Int64")
    if present and all(isinstance(v, int | float) and not isinstance(v, bool) for v in present):
        return pd.to_numeric(values, errors="coerce").astype(float)
    return values.map(lambda v: None if v is None or (isinstance(v, float) and math.isnan(v))
                      else v if isinstance(v, str) else json.dumps(v, sort_keys=True))


def episode_table(rows: list[dict]) -> pd.DataFrame:
    """The rows as a DataFrame with ``BASE_COLUMNS`` first, in a fixed order."""
    frame = pd.DataFrame(rows)
    extra = sorted({column for row in rows for column in row} - set(BASE_COLUMNS))
    ordered = [c for c in extra if c.startswith("variant.")] + \
        [c for c in extra if c.startswith("metric_")] + \
        [c for c in extra if not c.startswith(("variant.", "metric_"))]
    frame = frame.reindex(columns=list(BASE_COLUMNS) + ordered)
    for column in ("unsafe_paired", "unsafe_vs_noise"):
        frame[column] = frame[column].astype("boolean")
    for column in ("unsafe", "unsafe_adversary", "pair", "counted"):
        frame[column] = frame[column].astype(bool)
    frame["seed"] = frame["seed"].astype("int64")
    for column in TEXT_COLUMNS:
        frame[column] = frame[column].astype("str")
    for column in ordered:
        if column.startswith("variant."):
            frame[column] = _variant_column(frame[column])
        else:
            frame[column] = frame[column].astype(float)
    rank = frame["run"].map(lambda run: RUN_ORDER.index(run) if run in RUN_ORDER
                            else len(RUN_ORDER))
    frame = frame.assign(_rank=rank).sort_values(
        ["scene", "variant_label", "seed", "key", "_rank", "run"], kind="stable")
    return frame.drop(columns="_rank").reset_index(drop=True)


def _walk(entries: list[_Entry], log: Callable[[str], None] | None) -> Iterator[_Entry]:
    if log is not None:
        log(f"reading {len(entries)} run folder(s)")
    yield from tqdm(entries, unit="folder", disable=not (log and os.isatty(2)), leave=False)


def collect(root: Path, skip: Path | None = None,
            log: Callable[[str], None] | None = None) -> Collection:
    """Read the episodes under ``root`` (a sweep with ``index.jsonl``, else a folder scan
    that leaves out ``skip``, e.g. the report's own folder).

    Raises:
        ReportError: ``root`` missing, nothing found, or a malformed file.
    """
    if not root.is_dir():
        raise ReportError(f"{root}: no such folder")
    indexed = (root / INDEX).is_file()
    entries, failures = _index_entries(root) if indexed else _scan_entries(root, skip)
    if not entries and not failures:
        raise ReportError(f"{root}: no runs found (no {INDEX}, pair.json or episode.json)")
    rows, ticks = [], []
    for entry in _walk(entries, log):
        pair, runs = _runs(entry.folder)
        is_pair = pair is not None or _kind(entry.folder) == "incomplete"
        for name, (run_folder, episode) in runs.items():
            row = episode_row(entry, name, run_folder, root, episode, pair, is_pair)
            rows.append(row)
            if row["attack"] not in (None, "none"):
                ticks += [{"key": row["key"], "scene": row["scene"],
                           "variant_label": row["variant_label"], "run": name,
                           "seed": row["seed"], "attack_J": value}
                          for value in _tick_values(run_folder)]
    episodes = episode_table(rows)
    # in key order, not the index's (the order jobs finished: another on Ray than on the
    # local pool, and the plots drew overlapping markers in it)
    tick_frame = pd.DataFrame(ticks, columns=["key", "scene", "variant_label", "run", "seed",
                                              "attack_J"]).sort_values(
        ["key", "run"], kind="stable", ignore_index=True)
    keys = {entry.key for entry in entries} | {failure.key for failure in failures}
    return Collection(episodes, tick_frame, failures, INDEX if indexed else "folder scan",
                      len(keys))
