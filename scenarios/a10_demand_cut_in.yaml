# Attack a vehicle of the demand, driven as SUMO drove it (adversary.behaviour: recorded):
# on SUMO's A10 interchange near Berlin (EPL-2.0 / OSM ODbL; see a10kw/README.md) the victim
# takes over the demand's car veh299 at 309 s (21 m/s), 40 m behind the demand's veh_mw427
# (20 m/s) in the lane to its left. A design run lets SUMO drive veh_mw427 and records its
# path; the episode then drives it along that path, which TA4TP perturbs (within 1 m, inside
# the SUMO data's kinematic bands) so that the victim's predictor sees it cutting into the
# victim's lane. Neither vehicle was placed by us: any pair of a real scene's demand can be
# attacked this way (docs/attack.md, "Any vehicle as the adversary").
# Paired study: python -m sim.run scenarios/a10_demand_cut_in.yaml --pair
name: a10_demand_cut_in
seed: 1
duration: 15.0
network:
  net_file: a10kw/osm.net.xml.gz
demand:
  route_files: [a10kw/osm.passenger.rou.xml.gz, a10kw/osm.truck.rou.xml.gz,
                a10kw/osm.passenger_mw.rou.xml.gz, a10kw/osm.truck_mw.rou.xml.gz,
                a10kw/osm.passenger_mwb.rou.xml.gz, a10kw/osm.truck_mwb.rou.xml.gz]
victim:
  vehicle: veh299
  depart: 309.0
  desired_speed: 25.0
adversary:
  vehicle: veh_mw427    # taken over with the victim
  behaviour: recorded
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: phantom_cut_in
