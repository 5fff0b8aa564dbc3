"""Datasets of scene windows: ``load_windows(data, split)``.

Datasets (all Apolloscape-format text files at 2 Hz, dt = 0.5 s):

- ``apolloscape`` (P = 6, F = 6): the 45 ``prediction_train`` files of the
  ApolloScape trajectory dataset (Baidu; TrafficPredict, Ma et al., AAAI 2019;
  non-commercial research licence). Default location
  ``<checkout>/../shared/data/apolloscape/prediction_train`` when it exists,
  else ``data_dir`` is required.
- ``sumo-6-6`` (P = 6, F = 6) and ``sumo-4-12`` (P = 4, F = 12): tracks that
  ``python -m sim.dataset`` records from SUMO scenes. Default location: the
  copy shipped in ``predictors/data/sumo/``, else ``data_cache/sumo-tracks/``.

Split rule (by file, so no scene leaks across splits): sort the files' paths
relative to the data folder; the file at index i goes to ``val`` when
i % 5 == 3, to ``test`` when i % 5 == 4, else to ``train``. ``all`` is every
file. For the 45 Apolloscape files this gives:

- val: result_9050_2, 9052_1, 9053_14, 9054_2, 9055_1, 9056_9, 9059_6,
  9061_8, 9063_6
- test: result_9050_4, 9052_3, 9053_2, 9054_5, 9055_4, 9057_5, 9059_8,
  9063_11, 9063_7
- train: the other 27 files.

Windows end every frame (stride 1) in every split. ``stats`` of the returned
windows are over the vehicles of the split's files (see
:mod:`predictors.stats`); the shipped ``predictors/stats/<data>.json`` are
those of the ``test`` split (the paper's rule). Results are cached under
``data_cache/windows/`` keyed by a hash of the code version, the settings and
the files' contents.
"""

from __future__ import annotations

import dataclasses
import gzip
import hashlib
import json
import os
import shutil
import warnings
from pathlib import Path

import numpy as np

from predictors.apolloscape import DT, read_tracks
from predictors.files import write_atomic, write_text_atomic
from predictors.stats import KinematicStats, compute_stats, load_stats
from predictors.windows import SceneWindows, file_windows, stack_windows

__all__ = [
    "DATASETS", "SPLITS", "KinematicStats", "SceneWindows", "dataset_files", "horizon",
    "load_stats", "load_windows", "split_files",
]

DATASETS: tuple[str, ...] = ("apolloscape", "sumo-6-6", "sumo-4-12")
SPLITS: tuple[str, ...] = ("train", "val", "test", "all")
_HORIZONS: dict[str, tuple[int, int]] = {
    "apolloscape": (6, 6), "sumo-6-6": (6, 6), "sumo-4-12": (4, 12),
}
_CACHE_VERSION = "windows-v2"  # v2: positions relative to a per-window origin
_PACKAGE = Path(__file__).resolve().parent
_ROOT = _PACKAGE.parent
APOLLOSCAPE_DIR = _ROOT.parent / "shared" / "data" / "apolloscape" / "prediction_train"
SHIPPED_SUMO_DIR = _PACKAGE / "data" / "sumo"
SUMO_TRACKS_DIR = _ROOT / "data_cache" / "sumo-tracks"
CACHE_DIR = Path(os.environ.get("TA4TP_CACHE", _ROOT / "data_cache")) / "windows"
"""Window cache: ``$TA4TP_CACHE/windows/`` (default ``<repository>/data_cache/windows/``)."""
SUMO_COMMAND = "python -m sim.dataset"


def horizon(data: str) -> tuple[int, int]:
    """(P, F) of dataset ``data``."""
    _check_name(data)
    return _HORIZONS[data]


def _check_name(data: str) -> None:
    if data not in DATASETS:
        raise ValueError(f"unknown dataset {data!r}; known: {', '.join(DATASETS)}")


TRACK_SUFFIXES = (".txt", ".txt.gz")
"""Names of track files (any case: ``.TXT`` too)."""


