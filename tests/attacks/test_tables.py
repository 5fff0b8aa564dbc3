from pathlib import Path

import pytest

from attacks.experiments import run_all
from attacks.ta4tp import AttackConfig
from attacks.tables import TABLE_NAMES, build_tables
from predictors.baselines import ConstantVelocity
from predictors.data import load_windows

EXCERPT = Path(__file__).resolve().parents[1] / "predictors" / "data"


@pytest.mark.parametrize("ablations", [False, True])
def test_every_table_in_the_registry_order_ablations_only_when_they_ran(ablations):
    windows = load_windows("apolloscape", "all", EXCERPT)
    model = ConstantVelocity(windows.P, windows.F, windows.dt)
    ev = run_all(model, windows, 3, 0, 2.363, AttackConfig(k_max=2), ablations=ablations,
                 k_long=4, k_short=1)
    tables = build_tables(ev, "cv", "apolloscape", "ConstantVelocity")
    expected = [n for n in TABLE_NAMES if ablations or n != "ablations"]
    assert list(tables) == expected
    assert all(set(t["model_data"]) == {"cv_apolloscape"}
               for name, t in tables.items() if name != "paper_comparison")
    assert "paper (n/a)" in tables["paper_comparison"].columns
