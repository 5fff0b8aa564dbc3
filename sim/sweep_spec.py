"""A sweep file: scenes x variants x seeds, validated like a scenario, as a list of jobs.

A sweep file (YAML)::

    name: closed_loop_attack        # optional; the output folder's default name
    scenes:                         # scenario files, relative to this file
      - ../phantom_cut_in.yaml
    seeds: {first: 1, count: 20}    # or a list of integers [1, 2, 5]
    pair: true                      # each seed a nominal / noise / ta4tp / oracle pair (--pair)
    record: false                   # write recording.rrd (default false)
    duration: 15.0                  # optional: s per episode, else each scene's own
    cases:                          # optional: samples of the scene, each its own fields
      - {case: veh299, victim.vehicle: veh299, victim.depart: 309.0}
      - {victim.vehicle: veh301, victim.depart: 312.0}   # named case2
    vary:                           # optional: scenario field -> values; all combinations
      demand.scale: [0.5, 1.0, 2.0]
      predictor.name: [cv, grip-sumo-6-6]
    baseline: predictor.name=cv     # optional: the report compares the other values with it

Every scene is validated with every case and every combination of ``vary`` before anything
runs; path values are read as the scenario reads its own paths (relative to the scenario
file). Each job is one ``sim.run`` of one scene, case, variant and seed, keyed
``<scene>[__<case>][__<axis>=<value>...]-seed<N>``. Cases are samples, as seeds are: the
report pools them (it groups by scene and variant), while variants are what it compares.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import numbers
import os
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from sim.scenario import (
    MAX_FILE_BYTES,
    PLAIN_CHARACTERS,
    PLAIN_NAME,
    YAML_LOADER,
    Scenario,
    ScenarioError,
    load_scenario,
)

_KNOWN = ("name", "scenes", "seeds", "pair", "record", "duration", "cases", "vary", "baseline")
CASE_KEY = "case"
"""The optional key of a case that names it (every other key is a scenario field)."""
_UNSAFE_CHARACTERS = re.compile(f"[^={PLAIN_CHARACTERS}]+")
"""Runs of what a job key may not hold: anything but a plain name's characters and '='."""
_NOT_PLAIN = re.compile(f"[^{PLAIN_CHARACTERS}]+")


def plain_name(text: str) -> str:
    """``text`` as a sweep or case name: each run of other characters one '-'."""
    return _NOT_PLAIN.sub("-", text)


class SweepError(ValueError):
    """A sweep file is invalid; the message names the file and the field."""


@dataclass(frozen=True)
class Job:
    """One episode (or one pair) of a sweep.

    Attributes:
        key: unique name of the job; its folder under ``<out>/runs/``.
        scene: the scenario's name.
        scenario_file: the scenario file, absolute (workers load it).
        scenario_arg: the scenario file as episode.json names it (relative to the working
            folder when inside it).
        overrides: dotted scenario field -> value of this case and variant.
        variant_label: ``axis=value`` parts joined by ``__`` ("" without ``vary``).
        case: the case's name ("" without ``cases``): a sample, pooled by the report.
        seed: the episode's seed.
        pair: run nominal / noise / ta4tp / oracle (``sim.run --pair``).
        record: write ``recording.rrd``.
        duration: s of the episode (None: the scene's).
    """

    key: str
    scene: str
    scenario_file: Path
    scenario_arg: str
    overrides: dict[str, Any] = field(default_factory=dict)
    variant_label: str = ""
    seed: int = 0
    pair: bool = False
    record: bool = False
    duration: float | None = None
    case: str = ""

    def row(self) -> dict[str, Any]:
        """The job's fields of an index row (JSON-ready): what it is and, under
        ``definition``, everything that decides its numbers (:meth:`definition`)."""
        return {"key": self.key, "scene": self.scene, "scenario_file": self.scenario_arg,
                "variant": self.overrides, "variant_label": self.variant_label,
                "case": self.case, "seed": self.seed, "pair": self.pair,
                "definition": self.definition()}

    def definition(self) -> dict[str, Any]:
        """What decides the job's numbers besides its key: the scenario file's content
        (SHA-256), the variant, seed, pair, duration and recording (JSON-ready)."""
        content = hashlib.sha256(self.scenario_file.read_bytes()).hexdigest() \
            if self.scenario_file.is_file() else None
        return {"scenario_sha256": content, "variant": self.overrides, "seed": self.seed,
                "pair": self.pair, "duration": self.duration, "record": self.record}


@dataclass(frozen=True)
class Sweep:
    """A validated sweep file.

    Attributes:
        name: the sweep's name.
        file: the sweep file.
        jobs: every job, in the order scenes x variants x seeds.
        baseline: ``(axis, value)`` the report compares the axis's other values with.
    """

    name: str
    file: Path
    jobs: tuple[Job, ...]
    baseline: tuple[str, str] | None = None


def _fail(file: Path, where: str, expected: str) -> SweepError:
    return SweepError(f"{file}: field '{where}': expected {expected}")


