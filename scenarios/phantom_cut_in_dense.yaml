# The phantom cut-in of phantom_cut_in.yaml in dense traffic: 600 cars an hour in each lane of
# the street (warmed up for 120 s; human-like drivers reacting once a second), so cars follow
# the victim, lead it and queue behind the slow car.
# Paired study: python -m sim.run scenarios/phantom_cut_in_dense.yaml --pair
name: phantom_cut_in_dense
seed: 1
duration: 15.0
network:
  grid: {x_blocks: 4, y_blocks: 2, lanes: 2, block_length: 750.0, traffic_lights: false}
demand:
  route_files: [attack_street/dense_flows.rou.xml]
  additional_files: [attack_street/drivers.add.xml]
victim:
  route: [A1B1, B1C1, C1D1, D1E1]
  lane: 0
  depart: 120.0         # the street fills for 120 s first
  depart_pos: 60.0
  depart_speed: 12.0
  desired_speed: 12.0
adversary:
  lane_offset: 1        # the lane to the victim's left
  gap: 22.0             # m ahead, centre to centre
  speed: 8.0
  behaviour: cut_in
  cut_in: {speed: 8.0, keep_lane: true}   # its nominal: keeps its lane at 8 m/s
  follow_leader: false
  wait_for_gap: 30.0    # the street is busy: insert both when both places are free
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: phantom_cut_in
