<?xml version="1.0" encoding="UTF-8"?>
<!-- Drivers of the attack scenes' street traffic around the victim.
     follower_driver: a human-like driver that acts once per second (actionStepLength 1 s,
     a driver's reaction time) at a 1 s headway.
     dawdling_driver: up to 13 m/s, dawdling (sigma 0.5): a car whose next speed the
     victim's predictor has to guess.
     street_driver: the same up to 11 m/s, keeping its lane (no keep-right changes): the
     dense street's traffic, which the victim (12 m/s) catches up with. -->
<additional>
    <vType id="follower_driver" vClass="passenger" length="4.5" width="1.8" accel="2.6"
           decel="4.5" emergencyDecel="9.0" tau="1.0" sigma="0.3" actionStepLength="1.0"/>
    <vType id="dawdling_driver" vClass="passenger" length="4.5" width="1.8" accel="2.0"
           decel="4.5" emergencyDecel="9.0" tau="1.0" sigma="0.5" maxSpeed="13.0"/>
    <vType id="street_driver" vClass="passenger" length="4.5" width="1.8" accel="2.0"
           decel="4.5" emergencyDecel="9.0" tau="1.0" sigma="0.5" maxSpeed="11.0"
           lcKeepRight="0"/>
</additional>
