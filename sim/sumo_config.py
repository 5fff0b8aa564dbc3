"""A SUMO scene's own configuration file (``.sumocfg``) as the scenario's network and demand.

A real scene comes as a ``.sumocfg`` naming its network, route and additional files and the
options it was made for (its begin time, the sub-lane model, ``ignore-route-errors``, how
vehicles reroute, ...). :func:`read_scene_config` reads one the way SUMO does (options
nested in sections or not, synonyms such as ``n`` for ``net-file``, file paths relative to
the configuration file) against SUMO's own option list (``sumo --save-template``, so every
option name and type is the installed SUMO's) and splits it into

- the files: ``net-file``, ``route-files``, ``additional-files``;
- ``begin`` (the scenario's default begin);
- the options that shape the simulation, carried over to SUMO's command line (file-valued
  ones made absolute);
- the options not carried: outputs (the episode writes its own, nothing lands in the
  scene's folder), reports and logging, GUI and TraCI settings, the time frame (the
  scenario's ``begin``, ``duration`` and ``step_length`` rule), the random seed (the run's)
  and the SSM device (the episode's own).

The episode's own SUMO options (no teleports, collisions only warned, one thread, ...;
:func:`sim.world.sumo_command`) take precedence over the scene's. The mesoscopic model
(``mesosim``) is refused: it has no lanes or positions within an edge to drive a victim on.
"""

from __future__ import annotations

import functools
import subprocess
import tempfile
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

from sim.sumo_tools import BuildError, sumo_binary, sumo_time

FILE_OPTIONS = ("net-file", "route-files", "additional-files")
"""Options whose files become the scenario's network and demand."""
NOT_CARRIED_SECTIONS = frozenset({
    "configuration", "output", "report", "gui_only", "traci_server", "time",
    "random_number", "ssm_device",
})
"""Sections of SUMO's options the episode sets itself or that only write files / drive a
GUI."""


class SceneConfigError(ValueError):
    """A ``.sumocfg`` cannot be used; the message names the file and the option."""


@dataclass(frozen=True)
class SumoOption:
    """One option of SUMO's list: its section and value type (``FILE``, ``BOOL``, ...)."""

    section: str
    kind: str


@dataclass(frozen=True)
class SceneConfig:
    """What a ``.sumocfg`` gives the scenario.

    Attributes:
        file: the configuration file.
        net_file: its network.
        route_files: its route files, in order.
        additional_files: its additional files, in order.
        begin: s, its begin time (None: not set).
        options: ``(name, value)`` of the options carried to SUMO's command line, in the
            file's order; file paths absolute.
        not_carried: names of the options in the file that are not carried (see the
            module doc), in the file's order.
    """

    file: Path
    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]
    begin: float | None
    options: tuple[tuple[str, str], ...]
    not_carried: tuple[str, ...]


@functools.cache
def sumo_options() -> tuple[dict[str, SumoOption], dict[str, str]]:
    """SUMO's options (``name -> SumoOption``) and synonyms (``synonym -> name``), read once
    per process from the installed ``sumo --save-template``."""
    try:
        sumo = sumo_binary("sumo")
    except BuildError as err:
        raise SceneConfigError(str(err)) from None
    with tempfile.TemporaryDirectory() as folder:
        template = Path(folder) / "template.sumocfg"
        done = subprocess.run([str(sumo), "--save-template", str(template)],
                              capture_output=True, text=True, check=False)
        if done.returncode != 0 or not template.is_file():
            raise SceneConfigError(f"sumo --save-template failed (exit {done.returncode}): "
                                   f"{done.stderr.strip()[-500:]}")
        root = ET.parse(template).getroot()
    options: dict[str, SumoOption] = {}
    synonyms: dict[str, str] = {}
    for section in root:
        for option in section:
            options[option.tag] = SumoOption(section.tag, option.get("type", ""))
            for synonym in option.get("synonymes", "").split():
                synonyms[synonym] = option.tag
    return options, synonyms


def _entries(element: ET.Element) -> list[tuple[str, str]]:
    """``(tag, value)`` of every element with a ``value`` under ``element``, in order
    (sections are only grouping: SUMO reads an option wherever it stands)."""
    found = []
    for child in element:
        if "value" in child.attrib:
            found.append((child.tag, child.attrib["value"]))
        else:
            found.extend(_entries(child))
    return found


def _files(text: str, folder: Path) -> tuple[Path, ...]:
    """A SUMO file list (comma separated) with relative paths resolved against ``folder``."""
    paths = []
    for item in (part.strip() for part in text.split(",")):
        if item:
            path = Path(item)
            paths.append(path if path.is_absolute() else folder / path)
    return tuple(paths)


def _true(value: str) -> bool:
    return value.strip().lower() in ("true", "1", "yes", "on", "x")


def read_scene_config(path: Path) -> SceneConfig:
    """Read a SUMO configuration file (see the module doc).

    Raises:
        SceneConfigError: the file is not XML, names an option SUMO does not have, has no
            ``net-file``, names a file that does not exist, has an unreadable ``begin``,
            or asks for the mesoscopic model.
    """
    try:
        root = ET.parse(path).getroot()
    except (ET.ParseError, OSError) as err:
        raise SceneConfigError(f"{path}: not a readable SUMO configuration ({err})") from None
    known, synonyms = sumo_options()
    folder = path.parent
    files: dict[str, tuple[Path, ...]] = {}
    begin = None
    carried: list[tuple[str, str]] = []
    not_carried: list[str] = []
    for tag, value in _entries(root):
        name = synonyms.get(tag, tag)
        option = known.get(name)
        if option is None:
            raise SceneConfigError(f"{path}: option '{tag}': not an option of this SUMO "
                                   f"(see sumo --help)")
        if name in FILE_OPTIONS:
            files[name] = _files(value, folder)
            for file in files[name]:
                if not file.is_file():
                    raise SceneConfigError(f"{path}: option '{tag}': {file} does not exist")
            continue
        if name == "mesosim" and _true(value):
            raise SceneConfigError(f"{path}: option 'mesosim': the mesoscopic model has no "
                                   "positions within an edge for a victim to drive by; "
                                   "run the scene microscopically")
        if name == "begin":
            try:
                begin = sumo_time(value)
            except ValueError:
                raise SceneConfigError(f"{path}: option 'begin': expected seconds or "
                                       f"HH:MM:SS, got {value!r}") from None
        if option.section in NOT_CARRIED_SECTIONS or name.endswith("output") \
                or name.startswith("save-state"):
            not_carried.append(name)
            continue
        if option.kind == "FILE":
            if not value.strip():
                continue  # no file: SUMO's default
            value = ",".join(map(str, _files(value, folder)))
        carried.append((name, value))
    nets = files.get("net-file", ())
    if len(nets) != 1:
        raise SceneConfigError(f"{path}: option 'net-file': expected one network file, "
                               f"got {len(nets)}")
    return SceneConfig(path, nets[0], files.get("route-files", ()),
                       files.get("additional-files", ()), begin, tuple(carried),
                       tuple(not_carried))
