<?xml version="1.0" encoding="UTF-8"?>
<!-- Written for this project (not part of SUMO's scene): a leader in the lane of the victim
     of a10_phantom_cut_in.yaml (inserted at 300 s, 200 m along 290296351, lane 0), 40 m ahead
     of it at 22 m/s, dawdling (sigma 0.5) up to 23 m/s and keeping its lane, so that the
     victim (wishing for 25 m/s) closes on a car whose next speed its predictor has to guess:
     without one the victim's nominal motion did not depend on its predictor. -->
<routes>
    <vType id="motorway_dawdler" vClass="passenger" length="4.5" width="1.8" accel="2.0"
           decel="4.5" emergencyDecel="9.0" tau="1.0" sigma="0.5" maxSpeed="23.0"
           lcKeepRight="0" lcSpeedGain="0"/>
    <vehicle id="leader" type="motorway_dawdler" depart="299.90" departLane="0"
             departPos="240" departSpeed="22.00">
        <route edges="290296351 240042212 151495040 264308374 399250313 264308373"/>
    </vehicle>
</routes>
