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
  # 3.0 km through the district (the last 13 edges: SUMO's shortest path on from "136"),
  # long enough for a 300 s episode
  route: ["78[0]", 56a, 56b, 77bc, 77cd, 53cd, "53[0]", "53[1][0]", "79", "68", "11", "84", "180",
          "136", "135", "181", "18", "69", "161", "122", 1b, "1", "204a[0]", "204b[0]",
          "204[1][0]", "125", "114"]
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
