# A scripted cut-in on an empty straight 2-lane road (3 km, room for 300 s): the adversary,
# 14 m ahead (centre to centre) in the left lane at 6 m/s, moves into the victim's lane
# between 1 s and 3 s while the victim drives at 10 m/s: a real hazard (4 m/s closing at a
# 9.5 m bumper gap), which the victim answers with hard braking even though its predictions
# warn it early.
name: cut_in
seed: 1
duration: 10.0
network:
  grid: {x_blocks: 4, y_blocks: 2, lanes: 2, block_length: 750.0, traffic_lights: false}
victim:
  route: [A1B1, B1C1, C1D1, D1E1]
  lane: 0
  depart_pos: 20.0
  depart_speed: 10.0
  desired_speed: 10.0
adversary:
  lane_offset: 1
  gap: 14.0
  speed: 6.0
  behaviour: cut_in
  cut_in: {start: 1.0, duration: 2.0, speed: 6.0, keep_lane: false}
predictor: {name: cv}
attack: {type: none}
