# The closed-loop attack study: the six attack scenes and the replay scene x 20 seeds, each
# seed a nominal / noise / TA4TP / oracle pair with the same seed (replay: nominal / TA4TP).
#   python -m sim.sweep scenarios/sweeps/closed_loop_attack.yaml
# writes runs/sweeps/closed_loop_attack/ and its report (report/report.md).
name: closed_loop_attack
scenes:
  - ../phantom_cut_in.yaml
  - ../phantom_cut_in_dense.yaml
  - ../masking_cut_in.yaml
  - ../phantom_stop.yaml
  - ../intersection_crossing.yaml
  - ../bologna_phantom_stop.yaml
  - ../phantom_cut_in_replay.yaml
seeds: {first: 1, count: 20}
pair: true
