# Phantom cut-in on a real motorway (SUMO's A10 interchange near Berlin, EPL-2.0 / OSM ODbL;
# see a10kw/README.md) with its own demand of cars and trucks: the victim (22 m/s, wishing
# for 25) overtakes a slower car (18 m/s, 25 m ahead in the lane to its left) on a
# three-lane carriageway, closing on a dawdling leader 40 m ahead in its own lane. The attack perturbs the slow car's driven path, within 1 m of its
# lane-keeping path and inside the SUMO data's kinematic bands, so that the victim's
# predictor sees it drifting into the victim's lane as the victim draws alongside: the
# victim brakes for nothing (planner rules `intruder` and `predicted`, docs/planner.md).
# A scene this project did not draw, at motorway speed (the predictor was trained on urban
# SUMO traffic at up to 14 m/s).
# Paired study: python -m sim.run scenarios/a10_phantom_cut_in.yaml --pair
name: a10_phantom_cut_in
seed: 1
duration: 15.0
network:
  net_file: a10kw/osm.net.xml.gz
demand:
  route_files: [a10kw/osm.passenger.rou.xml.gz, a10kw/osm.truck.rou.xml.gz,
                a10kw/osm.passenger_mw.rou.xml.gz, a10kw/osm.truck_mw.rou.xml.gz,
                a10kw/osm.passenger_mwb.rou.xml.gz, a10kw/osm.truck_mwb.rou.xml.gz,
                a10kw/attack_leader.rou.xml]   # ours: a dawdling leader 40 m ahead
victim:
  # the motorway through the interchange (the route of the demand's veh_mw681)
  route: ["290296351", "240042212", "151495040", "264308374", "399250313", "264308373"]
  depart: 300.0         # after 5 minutes of the demand
  lane: 0
  depart_pos: 200.0
  depart_speed: 22.0
  desired_speed: 25.0
adversary:
  lane_offset: 1        # the lane to the victim's left
  gap: 25.0             # m ahead, centre to centre
  speed: 18.0
  behaviour: cut_in
  cut_in: {speed: 18.0, keep_lane: true}   # its nominal: keeps its lane at 18 m/s
  follow_leader: false  # the attack needs the script's own timing
  wait_for_gap: 30.0    # the motorway is busy: insert both when the places are free
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: phantom_cut_in
