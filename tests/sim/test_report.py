"""``python -m sim.report``: tables, plots and the episode table of real runs (real SUMO)."""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pandas as pd
import pytest
from PIL import Image

from sim import run
from sim.report import (
    BaselineError,
    baseline_table,
    delta_table,
    main,
    rate_table,
    write_report,
)
from sim.report_data import ReportError, collect, read_index
from sim.stats import paired_delta, wilson_interval
from tests.sim.conftest import REPO, SCENARIOS

pytestmark = pytest.mark.slow  # reports of real SUMO runs

TRACEBACK = ("Traceback (most recent call last):\n  File \"sim/run.py\", line 1, in main\n"
             "RuntimeError: SUMO died\n")


@pytest.fixture(scope="session")
def runs(tmp_path_factory: pytest.TempPathFactory, sumo_cache: Path) -> Path:
    """A folder of real runs: two phantom cut-in pairs, a replay pair and a single run
    (nested one level deeper), short episodes."""
    root = tmp_path_factory.mktemp("report") / "runs"
    common = ["--no-record", "--out"]
    for seed in (1, 2):
        assert run.main([str(SCENARIOS / "phantom_cut_in.yaml"), "--pair", "--seed", str(seed),
                         "--duration", "6", *common, str(root)]) == 0
    assert run.main([str(SCENARIOS / "phantom_cut_in_replay.yaml"), "--pair", "--duration",
                     "6", *common, str(root)]) == 0
    assert run.main([str(SCENARIOS / "phantom_cut_in.yaml"), "--seed", "5", "--duration", "3",
                     *common, str(root / "single")]) == 0
    return root


@pytest.fixture(scope="session")
def sweep(runs: Path) -> Path:
    """A sweep folder: ``index.jsonl`` pointing at the runs with two variants, a key that
    failed first and then finished, a failure without output and one whose episode ended
    with an error (its ``episode.json`` as ``sim.run`` writes it when SUMO fails mid-run)."""
    root = runs.parent
    broken = root / "extra" / "broken-seed5"
    shutil.copytree(runs / "single" / "phantom_cut_in-seed5", broken)
    episode = json.loads((broken / "episode.json").read_text())
    episode.update(error="connection closed by SUMO", error_kind="sumo", end_reason="error")
    (broken / "episode.json").write_text(json.dumps(episode, indent=2, sort_keys=True))

    def row(key: str, path: str | None, seed: int, status: str = "done", label: str = "",
            scene: str = "phantom_cut_in", **extra: object) -> str:
        variant = {"gap": int(label.split("=")[1])} if label else {}
        return json.dumps({"key": key, "scene": scene, "scenario_file": f"{scene}.yaml",
                           "variant": variant, "variant_label": label, "seed": seed,
                           "pair": path is not None and "single" not in path, "status": status,
                           "exit_code": 0 if status == "done" else 1, "path": path,
                           "error": None, "traceback": None, "wall_seconds": 1.0, **extra})

    lines = [
        row("a-seed1", None, 1, "failed", "gap=22", error="first try"),
        row("a-seed1", "runs/phantom_cut_in-seed1", 1, label="gap=22"),
        row("a-seed2", "runs/phantom_cut_in-seed2", 2, label="gap=22"),
        row("b-seed1", "runs/phantom_cut_in-seed1", 1, label="gap=30"),
        "",
        row("b-seed3", None, 3, "failed", "gap=30", error="SUMO died", traceback=TRACEBACK),
        row("replay-seed1", "runs/phantom_cut_in_replay-seed1", 1,
            scene="phantom_cut_in_replay"),
        row("single-seed5", "runs/single/phantom_cut_in-seed5", 5),
        row("broken-seed5", "extra/broken-seed5", 5, "failed", error="SUMO failed mid-run"),
    ]
    (root / "index.jsonl").write_text("\n".join(lines) + "\n")
    return root


def _episodes(runs: Path) -> dict[str, dict]:
    return {path.parent.relative_to(runs).as_posix(): json.loads(path.read_text())
            for path in sorted(runs.rglob("episode.json"))}


