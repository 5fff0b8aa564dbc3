# Which victim predictor does the phantom cut-in fool, and with which online objective: the
# phantom cut-in x 20 seeds, each a nominal / noise / TA4TP / oracle pair, for three victims
# and both ways of weighing the coming ticks (attack.tick_objective; docs/attack.md, "One
# tick or every tick"). The nominal, noise and oracle runs do not depend on the objective: each is run
# twice, identically (the pooled baseline counts them twice, docs/sweeps.md).
#   python -m sim.sweep scenarios/sweeps/predictor_objective.yaml
name: predictor_objective
scenes: [../phantom_cut_in.yaml]
seeds: {first: 1, count: 20}
pair: true
vary:
  predictor.name: [cv, grip-sumo-6-6, trajectron-sumo-6-6]
  attack.tick_objective: [mean, soft_min]
