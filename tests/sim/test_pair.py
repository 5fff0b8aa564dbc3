"""pair.md's reading of a masking attack (sim.pair)."""

from __future__ import annotations

from sim.pair import pair_markdown


def _pair(target: str) -> dict:
    run = {"unsafe": False, "unsafe_adversary": False, "fired": [], "end_reason": "duration",
           "error": None, "metrics": {"hard_braking": -3.7}, "attack": None}
    nominal = {**run, "fired": ["hard_braking"], "metrics": {"hard_braking": -4.2}}
    verdict = {"unsafe": False, "metrics": [], "through": {}, "not_involved": [],
               "prevented": ["hard_braking"]}
    return {"scenario": "s", "seed": 1, "scenario_file": "s.yaml", "predictor": "grip",
            "target": target, "defense": "none", "runs": {"nominal": nominal, "ta4tp": run},
            "deltas": {"ta4tp": {"hard_braking": 0.5}},
            "verdicts": {"ta4tp_vs_nominal": verdict}, "stall_ratio": {"ta4tp": 1.0}}


def test_a_masked_reaction_is_read_as_the_attacks_success_not_a_safer_drive() -> None:
    """The victim braked at -4.2 m/s^2 for a real cut-in in the nominal run and -3.7 under a
    masking attack: pair.md listed it as the attack making the drive safer."""
    text = pair_markdown(_pair("masking"))
    assert "| ta4tp vs nominal | no | - | - | - | hard_braking |" in text
    assert "is the attack's success, a late or weaker reaction, not a safer drive" in text
    assert "not a safer drive" not in pair_markdown(_pair("phantom_cut_in"))
