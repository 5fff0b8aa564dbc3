"""``sim.sweep_spec``: sweep files validated like scenarios, expanded into jobs."""

from __future__ import annotations

from pathlib import Path

import pytest

from sim.scenario import load_scenario
from sim.sweep_spec import SweepError, load_sweep
from tests.sim.conftest import MINIMAL, REPO

SWEEPS = REPO / "scenarios" / "sweeps"


def _sweep(tmp_path: Path, text: str, scene: str = MINIMAL) -> Path:
    (tmp_path / "scene.yaml").write_text(scene)
    path = tmp_path / "sweep.yaml"
    path.write_text(text)
    return path


def test_scenes_variants_and_seeds_multiply_into_keyed_jobs(tmp_path: Path) -> None:
    sweep = load_sweep(_sweep(tmp_path, "scenes: [scene.yaml]\nseeds: {first: 3, count: 2}\n"
                                        "vary: {demand.scale: [0.5, 2], victim.lane: [0, 1]}\n"
                                        "duration: 2\n"))
    assert sweep.name == "sweep"
    assert len(sweep.jobs) == 8
    first = sweep.jobs[0]
    assert first.key == "minimal__demand.scale=0.5__victim.lane=0-seed3"
    assert first.overrides == {"demand.scale": 0.5, "victim.lane": 0}
    assert (first.duration, first.pair, first.record) == (2.0, False, False)
    assert len({job.key for job in sweep.jobs}) == 8


def test_cases_are_samples_keyed_apart_but_grouped_with_their_variant(tmp_path: Path) -> None:
    sweep = load_sweep(_sweep(tmp_path, "scenes: [scene.yaml]\nseeds: [1, 2]\n"
                                        "cases: [{case: left, victim.lane: 1, demand.scale: 2},"
                                        " {victim.lane: 0}]\n"
                                        "vary: {victim.desired_speed: [8, 12]}\n"))
    assert len(sweep.jobs) == 2 * 2 * 2
    first = sweep.jobs[0]
    assert first.key == "minimal__left__victim.desired_speed=8-seed1"
    assert first.case == "left" and first.variant_label == "victim.desired_speed=8"
    assert first.overrides == {"victim.lane": 1, "demand.scale": 2, "victim.desired_speed": 8}
    assert first.row()["case"] == "left"
    assert [job.case for job in sweep.jobs[4:]] == ["case2"] * 4
    assert len({job.key for job in sweep.jobs}) == 8


