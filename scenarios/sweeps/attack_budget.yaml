# How large a perturbation does each attack scene need? The six attack scenes x 20 seeds,
# each seed a nominal / noise / TA4TP / oracle pair, with every state allowed 0.5 or 2 m from the
# adversary's nominal (attack.radius; the paper's C_n, 1 m, is closed_loop_attack.yaml).
# The kinematic bands and, where the scene keeps the adversary in its lane, the lane's
# edges bound it as before; the noise baseline spends the same budget. The nominal runs do
# not depend on the radius: each is run twice, identically (the pooled baseline counts
# them twice, docs/sweeps.md).
#   python -m sim.sweep scenarios/sweeps/attack_budget.yaml
name: attack_budget
scenes:
  - ../phantom_cut_in.yaml
  - ../phantom_cut_in_dense.yaml
  - ../masking_cut_in.yaml
  - ../phantom_stop.yaml
  - ../intersection_crossing.yaml
  - ../bologna_phantom_stop.yaml
seeds: {first: 1, count: 20}
pair: true
vary:
  attack.radius: [0.5, 2.0]
