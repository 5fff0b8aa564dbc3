"""Accuracy measures and the evaluate CLI on the shipped excerpt."""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import predictors
from predictors.data import load_windows
from predictors.evaluate import COLUMNS, accuracy, displacement_errors, main

EXCERPT_DIR = Path(__file__).parent / "data"


@pytest.fixture(scope="module")
def windows():
    return load_windows("apolloscape", "all", EXCERPT_DIR, cache_dir=None)


def test_errors_follow_the_case_order(windows):
    ade, fde = displacement_errors(predictors.load("cv"), windows, batch_size=5)
    cases = windows.cases()
    assert ade.shape == fde.shape == (len(cases),)
    n, a = cases[7]
    history = windows.history[n, a]
    predicted = history[-1] + np.arange(1, 7)[:, None] * (history[-1] - history[-2])
    error = np.linalg.norm(predicted - windows.future[n, a], axis=-1)
    assert ade[7] == pytest.approx(error.mean(), rel=1e-4)
    assert fde[7] == pytest.approx(error[-1], rel=1e-4)
    scores = accuracy(predictors.load("cv"), windows)
    assert scores == {"cases": len(cases), "ADE": pytest.approx(ade.mean()),
                      "FDE": pytest.approx(fde.mean())}


def test_horizon_mismatch_is_refused(windows):
    with pytest.raises(ValueError, match="P=4, F=12"):
        accuracy(predictors.load("cv-4-12"), windows)


def test_cli_writes_and_merges_accuracy_csv(tmp_path, capsys):
    out = tmp_path / "results"
    out.mkdir()
    pd.DataFrame([{"model": "old", "data": "sumo-6-6", "cases": 1, "ADE": 1.0, "FDE": 2.0},
                  {"model": "stale", "data": "apolloscape", "cases": 1, "ADE": 1.0, "FDE": 2.0}]
                 ).to_csv(out / "accuracy.csv", index=False)
    main(["--data", "apolloscape", "--data-dir", str(EXCERPT_DIR), "--out", str(out)])
    table = pd.read_csv(out / "accuracy.csv")
    assert list(table.columns) == list(COLUMNS)
    assert "stale" not in set(table["model"]) and "old" in set(table["model"])
    mine = table[table["data"] == "apolloscape"].set_index("model")
    cases = len(load_windows("apolloscape", "all", EXCERPT_DIR, cache_dir=None).cases())
    assert "cv-6-6" in mine.index and (mine["cases"] == cases).all()
    assert (mine["ADE"] > 0).all() and (mine["FDE"] >= mine["ADE"]).all()
    assert "cv-6-6" in capsys.readouterr().out
    assert "| cv-6-6 | apolloscape |" in (out / "accuracy.md").read_text()


def test_cli_says_each_phase_on_stderr_and_the_folder_at_the_end(tmp_path, capsys):
    main(["--data", "apolloscape", "--data-dir", str(EXCERPT_DIR), "--model", "cv",
          "--out", str(tmp_path)])
    captured = capsys.readouterr()
    n = len(load_windows("apolloscape", "all", EXCERPT_DIR, cache_dir=None))
    assert captured.err.splitlines() == [
        "predictors.evaluate: reading the windows of apolloscape",
        f"predictors.evaluate: scoring cv-6-6 on {n} windows"]
    assert captured.out.splitlines()[-1] == f"wrote {tmp_path}"


def test_without_out_no_tracked_table_changes(tmp_path, monkeypatch, capsys):
    """The README's command rewrote benchmarks/results/accuracy.* (and, through a 4-decimal
    round trip, another data set's row); --model mine.pt replaced the stored rows."""
    stored = Path(__file__).resolve().parents[2] / "benchmarks" / "results" / "accuracy.csv"
    before = stored.read_bytes()
    monkeypatch.chdir(tmp_path)
    main(["--data", "sumo-6-6", "--model", "cv"])
    main(["--data", "apolloscape", "--data-dir", str(EXCERPT_DIR), "--model", "cv"])
    assert (tmp_path / "runs" / "accuracy" / "sumo-6-6" / "accuracy.csv").is_file()
    assert (tmp_path / "runs" / "accuracy" / f"apolloscape-{EXCERPT_DIR.name}"
            / "accuracy.csv").is_file()
    assert stored.read_bytes() == before