def _seeds(file: Path, value: Any) -> list[int]:
    if isinstance(value, dict) and set(value) == {"first", "count"}:
        first, count = value["first"], value["count"]
        if all(isinstance(v, int) and not isinstance(v, bool) for v in (first, count)) \
                and count >= 1 and first >= 0 and first + count <= 2**31:
            return list(range(first, first + count))
    elif isinstance(value, list) and value and all(
            isinstance(v, int) and not isinstance(v, bool) and 0 <= v < 2**31 for v in value):
        if len(set(value)) == len(value):
            return list(value)
        raise _fail(file, "seeds", "distinct seeds, got a repeated one")
    raise _fail(file, "seeds", "a list of integers in [0, 2^31) or {first: N, count: M} "
                               f"with count >= 1, got {value!r}")


def _flag(file: Path, data: dict, key: str) -> bool:
    value = data.get(key, False)
    if not isinstance(value, bool):
        raise _fail(file, key, f"true or false, got {value!r}")
    return value


def _plain(value: Any) -> str:
    text = Path(value).stem if isinstance(value, str) and "/" in value else str(value)
    return _UNSAFE_CHARACTERS.sub("-", text)


def _variants(file: Path, value: Any) -> list[dict[str, Any]]:
    if value is None:
        return [{}]
    if not isinstance(value, dict) or not value:
        raise _fail(file, "vary", "a mapping of scenario field paths to lists of values")
    for axis, values in value.items():
        if not isinstance(values, list) or not values:
            raise _fail(file, f"vary.{axis}", f"a non-empty list of values, got {values!r}")
    axes = list(value)
    return [dict(zip(axes, combination, strict=True))
            for combination in itertools.product(*(value[axis] for axis in axes))]


def _cases(file: Path, value: Any, axes: list[str]) -> list[tuple[str, dict[str, Any]]]:
    """``cases`` as (name, fields) pairs; ``[("", {})]`` without it."""
    if value is None:
        return [("", {})]
    if not isinstance(value, list) or not value:
        raise _fail(file, "cases", "a non-empty list of mappings of scenario field paths to "
                                   "values")
    out = []
    for index, case in enumerate(value):
        where = f"cases[{index}]"
        if not isinstance(case, dict) or not set(case) - {CASE_KEY}:
            raise _fail(file, where, f"a mapping of scenario field paths to values (and an "
                                     f"optional '{CASE_KEY}' name), got {case!r}")
        name = case.get(CASE_KEY, f"case{index + 1}")
        if not isinstance(name, str) or not PLAIN_NAME.fullmatch(name):
            raise _fail(file, f"{where}.{CASE_KEY}", f"a plain name (letters, digits, '-', '_', "
                                                    f"'.'), got {name!r}")
        if name in (n for n, _ in out):
            raise _fail(file, f"{where}.{CASE_KEY}", f"distinct names; {name!r} is repeated")
        fields = {str(k): v for k, v in case.items() if k != CASE_KEY}
        shared = sorted(set(fields) & set(axes))
        if shared:
            raise _fail(file, f"{where}.{shared[0]}", "a field that vary does not set too "
                                                      "(one value per job)")
        out.append((name, fields))
    return out


def variant_text(value: Any) -> str:
    """A ``vary`` value as sweeps and reports compare it: numbers by their value (``1`` and
    ``1.0`` are one value, written ``1``; numpy's too), text as it is, anything else as
    JSON (``true``, lists)."""
    if isinstance(value, numbers.Real) and not isinstance(value, bool | np.bool_):
        number = float(value)
        return str(int(number)) if number.is_integer() else repr(number)
    return value if isinstance(value, str) else json.dumps(value, sort_keys=True)


def baseline_text(value: str) -> str:
    """The ``VALUE`` of ``AXIS=VALUE`` as :func:`variant_text` writes it (read as YAML:
    ``0`` is the number, ``true`` the boolean)."""
    try:
        return variant_text(yaml.safe_load(value))
    except yaml.YAMLError:
        return value


def split_baseline(text: object) -> tuple[str, str] | None:
    """``AXIS=VALUE`` -> ``(AXIS, VALUE)``, stripped; None when it is not of that form."""
    axis, sep, value = text.partition("=") if isinstance(text, str) else ("", "", "")
    axis, value = axis.strip(), value.strip()
    return (axis, value) if sep and axis and value else None


def _baseline(file: Path, data: dict) -> tuple[str, str] | None:
    """The ``baseline: AXIS=VALUE`` of the sweep, checked against its ``vary``."""
    text = data.get("baseline")
    if text is None:
        return None
    vary = data.get("vary") or {}
    axis, value = split_baseline(text) or ("", "")
    if axis not in vary:
        raise _fail(file, "baseline", f"AXIS=VALUE with AXIS one of vary's axes "
                                      f"({', '.join(vary) or 'none'}), got {text!r}")
    values = [variant_text(v) for v in vary[axis]]
    if baseline_text(value) not in values:
        raise _fail(file, "baseline", f"a value of vary.{axis} ({', '.join(values)}), "
                                      f"got {value!r}")
    return axis, value


