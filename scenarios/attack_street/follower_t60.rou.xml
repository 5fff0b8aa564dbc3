<?xml version="1.0" encoding="UTF-8"?>
<!-- Behind a victim departing at 60 s at 60 m on lane 0 of A1B1 (drivers.add.xml): a
     follower 25 m behind it. -->
<routes>
    <vehicle id="follower" type="follower_driver" depart="60.00" departLane="0" departPos="35"
             departSpeed="10.00">
        <route edges="A1B1 B1C1 C1D1 D1E1"/>
    </vehicle>
</routes>
