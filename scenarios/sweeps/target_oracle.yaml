# The target oracle of every online attack scene x 20 seeds: the victim's prediction of the
# adversary replaced by the attack's target at every attack tick, the adversary driving its
# nominal (sim/oracle.py). Its unsafe-reaction rate is what an attack that reached its target
# exactly would do in the scene: read beside the closed-loop attack study's
# (closed_loop_attack.yaml, a10 in confirm_ticks.yaml), same scenes and seeds.
#   python -m sim.sweep scenarios/sweeps/target_oracle.yaml
name: target_oracle
scenes:
  - ../phantom_cut_in.yaml
  - ../phantom_cut_in_dense.yaml
  - ../masking_cut_in.yaml
  - ../phantom_stop.yaml
  - ../intersection_crossing.yaml
  - ../bologna_phantom_stop.yaml
  - ../a10_phantom_cut_in.yaml
seeds: {first: 1, count: 20}
vary:
  attack.type: [oracle]