def _shown(path: Path) -> str:
    """``path`` as episode files name it: relative to the working folder when inside it."""
    path = Path(os.path.normpath(path.absolute()))
    if path.is_relative_to(Path.cwd()):
        return path.relative_to(Path.cwd()).as_posix()
    return path.as_posix()


def variant_label(variant: dict[str, Any]) -> str:
    """``axis=value`` parts joined by ``__``, as run folders and sweep keys name a variant
    (values made plain for a file name)."""
    return "__".join(f"{axis}={_plain(v)}" for axis, v in variant.items())


def _read(file: Path) -> dict:
    """The sweep file's mapping, its keys checked."""
    if file.is_dir() or not file.is_file():
        raise SweepError(f"{file}: no such sweep file")
    if file.stat().st_size > MAX_FILE_BYTES:
        raise SweepError(f"{file}: larger than {MAX_FILE_BYTES // 2**20} MiB; not a sweep file")
    try:
        data = yaml.load(file.read_text(encoding="utf-8"), Loader=YAML_LOADER)
    except UnicodeDecodeError as err:
        raise SweepError(f"{file}: not UTF-8 text (byte {err.start}: {err.reason})") from None
    except yaml.YAMLError as err:
        raise SweepError(f"{file}: malformed YAML: {err}") from None
    if not isinstance(data, dict):
        raise SweepError(f"{file}: expected a mapping with 'scenes' and 'seeds'")
    unknown = sorted(set(map(str, data)) - set(_KNOWN))
    if unknown:
        raise _fail(file, unknown[0], f"no such key (known keys: {', '.join(_KNOWN)})")
    return data


def _name(file: Path, data: dict) -> str:
    name = data.get("name", file.stem)
    if not isinstance(name, str) or not PLAIN_NAME.fullmatch(name) \
            or name in (".", ".."):
        raise _fail(file, "name", f"a plain name (letters, digits, '-', '_', '.'), got {name!r}")
    return name


def _duration(file: Path, data: dict) -> float | None:
    duration = data.get("duration")
    if duration is not None and (isinstance(duration, bool) or not isinstance(
            duration, int | float) or not 0 < duration <= 86400):
        raise _fail(file, "duration", f"seconds in (0, 86400], got {duration!r}")
    return None if duration is None else float(duration)


def load_sweep(path: str | Path) -> Sweep:
    """Read and validate a sweep file, and every scene of it with every variant.

    Raises:
        SweepError: naming the file and the field (a scene's own error names the scene's
            file and field too).
    """
    file = Path(path)
    data = _read(file)
    name = _name(file, data)
    scenes = data.get("scenes")
    if not isinstance(scenes, list) or not scenes or not all(isinstance(s, str) for s in scenes):
        raise _fail(file, "scenes", "a non-empty list of scenario files")
    if "seeds" not in data:
        raise _fail(file, "seeds", "a list of seeds or {first: N, count: M} (required)")
    seeds = _seeds(file, data["seeds"])
    pair, record = _flag(file, data, "pair"), _flag(file, data, "record")
    duration = _duration(file, data)
    variants = _variants(file, data.get("vary"))
    cases = _cases(file, data.get("cases"), list(data.get("vary") or {}))
    baseline = _baseline(file, data)
    labels = [variant_label(v) for v in variants]
    if len(set(labels)) != len(labels):
        raise _fail(file, "vary", "values that stay distinct as folder names "
                                  f"({', '.join(sorted(labels))})")
    jobs: list[Job] = []
    names: dict[str, str] = {}
    for index, scene in enumerate(scenes):
        scene_file = (file.parent / scene).resolve()
        arg = _shown(file.parent / scene)
        for (case, fields), (variant, label) in itertools.product(
                cases, zip(variants, labels, strict=True)):
            overrides = {**fields, **variant}
            named = "__".join(part for part in (case, label) if part)
            scenario = _scenario(file, index, scene, scene_file, overrides, named, pair)
            if names.setdefault(scenario.name, scene) != scene:
                raise _fail(file, f"scenes[{index}]", f"scenes with distinct names; "
                                                      f"{scene} and {names[scenario.name]} "
                                                      f"are both {scenario.name!r}")
            jobs += [Job(key=f"{scenario.name}{'__' + named if named else ''}-seed{seed}",
                         scene=scenario.name, scenario_file=scene_file, scenario_arg=arg,
                         overrides=overrides, variant_label=label, seed=seed, pair=pair,
                         record=record, duration=duration, case=case)
                     for seed in seeds]
    return Sweep(name=name, file=file, jobs=tuple(jobs), baseline=baseline)


def _scenario(file: Path, index: int, scene: str, scene_file: Path, variant: dict[str, Any],
              label: str, pair: bool) -> Scenario:
    """Scene ``index`` with ``variant``, validated."""
    try:
        scenario = load_scenario(scene_file, variant)
    except ScenarioError as err:
        where = f" with {label}" if label else ""
        raise SweepError(f"{file}: field 'scenes[{index}]'{where}: {err}") from None
    if pair and not scenario.attack.active:
        raise SweepError(f"{file}: field 'pair': scene {scene} has no attack settings "
                         "(an attack.type and a target) for a pair")
    return scenario
