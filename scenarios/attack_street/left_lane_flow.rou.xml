<?xml version="1.0" encoding="UTF-8"?>
<!-- Busy left lane on the attack scenes' street (A1B1 ... D1E1): 600 cars an hour from the
     start, dawdling drivers up to 11 m/s (street_driver of drivers.add.xml). -->
<routes>
    <route id="street" edges="A1B1 B1C1 C1D1 D1E1"/>
    <flow id="left" type="street_driver" route="street" begin="0" end="600"
          vehsPerHour="600" departLane="1" departPos="base" departSpeed="max"/>
</routes>
