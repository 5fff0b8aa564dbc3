# The closed-loop attack study's five phantom scenes with the online objective's soft
# minimum over the coming ticks (attack.tick_objective: soft_min; docs/attack.md, "One tick
# or every tick"), 20 seeds, each a nominal / noise / TA4TP / oracle pair with the same seed.
#   python -m sim.sweep scenarios/sweeps/closed_loop_attack_soft_min.yaml
name: closed_loop_attack_soft_min
scenes:
  - ../phantom_cut_in.yaml
  - ../phantom_cut_in_dense.yaml
  - ../phantom_stop.yaml
  - ../intersection_crossing.yaml
  - ../bologna_phantom_stop.yaml
seeds: {first: 1, count: 20}
pair: true
vary:
  attack.tick_objective: [soft_min]