def _walk_files(folder: Path) -> list[Path]:
    """Every regular file under ``folder``, following symlinked folders (each real folder
    once); hidden files and folders (a leading ``.``: editor checkpoints, macOS ``._``
    forks) are not data and are skipped."""
    found: list[Path] = []
    visited: set[str] = set()
    for root, dirs, names in os.walk(folder, followlinks=True):
        real = os.path.realpath(root)
        if real in visited:  # a link back up the tree, or a second way into one folder
            dirs[:] = []
            continue
        visited.add(real)
        # real folders before links to them, each in name order: the same names everywhere
        dirs[:] = sorted((d for d in dirs if not d.startswith(".")),
                         key=lambda d: (os.path.islink(os.path.join(root, d)), d))
        found += [Path(root) / name for name in sorted(names)
                  if not name.startswith(".") and (Path(root) / name).is_file()]
    return sorted(found, key=lambda p: p.relative_to(folder).as_posix())


def _track_files(folder: Path) -> list[Path]:
    """The track files (:data:`TRACK_SUFFIXES`, documentation such as ``README.txt``
    aside) of :func:`_walk_files`, sorted."""
    return [p for p in _walk_files(folder)
            if p.name.lower().endswith(TRACK_SUFFIXES) and not _documentation(p)]


def _documentation(path: Path) -> bool:
    """A file that documents data rather than holds it (README, LICENSE, *.md, *.json...)."""
    return path.suffix.lower() in {".md", ".rst", ".json", ".pdf", ".html"} or \
        path.name.split(".")[0].upper() in {"README", "LICENSE", "COPYING", "NOTICE",
                                            "ATTRIBUTION"}


def _warn_about_the_folder(folder: Path, files: list[str]) -> None:
    """Warn about files of a user's folder that are skipped (documentation aside), and about
    identical files (their windows count twice, and across splits the test split sees
    training data)."""
    skipped = [p.relative_to(folder).as_posix() for p in _walk_files(folder)
               if not p.name.lower().endswith(TRACK_SUFFIXES) and not _documentation(p)]
    if skipped:
        warnings.warn(f"{folder}: {len(skipped)} file(s) skipped, not *.txt or *.txt.gz: "
                      f"{', '.join(skipped[:5])}" + (", ..." if len(skipped) > 5 else ""),
                      stacklevel=4)
    first_of: dict[bytes, str] = {}
    for name in files:
        digest = hashlib.sha256((folder / name).read_bytes()).digest()
        if digest in first_of:
            warnings.warn(f"{folder}: {name} is identical to {first_of[digest]}: its windows "
                          "count twice (and may sit in another split)", stacklevel=4)
        first_of.setdefault(digest, name)


def default_dir(data: str) -> Path:
    """Where ``data`` is read from when no ``data_dir`` is given.

    Raises:
        FileNotFoundError: no default copy exists; the message says how to get one.
    """
    _check_name(data)
    if data == "apolloscape":
        if APOLLOSCAPE_DIR.is_dir():
            return APOLLOSCAPE_DIR
        raise FileNotFoundError(
            f"Apolloscape files not found at {APOLLOSCAPE_DIR}; pass --data-dir (data_dir=) with "
            "the folder of the prediction_train result_*_frame.txt files"
        )
    for folder in (SHIPPED_SUMO_DIR, SUMO_TRACKS_DIR):
        if folder.is_dir() and _track_files(folder):
            return folder
    raise FileNotFoundError(
        f"no SUMO track files in {SHIPPED_SUMO_DIR} or {SUMO_TRACKS_DIR}; generate them with "
        f"`{SUMO_COMMAND}` (writes {SUMO_TRACKS_DIR}/<scene>-seed<N>-<hash>/) or pass data_dir"
    )


def split_files(files: list[str]) -> dict[str, list[str]]:
    """Apply the split rule of the module docstring to relative file paths."""
    ordered = sorted(files)
    out: dict[str, list[str]] = {"train": [], "val": [], "test": [], "all": ordered}
    for i, name in enumerate(ordered):
        out["val" if i % 5 == 3 else "test" if i % 5 == 4 else "train"].append(name)
    return out


