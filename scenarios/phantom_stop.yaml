# Phantom stop in traffic: the victim (desired 12 m/s) follows the adversary, which drives
# 20 m ahead of it in its lane at 10 m/s, varying by 1.5 m/s over 8 s; a follower (reacting
# once a second) is 25 m behind the victim and the left lane carries 600 cars an hour
# (warmed up for 60 s). The attack perturbs the adversary's driven path (within 1 m of its
# lane keeping, inside the SUMO data's kinematic bands) so that the victim's predictor sees
# it braking at 6 m/s^2: the victim brakes for a stop that does not happen (`predicted`,
# docs/planner.md), exposing it to its follower.
# Paired study: python -m sim.run scenarios/phantom_stop.yaml --pair
name: phantom_stop
seed: 1
duration: 15.0
network:
  grid: {x_blocks: 4, y_blocks: 2, lanes: 2, block_length: 750.0, traffic_lights: false}
demand:
  route_files: [attack_street/follower_t60.rou.xml, attack_street/left_lane_flow.rou.xml]
  additional_files: [attack_street/drivers.add.xml]
victim:
  route: [A1B1, B1C1, C1D1, D1E1]
  lane: 0
  depart: 60.0          # the left lane fills for 60 s first
  depart_pos: 60.0
  depart_speed: 10.0
  desired_speed: 12.0
adversary:
  lane_offset: 0        # the victim's leader
  gap: 20.0
  speed: 11.5           # the script's speed at its start (it would jump there in one step)
  behaviour: waypoints  # in the victim's frame: 10 m/s +/- 1.5 m/s (period 8 s), in its lane
  waypoints: [[20.00, 0], [25.73, 0], [31.35, 0], [36.76, 0], [41.91, 0], [46.76, 0], [51.35, 0], [55.73, 0], [60.00, 0], [64.27, 0], [68.65, 0], [73.24, 0], [78.09, 0], [83.24, 0], [88.65, 0], [94.27, 0], [100.00, 0], [105.73, 0], [111.35, 0], [116.76, 0], [121.91, 0], [126.76, 0], [131.35, 0], [135.73, 0], [140.00, 0], [144.27, 0], [148.65, 0], [153.24, 0], [158.09, 0], [163.24, 0], [168.65, 0], [174.27, 0], [180.00, 0], [185.73, 0], [191.35, 0]]
  follow_leader: false
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: phantom_stop
  decel: 6.0
