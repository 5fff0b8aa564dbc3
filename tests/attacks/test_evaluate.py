"""The offline evaluation CLI on a real Apolloscape excerpt (seconds, small K)."""

import json
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
from rerun.chunk import RrdReader

from attacks.evaluate import main
from predictors.checkpoint import save_checkpoint
from predictors.grip import GripPredictor
from predictors.paths import REPOSITORY

pytestmark = pytest.mark.slow  # the evaluation CLI end to end

EXCERPT = Path(__file__).resolve().parents[1] / "predictors" / "data"
TABLES = ("table1", "table2", "table3", "noise_adversarial", "density", "target_variants",
          "paper_regime", "uncertainty",
          "baselines",
          "feasibility", "paper_comparison")
FAST = ["--data", "apolloscape", "--data-dir", str(EXCERPT), "--cases", "4",
        "--k-long", "4", "--k-short", "2", "--runs", "2", "--figures", "2"]


@pytest.fixture(scope="module")
def cv_run(tmp_path_factory):
    out = tmp_path_factory.mktemp("cv")
    main(["--model", "cv", "--out", str(out), *FAST])
    return out


def test_every_table_is_written(cv_run):
    from attacks.tables import TABLE_NAMES

    assert {p.stem for p in cv_run.glob("*.csv")} <= set(TABLE_NAMES)  # what a rerun clears
    for name in TABLES:
        frame = pd.read_csv(cv_run / f"{name}.csv")
        assert len(frame) >= 1
        assert (cv_run / f"{name}.md").read_text().startswith("|")
    summary = (cv_run / "summary.md").read_text()
    assert all(f"## {name}" in summary for name in TABLES)
    assert "units of each case's band step" in summary
    run = json.loads((cv_run / "run.json").read_text())
    band_step = run["band_step_mean_m"]
    assert 0.01 <= band_step <= 1.0 and f"{band_step:.3f} m" in summary
    # the folder relative to the repository: no absolute path of this machine
    folder = EXCERPT.resolve().relative_to(REPOSITORY).as_posix()
    assert run["files"] == ["result_9055_4_frame.txt"] and run["data_folder"] == folder
    assert f"windows of 1 file(s) of {folder}," in summary and str(REPOSITORY) not in summary
    table1 = pd.read_csv(cv_run / "table1.csv").iloc[0]
    assert table1["J_G-Y (m)"] == pytest.approx(2.363, abs=1e-6)
    assert table1["K_max"] == 4
    feasibility = pd.read_csv(cv_run / "feasibility.csv")
    assert (feasibility["pass rate"] == 1.0).all()


def test_cases_npz_holds_every_attacked_case(cv_run):
    cases = np.load(cv_run / "cases.npz")
    N, P, F = 4, 6, 6
    assert cases["nominal"].shape == cases["perturbed"].shape == (N, P, 2)
    for key in ("target", "predicted", "ground_truth"):
        assert cases[key].shape == (N, F, 2)
    assert cases["J"].shape == (N,) and cases["weights"].shape == (F,)
    assert cases["bounds_lo"].shape == cases["bounds_hi"].shape == (N, len(cases["quantities"]))
    assert list(cases["quantities"]) == ["speed", "lon_acc", "lat_acc", "lon_jerk", "lat_jerk"]
    assert np.all(np.linalg.norm(cases["perturbed"] - cases["nominal"], axis=-1) <= 1.0)


def test_figures_and_rerun_recording(cv_run):
    assert sorted(p.name for p in (cv_run / "figures").iterdir()) == ["case_0.png", "case_1.png"]
    paths = {str(chunk.entity_path) for chunk in RrdReader(cv_run / "attack.rrd").stream()}
    assert {"/cases/0/perturbed", "/cases/1/target", "/cases/0/predicted"} <= paths


def test_same_seed_same_numbers_and_checkpoint_path(tmp_path, cv_run):
    main(["--model", "cv", "--out", str(tmp_path / "again"), *FAST])
    first, again = np.load(cv_run / "cases.npz"), np.load(tmp_path / "again" / "cases.npz")
    assert np.array_equal(first["perturbed"], again["perturbed"])
    model = GripPredictor(P=6, F=6, hidden=16, channels=8)
    # named like another family: the paper's row follows the model's class, not its name
    save_checkpoint(model, tmp_path / "trajectron-renamed.pt", {"note": "untrained, test only"})
    out = main(["--model", str(tmp_path / "trajectron-renamed.pt"), "--out",
                str(tmp_path / "grip"), "--seed", "3", *FAST])
    assert (out / "table1.csv").is_file()
    assert "paper (Grip_apolloscape)" in (out / "paper_comparison.md").read_text()
    assert pd.read_csv(out / "feasibility.csv")["pass rate"].eq(1.0).all()