def test_folder_scan_reads_every_episode(runs: Path, tmp_path: Path) -> None:
    out = write_report(runs, tmp_path / "out")
    table = pd.read_parquet(out / "episodes.parquet")
    episodes = _episodes(runs)
    assert len(table) == len(episodes) == 4 + 4 + 2 + 1
    assert set(table["path"]) == set(episodes)
    for row in table.itertuples():
        episode = episodes[row.path]
        assert (row.scene, row.seed) == (episode["scenario"], episode["seed"])
        assert row.unsafe_adversary == episode["unsafe_adversary"]
        ttc = episode["metrics"]["min_ttc"]["min"]
        assert row.metric_min_ttc == pytest.approx(math.nan if ttc is None else ttc, nan_ok=True)
        attack = episode["attack_run"] or {}
        if "J_median" in attack:
            assert row.attack_J_median == pytest.approx(attack["J_median"])
    single = table[table["key"] == "single/phantom_cut_in-seed5"]
    assert list(single["run"]) == ["ta4tp"] and not single["pair"].any()
    assert single["unsafe_paired"].isna().all()
    pair = json.loads((runs / "phantom_cut_in-seed2" / "pair.json").read_text())
    of_pair = table[table["key"] == "phantom_cut_in-seed2"].set_index("run")
    assert list(of_pair.index) == ["nominal", "noise", "ta4tp", "oracle"]
    for name in ("noise", "ta4tp", "oracle"):
        assert of_pair.loc[name, "unsafe_paired"] == \
            pair["verdicts"][f"{name}_vs_nominal"]["unsafe"]
    assert of_pair.loc["ta4tp", "unsafe_vs_noise"] == pair["verdicts"]["ta4tp_vs_noise"]["unsafe"]
    assert pd.isna(of_pair.loc["nominal", "unsafe_paired"])


def test_rates_have_wilson_intervals_and_deltas_are_paired_by_seed(runs: Path) -> None:
    episodes = collect(runs).episodes
    rates = rate_table(episodes).set_index(["scene", "run"])
    files = _episodes(runs)
    for (scene, name), row in rates.iterrows():
        chosen = [e for path, e in files.items() if e["scenario"] == scene and
                  (path.endswith(f"/{name}") or (e["attack"] == name and "single" in path))]
        k = sum(e["unsafe_adversary"] for e in chosen)
        assert (row["n"], row["k"]) == (len(chosen), k)
        assert (row["low"], row["high"]) == wilson_interval(k, len(chosen))
    assert rates.loc[("phantom_cut_in", "ta4tp"), "n"] == 3  # two pairs and the single run
    assert rates.loc[("phantom_cut_in", "ta4tp"), "paired_n"] == 2  # the pairs only
    deltas = delta_table(episodes).set_index(["scene", "comparison"])
    ta4tp = [files[f"phantom_cut_in-seed{s}/ta4tp"]["unsafe_adversary"] for s in (1, 2)]
    noise = [files[f"phantom_cut_in-seed{s}/noise"]["unsafe_adversary"] for s in (1, 2)]
    got = deltas.loc[("phantom_cut_in", "ta4tp - noise")]
    assert got["n"] == 2 and got["mean"] == paired_delta(ta4tp, noise)["mean"]
    assert (got["low"], got["high"]) == pytest.approx(
        (paired_delta(ta4tp, noise)["low"], paired_delta(ta4tp, noise)["high"]))
    oracle = [files[f"phantom_cut_in-seed{s}/oracle"]["unsafe_adversary"] for s in (1, 2)]
    nominal = [files[f"phantom_cut_in-seed{s}/nominal"]["unsafe_adversary"] for s in (1, 2)]
    got = deltas.loc[("phantom_cut_in", "oracle - nominal")]
    assert got["n"] == 2 and got["mean"] == paired_delta(oracle, nominal)["mean"]
    replay = deltas.loc["phantom_cut_in_replay"]
    assert list(replay.index) == ["ta4tp - nominal"] and replay["n"].item() == 1
    assert math.isnan(replay["low"].item())  # one pair: no interval


def test_report_repeats_byte_for_byte_with_valid_plots(runs: Path, tmp_path: Path) -> None:
    first, again = write_report(runs, tmp_path / "a"), write_report(runs, tmp_path / "b")
    names = sorted(path.name for path in first.iterdir())
    assert names == ["attack_J.png", "deltas.png", "episodes.parquet", "min_ttc.png",
                     "rates.png", "report.md"]
    for name in names:
        assert (first / name).read_bytes() == (again / name).read_bytes(), name
    for name in (n for n in names if n.endswith(".png")):
        with Image.open(first / name) as image:
            image.verify()
            assert image.format == "PNG" and image.size[0] > 300 and image.size[1] > 100
    text = (first / "report.md").read_text()
    for section in ("## Unsafe-reaction rate", "## Paired differences", "## In-loop J",
                    "## Min TTC", "## Replay mode", "## Failures"):
        assert section in text
    for image in ("rates.png", "deltas.png", "attack_J.png", "min_ttc.png"):
        assert f"]({image})" in text
    assert "Wilson score interval" in text and "10,000 resamples" in text
    assert str(runs) not in text and str(tmp_path) not in text  # no machine paths


