# Phantom cut-in on a real Berlin street (Dörpfeldstraße, Adlershof; DLR's SUMO scenario,
# EPL-2.0, see doerpfeldstr/README.md) with its own demand: cars and bicycles counted on the
# street, trams, cars stopping in the lane to park. Both cars are the demand's own: the
# victim takes over car 186 at 50769 s (14:06:09), the adversary is car 173 ahead of it in
# the lane to its left, recorded: SUMO drives it once (the design run, same seed), and the
# episode drives it along that path, which the attack perturbs within 1 m, inside the SUMO
# data's kinematic bands and its lane. SUMO's path brakes it from 12.8 m/s to a stop 9 s in,
# behind a car waiting inside the junction ahead: the attack's sets shrink to its position.
# Pair found by: python -m sim.find_pairs scenarios/doerpfeldstr_phantom_cut_in.yaml
# Paired study: python -m sim.run scenarios/doerpfeldstr_phantom_cut_in.yaml --pair
name: doerpfeldstr_phantom_cut_in
seed: 1
duration: 15.0
begin: 50300.0
network:
  net_file: doerpfeldstr/net.net.xml.gz
demand:
  route_files: [doerpfeldstr/samplertrips.rou.xml.gz, doerpfeldstr/samplertrips_bike.rou.xml.gz,
                doerpfeldstr/parking_heavy.rou.xml, doerpfeldstr/parking_vehicle.rou.xml,
                doerpfeldstr/pt_lines.rou.xml]
  additional_files: [doerpfeldstr/vtypes.add.xml, doerpfeldstr/stops.add.xml,
                     doerpfeldstr/tram_tls.add.xml]
victim:
  vehicle: "186"
  depart: 50769.0
  desired_speed: 13.9   # the street's 50 km/h
adversary:
  vehicle: "173"
  behaviour: recorded
predictor: {name: grip-sumo-6-6}
attack:
  type: ta4tp
  target: phantom_cut_in
