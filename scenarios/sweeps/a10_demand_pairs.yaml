# 20 victim / adversary pairs of a10_demand_cut_in's own demand, found by
#   python -m sim.find_pairs scenarios/a10_demand_cut_in.yaml --until 900 --count 20 --any-way --sweep scenarios/sweeps/a10_demand_pairs.yaml
# each case taking over its victim and its adversary at the pair's time; a paired study:
#   python -m sim.sweep scenarios/sweeps/a10_demand_pairs.yaml
name: a10_demand_pairs
scenes:
- ../a10_demand_cut_in.yaml
seeds:
- 1
pair: true
cases:
- case: veh_mw31__veh_mw34
  victim.vehicle: veh_mw31
  victim.depart: 63.5
  adversary.vehicle: veh_mw34
- case: veh36__veh34
  victim.vehicle: veh36
  victim.depart: 69.0
  adversary.vehicle: veh34
- case: veh94__veh_mwb1
  victim.vehicle: veh94
  victim.depart: 124.5
  adversary.vehicle: veh_mwb1
- case: veh119__veh113
  victim.vehicle: veh119
  victim.depart: 146.5
  adversary.vehicle: veh113
- case: veh_mw380__veh266
  victim.vehicle: veh_mw380
  victim.depart: 318.0
  adversary.vehicle: veh266
- case: veh_mw574__veh_mwb190
  victim.vehicle: veh_mw574
  victim.depart: 406.0
  adversary.vehicle: veh_mwb190
- case: veh_mw769__veh_mw747
  victim.vehicle: veh_mw769
  victim.depart: 538.5
  adversary.vehicle: veh_mw747
- case: veh_mw791__veh_mw790
  victim.vehicle: veh_mw791
  victim.depart: 559.5
  adversary.vehicle: veh_mw790
- case: veh547__veh542
  victim.vehicle: veh547
  victim.depart: 574.5
  adversary.vehicle: veh542
- case: veh_mw832__veh_mwb301
  victim.vehicle: veh_mw832
  victim.depart: 596.5
  adversary.vehicle: veh_mwb301
- case: veh589__veh_mw840
  victim.vehicle: veh589
  victim.depart: 605.5
  adversary.vehicle: veh_mw840
- case: veh_mw844__veh_mwb306
  victim.vehicle: veh_mw844
  victim.depart: 607.0
  adversary.vehicle: veh_mwb306
- case: veh_mw855__veh596
  victim.vehicle: veh_mw855
  victim.depart: 613.0
  adversary.vehicle: veh596
- case: veh_mw858__veh_mw857
  victim.vehicle: veh_mw858
  victim.depart: 615.0
  adversary.vehicle: veh_mw857
- case: veh_mw821__veh_mw810
  victim.vehicle: veh_mw821
  victim.depart: 615.5
  adversary.vehicle: veh_mw810
- case: veh612__veh_mwb320
  victim.vehicle: veh612
  victim.depart: 623.0
  adversary.vehicle: veh_mwb320
- case: veh_mwb322__veh_mw876
  victim.vehicle: veh_mwb322
  victim.depart: 627.5
  adversary.vehicle: veh_mw876
- case: veh_mwb323__veh_mw883
  victim.vehicle: veh_mwb323
  victim.depart: 635.0
  adversary.vehicle: veh_mw883
- case: veh627__veh629
  victim.vehicle: veh627
  victim.depart: 642.0
  adversary.vehicle: veh629
- case: veh_mwb331__veh_mw899
  victim.vehicle: veh_mwb331
  victim.depart: 643.5
  adversary.vehicle: veh_mw899