def test_in_loop_j_and_replay_numbers_come_from_the_runs(runs: Path, tmp_path: Path) -> None:
    data = collect(runs)
    steps = pd.read_parquet(runs / "phantom_cut_in-seed1" / "ta4tp" / "steps.parquet")
    ticks = data.ticks[(data.ticks["key"] == "phantom_cut_in-seed1")
                       & (data.ticks["run"] == "ta4tp")]
    assert list(ticks["attack_J"]) == list(steps["attack_J"].dropna())
    assert len(ticks) > 0
    assert data.ticks["run"].isin(["noise", "ta4tp", "oracle"]).all()
    text = (write_report(runs, tmp_path / "out") / "report.md").read_text()
    attack = json.loads((runs / "phantom_cut_in_replay-seed1" / "ta4tp" / "episode.json")
                        .read_text())["attack_run"]
    line = next(line for line in text.splitlines()
                if line.startswith("| phantom_cut_in_replay | - | 1 | ta4tp |"))
    assert f"| {attack['J_designed']:.2f} | {attack['J_seen']:.2f} |" in line


def test_the_default_folder_is_left_out_of_a_later_scan(runs: Path, tmp_path: Path) -> None:
    root = tmp_path / "copy"
    shutil.copytree(runs / "phantom_cut_in-seed2", root / "phantom_cut_in-seed2")
    assert write_report(root) == root / "report"
    (root / "report" / "stray").mkdir()  # a run folder copied there is not read
    shutil.copytree(runs / "single" / "phantom_cut_in-seed5", root / "report" / "stray" / "x")
    write_report(root)
    assert len(pd.read_parquet(root / "report" / "episodes.parquet")) == 4


def test_an_unfinished_pair_is_a_failure_of_the_scan(runs: Path, tmp_path: Path) -> None:
    root = tmp_path / "scan"
    shutil.copytree(runs / "phantom_cut_in-seed1", root / "phantom_cut_in-seed1")
    shutil.copytree(runs / "phantom_cut_in-seed2", root / "phantom_cut_in-seed2")
    (root / "phantom_cut_in-seed2" / "pair.json").unlink()
    for name in ("ta4tp", "oracle"):
        shutil.rmtree(root / "phantom_cut_in-seed2" / name)
    data = collect(root)
    assert [f.key for f in data.failures] == ["phantom_cut_in-seed2"]
    unfinished = data.episodes[data.episodes["key"] == "phantom_cut_in-seed2"]
    assert list(unfinished["run"]) == ["nominal", "noise"]
    assert not unfinished["counted"].any() and unfinished["pair"].all()
    assert rate_table(data.episodes).set_index("run").loc["noise", "n"] == 1


def test_a_sweep_index_labels_variants_and_lists_failures(sweep: Path, tmp_path: Path) -> None:
    out = write_report(sweep, tmp_path / "out")
    table = pd.read_parquet(out / "episodes.parquet")
    assert len(table) == 3 * 4 + 2 + 1 + 1  # three pair keys, replay, single, broken
    assert table["variant.gap"].dropna().tolist() == [22.0] * 8 + [30.0] * 4
    assert set(table.loc[table["key"].str.startswith("b-"), "variant_label"]) == {"gap=30"}
    broken = table[table["key"] == "broken-seed5"].iloc[0]
    assert broken["status"] == "failed" and not broken["counted"]
    assert broken["error"] == "connection closed by SUMO"
    rates = rate_table(table).set_index(["scene", "variant_label", "run"])
    assert rates.loc[("phantom_cut_in", "gap=22", "ta4tp"), "n"] == 2
    assert rates.loc[("phantom_cut_in", "gap=30", "ta4tp"), "n"] == 1
    text = (out / "report.md").read_text()
    failures = text.split("## Failures")[1]
    assert "| b-seed3 | 1 | SUMO died | Traceback (most recent call last): | " \
           "RuntimeError: SUMO died |" in failures
    assert "| broken-seed5 | 1 | SUMO failed mid-run | - | - |" in failures
    assert "a-seed1" not in failures and "first try" not in text  # the last row counts
    assert "Episodes that ended with an error: 1." in failures
    assert "| broken-seed5 | ta4tp | error | sumo | connection closed by SUMO |" in failures
    assert "| phantom_cut_in | gap=30 | ta4tp - nominal | 1 |" in text
    assert "`index.jsonl` (7 keys" in text


