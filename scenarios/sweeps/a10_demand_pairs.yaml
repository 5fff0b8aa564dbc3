# 20 victim / adversary pairs of a10_demand_cut_in's own demand, found by
#   python -m sim.find_pairs scenarios/a10_demand_cut_in.yaml --until 900 --count 20 --sweep scenarios/sweeps/a10_demand_pairs.yaml
# each case taking over its victim and its adversary at the pair's time; a paired study:
#   python -m sim.sweep scenarios/sweeps/a10_demand_pairs.yaml
name: a10_demand_pairs
scenes:
- ../a10_demand_cut_in.yaml
seeds:
- 1
pair: true
cases:
- case: veh_mw51__veh_mw49
  victim.vehicle: veh_mw51
  victim.depart: 43.5
  adversary.vehicle: veh_mw49
- case: veh_mw31__veh_mw34
  victim.vehicle: veh_mw31
  victim.depart: 58.0
  adversary.vehicle: veh_mw34
- case: veh69__veh_mw97
  victim.vehicle: veh69
  victim.depart: 77.0
  adversary.vehicle: veh_mw97
- case: veh_mw124__veh82
  victim.vehicle: veh_mw124
  victim.depart: 93.5
  adversary.vehicle: veh82
- case: veh_mw76__veh_mw73
  victim.vehicle: veh_mw76
  victim.depart: 103.0
  adversary.vehicle: veh_mw73
- case: veh_mw158__veh_mw155
  victim.vehicle: veh_mw158
  victim.depart: 117.5
  adversary.vehicle: veh_mw155
- case: veh_mw177__veh_mwb14
  victim.vehicle: veh_mw177
  victim.depart: 134.5
  adversary.vehicle: veh_mwb14
- case: veh131__veh_mwb19
  victim.vehicle: veh131
  victim.depart: 138.0
  adversary.vehicle: veh_mwb19
- case: veh119__veh113
  victim.vehicle: veh119
  victim.depart: 138.5
  adversary.vehicle: veh113
- case: veh_mw190__veh132
  victim.vehicle: veh_mw190
  victim.depart: 140.5
  adversary.vehicle: veh132
- case: veh_mwb40__veh_mw235
  victim.vehicle: veh_mwb40
  victim.depart: 176.5
  adversary.vehicle: veh_mw235
- case: veh169__veh_mw242
  victim.vehicle: veh169
  victim.depart: 185.5
  adversary.vehicle: veh_mw242
- case: veh_mw261__veh181
  victim.vehicle: veh_mw261
  victim.depart: 190.5
  adversary.vehicle: veh181
- case: veh180__veh178
  victim.vehicle: veh180
  victim.depart: 208.0
  adversary.vehicle: veh178
- case: veh_mw300__veh_mwb69
  victim.vehicle: veh_mw300
  victim.depart: 215.5
  adversary.vehicle: veh_mwb69
- case: veh_mw301__veh_mw298
  victim.vehicle: veh_mw301
  victim.depart: 222.0
  adversary.vehicle: veh_mw298
- case: veh_mw320__veh_mwb76
  victim.vehicle: veh_mw320
  victim.depart: 231.5
  adversary.vehicle: veh_mwb76
- case: veh_mw265__veh_mw257
  victim.vehicle: veh_mw265
  victim.depart: 249.0
  adversary.vehicle: veh_mw257
- case: veh247__veh_mw348
  victim.vehicle: veh247
  victim.depart: 257.0
  adversary.vehicle: veh_mw348
- case: veh_mw372__veh_mw370
  victim.vehicle: veh_mw372
  victim.depart: 264.0
  adversary.vehicle: veh_mw370
