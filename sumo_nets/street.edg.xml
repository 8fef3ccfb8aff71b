<?xml version="1.0" encoding="UTF-8"?>
<!-- One-way street, eastbound (s0, s1), split at the crosswalk junction "cw".
     Lanes from the right (south) kerb outward, all widths from the paper
     (three 3 m lanes, sec. IV) except the sidewalk (2 m, chosen here):
       0  sidewalk       2 m  pedestrians only
       1  parking lane   3 m  custom1 only (the parked-car class), so SUMO can
                              never route or change the ego into it
       2  travel lane    3 m  passenger: the ego's lane
       3  parking lane   3 m  custom1 only
     The north sidewalk is a separate pedestrian-only edge running the other
     way (n1, n0): SUMO builds walkingareas for one sidewalk lane per edge, so a
     left-hand sidewalk on a one-way street needs its own reverse edge.
     Speed limit 30 km/h = 8.333 m/s (sec. IV, B1). -->
<edges>
    <edge id="s0" from="start" to="cw" priority="2" numLanes="4" speed="8.333" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="3.0"/>
        <lane index="2" allow="passenger" width="3.0"/>
        <lane index="3" allow="custom1" width="3.0"/>
    </edge>
    <edge id="s1" from="cw" to="end" priority="2" numLanes="4" speed="8.333" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
        <lane index="1" allow="custom1" width="3.0"/>
        <lane index="2" allow="passenger" width="3.0"/>
        <lane index="3" allow="custom1" width="3.0"/>
    </edge>
    <edge id="n1" from="end" to="cw" priority="1" numLanes="1" speed="2.0" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
    </edge>
    <edge id="n0" from="cw" to="start" priority="1" numLanes="1" speed="2.0" spreadType="right">
        <lane index="0" allow="pedestrian" width="2.0"/>
    </edge>
</edges>
