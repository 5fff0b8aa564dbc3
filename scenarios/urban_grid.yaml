# The default scene: a generated urban grid with traffic lights and 2-lane streets.
name: urban_grid
seed: 1
duration: 60.0        # s recorded after the victim's insertion
step_length: 0.1      # s
network:
  grid: {x_blocks: 5, y_blocks: 3, lanes: 2, block_length: 200.0, traffic_lights: true, speed: 13.89}
demand:
  random_trips: {period: 1.5, end: 3600.0, fringe_factor: 5.0, min_distance: 300.0}
victim:
  # east along row 1, then clockwise laps (right turns only) through rows 0-1, then east out
  # of the grid: 5 km, long enough for a 300 s episode
  route: [A1B1, B1C1, C1D1, D1E1, E1E0, E0D0, D0C0, C0B0, B0A0, A0A1,
          A1B1, B1C1, C1D1, D1E1, E1E0, E0D0, D0C0, C0B0, B0A0, A0A1,
          A1B1, B1C1, C1D1, D1E1, E1F1]
  depart: 60.0        # traffic warms up for 60 s first
  lane: 0
  depart_pos: 20.0
  depart_speed: 8.0
  desired_speed: 12.0
adversary:
  lane_offset: 1      # the lane to the victim's left
  gap: 15.0           # m ahead, centre to centre
  speed: 8.0
  behaviour: nominal  # SUMO drives it (attack none)
predictor: {name: cv}
attack: {type: none}
output: {dir: runs, record: true}
