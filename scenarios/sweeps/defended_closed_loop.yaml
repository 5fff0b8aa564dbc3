# Defences in the closed loop: the phantom cut-in (the scene where TA4TP makes the
# undefended victim brake for nothing: benchmarks/results/closed_loop_attack/) x 20 seeds,
# each seed a nominal / noise / TA4TP / oracle pair, with the victim's predictor bare, behind input
# smoothing, behind randomized smoothing, and behind the kinematic detector with a
# constant-velocity fallback at 5 % FPR (docs/defenses.md). The attack knows the defence
# (attack.knows_defense: true, the default): it plans against the defended predictor (for
# the fallback: through the branch each agent takes, not against the detector's score).
#   python -m sim.sweep scenarios/sweeps/defended_closed_loop.yaml
name: defended_closed_loop
scenes: [../phantom_cut_in.yaml]
seeds: {first: 1, count: 20}
pair: true
vary:
  predictor.defense.type: [none, input_smoothing, randomized_smoothing, detector_fallback]
baseline: predictor.defense.type=none
