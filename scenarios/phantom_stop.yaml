# Phantom stop in dense traffic: the victim (desired 12 m/s) follows the adversary, which
# drives at 10 m/s 20 m ahead of it in its lane, with a follower 25 m behind the victim and
# one random trip a second around them (warmed up for 120 s). The attack perturbs the
# adversary's driven path (within 1 m of its steady lane keeping, inside the SUMO data's
# kinematic bands) so that the victim's predictor sees it braking at 6 m/s^2: the victim
# brakes for a stop that does not happen (`predicted`, docs/planner.md), exposing it to
# its follower.
# Paired study: python -m sim.run scenarios/phantom_stop.yaml --pair
name: phantom_stop
seed: 1
begin: 120.0
duration: 15.0
network:
  grid: {x_blocks: 4, y_blocks: 2, lanes: 2, block_length: 750.0, traffic_lights: false}
demand:
  route_files: [attack_street/street_t120.rou.xml]
  additional_files: [attack_street/drivers.add.xml]
  random_trips: {period: 1.0, end: 600.0, min_distance: 600.0}
victim:
  route: [A1B1, B1C1, C1D1, D1E1]
  lane: 0
  depart_pos: 60.0
  depart_speed: 10.0
  desired_speed: 12.0
adversary:
  lane_offset: 0        # the victim's leader
  gap: 20.0
  speed: 10.0
  behaviour: cut_in
  cut_in: {speed: 10.0, keep_lane: true}
  follow_leader: false
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: phantom_stop
  decel: 6.0
