<?xml version="1.0" encoding="UTF-8"?>
<!-- Town05-like grid: cXrY = column X, row Y; mid_* = mid-block crossing nodes. -->
<nodes>
    <node id="c0r0" x="0" y="0" type="priority"/>
    <node id="c0r1" x="0" y="170" type="priority"/>
    <node id="c0r2" x="0" y="350" type="traffic_light"/>
    <node id="c0r3" x="0" y="520" type="priority"/>
    <node id="c0r4" x="0" y="700" type="priority"/>
    <node id="c1r0" x="180" y="0" type="traffic_light"/>
    <node id="c1r1" x="180" y="170" type="traffic_light"/>
    <node id="c1r2" x="180" y="350" type="traffic_light"/>
    <node id="c1r3" x="180" y="520" type="traffic_light"/>
    <node id="c1r4" x="180" y="700" type="traffic_light"/>
    <node id="c2r0" x="350" y="0" type="priority"/>
    <node id="c2r1" x="350" y="170" type="priority"/>
    <node id="c2r2" x="350" y="350" type="traffic_light"/>
    <node id="c2r3" x="350" y="520" type="priority"/>
    <node id="c2r4" x="350" y="700" type="priority"/>
    <node id="c3r0" x="530" y="0" type="priority"/>
    <node id="c3r1" x="530" y="170" type="priority"/>
    <node id="c3r2" x="530" y="350" type="traffic_light"/>
    <node id="c3r3" x="530" y="520" type="priority"/>
    <node id="c3r4" x="530" y="700" type="priority"/>
    <node id="c4r0" x="700" y="0" type="traffic_light"/>
    <node id="c4r1" x="700" y="170" type="traffic_light"/>
    <node id="c4r2" x="700" y="350" type="traffic_light"/>
    <node id="c4r3" x="700" y="520" type="traffic_light"/>
    <node id="c4r4" x="700" y="700" type="traffic_light"/>
    <node id="c5r0" x="880" y="0" type="priority"/>
    <node id="c5r1" x="880" y="170" type="priority"/>
    <node id="c5r2" x="880" y="350" type="traffic_light"/>
    <node id="c5r3" x="880" y="520" type="priority"/>
    <node id="c5r4" x="880" y="700" type="priority"/>
    <node id="mid_r1_a" x="90" y="170" type="priority"/>
    <node id="mid_r2_b" x="440" y="350" type="priority"/>
    <node id="mid_r3_d" x="790" y="520" type="priority"/>
    <node id="mid_c0_e" x="0" y="610" type="priority"/>
    <node id="mid_c3_c" x="530" y="610" type="priority"/>
</nodes>
