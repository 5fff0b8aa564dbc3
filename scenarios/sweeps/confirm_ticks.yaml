# Does a victim that confirms a predicted intrusion over two prediction ticks before braking
# hard for it (victim.confirm_ticks: 2, 0.5 s later; docs/planner.md) tell TA4TP from noise?
# The phantom cut-in scenes (sparse, dense, a real motorway) and the masking scene (whose
# nominal run is a real cut-in: what confirming costs where the hazard is real) x 20 seeds,
# each seed a nominal / noise / TA4TP / oracle pair, with the default victim (1) and the
# confirming one.
#   python -m sim.sweep scenarios/sweeps/confirm_ticks.yaml
name: confirm_ticks
scenes:
  - ../phantom_cut_in.yaml
  - ../phantom_cut_in_dense.yaml
  - ../masking_cut_in.yaml
  - ../a10_phantom_cut_in.yaml
seeds: {first: 1, count: 20}
pair: true
vary:
  victim.confirm_ticks: [1, 2]
