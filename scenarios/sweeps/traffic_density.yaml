# Traffic density and predictor: the dense phantom cut-in with half, the shipped and twice
# its background traffic (SUMO's --scale of every demand vehicle), against the constant-
# velocity baseline and the SUMO-trained GRIP++ model; 5 seeds, each a nominal / noise /
# TA4TP pair.
#   python -m sim.sweep scenarios/sweeps/traffic_density.yaml
name: traffic_density
scenes: [../phantom_cut_in_dense.yaml]
seeds: {first: 1, count: 5}
pair: true
vary:
  demand.scale: [0.5, 1.0, 2.0]
  predictor.name: [cv, grip-sumo-6-6]
