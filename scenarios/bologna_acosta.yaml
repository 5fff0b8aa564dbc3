# The real Andrea Costa district of Bologna (DLR-TS/sumo-scenarios, EPL-2.0; see
# bologna_acosta/README.md). Demand: the first 20 minutes of the original morning peak.
name: bologna_acosta
seed: 1
duration: 60.0
step_length: 0.1
network:
  net_file: bologna_acosta/acosta_buslanes.net.xml
demand:
  route_files: [bologna_acosta/acosta_first20min.rou.xml, bologna_acosta/acosta_busses.rou.xml]
  additional_files: [bologna_acosta/acosta_vtypes.add.xml, bologna_acosta/acosta_bus_stops.add.xml,
                     bologna_acosta/acosta_tls.add.xml]
victim:
  # 3.7 km through the district (from "181" on: SUMO's longest shortest path without a
  # turnaround), long enough for a 300 s episode
  route: ["78[0]", 56a, 56b, 77bc, 77cd, 53cd, "53[0]", "53[1][0]", "79", "68", "11", "84", "180",
          "181", "18", "69", "161", "194", "91", "173", "62", "159", "42", "39", "35", "38", "50",
          "219", "218", "36", "40", "41", "160", "61"]
  depart: 120.0
  lane: 0
  depart_pos: 5.0
  depart_speed: 5.0
  desired_speed: 12.0
adversary:
  lane_offset: 0      # same lane
  gap: 15.0           # m ahead: the victim's leader
  speed: 5.0
  behaviour: nominal
predictor: {name: cv}
attack: {type: none}
