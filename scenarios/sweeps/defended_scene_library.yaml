# Defences across the other attack scenes (where the undefended attack has little or no
# effect: benchmarks/results/closed_loop_attack/): the false-alarm cost of a defence in
# nominal runs, and whether it changes the noise and TA4TP runs. 6 seeds, each a nominal /
# noise / TA4TP pair, the victim's predictor bare, input-smoothed, and behind the kinematic
# detector's constant-velocity fallback (docs/defenses.md).
#   python -m sim.sweep scenarios/sweeps/defended_scene_library.yaml
name: defended_scene_library
scenes:
  - ../phantom_cut_in_dense.yaml
  - ../masking_cut_in.yaml
  - ../phantom_stop.yaml
  - ../intersection_crossing.yaml
  - ../bologna_phantom_stop.yaml
seeds: {first: 1, count: 6}
pair: true
vary:
  predictor.defense.type: [none, input_smoothing, detector_fallback]
baseline: predictor.defense.type=none
