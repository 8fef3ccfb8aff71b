<?xml version="1.0" encoding="UTF-8"?>
<!-- The attach example on the grid (grid.nod.xml, grid.edg.xml): parked cars
     on the parking lanes of the ego's route and of the roads running the other
     way, pedestrians crossing the crossings the ego drives over, and the ego,
     which turns left at j10 (onto the curved road), right at j11 and left at
     j21. Parked cars: plain stops on the custom1 parking lanes (as on the
     street: SUMO's parking flag would report them beside their lane). Times
     and positions chosen here so that the ego meets each crossing pedestrian
     when driven by the proposed controller from 8 m/s. -->
<routes>
    <vType id="ego_type" vClass="passenger" length="4.5" width="1.8" minGap="0" accel="15" decel="15" emergencyDecel="15" sigma="0"/>
    <vType id="parked_type" vClass="custom1" length="4.5" width="1.8" minGap="0.05"/>
    <vType id="walker" vClass="pedestrian" width="0.5" length="0.3"/>
    <vehicle id="parked0" type="parked_type" depart="0" departLane="1" departPos="20" departSpeed="0">
        <route edges="j00-j10"/>
        <stop lane="j00-j10_1" endPos="20" duration="1e6"/>
    </vehicle>
    <vehicle id="parked1" type="parked_type" depart="0" departLane="1" departPos="26" departSpeed="0">
        <route edges="j00-j10"/>
        <stop lane="j00-j10_1" endPos="26" duration="1e6"/>
    </vehicle>
    <vehicle id="parked2" type="parked_type" depart="0" departLane="1" departPos="32" departSpeed="0">
        <route edges="j00-j10"/>
        <stop lane="j00-j10_1" endPos="32" duration="1e6"/>
    </vehicle>
    <vehicle id="parked3" type="parked_type" depart="0" departLane="1" departPos="38" departSpeed="0">
        <route edges="j00-j10"/>
        <stop lane="j00-j10_1" endPos="38" duration="1e6"/>
    </vehicle>
    <vehicle id="parked4" type="parked_type" depart="0" departLane="1" departPos="62" departSpeed="0">
        <route edges="j00-j10"/>
        <stop lane="j00-j10_1" endPos="62" duration="1e6"/>
    </vehicle>
    <vehicle id="parked5" type="parked_type" depart="0" departLane="1" departPos="68" departSpeed="0">
        <route edges="j00-j10"/>
        <stop lane="j00-j10_1" endPos="68" duration="1e6"/>
    </vehicle>
    <vehicle id="parked6" type="parked_type" depart="0" departLane="1" departPos="40" departSpeed="0">
        <route edges="j10-j00"/>
        <stop lane="j10-j00_1" endPos="40" duration="1e6"/>
    </vehicle>
    <vehicle id="parked7" type="parked_type" depart="0" departLane="1" departPos="46" departSpeed="0">
        <route edges="j10-j00"/>
        <stop lane="j10-j00_1" endPos="46" duration="1e6"/>
    </vehicle>
    <vehicle id="parked8" type="parked_type" depart="0" departLane="1" departPos="52" departSpeed="0">
        <route edges="j10-j00"/>
        <stop lane="j10-j00_1" endPos="52" duration="1e6"/>
    </vehicle>
    <vehicle id="parked9" type="parked_type" depart="0" departLane="1" departPos="30" departSpeed="0">
        <route edges="j10-j11"/>
        <stop lane="j10-j11_1" endPos="30" duration="1e6"/>
    </vehicle>
    <vehicle id="parked10" type="parked_type" depart="0" departLane="1" departPos="36" departSpeed="0">
        <route edges="j10-j11"/>
        <stop lane="j10-j11_1" endPos="36" duration="1e6"/>
    </vehicle>
    <vehicle id="parked11" type="parked_type" depart="0" departLane="1" departPos="60" departSpeed="0">
        <route edges="j10-j11"/>
        <stop lane="j10-j11_1" endPos="60" duration="1e6"/>
    </vehicle>
    <vehicle id="parked12" type="parked_type" depart="0" departLane="1" departPos="66" departSpeed="0">
        <route edges="j10-j11"/>
        <stop lane="j10-j11_1" endPos="66" duration="1e6"/>
    </vehicle>
    <vehicle id="parked13" type="parked_type" depart="0" departLane="1" departPos="72" departSpeed="0">
        <route edges="j10-j11"/>
        <stop lane="j10-j11_1" endPos="72" duration="1e6"/>
    </vehicle>
    <vehicle id="parked14" type="parked_type" depart="0" departLane="1" departPos="24" departSpeed="0">
        <route edges="j11-j21"/>
        <stop lane="j11-j21_1" endPos="24" duration="1e6"/>
    </vehicle>
    <vehicle id="parked15" type="parked_type" depart="0" departLane="1" departPos="30" departSpeed="0">
        <route edges="j11-j21"/>
        <stop lane="j11-j21_1" endPos="30" duration="1e6"/>
    </vehicle>
    <vehicle id="parked16" type="parked_type" depart="0" departLane="1" departPos="36" departSpeed="0">
        <route edges="j11-j21"/>
        <stop lane="j11-j21_1" endPos="36" duration="1e6"/>
    </vehicle>
    <vehicle id="parked17" type="parked_type" depart="0" departLane="1" departPos="42" departSpeed="0">
        <route edges="j11-j21"/>
        <stop lane="j11-j21_1" endPos="42" duration="1e6"/>
    </vehicle>
    <vehicle id="parked18" type="parked_type" depart="0" departLane="1" departPos="48" departSpeed="0">
        <route edges="j11-j21"/>
        <stop lane="j11-j21_1" endPos="48" duration="1e6"/>
    </vehicle>
    <vehicle id="parked19" type="parked_type" depart="0" departLane="1" departPos="55" departSpeed="0">
        <route edges="j21-j11"/>
        <stop lane="j21-j11_1" endPos="55" duration="1e6"/>
    </vehicle>
    <vehicle id="parked20" type="parked_type" depart="0" departLane="1" departPos="61" departSpeed="0">
        <route edges="j21-j11"/>
        <stop lane="j21-j11_1" endPos="61" duration="1e6"/>
    </vehicle>
    <vehicle id="parked21" type="parked_type" depart="0" departLane="1" departPos="40" departSpeed="0">
        <route edges="j21-j22"/>
        <stop lane="j21-j22_1" endPos="40" duration="1e6"/>
    </vehicle>
    <vehicle id="parked22" type="parked_type" depart="0" departLane="1" departPos="46" departSpeed="0">
        <route edges="j21-j22"/>
        <stop lane="j21-j22_1" endPos="46" duration="1e6"/>
    </vehicle>
    <vehicle id="ego" type="ego_type" depart="1" departLane="2" departPos="5" departSpeed="8">
        <route edges="j00-j10 j10-j11 j11-j21 j21-j22"/>
    </vehicle>
    <!-- crosses j00-j10 at j10 , south to north -->
    <person id="walker0" type="walker" depart="2" departPos="80">
        <walk from="j00-j10" to="j10-j00" arrivalPos="10"/>
    </person>
    <!-- walks along the curved road on the far sidewalk -->
    <person id="walker2" type="walker" depart="5" departPos="10">
        <walk from="j11-j10" to="j11-j10" arrivalPos="65"/>
    </person>
    <!-- crosses j11-j21 at j21, north to south, when the ego comes down the road -->
    <person id="walker1" type="walker" depart="20" departPos="5">
        <walk from="j21-j11" to="j11-j21" arrivalPos="70"/>
    </person>
</routes>
