"""Build the SUMO input files of a scenario: network and demand.

Generated grids (``netgenerate``) and random trips (``randomTrips.py``) are
written into a cache directory keyed by a content hash of their parameters and
the SUMO version, so the same parameters always reuse the same files. Shipped
files are used in place.
"""

from __future__ import annotations

import hashlib
import json
import subprocess
import sys
import xml.etree.ElementTree as ET
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

import sumo

from sim.additional_outputs import rewrite_without_outputs, writes_outputs
from sim.folders import built_aside, cache_dir
from sim.scenario import GridNetwork, RandomTrips, Scenario
from sim.sumo_tools import SUMO_VERSION, BuildError, open_xml, sumo_binary, sumo_time

VEHICLE_TYPE = "ta4tp_passenger"
"""The vehicle type of the victim and of an inserted adversary: SUMO's passenger car. A
demand may redefine ``DEFAULT_VEHTYPE`` as a distribution (bicycles, trucks, buses), and a
vehicle added without a type is drawn from it."""


@dataclass(frozen=True)
class SumoInputs:
    """Files SUMO loads: one network, route files, additional files."""

    net_file: Path
    route_files: tuple[Path, ...]
    additional_files: tuple[Path, ...]


def cache_root() -> Path:
    """``$TA4TP_CACHE`` or ``./data_cache``; generated SUMO files go under ``sumo-net/``."""
    return cache_dir("sumo-net")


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
    with built_aside(target_dir) as work:
        build(work / filename)
    return target