def dataset_files(data: str, split: str, data_dir: Path | None = None) -> tuple[Path, list[str]]:
    """(folder, sorted relative paths) of the files of ``split``.

    Raises:
        ValueError: unknown dataset or split, or the split has no file.
        FileNotFoundError: the folder is missing or holds no track file.
    """
    _check_name(data)
    if split not in SPLITS:
        raise ValueError(f"unknown split {split!r}; known: {', '.join(SPLITS)}")
    folder = Path(data_dir) if data_dir is not None else default_dir(data)
    if not folder.is_dir():
        raise FileNotFoundError(f"data folder not found: {folder}")
    files = [p.relative_to(folder).as_posix() for p in _track_files(folder)]
    if not files:
        raise FileNotFoundError(f"no *.txt or *.txt.gz track files in {folder}")
    if data_dir is not None:
        _warn_about_the_folder(folder, files)
    chosen = split_files(files)[split]
    if not chosen:
        raise ValueError(f"split {split!r} of {folder} is empty ({len(files)} files in all): "
                         "the files are split in sorted order, every 5th from the 4th to "
                         "'val' and from the 5th to 'test', the rest to 'train', so training "
                         "needs at least 5 files (python -m sim.dataset writes one per "
                         "--chunk seconds)")
    return folder, chosen


def _cache_key(data: str, split: str, folder: Path, files: list[str]) -> str:
    digest = hashlib.sha256(f"{_CACHE_VERSION}|{data}|{split}|{horizon(data)}".encode())
    for name in files:
        digest.update(name.encode())
        digest.update(hashlib.sha256((folder / name).read_bytes()).digest())
    return digest.hexdigest()[:16]


def _save(windows: SceneWindows, path: Path) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays = {
        "history": windows.history,
        "history_mask": windows.history_mask,
        "future": windows.future,
        "future_mask": windows.future_mask,
        "agent_type": windows.agent_type,
        "focal": windows.focal,
        "frame": windows.frame,
        "origin": windows.origin,
        "source": np.array(windows.source, dtype=str),
    }
    write_atomic(path, lambda tmp: np.savez_compressed(tmp, **arrays))
    write_text_atomic(path.with_suffix(".stats.json"),
                      json.dumps(windows.stats.to_json(), indent=2))


def _load(path: Path, P: int, F: int) -> SceneWindows:
    stats = KinematicStats.from_json(json.loads(path.with_suffix(".stats.json").read_text()))
    with np.load(path) as z:
        return SceneWindows(
            history=z["history"],
            history_mask=z["history_mask"],
            future=z["future"],
            future_mask=z["future_mask"],
            agent_type=z["agent_type"],
            focal=z["focal"],
            source=tuple(str(s) for s in z["source"]),
            frame=z["frame"],
            origin=z["origin"],
            P=P,
            F=F,
            dt=DT,
            stats=stats,
        )


def load_windows(
    data: str, split: str, data_dir: Path | None = None, *, cache_dir: Path | None = CACHE_DIR
) -> SceneWindows:
    """Scene windows of ``split`` of dataset ``data``.

    Args:
        data: one of :data:`DATASETS`.
        split: one of :data:`SPLITS` (``all`` = every window of every file).
        data_dir: folder of Apolloscape-format files overriding the default.
        cache_dir: where windows are cached; None disables the cache.

    Raises:
        ValueError: unknown dataset/split, a malformed file (file and line in
            the message), or no window with a focal agent.
        FileNotFoundError: the data is missing (the message says how to get it).
    """
    P, F = horizon(data)
    folder, files = dataset_files(data, split, data_dir)
    cache_path = None
    if cache_dir is not None:
        key = _cache_key(data, split, folder, files)
        cache_path = Path(cache_dir) / f"{data}-{split}-{key}.npz"
        if cache_path.is_file() and cache_path.with_suffix(".stats.json").is_file():
            return _load(cache_path, P, F)
    all_tracks = [dataclasses.replace(read_tracks(folder / name), source=name) for name in files]
    where = f"{folder} ({split} split: {len(files)} file(s), {', '.join(files[:3])}" + (
        ", ...)" if len(files) > 3 else ")")
    parts = [file_windows(tracks, P, F, DT) for tracks in all_tracks]
    try:
        stats = compute_stats(all_tracks, DT)
    except ValueError as err:
        raise ValueError(f"{where}: {err}") from None
    windows = stack_windows(parts, P, F, DT, stats)
    if len(windows) == 0:
        raise ValueError(f"{where}: no window of P={P}, F={F} frames with a moving vehicle")
    if cache_path is not None:
        _save(windows, cache_path)
    return windows


