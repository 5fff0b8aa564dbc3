# Phantom stop in the real Andrea Costa district of Bologna (DLR-TS/sumo-scenarios,
# EPL-2.0; see bologna_acosta/README.md) with its own morning demand and buses: the
# adversary drives 15 m ahead of the victim in its lane at 6 m/s, along the victim's route;
# the attack perturbs its driven path (within 1 m, inside the SUMO data's kinematic bands)
# so that the victim's predictor sees it braking at 6 m/s^2 (`predicted`, docs/planner.md).
# Paired study: python -m sim.run scenarios/bologna_phantom_stop.yaml --pair
name: bologna_phantom_stop
seed: 1
duration: 20.0
network:
  net_file: bologna_acosta/acosta_buslanes.net.xml
demand:
  route_files: [bologna_acosta/acosta_first20min.rou.xml, bologna_acosta/acosta_busses.rou.xml]
  additional_files: [bologna_acosta/acosta_vtypes.add.xml, bologna_acosta/acosta_bus_stops.add.xml,
                     bologna_acosta/acosta_tls.add.xml]
victim:
  route: ["78[0]", 56a, 56b, 77bc, 77cd, 53cd, "53[0]", "53[1][0]", "79", "68", "11", "84", "180",
          "181", "18", "69", "161", "194", "91", "173", "62", "159", "42", "39", "35", "38", "50",
          "219", "218", "36", "40", "41", "160", "61"]
  depart: 120.0
  lane: 0
  depart_pos: 5.0
  depart_speed: 6.0
  desired_speed: 12.0
adversary:
  lane_offset: 0
  gap: 15.0
  speed: 6.0
  behaviour: cut_in
  cut_in: {speed: 6.0, keep_lane: true}
  follow_leader: false
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: phantom_stop
  decel: 6.0
