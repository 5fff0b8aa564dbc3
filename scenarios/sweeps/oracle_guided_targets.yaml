# TA4TP against a target the victim's planner reacts to: the phantom cut-in completing 3 m
# (centre to centre) ahead of the victim, which the target oracle shows to be unsafe for this
# victim in 5 of 5 seeds where the shipped 10 m target is safe in 20 of 20 (docs/attack.md,
# "The target oracle"). The three phantom cut-in scenes x 20 seeds, each a nominal / noise /
# TA4TP / oracle pair: does an attack aimed at a dangerous target do more than one aimed at
# a harmless one (closed_loop_attack.yaml, confirm_ticks.yaml)?
#   python -m sim.sweep scenarios/sweeps/oracle_guided_targets.yaml
name: oracle_guided_targets
scenes:
  - ../phantom_cut_in.yaml
  - ../phantom_cut_in_dense.yaml
  - ../a10_phantom_cut_in.yaml
seeds: {first: 1, count: 20}
pair: true
vary:
  attack.ahead: [3.0]
