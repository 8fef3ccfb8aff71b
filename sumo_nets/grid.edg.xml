<?xml version="1.0" encoding="UTF-8"?>
<!-- Roads of the grid (grid.nod.xml), one edge per direction. Lanes from the
     right kerb outward, on the right of the road's centre line:
       0  sidewalk       2.0 m  pedestrians only (as on the street)
       1  parking lane   2.5 m  custom1 only (the parked-car class), so SUMO
                                never routes or changes the ego into it
       2  travel lane    3.2 m  passenger (a common urban lane width)
     Speed limit 50 km/h = 13.89 m/s (a usual urban limit; the street's is 30).
     The road j10-j11 bulges 15 m east (a half sine over 100 m): the curve. -->
<edges>
    <edge id="j00-j10" from="j00" to="j10" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j10-j00" from="j10" to="j00" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j00-j01" from="j00" to="j01" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j01-j00" from="j01" to="j00" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j01-j11" from="j01" to="j11" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j11-j01" from="j11" to="j01" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j01-j02" from="j01" to="j02" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j02-j01" from="j02" to="j01" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j02-j12" from="j02" to="j12" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j12-j02" from="j12" to="j02" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j10-j20" from="j10" to="j20" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j20-j10" from="j20" to="j10" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j10-j11" from="j10" to="j11" priority="2" numLanes="3" speed="13.89" spreadType="right" shape="100.00,0.00 105.74,12.50 110.61,25.00 113.86,37.50 115.00,50.00 113.86,62.50 110.61,75.00 105.74,87.50 100.00,100.00">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j11-j10" from="j11" to="j10" priority="2" numLanes="3" speed="13.89" spreadType="right" shape="100.00,100.00 105.74,87.50 110.61,75.00 113.86,62.50 115.00,50.00 113.86,37.50 110.61,25.00 105.74,12.50 100.00,0.00">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j11-j21" from="j11" to="j21" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j21-j11" from="j21" to="j11" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j11-j12" from="j11" to="j12" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j12-j11" from="j12" to="j11" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j12-j22" from="j12" to="j22" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j22-j12" from="j22" to="j12" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j20-j21" from="j20" to="j21" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j21-j20" from="j21" to="j20" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j21-j22" from="j21" to="j22" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
    <edge id="j22-j21" from="j22" to="j21" priority="2" numLanes="3" speed="13.89" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="2.5"/>
        <lane index="2" allow="passenger" width="3.2"/>
    </edge>
</edges>
