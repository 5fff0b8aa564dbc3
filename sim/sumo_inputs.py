"""Build the SUMO input files of a scenario: network and demand.

Generated grids (``netgenerate``) and random trips (``randomTrips.py``) are
written into a cache directory keyed by a content hash of their parameters and
the SUMO version, so the same parameters always reuse the same files. Shipped
files are used in place.
"""

from __future__ import annotations

import hashlib
import json
import os
import shutil
import subprocess
import sys
import tempfile
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import sumo

from sim.scenario import GridNetwork, RandomTrips, Scenario

SUMO_VERSION = "1.28.0"


@dataclass(frozen=True)
class SumoInputs:
    """Files SUMO loads: one network, route files, additional files."""

    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]


class BuildError(RuntimeError):
    """A SUMO tool failed while building a network or demand; names the tool and its output."""


def cache_root() -> Path:
    """``$TA4TP_CACHE`` or ``./data_cache``; generated SUMO files go under ``sumo-net/``."""
    return Path(os.environ.get("TA4TP_CACHE", "data_cache")) / "sumo-net"


def content_hash(params: dict) -> str:
    """16 hex digits of SHA-256 over the canonical JSON of ``params``."""
    text = json.dumps(params, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _run_tool(args: list[str], what: str) -> None:
    done = subprocess.run(args, capture_output=True, text=True, check=False)
    if done.returncode != 0:
        raise BuildError(f"{what} failed (exit {done.returncode}): {done.stderr.strip()[-2000:]}")


def _build_cached(kind: str, params: dict, build: Callable[[Path], None], filename: str) -> Path:
    """Return ``<cache>/<kind>-<hash>/<filename>``, building it atomically when missing."""
    target_dir = cache_root() / f"{kind}-{content_hash({**params, 'sumo': SUMO_VERSION})}"
    target = target_dir / filename
    if target.is_file():
        return target
    target_dir.parent.mkdir(parents=True, exist_ok=True)
    work = Path(tempfile.mkdtemp(prefix=f".{kind}-", dir=target_dir.parent))
    try:
        build(work / filename)
        try:
            work.rename(target_dir)
        except OSError:  # another process finished first; its files are identical
            shutil.rmtree(work, ignore_errors=True)
    except BaseException:
        shutil.rmtree(work, ignore_errors=True)
        raise
    return target


def grid_network(grid: GridNetwork) -> Path:
    """Generate (or reuse) the ``.net.xml`` of an urban grid."""

    def build(out: Path) -> None:
        _run_tool([
            "netgenerate", "--grid",
            "--grid.x-number", str(grid.x_blocks + 1),
            "--grid.y-number", str(grid.y_blocks + 1),
            "--grid.length", str(grid.block_length),
            "--default.lanenumber", str(grid.lanes),
            "--default.speed", str(grid.speed),
            "--tls.guess", "true" if grid.traffic_lights else "false",
            "--no-turnarounds", "true",
            "--seed", "0",
            "--output-file", str(out),
        ], "netgenerate")

    return _build_cached("grid", asdict(grid), build, "grid.net.xml")


def random_trips(net_file: Path, trips: RandomTrips, seed: int) -> Path:
    """Generate (or reuse) a validated route file of random trips on ``net_file``."""
    script = Path(sumo.SUMO_HOME) / "tools" / "randomTrips.py"
    params = {**asdict(trips), "seed": seed, "net": content_hash({"net": net_file.read_bytes()})}

    def build(out: Path) -> None:
        _run_tool([
            sys.executable, str(script), "-n", str(net_file),
            "-o", str(out.with_suffix(".trips.xml")), "-r", str(out),
            "--seed", str(seed), "--begin", "0", "--end", str(trips.end),
            "--period", str(trips.period), "--fringe-factor", str(trips.fringe_factor),
            "--min-distance", str(trips.min_distance), "--validate",
        ], "randomTrips.py")

    return _build_cached("trips", params, build, "trips.rou.xml")


def edge_lane_counts(net_file: Path) -> dict[str, int]:
    """Non-internal edge id -> number of lanes, read from a ``.net.xml``."""
    counts: dict[str, int] = {}
    for _, element in ET.iterparse(net_file):
        if element.tag == "edge" and element.get("function") != "internal":
            counts[element.get("id")] = sum(1 for child in element if child.tag == "lane")
        if element.tag in ("edge", "junction", "connection"):
            element.clear()
    return counts


def edge_lengths(net_file: Path) -> dict[str, float]:
    """Non-internal edge id -> length in metres (its first lane's), read from a ``.net.xml``."""
    lengths: dict[str, float] = {}
    for _, element in ET.iterparse(net_file):
        if element.tag == "edge" and element.get("function") != "internal":
            lane = next((child for child in element if child.tag == "lane"), None)
            if lane is not None:
                lengths[element.get("id")] = float(lane.get("length", "nan"))
        if element.tag in ("edge", "junction", "connection"):
            element.clear()
    return lengths


def edge_successors(net_file: Path) -> dict[str, set[str]]:
    """Edge id -> the edges a vehicle can drive onto from it (its ``<connection>`` s)."""
    successors: dict[str, set[str]] = {}
    for _, element in ET.iterparse(net_file):
        if element.tag == "connection":
            source, sink = element.get("from"), element.get("to")
            if not source.startswith(":") and not sink.startswith(":"):
                successors.setdefault(source, set()).add(sink)
        if element.tag in ("edge", "junction", "connection"):
            element.clear()
    return successors


def vehicle_depart(route_files: tuple[Path, ...], vehicle_id: str) -> float | None:
    """Departure time (s) of ``vehicle_id`` (a ``<vehicle>`` or ``<trip>``), None when absent."""
    for path in route_files:
        for _, element in ET.iterparse(path):
            if element.tag in ("vehicle", "trip") and element.get("id") == vehicle_id:
                try:
                    return float(element.get("depart", "0"))
                except ValueError:
                    return None
            if element.tag in ("vehicle", "trip", "flow", "route"):
                element.clear()
    return None


def build_inputs(scenario: Scenario, seed: int) -> SumoInputs:
    """Network and demand files for ``scenario`` run with ``seed`` (building what is missing)."""
    network = scenario.network
    net_file = grid_network(network.grid) if network.grid else network.net_file
    routes = list(scenario.demand.route_files)
    if scenario.demand.random_trips is not None:
        routes.append(random_trips(net_file, scenario.demand.random_trips, seed))
    return SumoInputs(net_file, tuple(routes), scenario.demand.additional_files)
