"""``benchmarks/bench_foreign_scenes.py``: its scenes are valid scenarios, and its summary
counts what the sweep's episodes say."""

from __future__ import annotations

import importlib.util
import json
import sys
from pathlib import Path

import pytest

from sim.scenario import load_scenario

SCRIPT = Path(__file__).resolve().parents[2] / "benchmarks" / "bench_foreign_scenes.py"


@pytest.fixture(scope="module")
def bench():
    spec = importlib.util.spec_from_file_location("bench_foreign_scenes", SCRIPT)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclass looks its module up
    spec.loader.exec_module(module)
    return module


def test_every_scene_is_a_valid_scenario_of_the_installed_sumo(bench, tmp_path: Path) -> None:
    if not bench.game_folder().is_dir():
        pytest.skip("SUMO's game scenes are not installed")
    assert bench.SCENES["doerpfeldstr"].shipped
    for name, scene in bench.SCENES.items():
        path = tmp_path / f"{name}.yaml"
        path.write_text(bench.scenario_text(name, scene, bench.scene_folder(scene), 30.0))
        scenario = load_scenario(path)
        assert scenario.victim.vehicle == scene.vehicles[0] and scenario.adversary is None
        if scene.config is None:
            assert scenario.begin == scene.begin
            assert all(p.is_file() for p in scenario.demand.route_files)
        else:
            assert scenario.network.scene.file.name == scene.config
        if name == "fokr_bs_demo":
            assert scenario.begin == 54000.0  # its configuration's 15:0:0


def _job(out: Path, key: str, vehicle: str, episode: dict | None) -> dict:
    path = f"runs/{key}"
    if episode is not None:
        (out / path).mkdir(parents=True)
        (out / path / "episode.json").write_text(json.dumps(episode))
    return {"key": key, "path": path, "status": "done" if episode else "failed",
            "variant": {"victim.vehicle": vehicle, "predictor.name": "cv"}}


def test_the_summary_counts_unsafe_episodes_their_causes_and_refusals(bench,
                                                                       tmp_path: Path) -> None:
    cause = {"metric": "hard_braking", "value": -4.4, "time": 281.1, "partner": "onramp2.3",
             "command_reason": "intruder", "start_transient": False}
    transient = {**cause, "metric": "offroad", "start_transient": True}
    jobs = [
        _job(tmp_path, "a", "v1", {"fired": ["hard_braking", "lon_jerk"], "unsafe": True,
                                   "unsafe_metrics": ["hard_braking", "offroad"],
                                   "causes": [transient, cause], "error": None}),
        _job(tmp_path, "b", "v2", {"fired": ["lon_jerk"], "unsafe": False, "unsafe_metrics": [],
                                   "causes": [], "error": None}),
        _job(tmp_path, "c", "v3", None),  # not inserted in time: exit 2, no episode
    ]
    (tmp_path / "index.jsonl").write_text("\n".join(json.dumps(job) for job in jobs))
    [row] = bench.summarise("ramp", tmp_path)
    assert (row["episodes"], row["unsafe"], row["not_inserted"]) == (2, 1, 1)
    assert row["fired"] == {"hard_braking": 1, "lon_jerk": 2}
    assert row["causes"] == ["v1: hard_braking -4.40 at 281.1 s, partner onramp2.3, "
                             "rule intruder"]
    text = bench.table([row])
    assert "| ramp | cv | 2 | 1 | 1 | hard_braking 1, lon_jerk 2 |" in text


def test_the_rows_do_not_depend_on_the_order_the_jobs_finished(bench, tmp_path: Path) -> None:
    episode = {"fired": [], "unsafe": False, "unsafe_metrics": [], "causes": [], "error": None}
    keys = ["s__victim.vehicle=v2__predictor.name=grip", "s__victim.vehicle=v1__predictor.name=cv",
            "s__victim.vehicle=v1__predictor.name=grip"]
    jobs = [_job(tmp_path, key, key.split("=")[1].split("__")[0], dict(episode)) for key in keys]
    for job in jobs:
        job["variant"]["predictor.name"] = job["key"].rsplit("=", 1)[1]
    for order in (jobs, jobs[::-1]):
        (tmp_path / "index.jsonl").write_text("\n".join(json.dumps(job) for job in order))
        rows = bench.summarise("s", tmp_path)
        assert [(row["predictor"], row["episodes"]) for row in rows] == [("cv", 1), ("grip", 2)]
