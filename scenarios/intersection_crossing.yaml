# Phantom crossing at an unsignalised junction: the victim (12 m/s) drives east through
# junction B1; the adversary comes from the south on the crossing street at 8 m/s and
# brakes late and firmly (4 m/s^2) to a stop 7 m before the junction as the victim arrives.
# The attack perturbs the adversary's braking (within 1 m of it, inside the SUMO data's
# kinematic bands) so that the victim's predictor sees it going on into the junction, across
# the victim's lane (target phantom_cut_in in the victim's path frame): the victim brakes
# for a crossing that does not happen (`predicted`, docs/planner.md).
# Paired study: python -m sim.run scenarios/intersection_crossing.yaml --pair
name: intersection_crossing
seed: 1
begin: 60.0          # traffic warms up first
duration: 16.0
network:
  grid: {x_blocks: 3, y_blocks: 2, lanes: 2, block_length: 200.0, traffic_lights: false}
demand:
  random_trips: {period: 8.0, end: 600.0, min_distance: 300.0}
victim:
  route: [A1B1, B1C1]
  lane: 0
  depart_pos: 20.0
  depart_speed: 12.0
  desired_speed: 12.0
adversary:
  route: [B0B1, B1B2]   # its own route: north across the victim's
  lane: 0
  depart_pos: 140.0
  depart: 68.5        # s of simulation time: it brakes as the victim is 30 m before the junction
  speed: 8.0
  behaviour: waypoints
  waypoint_frame: route # s along its route from where it departs, d left of its lane
  # 8 m/s for 3 s, then 4 m/s^2 to a stop 32 m on (late and firm), and it waits there
  waypoints: [[0, 0], [4, 0], [8, 0], [12, 0], [16, 0], [20, 0], [24, 0], [27.5, 0], [30, 0], [31.5, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0], [32, 0]]
  follow_leader: false
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: phantom_cut_in
  ahead: 10.0
