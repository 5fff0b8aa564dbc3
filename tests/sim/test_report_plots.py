"""The report's plots: group labels and figure size."""

from __future__ import annotations

import warnings
from pathlib import Path

import pandas as pd
from PIL import Image

from sim.report_plots import group_label, interval_plot


def test_a_variant_label_puts_each_axis_on_its_own_line() -> None:
    assert group_label("scene", "") == "scene"
    assert group_label("scene", "a=1__b=x") == "scene\na=1\nb=x"


def _rates(variant: str) -> pd.DataFrame:
    return pd.DataFrame([{"scene": "phantom_cut_in", "variant_label": variant, "run": run,
                          "rate": 0.5, "low": 0.2, "high": 0.8} for run in ("nominal", "ta4tp")])


def test_long_group_labels_widen_the_figure_and_keep_the_layout(tmp_path: Path) -> None:
    """Two long variant axes once squeezed the panel to nothing (constrained layout gave up)."""
    short, long = tmp_path / "short.png", tmp_path / "long.png"
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # "constrained_layout not applied" fails the test
        assert interval_plot(_rates(""), "run", "rate", short, "t", "x", (0, 1))
        variant = "predictor.name=trajectron-sumo-6-6__predictor.defense.type=input_smoothing"
        assert interval_plot(_rates(variant), "run", "rate", long, "t", "x", (0, 1))
    with Image.open(short) as a, Image.open(long) as b:
        assert b.width > a.width and b.height > a.height


def test_a_bound_a_rounding_error_past_its_point_draws_no_bar(tmp_path: Path) -> None:
    """0 of 10 once had a Wilson lower bound of 2.8e-17, above the rate: matplotlib refused
    the negative bar and the sweep's report was lost."""
    rates = pd.DataFrame([{"scene": "s", "variant_label": "", "run": "ta4tp", "rate": 0.0,
                           "low": 2.8e-17, "high": 0.28}])
    assert interval_plot(rates, "run", "rate", tmp_path / "r.png", "t", "x", (0, 1))
