"""pair.md's readings of a masking attack and of the oracle (sim.pair)."""

from __future__ import annotations

from sim.pair import oracle_reading, pair_markdown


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


def test_the_oracle_says_whether_the_attacks_reaction_came_from_its_target() -> None:
    def verdicts(attack: bool, target: bool) -> dict:
        return {"ta4tp_vs_nominal": {"unsafe": attack}, "oracle_vs_nominal": {"unsafe": target}}

    assert "came from predictions on the way" in oracle_reading(verdicts(True, False))
    assert "TA4TP brought it about too" in oracle_reading(verdicts(True, True))
    assert "did not bring its prediction there" in oracle_reading(verdicts(False, True))
    assert "cannot show an attack's effect" in oracle_reading(verdicts(False, False))
    assert oracle_reading({"ta4tp_vs_nominal": {"unsafe": True}}) is None  # a replay pair
    pair = {**_pair("phantom_cut_in"), "oracle_reading": oracle_reading(verdicts(True, False))}
    assert "Reading: the target itself, shown to the victim (oracle), did not" in \
        pair_markdown(pair)
