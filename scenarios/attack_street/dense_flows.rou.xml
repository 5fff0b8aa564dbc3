<?xml version="1.0" encoding="UTF-8"?>
<!-- Dense traffic on the attack scenes' street (A1B1 ... D1E1, both lanes): 600 cars an
     hour per lane from the start, dawdling drivers up to 11 m/s (street_driver of
     drivers.add.xml), so that the victim follows cars and cars follow it; the left lane
     half a headway (3 s) behind the right one. -->
<routes>
    <route id="street" edges="A1B1 B1C1 C1D1 D1E1"/>
    <flow id="lane0" type="street_driver" route="street" begin="0" end="600"
          vehsPerHour="600" departLane="0" departPos="base" departSpeed="max"/>
    <flow id="lane1" type="street_driver" route="street" begin="3" end="600"
          vehsPerHour="600" departLane="1" departPos="base" departSpeed="max"/>
</routes>
