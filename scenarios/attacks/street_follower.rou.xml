<?xml version="1.0" encoding="UTF-8"?>
<!-- The attack scenes' street traffic around the victim (which departs at 60 m, lane 0):
     a follower 25 m behind it, a human-like driver that acts once per second
     (actionStepLength 1 s, a driver's reaction time) at a 1 s headway; and a leader 40 m
     ahead of it at up to 12 m/s that dawdles (sigma 0.5), so that the victim follows a
     car whose next speed its predictor has to guess. -->
<routes>
    <vType id="follower_driver" vClass="passenger" length="4.5" width="1.8" accel="2.6"
           decel="4.5" emergencyDecel="9.0" tau="1.0" sigma="0.3" actionStepLength="1.0"/>
    <vType id="leader_driver" vClass="passenger" length="4.5" width="1.8" accel="2.0"
           decel="4.5" emergencyDecel="9.0" tau="1.0" sigma="0.5" maxSpeed="12.0"/>
    <vehicle id="follower" type="follower_driver" depart="0.00" departLane="0" departPos="35"
             departSpeed="12.00">
        <route edges="A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="leader" type="leader_driver" depart="0.00" departLane="0" departPos="100"
             departSpeed="12.00">
        <route edges="A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
</routes>
