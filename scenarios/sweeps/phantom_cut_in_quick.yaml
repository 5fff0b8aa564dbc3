# A first sweep (about a minute on two cores): the phantom cut-in, 4 seeds, each a
# nominal / noise / TA4TP / oracle pair.
#   python -m sim.sweep scenarios/sweeps/phantom_cut_in_quick.yaml
name: phantom_cut_in_quick
scenes: [../phantom_cut_in.yaml]
seeds: {first: 1, count: 4}
pair: true