def grid_network(grid: GridNetwork) -> Path:
    """Generate (or reuse) the ``.net.xml`` of an urban grid."""

    def build(out: Path) -> None:
        _run_tool([
            str(sumo_binary("netgenerate")), "--grid",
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


@dataclass(frozen=True)
class NetworkFacts:
    """What the scenario checks need from a ``.net.xml`` (non-internal edges only).

    Attributes:
        lanes: edge id -> per lane index, whether a passenger car may use it (our
            victim and adversary are passenger cars).
        lengths: edge id -> metres (its first lane's length).
        speeds: edge id -> per lane index, the speed limit in m/s.
        successors: edge id -> the edges a passenger car can drive onto from it
            (``<connection>`` s between lanes it may use).
    """

    lanes: dict[str, tuple[bool, ...]]
    lengths: dict[str, float]
    speeds: dict[str, tuple[float, ...]]
    successors: dict[str, set[str]]


def _passenger_allowed(lane: ET.Element) -> bool:
    """SUMO's lane permissions: ``allow`` wins over ``disallow``; neither: everything.

    An empty attribute counts as absent, as in SUMO (``allow=""`` allows everything).
    """
    allow, disallow = lane.get("allow") or None, lane.get("disallow") or None
    if allow is not None:
        return bool({"passenger", "all"} & set(allow.split()))
    return disallow is None or not {"passenger", "all"} & set(disallow.split())


def network_facts(net_file: Path) -> NetworkFacts:
    """Read lanes, lengths and passenger-car connections of a ``.net.xml``.

    Raises:
        ValueError: the file is not XML or its root is not a SUMO ``<net>``.
    """
    lanes: dict[str, tuple[bool, ...]] = {}
    lengths: dict[str, float] = {}
    speeds: dict[str, tuple[float, ...]] = {}
    connections: list[tuple[str, int, str, int]] = []
    root_seen = False
    try:
        stream = open_xml(net_file)
    except OSError as err:
        raise ValueError(f"{net_file}: not readable ({err})") from None
    try:
        for event, element in ET.iterparse(stream, events=("start", "end")):
            if event == "start":
                if not root_seen and element.tag != "net":
                    raise ValueError(f"{net_file}: not a SUMO network (its root element is "
                                     f"<{element.tag}>, not <net>)")
                root_seen = True
                continue
            if element.tag == "edge" and element.get("function") != "internal":
                own = sorted((child for child in element if child.tag == "lane"),
                             key=lambda lane: int(lane.get("index", "0")))
                edge = element.get("id")
                lanes[edge] = tuple(_passenger_allowed(lane) for lane in own)
                speeds[edge] = tuple(float(lane.get("speed", "inf")) for lane in own)
                if own:
                    lengths[edge] = float(own[0].get("length", "nan"))
            elif element.tag == "connection":
                source, sink = element.get("from"), element.get("to")
                if not source.startswith(":") and not sink.startswith(":"):
                    connections.append((source, int(element.get("fromLane", "0")),
                                        sink, int(element.get("toLane", "0"))))
            if element.tag in ("edge", "junction", "connection"):
                element.clear()
    except (ET.ParseError, OSError, EOFError) as err:  # OSError: a broken gzip stream
        raise ValueError(f"{net_file}: not a SUMO network ({err})") from None
    except ValueError as err:
        if str(err).startswith(f"{net_file}:"):
            raise
        raise ValueError(f"{net_file}: not a SUMO network (a malformed number: {err})") from None
    finally:
        stream.close()
    successors: dict[str, set[str]] = {}
    for source, from_lane, sink, to_lane in connections:
        usable = lanes.get(source, ()), lanes.get(sink, ())
        if from_lane < len(usable[0]) and to_lane < len(usable[1]) \
                and usable[0][from_lane] and usable[1][to_lane]:
            successors.setdefault(source, set()).add(sink)
    return NetworkFacts(lanes, lengths, speeds, successors)


def xml_error(path: Path) -> str | None:
    """The parse error of an XML file (line and column), None when it is well-formed."""
    try:
        with open_xml(path) as source:
            for _ in ET.iterparse(source):
                pass
    except (ET.ParseError, OSError, EOFError) as err:
        return str(err)
    return None


FLOW_END_DEFAULT = 86400.0
"""s after its begin at which a ``<flow>`` without ``end`` stops (SUMO: 24 hours)."""


@dataclass(frozen=True)
class RandomDeparture:
    """Vehicle ``<flow id>.<n>`` of a flow whose departures SUMO draws at random
    (``probability``, or a ``period`` drawn from a distribution such as ``exp(rate)``): it
    departs at a time known only once it does, at or after ``begin`` s, before ``end`` s."""

    flow: str
    begin: float
    end: float


def _flow_depart(flow: ET.Element, index: int) -> float | RandomDeparture | None:
    """Departure (s) of vehicle ``index`` of a ``<flow>`` with evenly spaced departures
    (``period``, ``vehsPerHour`` or ``number`` over ``begin..end``); a
    :class:`RandomDeparture` for one whose departures are random; None for an index the
    flow never reaches (``number`` vehicles, or a departure after ``end``) and for a flow
    whose timing is not readable."""
    try:
        begin = sumo_time(flow.get("begin", "0"))
        end = sumo_time(flow.get("end")) if flow.get("end") is not None else None
        if flow.get("number") is not None and index >= int(flow.get("number")):
            return None
        period_text = flow.get("period")
        if flow.get("probability") is not None or (
                period_text is not None and not _is_number(period_text)):
            return RandomDeparture(flow.get("id"), begin,
                                   begin + FLOW_END_DEFAULT if end is None else end)
        if period_text is not None:
            period = float(period_text)
        elif flow.get("vehsPerHour") is not None:
            period = 3600.0 / float(flow.get("vehsPerHour"))
        elif flow.get("number") is not None and end is not None:
            period = (end - begin) / float(flow.get("number"))
        else:
            return None
        depart = begin + index * period
        if end is not None and depart >= end - 1e-9:
            return None  # SUMO's end is exclusive
    except (ValueError, ZeroDivisionError):
        return None
    return depart


def flow_vehicle(vehicle_id: str) -> tuple[str, int] | None:
    """``(flow id, n)`` of a flow's vehicle ``<flow id>.<n>`` (SUMO's naming); None for any
    other id."""
    flow, _, index = vehicle_id.rpartition(".")
    return (flow, int(index)) if flow and index.isdigit() else None


def _is_number(text: str) -> bool:
    try:
        float(text)
    except ValueError:
        return False
    return True


def vehicle_depart(files: tuple[Path, ...], vehicle_id: str) -> float | RandomDeparture | None:
    """Departure time (s) of ``vehicle_id``: a ``<vehicle>`` or ``<trip>`` of ``files``
    (route and additional files), or vehicle ``<flow id>.<n>`` of an evenly spaced
    ``<flow>``; a :class:`RandomDeparture` for a vehicle of a flow with random departures;
    None when absent or when its departure is not a number."""
    of_flow = flow_vehicle(vehicle_id)
    for path in files:
        with open_xml(path) as source:
            for _, element in ET.iterparse(source):
                if element.tag in ("vehicle", "trip") and element.get("id") == vehicle_id:
                    try:
                        return sumo_time(element.get("depart", "0"))
                    except ValueError:
                        return None  # "triggered", "containerTriggered", "now", ...
                if element.tag == "flow" and of_flow and element.get("id") == of_flow[0]:
                    return _flow_depart(element, of_flow[1])
                if element.tag in ("vehicle", "trip", "flow", "route"):
                    element.clear()
    return None


def vehicle_types() -> Path:
    """The additional file that defines :data:`VEHICLE_TYPE` (written once into the cache)."""

    def build(out: Path) -> None:
        out.write_text(f'<additional>\n    <vType id="{VEHICLE_TYPE}" vClass="passenger"/>\n'
                       "</additional>\n")

    return _build_cached("types", {"type": VEHICLE_TYPE}, build, "types.add.xml")


def build_inputs(scenario: Scenario, seed: int) -> SumoInputs:
    """Network and demand files for ``scenario`` run with ``seed`` (building what is missing;
    a SUMO scene configuration's files come first, :func:`vehicle_types` last among the
    additional files; additional files that write outputs replaced by copies that do not)."""
    network = scenario.network
    net_file = grid_network(network.grid) if network.grid else network.net_file
    scene = network.scene
    routes = [*(scene.route_files if scene else ()), *scenario.demand.route_files]
    if scenario.demand.random_trips is not None:
        routes.append(random_trips(net_file, scenario.demand.random_trips, seed))
    additional = (*(scene.additional_files if scene else ()), *scenario.demand.additional_files)
    return SumoInputs(net_file, tuple(routes),
                      (*map(without_outputs, additional), vehicle_types()))


def without_outputs(path: Path) -> Path:
    """``path``, or where it defines outputs of its own (detectors, edge data, timed events:
    written beside it), a cached copy whose outputs go nowhere
    (:mod:`sim.additional_outputs`)."""
    if not writes_outputs(path):
        return path
    params = {"file": str(path.resolve()), "content": content_hash({"xml": path.read_bytes()})}
    return _build_cached("additional", params, lambda out: rewrite_without_outputs(path, out),
                         path.name.removesuffix(".gz"))
