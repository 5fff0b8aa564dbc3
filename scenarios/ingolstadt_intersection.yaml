# A real signalised intersection with its own mixed demand (SUMO's Ingolstadt research
# intersection, EPL-2.0; see ingolstadt_fkk/README.md): the victim comes from the west,
# through the lane shift at gneJ30 and the signal at gneJ21, and leaves east; a SUMO-driven
# adversary starts 15 m ahead in the lane to its left.
name: ingolstadt_intersection
seed: 1
duration: 40.0
network:
  net_file: ingolstadt_fkk/ingolstadt.net.xml.gz
demand:
  route_files: [ingolstadt_fkk/fkk_in.rou.xml]
victim:
  route: ["737320747#3", "737320747#4", "737320747#4.146", "28639688#1", "28639688#2",
          "28639688#3", "116687469#0", "248012815", "726514449"]
  depart: 60.0
  lane: 2             # lanes 0 and 1 are the sidewalk and the bike lane
  depart_pos: 10.0
  depart_speed: 8.0
  desired_speed: 12.0
adversary:
  lane_offset: 1
  gap: 15.0
  speed: 8.0
  wait_for_gap: 30.0
predictor: {name: cv}
attack: {type: none}
