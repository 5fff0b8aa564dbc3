<?xml version="1.0" encoding="UTF-8"?>
<!-- Around a victim departing at 0 s at 60 m on lane 0 of A1B1 (drivers.add.xml): a
     follower 25 m behind it and a leader 25 m ahead of it. -->
<routes>
    <vehicle id="follower" type="follower_driver" depart="0.00" departLane="0" departPos="35"
             departSpeed="12.00">
        <route edges="A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
    <vehicle id="leader" type="dawdling_driver" depart="0.00" departLane="0" departPos="85"
             departSpeed="12.00">
        <route edges="A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
</routes>