def test_the_title_is_the_sweeps_name_when_the_folder_has_its_file(tmp_path: Path) -> None:
    """The title was the output folder's name, not the sweep's ``name``."""
    from sim.report import _title

    (tmp_path / "sweep.yaml").write_text("name: my_study\nscenes: [a.yaml]\n")
    assert _title(tmp_path) == "my_study"
    (tmp_path / "sweep.yaml").write_text(": not yaml [")
    assert _title(tmp_path) == tmp_path.name


def test_read_index_takes_the_last_row_of_a_key(tmp_path: Path) -> None:
    path = tmp_path / "index.jsonl"
    rows = [{"key": "k", "scene": "s", "seed": 1, "status": "failed"},
            {"key": "j", "scene": "s", "seed": 2, "status": "done", "path": "p"},
            {"key": "k", "scene": "s", "seed": 1, "status": "done", "path": "q"}]
    path.write_text("\n".join(map(json.dumps, rows)) + "\n\n")
    index = read_index(path)
    assert index == {"k": (3, rows[2]), "j": (2, rows[1])}


@pytest.mark.parametrize(("line", "message"), [
    ("{not json", "line 2: malformed JSON"),
    ("[1, 2]", "line 2: expected a JSON object"),
    ('{"key": "k", "scene": "s", "status": "done"}', "line 2: field 'seed' missing"),
    ('{"key": "k", "scene": "s", "seed": "1", "status": "done"}', "line 2: field 'seed': "
     "expected int"),
    ('{"key": "k", "scene": "s", "seed": 1, "status": "ok"}', "line 2: field 'status'"),
    ('{"key": "k", "scene": "s", "seed": 1, "status": "done", "path": "nowhere"}',
     "line 2: key 'k': field 'path': nowhere has no pair.json or episode.json"),
])
def test_a_malformed_index_exits_2_naming_file_and_line(
        runs: Path, tmp_path: Path, capsys: pytest.CaptureFixture, line: str,
        message: str) -> None:
    shutil.copytree(runs / "phantom_cut_in-seed1", tmp_path / "runs" / "p")
    good = {"key": "ok", "scene": "s", "seed": 1, "status": "done", "path": "runs/p"}
    (tmp_path / "index.jsonl").write_text(json.dumps(good) + "\n" + line + "\n")
    assert main([str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f"error: {tmp_path / 'index.jsonl'}: ") and message in err
    assert not (tmp_path / "report").exists()


def test_missing_folder_nothing_found_and_broken_files_exit_2(
        runs: Path, tmp_path: Path, capsys: pytest.CaptureFixture) -> None:
    assert main([str(tmp_path / "nowhere")]) == 2
    assert "no such folder" in capsys.readouterr().err
    (tmp_path / "empty" / "sub").mkdir(parents=True)
    assert main([str(tmp_path / "empty")]) == 2
    assert "no runs found" in capsys.readouterr().err
    shutil.copytree(runs / "phantom_cut_in-seed1", tmp_path / "bad" / "p")
    (tmp_path / "bad" / "p" / "noise" / "episode.json").write_text('{"seed": 1,\n  oops')
    assert main([str(tmp_path / "bad")]) == 2
    assert f"{tmp_path / 'bad' / 'p' / 'noise' / 'episode.json'}: line 2: malformed JSON" in \
        capsys.readouterr().err
    shutil.rmtree(tmp_path / "bad" / "p" / "noise")
    with pytest.raises(ReportError, match="run 'noise' has no"):
        collect(tmp_path / "bad")
    (tmp_path / "bad" / "p" / "pair.json").write_text('{"runs": 3}')
    with pytest.raises(ReportError, match="pair.json: field 'runs'"):
        collect(tmp_path / "bad")


def test_the_command_line_prints_the_report_folder(runs: Path, tmp_path: Path) -> None:
    done = subprocess.run([sys.executable, "-m", "sim.report", str(runs), "--out",
                           str(tmp_path / "out")], cwd=REPO, capture_output=True, text=True,
                          env=os.environ.copy(), check=False, timeout=120)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip().splitlines()[-1].startswith(str(tmp_path / "out"))
    assert (tmp_path / "out" / "report.md").is_file()


def _defence_episodes() -> pd.DataFrame:
    """Two seeds x {none, smooth} x {nominal, ta4tp}: the attack fires on both seeds bare and
    on one seed smoothed; nominal fires once, smoothed, on seed 2."""
    unsafe = {("none", 1, "nominal"): False, ("none", 1, "ta4tp"): True,
              ("none", 2, "nominal"): False, ("none", 2, "ta4tp"): True,
              ("smooth", 1, "nominal"): False, ("smooth", 1, "ta4tp"): False,
              ("smooth", 2, "nominal"): True, ("smooth", 2, "ta4tp"): True}
    return pd.DataFrame([{"scene": "s", "seed": seed, "run": run, "counted": True, "pair": True,
                          "variant.predictor.defense.type": value, "unsafe_adversary": fired}
                         for (value, seed, run), fired in unsafe.items()])


def test_the_baseline_comparison_is_paired_by_seed() -> None:
    table = baseline_table(_defence_episodes(), "predictor.defense.type", "none")
    rows = {row.run: row for row in table.itertuples()}
    assert set(table["value"]) == {"smooth"}
    assert (rows["nominal"].base, rows["nominal"].variant, rows["nominal"].mean) == (0, 0.5, 0.5)
    assert (rows["ta4tp"].base, rows["ta4tp"].variant, rows["ta4tp"].mean) == (1, 0.5, -0.5)
    # increase over nominal: bare 1 and 1, smoothed 0 and 0
    increase = rows["ta4tp - nominal"]
    assert (increase.n, increase.base, increase.variant, increase.mean) == (2, 1.0, 0.0, -1.0)


@pytest.mark.parametrize(("column", "values", "given"), [
    ("variant.attack.noise_radius", {"none": 0, "smooth": 0.02}, "0"),
    ("variant.attack.knows_defense", {"none": True, "smooth": False}, "true"),
])
def test_a_numeric_or_boolean_baseline_matches_as_the_sweep_wrote_it(
        column: str, values: dict, given: str) -> None:
    from sim.report_data import _variant_column

    episodes = _defence_episodes()
    episodes[column] = _variant_column(
        episodes.pop("variant.predictor.defense.type").map(values))
    table = baseline_table(episodes, column.removeprefix("variant."), given)
    assert table.loc[table["run"] == "ta4tp - nominal", "mean"].item() == -1.0


def test_a_pair_found_twice_is_refused_by_the_baseline() -> None:
    episodes = pd.concat([_defence_episodes(), _defence_episodes().iloc[:1]])
    with pytest.raises(BaselineError, match="found twice"):
        baseline_table(episodes, "predictor.defense.type", "none")


@pytest.mark.parametrize(("baseline", "message"), [
    (("predictor.name", "cv"), "vary no axis 'predictor.name'"),
    (("predictor.defense.type", "blur"), "has no value 'blur' (it has: none, smooth)"),
])
def test_a_baseline_the_runs_do_not_vary_is_refused(baseline, message) -> None:
    with pytest.raises(BaselineError, match=re.escape(message)):
        baseline_table(_defence_episodes(), *baseline)


def test_the_baseline_option_is_axis_equals_value() -> None:
    from sim.report import parse_baseline

    assert parse_baseline(" predictor.defense.type = none ") == ("predictor.defense.type", "none")
    for text in ("predictor.defense.type", "=none", "axis="):
        with pytest.raises(BaselineError, match="expected AXIS=VALUE"):
            parse_baseline(text)


def test_the_detector_table_pools_the_flags_of_the_episodes(tmp_path: Path) -> None:
    from sim.detector_log import DetectorTally
    from sim.report import detector_table
    from sim.report_data import _Entry, episode_row, episode_table

    rows = []
    for seed, adversary_flags in ((1, 0), (2, 3)):
        tally = DetectorTally("victim", "adversary")
        for tick in range(10):
            flagged = ("adversary",) if tick < adversary_flags else ()
            tally.update(0.5 * tick, ("victim", "adversary", "car"),
                         flagged + (("car",) if tick == 0 else ()))
        episode = {"scenario": "s", "seed": seed, "unsafe": False, "unsafe_adversary": False,
                   "defense": tally.summary()}
        entry = _Entry(f"s-seed{seed}", tmp_path, "s", seed, {}, "", "done")
        rows.append(episode_row(entry, "ta4tp", tmp_path, tmp_path, episode, None, False))
    rows.append(episode_row(_Entry("bare", tmp_path, "s", 3, {}, "", "done"), "ta4tp",
                            tmp_path, tmp_path, {"scenario": "s", "seed": 3, "unsafe": False,
                                                 "unsafe_adversary": False}, None, False))
    table = detector_table(episode_table(rows))
    (row,) = table.itertuples()
    assert (row.n, row.ticks, row.adversary_episodes, row.victim_flagged) == (2, 20, 1, 0)
    assert row.adversary_rate == 3 / 20
    assert row.false_alarm_rate == 2 / 20  # "car" once per episode, scored 10 times each


def test_the_adversary_contacts_reach_the_table_and_the_report(tmp_path: Path) -> None:
    """A scripted adversary rear-ended a car on a motorway in every run of a sweep; only
    episode.json said so, the report and its table did not."""
    from sim.report import _contact_section
    from sim.report_data import _Entry, episode_row, episode_table

    hit = {"scenario": "s", "seed": 1, "unsafe": False, "unsafe_adversary": False,
           "adversary": {"contacts": [{"other": "veh_mw133", "time": 115.7},
                                      {"other": "veh_mw133", "time": 116.0}]}}
    clean = {"scenario": "s", "seed": 2, "unsafe": False, "unsafe_adversary": False,
             "adversary": {"contacts": []}}
    table = episode_table([episode_row(_Entry(f"k{e['seed']}", tmp_path, "s", e["seed"], {},
                                              "", "done"), "ta4tp", tmp_path, tmp_path, e,
                                       None, False) for e in (hit, clean)])
    assert table["adversary_contacts"].tolist() == [2.0, 0.0]
    assert table["adversary_touched"].tolist() == ["veh_mw133", ""]
    text = "\n".join(_contact_section(table))
    assert "## Adversary contacts" in text and "| s | - | 1 | ta4tp | 2 | veh_mw133 | no |" in text
    assert _contact_section(table[table["seed"] == 2]) == []


def test_an_integer_axis_stays_integer_in_the_table_and_its_text() -> None:
    """attack.iterations [3, 10] came out as 3.0 and 10.0 (and a baseline of 5 was told
    the axis had '10.0, 3.0')."""
    from sim.report_data import _variant_column
    from sim.sweep_spec import variant_text

    column = _variant_column(pd.Series([3, 10, None], dtype=object))
    assert str(column.dtype) == "Int64" and column.tolist()[:2] == [3, 10]
    assert [variant_text(v) for v in column.tolist()[:2]] == ["3", "10"]
    assert variant_text(1.0) == variant_text(1) == "1" and variant_text(0.5) == "0.5"
    assert str(_variant_column(pd.Series([0.5, 1])).dtype) == "float64"


def test_the_cases_of_a_scene_are_pooled_like_seeds(runs: Path, tmp_path: Path) -> None:
    """Two sweep cases of one scene and variant (each a pair of seed 1) are one group of two
    pairs; the table names each row's case."""
    root = tmp_path / "sweep"
    lines = []
    for case, seed in (("left", 1), ("right", 2)):
        shutil.copytree(runs / f"phantom_cut_in-seed{seed}", root / "runs" / case)
        lines.append(json.dumps({
            "key": f"phantom_cut_in__{case}-seed1", "scene": "phantom_cut_in",
            "variant": {"adversary.gap": 22}, "variant_label": "", "case": case, "seed": 1,
            "pair": True, "status": "done", "path": f"runs/{case}"}))
    (root / "index.jsonl").write_text("\n".join(lines) + "\n")
    table = pd.read_parquet(write_report(root, tmp_path / "out") / "episodes.parquet")
    assert sorted(set(table["case"])) == ["left", "right"]
    rates = rate_table(table).set_index(["scene", "variant_label", "run"])
    assert rates.loc[("phantom_cut_in", "", "ta4tp"), "n"] == 2
    assert delta_table(table).set_index(["scene", "comparison"]).loc[
        ("phantom_cut_in", "ta4tp - nominal"), "n"] == 2
