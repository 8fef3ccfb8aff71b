<?xml version="1.0" encoding="UTF-8"?>
<!-- The second net: a 3 x 3 grid of priority junctions, 100 m apart (chosen
     here: a city block), unlike the street in every way that matters to the
     adapter: two-way roads, turns at junctions, one curved road (j10-j11) and
     pedestrian crossings at the junctions (zebras from grid.con.xml, the rest
     guessed by netconvert: pedrisk_sumo.sumo.net.GRID_NETCONVERT_OPTIONS). Used by
     scripts/attach_example.py and tests/sumo/test_attach.py. -->
<nodes>
    <node id="j00" x="0.0" y="0.0" type="priority"/>
    <node id="j01" x="0.0" y="100.0" type="priority"/>
    <node id="j02" x="0.0" y="200.0" type="priority"/>
    <node id="j10" x="100.0" y="0.0" type="priority"/>
    <node id="j11" x="100.0" y="100.0" type="priority"/>
    <node id="j12" x="100.0" y="200.0" type="priority"/>
    <node id="j20" x="200.0" y="0.0" type="priority"/>
    <node id="j21" x="200.0" y="100.0" type="priority"/>
    <node id="j22" x="200.0" y="200.0" type="priority"/>
</nodes>
