# Input smoothing in the loop for the Trajectron-style victim (on SUMO data the cubic costs it
# no nominal accuracy, docs/defenses.md): the phantom cut-in x 20 seeds, each a nominal /
# noise / TA4TP pair, the victim's predictor trajectron-sumo-6-6 bare and input-smoothed, the
# attack planning against the defended model.
#   python -m sim.sweep scenarios/sweeps/defended_trajectron.yaml
name: defended_trajectron
scenes: [../phantom_cut_in.yaml]
seeds: {first: 1, count: 20}
pair: true
vary:
  predictor.name: [trajectron-sumo-6-6]
  attack.tick_objective: [soft_min]  # the objective that moves this victim (docs/attack.md)
  predictor.defense.type: [none, input_smoothing]
baseline: predictor.defense.type=none
