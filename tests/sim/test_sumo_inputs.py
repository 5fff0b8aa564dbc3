"""SUMO inputs: generated grids and trips cached by content hash; network and demand reads."""

from __future__ import annotations

import gzip
from pathlib import Path

import pytest

from sim.scenario import GridNetwork, RandomTrips
from sim.sumo_inputs import (
    RandomDeparture,
    cache_root,
    content_hash,
    grid_network,
    network_facts,
    random_trips,
    vehicle_depart,
    xml_error,
)
from sim.sumo_tools import sumo_time
from tests.sim.conftest import SCENARIOS

GRID = GridNetwork(x_blocks=2, y_blocks=2, lanes=2, block_length=100.0, traffic_lights=False)


def test_content_hash_is_canonical() -> None:
    assert content_hash({"a": 1, "b": 2}) == content_hash({"b": 2, "a": 1})
    assert content_hash({"a": 1}) != content_hash({"a": 2})


def test_grid_is_built_once_per_parameter_set(sumo_cache: Path) -> None:
    net = grid_network(GRID)
    assert net.is_file() and net.is_relative_to(cache_root())
    stamp = net.stat().st_mtime_ns
    assert grid_network(GRID) == net and net.stat().st_mtime_ns == stamp  # reused
    other = grid_network(GridNetwork(x_blocks=2, y_blocks=2, lanes=1, block_length=100.0))
    assert other != net
    facts = network_facts(net)
    assert facts.lanes["A0B0"] == (True, True) and len(facts.lanes["B1A1"]) == 2
    assert not any(edge.startswith(":") for edge in facts.lanes)
    assert set(facts.lengths) == set(facts.lanes)
    assert 50.0 < facts.lengths["A0B0"] < 100.0  # a 100 m block less the junctions
    assert {"B0C0", "B0B1"} <= facts.successors["A0B0"]
    assert "A1B1" not in facts.successors["A0B0"]


def test_random_trips_depend_on_the_seed_and_are_cached(sumo_cache: Path) -> None:
    net = grid_network(GRID)
    trips = RandomTrips(period=2.0, end=20.0, min_distance=50.0)
    first = random_trips(net, trips, seed=1)
    assert random_trips(net, trips, seed=1) == first
    second = random_trips(net, trips, seed=2)
    assert second != first
    assert vehicle_depart((first,), "3") == 6.0
    assert vehicle_depart((first,), "nobody") is None


def test_shipped_bologna_files_are_readable() -> None:
    folder = SCENARIOS / "bologna_acosta"
    facts = network_facts(folder / "acosta_buslanes.net.xml")
    assert len(facts.lanes) == 178 and facts.lanes["78[0]"] == (True,)  # non-internal edges
    assert facts.lanes["109[1][0]+20003"] == (False, True)  # a bus lane, then a car lane
    assert "185" not in facts.successors.get("110", set())  # only buses may drive on there
    assert vehicle_depart((folder / "acosta_first20min.rou.xml",), "Costa_12_1") == 2.0


def test_a_file_that_is_not_a_network_is_refused(tmp_path: Path) -> None:
    routes = tmp_path / "demand.rou.xml"
    routes.write_text("<routes><vehicle id='a' depart='0'/></routes>")
    with pytest.raises(ValueError, match="not a SUMO network .*<routes>"):
        network_facts(routes)
    broken = tmp_path / "broken.net.xml"
    broken.write_text("<net><edge id='a'>")
    with pytest.raises(ValueError, match="not a SUMO network"):
        network_facts(broken)


def test_gzipped_networks_and_routes_are_read_like_plain_ones(tmp_path: Path) -> None:
    folder = SCENARIOS / "bologna_acosta"
    net = tmp_path / "net.net.xml.gz"
    net.write_bytes(gzip.compress((folder / "acosta_buslanes.net.xml").read_bytes()))
    assert network_facts(net) == network_facts(folder / "acosta_buslanes.net.xml")
    routes = tmp_path / "routes.rou.xml.gz"
    routes.write_bytes(gzip.compress((folder / "acosta_first20min.rou.xml").read_bytes()))
    assert vehicle_depart((routes,), "Costa_12_1") == 2.0
    assert xml_error(routes) is None
    broken = tmp_path / "broken.rou.xml.gz"
    broken.write_bytes(gzip.compress(b"<routes><vehicle")[:-3])
    assert xml_error(broken) is not None


