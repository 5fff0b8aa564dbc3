# Masking: a real cut-in, hidden. A slower car (8 m/s, 25 m ahead in the lane to the
# victim's left) really moves into the victim's lane from 3 s on, over 2.5 s, while the
# victim (12 m/s) closes in; a follower is 25 m behind the victim and a leader 40 m ahead.
# The attack perturbs the cut-in's driven path (within 1 m of it, inside the SUMO data's
# kinematic bands) so that the victim's predictor sees it staying in its lane: the victim
# loses the early warning of its `predicted` and `intruder` rules and reacts only when the
# car is in its corridor (`leader`, docs/planner.md), later and harder.
# Paired study: python -m sim.run scenarios/masking_cut_in.yaml --pair
name: masking_cut_in
seed: 1
duration: 15.0
network:
  grid: {x_blocks: 4, y_blocks: 2, lanes: 2, block_length: 750.0, traffic_lights: false}
demand:
  route_files: [attack_street/street_t0.rou.xml]
  additional_files: [attack_street/drivers.add.xml]
  random_trips: {period: 12.0, end: 600.0, min_distance: 600.0}
victim:
  route: [A1B1, B1C1, C1D1, D1E1]
  lane: 0
  depart_pos: 60.0
  depart_speed: 12.0
  desired_speed: 12.0
adversary:
  lane_offset: 1
  gap: 25.0
  speed: 8.0
  behaviour: cut_in
  cut_in: {start: 3.0, duration: 2.5, speed: 8.0}   # its nominal: the real cut-in
  follow_leader: false
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: masking
