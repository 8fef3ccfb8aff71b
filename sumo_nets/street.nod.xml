<?xml version="1.0" encoding="UTF-8"?>
<!-- The paper's street (Koc et al., sec. IV): 96 m long, straight, west to east.
     "cw" is the crosswalk junction; its x is rewritten by pedrisk_sumo.sumo.net
     from the scenario's street.crosswalk_s_m (the crosswalk position is a
     scenario parameter), so the value here is only the default. -->
<nodes>
    <node id="start" x="0.0" y="0.0" type="priority"/>
    <node id="cw" x="64.0" y="0.0" type="priority"/>
    <node id="end" x="96.0" y="0.0" type="priority"/>
</nodes>