def test_missing_data_dir_is_named(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "cv", "--data", "apolloscape", "--data-dir", str(tmp_path / "nowhere"),
              "--out", str(tmp_path / "x")])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert "data folder not found" in err and "nowhere" in err
    (tmp_path / "bad.txt").write_text("1 2 3\n")  # a malformed track file
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "cv", "--data", "apolloscape", "--data-dir", str(tmp_path),
              "--out", str(tmp_path / "x")])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert err.startswith("error: --data apolloscape: ") and "bad.txt" in err


def test_model_of_another_horizon_is_a_clear_error(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "cv-4-12", "--out", str(tmp_path / "x"), *FAST])
    assert exit_info.value.code == 2
    assert "--model cv-4-12: model has P=4, F=12 but --data apolloscape has P=6, F=6" in (
        capsys.readouterr().err)


def test_unknown_model_is_a_clear_error(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "nosuch", "--out", str(tmp_path / "x"), *FAST])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert "error: --model nosuch: unknown predictor 'nosuch'" in err and "Traceback" not in err


def test_stored_cases_recheck_from_the_file(cv_run, tmp_path, capsys):
    from attacks.feasibility import main as recheck

    assert recheck([str(cv_run / "cases.npz")]) == 0
    cases = dict(np.load(cv_run / "cases.npz"))
    cases["perturbed"] = cases["perturbed"] + np.array([1.5, 0.0])  # every state 1.5 m away
    np.savez(tmp_path / "bad.npz", **cases)
    assert recheck([str(tmp_path / "bad.npz")]) == 1
    assert recheck([str(tmp_path / "missing.npz")]) == 2
    assert "missing.npz: not a cases.npz" in capsys.readouterr().err
    corrupt = dict(np.load(cv_run / "cases.npz"))
    corrupt["nominal"] = corrupt["nominal"].copy()
    corrupt["nominal"][0, 0, 0] = np.nan  # NaN compares False: it passed every check
    np.savez(tmp_path / "nan.npz", **corrupt)
    assert recheck([str(tmp_path / "nan.npz")]) == 2
    assert "field 'nominal' holds NaN or inf" in capsys.readouterr().err
    short = dict(np.load(cv_run / "cases.npz"))
    short["perturbed"] = short["perturbed"][:2]
    np.savez(tmp_path / "short.npz", **short)
    assert recheck([str(tmp_path / "short.npz")]) == 2
    assert "short.npz: field 'perturbed' has shape" in capsys.readouterr().err
    (tmp_path / "truncated.npz").write_bytes((cv_run / "cases.npz").read_bytes()[:300])
    assert recheck([str(tmp_path / "truncated.npz")]) == 2
    assert "truncated.npz: not a cases.npz" in capsys.readouterr().err
    # an unreadable file does not stop the check of the files after it
    assert recheck([str(tmp_path / "missing.npz"), str(tmp_path / "bad.npz")]) == 2
    assert "bad.npz: 0/" in capsys.readouterr().out


def test_paper_regime_runs_tables_1_and_2_on_targets_from_the_prediction(cv_run):
    regime = pd.read_csv(cv_run / "paper_regime.csv").set_index("table")
    assert list(regime.index) == ["t1", "t2"]
    assert regime.loc["t1", "K_max"] == 4 and regime.loc["t2", "K_max"] == 2
    # the target is the prediction moved by the default ramp: J_P-Y is that ramp under J's weights
    from attacks.objective import exponential_weights
    from attacks.targets import lateral_ramp_for_mean

    ramp = lateral_ramp_for_mean(6, 2.363)
    assert regime["J_P-Y (m), from the unattacked prediction"].iloc[0] == pytest.approx(
        float((exponential_weights(6) * ramp).sum()), abs=1e-9)
    table1, table2 = (pd.read_csv(cv_run / f"{t}.csv").iloc[0] for t in ("table1", "table2"))
    assert regime.loc["t1", "J (m) [Adam], ground-truth target"] == table1["J (m) [Adam]"]
    assert regime.loc["t2", "J (m) [grad], ground-truth target"] == table2["J (m) [grad]"]
    comparison = pd.read_csv(cv_run / "paper_comparison.csv").set_index("quantity")
    column = comparison["ours, target = unattacked prediction + the same ramp"]
    assert column["T1 J (m) [Adam]"] == regime.loc["t1", "J (m) [Adam]"]
    assert column["T2 J (m) [grad]"] == regime.loc["t2", "J (m) [grad]"]
    feasibility = pd.read_csv(cv_run / "feasibility.csv").set_index("run")
    assert {"prediction_adam_t1", "prediction_gd_t1", "prediction_adam_t2",
            "prediction_gd_t2"} <= set(feasibility.index)


