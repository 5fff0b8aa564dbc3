# 20 victim / adversary pairs of doerpfeldstr_phantom_cut_in's own demand, found by
#   python -m sim.find_pairs scenarios/doerpfeldstr_phantom_cut_in.yaml --until 52100 --count 20 --sweep scenarios/sweeps/doerpfeldstr_pairs.yaml
# before find_pairs had --stay (reproduced with --stay 0; with the default --stay 15, 9 of these
# are refused: 5 whose victim leaves the network 7.7-11.9 s into its 15 s, 4 that run the 15 s)
# each case taking over its victim and its adversary at the pair's time; a paired study:
#   python -m sim.sweep scenarios/sweeps/doerpfeldstr_pairs.yaml
name: doerpfeldstr_pairs
scenes:
- ../doerpfeldstr_phantom_cut_in.yaml
seeds:
- 1
pair: true
cases:
- case: '45__42'
  victim.vehicle: '45'
  victim.depart: 50387.5
  adversary.vehicle: '42'
- case: '52__47'
  victim.vehicle: '52'
  victim.depart: 50465.5
  adversary.vehicle: '47'
- case: '56__53'
  victim.vehicle: '56'
  victim.depart: 50520.0
  adversary.vehicle: '53'
- case: '206__204'
  victim.vehicle: '206'
  victim.depart: 50659.5
  adversary.vehicle: '204'
- case: '128__217'
  victim.vehicle: '128'
  victim.depart: 50696.0
  adversary.vehicle: '217'
- case: '165__218'
  victim.vehicle: '165'
  victim.depart: 50707.5
  adversary.vehicle: '218'
- case: '186__173'
  victim.vehicle: '186'
  victim.depart: 50769.0
  adversary.vehicle: '173'
- case: '302__288'
  victim.vehicle: '302'
  victim.depart: 50880.5
  adversary.vehicle: '288'
- case: '404__406'
  victim.vehicle: '404'
  victim.depart: 51003.0
  adversary.vehicle: '406'
- case: '400__376'
  victim.vehicle: '400'
  victim.depart: 51029.5
  adversary.vehicle: '376'
- case: '453__440'
  victim.vehicle: '453'
  victim.depart: 51272.5
  adversary.vehicle: '440'
- case: '546__545'
  victim.vehicle: '546'
  victim.depart: 51296.5
  adversary.vehicle: '545'
- case: '682__685'
  victim.vehicle: '682'
  victim.depart: 51475.0
  adversary.vehicle: '685'
- case: '666__598'
  victim.vehicle: '666'
  victim.depart: 51615.0
  adversary.vehicle: '598'
- case: '675__676'
  victim.vehicle: '675'
  victim.depart: 51637.0
  adversary.vehicle: '676'
- case: '650__663'
  victim.vehicle: '650'
  victim.depart: 51704.0
  adversary.vehicle: '663'
- case: '803__800'
  victim.vehicle: '803'
  victim.depart: 51863.0
  adversary.vehicle: '800'
- case: '839__899'
  victim.vehicle: '839'
  victim.depart: 51886.5
  adversary.vehicle: '899'
- case: '928__930'
  victim.vehicle: '928'
  victim.depart: 51908.5
  adversary.vehicle: '930'
- case: '854__869'
  victim.vehicle: '854'
  victim.depart: 51911.0
  adversary.vehicle: '869'