NET_TEMPLATE = """<net>
  <edge id="e" from="a" to="b">
    <lane id="e_1" index="1" speed="8.5" length="50" ALLOW1/>
    <lane id="e_0" index="0" speed="13.9" length="50" ALLOW0/>
  </edge>
</net>"""


def test_lanes_by_index_speeds_and_empty_permissions(tmp_path: Path) -> None:
    """Lanes are indexed by their ``index`` attribute, not by their order in the file, and
    an empty ``allow``/``disallow`` means no restriction, as in SUMO."""
    net = tmp_path / "n.net.xml"
    net.write_text(NET_TEMPLATE.replace("ALLOW1", 'allow="bus"').replace("ALLOW0", 'allow=""'))
    facts = network_facts(net)
    assert facts.lanes["e"] == (True, False) and facts.speeds["e"] == (13.9, 8.5)
    net.write_text(NET_TEMPLATE.replace("ALLOW1", 'disallow=""').replace("ALLOW0", ""))
    assert network_facts(net).lanes["e"] == (True, True)


def test_a_malformed_number_in_a_network_names_the_file(tmp_path: Path) -> None:
    net = tmp_path / "n.net.xml"
    net.write_text(NET_TEMPLATE.replace('speed="8.5"', 'speed="fast"')
                   .replace("ALLOW1", "").replace("ALLOW0", ""))
    with pytest.raises(ValueError, match=f"{net}: not a SUMO network \\(a malformed number"):
        network_facts(net)


def test_departures_of_flow_vehicles_and_of_vehicles_in_additional_files(tmp_path: Path) -> None:
    routes = tmp_path / "flows.rou.xml"
    routes.write_text("""<routes>
  <flow id="even" begin="4" period="2" number="10" route="r"/>
  <flow id="hourly" begin="0" end="100" vehsPerHour="720" route="r"/>
  <flow id="counted" begin="10" end="50" number="4" route="r"/>
  <flow id="random" begin="0" end="100" probability="0.1" route="r"/>
  <flow id="poisson" begin="5" period="exp(0.2)" route="r"/>
  <flow id="few" begin="0" probability="0.5" number="3" route="r"/>
</routes>""")
    extra = tmp_path / "extra.add.xml"
    extra.write_text('<additional><vehicle id="parked" depart="12.5" route="r"/></additional>')
    files = (routes, extra)
    assert vehicle_depart(files, "even.3") == 10.0
    assert vehicle_depart(files, "hourly.2") == 10.0  # every 5 s
    assert vehicle_depart(files, "counted.1") == 20.0
    # random departures: known once the vehicle departs, within the flow's interval
    assert vehicle_depart(files, "random.1") == RandomDeparture("random", 0.0, 100.0)
    assert vehicle_depart(files, "poisson.7") == RandomDeparture("poisson", 5.0, 5.0 + 86400.0)
    assert vehicle_depart(files, "few.2") == RandomDeparture("few", 0.0, 86400.0)
    assert vehicle_depart(files, "few.3") is None  # a flow of 3
    assert vehicle_depart(files, "parked") == 12.5
    assert vehicle_depart(files, "even") is None and vehicle_depart(files, "even.x") is None
    assert vehicle_depart(files, "even.10") is None  # a flow of 10 has vehicles .0 to .9
    assert vehicle_depart(files, "hourly.19") == 95.0
    assert vehicle_depart(files, "hourly.20") is None  # would depart at 100 s: SUMO's end is out


def test_clock_time_departs_are_read_as_sumo_reads_them(tmp_path: Path) -> None:
    """A real Berlin scene departs its parking cars at "14:05:00": they could not be taken
    over ("expected ... a numeric depart")."""
    routes = tmp_path / "clock.rou.xml"
    routes.write_text("""<routes>
  <vehicle id="v_1" depart="14:05:00" route="r"/>
  <trip id="t" depart="1:00:00:30.5" from="a" to="b"/>
  <flow id="f" begin="00:01:00" end="00:02:00" number="3" route="r"/>
  <vehicle id="later" depart="triggered" route="r"/>
</routes>""")
    assert vehicle_depart((routes,), "v_1") == 14 * 3600 + 5 * 60
    assert vehicle_depart((routes,), "t") == 86400 + 30.5
    assert vehicle_depart((routes,), "f.1") == 80.0
    assert vehicle_depart((routes,), "later") is None
    assert sumo_time(" 12.5 ") == 12.5
    for bad in ("1:30", "a:b:c", "1::2", ""):
        with pytest.raises(ValueError):
            sumo_time(bad)
