<?xml version="1.0" encoding="UTF-8"?>
<!-- Drivers of the attack scenes' street traffic around the victim.
     follower_driver: a human-like driver that acts once per second (actionStepLength 1 s,
     a driver's reaction time) at a 1 s headway.
     leader_driver: up to 13 m/s, dawdling (sigma 0.5), so that the victim follows a car
     whose next speed its predictor has to guess. -->
<additional>
    <vType id="follower_driver" vClass="passenger" length="4.5" width="1.8" accel="2.6"
           decel="4.5" emergencyDecel="9.0" tau="1.0" sigma="0.3" actionStepLength="1.0"/>
    <vType id="leader_driver" vClass="passenger" length="4.5" width="1.8" accel="2.0"
           decel="4.5" emergencyDecel="9.0" tau="1.0" sigma="0.5" maxSpeed="13.0"/>
</additional>
