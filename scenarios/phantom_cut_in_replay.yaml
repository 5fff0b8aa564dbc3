# The phantom cut-in of phantom_cut_in.yaml (without background traffic), attacked the
# paper's way: design offline, execute online (attack.mode replay). A nominal design run
# captures the victim's predictor input at the tick 4 s after the adversary's start; TA4TP
# (K = 100) crafts the adversary's whole observed window of P states against it; the episode
# runs again with the same seed, the adversary driving nominal + Delta over the window.
# episode.json reports J as designed and J as the victim saw it at that tick.
# Paired study (nominal, ta4tp): python -m sim.run scenarios/phantom_cut_in_replay.yaml --pair
name: phantom_cut_in_replay
seed: 1
duration: 12.0
network:
  grid: {x_blocks: 4, y_blocks: 2, lanes: 2, block_length: 750.0, traffic_lights: false}
demand:
  route_files: [attack_street/street_t0.rou.xml]
  additional_files: [attack_street/drivers.add.xml]
victim:
  route: [A1B1, B1C1, C1D1, D1E1]
  lane: 0
  depart_pos: 60.0
  depart_speed: 12.0
  desired_speed: 12.0
adversary:
  lane_offset: 1
  gap: 22.0
  speed: 8.0
  behaviour: cut_in
  cut_in: {speed: 8.0, keep_lane: true}
  follow_leader: false
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  mode: replay
  time: 4.0
  target: phantom_cut_in
