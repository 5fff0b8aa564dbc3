"""SUMO inputs: generated grids and trips cached by content hash; network and demand reads."""

from __future__ import annotations

from pathlib import Path

from sim.scenario import GridNetwork, RandomTrips
from sim.sumo_inputs import (
    cache_root,
    content_hash,
    edge_lane_counts,
    edge_lengths,
    edge_successors,
    grid_network,
    random_trips,
    vehicle_depart,
)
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
    counts = edge_lane_counts(net)
    assert counts["A0B0"] == 2 and counts["B1A1"] == 2
    assert not any(edge.startswith(":") for edge in counts)
    lengths = edge_lengths(net)
    assert set(lengths) == set(counts)
    assert 50.0 < lengths["A0B0"] < 100.0  # a 100 m block less the junctions
    successors = edge_successors(net)
    assert {"B0C0", "B0B1"} <= successors["A0B0"] and "A1B1" not in successors["A0B0"]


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
    counts = edge_lane_counts(folder / "acosta_buslanes.net.xml")
    assert len(counts) == 178 and counts["78[0]"] == 1  # 178 non-internal edges
    assert vehicle_depart((folder / "acosta_first20min.rou.xml",), "Costa_12_1") == 2.0
