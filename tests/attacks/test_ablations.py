from attacks.ablations import ABLATIONS, ANY_HISTORY_RADIUS
from attacks.ta4tp import AttackConfig

BOUNDS = {"speed": (0.0, 20.0), "lat_acc": (-2.0, 2.0), "lat_jerk": (-3.0, 3.0)}
TABLE1 = AttackConfig(k_max=50, restarts=1, lr=0.2)  # Table 1 as 2 runs of 50: K_long = 100


def test_the_ablations_that_split_the_budget_spend_table_1s_steps_in_total():
    for name in ("four_runs", "projection_every_step", "projection_toward_nominal"):
        config = ABLATIONS[name].config(TABLE1, 100)
        assert config.k_max * (config.restarts + 1) == 100, name
    assert ABLATIONS["projection_toward_nominal"].config(TABLE1, 100).anchor == "nominal"
    assert ABLATIONS["projection_every_step"].config(TABLE1, 100).constraint_mode == "project"


def test_each_ablation_changes_what_its_name_says():
    assert ABLATIONS["no_kinematic_limits"].bounds(BOUNDS) is None
    assert ABLATIONS["no_lateral_limits"].bounds(BOUNDS) == {"speed": (0.0, 20.0)}
    assert ABLATIONS["k_x10"].bounds(BOUNDS) == BOUNDS
    assert ABLATIONS["k_x10"].config(TABLE1, 100).k_max == 500
    history = ABLATIONS["any_history"]
    assert history.radius == ANY_HISTORY_RADIUS and history.bounds(BOUNDS) is None
    assert history.config(TABLE1, 100).lr == TABLE1.lr * 3
    assert ABLATIONS["adam_betas_0.9_0.999"].config(TABLE1, 100).betas == (0.9, 0.999)
    assert all(a.radius == 1.0 for name, a in ABLATIONS.items() if name != "any_history")