def ship_sumo_tracks(
    source: Path = SUMO_TRACKS_DIR, target: Path = SHIPPED_SUMO_DIR, pattern: str = "*"
) -> int:
    """Copy the track files of the run folders ``source/<pattern>`` to ``target``, gzip-compressed.

    Relative paths are kept with ``.gz`` added (byte-identical output for
    identical input); each folder's ``meta.json`` (the generator's
    parameters) is copied as is. Returns the number of track files written.

    Raises:
        FileNotFoundError: no track file matches.
    """
    folders = sorted(p for p in Path(source).glob(pattern) if p.is_dir())
    count = 0
    for folder in folders:
        for path in _track_files(folder):
            name = path.relative_to(source).as_posix()
            out = target / (name if name.endswith(".gz") else name + ".gz")
            out.parent.mkdir(parents=True, exist_ok=True)
            raw = path.read_bytes()
            out.write_bytes(gzip.compress(gzip.decompress(raw) if name.endswith(".gz") else raw,
                                          mtime=0))
            count += 1
        if (folder / "meta.json").is_file():
            shutil.copyfile(folder / "meta.json", target / folder.name / "meta.json")
    if count == 0:
        raise FileNotFoundError(
            f"no track files in {source}/{pattern}; generate them with `{SUMO_COMMAND}`"
        )
    return count


def main(argv: list[str] | None = None) -> None:
    """``python -m predictors.data --data D [--data-dir DIR] [--ship]``: summary of every split.

    With ``--ship`` the test split's statistics are written to
    ``predictors/stats/<data>.json``; with ``--ship-tracks`` (before the
    summary) the SUMO track folders ``data_cache/sumo-tracks/PATTERN`` are
    copied, compressed, to ``predictors/data/sumo``.
    """
    import argparse

    from predictors.stats import SHIPPED_DIR

    parser = argparse.ArgumentParser(prog="python -m predictors.data", description=main.__doc__)
    parser.add_argument("--data", choices=DATASETS, required=True)
    parser.add_argument("--data-dir", type=Path, default=None)
    parser.add_argument("--ship", action="store_true", help="write predictors/stats/<data>.json")
    parser.add_argument("--ship-tracks", nargs="?", const="*", default=None, metavar="PATTERN",
                        help="copy data_cache/sumo-tracks/PATTERN to predictors/data/sumo (gzip)")
    args = parser.parse_args(argv)
    if args.ship_tracks is not None:
        count = ship_sumo_tracks(pattern=args.ship_tracks)
        print(f"shipped {count} track files to {SHIPPED_SUMO_DIR}")
    for split in ("train", "val", "test"):
        windows = load_windows(args.data, split, args.data_dir)
        print(
            f"{args.data} {split}: {len(set(windows.source))} files, {len(windows)} windows, "
            f"{len(windows.cases())} focal cases, A={windows.history.shape[1]}"
        )
    print("test-split kinematic bounds (mu -/+ 3 sigma):")
    for quantity, (low, high) in windows.stats.bounds().items():
        print(f"  {quantity}: [{low:.2f}, {high:.2f}]")
    if args.ship:
        SHIPPED_DIR.mkdir(exist_ok=True)
        path = SHIPPED_DIR / f"{args.data}.json"
        path.write_text(json.dumps(windows.stats.to_json(), indent=2) + "\n")
        print(f"wrote {path}")


if __name__ == "__main__":
    main()
