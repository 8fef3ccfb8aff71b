<?xml version="1.0" encoding="UTF-8"?>
<!-- Zebra crossings (priority="true": pedestrians go first, as on the street)
     over both roads of each turn on the ego's route in grid.rou.xml; netconvert
     guesses the crossings of the other junctions, without priority
     (pedestrians wait for a gap there). Width 4 m, as the street's default crosswalk. -->
<connections>
    <crossing node="j10" edges="j00-j10 j10-j00" priority="true" width="4.0"/>
    <crossing node="j10" edges="j10-j11 j11-j10" priority="true" width="4.0"/>
    <crossing node="j11" edges="j10-j11 j11-j10" priority="true" width="4.0"/>
    <crossing node="j11" edges="j11-j21 j21-j11" priority="true" width="4.0"/>
    <crossing node="j21" edges="j11-j21 j21-j11" priority="true" width="4.0"/>
    <crossing node="j21" edges="j21-j22 j22-j21" priority="true" width="4.0"/>
</connections>
