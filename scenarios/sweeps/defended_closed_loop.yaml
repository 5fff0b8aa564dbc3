# Defences in the closed loop: the phantom cut-in (the scene where TA4TP makes the undefended
# victim brake for nothing: benchmarks/results/closed_loop_attack/) x 20 seeds, each seed a nominal / noise / TA4TP pair, with the
# victim's predictor bare, behind input smoothing, and behind randomized smoothing
# (docs/defenses.md). The attack knows the defence (attack.knows_defense: true, the default):
# it plans against the defended predictor, the adaptive attacker that judges a defence.
#   python -m sim.sweep scenarios/sweeps/defended_closed_loop.yaml
name: defended_closed_loop
scenes: [../phantom_cut_in.yaml]
seeds: {first: 1, count: 20}
pair: true
vary:
  predictor.defense.type: [none, input_smoothing, randomized_smoothing]
baseline: predictor.defense.type=none