def test_without_out_nothing_overwrites_the_shipped_tables(tmp_path, monkeypatch):
    """Files of --data-dir went into paper_tables/<model>-<data>/ over the shipped test
    tables (leaving their ablations beside the new tables); so did a quick --cases 5 run."""
    import attacks.evaluate as evaluate

    monkeypatch.chdir(tmp_path)
    out = main(["--model", "cv", *FAST])  # no --out
    assert out == Path("runs") / "attacks" / f"cv-apolloscape-{EXCERPT.name}"
    assert (tmp_path / out / "table1.csv").is_file()
    out = main(["--model", "cv", "--split", "train", *FAST])
    assert out == Path("runs") / "attacks" / f"cv-apolloscape-{EXCERPT.name}-train"
    assert evaluate.default_out("grip", "sumo-6-6", None) == Path("runs/attacks/grip-sumo-6-6")
    assert evaluate.default_out("grip", "apolloscape", "train") == (
        Path("runs/attacks/grip-apolloscape-train"))


def test_split_picks_the_files_of_the_data_dir(tmp_path, capsys):
    # the excerpt is one file: by the split rule it is a training file, and its test split is empty
    out = main(["--model", "cv", "--out", str(tmp_path / "train"), "--split", "train", *FAST])
    assert '"split": "train"' in (out / "run.json").read_text()
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "cv", "--out", str(tmp_path / "test"), "--split", "test", *FAST])
    assert exit_info.value.code == 2
    assert "split 'test'" in capsys.readouterr().err


def test_ground_truth_target_row(cv_run):
    variants = pd.read_csv(cv_run / "target_variants.csv").set_index("target")
    row = variants.loc["the ground truth itself (J_G-Y = 0)"]
    assert row["J_G-Y (m)"] == 0.0
    table1 = pd.read_csv(cv_run / "table1.csv").iloc[0]
    # unattacked, the prediction's weighted distance from the truth; the attack never does worse
    assert row["J (m) [Adam]"] <= row["J_P-Y (m), from the unattacked prediction"] + 1e-5
    # triangle inequality: |P - G| <= |P - Y| + |Y - G|, state by state, under J's weights
    from attacks.objective import exponential_weights
    from attacks.targets import lateral_ramp_for_mean

    ramp = float((exponential_weights(6) * lateral_ramp_for_mean(6, 2.363)).sum())
    assert row["J_P-Y (m), from the unattacked prediction"] <= (
        table1["J unattacked (m)"] + ramp + 1e-6)
    assert "ground_truth_target" in set(pd.read_csv(cv_run / "feasibility.csv")["run"])


def test_uncertainty_table_brackets_the_means_and_pairs_adam_with_gd(cv_run):
    rows = pd.read_csv(cv_run / "uncertainty.csv").set_index("quantity")
    table1, table2 = (pd.read_csv(cv_run / f"{t}.csv").iloc[0] for t in ("table1", "table2"))
    adam = rows.loc["J adam_t1"]
    assert adam["mean (m)"] == pytest.approx(table1["J (m) [Adam]"])
    assert adam["95% low (m)"] <= adam["mean (m)"] <= adam["95% high (m)"]
    paired = rows.loc["J adam_t2 - J gd_t2 (paired)"]
    assert paired["mean (m)"] == pytest.approx(table2["J (m) [Adam]"] - table2["J (m) [grad]"])
    assert 0.0 <= paired["share of cases Adam < GD"] <= 1.0
    assert "J prediction_adam_t1 - J prediction_gd_t1 (paired)" in rows.index


@pytest.mark.parametrize(("option", "value", "message"), [
    ("--runs", "3", "--runs must be >= 1 and divide --k-long (4)"),
    ("--threads", "0", "--threads must be >= 1"),
    ("--target-offset", "nan", "--target-offset must be a finite number of metres > 0"),
    ("--target-offset", "-1", "--target-offset must be a finite number of metres > 0"),
    ("--seed", "-1", "--seed must be >= 0, got -1"),
])
def test_bad_options_stop_before_any_work(tmp_path, capsys, option, value, message):
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "cv", "--out", str(tmp_path / "x"), *FAST, option, value])
    assert exit_info.value.code == 2
    assert message in capsys.readouterr().err
    assert not (tmp_path / "x").exists()


def test_fewer_eligible_cases_than_asked_is_said(tmp_path, capsys):
    out = main(["--model", "cv", "--out", str(tmp_path / "many"), *FAST, "--cases", "1000"])
    n = len(np.load(out / "cases.npz")["J"])
    assert n < 1000
    assert f"Only {n} of the 1000 cases asked for" in (out / "summary.md").read_text()
    assert f"note: Only {n} of the 1000 cases" in capsys.readouterr().err