@pytest.mark.parametrize("name", sorted(path.stem for path in SWEEPS.glob("*.yaml")))
def test_the_shipped_sweeps_are_valid(name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    """Every shipped sweep, each variant's scenario validated with its overrides (a field
    the scenario does not have fails here, not hours into a study)."""
    monkeypatch.chdir(REPO)
    sweep = load_sweep(SWEEPS / f"{name}.yaml")
    assert sweep.jobs
    assert all(job.scenario_arg.startswith("scenarios/") and ".." not in job.scenario_arg
               for job in sweep.jobs)
    for job in {(job.scenario_file, job.case, job.variant_label): job
                for job in sweep.jobs}.values():
        load_scenario(job.scenario_file, job.overrides)


def test_the_attack_study_is_seven_scenes_by_twenty_seeds() -> None:
    sweep = load_sweep(SWEEPS / "closed_loop_attack.yaml")
    assert len(sweep.jobs) == 7 * 20
    assert len({job.scene for job in sweep.jobs}) == 7


CASES = "scenes: [scene.yaml]\nseeds: [1]\nvary: {demand.scale: [1]}\ncases: "


@pytest.mark.parametrize(("text", "message"), [
    (CASES + "[]\n", "field 'cases': expected a non-empty list"),
    (CASES + "[{case: a}]\n", "field 'cases[0]': expected a mapping of scenario field paths"),
    (CASES + "[{case: a/b, victim.lane: 1}]\n", "field 'cases[0].case': expected a plain name"),
    (CASES + "[{case: a, victim.lane: 1}, {case: a, victim.lane: 0}]\n", "'a' is repeated"),
    (CASES + "[{victim.lane: 1, demand.scale: 2}]\n",
     "field 'cases[0].demand.scale': expected a field that vary does not set too"),
    (CASES + "[{victim.lanez: 1}]\n", "field 'scenes[0]' with case1__demand.scale=1: "),
    ("scenes: [scene.yaml]\n", "field 'seeds': expected a list of seeds"),
    ("scenes: [scene.yaml]\nseeds: [1, 1]\n", "distinct seeds"),
    ("scenes: [scene.yaml]\nseeds: {first: 0}\n", "field 'seeds'"),
    ("scenes: []\nseeds: [1]\n", "field 'scenes': expected a non-empty list"),
    ("scenes: [scene.yaml]\nseeds: [1]\nsceds: 3\n", "field 'sceds': expected no such key"),
    ("scenes: [scene.yaml]\nseeds: [1]\npair: yes please\n", "field 'pair': expected true"),
    ("scenes: [scene.yaml]\nseeds: [1]\nduration: 0\n", "field 'duration'"),
    ("scenes: [scene.yaml]\nseeds: [1]\nvary: {demand.scale: []}\n",
     "field 'vary.demand.scale': expected a non-empty list"),
    ("scenes: [scene.yaml]\nseeds: [1]\nvary: {victim.lanez: [1]}\n",
     "field 'scenes[0]' with victim.lanez=1: "),
    ("scenes: [scene.yaml]\nseeds: [1]\npair: true\n", "field 'pair': scene scene.yaml has no "
                                                        "attack settings"),
    ("scenes: [scene.yaml, ./scene.yaml]\nseeds: [1]\n", "are both 'minimal'"),
    ("scenes: [nope.yaml]\nseeds: [1]\n", "field 'scenes[0]': "),
    ("scenes: [scene.yaml\n", "malformed YAML"),
    ("name: a/b\nscenes: [scene.yaml]\nseeds: [1]\n", "field 'name'"),
    ("scenes: [scene.yaml]\nseeds: [1]\nbaseline: victim.lane=0\n",
     "field 'baseline': expected AXIS=VALUE with AXIS one of vary's axes (none)"),
    ("scenes: [scene.yaml]\nseeds: [1]\nvary: {victim.lane: [0, 1]}\nbaseline: victim.lane\n",
     "field 'baseline': expected AXIS=VALUE"),
    ("scenes: [scene.yaml]\nseeds: [1]\nvary: {victim.lane: [0, 1]}\nbaseline: victim.lane=2\n",
     "field 'baseline': expected a value of vary.victim.lane (0, 1), got '2'"),
])
def test_a_bad_sweep_names_its_file_and_field(tmp_path: Path, text: str, message: str) -> None:
    path = _sweep(tmp_path, text)
    with pytest.raises(SweepError) as error:
        load_sweep(path)
    assert str(error.value).startswith(str(path)) and message in str(error.value)


def test_a_baseline_names_an_axis_value(tmp_path: Path) -> None:
    sweep = load_sweep(_sweep(tmp_path, "scenes: [scene.yaml]\nseeds: [1]\n"
                                        "vary: {victim.lane: [0, 1]}\nbaseline: victim.lane=0\n"))
    assert sweep.baseline == ("victim.lane", "0")
    numeric = load_sweep(_sweep(tmp_path, "scenes: [scene.yaml]\nseeds: [1]\n"
                                          "vary: {demand.scale: [0.5, 1]}\n"
                                          "baseline: demand.scale=1.0\n"))
    assert numeric.baseline == ("demand.scale", "1.0")
    assert load_sweep(SWEEPS / "defended_closed_loop.yaml").baseline == (
        "predictor.defense.type", "none")


def test_a_scene_error_names_the_scene_file_and_field_too(tmp_path: Path) -> None:
    path = _sweep(tmp_path, "scenes: [scene.yaml]\nseeds: [1]\n",
                  MINIMAL.replace("lanes: 2,", "lanes: two,"))
    with pytest.raises(SweepError, match=r"scene\.yaml: field 'network\.grid\.lanes'"):
        load_sweep(path)


def test_a_non_utf8_sweep_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "sweep.yaml"
    path.write_bytes("name: café\n".encode("latin-1"))
    with pytest.raises(SweepError, match="not UTF-8 text"):
        load_sweep(path)
