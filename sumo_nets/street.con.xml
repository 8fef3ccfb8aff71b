<?xml version="1.0" encoding="UTF-8"?>
<!-- The marked crosswalk: a zebra crossing (priority="true") over the three
     vehicle lanes of s0 at the junction "cw". Its width is rewritten from the
     scenario's street.crosswalk_width_m; 4 m here is the default. -->
<connections>
    <crossing node="cw" edges="s0" priority="true" width="4.0"/>
</connections>