def test_a_line_per_experiment_off_a_terminal_and_the_folder_at_the_end(tmp_path, capsys):
    from attacks.experiments import experiment_names

    out = main(["--model", "cv", *FAST, "--out", str(tmp_path / "logged")])
    captured = capsys.readouterr()
    names = experiment_names(False, plausible_only=True)
    lines = [line for line in captured.err.splitlines() if line.startswith("attacks.evaluate: ")]
    assert lines == [f"attacks.evaluate: {name} ({i}/{len(names)})"
                     for i, name in enumerate(names, 1)]
    assert captured.out.splitlines()[-1] == f"wrote {out}"


def test_a_rerun_leaves_no_output_of_the_earlier_run(tmp_path, capsys):
    out = tmp_path / "run"
    main(["--model", "cv", *FAST, "--out", str(out)])  # --figures 2
    (out / "ablations.md").write_text("from an earlier run with --ablations")
    (out / "my_notes.txt").write_text("kept")
    main(["--model", "cv", *FAST[:-1], "1", "--out", str(out)])  # --figures 1
    assert not (out / "ablations.md").exists() and (out / "my_notes.txt").read_text() == "kept"
    assert sorted(p.name for p in (out / "figures").iterdir()) == ["case_0.png"]
    assert (out / "table1.csv").is_file() and (out / "run.json").is_file()
    main(["--model", "cv", *FAST[:-1], "0", "--out", str(out)])  # --figures 0: none
    assert not (out / "figures").exists() and not (out / "attack.rrd").exists()
    assert (out / "table1.csv").is_file() and (out / "run.json").is_file()


@pytest.mark.parametrize("names", [("thesis.tex",), ("todo.md", "data.csv")])
def test_a_foreign_non_empty_out_folder_is_refused(tmp_path, capsys, names):
    for name in names:
        (tmp_path / name).write_text("not ours")
    with pytest.raises(SystemExit) as exit_info:
        main(["--model", "cv", *FAST, "--out", str(tmp_path)])
    assert exit_info.value.code == 2
    assert "holds no earlier attacks.evaluate run" in capsys.readouterr().err
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(names)


def test_results_do_not_depend_on_where_the_data_lies(tmp_path, capsys):
    """UTM-like coordinates (4.4e6 m) lost up to 0.25 m in float32: other cases were drawn,
    J changed, and the model saw inputs that broke the 1 m radius."""
    shift = np.array([450_000.0, 4_400_000.0])
    lines = [line.split() for line in (EXCERPT / "result_9055_4_frame.txt").read_text()
             .splitlines() if line.strip()]
    (tmp_path / "utm").mkdir()
    (tmp_path / "utm" / "result_9055_4_frame.txt").write_text("".join(
        " ".join(p[:3] + [repr(float(p[3]) + float(shift[0])),
                          repr(float(p[4]) + float(shift[1]))] + p[5:]) + "\n" for p in lines))
    near = main(["--model", "grip-apolloscape", *FAST, "--out", str(tmp_path / "near")])
    far_args = [str(tmp_path / "utm") if a == str(EXCERPT) else a for a in FAST]
    far = main(["--model", "grip-apolloscape", *far_args, "--out", str(tmp_path / "far")])
    a, b = np.load(near / "cases.npz"), np.load(far / "cases.npz")
    np.testing.assert_array_equal(a["window_agent"], b["window_agent"])
    np.testing.assert_allclose(b["J"], a["J"], atol=1e-4)
    np.testing.assert_allclose(b["perturbed"] - shift, a["perturbed"], atol=1e-4)
    np.testing.assert_allclose(b["target"] - shift, a["target"], atol=1e-6)
    logged = {str(c.entity_path): c.to_record_batch() for c in RrdReader(far / "attack.rrd")
              .stream() if str(c.entity_path) == "/cases/0/perturbed"}
    line = np.array(logged["/cases/0/perturbed"].column("LineStrips2D:strips")[0].as_py()[0])
    origin = np.round(b["nominal"][0, -1])  # rerun keeps float32: a local frame per case
    np.testing.assert_allclose(line, b["perturbed"][0] - origin, atol=1e-4)


def test_a_folder_left_by_an_interrupted_run_is_reused(tmp_path, capsys):
    """A run cleared its folder and was killed: an empty figures/ and no run.json were left."""
    out = tmp_path / "interrupted"
    (out / "figures").mkdir(parents=True)
    (out / "table1.csv").write_text("stale")
    main(["--model", "cv", *FAST, "--out", str(out)])
    assert (out / "run.json").is_file() and (out / "table1.csv").read_text() != "stale"


def test_model_shortcuts_follow_the_data_layout():
    from attacks.evaluate import resolve_model

    assert resolve_model("cv", "sumo-4-12") == ("cv-4-12", "cv")  # was cv-6-6: refused
    assert resolve_model("grip", "sumo-4-12") == ("grip-sumo-4-12", "grip")
    assert resolve_model("some/dir/mine.pt", "apolloscape") == ("some/dir/mine.pt", "mine")