def test_cli_names_a_missing_data_dir(tmp_path, capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["--data", "apolloscape", "--data-dir", str(tmp_path / "nowhere")])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.splitlines()[-1]
    assert err.startswith("error: --data apolloscape: data folder not found")
    with pytest.raises(SystemExit) as exit_info:
        main(["--data", "apolloscape", "--data-dir", str(tmp_path)])  # a folder without tracks
    assert exit_info.value.code == 2
    assert "no *.txt or *.txt.gz track files" in capsys.readouterr().err


def test_cli_malformed_track_file_is_an_error_line_naming_file_and_line(tmp_path, capsys):
    data = tmp_path / "data"
    data.mkdir()
    lines = (EXCERPT_DIR / "result_9055_4_frame.txt").read_text().splitlines()
    bad = data / "result_bad.txt"
    bad.write_text("\n".join(lines[:20] + [lines[20] + " 7"] + lines[21:]) + "\n")  # 11 fields
    out = tmp_path / "results"
    with pytest.raises(SystemExit) as exit_info:
        main(["--data", "apolloscape", "--data-dir", str(data), "--out", str(out)])
    assert exit_info.value.code == 2
    phase, err = capsys.readouterr().err.split("\n", 1)
    assert phase == "predictors.evaluate: reading the windows of apolloscape"
    assert err.startswith(f"error: --data apolloscape: {bad}:21: expected 10 fields")
    assert err.count("\n") == 1 and "Traceback" not in err
    assert not out.exists()


def test_cli_data_without_a_window_is_an_error_line(tmp_path, capsys):
    track = "".join(f"{t} 1 1 {10.0 + 5 * t} 5.0 0 4.0 1.8 1.5 0.0\n" for t in range(8))
    (tmp_path / "short.txt").write_text(track)  # 8 frames: fewer than P + F = 12
    with pytest.raises(SystemExit) as exit_info:
        main(["--data", "apolloscape", "--data-dir", str(tmp_path), "--out", str(tmp_path)])
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.splitlines()[-1]
    assert err.startswith(f"error: --data apolloscape: {tmp_path} (all split: 1 file(s), "
                          "short.txt): no window of P=6, F=6")


def test_cli_refuses_a_foreign_accuracy_csv_before_evaluating(tmp_path, capsys, monkeypatch):
    import predictors.evaluate as module

    out = tmp_path / "results"
    out.mkdir()
    pd.DataFrame([{"name": "x", "score": 1.0}]).to_csv(out / "accuracy.csv", index=False)
    monkeypatch.setattr(module, "evaluate", lambda *a: pytest.fail("evaluated before the check"))
    with pytest.raises(SystemExit) as exit_info:
        main(["--data", "apolloscape", "--data-dir", str(EXCERPT_DIR), "--out", str(out)])
    assert exit_info.value.code == 2
    assert f"error: --out {out}: {out / 'accuracy.csv'}: columns ['name', 'score']" in (
        capsys.readouterr().err)


def test_a_checkpoint_of_ones_own_is_scored(tmp_path, capsys):
    from predictors.checkpoint import save_checkpoint
    from predictors.grip import GripPredictor

    path = tmp_path / "mine.pt"
    save_checkpoint(GripPredictor(P=6, F=6, hidden=8, channels=4), path, {"note": "untrained"})
    out = tmp_path / "acc"
    main(["--data", "apolloscape", "--data-dir", str(EXCERPT_DIR), "--model", str(path),
          "--model", "cv", "--out", str(out)])
    # "cv" is the data's cv-6-6, scored once
    assert sorted(pd.read_csv(out / "accuracy.csv")["model"]) == ["cv-6-6", "mine"]
    # one's own file named like a shipped model is named by its path, the shipped one not
    from predictors.evaluate import _label
    from predictors.registry import CHECKPOINT_DIR

    assert _label(str(tmp_path / "grip-sumo-6-6.pt")) == str(tmp_path / "grip-sumo-6-6.pt")
    assert _label(str(CHECKPOINT_DIR / "grip-sumo-6-6.pt")) == "grip-sumo-6-6"
    with pytest.raises(SystemExit) as exit_info:
        main(["--data", "apolloscape", "--data-dir", str(EXCERPT_DIR), "--model", "cv-4-12",
              "--out", str(out)])
    assert exit_info.value.code == 2 and "--model cv-4-12: model has P=4, F=12" in \
        capsys.readouterr().err
