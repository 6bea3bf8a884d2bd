<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-13T12:15:00.579364+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/networks/town05/town05.nod.xml"/>
        <edge-files value="/work/main/networks/town05/town05.edg.xml"/>
        <connection-files value="/work/main/networks/town05/town05.con.xml"/>
        <type-files value="/work/main/networks/town05/town05.typ.xml"/>
    </input>

    <output>
        <output-file value="/work/main/networks/town05.net.xml"/>
        <output.original-names value="false"/>
    </output>

    <processing>
        <opposites.guess value="true"/>
    </processing>

    <tls_building>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="5"/>
    </junctions>

    <pedestrian>
        <crossings.guess value="true"/>
        <walkingareas value="true"/>
    </pedestrian>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,880.00,700.00" origBoundary="0.00,0.00,880.00,700.00" projParameter="!"/>

    <type id="arterial" priority="3" numLanes="2" speed="13.89" width="3.50" sidewalkWidth="3.00"/>
    <type id="street" priority="1" numLanes="1" speed="11.11" width="3.50" sidewalkWidth="2.00"/>

    <edge id=":c0r0_0" function="internal">
        <lane id=":c0r0_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="-1.75,5.50 -1.30,2.33 0.06,0.06 2.33,-1.30 5.50,-1.75"/>
    </edge>
    <edge id=":c0r0_1" function="internal">
        <lane id=":c0r0_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="5.50,1.75 3.86,1.98 2.69,2.69 1.98,3.86 1.75,5.50"/>
    </edge>
    <edge id=":c0r0_c0" function="crossing" crossingEdges="c0r0_c0r1 c0r1_c0r0">
        <lane id=":c0r0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,3.50 -3.50,3.50" outlineShape="3.50,5.50 -3.50,5.50 -4.98,1.50 -5.19,2.14 -5.50,5.50 -3.50,5.50 -3.50,1.50 3.50,1.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":c0r0_w0" function="walkingarea">
        <lane id=":c0r0_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="5.50,-3.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14 -5.50,5.50 -3.50,5.50 -3.25,2.75 -2.50,0.50 -1.25,-1.25 0.50,-2.50 2.75,-3.25"/>
    </edge>
    <edge id=":c0r0_w1" function="walkingarea">
        <lane id=":c0r0_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="3.50,5.50 5.50,5.50 5.50,3.50 4.89,3.56 4.39,3.72 4.00,4.00 3.72,4.39 3.56,4.89"/>
    </edge>
    <edge id=":c0r1_0" function="internal">
        <lane id=":c0r1_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="-1.75,177.50 -1.75,162.50">
            <neigh lane=":c0r1_5_0"/>
        </lane>
    </edge>
    <edge id=":c0r1_1" function="internal">
        <lane id=":c0r1_1_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="-1.75,177.50 -1.17,173.45 0.56,170.56 3.45,168.83 7.50,168.25"/>
    </edge>
    <edge id=":c0r1_2" function="internal">
        <lane id=":c0r1_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="7.50,171.75 4.98,172.11 3.19,173.19 3.00,173.50"/>
    </edge>
    <edge id=":c0r1_3" function="internal">
        <lane id=":c0r1_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="7.50,171.75 3.45,171.17 0.56,169.44 -1.17,166.55 -1.75,162.50"/>
    </edge>
    <edge id=":c0r1_6" function="internal">
        <lane id=":c0r1_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="3.00,173.50 2.11,174.98 1.75,177.50"/>
    </edge>
    <edge id=":c0r1_4" function="internal">
        <lane id=":c0r1_4_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="1.75,162.50 2.11,165.02 3.19,166.81 4.98,167.89 7.50,168.25"/>
    </edge>
    <edge id=":c0r1_5" function="internal">
        <lane id=":c0r1_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="1.75,162.50 1.75,177.50">
            <neigh lane=":c0r1_0_0"/>
        </lane>
    </edge>
    <edge id=":c0r1_c0" function="crossing" crossingEdges="c0r1_c0r2 c0r2_c0r1">
        <lane id=":c0r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,175.50 -3.50,175.50" outlineShape="3.50,177.50 -3.50,177.50 -3.50,173.50 7.50,173.50 6.28,173.61 5.28,173.94 4.50,174.50 3.94,175.28 3.61,176.28"/>
    </edge>
    <edge id=":c0r1_c1" function="crossing" crossingEdges="c0r1_mid_r1_a mid_r1_a_c0r1">
        <lane id=":c0r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="5.50,166.50 5.50,173.50" outlineShape="7.50,166.40 7.50,173.60 6.28,173.61 5.28,173.94 4.50,174.50 3.94,175.28 3.83,175.61 3.50,173.50 3.50,166.50 3.83,164.39 3.94,164.72 4.50,165.50 5.28,166.06 6.28,166.39"/>
    </edge>
    <edge id=":c0r1_c2" function="crossing" crossingEdges="c0r1_c0r0 c0r0_c0r1">
        <lane id=":c0r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,164.50 3.50,164.50" outlineShape="-3.50,162.50 3.50,162.50 7.50,166.50 7.50,164.50 5.50,162.50 3.50,162.50 7.50,166.50 -3.50,166.50"/>
    </edge>
    <edge id=":c0r1_w0" function="walkingarea">
        <lane id=":c0r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="-3.50,166.50 -3.50,162.50 -5.50,162.50 -5.50,177.50 -3.50,177.50 -3.50,173.50"/>
    </edge>
    <edge id=":c0r1_w1" function="walkingarea">
        <lane id=":c0r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.50,177.50 5.50,177.50 7.50,175.50 7.50,173.50 6.28,173.61 5.28,173.94 4.50,174.50 3.94,175.28 3.61,176.28"/>
    </edge>
    <edge id=":c0r1_w2" function="walkingarea">
        <lane id=":c0r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.50,166.50 7.50,164.50 5.50,162.50 3.50,162.50 3.61,163.72 3.94,164.72 4.50,165.50 5.28,166.06 6.28,166.39"/>
    </edge>
    <edge id=":c0r2_0" function="internal">
        <lane id=":c0r2_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="-1.75,361.50 -1.75,338.50">
            <neigh lane=":c0r2_5_0"/>
        </lane>
    </edge>
    <edge id=":c0r2_1" function="internal">
        <lane id=":c0r2_1_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="-1.75,361.50 -1.20,355.70 -0.93,355.02"/>
    </edge>
    <edge id=":c0r2_6" function="internal">
        <lane id=":c0r2_6_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="-0.93,355.02 0.44,351.56 3.17,349.08 7.00,348.25"/>
    </edge>
    <edge id=":c0r2_2" function="internal">
        <lane id=":c0r2_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="7.00,355.25 4.70,355.64 3.06,356.81 2.72,357.50"/>
    </edge>
    <edge id=":c0r2_3" function="internal">
        <lane id=":c0r2_3_0" index="0" disallow="pedestrian" speed="8.94" length="13.87" width="3.50" shape="7.00,351.75 3.17,350.92 0.44,348.44 -1.20,344.30 -1.37,342.50"/>
    </edge>
    <edge id=":c0r2_7" function="internal">
        <lane id=":c0r2_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="2.72,357.50 2.08,358.77 1.75,361.50"/>
    </edge>
    <edge id=":c0r2_8" function="internal">
        <lane id=":c0r2_8_0" index="0" disallow="pedestrian" speed="8.94" length="4.02" width="3.50" shape="-1.37,342.50 -1.75,338.50"/>
    </edge>
    <edge id=":c0r2_4" function="internal">
        <lane id=":c0r2_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="1.75,338.50 2.08,341.23 3.00,343.06"/>
    </edge>
    <edge id=":c0r2_5" function="internal">
        <lane id=":c0r2_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="1.75,338.50 1.75,361.50">
            <neigh lane=":c0r2_0_0"/>
        </lane>
    </edge>
    <edge id=":c0r2_9" function="internal">
        <lane id=":c0r2_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="3.00,343.06 3.06,343.19 4.70,344.36 7.00,344.75"/>
    </edge>
    <edge id=":c0r2_c0" function="crossing" crossingEdges="c0r2_c0r3 c0r3_c0r2">
        <lane id=":c0r2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,359.50 -3.50,359.50" outlineShape="3.50,361.50 -3.50,361.50 -3.50,357.50 5.06,357.50 4.38,358.12 3.89,359.00 3.60,360.12"/>
    </edge>
    <edge id=":c0r2_c1" function="crossing" crossingEdges="c0r2_c1r2 c1r2_c0r2">
        <lane id=":c0r2_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="5.00,343.00 5.00,357.00" outlineShape="7.00,343.00 7.00,357.00 5.93,357.13 5.06,357.50 4.38,358.12 3.89,359.00 3.83,359.22 3.00,357.00 3.00,343.00 3.83,340.78 3.89,341.00 4.38,341.88 5.06,342.50 5.93,342.88"/>
    </edge>
    <edge id=":c0r2_c2" function="crossing" crossingEdges="c0r2_c0r1 c0r1_c0r2">
        <lane id=":c0r2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,340.50 3.50,340.50" outlineShape="-3.50,338.50 3.50,338.50 3.60,339.88 3.89,341.00 4.38,341.88 5.06,342.50 -3.50,342.50"/>
    </edge>
    <edge id=":c0r2_w0" function="walkingarea">
        <lane id=":c0r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="-3.50,342.50 -3.50,338.50 -5.50,338.50 -5.50,361.50 -3.50,361.50 -3.50,357.50"/>
    </edge>
    <edge id=":c0r2_w1" function="walkingarea">
        <lane id=":c0r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="3.50,361.50 5.50,361.50 7.00,360.00 7.00,357.00 5.93,357.13 5.06,357.50 4.38,358.12 3.89,359.00 3.60,360.12"/>
    </edge>
    <edge id=":c0r2_w2" function="walkingarea">
        <lane id=":c0r2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="7.00,343.00 7.00,340.00 5.50,338.50 3.50,338.50 3.60,339.88 3.89,341.00 4.38,341.88 5.06,342.50 5.93,342.88"/>
    </edge>
    <edge id=":c0r3_0" function="internal">
        <lane id=":c0r3_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="-1.75,527.50 -1.75,512.50">
            <neigh lane=":c0r3_5_0"/>
        </lane>
    </edge>
    <edge id=":c0r3_1" function="internal">
        <lane id=":c0r3_1_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="-1.75,527.50 -1.17,523.45 0.56,520.56 3.45,518.83 7.50,518.25"/>
    </edge>
    <edge id=":c0r3_2" function="internal">
        <lane id=":c0r3_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="7.50,521.75 4.98,522.11 3.19,523.19 3.00,523.50"/>
    </edge>
    <edge id=":c0r3_3" function="internal">
        <lane id=":c0r3_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="7.50,521.75 3.45,521.17 0.56,519.44 -1.17,516.55 -1.75,512.50"/>
    </edge>
    <edge id=":c0r3_6" function="internal">
        <lane id=":c0r3_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="3.00,523.50 2.11,524.98 1.75,527.50"/>
    </edge>
    <edge id=":c0r3_4" function="internal">
        <lane id=":c0r3_4_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="1.75,512.50 2.11,515.02 3.19,516.81 4.98,517.89 7.50,518.25"/>
    </edge>
    <edge id=":c0r3_5" function="internal">
        <lane id=":c0r3_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="1.75,512.50 1.75,527.50">
            <neigh lane=":c0r3_0_0"/>
        </lane>
    </edge>
    <edge id=":c0r3_c0" function="crossing" crossingEdges="c0r3_mid_c0_e mid_c0_e_c0r3">
        <lane id=":c0r3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,525.50 -3.50,525.50" outlineShape="3.50,527.50 -3.50,527.50 -3.50,523.50 7.50,523.50 6.28,523.61 5.28,523.94 4.50,524.50 3.94,525.28 3.61,526.28"/>
    </edge>
    <edge id=":c0r3_c1" function="crossing" crossingEdges="c0r3_c1r3 c1r3_c0r3">
        <lane id=":c0r3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="5.50,516.50 5.50,523.50" outlineShape="7.50,516.50 7.50,523.50 6.28,523.61 5.28,523.94 4.50,524.50 3.94,525.28 3.83,525.61 3.50,523.50 3.50,516.50 3.83,514.39 3.94,514.72 4.50,515.50 5.28,516.06 6.28,516.39"/>
    </edge>
    <edge id=":c0r3_c2" function="crossing" crossingEdges="c0r3_c0r2 c0r2_c0r3">
        <lane id=":c0r3_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,514.50 3.50,514.50" outlineShape="-3.50,512.50 3.50,512.50 7.50,516.50 7.50,514.50 5.50,512.50 3.50,512.50 7.50,516.50 -3.50,516.50"/>
    </edge>
    <edge id=":c0r3_w0" function="walkingarea">
        <lane id=":c0r3_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="-3.50,516.50 -3.50,512.50 -5.50,512.50 -5.50,527.50 -3.50,527.50 -3.50,523.50"/>
    </edge>
    <edge id=":c0r3_w1" function="walkingarea">
        <lane id=":c0r3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="3.50,527.50 5.50,527.50 7.50,525.50 7.50,523.50 6.28,523.61 5.28,523.94 4.50,524.50 3.94,525.28 3.61,526.28"/>
    </edge>
    <edge id=":c0r3_w2" function="walkingarea">
        <lane id=":c0r3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="7.50,516.50 7.50,514.50 5.50,512.50 3.50,512.50 3.61,513.72 3.94,514.72 4.50,515.50 5.28,516.06 6.28,516.39"/>
    </edge>
    <edge id=":c0r4_0" function="internal">
        <lane id=":c0r4_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="5.50,701.75 2.33,701.30 0.06,699.94 -1.30,697.67 -1.75,694.50"/>
    </edge>
    <edge id=":c0r4_1" function="internal">
        <lane id=":c0r4_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="1.75,694.50 1.98,696.14 2.69,697.31 3.86,698.02 5.50,698.25"/>
    </edge>
    <edge id=":c0r4_c0" function="crossing" crossingEdges="c0r4_c1r4 c1r4_c0r4">
        <lane id=":c0r4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,696.50 3.50,703.50" outlineShape="5.50,696.50 5.50,703.50 1.50,704.98 2.14,705.19 5.50,705.50 5.50,703.50 1.50,703.50 1.50,696.50 3.50,694.50 3.56,695.11 3.72,695.61 4.00,696.00 4.39,696.28 4.89,696.44"/>
    </edge>
    <edge id=":c0r4_w0" function="walkingarea">
        <lane id=":c0r4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="-3.50,694.50 -5.50,694.50 -5.19,697.86 -4.28,700.61 -2.75,702.75 -0.61,704.28 2.14,705.19 5.50,705.50 5.50,703.50 2.75,703.25 0.50,702.50 -1.25,701.25 -2.50,699.50 -3.25,697.25"/>
    </edge>
    <edge id=":c0r4_w1" function="walkingarea">
        <lane id=":c0r4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="5.50,696.50 5.50,694.50 3.50,694.50 3.56,695.11 3.72,695.61 4.00,696.00 4.39,696.28 4.89,696.44"/>
    </edge>
    <edge id=":c1r0_0" function="internal">
        <lane id=":c1r0_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="174.75,7.00 174.36,4.70 173.19,3.06 172.50,2.72"/>
    </edge>
    <edge id=":c1r0_1" function="internal">
        <lane id=":c1r0_1_0" index="0" disallow="pedestrian" speed="8.94" length="13.87" width="3.50" shape="178.25,7.00 179.08,3.17 181.56,0.44 185.70,-1.20 187.50,-1.37"/>
    </edge>
    <edge id=":c1r0_6" function="internal">
        <lane id=":c1r0_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="172.50,2.72 171.23,2.08 168.50,1.75"/>
    </edge>
    <edge id=":c1r0_7" function="internal">
        <lane id=":c1r0_7_0" index="0" disallow="pedestrian" speed="8.94" length="4.02" width="3.50" shape="187.50,-1.37 191.50,-1.75"/>
    </edge>
    <edge id=":c1r0_2" function="internal">
        <lane id=":c1r0_2_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="191.50,1.75 188.77,2.08 186.94,3.00"/>
    </edge>
    <edge id=":c1r0_3" function="internal">
        <lane id=":c1r0_3_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="191.50,1.75 168.50,1.75">
            <neigh lane=":c1r0_4_0"/>
        </lane>
    </edge>
    <edge id=":c1r0_8" function="internal">
        <lane id=":c1r0_8_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="186.94,3.00 186.81,3.06 185.64,4.70 185.25,7.00"/>
    </edge>
    <edge id=":c1r0_4" function="internal">
        <lane id=":c1r0_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="168.50,-1.75 191.50,-1.75">
            <neigh lane=":c1r0_3_0"/>
        </lane>
    </edge>
    <edge id=":c1r0_5" function="internal">
        <lane id=":c1r0_5_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="168.50,-1.75 174.30,-1.20 174.98,-0.93"/>
    </edge>
    <edge id=":c1r0_9" function="internal">
        <lane id=":c1r0_9_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="174.98,-0.93 178.44,0.44 180.92,3.17 181.75,7.00"/>
    </edge>
    <edge id=":c1r0_c0" function="crossing" crossingEdges="c1r0_c1r1 c1r1_c1r0">
        <lane id=":c1r0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="187.00,5.00 173.00,5.00" outlineShape="187.10,7.00 172.90,7.00 172.88,5.93 172.50,5.06 171.88,4.38 171.00,3.89 170.78,3.83 173.00,3.00 187.00,3.00 189.22,3.83 189.00,3.89 188.12,4.38 187.50,5.06 187.12,5.93"/>
    </edge>
    <edge id=":c1r0_c1" function="crossing" crossingEdges="c1r0_c2r0 c2r0_c1r0">
        <lane id=":c1r0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="189.50,-3.50 189.50,3.50" outlineShape="191.50,-3.50 191.50,3.50 190.13,3.60 189.00,3.89 188.12,4.38 187.50,5.06 187.50,-3.50"/>
    </edge>
    <edge id=":c1r0_c2" function="crossing" crossingEdges="c1r0_c0r0 c0r0_c1r0">
        <lane id=":c1r0_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="170.50,3.50 170.50,-3.50" outlineShape="168.50,3.50 168.50,-3.50 172.50,-3.50 172.50,5.06 171.88,4.38 171.00,3.89 169.88,3.60"/>
    </edge>
    <edge id=":c1r0_w0" function="walkingarea">
        <lane id=":c1r0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="168.50,3.50 168.50,5.50 170.00,7.00 173.00,7.00 172.88,5.93 172.50,5.06 171.88,4.38 171.00,3.89 169.88,3.60"/>
    </edge>
    <edge id=":c1r0_w1" function="walkingarea">
        <lane id=":c1r0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="187.00,7.00 190.00,7.00 191.50,5.50 191.50,3.50 190.13,3.60 189.00,3.89 188.12,4.38 187.50,5.06 187.12,5.93"/>
    </edge>
    <edge id=":c1r0_w2" function="walkingarea">
        <lane id=":c1r0_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="187.50,-3.50 191.50,-3.50 191.50,-5.50 168.50,-5.50 168.50,-3.50 172.50,-3.50"/>
    </edge>
    <edge id=":c1r1_0" function="internal">
        <lane id=":c1r1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="174.75,177.00 174.36,174.70 173.19,173.06 172.50,172.72"/>
    </edge>
    <edge id=":c1r1_1" function="internal">
        <lane id=":c1r1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="174.75,177.00 174.75,163.00"/>
        <lane id=":c1r1_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="178.25,177.00 178.25,163.00">
            <neigh lane=":c1r1_8_1"/>
        </lane>
    </edge>
    <edge id=":c1r1_3" function="internal">
        <lane id=":c1r1_3_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="178.25,177.00 179.06,173.27"/>
    </edge>
    <edge id=":c1r1_14" function="internal">
        <lane id=":c1r1_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="172.50,172.72 171.23,172.08 168.50,171.75"/>
    </edge>
    <edge id=":c1r1_15" function="internal">
        <lane id=":c1r1_15_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="179.06,173.27 179.08,173.17 181.56,170.44 185.70,168.80 191.50,168.25"/>
    </edge>
    <edge id=":c1r1_4" function="internal">
        <lane id=":c1r1_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="191.50,171.75 188.77,172.08 186.94,173.00"/>
    </edge>
    <edge id=":c1r1_5" function="internal">
        <lane id=":c1r1_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="191.50,171.75 168.50,171.75">
            <neigh lane=":c1r1_12_0"/>
        </lane>
    </edge>
    <edge id=":c1r1_6" function="internal">
        <lane id=":c1r1_6_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="191.50,171.75 185.70,171.20 185.02,170.93"/>
    </edge>
    <edge id=":c1r1_16" function="internal">
        <lane id=":c1r1_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="186.94,173.00 186.81,173.06 185.64,174.70 185.25,177.00"/>
    </edge>
    <edge id=":c1r1_17" function="internal">
        <lane id=":c1r1_17_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="185.02,170.93 181.56,169.56 179.08,166.83 178.25,163.00"/>
    </edge>
    <edge id=":c1r1_7" function="internal">
        <lane id=":c1r1_7_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="185.25,163.00 185.64,165.30 186.81,166.94 187.50,167.28"/>
    </edge>
    <edge id=":c1r1_8" function="internal">
        <lane id=":c1r1_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="185.25,163.00 185.25,177.00"/>
        <lane id=":c1r1_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="181.75,163.00 181.75,177.00">
            <neigh lane=":c1r1_1_1"/>
        </lane>
    </edge>
    <edge id=":c1r1_10" function="internal">
        <lane id=":c1r1_10_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="181.75,163.00 180.94,166.73"/>
    </edge>
    <edge id=":c1r1_18" function="internal">
        <lane id=":c1r1_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="187.50,167.28 188.77,167.92 191.50,168.25"/>
    </edge>
    <edge id=":c1r1_19" function="internal">
        <lane id=":c1r1_19_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="180.94,166.73 180.92,166.83 178.44,169.56 174.30,171.20 168.50,171.75"/>
    </edge>
    <edge id=":c1r1_11" function="internal">
        <lane id=":c1r1_11_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="168.50,168.25 171.23,167.92 173.06,167.00"/>
    </edge>
    <edge id=":c1r1_12" function="internal">
        <lane id=":c1r1_12_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="168.50,168.25 191.50,168.25">
            <neigh lane=":c1r1_5_0"/>
        </lane>
    </edge>
    <edge id=":c1r1_13" function="internal">
        <lane id=":c1r1_13_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="168.50,168.25 174.30,168.80 174.98,169.07"/>
    </edge>
    <edge id=":c1r1_20" function="internal">
        <lane id=":c1r1_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="173.06,167.00 173.19,166.94 174.36,165.30 174.75,163.00"/>
    </edge>
    <edge id=":c1r1_21" function="internal">
        <lane id=":c1r1_21_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="174.98,169.07 178.44,170.44 180.92,173.17 181.75,177.00"/>
    </edge>
    <edge id=":c1r1_c0" function="crossing" crossingEdges="c1r1_c1r2 c1r2_c1r1">
        <lane id=":c1r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="187.00,175.00 173.00,175.00" outlineShape="187.10,177.00 172.90,177.00 172.88,175.93 172.50,175.06 171.88,174.38 171.00,173.89 170.78,173.83 173.00,173.00 187.00,173.00 189.22,173.83 189.00,173.89 188.12,174.38 187.50,175.06 187.12,175.93"/>
    </edge>
    <edge id=":c1r1_c1" function="crossing" crossingEdges="c1r1_c2r1 c2r1_c1r1">
        <lane id=":c1r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="189.50,166.50 189.50,173.50" outlineShape="191.50,166.40 191.50,173.60 190.13,173.60 189.00,173.89 188.12,174.38 187.50,175.06 187.50,164.94 188.12,165.62 189.00,166.11 190.12,166.40"/>
    </edge>
    <edge id=":c1r1_c2" function="crossing" crossingEdges="c1r1_c1r0 c1r0_c1r1">
        <lane id=":c1r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="173.00,165.00 187.00,165.00" outlineShape="172.90,163.00 187.10,163.00 187.13,164.07 187.50,164.94 188.12,165.62 189.00,166.11 189.22,166.17 187.00,167.00 173.00,167.00 170.78,166.17 171.00,166.11 171.88,165.62 172.50,164.94 172.88,164.07"/>
    </edge>
    <edge id=":c1r1_c3" function="crossing" crossingEdges="c1r1_mid_r1_a mid_r1_a_c1r1">
        <lane id=":c1r1_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="170.50,173.50 170.50,166.50" outlineShape="168.50,173.60 168.50,166.40 169.88,166.40 171.00,166.11 171.88,165.62 172.50,164.94 172.50,175.06 171.88,174.38 171.00,173.89 169.88,173.60"/>
    </edge>
    <edge id=":c1r1_w0" function="walkingarea">
        <lane id=":c1r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="168.50,173.50 168.50,175.50 170.00,177.00 173.00,177.00 172.88,175.93 172.50,175.06 171.88,174.38 171.00,173.89 169.88,173.60"/>
    </edge>
    <edge id=":c1r1_w1" function="walkingarea">
        <lane id=":c1r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="187.00,177.00 190.00,177.00 191.50,175.50 191.50,173.50 190.13,173.60 189.00,173.89 188.12,174.38 187.50,175.06 187.12,175.93"/>
    </edge>
    <edge id=":c1r1_w2" function="walkingarea">
        <lane id=":c1r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="191.50,166.50 191.50,164.50 190.00,163.00 187.00,163.00 187.13,164.07 187.50,164.94 188.12,165.62 189.00,166.11 190.12,166.40"/>
    </edge>
    <edge id=":c1r1_w3" function="walkingarea">
        <lane id=":c1r1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="173.00,163.00 170.00,163.00 168.50,164.50 168.50,166.50 169.88,166.40 171.00,166.11 171.88,165.62 172.50,164.94 172.88,164.07"/>
    </edge>
    <edge id=":c1r2_0" function="internal">
        <lane id=":c1r2_0_0" index="0" disallow="pedestrian" speed="6.87" length="5.84" width="3.50" shape="174.75,361.50 174.36,358.77 173.19,356.81 172.50,356.40"/>
    </edge>
    <edge id=":c1r2_1" function="internal">
        <lane id=":c1r2_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="174.75,361.50 174.75,338.50"/>
        <lane id=":c1r2_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="178.25,361.50 178.25,338.50">
            <neigh lane=":c1r2_9_1"/>
        </lane>
    </edge>
    <edge id=":c1r2_3" function="internal">
        <lane id=":c1r2_3_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="178.25,361.50 179.08,355.70"/>
    </edge>
    <edge id=":c1r2_16" function="internal">
        <lane id=":c1r2_16_0" index="0" disallow="pedestrian" speed="6.87" length="4.24" width="3.50" shape="172.50,356.40 171.23,355.64 168.50,355.25"/>
    </edge>
    <edge id=":c1r2_17" function="internal">
        <lane id=":c1r2_17_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="179.08,355.70 181.56,351.56 185.70,349.08 191.50,348.25"/>
    </edge>
    <edge id=":c1r2_4" function="internal">
        <lane id=":c1r2_4_0" index="0" disallow="pedestrian" speed="6.87" length="5.84" width="3.50" shape="191.50,355.25 188.77,355.64 186.81,356.81 186.40,357.50"/>
    </edge>
    <edge id=":c1r2_5" function="internal">
        <lane id=":c1r2_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="191.50,355.25 168.50,355.25"/>
        <lane id=":c1r2_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="191.50,351.75 168.50,351.75">
            <neigh lane=":c1r2_13_1"/>
        </lane>
    </edge>
    <edge id=":c1r2_7" function="internal">
        <lane id=":c1r2_7_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="191.50,351.75 185.70,350.92"/>
    </edge>
    <edge id=":c1r2_18" function="internal">
        <lane id=":c1r2_18_0" index="0" disallow="pedestrian" speed="6.87" length="4.24" width="3.50" shape="186.40,357.50 185.64,358.77 185.25,361.50"/>
    </edge>
    <edge id=":c1r2_19" function="internal">
        <lane id=":c1r2_19_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="185.70,350.92 181.56,348.44 179.08,344.30 178.25,338.50"/>
    </edge>
    <edge id=":c1r2_8" function="internal">
        <lane id=":c1r2_8_0" index="0" disallow="pedestrian" speed="6.87" length="5.84" width="3.50" shape="185.25,338.50 185.64,341.23 186.81,343.19 187.50,343.60"/>
    </edge>
    <edge id=":c1r2_9" function="internal">
        <lane id=":c1r2_9_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="185.25,338.50 185.25,361.50"/>
        <lane id=":c1r2_9_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="181.75,338.50 181.75,361.50">
            <neigh lane=":c1r2_1_1"/>
        </lane>
    </edge>
    <edge id=":c1r2_11" function="internal">
        <lane id=":c1r2_11_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="181.75,338.50 180.92,344.30"/>
    </edge>
    <edge id=":c1r2_20" function="internal">
        <lane id=":c1r2_20_0" index="0" disallow="pedestrian" speed="6.87" length="4.24" width="3.50" shape="187.50,343.60 188.77,344.36 191.50,344.75"/>
    </edge>
    <edge id=":c1r2_21" function="internal">
        <lane id=":c1r2_21_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="180.92,344.30 178.44,348.44 174.30,350.92 168.50,351.75"/>
    </edge>
    <edge id=":c1r2_12" function="internal">
        <lane id=":c1r2_12_0" index="0" disallow="pedestrian" speed="6.87" length="5.84" width="3.50" shape="168.50,344.75 171.23,344.36 173.19,343.19 173.60,342.50"/>
    </edge>
    <edge id=":c1r2_13" function="internal">
        <lane id=":c1r2_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="168.50,344.75 191.50,344.75"/>
        <lane id=":c1r2_13_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="168.50,348.25 191.50,348.25">
            <neigh lane=":c1r2_5_1"/>
        </lane>
    </edge>
    <edge id=":c1r2_15" function="internal">
        <lane id=":c1r2_15_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="168.50,348.25 174.30,349.08"/>
    </edge>
    <edge id=":c1r2_22" function="internal">
        <lane id=":c1r2_22_0" index="0" disallow="pedestrian" speed="6.87" length="4.24" width="3.50" shape="173.60,342.50 174.36,341.23 174.75,338.50"/>
    </edge>
    <edge id=":c1r2_23" function="internal">
        <lane id=":c1r2_23_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="174.30,349.08 178.44,351.56 180.92,355.70 181.75,361.50"/>
    </edge>
    <edge id=":c1r2_c0" function="crossing" crossingEdges="c1r2_c1r3 c1r3_c1r2">
        <lane id=":c1r2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="187.00,359.50 173.00,359.50" outlineShape="187.10,361.50 172.90,361.50 172.88,360.13 172.50,359.00 171.88,358.12 171.00,357.50 189.00,357.50 188.12,358.12 187.50,359.00 187.12,360.12"/>
    </edge>
    <edge id=":c1r2_c1" function="crossing" crossingEdges="c1r2_c2r2 c2r2_c1r2">
        <lane id=":c1r2_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="189.50,343.00 189.50,357.00" outlineShape="191.50,343.00 191.50,357.00 190.13,357.13 189.00,357.50 188.12,358.12 187.50,359.00 187.50,341.00 188.12,341.88 189.00,342.50 190.12,342.88"/>
    </edge>
    <edge id=":c1r2_c2" function="crossing" crossingEdges="c1r2_c1r1 c1r1_c1r2">
        <lane id=":c1r2_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="173.00,340.50 187.00,340.50" outlineShape="172.90,338.50 187.10,338.50 187.13,339.88 187.50,341.00 188.12,341.88 189.00,342.50 171.00,342.50 171.88,341.88 172.50,341.00 172.88,339.88"/>
    </edge>
    <edge id=":c1r2_c3" function="crossing" crossingEdges="c1r2_c0r2 c0r2_c1r2">
        <lane id=":c1r2_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="170.50,357.00 170.50,343.00" outlineShape="168.50,357.00 168.50,343.00 169.88,342.88 171.00,342.50 171.88,341.88 172.50,341.00 172.50,359.00 171.88,358.12 171.00,357.50 169.88,357.12"/>
    </edge>
    <edge id=":c1r2_w0" function="walkingarea">
        <lane id=":c1r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="168.50,357.00 168.50,360.00 170.00,361.50 173.00,361.50 172.88,360.13 172.50,359.00 171.88,358.12 171.00,357.50 169.88,357.12"/>
    </edge>
    <edge id=":c1r2_w1" function="walkingarea">
        <lane id=":c1r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="187.00,361.50 190.00,361.50 191.50,360.00 191.50,357.00 190.13,357.13 189.00,357.50 188.12,358.12 187.50,359.00 187.12,360.12"/>
    </edge>
    <edge id=":c1r2_w2" function="walkingarea">
        <lane id=":c1r2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="191.50,343.00 191.50,340.00 190.00,338.50 187.00,338.50 187.13,339.88 187.50,341.00 188.12,341.88 189.00,342.50 190.12,342.88"/>
    </edge>
    <edge id=":c1r2_w3" function="walkingarea">
        <lane id=":c1r2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="173.00,338.50 170.00,338.50 168.50,340.00 168.50,343.00 169.88,342.88 171.00,342.50 171.88,341.88 172.50,341.00 172.88,339.88"/>
    </edge>
    <edge id=":c1r3_0" function="internal">
        <lane id=":c1r3_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="174.75,527.00 174.36,524.70 173.19,523.06 172.50,522.72"/>
    </edge>
    <edge id=":c1r3_1" function="internal">
        <lane id=":c1r3_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="174.75,527.00 174.75,513.00"/>
        <lane id=":c1r3_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="178.25,527.00 178.25,513.00">
            <neigh lane=":c1r3_8_1"/>
        </lane>
    </edge>
    <edge id=":c1r3_3" function="internal">
        <lane id=":c1r3_3_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="178.25,527.00 179.06,523.27"/>
    </edge>
    <edge id=":c1r3_14" function="internal">
        <lane id=":c1r3_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="172.50,522.72 171.23,522.08 168.50,521.75"/>
    </edge>
    <edge id=":c1r3_15" function="internal">
        <lane id=":c1r3_15_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="179.06,523.27 179.08,523.17 181.56,520.44 185.70,518.80 191.50,518.25"/>
    </edge>
    <edge id=":c1r3_4" function="internal">
        <lane id=":c1r3_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="191.50,521.75 188.77,522.08 186.94,523.00"/>
    </edge>
    <edge id=":c1r3_5" function="internal">
        <lane id=":c1r3_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="191.50,521.75 168.50,521.75">
            <neigh lane=":c1r3_12_0"/>
        </lane>
    </edge>
    <edge id=":c1r3_6" function="internal">
        <lane id=":c1r3_6_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="191.50,521.75 185.70,521.20 185.02,520.93"/>
    </edge>
    <edge id=":c1r3_16" function="internal">
        <lane id=":c1r3_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="186.94,523.00 186.81,523.06 185.64,524.70 185.25,527.00"/>
    </edge>
    <edge id=":c1r3_17" function="internal">
        <lane id=":c1r3_17_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="185.02,520.93 181.56,519.56 179.08,516.83 178.25,513.00"/>
    </edge>
    <edge id=":c1r3_7" function="internal">
        <lane id=":c1r3_7_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="185.25,513.00 185.64,515.30 186.81,516.94 187.50,517.28"/>
    </edge>
    <edge id=":c1r3_8" function="internal">
        <lane id=":c1r3_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="185.25,513.00 185.25,527.00"/>
        <lane id=":c1r3_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="181.75,513.00 181.75,527.00">
            <neigh lane=":c1r3_1_1"/>
        </lane>
    </edge>
    <edge id=":c1r3_10" function="internal">
        <lane id=":c1r3_10_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="181.75,513.00 180.94,516.73"/>
    </edge>
    <edge id=":c1r3_18" function="internal">
        <lane id=":c1r3_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="187.50,517.28 188.77,517.92 191.50,518.25"/>
    </edge>
    <edge id=":c1r3_19" function="internal">
        <lane id=":c1r3_19_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="180.94,516.73 180.92,516.83 178.44,519.56 174.30,521.20 168.50,521.75"/>
    </edge>
    <edge id=":c1r3_11" function="internal">
        <lane id=":c1r3_11_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="168.50,518.25 171.23,517.92 173.06,517.00"/>
    </edge>
    <edge id=":c1r3_12" function="internal">
        <lane id=":c1r3_12_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="168.50,518.25 191.50,518.25">
            <neigh lane=":c1r3_5_0"/>
        </lane>
    </edge>
    <edge id=":c1r3_13" function="internal">
        <lane id=":c1r3_13_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="168.50,518.25 174.30,518.80 174.98,519.07"/>
    </edge>
    <edge id=":c1r3_20" function="internal">
        <lane id=":c1r3_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="173.06,517.00 173.19,516.94 174.36,515.30 174.75,513.00"/>
    </edge>
    <edge id=":c1r3_21" function="internal">
        <lane id=":c1r3_21_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="174.98,519.07 178.44,520.44 180.92,523.17 181.75,527.00"/>
    </edge>
    <edge id=":c1r3_c0" function="crossing" crossingEdges="c1r3_c1r4 c1r4_c1r3">
        <lane id=":c1r3_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="187.00,525.00 173.00,525.00" outlineShape="187.10,527.00 172.90,527.00 172.88,525.93 172.50,525.06 171.88,524.38 171.00,523.89 170.78,523.83 173.00,523.00 187.00,523.00 189.22,523.83 189.00,523.89 188.12,524.38 187.50,525.06 187.12,525.93"/>
    </edge>
    <edge id=":c1r3_c1" function="crossing" crossingEdges="c1r3_c2r3 c2r3_c1r3">
        <lane id=":c1r3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="189.50,516.50 189.50,523.50" outlineShape="191.50,516.50 191.50,523.50 190.13,523.60 189.00,523.89 188.12,524.38 187.50,525.06 187.50,514.94 188.12,515.62 189.00,516.11 190.12,516.40"/>
    </edge>
    <edge id=":c1r3_c2" function="crossing" crossingEdges="c1r3_c1r2 c1r2_c1r3">
        <lane id=":c1r3_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="173.00,515.00 187.00,515.00" outlineShape="172.90,513.00 187.10,513.00 187.13,514.07 187.50,514.94 188.12,515.62 189.00,516.11 189.22,516.17 187.00,517.00 173.00,517.00 170.78,516.17 171.00,516.11 171.88,515.62 172.50,514.94 172.88,514.07"/>
    </edge>
    <edge id=":c1r3_c3" function="crossing" crossingEdges="c1r3_c0r3 c0r3_c1r3">
        <lane id=":c1r3_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="170.50,523.50 170.50,516.50" outlineShape="168.50,523.50 168.50,516.50 169.88,516.40 171.00,516.11 171.88,515.62 172.50,514.94 172.50,525.06 171.88,524.38 171.00,523.89 169.88,523.60"/>
    </edge>
    <edge id=":c1r3_w0" function="walkingarea">
        <lane id=":c1r3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="168.50,523.50 168.50,525.50 170.00,527.00 173.00,527.00 172.88,525.93 172.50,525.06 171.88,524.38 171.00,523.89 169.88,523.60"/>
    </edge>
    <edge id=":c1r3_w1" function="walkingarea">
        <lane id=":c1r3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="187.00,527.00 190.00,527.00 191.50,525.50 191.50,523.50 190.13,523.60 189.00,523.89 188.12,524.38 187.50,525.06 187.12,525.93"/>
    </edge>
    <edge id=":c1r3_w2" function="walkingarea">
        <lane id=":c1r3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="191.50,516.50 191.50,514.50 190.00,513.00 187.00,513.00 187.13,514.07 187.50,514.94 188.12,515.62 189.00,516.11 190.12,516.40"/>
    </edge>
    <edge id=":c1r3_w3" function="walkingarea">
        <lane id=":c1r3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="173.00,513.00 170.00,513.00 168.50,514.50 168.50,516.50 169.88,516.40 171.00,516.11 171.88,515.62 172.50,514.94 172.88,514.07"/>
    </edge>
    <edge id=":c1r4_0" function="internal">
        <lane id=":c1r4_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="191.50,701.75 168.50,701.75">
            <neigh lane=":c1r4_5_0"/>
        </lane>
    </edge>
    <edge id=":c1r4_1" function="internal">
        <lane id=":c1r4_1_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="191.50,701.75 185.70,701.20 185.02,700.93"/>
    </edge>
    <edge id=":c1r4_6" function="internal">
        <lane id=":c1r4_6_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="185.02,700.93 181.56,699.56 179.08,696.83 178.25,693.00"/>
    </edge>
    <edge id=":c1r4_2" function="internal">
        <lane id=":c1r4_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="185.25,693.00 185.64,695.30 186.81,696.94 187.50,697.28"/>
    </edge>
    <edge id=":c1r4_3" function="internal">
        <lane id=":c1r4_3_0" index="0" disallow="pedestrian" speed="8.94" length="13.87" width="3.50" shape="181.75,693.00 180.92,696.83 178.44,699.56 174.30,701.20 172.50,701.37"/>
    </edge>
    <edge id=":c1r4_7" function="internal">
        <lane id=":c1r4_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="187.50,697.28 188.77,697.92 191.50,698.25"/>
    </edge>
    <edge id=":c1r4_8" function="internal">
        <lane id=":c1r4_8_0" index="0" disallow="pedestrian" speed="8.94" length="4.02" width="3.50" shape="172.50,701.37 168.50,701.75"/>
    </edge>
    <edge id=":c1r4_4" function="internal">
        <lane id=":c1r4_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="168.50,698.25 171.23,697.92 173.06,697.00"/>
    </edge>
    <edge id=":c1r4_5" function="internal">
        <lane id=":c1r4_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="168.50,698.25 191.50,698.25">
            <neigh lane=":c1r4_0_0"/>
        </lane>
    </edge>
    <edge id=":c1r4_9" function="internal">
        <lane id=":c1r4_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="173.06,697.00 173.19,696.94 174.36,695.30 174.75,693.00"/>
    </edge>
    <edge id=":c1r4_c0" function="crossing" crossingEdges="c1r4_c2r4 c2r4_c1r4">
        <lane id=":c1r4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="189.50,696.50 189.50,703.50" outlineShape="191.50,696.50 191.50,703.50 187.50,703.50 187.50,694.94 188.12,695.62 189.00,696.11 190.12,696.40"/>
    </edge>
    <edge id=":c1r4_c1" function="crossing" crossingEdges="c1r4_c1r3 c1r3_c1r4">
        <lane id=":c1r4_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="173.00,695.00 187.00,695.00" outlineShape="172.90,693.00 187.10,693.00 187.13,694.07 187.50,694.94 188.12,695.62 189.00,696.11 189.22,696.17 187.00,697.00 173.00,697.00 170.78,696.17 171.00,696.11 171.88,695.62 172.50,694.94 172.88,694.07"/>
    </edge>
    <edge id=":c1r4_c2" function="crossing" crossingEdges="c1r4_c0r4 c0r4_c1r4">
        <lane id=":c1r4_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="170.50,703.50 170.50,696.50" outlineShape="168.50,703.50 168.50,696.50 169.88,696.40 171.00,696.11 171.88,695.62 172.50,694.94 172.50,703.50"/>
    </edge>
    <edge id=":c1r4_w0" function="walkingarea">
        <lane id=":c1r4_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="172.50,703.50 168.50,703.50 168.50,705.50 191.50,705.50 191.50,703.50 187.50,703.50"/>
    </edge>
    <edge id=":c1r4_w1" function="walkingarea">
        <lane id=":c1r4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="191.50,696.50 191.50,694.50 190.00,693.00 187.00,693.00 187.13,694.07 187.50,694.94 188.12,695.62 189.00,696.11 190.12,696.40"/>
    </edge>
    <edge id=":c1r4_w2" function="walkingarea">
        <lane id=":c1r4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="173.00,693.00 170.00,693.00 168.50,694.50 168.50,696.50 169.88,696.40 171.00,696.11 171.88,695.62 172.50,694.94 172.88,694.07"/>
    </edge>
    <edge id=":c2r0_0" function="internal">
        <lane id=":c2r0_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="348.25,7.50 347.89,4.98 346.81,3.19 345.02,2.11 342.50,1.75"/>
    </edge>
    <edge id=":c2r0_1" function="internal">
        <lane id=":c2r0_1_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="348.25,7.50 348.83,3.45 350.56,0.56 353.45,-1.17 357.50,-1.75"/>
    </edge>
    <edge id=":c2r0_2" function="internal">
        <lane id=":c2r0_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="357.50,1.75 354.98,2.11 353.19,3.19 353.00,3.50"/>
    </edge>
    <edge id=":c2r0_3" function="internal">
        <lane id=":c2r0_3_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="357.50,1.75 342.50,1.75">
            <neigh lane=":c2r0_4_0"/>
        </lane>
    </edge>
    <edge id=":c2r0_6" function="internal">
        <lane id=":c2r0_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="353.00,3.50 352.11,4.98 351.75,7.50"/>
    </edge>
    <edge id=":c2r0_4" function="internal">
        <lane id=":c2r0_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="342.50,-1.75 357.50,-1.75">
            <neigh lane=":c2r0_3_0"/>
        </lane>
    </edge>
    <edge id=":c2r0_5" function="internal">
        <lane id=":c2r0_5_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="342.50,-1.75 346.55,-1.17 346.90,-0.96"/>
    </edge>
    <edge id=":c2r0_7" function="internal">
        <lane id=":c2r0_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="346.90,-0.96 349.44,0.56 351.17,3.45 351.75,7.50"/>
    </edge>
    <edge id=":c2r0_c0" function="crossing" crossingEdges="c2r0_c2r1 c2r1_c2r0">
        <lane id=":c2r0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="353.50,5.50 346.50,5.50" outlineShape="353.50,7.50 346.40,7.50 346.30,7.50 346.50,7.50 346.39,6.28 346.06,5.28 345.50,4.50 344.72,3.94 344.39,3.83 346.50,3.50 353.50,3.50 355.61,3.83 355.28,3.94 354.50,4.50 353.94,5.28 353.61,6.28"/>
    </edge>
    <edge id=":c2r0_c1" function="crossing" crossingEdges="c2r0_c3r0 c3r0_c2r0">
        <lane id=":c2r0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="355.50,-3.50 355.50,3.50" outlineShape="357.50,-3.50 357.50,3.50 356.28,3.61 355.28,3.94 354.50,4.50 353.94,5.28 353.83,5.61 353.50,3.50 353.50,-3.50"/>
    </edge>
    <edge id=":c2r0_c2" function="crossing" crossingEdges="c2r0_c1r0 c1r0_c2r0">
        <lane id=":c2r0_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="344.50,3.50 344.50,-3.50" outlineShape="342.50,3.50 342.50,-3.50 346.50,-3.50 346.50,7.50 346.39,6.28 346.06,5.28 345.50,4.50 344.72,3.94 343.72,3.61"/>
    </edge>
    <edge id=":c2r0_w0" function="walkingarea">
        <lane id=":c2r0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="342.50,3.50 342.50,5.50 344.50,7.50 346.50,7.50 346.39,6.28 346.06,5.28 345.50,4.50 344.72,3.94 343.72,3.61"/>
    </edge>
    <edge id=":c2r0_w1" function="walkingarea">
        <lane id=":c2r0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="353.50,7.50 355.50,7.50 357.50,5.50 357.50,3.50 356.28,3.61 355.28,3.94 354.50,4.50 353.94,5.28 353.61,6.28"/>
    </edge>
    <edge id=":c2r0_w2" function="walkingarea">
        <lane id=":c2r0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="353.50,-3.50 357.50,-3.50 357.50,-5.50 342.50,-5.50 342.50,-3.50 346.50,-3.50"/>
    </edge>
    <edge id=":c2r1_0" function="internal">
        <lane id=":c2r1_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="348.25,177.50 347.89,174.98 346.81,173.19 345.02,172.11 342.50,171.75"/>
    </edge>
    <edge id=":c2r1_1" function="internal">
        <lane id=":c2r1_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="348.25,177.50 348.25,162.50">
            <neigh lane=":c2r1_7_0"/>
        </lane>
    </edge>
    <edge id=":c2r1_2" function="internal">
        <lane id=":c2r1_2_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="348.25,177.50 349.08,174.22 351.24,171.24 354.22,169.08 357.50,168.25"/>
    </edge>
    <edge id=":c2r1_3" function="internal">
        <lane id=":c2r1_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="357.50,171.75 354.98,172.11 353.19,173.19 353.00,173.50"/>
    </edge>
    <edge id=":c2r1_4" function="internal">
        <lane id=":c2r1_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="357.50,171.75 342.50,171.75">
            <neigh lane=":c2r1_10_0"/>
        </lane>
    </edge>
    <edge id=":c2r1_5" function="internal">
        <lane id=":c2r1_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="357.50,171.75 354.22,170.92 353.31,170.26"/>
    </edge>
    <edge id=":c2r1_12" function="internal">
        <lane id=":c2r1_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="353.00,173.50 352.11,174.98 351.75,177.50"/>
    </edge>
    <edge id=":c2r1_13" function="internal">
        <lane id=":c2r1_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="353.31,170.26 351.24,168.76 349.08,165.78 348.25,162.50"/>
    </edge>
    <edge id=":c2r1_6" function="internal">
        <lane id=":c2r1_6_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="351.75,162.50 352.11,165.02 353.19,166.81 354.98,167.89 357.50,168.25"/>
    </edge>
    <edge id=":c2r1_7" function="internal">
        <lane id=":c2r1_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="351.75,162.50 351.75,177.50">
            <neigh lane=":c2r1_1_0"/>
        </lane>
    </edge>
    <edge id=":c2r1_8" function="internal">
        <lane id=":c2r1_8_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="351.75,162.50 350.92,165.78 348.76,168.76 345.78,170.92 342.50,171.75"/>
    </edge>
    <edge id=":c2r1_9" function="internal">
        <lane id=":c2r1_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="342.50,168.25 345.02,167.89 346.81,166.81 347.00,166.50"/>
    </edge>
    <edge id=":c2r1_10" function="internal">
        <lane id=":c2r1_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="342.50,168.25 357.50,168.25">
            <neigh lane=":c2r1_4_0"/>
        </lane>
    </edge>
    <edge id=":c2r1_11" function="internal">
        <lane id=":c2r1_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="342.50,168.25 345.78,169.08 346.69,169.74"/>
    </edge>
    <edge id=":c2r1_14" function="internal">
        <lane id=":c2r1_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="347.00,166.50 347.89,165.02 348.25,162.50"/>
    </edge>
    <edge id=":c2r1_15" function="internal">
        <lane id=":c2r1_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="346.69,169.74 348.76,171.24 350.92,174.22 351.75,177.50"/>
    </edge>
    <edge id=":c2r1_c0" function="crossing" crossingEdges="c2r1_c2r2 c2r2_c2r1">
        <lane id=":c2r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="353.50,175.50 346.50,175.50" outlineShape="353.50,177.50 346.50,177.50 342.50,173.50 342.50,175.50 344.50,177.50 346.50,177.50 342.50,173.50 357.50,173.50 356.28,173.61 355.28,173.94 354.50,174.50 353.94,175.28 353.61,176.28"/>
    </edge>
    <edge id=":c2r1_c1" function="crossing" crossingEdges="c2r1_c3r1 c3r1_c2r1">
        <lane id=":c2r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="355.50,166.50 355.50,173.50" outlineShape="357.50,166.40 357.50,173.60 353.50,177.50 355.50,177.50 357.50,175.50 357.50,173.50 353.50,177.50 353.50,162.50 353.61,163.72 353.94,164.72 354.50,165.50 355.28,166.06 356.28,166.39"/>
    </edge>
    <edge id=":c2r1_c2" function="crossing" crossingEdges="c2r1_c2r0 c2r0_c2r1">
        <lane id=":c2r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="346.50,164.50 353.50,164.50" outlineShape="346.50,162.50 353.50,162.50 357.50,166.50 357.50,164.50 355.50,162.50 353.50,162.50 357.50,166.50 342.50,166.50 343.72,166.39 344.72,166.06 345.50,165.50 346.06,164.72 346.39,163.72"/>
    </edge>
    <edge id=":c2r1_c3" function="crossing" crossingEdges="c2r1_c1r1 c1r1_c2r1">
        <lane id=":c2r1_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="344.50,173.50 344.50,166.50" outlineShape="342.50,173.60 342.50,166.40 346.50,162.50 344.50,162.50 342.50,164.50 342.50,166.50 346.50,162.50 346.50,177.50 346.39,176.28 346.06,175.28 345.50,174.50 344.72,173.94 343.72,173.61"/>
    </edge>
    <edge id=":c2r1_w0" function="walkingarea">
        <lane id=":c2r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="342.50,173.50 342.50,175.50 344.50,177.50 346.50,177.50 346.39,176.28 346.06,175.28 345.50,174.50 344.72,173.94 343.72,173.61"/>
    </edge>
    <edge id=":c2r1_w1" function="walkingarea">
        <lane id=":c2r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="353.50,177.50 355.50,177.50 357.50,175.50 357.50,173.50 356.28,173.61 355.28,173.94 354.50,174.50 353.94,175.28 353.61,176.28"/>
    </edge>
    <edge id=":c2r1_w2" function="walkingarea">
        <lane id=":c2r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="357.50,166.50 357.50,164.50 355.50,162.50 353.50,162.50 353.61,163.72 353.94,164.72 354.50,165.50 355.28,166.06 356.28,166.39"/>
    </edge>
    <edge id=":c2r1_w3" function="walkingarea">
        <lane id=":c2r1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="346.50,162.50 344.50,162.50 342.50,164.50 342.50,166.50 343.72,166.39 344.72,166.06 345.50,165.50 346.06,164.72 346.39,163.72"/>
    </edge>
    <edge id=":c2r2_0" function="internal">
        <lane id=":c2r2_0_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="348.25,361.50 347.92,358.77 347.00,356.94"/>
    </edge>
    <edge id=":c2r2_1" function="internal">
        <lane id=":c2r2_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="348.25,361.50 348.25,338.50">
            <neigh lane=":c2r2_8_0"/>
        </lane>
    </edge>
    <edge id=":c2r2_2" function="internal">
        <lane id=":c2r2_2_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="348.25,361.50 348.80,355.70 349.07,355.02"/>
    </edge>
    <edge id=":c2r2_14" function="internal">
        <lane id=":c2r2_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="347.00,356.94 346.94,356.81 345.30,355.64 343.00,355.25"/>
    </edge>
    <edge id=":c2r2_15" function="internal">
        <lane id=":c2r2_15_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="349.07,355.02 350.44,351.56 353.17,349.08 357.00,348.25"/>
    </edge>
    <edge id=":c2r2_3" function="internal">
        <lane id=":c2r2_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="357.00,355.25 354.70,355.64 353.06,356.81 352.72,357.50"/>
    </edge>
    <edge id=":c2r2_4" function="internal">
        <lane id=":c2r2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="357.00,355.25 343.00,355.25"/>
        <lane id=":c2r2_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="357.00,351.75 343.00,351.75">
            <neigh lane=":c2r2_11_1"/>
        </lane>
    </edge>
    <edge id=":c2r2_6" function="internal">
        <lane id=":c2r2_6_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="357.00,351.75 353.27,350.94"/>
    </edge>
    <edge id=":c2r2_16" function="internal">
        <lane id=":c2r2_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="352.72,357.50 352.08,358.77 351.75,361.50"/>
    </edge>
    <edge id=":c2r2_17" function="internal">
        <lane id=":c2r2_17_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="353.27,350.94 353.17,350.92 350.44,348.44 348.80,344.30 348.25,338.50"/>
    </edge>
    <edge id=":c2r2_7" function="internal">
        <lane id=":c2r2_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="351.75,338.50 352.08,341.23 353.00,343.06"/>
    </edge>
    <edge id=":c2r2_8" function="internal">
        <lane id=":c2r2_8_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="351.75,338.50 351.75,361.50">
            <neigh lane=":c2r2_1_0"/>
        </lane>
    </edge>
    <edge id=":c2r2_9" function="internal">
        <lane id=":c2r2_9_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="351.75,338.50 351.20,344.30 350.93,344.98"/>
    </edge>
    <edge id=":c2r2_18" function="internal">
        <lane id=":c2r2_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="353.00,343.06 353.06,343.19 354.70,344.36 357.00,344.75"/>
    </edge>
    <edge id=":c2r2_19" function="internal">
        <lane id=":c2r2_19_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="350.93,344.98 349.56,348.44 346.83,350.92 343.00,351.75"/>
    </edge>
    <edge id=":c2r2_10" function="internal">
        <lane id=":c2r2_10_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="343.00,344.75 345.30,344.36 346.94,343.19 347.28,342.50"/>
    </edge>
    <edge id=":c2r2_11" function="internal">
        <lane id=":c2r2_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="343.00,344.75 357.00,344.75"/>
        <lane id=":c2r2_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="343.00,348.25 357.00,348.25">
            <neigh lane=":c2r2_4_1"/>
        </lane>
    </edge>
    <edge id=":c2r2_13" function="internal">
        <lane id=":c2r2_13_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="343.00,348.25 346.73,349.06"/>
    </edge>
    <edge id=":c2r2_20" function="internal">
        <lane id=":c2r2_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="347.28,342.50 347.92,341.23 348.25,338.50"/>
    </edge>
    <edge id=":c2r2_21" function="internal">
        <lane id=":c2r2_21_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="346.73,349.06 346.83,349.08 349.56,351.56 351.20,355.70 351.75,361.50"/>
    </edge>
    <edge id=":c2r2_c0" function="crossing" crossingEdges="c2r2_c2r3 c2r3_c2r2">
        <lane id=":c2r2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="353.50,359.50 346.50,359.50" outlineShape="353.50,361.50 346.50,361.50 346.40,360.13 346.11,359.00 345.62,358.12 344.94,357.50 355.06,357.50 354.38,358.12 353.89,359.00 353.60,360.12"/>
    </edge>
    <edge id=":c2r2_c1" function="crossing" crossingEdges="c2r2_mid_r2_b mid_r2_b_c2r2">
        <lane id=":c2r2_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="355.00,343.00 355.00,357.00" outlineShape="357.00,343.00 357.00,357.00 355.93,357.13 355.06,357.50 354.38,358.12 353.89,359.00 353.83,359.22 353.00,357.00 353.00,343.00 353.83,340.78 353.89,341.00 354.38,341.88 355.06,342.50 355.93,342.88"/>
    </edge>
    <edge id=":c2r2_c2" function="crossing" crossingEdges="c2r2_c2r1 c2r1_c2r2">
        <lane id=":c2r2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="346.50,340.50 353.50,340.50" outlineShape="346.50,338.50 353.50,338.50 353.60,339.88 353.89,341.00 354.38,341.88 355.06,342.50 344.94,342.50 345.62,341.88 346.11,341.00 346.40,339.88"/>
    </edge>
    <edge id=":c2r2_c3" function="crossing" crossingEdges="c2r2_c1r2 c1r2_c2r2">
        <lane id=":c2r2_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="345.00,357.00 345.00,343.00" outlineShape="343.00,357.00 343.00,343.00 344.07,342.88 344.94,342.50 345.62,341.88 346.11,341.00 346.17,340.78 347.00,343.00 347.00,357.00 346.17,359.22 346.11,359.00 345.62,358.12 344.94,357.50 344.07,357.12"/>
    </edge>
    <edge id=":c2r2_w0" function="walkingarea">
        <lane id=":c2r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="343.00,357.00 343.00,360.00 344.50,361.50 346.50,361.50 346.40,360.13 346.11,359.00 345.62,358.12 344.94,357.50 344.07,357.12"/>
    </edge>
    <edge id=":c2r2_w1" function="walkingarea">
        <lane id=":c2r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="353.50,361.50 355.50,361.50 357.00,360.00 357.00,357.00 355.93,357.13 355.06,357.50 354.38,358.12 353.89,359.00 353.60,360.12"/>
    </edge>
    <edge id=":c2r2_w2" function="walkingarea">
        <lane id=":c2r2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="357.00,343.00 357.00,340.00 355.50,338.50 353.50,338.50 353.60,339.88 353.89,341.00 354.38,341.88 355.06,342.50 355.93,342.88"/>
    </edge>
    <edge id=":c2r2_w3" function="walkingarea">
        <lane id=":c2r2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="346.50,338.50 344.50,338.50 343.00,340.00 343.00,343.00 344.07,342.88 344.94,342.50 345.62,341.88 346.11,341.00 346.40,339.88"/>
    </edge>
    <edge id=":c2r3_0" function="internal">
        <lane id=":c2r3_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="348.25,527.50 347.89,524.98 346.81,523.19 345.02,522.11 342.50,521.75"/>
    </edge>
    <edge id=":c2r3_1" function="internal">
        <lane id=":c2r3_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="348.25,527.50 348.25,512.50">
            <neigh lane=":c2r3_7_0"/>
        </lane>
    </edge>
    <edge id=":c2r3_2" function="internal">
        <lane id=":c2r3_2_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="348.25,527.50 349.08,524.22 351.24,521.24 354.22,519.08 357.50,518.25"/>
    </edge>
    <edge id=":c2r3_3" function="internal">
        <lane id=":c2r3_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="357.50,521.75 354.98,522.11 353.19,523.19 353.00,523.50"/>
    </edge>
    <edge id=":c2r3_4" function="internal">
        <lane id=":c2r3_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="357.50,521.75 342.50,521.75">
            <neigh lane=":c2r3_10_0"/>
        </lane>
    </edge>
    <edge id=":c2r3_5" function="internal">
        <lane id=":c2r3_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="357.50,521.75 354.22,520.92 353.31,520.26"/>
    </edge>
    <edge id=":c2r3_12" function="internal">
        <lane id=":c2r3_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="353.00,523.50 352.11,524.98 351.75,527.50"/>
    </edge>
    <edge id=":c2r3_13" function="internal">
        <lane id=":c2r3_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="353.31,520.26 351.24,518.76 349.08,515.78 348.25,512.50"/>
    </edge>
    <edge id=":c2r3_6" function="internal">
        <lane id=":c2r3_6_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="351.75,512.50 352.11,515.02 353.19,516.81 354.98,517.89 357.50,518.25"/>
    </edge>
    <edge id=":c2r3_7" function="internal">
        <lane id=":c2r3_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="351.75,512.50 351.75,527.50">
            <neigh lane=":c2r3_1_0"/>
        </lane>
    </edge>
    <edge id=":c2r3_8" function="internal">
        <lane id=":c2r3_8_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="351.75,512.50 350.92,515.78 348.76,518.76 345.78,520.92 342.50,521.75"/>
    </edge>
    <edge id=":c2r3_9" function="internal">
        <lane id=":c2r3_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="342.50,518.25 345.02,517.89 346.81,516.81 347.00,516.50"/>
    </edge>
    <edge id=":c2r3_10" function="internal">
        <lane id=":c2r3_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="342.50,518.25 357.50,518.25">
            <neigh lane=":c2r3_4_0"/>
        </lane>
    </edge>
    <edge id=":c2r3_11" function="internal">
        <lane id=":c2r3_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="342.50,518.25 345.78,519.08 346.69,519.74"/>
    </edge>
    <edge id=":c2r3_14" function="internal">
        <lane id=":c2r3_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="347.00,516.50 347.89,515.02 348.25,512.50"/>
    </edge>
    <edge id=":c2r3_15" function="internal">
        <lane id=":c2r3_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="346.69,519.74 348.76,521.24 350.92,524.22 351.75,527.50"/>
    </edge>
    <edge id=":c2r3_c0" function="crossing" crossingEdges="c2r3_c2r4 c2r4_c2r3">
        <lane id=":c2r3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="353.50,525.50 346.50,525.50" outlineShape="353.50,527.50 346.50,527.50 342.50,523.50 342.50,525.50 344.50,527.50 346.50,527.50 342.50,523.50 357.50,523.50 356.28,523.61 355.28,523.94 354.50,524.50 353.94,525.28 353.61,526.28"/>
    </edge>
    <edge id=":c2r3_c1" function="crossing" crossingEdges="c2r3_c3r3 c3r3_c2r3">
        <lane id=":c2r3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="355.50,516.50 355.50,523.50" outlineShape="357.50,516.50 357.50,523.50 353.50,527.50 355.50,527.50 357.50,525.50 357.50,523.50 353.50,527.50 353.50,512.50 353.61,513.72 353.94,514.72 354.50,515.50 355.28,516.06 356.28,516.39"/>
    </edge>
    <edge id=":c2r3_c2" function="crossing" crossingEdges="c2r3_c2r2 c2r2_c2r3">
        <lane id=":c2r3_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="346.50,514.50 353.50,514.50" outlineShape="346.50,512.50 353.50,512.50 357.50,516.50 357.50,514.50 355.50,512.50 353.50,512.50 357.50,516.50 342.50,516.50 343.72,516.39 344.72,516.06 345.50,515.50 346.06,514.72 346.39,513.72"/>
    </edge>
    <edge id=":c2r3_c3" function="crossing" crossingEdges="c2r3_c1r3 c1r3_c2r3">
        <lane id=":c2r3_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="344.50,523.50 344.50,516.50" outlineShape="342.50,523.50 342.50,516.50 346.50,512.50 344.50,512.50 342.50,514.50 342.50,516.50 346.50,512.50 346.50,527.50 346.39,526.28 346.06,525.28 345.50,524.50 344.72,523.94 343.72,523.61"/>
    </edge>
    <edge id=":c2r3_w0" function="walkingarea">
        <lane id=":c2r3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="342.50,523.50 342.50,525.50 344.50,527.50 346.50,527.50 346.39,526.28 346.06,525.28 345.50,524.50 344.72,523.94 343.72,523.61"/>
    </edge>
    <edge id=":c2r3_w1" function="walkingarea">
        <lane id=":c2r3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="353.50,527.50 355.50,527.50 357.50,525.50 357.50,523.50 356.28,523.61 355.28,523.94 354.50,524.50 353.94,525.28 353.61,526.28"/>
    </edge>
    <edge id=":c2r3_w2" function="walkingarea">
        <lane id=":c2r3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="357.50,516.50 357.50,514.50 355.50,512.50 353.50,512.50 353.61,513.72 353.94,514.72 354.50,515.50 355.28,516.06 356.28,516.39"/>
    </edge>
    <edge id=":c2r3_w3" function="walkingarea">
        <lane id=":c2r3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="346.50,512.50 344.50,512.50 342.50,514.50 342.50,516.50 343.72,516.39 344.72,516.06 345.50,515.50 346.06,514.72 346.39,513.72"/>
    </edge>
    <edge id=":c2r4_0" function="internal">
        <lane id=":c2r4_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="357.50,701.75 342.50,701.75">
            <neigh lane=":c2r4_5_0"/>
        </lane>
    </edge>
    <edge id=":c2r4_1" function="internal">
        <lane id=":c2r4_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="357.50,701.75 353.45,701.17 353.10,700.96"/>
    </edge>
    <edge id=":c2r4_6" function="internal">
        <lane id=":c2r4_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="353.10,700.96 350.56,699.44 348.83,696.55 348.25,692.50"/>
    </edge>
    <edge id=":c2r4_2" function="internal">
        <lane id=":c2r4_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="351.75,692.50 352.11,695.02 353.19,696.81 354.98,697.89 357.50,698.25"/>
    </edge>
    <edge id=":c2r4_3" function="internal">
        <lane id=":c2r4_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="351.75,692.50 351.17,696.55 349.44,699.44 346.55,701.17 342.50,701.75"/>
    </edge>
    <edge id=":c2r4_4" function="internal">
        <lane id=":c2r4_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="342.50,698.25 345.02,697.89 346.81,696.81 347.00,696.50"/>
    </edge>
    <edge id=":c2r4_5" function="internal">
        <lane id=":c2r4_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="342.50,698.25 357.50,698.25">
            <neigh lane=":c2r4_0_0"/>
        </lane>
    </edge>
    <edge id=":c2r4_7" function="internal">
        <lane id=":c2r4_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="347.00,696.50 347.89,695.02 348.25,692.50"/>
    </edge>
    <edge id=":c2r4_c0" function="crossing" crossingEdges="c2r4_c3r4 c3r4_c2r4">
        <lane id=":c2r4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="355.50,696.50 355.50,703.50" outlineShape="357.50,696.50 357.50,703.50 353.50,703.50 353.50,692.50 353.61,693.72 353.94,694.72 354.50,695.50 355.28,696.06 356.28,696.39"/>
    </edge>
    <edge id=":c2r4_c1" function="crossing" crossingEdges="c2r4_c2r3 c2r3_c2r4">
        <lane id=":c2r4_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="346.50,694.50 353.50,694.50" outlineShape="346.50,692.50 353.50,692.50 357.50,696.50 357.50,694.50 355.50,692.50 353.50,692.50 357.50,696.50 342.50,696.50 343.72,696.39 344.72,696.06 345.50,695.50 346.06,694.72 346.39,693.72"/>
    </edge>
    <edge id=":c2r4_c2" function="crossing" crossingEdges="c2r4_c1r4 c1r4_c2r4">
        <lane id=":c2r4_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="344.50,703.50 344.50,696.50" outlineShape="342.50,703.50 342.50,696.50 346.50,692.50 344.50,692.50 342.50,694.50 342.50,696.50 346.50,692.50 346.50,703.50"/>
    </edge>
    <edge id=":c2r4_w0" function="walkingarea">
        <lane id=":c2r4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="346.50,703.50 342.50,703.50 342.50,705.50 357.50,705.50 357.50,703.50 353.50,703.50"/>
    </edge>
    <edge id=":c2r4_w1" function="walkingarea">
        <lane id=":c2r4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="357.50,696.50 357.50,694.50 355.50,692.50 353.50,692.50 353.61,693.72 353.94,694.72 354.50,695.50 355.28,696.06 356.28,696.39"/>
    </edge>
    <edge id=":c2r4_w2" function="walkingarea">
        <lane id=":c2r4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="346.50,692.50 344.50,692.50 342.50,694.50 342.50,696.50 343.72,696.39 344.72,696.06 345.50,695.50 346.06,694.72 346.39,693.72"/>
    </edge>
    <edge id=":c3r0_0" function="internal">
        <lane id=":c3r0_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="528.25,7.50 527.89,4.98 526.81,3.19 525.02,2.11 522.50,1.75"/>
    </edge>
    <edge id=":c3r0_1" function="internal">
        <lane id=":c3r0_1_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="528.25,7.50 528.83,3.45 530.56,0.56 533.45,-1.17 537.50,-1.75"/>
    </edge>
    <edge id=":c3r0_2" function="internal">
        <lane id=":c3r0_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="537.50,1.75 534.98,2.11 533.19,3.19 533.00,3.50"/>
    </edge>
    <edge id=":c3r0_3" function="internal">
        <lane id=":c3r0_3_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="537.50,1.75 522.50,1.75">
            <neigh lane=":c3r0_4_0"/>
        </lane>
    </edge>
    <edge id=":c3r0_6" function="internal">
        <lane id=":c3r0_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="533.00,3.50 532.11,4.98 531.75,7.50"/>
    </edge>
    <edge id=":c3r0_4" function="internal">
        <lane id=":c3r0_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="522.50,-1.75 537.50,-1.75">
            <neigh lane=":c3r0_3_0"/>
        </lane>
    </edge>
    <edge id=":c3r0_5" function="internal">
        <lane id=":c3r0_5_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="522.50,-1.75 526.55,-1.17 526.90,-0.96"/>
    </edge>
    <edge id=":c3r0_7" function="internal">
        <lane id=":c3r0_7_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="526.90,-0.96 529.44,0.56 531.17,3.45 531.75,7.50"/>
    </edge>
    <edge id=":c3r0_c0" function="crossing" crossingEdges="c3r0_c3r1 c3r1_c3r0">
        <lane id=":c3r0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="533.50,5.50 526.50,5.50" outlineShape="533.50,7.50 526.40,7.50 526.30,7.50 526.50,7.50 526.39,6.28 526.06,5.28 525.50,4.50 524.72,3.94 524.39,3.83 526.50,3.50 533.50,3.50 535.61,3.83 535.28,3.94 534.50,4.50 533.94,5.28 533.61,6.28"/>
    </edge>
    <edge id=":c3r0_c1" function="crossing" crossingEdges="c3r0_c4r0 c4r0_c3r0">
        <lane id=":c3r0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="535.50,-3.50 535.50,3.50" outlineShape="537.50,-3.50 537.50,3.50 536.28,3.61 535.28,3.94 534.50,4.50 533.94,5.28 533.83,5.61 533.50,3.50 533.50,-3.50"/>
    </edge>
    <edge id=":c3r0_c2" function="crossing" crossingEdges="c3r0_c2r0 c2r0_c3r0">
        <lane id=":c3r0_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="524.50,3.50 524.50,-3.50" outlineShape="522.50,3.50 522.50,-3.50 526.50,-3.50 526.50,7.50 526.39,6.28 526.06,5.28 525.50,4.50 524.72,3.94 523.72,3.61"/>
    </edge>
    <edge id=":c3r0_w0" function="walkingarea">
        <lane id=":c3r0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="522.50,3.50 522.50,5.50 524.50,7.50 526.50,7.50 526.39,6.28 526.06,5.28 525.50,4.50 524.72,3.94 523.72,3.61"/>
    </edge>
    <edge id=":c3r0_w1" function="walkingarea">
        <lane id=":c3r0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="533.50,7.50 535.50,7.50 537.50,5.50 537.50,3.50 536.28,3.61 535.28,3.94 534.50,4.50 533.94,5.28 533.61,6.28"/>
    </edge>
    <edge id=":c3r0_w2" function="walkingarea">
        <lane id=":c3r0_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="533.50,-3.50 537.50,-3.50 537.50,-5.50 522.50,-5.50 522.50,-3.50 526.50,-3.50"/>
    </edge>
    <edge id=":c3r1_0" function="internal">
        <lane id=":c3r1_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="528.25,177.50 527.89,174.98 526.81,173.19 525.02,172.11 522.50,171.75"/>
    </edge>
    <edge id=":c3r1_1" function="internal">
        <lane id=":c3r1_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="528.25,177.50 528.25,162.50">
            <neigh lane=":c3r1_7_0"/>
        </lane>
    </edge>
    <edge id=":c3r1_2" function="internal">
        <lane id=":c3r1_2_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="528.25,177.50 529.08,174.22 531.24,171.24 534.22,169.08 537.50,168.25"/>
    </edge>
    <edge id=":c3r1_3" function="internal">
        <lane id=":c3r1_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="537.50,171.75 534.98,172.11 533.19,173.19 533.00,173.50"/>
    </edge>
    <edge id=":c3r1_4" function="internal">
        <lane id=":c3r1_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="537.50,171.75 522.50,171.75">
            <neigh lane=":c3r1_10_0"/>
        </lane>
    </edge>
    <edge id=":c3r1_5" function="internal">
        <lane id=":c3r1_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="537.50,171.75 534.22,170.92 533.31,170.26"/>
    </edge>
    <edge id=":c3r1_12" function="internal">
        <lane id=":c3r1_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="533.00,173.50 532.11,174.98 531.75,177.50"/>
    </edge>
    <edge id=":c3r1_13" function="internal">
        <lane id=":c3r1_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="533.31,170.26 531.24,168.76 529.08,165.78 528.25,162.50"/>
    </edge>
    <edge id=":c3r1_6" function="internal">
        <lane id=":c3r1_6_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="531.75,162.50 532.11,165.02 533.19,166.81 534.98,167.89 537.50,168.25"/>
    </edge>
    <edge id=":c3r1_7" function="internal">
        <lane id=":c3r1_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="531.75,162.50 531.75,177.50">
            <neigh lane=":c3r1_1_0"/>
        </lane>
    </edge>
    <edge id=":c3r1_8" function="internal">
        <lane id=":c3r1_8_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="531.75,162.50 530.92,165.78 528.76,168.76 525.78,170.92 522.50,171.75"/>
    </edge>
    <edge id=":c3r1_9" function="internal">
        <lane id=":c3r1_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="522.50,168.25 525.02,167.89 526.81,166.81 527.00,166.50"/>
    </edge>
    <edge id=":c3r1_10" function="internal">
        <lane id=":c3r1_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="522.50,168.25 537.50,168.25">
            <neigh lane=":c3r1_4_0"/>
        </lane>
    </edge>
    <edge id=":c3r1_11" function="internal">
        <lane id=":c3r1_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="522.50,168.25 525.78,169.08 526.69,169.74"/>
    </edge>
    <edge id=":c3r1_14" function="internal">
        <lane id=":c3r1_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="527.00,166.50 527.89,165.02 528.25,162.50"/>
    </edge>
    <edge id=":c3r1_15" function="internal">
        <lane id=":c3r1_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="526.69,169.74 528.76,171.24 530.92,174.22 531.75,177.50"/>
    </edge>
    <edge id=":c3r1_c0" function="crossing" crossingEdges="c3r1_c3r2 c3r2_c3r1">
        <lane id=":c3r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="533.50,175.50 526.50,175.50" outlineShape="533.50,177.50 526.50,177.50 522.50,173.50 522.50,175.50 524.50,177.50 526.50,177.50 522.50,173.50 537.50,173.50 536.28,173.61 535.28,173.94 534.50,174.50 533.94,175.28 533.61,176.28"/>
    </edge>
    <edge id=":c3r1_c1" function="crossing" crossingEdges="c3r1_c4r1 c4r1_c3r1">
        <lane id=":c3r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="535.50,166.50 535.50,173.50" outlineShape="537.50,166.40 537.50,173.60 533.50,177.50 535.50,177.50 537.50,175.50 537.50,173.50 533.50,177.50 533.50,162.50 533.61,163.72 533.94,164.72 534.50,165.50 535.28,166.06 536.28,166.39"/>
    </edge>
    <edge id=":c3r1_c2" function="crossing" crossingEdges="c3r1_c3r0 c3r0_c3r1">
        <lane id=":c3r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="526.50,164.50 533.50,164.50" outlineShape="526.50,162.50 533.50,162.50 537.50,166.50 537.50,164.50 535.50,162.50 533.50,162.50 537.50,166.50 522.50,166.50 523.72,166.39 524.72,166.06 525.50,165.50 526.06,164.72 526.39,163.72"/>
    </edge>
    <edge id=":c3r1_c3" function="crossing" crossingEdges="c3r1_c2r1 c2r1_c3r1">
        <lane id=":c3r1_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="524.50,173.50 524.50,166.50" outlineShape="522.50,173.60 522.50,166.40 526.50,162.50 524.50,162.50 522.50,164.50 522.50,166.50 526.50,162.50 526.50,177.50 526.39,176.28 526.06,175.28 525.50,174.50 524.72,173.94 523.72,173.61"/>
    </edge>
    <edge id=":c3r1_w0" function="walkingarea">
        <lane id=":c3r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="522.50,173.50 522.50,175.50 524.50,177.50 526.50,177.50 526.39,176.28 526.06,175.28 525.50,174.50 524.72,173.94 523.72,173.61"/>
    </edge>
    <edge id=":c3r1_w1" function="walkingarea">
        <lane id=":c3r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="533.50,177.50 535.50,177.50 537.50,175.50 537.50,173.50 536.28,173.61 535.28,173.94 534.50,174.50 533.94,175.28 533.61,176.28"/>
    </edge>
    <edge id=":c3r1_w2" function="walkingarea">
        <lane id=":c3r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="537.50,166.50 537.50,164.50 535.50,162.50 533.50,162.50 533.61,163.72 533.94,164.72 534.50,165.50 535.28,166.06 536.28,166.39"/>
    </edge>
    <edge id=":c3r1_w3" function="walkingarea">
        <lane id=":c3r1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="526.50,162.50 524.50,162.50 522.50,164.50 522.50,166.50 523.72,166.39 524.72,166.06 525.50,165.50 526.06,164.72 526.39,163.72"/>
    </edge>
    <edge id=":c3r2_0" function="internal">
        <lane id=":c3r2_0_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="528.25,361.50 527.92,358.77 527.00,356.94"/>
    </edge>
    <edge id=":c3r2_1" function="internal">
        <lane id=":c3r2_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="528.25,361.50 528.25,338.50">
            <neigh lane=":c3r2_8_0"/>
        </lane>
    </edge>
    <edge id=":c3r2_2" function="internal">
        <lane id=":c3r2_2_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="528.25,361.50 528.80,355.70 529.07,355.02"/>
    </edge>
    <edge id=":c3r2_14" function="internal">
        <lane id=":c3r2_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="527.00,356.94 526.94,356.81 525.30,355.64 523.00,355.25"/>
    </edge>
    <edge id=":c3r2_15" function="internal">
        <lane id=":c3r2_15_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="529.07,355.02 530.44,351.56 533.17,349.08 537.00,348.25"/>
    </edge>
    <edge id=":c3r2_3" function="internal">
        <lane id=":c3r2_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="537.00,355.25 534.70,355.64 533.06,356.81 532.72,357.50"/>
    </edge>
    <edge id=":c3r2_4" function="internal">
        <lane id=":c3r2_4_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="537.00,355.25 523.00,355.25"/>
        <lane id=":c3r2_4_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="537.00,351.75 523.00,351.75">
            <neigh lane=":c3r2_11_1"/>
        </lane>
    </edge>
    <edge id=":c3r2_6" function="internal">
        <lane id=":c3r2_6_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="537.00,351.75 533.27,350.94"/>
    </edge>
    <edge id=":c3r2_16" function="internal">
        <lane id=":c3r2_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="532.72,357.50 532.08,358.77 531.75,361.50"/>
    </edge>
    <edge id=":c3r2_17" function="internal">
        <lane id=":c3r2_17_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="533.27,350.94 533.17,350.92 530.44,348.44 528.80,344.30 528.25,338.50"/>
    </edge>
    <edge id=":c3r2_7" function="internal">
        <lane id=":c3r2_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="531.75,338.50 532.08,341.23 533.00,343.06"/>
    </edge>
    <edge id=":c3r2_8" function="internal">
        <lane id=":c3r2_8_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="531.75,338.50 531.75,361.50">
            <neigh lane=":c3r2_1_0"/>
        </lane>
    </edge>
    <edge id=":c3r2_9" function="internal">
        <lane id=":c3r2_9_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="531.75,338.50 531.20,344.30 530.93,344.98"/>
    </edge>
    <edge id=":c3r2_18" function="internal">
        <lane id=":c3r2_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="533.00,343.06 533.06,343.19 534.70,344.36 537.00,344.75"/>
    </edge>
    <edge id=":c3r2_19" function="internal">
        <lane id=":c3r2_19_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="530.93,344.98 529.56,348.44 526.83,350.92 523.00,351.75"/>
    </edge>
    <edge id=":c3r2_10" function="internal">
        <lane id=":c3r2_10_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="523.00,344.75 525.30,344.36 526.94,343.19 527.28,342.50"/>
    </edge>
    <edge id=":c3r2_11" function="internal">
        <lane id=":c3r2_11_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="523.00,344.75 537.00,344.75"/>
        <lane id=":c3r2_11_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="523.00,348.25 537.00,348.25">
            <neigh lane=":c3r2_4_1"/>
        </lane>
    </edge>
    <edge id=":c3r2_13" function="internal">
        <lane id=":c3r2_13_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="523.00,348.25 526.73,349.06"/>
    </edge>
    <edge id=":c3r2_20" function="internal">
        <lane id=":c3r2_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="527.28,342.50 527.92,341.23 528.25,338.50"/>
    </edge>
    <edge id=":c3r2_21" function="internal">
        <lane id=":c3r2_21_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="526.73,349.06 526.83,349.08 529.56,351.56 531.20,355.70 531.75,361.50"/>
    </edge>
    <edge id=":c3r2_c0" function="crossing" crossingEdges="c3r2_c3r3 c3r3_c3r2">
        <lane id=":c3r2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="533.50,359.50 526.50,359.50" outlineShape="533.50,361.50 526.50,361.50 526.40,360.13 526.11,359.00 525.62,358.12 524.94,357.50 535.06,357.50 534.38,358.12 533.89,359.00 533.60,360.12"/>
    </edge>
    <edge id=":c3r2_c1" function="crossing" crossingEdges="c3r2_c4r2 c4r2_c3r2">
        <lane id=":c3r2_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="535.00,343.00 535.00,357.00" outlineShape="537.00,343.00 537.00,357.00 535.93,357.13 535.06,357.50 534.38,358.12 533.89,359.00 533.83,359.22 533.00,357.00 533.00,343.00 533.83,340.78 533.89,341.00 534.38,341.88 535.06,342.50 535.93,342.88"/>
    </edge>
    <edge id=":c3r2_c2" function="crossing" crossingEdges="c3r2_c3r1 c3r1_c3r2">
        <lane id=":c3r2_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="526.50,340.50 533.50,340.50" outlineShape="526.50,338.50 533.50,338.50 533.60,339.88 533.89,341.00 534.38,341.88 535.06,342.50 524.94,342.50 525.62,341.88 526.11,341.00 526.40,339.88"/>
    </edge>
    <edge id=":c3r2_c3" function="crossing" crossingEdges="c3r2_mid_r2_b mid_r2_b_c3r2">
        <lane id=":c3r2_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="525.00,357.00 525.00,343.00" outlineShape="523.00,357.00 523.00,343.00 524.07,342.88 524.94,342.50 525.62,341.88 526.11,341.00 526.17,340.78 527.00,343.00 527.00,357.00 526.17,359.22 526.11,359.00 525.62,358.12 524.94,357.50 524.07,357.12"/>
    </edge>
    <edge id=":c3r2_w0" function="walkingarea">
        <lane id=":c3r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="523.00,357.00 523.00,360.00 524.50,361.50 526.50,361.50 526.40,360.13 526.11,359.00 525.62,358.12 524.94,357.50 524.07,357.12"/>
    </edge>
    <edge id=":c3r2_w1" function="walkingarea">
        <lane id=":c3r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="533.50,361.50 535.50,361.50 537.00,360.00 537.00,357.00 535.93,357.13 535.06,357.50 534.38,358.12 533.89,359.00 533.60,360.12"/>
    </edge>
    <edge id=":c3r2_w2" function="walkingarea">
        <lane id=":c3r2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="537.00,343.00 537.00,340.00 535.50,338.50 533.50,338.50 533.60,339.88 533.89,341.00 534.38,341.88 535.06,342.50 535.93,342.88"/>
    </edge>
    <edge id=":c3r2_w3" function="walkingarea">
        <lane id=":c3r2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="526.50,338.50 524.50,338.50 523.00,340.00 523.00,343.00 524.07,342.88 524.94,342.50 525.62,341.88 526.11,341.00 526.40,339.88"/>
    </edge>
    <edge id=":c3r3_0" function="internal">
        <lane id=":c3r3_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="528.25,527.50 527.89,524.98 526.81,523.19 525.02,522.11 522.50,521.75"/>
    </edge>
    <edge id=":c3r3_1" function="internal">
        <lane id=":c3r3_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="528.25,527.50 528.25,512.50">
            <neigh lane=":c3r3_7_0"/>
        </lane>
    </edge>
    <edge id=":c3r3_2" function="internal">
        <lane id=":c3r3_2_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="528.25,527.50 529.08,524.22 531.24,521.24 534.22,519.08 537.50,518.25"/>
    </edge>
    <edge id=":c3r3_3" function="internal">
        <lane id=":c3r3_3_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="537.50,521.75 534.98,522.11 533.19,523.19 533.00,523.50"/>
    </edge>
    <edge id=":c3r3_4" function="internal">
        <lane id=":c3r3_4_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="537.50,521.75 522.50,521.75">
            <neigh lane=":c3r3_10_0"/>
        </lane>
    </edge>
    <edge id=":c3r3_5" function="internal">
        <lane id=":c3r3_5_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="537.50,521.75 534.22,520.92 533.31,520.26"/>
    </edge>
    <edge id=":c3r3_12" function="internal">
        <lane id=":c3r3_12_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="533.00,523.50 532.11,524.98 531.75,527.50"/>
    </edge>
    <edge id=":c3r3_13" function="internal">
        <lane id=":c3r3_13_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="533.31,520.26 531.24,518.76 529.08,515.78 528.25,512.50"/>
    </edge>
    <edge id=":c3r3_6" function="internal">
        <lane id=":c3r3_6_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="531.75,512.50 532.11,515.02 533.19,516.81 534.98,517.89 537.50,518.25"/>
    </edge>
    <edge id=":c3r3_7" function="internal">
        <lane id=":c3r3_7_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="531.75,512.50 531.75,527.50">
            <neigh lane=":c3r3_1_0"/>
        </lane>
    </edge>
    <edge id=":c3r3_8" function="internal">
        <lane id=":c3r3_8_0" index="0" disallow="pedestrian" speed="8.01" length="14.13" width="3.50" shape="531.75,512.50 530.92,515.78 528.76,518.76 525.78,520.92 522.50,521.75"/>
    </edge>
    <edge id=":c3r3_9" function="internal">
        <lane id=":c3r3_9_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="522.50,518.25 525.02,517.89 526.81,516.81 527.00,516.50"/>
    </edge>
    <edge id=":c3r3_10" function="internal">
        <lane id=":c3r3_10_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="522.50,518.25 537.50,518.25">
            <neigh lane=":c3r3_4_0"/>
        </lane>
    </edge>
    <edge id=":c3r3_11" function="internal">
        <lane id=":c3r3_11_0" index="0" disallow="pedestrian" speed="8.01" length="4.50" width="3.50" shape="522.50,518.25 525.78,519.08 526.69,519.74"/>
    </edge>
    <edge id=":c3r3_14" function="internal">
        <lane id=":c3r3_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="527.00,516.50 527.89,515.02 528.25,512.50"/>
    </edge>
    <edge id=":c3r3_15" function="internal">
        <lane id=":c3r3_15_0" index="0" disallow="pedestrian" speed="8.01" length="9.63" width="3.50" shape="526.69,519.74 528.76,521.24 530.92,524.22 531.75,527.50"/>
    </edge>
    <edge id=":c3r3_c0" function="crossing" crossingEdges="c3r3_mid_c3_c mid_c3_c_c3r3">
        <lane id=":c3r3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="533.50,525.50 526.50,525.50" outlineShape="533.50,527.50 526.50,527.50 522.50,523.50 522.50,525.50 524.50,527.50 526.50,527.50 522.50,523.50 537.50,523.50 536.28,523.61 535.28,523.94 534.50,524.50 533.94,525.28 533.61,526.28"/>
    </edge>
    <edge id=":c3r3_c1" function="crossing" crossingEdges="c3r3_c4r3 c4r3_c3r3">
        <lane id=":c3r3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="535.50,516.50 535.50,523.50" outlineShape="537.50,516.50 537.50,523.50 533.50,527.50 535.50,527.50 537.50,525.50 537.50,523.50 533.50,527.50 533.50,512.50 533.61,513.72 533.94,514.72 534.50,515.50 535.28,516.06 536.28,516.39"/>
    </edge>
    <edge id=":c3r3_c2" function="crossing" crossingEdges="c3r3_c3r2 c3r2_c3r3">
        <lane id=":c3r3_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="526.50,514.50 533.50,514.50" outlineShape="526.50,512.50 533.50,512.50 537.50,516.50 537.50,514.50 535.50,512.50 533.50,512.50 537.50,516.50 522.50,516.50 523.72,516.39 524.72,516.06 525.50,515.50 526.06,514.72 526.39,513.72"/>
    </edge>
    <edge id=":c3r3_c3" function="crossing" crossingEdges="c3r3_c2r3 c2r3_c3r3">
        <lane id=":c3r3_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="524.50,523.50 524.50,516.50" outlineShape="522.50,523.50 522.50,516.50 526.50,512.50 524.50,512.50 522.50,514.50 522.50,516.50 526.50,512.50 526.50,527.50 526.39,526.28 526.06,525.28 525.50,524.50 524.72,523.94 523.72,523.61"/>
    </edge>
    <edge id=":c3r3_w0" function="walkingarea">
        <lane id=":c3r3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="522.50,523.50 522.50,525.50 524.50,527.50 526.50,527.50 526.39,526.28 526.06,525.28 525.50,524.50 524.72,523.94 523.72,523.61"/>
    </edge>
    <edge id=":c3r3_w1" function="walkingarea">
        <lane id=":c3r3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="533.50,527.50 535.50,527.50 537.50,525.50 537.50,523.50 536.28,523.61 535.28,523.94 534.50,524.50 533.94,525.28 533.61,526.28"/>
    </edge>
    <edge id=":c3r3_w2" function="walkingarea">
        <lane id=":c3r3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="537.50,516.50 537.50,514.50 535.50,512.50 533.50,512.50 533.61,513.72 533.94,514.72 534.50,515.50 535.28,516.06 536.28,516.39"/>
    </edge>
    <edge id=":c3r3_w3" function="walkingarea">
        <lane id=":c3r3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="526.50,512.50 524.50,512.50 522.50,514.50 522.50,516.50 523.72,516.39 524.72,516.06 525.50,515.50 526.06,514.72 526.39,513.72"/>
    </edge>
    <edge id=":c3r4_0" function="internal">
        <lane id=":c3r4_0_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="537.50,701.75 522.50,701.75">
            <neigh lane=":c3r4_5_0"/>
        </lane>
    </edge>
    <edge id=":c3r4_1" function="internal">
        <lane id=":c3r4_1_0" index="0" disallow="pedestrian" speed="8.22" length="4.50" width="3.50" shape="537.50,701.75 533.45,701.17 533.10,700.96"/>
    </edge>
    <edge id=":c3r4_6" function="internal">
        <lane id=":c3r4_6_0" index="0" disallow="pedestrian" speed="8.22" length="10.42" width="3.50" shape="533.10,700.96 530.56,699.44 528.83,696.55 528.25,692.50"/>
    </edge>
    <edge id=":c3r4_2" function="internal">
        <lane id=":c3r4_2_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="531.75,692.50 532.11,695.02 533.19,696.81 534.98,697.89 537.50,698.25"/>
    </edge>
    <edge id=":c3r4_3" function="internal">
        <lane id=":c3r4_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="531.75,692.50 531.17,696.55 529.44,699.44 526.55,701.17 522.50,701.75"/>
    </edge>
    <edge id=":c3r4_4" function="internal">
        <lane id=":c3r4_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="522.50,698.25 525.02,697.89 526.81,696.81 527.00,696.50"/>
    </edge>
    <edge id=":c3r4_5" function="internal">
        <lane id=":c3r4_5_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="522.50,698.25 537.50,698.25">
            <neigh lane=":c3r4_0_0"/>
        </lane>
    </edge>
    <edge id=":c3r4_7" function="internal">
        <lane id=":c3r4_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="527.00,696.50 527.89,695.02 528.25,692.50"/>
    </edge>
    <edge id=":c3r4_c0" function="crossing" crossingEdges="c3r4_c4r4 c4r4_c3r4">
        <lane id=":c3r4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="535.50,696.50 535.50,703.50" outlineShape="537.50,696.50 537.50,703.50 533.50,703.50 533.50,692.50 533.61,693.72 533.94,694.72 534.50,695.50 535.28,696.06 536.28,696.39"/>
    </edge>
    <edge id=":c3r4_c1" function="crossing" crossingEdges="c3r4_mid_c3_c mid_c3_c_c3r4">
        <lane id=":c3r4_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="526.50,694.50 533.50,694.50" outlineShape="526.50,692.50 533.50,692.50 537.50,696.50 537.50,694.50 535.50,692.50 533.50,692.50 537.50,696.50 522.50,696.50 523.72,696.39 524.72,696.06 525.50,695.50 526.06,694.72 526.39,693.72"/>
    </edge>
    <edge id=":c3r4_c2" function="crossing" crossingEdges="c3r4_c2r4 c2r4_c3r4">
        <lane id=":c3r4_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="524.50,703.50 524.50,696.50" outlineShape="522.50,703.50 522.50,696.50 526.50,692.50 524.50,692.50 522.50,694.50 522.50,696.50 526.50,692.50 526.50,703.50"/>
    </edge>
    <edge id=":c3r4_w0" function="walkingarea">
        <lane id=":c3r4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="526.50,703.50 522.50,703.50 522.50,705.50 537.50,705.50 537.50,703.50 533.50,703.50"/>
    </edge>
    <edge id=":c3r4_w1" function="walkingarea">
        <lane id=":c3r4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="537.50,696.50 537.50,694.50 535.50,692.50 533.50,692.50 533.61,693.72 533.94,694.72 534.50,695.50 535.28,696.06 536.28,696.39"/>
    </edge>
    <edge id=":c3r4_w2" function="walkingarea">
        <lane id=":c3r4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="526.50,692.50 524.50,692.50 522.50,694.50 522.50,696.50 523.72,696.39 524.72,696.06 525.50,695.50 526.06,694.72 526.39,693.72"/>
    </edge>
    <edge id=":c4r0_0" function="internal">
        <lane id=":c4r0_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="694.75,7.00 694.36,4.70 693.19,3.06 692.50,2.72"/>
    </edge>
    <edge id=":c4r0_1" function="internal">
        <lane id=":c4r0_1_0" index="0" disallow="pedestrian" speed="8.94" length="13.87" width="3.50" shape="698.25,7.00 699.08,3.17 701.56,0.44 705.70,-1.20 707.50,-1.37"/>
    </edge>
    <edge id=":c4r0_6" function="internal">
        <lane id=":c4r0_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="692.50,2.72 691.23,2.08 688.50,1.75"/>
    </edge>
    <edge id=":c4r0_7" function="internal">
        <lane id=":c4r0_7_0" index="0" disallow="pedestrian" speed="8.94" length="4.02" width="3.50" shape="707.50,-1.37 711.50,-1.75"/>
    </edge>
    <edge id=":c4r0_2" function="internal">
        <lane id=":c4r0_2_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="711.50,1.75 708.77,2.08 706.94,3.00"/>
    </edge>
    <edge id=":c4r0_3" function="internal">
        <lane id=":c4r0_3_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="711.50,1.75 688.50,1.75">
            <neigh lane=":c4r0_4_0"/>
        </lane>
    </edge>
    <edge id=":c4r0_8" function="internal">
        <lane id=":c4r0_8_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="706.94,3.00 706.81,3.06 705.64,4.70 705.25,7.00"/>
    </edge>
    <edge id=":c4r0_4" function="internal">
        <lane id=":c4r0_4_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="688.50,-1.75 711.50,-1.75">
            <neigh lane=":c4r0_3_0"/>
        </lane>
    </edge>
    <edge id=":c4r0_5" function="internal">
        <lane id=":c4r0_5_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="688.50,-1.75 694.30,-1.20 694.98,-0.93"/>
    </edge>
    <edge id=":c4r0_9" function="internal">
        <lane id=":c4r0_9_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="694.98,-0.93 698.44,0.44 700.92,3.17 701.75,7.00"/>
    </edge>
    <edge id=":c4r0_c0" function="crossing" crossingEdges="c4r0_c4r1 c4r1_c4r0">
        <lane id=":c4r0_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="707.00,5.00 693.00,5.00" outlineShape="707.00,7.00 693.00,7.00 692.88,5.93 692.50,5.06 691.88,4.38 691.00,3.89 690.78,3.83 693.00,3.00 707.00,3.00 709.22,3.83 709.00,3.89 708.12,4.38 707.50,5.06 707.12,5.93"/>
    </edge>
    <edge id=":c4r0_c1" function="crossing" crossingEdges="c4r0_c5r0 c5r0_c4r0">
        <lane id=":c4r0_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="709.50,-3.50 709.50,3.50" outlineShape="711.50,-3.50 711.50,3.60 711.50,3.50 710.13,3.60 709.00,3.89 708.12,4.38 707.50,5.06 707.50,-3.50"/>
    </edge>
    <edge id=":c4r0_c2" function="crossing" crossingEdges="c4r0_c3r0 c3r0_c4r0">
        <lane id=":c4r0_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="690.50,3.50 690.50,-3.50" outlineShape="688.50,3.50 688.50,-3.50 692.50,-3.50 692.50,5.06 691.88,4.38 691.00,3.89 689.88,3.60"/>
    </edge>
    <edge id=":c4r0_w0" function="walkingarea">
        <lane id=":c4r0_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="688.50,3.50 688.50,5.50 690.00,7.00 693.00,7.00 692.88,5.93 692.50,5.06 691.88,4.38 691.00,3.89 689.88,3.60"/>
    </edge>
    <edge id=":c4r0_w1" function="walkingarea">
        <lane id=":c4r0_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="707.00,7.00 710.00,7.00 711.50,5.50 711.50,3.50 710.13,3.60 709.00,3.89 708.12,4.38 707.50,5.06 707.12,5.93"/>
    </edge>
    <edge id=":c4r0_w2" function="walkingarea">
        <lane id=":c4r0_w2_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="707.50,-3.50 711.50,-3.50 711.50,-5.50 688.50,-5.50 688.50,-3.50 692.50,-3.50"/>
    </edge>
    <edge id=":c4r1_0" function="internal">
        <lane id=":c4r1_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="694.75,177.00 694.36,174.70 693.19,173.06 692.50,172.72"/>
    </edge>
    <edge id=":c4r1_1" function="internal">
        <lane id=":c4r1_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="694.75,177.00 694.75,163.00"/>
        <lane id=":c4r1_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="698.25,177.00 698.25,163.00">
            <neigh lane=":c4r1_8_1"/>
        </lane>
    </edge>
    <edge id=":c4r1_3" function="internal">
        <lane id=":c4r1_3_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="698.25,177.00 699.06,173.27"/>
    </edge>
    <edge id=":c4r1_14" function="internal">
        <lane id=":c4r1_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="692.50,172.72 691.23,172.08 688.50,171.75"/>
    </edge>
    <edge id=":c4r1_15" function="internal">
        <lane id=":c4r1_15_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="699.06,173.27 699.08,173.17 701.56,170.44 705.70,168.80 711.50,168.25"/>
    </edge>
    <edge id=":c4r1_4" function="internal">
        <lane id=":c4r1_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="711.50,171.75 708.77,172.08 706.94,173.00"/>
    </edge>
    <edge id=":c4r1_5" function="internal">
        <lane id=":c4r1_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="711.50,171.75 688.50,171.75">
            <neigh lane=":c4r1_12_0"/>
        </lane>
    </edge>
    <edge id=":c4r1_6" function="internal">
        <lane id=":c4r1_6_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="711.50,171.75 705.70,171.20 705.02,170.93"/>
    </edge>
    <edge id=":c4r1_16" function="internal">
        <lane id=":c4r1_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="706.94,173.00 706.81,173.06 705.64,174.70 705.25,177.00"/>
    </edge>
    <edge id=":c4r1_17" function="internal">
        <lane id=":c4r1_17_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="705.02,170.93 701.56,169.56 699.08,166.83 698.25,163.00"/>
    </edge>
    <edge id=":c4r1_7" function="internal">
        <lane id=":c4r1_7_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="705.25,163.00 705.64,165.30 706.81,166.94 707.50,167.28"/>
    </edge>
    <edge id=":c4r1_8" function="internal">
        <lane id=":c4r1_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="705.25,163.00 705.25,177.00"/>
        <lane id=":c4r1_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="701.75,163.00 701.75,177.00">
            <neigh lane=":c4r1_1_1"/>
        </lane>
    </edge>
    <edge id=":c4r1_10" function="internal">
        <lane id=":c4r1_10_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="701.75,163.00 700.94,166.73"/>
    </edge>
    <edge id=":c4r1_18" function="internal">
        <lane id=":c4r1_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="707.50,167.28 708.77,167.92 711.50,168.25"/>
    </edge>
    <edge id=":c4r1_19" function="internal">
        <lane id=":c4r1_19_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="700.94,166.73 700.92,166.83 698.44,169.56 694.30,171.20 688.50,171.75"/>
    </edge>
    <edge id=":c4r1_11" function="internal">
        <lane id=":c4r1_11_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="688.50,168.25 691.23,167.92 693.06,167.00"/>
    </edge>
    <edge id=":c4r1_12" function="internal">
        <lane id=":c4r1_12_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="688.50,168.25 711.50,168.25">
            <neigh lane=":c4r1_5_0"/>
        </lane>
    </edge>
    <edge id=":c4r1_13" function="internal">
        <lane id=":c4r1_13_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="688.50,168.25 694.30,168.80 694.98,169.07"/>
    </edge>
    <edge id=":c4r1_20" function="internal">
        <lane id=":c4r1_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="693.06,167.00 693.19,166.94 694.36,165.30 694.75,163.00"/>
    </edge>
    <edge id=":c4r1_21" function="internal">
        <lane id=":c4r1_21_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="694.98,169.07 698.44,170.44 700.92,173.17 701.75,177.00"/>
    </edge>
    <edge id=":c4r1_c0" function="crossing" crossingEdges="c4r1_c4r2 c4r2_c4r1">
        <lane id=":c4r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="707.00,175.00 693.00,175.00" outlineShape="707.00,177.00 693.00,177.00 692.88,175.93 692.50,175.06 691.88,174.38 691.00,173.89 690.78,173.83 693.00,173.00 707.00,173.00 709.22,173.83 709.00,173.89 708.12,174.38 707.50,175.06 707.12,175.93"/>
    </edge>
    <edge id=":c4r1_c1" function="crossing" crossingEdges="c4r1_c5r1 c5r1_c4r1">
        <lane id=":c4r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="709.50,166.50 709.50,173.50" outlineShape="711.50,166.40 711.50,173.60 710.13,173.60 709.00,173.89 708.12,174.38 707.50,175.06 707.50,164.94 708.12,165.62 709.00,166.11 710.12,166.40"/>
    </edge>
    <edge id=":c4r1_c2" function="crossing" crossingEdges="c4r1_c4r0 c4r0_c4r1">
        <lane id=":c4r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="693.00,165.00 707.00,165.00" outlineShape="693.00,163.00 707.00,163.00 707.13,164.07 707.50,164.94 708.12,165.62 709.00,166.11 709.22,166.17 707.00,167.00 693.00,167.00 690.78,166.17 691.00,166.11 691.88,165.62 692.50,164.94 692.88,164.07"/>
    </edge>
    <edge id=":c4r1_c3" function="crossing" crossingEdges="c4r1_c3r1 c3r1_c4r1">
        <lane id=":c4r1_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="690.50,173.50 690.50,166.50" outlineShape="688.50,173.60 688.50,166.40 689.88,166.40 691.00,166.11 691.88,165.62 692.50,164.94 692.50,175.06 691.88,174.38 691.00,173.89 689.88,173.60"/>
    </edge>
    <edge id=":c4r1_w0" function="walkingarea">
        <lane id=":c4r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="688.50,173.50 688.50,175.50 690.00,177.00 693.00,177.00 692.88,175.93 692.50,175.06 691.88,174.38 691.00,173.89 689.88,173.60"/>
    </edge>
    <edge id=":c4r1_w1" function="walkingarea">
        <lane id=":c4r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="707.00,177.00 710.00,177.00 711.50,175.50 711.50,173.50 710.13,173.60 709.00,173.89 708.12,174.38 707.50,175.06 707.12,175.93"/>
    </edge>
    <edge id=":c4r1_w2" function="walkingarea">
        <lane id=":c4r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="711.50,166.50 711.50,164.50 710.00,163.00 707.00,163.00 707.13,164.07 707.50,164.94 708.12,165.62 709.00,166.11 710.12,166.40"/>
    </edge>
    <edge id=":c4r1_w3" function="walkingarea">
        <lane id=":c4r1_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="693.00,163.00 690.00,163.00 688.50,164.50 688.50,166.50 689.88,166.40 691.00,166.11 691.88,165.62 692.50,164.94 692.88,164.07"/>
    </edge>
    <edge id=":c4r2_0" function="internal">
        <lane id=":c4r2_0_0" index="0" disallow="pedestrian" speed="6.87" length="5.84" width="3.50" shape="694.75,361.50 694.36,358.77 693.19,356.81 692.50,356.40"/>
    </edge>
    <edge id=":c4r2_1" function="internal">
        <lane id=":c4r2_1_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="694.75,361.50 694.75,338.50"/>
        <lane id=":c4r2_1_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="698.25,361.50 698.25,338.50">
            <neigh lane=":c4r2_9_1"/>
        </lane>
    </edge>
    <edge id=":c4r2_3" function="internal">
        <lane id=":c4r2_3_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="698.25,361.50 699.08,355.70"/>
    </edge>
    <edge id=":c4r2_16" function="internal">
        <lane id=":c4r2_16_0" index="0" disallow="pedestrian" speed="6.87" length="4.24" width="3.50" shape="692.50,356.40 691.23,355.64 688.50,355.25"/>
    </edge>
    <edge id=":c4r2_17" function="internal">
        <lane id=":c4r2_17_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="699.08,355.70 701.56,351.56 705.70,349.08 711.50,348.25"/>
    </edge>
    <edge id=":c4r2_4" function="internal">
        <lane id=":c4r2_4_0" index="0" disallow="pedestrian" speed="6.87" length="5.84" width="3.50" shape="711.50,355.25 708.77,355.64 706.81,356.81 706.40,357.50"/>
    </edge>
    <edge id=":c4r2_5" function="internal">
        <lane id=":c4r2_5_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="711.50,355.25 688.50,355.25"/>
        <lane id=":c4r2_5_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="711.50,351.75 688.50,351.75">
            <neigh lane=":c4r2_13_1"/>
        </lane>
    </edge>
    <edge id=":c4r2_7" function="internal">
        <lane id=":c4r2_7_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="711.50,351.75 705.70,350.92"/>
    </edge>
    <edge id=":c4r2_18" function="internal">
        <lane id=":c4r2_18_0" index="0" disallow="pedestrian" speed="6.87" length="4.24" width="3.50" shape="706.40,357.50 705.64,358.77 705.25,361.50"/>
    </edge>
    <edge id=":c4r2_19" function="internal">
        <lane id=":c4r2_19_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="705.70,350.92 701.56,348.44 699.08,344.30 698.25,338.50"/>
    </edge>
    <edge id=":c4r2_8" function="internal">
        <lane id=":c4r2_8_0" index="0" disallow="pedestrian" speed="6.87" length="5.84" width="3.50" shape="705.25,338.50 705.64,341.23 706.81,343.19 707.50,343.60"/>
    </edge>
    <edge id=":c4r2_9" function="internal">
        <lane id=":c4r2_9_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="705.25,338.50 705.25,361.50"/>
        <lane id=":c4r2_9_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="701.75,338.50 701.75,361.50">
            <neigh lane=":c4r2_1_1"/>
        </lane>
    </edge>
    <edge id=":c4r2_11" function="internal">
        <lane id=":c4r2_11_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="701.75,338.50 700.92,344.30"/>
    </edge>
    <edge id=":c4r2_20" function="internal">
        <lane id=":c4r2_20_0" index="0" disallow="pedestrian" speed="6.87" length="4.24" width="3.50" shape="707.50,343.60 708.77,344.36 711.50,344.75"/>
    </edge>
    <edge id=":c4r2_21" function="internal">
        <lane id=":c4r2_21_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="700.92,344.30 698.44,348.44 694.30,350.92 688.50,351.75"/>
    </edge>
    <edge id=":c4r2_12" function="internal">
        <lane id=":c4r2_12_0" index="0" disallow="pedestrian" speed="6.87" length="5.84" width="3.50" shape="688.50,344.75 691.23,344.36 693.19,343.19 693.60,342.50"/>
    </edge>
    <edge id=":c4r2_13" function="internal">
        <lane id=":c4r2_13_0" index="0" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="688.50,344.75 711.50,344.75"/>
        <lane id=":c4r2_13_1" index="1" disallow="pedestrian" speed="13.89" length="23.00" width="3.50" shape="688.50,348.25 711.50,348.25">
            <neigh lane=":c4r2_5_1"/>
        </lane>
    </edge>
    <edge id=":c4r2_15" function="internal">
        <lane id=":c4r2_15_0" index="0" disallow="pedestrian" speed="9.73" length="5.86" width="3.50" shape="688.50,348.25 694.30,349.08"/>
    </edge>
    <edge id=":c4r2_22" function="internal">
        <lane id=":c4r2_22_0" index="0" disallow="pedestrian" speed="6.87" length="4.24" width="3.50" shape="693.60,342.50 694.36,341.23 694.75,338.50"/>
    </edge>
    <edge id=":c4r2_23" function="internal">
        <lane id=":c4r2_23_0" index="0" disallow="pedestrian" speed="9.73" length="15.51" width="3.50" shape="694.30,349.08 698.44,351.56 700.92,355.70 701.75,361.50"/>
    </edge>
    <edge id=":c4r2_c0" function="crossing" crossingEdges="c4r2_c4r3 c4r3_c4r2">
        <lane id=":c4r2_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="707.00,359.50 693.00,359.50" outlineShape="707.00,361.50 693.00,361.50 692.88,360.13 692.50,359.00 691.88,358.12 691.00,357.50 709.00,357.50 708.12,358.12 707.50,359.00 707.12,360.12"/>
    </edge>
    <edge id=":c4r2_c1" function="crossing" crossingEdges="c4r2_c5r2 c5r2_c4r2">
        <lane id=":c4r2_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="709.50,343.00 709.50,357.00" outlineShape="711.50,343.00 711.50,357.00 710.13,357.13 709.00,357.50 708.12,358.12 707.50,359.00 707.50,341.00 708.12,341.88 709.00,342.50 710.12,342.88"/>
    </edge>
    <edge id=":c4r2_c2" function="crossing" crossingEdges="c4r2_c4r1 c4r1_c4r2">
        <lane id=":c4r2_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="693.00,340.50 707.00,340.50" outlineShape="693.00,338.50 707.00,338.50 707.13,339.88 707.50,341.00 708.12,341.88 709.00,342.50 691.00,342.50 691.88,341.88 692.50,341.00 692.88,339.88"/>
    </edge>
    <edge id=":c4r2_c3" function="crossing" crossingEdges="c4r2_c3r2 c3r2_c4r2">
        <lane id=":c4r2_c3_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="690.50,357.00 690.50,343.00" outlineShape="688.50,357.00 688.50,343.00 689.88,342.88 691.00,342.50 691.88,341.88 692.50,341.00 692.50,359.00 691.88,358.12 691.00,357.50 689.88,357.12"/>
    </edge>
    <edge id=":c4r2_w0" function="walkingarea">
        <lane id=":c4r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="688.50,357.00 688.50,360.00 690.00,361.50 693.00,361.50 692.88,360.13 692.50,359.00 691.88,358.12 691.00,357.50 689.88,357.12"/>
    </edge>
    <edge id=":c4r2_w1" function="walkingarea">
        <lane id=":c4r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="707.00,361.50 710.00,361.50 711.50,360.00 711.50,357.00 710.13,357.13 709.00,357.50 708.12,358.12 707.50,359.00 707.12,360.12"/>
    </edge>
    <edge id=":c4r2_w2" function="walkingarea">
        <lane id=":c4r2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="711.50,343.00 711.50,340.00 710.00,338.50 707.00,338.50 707.13,339.88 707.50,341.00 708.12,341.88 709.00,342.50 710.12,342.88"/>
    </edge>
    <edge id=":c4r2_w3" function="walkingarea">
        <lane id=":c4r2_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="693.00,338.50 690.00,338.50 688.50,340.00 688.50,343.00 689.88,342.88 691.00,342.50 691.88,341.88 692.50,341.00 692.88,339.88"/>
    </edge>
    <edge id=":c4r3_0" function="internal">
        <lane id=":c4r3_0_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="694.75,527.00 694.36,524.70 693.19,523.06 692.50,522.72"/>
    </edge>
    <edge id=":c4r3_1" function="internal">
        <lane id=":c4r3_1_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="694.75,527.00 694.75,513.00"/>
        <lane id=":c4r3_1_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="698.25,527.00 698.25,513.00">
            <neigh lane=":c4r3_8_1"/>
        </lane>
    </edge>
    <edge id=":c4r3_3" function="internal">
        <lane id=":c4r3_3_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="698.25,527.00 699.06,523.27"/>
    </edge>
    <edge id=":c4r3_14" function="internal">
        <lane id=":c4r3_14_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="692.50,522.72 691.23,522.08 688.50,521.75"/>
    </edge>
    <edge id=":c4r3_15" function="internal">
        <lane id=":c4r3_15_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="699.06,523.27 699.08,523.17 701.56,520.44 705.70,518.80 711.50,518.25"/>
    </edge>
    <edge id=":c4r3_4" function="internal">
        <lane id=":c4r3_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="711.50,521.75 708.77,522.08 706.94,523.00"/>
    </edge>
    <edge id=":c4r3_5" function="internal">
        <lane id=":c4r3_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="711.50,521.75 688.50,521.75">
            <neigh lane=":c4r3_12_0"/>
        </lane>
    </edge>
    <edge id=":c4r3_6" function="internal">
        <lane id=":c4r3_6_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="711.50,521.75 705.70,521.20 705.02,520.93"/>
    </edge>
    <edge id=":c4r3_16" function="internal">
        <lane id=":c4r3_16_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="706.94,523.00 706.81,523.06 705.64,524.70 705.25,527.00"/>
    </edge>
    <edge id=":c4r3_17" function="internal">
        <lane id=":c4r3_17_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="705.02,520.93 701.56,519.56 699.08,516.83 698.25,513.00"/>
    </edge>
    <edge id=":c4r3_7" function="internal">
        <lane id=":c4r3_7_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="705.25,513.00 705.64,515.30 706.81,516.94 707.50,517.28"/>
    </edge>
    <edge id=":c4r3_8" function="internal">
        <lane id=":c4r3_8_0" index="0" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="705.25,513.00 705.25,527.00"/>
        <lane id=":c4r3_8_1" index="1" disallow="pedestrian" speed="13.89" length="14.00" width="3.50" shape="701.75,513.00 701.75,527.00">
            <neigh lane=":c4r3_1_1"/>
        </lane>
    </edge>
    <edge id=":c4r3_10" function="internal">
        <lane id=":c4r3_10_0" index="0" disallow="pedestrian" speed="8.94" length="3.81" width="3.50" shape="701.75,513.00 700.94,516.73"/>
    </edge>
    <edge id=":c4r3_18" function="internal">
        <lane id=":c4r3_18_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="707.50,517.28 708.77,517.92 711.50,518.25"/>
    </edge>
    <edge id=":c4r3_19" function="internal">
        <lane id=":c4r3_19_0" index="0" disallow="pedestrian" speed="8.94" length="14.07" width="3.50" shape="700.94,516.73 700.92,516.83 698.44,519.56 694.30,521.20 688.50,521.75"/>
    </edge>
    <edge id=":c4r3_11" function="internal">
        <lane id=":c4r3_11_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="688.50,518.25 691.23,517.92 693.06,517.00"/>
    </edge>
    <edge id=":c4r3_12" function="internal">
        <lane id=":c4r3_12_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="688.50,518.25 711.50,518.25">
            <neigh lane=":c4r3_5_0"/>
        </lane>
    </edge>
    <edge id=":c4r3_13" function="internal">
        <lane id=":c4r3_13_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="688.50,518.25 694.30,518.80 694.98,519.07"/>
    </edge>
    <edge id=":c4r3_20" function="internal">
        <lane id=":c4r3_20_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="693.06,517.00 693.19,516.94 694.36,515.30 694.75,513.00"/>
    </edge>
    <edge id=":c4r3_21" function="internal">
        <lane id=":c4r3_21_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="694.98,519.07 698.44,520.44 700.92,523.17 701.75,527.00"/>
    </edge>
    <edge id=":c4r3_c0" function="crossing" crossingEdges="c4r3_c4r4 c4r4_c4r3">
        <lane id=":c4r3_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="707.00,525.00 693.00,525.00" outlineShape="707.00,527.00 693.00,527.00 692.88,525.93 692.50,525.06 691.88,524.38 691.00,523.89 690.78,523.83 693.00,523.00 707.00,523.00 709.22,523.83 709.00,523.89 708.12,524.38 707.50,525.06 707.12,525.93"/>
    </edge>
    <edge id=":c4r3_c1" function="crossing" crossingEdges="c4r3_mid_r3_d mid_r3_d_c4r3">
        <lane id=":c4r3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="709.50,516.50 709.50,523.50" outlineShape="711.50,516.50 711.50,523.50 710.13,523.60 709.00,523.89 708.12,524.38 707.50,525.06 707.50,514.94 708.12,515.62 709.00,516.11 710.12,516.40"/>
    </edge>
    <edge id=":c4r3_c2" function="crossing" crossingEdges="c4r3_c4r2 c4r2_c4r3">
        <lane id=":c4r3_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="693.00,515.00 707.00,515.00" outlineShape="693.00,513.00 707.00,513.00 707.13,514.07 707.50,514.94 708.12,515.62 709.00,516.11 709.22,516.17 707.00,517.00 693.00,517.00 690.78,516.17 691.00,516.11 691.88,515.62 692.50,514.94 692.88,514.07"/>
    </edge>
    <edge id=":c4r3_c3" function="crossing" crossingEdges="c4r3_c3r3 c3r3_c4r3">
        <lane id=":c4r3_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="690.50,523.50 690.50,516.50" outlineShape="688.50,523.50 688.50,516.50 689.88,516.40 691.00,516.11 691.88,515.62 692.50,514.94 692.50,525.06 691.88,524.38 691.00,523.89 689.88,523.60"/>
    </edge>
    <edge id=":c4r3_w0" function="walkingarea">
        <lane id=":c4r3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="688.50,523.50 688.50,525.50 690.00,527.00 693.00,527.00 692.88,525.93 692.50,525.06 691.88,524.38 691.00,523.89 689.88,523.60"/>
    </edge>
    <edge id=":c4r3_w1" function="walkingarea">
        <lane id=":c4r3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="707.00,527.00 710.00,527.00 711.50,525.50 711.50,523.50 710.13,523.60 709.00,523.89 708.12,524.38 707.50,525.06 707.12,525.93"/>
    </edge>
    <edge id=":c4r3_w2" function="walkingarea">
        <lane id=":c4r3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="711.50,516.50 711.50,514.50 710.00,513.00 707.00,513.00 707.13,514.07 707.50,514.94 708.12,515.62 709.00,516.11 710.12,516.40"/>
    </edge>
    <edge id=":c4r3_w3" function="walkingarea">
        <lane id=":c4r3_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="693.00,513.00 690.00,513.00 688.50,514.50 688.50,516.50 689.88,516.40 691.00,516.11 691.88,515.62 692.50,514.94 692.88,514.07"/>
    </edge>
    <edge id=":c4r4_0" function="internal">
        <lane id=":c4r4_0_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="711.50,701.75 688.50,701.75">
            <neigh lane=":c4r4_5_0"/>
        </lane>
    </edge>
    <edge id=":c4r4_1" function="internal">
        <lane id=":c4r4_1_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="711.50,701.75 705.70,701.20 705.02,700.93"/>
    </edge>
    <edge id=":c4r4_6" function="internal">
        <lane id=":c4r4_6_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="705.02,700.93 701.56,699.56 699.08,696.83 698.25,693.00"/>
    </edge>
    <edge id=":c4r4_2" function="internal">
        <lane id=":c4r4_2_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="705.25,693.00 705.64,695.30 706.81,696.94 707.50,697.28"/>
    </edge>
    <edge id=":c4r4_3" function="internal">
        <lane id=":c4r4_3_0" index="0" disallow="pedestrian" speed="8.94" length="13.87" width="3.50" shape="701.75,693.00 700.92,696.83 698.44,699.56 694.30,701.20 692.50,701.37"/>
    </edge>
    <edge id=":c4r4_7" function="internal">
        <lane id=":c4r4_7_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="707.50,697.28 708.77,697.92 711.50,698.25"/>
    </edge>
    <edge id=":c4r4_8" function="internal">
        <lane id=":c4r4_8_0" index="0" disallow="pedestrian" speed="8.94" length="4.02" width="3.50" shape="692.50,701.37 688.50,701.75"/>
    </edge>
    <edge id=":c4r4_4" function="internal">
        <lane id=":c4r4_4_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="688.50,698.25 691.23,697.92 693.06,697.00"/>
    </edge>
    <edge id=":c4r4_5" function="internal">
        <lane id=":c4r4_5_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="688.50,698.25 711.50,698.25">
            <neigh lane=":c4r4_0_0"/>
        </lane>
    </edge>
    <edge id=":c4r4_9" function="internal">
        <lane id=":c4r4_9_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="693.06,697.00 693.19,696.94 694.36,695.30 694.75,693.00"/>
    </edge>
    <edge id=":c4r4_c0" function="crossing" crossingEdges="c4r4_c5r4 c5r4_c4r4">
        <lane id=":c4r4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="709.50,696.50 709.50,703.50" outlineShape="711.50,696.50 711.50,703.50 707.50,703.50 707.50,694.94 708.12,695.62 709.00,696.11 710.12,696.40"/>
    </edge>
    <edge id=":c4r4_c1" function="crossing" crossingEdges="c4r4_c4r3 c4r3_c4r4">
        <lane id=":c4r4_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="693.00,695.00 707.00,695.00" outlineShape="693.00,693.00 707.00,693.00 707.13,694.07 707.50,694.94 708.12,695.62 709.00,696.11 709.22,696.17 707.00,697.00 693.00,697.00 690.78,696.17 691.00,696.11 691.88,695.62 692.50,694.94 692.88,694.07"/>
    </edge>
    <edge id=":c4r4_c2" function="crossing" crossingEdges="c4r4_c3r4 c3r4_c4r4">
        <lane id=":c4r4_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="690.50,703.50 690.50,696.50" outlineShape="688.50,703.50 688.50,696.50 689.88,696.40 691.00,696.11 691.88,695.62 692.50,694.94 692.50,703.50"/>
    </edge>
    <edge id=":c4r4_w0" function="walkingarea">
        <lane id=":c4r4_w0_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="692.50,703.50 688.50,703.50 688.50,705.50 711.50,705.50 711.50,703.50 707.50,703.50"/>
    </edge>
    <edge id=":c4r4_w1" function="walkingarea">
        <lane id=":c4r4_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="711.50,696.50 711.50,694.50 710.00,693.00 707.00,693.00 707.13,694.07 707.50,694.94 708.12,695.62 709.00,696.11 710.12,696.40"/>
    </edge>
    <edge id=":c4r4_w2" function="walkingarea">
        <lane id=":c4r4_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="693.00,693.00 690.00,693.00 688.50,694.50 688.50,696.50 689.88,696.40 691.00,696.11 691.88,695.62 692.50,694.94 692.88,694.07"/>
    </edge>
    <edge id=":c5r0_0" function="internal">
        <lane id=":c5r0_0_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="878.25,5.50 878.02,3.86 877.31,2.69 876.14,1.98 874.50,1.75"/>
    </edge>
    <edge id=":c5r0_1" function="internal">
        <lane id=":c5r0_1_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="874.50,-1.75 877.67,-1.30 879.94,0.06 881.30,2.33 881.75,5.50"/>
    </edge>
    <edge id=":c5r0_c0" function="crossing" crossingEdges="c5r0_c5r1 c5r1_c5r0">
        <lane id=":c5r0_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="883.50,3.50 876.50,3.50" outlineShape="883.50,5.50 876.50,5.50 874.50,3.50 874.50,5.50 876.45,5.50 876.50,1.50 883.50,1.50 884.98,1.50 884.28,-0.61 882.75,-2.75 880.61,-4.28 877.86,-5.19 874.50,-5.50 874.50,-3.50 877.25,-3.25 879.50,-2.50 881.25,-1.25 882.50,0.50 883.25,2.75"/>
    </edge>
    <edge id=":c5r0_w0" function="walkingarea">
        <lane id=":c5r0_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="874.50,3.50 874.50,5.50 876.50,5.50 876.44,4.89 876.28,4.39 876.00,4.00 875.61,3.72 875.11,3.56"/>
    </edge>
    <edge id=":c5r0_w1" function="walkingarea">
        <lane id=":c5r0_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="883.50,5.50 885.50,5.50 885.19,2.14 884.28,-0.61 882.75,-2.75 880.61,-4.28 877.86,-5.19 874.50,-5.50 874.50,-3.50 877.25,-3.25 879.50,-2.50 881.25,-1.25 882.50,0.50 883.25,2.75"/>
    </edge>
    <edge id=":c5r1_0" function="internal">
        <lane id=":c5r1_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="878.25,177.50 877.89,174.98 876.81,173.19 875.02,172.11 872.50,171.75"/>
    </edge>
    <edge id=":c5r1_1" function="internal">
        <lane id=":c5r1_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="878.25,177.50 878.25,162.50">
            <neigh lane=":c5r1_2_0"/>
        </lane>
    </edge>
    <edge id=":c5r1_2" function="internal">
        <lane id=":c5r1_2_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="881.75,162.50 881.75,177.50">
            <neigh lane=":c5r1_1_0"/>
        </lane>
    </edge>
    <edge id=":c5r1_3" function="internal">
        <lane id=":c5r1_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="881.75,162.50 881.17,166.55 879.44,169.44 876.55,171.17 872.50,171.75"/>
    </edge>
    <edge id=":c5r1_4" function="internal">
        <lane id=":c5r1_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="872.50,168.25 875.02,167.89 876.81,166.81 877.00,166.50"/>
    </edge>
    <edge id=":c5r1_5" function="internal">
        <lane id=":c5r1_5_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="872.50,168.25 876.55,168.83 879.44,170.56 881.17,173.45 881.75,177.50"/>
    </edge>
    <edge id=":c5r1_6" function="internal">
        <lane id=":c5r1_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="877.00,166.50 877.89,165.02 878.25,162.50"/>
    </edge>
    <edge id=":c5r1_c0" function="crossing" crossingEdges="c5r1_c5r2 c5r2_c5r1">
        <lane id=":c5r1_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="883.50,175.50 876.50,175.50" outlineShape="883.50,177.50 876.50,177.50 872.50,173.50 872.50,175.50 874.50,177.50 876.50,177.50 872.50,173.50 883.50,173.50"/>
    </edge>
    <edge id=":c5r1_c1" function="crossing" crossingEdges="c5r1_c5r0 c5r0_c5r1">
        <lane id=":c5r1_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="876.50,164.50 883.50,164.50" outlineShape="876.50,162.50 883.50,162.50 883.50,166.50 872.50,166.50 873.72,166.39 874.72,166.06 875.50,165.50 876.06,164.72 876.39,163.72"/>
    </edge>
    <edge id=":c5r1_c2" function="crossing" crossingEdges="c5r1_c4r1 c4r1_c5r1">
        <lane id=":c5r1_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="874.50,173.50 874.50,166.50" outlineShape="872.50,173.60 872.50,166.40 876.50,162.50 874.50,162.50 872.50,164.50 872.50,166.50 876.50,162.50 876.50,177.50 876.39,176.28 876.06,175.28 875.50,174.50 874.72,173.94 873.72,173.61"/>
    </edge>
    <edge id=":c5r1_w0" function="walkingarea">
        <lane id=":c5r1_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="872.50,173.50 872.50,175.50 874.50,177.50 876.50,177.50 876.39,176.28 876.06,175.28 875.50,174.50 874.72,173.94 873.72,173.61"/>
    </edge>
    <edge id=":c5r1_w1" function="walkingarea">
        <lane id=":c5r1_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="883.50,173.50 883.50,177.50 885.50,177.50 885.50,162.50 883.50,162.50 883.50,166.50"/>
    </edge>
    <edge id=":c5r1_w2" function="walkingarea">
        <lane id=":c5r1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="876.50,162.50 874.50,162.50 872.50,164.50 872.50,166.50 873.72,166.39 874.72,166.06 875.50,165.50 876.06,164.72 876.39,163.72"/>
    </edge>
    <edge id=":c5r2_0" function="internal">
        <lane id=":c5r2_0_0" index="0" disallow="pedestrian" speed="6.62" length="4.80" width="3.50" shape="878.25,361.50 877.92,358.77 877.00,356.94"/>
    </edge>
    <edge id=":c5r2_1" function="internal">
        <lane id=":c5r2_1_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="878.25,361.50 878.25,338.50">
            <neigh lane=":c5r2_2_0"/>
        </lane>
    </edge>
    <edge id=":c5r2_6" function="internal">
        <lane id=":c5r2_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.48" width="3.50" shape="877.00,356.94 876.94,356.81 875.30,355.64 873.00,355.25"/>
    </edge>
    <edge id=":c5r2_2" function="internal">
        <lane id=":c5r2_2_0" index="0" disallow="pedestrian" speed="11.11" length="23.00" width="3.50" shape="881.75,338.50 881.75,361.50">
            <neigh lane=":c5r2_1_0"/>
        </lane>
    </edge>
    <edge id=":c5r2_3" function="internal">
        <lane id=":c5r2_3_0" index="0" disallow="pedestrian" speed="8.94" length="6.56" width="3.50" shape="881.75,338.50 881.20,344.30 880.93,344.98"/>
    </edge>
    <edge id=":c5r2_7" function="internal">
        <lane id=":c5r2_7_0" index="0" disallow="pedestrian" speed="8.94" length="11.33" width="3.50" shape="880.93,344.98 879.56,348.44 876.83,350.92 873.00,351.75"/>
    </edge>
    <edge id=":c5r2_4" function="internal">
        <lane id=":c5r2_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.12" width="3.50" shape="873.00,344.75 875.30,344.36 876.94,343.19 877.28,342.50"/>
    </edge>
    <edge id=":c5r2_5" function="internal">
        <lane id=":c5r2_5_0" index="0" disallow="pedestrian" speed="8.94" length="13.87" width="3.50" shape="873.00,348.25 876.83,349.08 879.56,351.56 881.20,355.70 881.37,357.50"/>
    </edge>
    <edge id=":c5r2_8" function="internal">
        <lane id=":c5r2_8_0" index="0" disallow="pedestrian" speed="6.62" length="4.17" width="3.50" shape="877.28,342.50 877.92,341.23 878.25,338.50"/>
    </edge>
    <edge id=":c5r2_9" function="internal">
        <lane id=":c5r2_9_0" index="0" disallow="pedestrian" speed="8.94" length="4.02" width="3.50" shape="881.37,357.50 881.75,361.50"/>
    </edge>
    <edge id=":c5r2_c0" function="crossing" crossingEdges="c5r2_c5r3 c5r3_c5r2">
        <lane id=":c5r2_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="883.50,359.50 876.50,359.50" outlineShape="883.50,361.50 876.50,361.50 876.40,360.13 876.11,359.00 875.62,358.12 874.94,357.50 883.50,357.50"/>
    </edge>
    <edge id=":c5r2_c1" function="crossing" crossingEdges="c5r2_c5r1 c5r1_c5r2">
        <lane id=":c5r2_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="876.50,340.50 883.50,340.50" outlineShape="876.50,338.50 883.50,338.50 883.50,342.50 874.94,342.50 875.62,341.88 876.11,341.00 876.40,339.88"/>
    </edge>
    <edge id=":c5r2_c2" function="crossing" crossingEdges="c5r2_c4r2 c4r2_c5r2">
        <lane id=":c5r2_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="875.00,357.00 875.00,343.00" outlineShape="873.00,357.00 873.00,343.00 874.07,342.88 874.94,342.50 875.62,341.88 876.11,341.00 876.17,340.78 877.00,343.00 877.00,357.00 876.17,359.22 876.11,359.00 875.62,358.12 874.94,357.50 874.07,357.12"/>
    </edge>
    <edge id=":c5r2_w0" function="walkingarea">
        <lane id=":c5r2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="873.00,357.00 873.00,360.00 874.50,361.50 876.50,361.50 876.40,360.13 876.11,359.00 875.62,358.12 874.94,357.50 874.07,357.12"/>
    </edge>
    <edge id=":c5r2_w1" function="walkingarea">
        <lane id=":c5r2_w1_0" index="0" allow="pedestrian" speed="2.78" length="14.75" width="4.00" shape="883.50,357.50 883.50,361.50 885.50,361.50 885.50,338.50 883.50,338.50 883.50,342.50"/>
    </edge>
    <edge id=":c5r2_w2" function="walkingarea">
        <lane id=":c5r2_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.29" width="4.00" shape="876.50,338.50 874.50,338.50 873.00,340.00 873.00,343.00 874.07,342.88 874.94,342.50 875.62,341.88 876.11,341.00 876.40,339.88"/>
    </edge>
    <edge id=":c5r3_0" function="internal">
        <lane id=":c5r3_0_0" index="0" disallow="pedestrian" speed="6.62" length="9.27" width="3.50" shape="878.25,527.50 877.89,524.98 876.81,523.19 875.02,522.11 872.50,521.75"/>
    </edge>
    <edge id=":c5r3_1" function="internal">
        <lane id=":c5r3_1_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="878.25,527.50 878.25,512.50">
            <neigh lane=":c5r3_2_0"/>
        </lane>
    </edge>
    <edge id=":c5r3_2" function="internal">
        <lane id=":c5r3_2_0" index="0" disallow="pedestrian" speed="11.11" length="15.00" width="3.50" shape="881.75,512.50 881.75,527.50">
            <neigh lane=":c5r3_1_0"/>
        </lane>
    </edge>
    <edge id=":c5r3_3" function="internal">
        <lane id=":c5r3_3_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="881.75,512.50 881.17,516.55 879.44,519.44 876.55,521.17 872.50,521.75"/>
    </edge>
    <edge id=":c5r3_4" function="internal">
        <lane id=":c5r3_4_0" index="0" disallow="pedestrian" speed="6.62" length="5.00" width="3.50" shape="872.50,518.25 875.02,517.89 876.81,516.81 877.00,516.50"/>
    </edge>
    <edge id=":c5r3_5" function="internal">
        <lane id=":c5r3_5_0" index="0" disallow="pedestrian" speed="8.22" length="14.92" width="3.50" shape="872.50,518.25 876.55,518.83 879.44,520.56 881.17,523.45 881.75,527.50"/>
    </edge>
    <edge id=":c5r3_6" function="internal">
        <lane id=":c5r3_6_0" index="0" disallow="pedestrian" speed="6.62" length="4.27" width="3.50" shape="877.00,516.50 877.89,515.02 878.25,512.50"/>
    </edge>
    <edge id=":c5r3_c0" function="crossing" crossingEdges="c5r3_c5r4 c5r4_c5r3">
        <lane id=":c5r3_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="883.50,525.50 876.50,525.50" outlineShape="883.50,527.50 876.50,527.50 872.50,523.50 872.50,525.50 874.50,527.50 876.50,527.50 872.50,523.50 883.50,523.50"/>
    </edge>
    <edge id=":c5r3_c1" function="crossing" crossingEdges="c5r3_c5r2 c5r2_c5r3">
        <lane id=":c5r3_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="876.50,514.50 883.50,514.50" outlineShape="876.50,512.50 883.50,512.50 883.50,516.50 872.50,516.50 873.72,516.39 874.72,516.06 875.50,515.50 876.06,514.72 876.39,513.72"/>
    </edge>
    <edge id=":c5r3_c2" function="crossing" crossingEdges="c5r3_mid_r3_d mid_r3_d_c5r3">
        <lane id=":c5r3_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="874.50,523.50 874.50,516.50" outlineShape="872.50,523.50 872.50,516.50 876.50,512.50 874.50,512.50 872.50,514.50 872.50,516.50 876.50,512.50 876.50,527.50 876.39,526.28 876.06,525.28 875.50,524.50 874.72,523.94 873.72,523.61"/>
    </edge>
    <edge id=":c5r3_w0" function="walkingarea">
        <lane id=":c5r3_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="872.50,523.50 872.50,525.50 874.50,527.50 876.50,527.50 876.39,526.28 876.06,525.28 875.50,524.50 874.72,523.94 873.72,523.61"/>
    </edge>
    <edge id=":c5r3_w1" function="walkingarea">
        <lane id=":c5r3_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.42" width="4.00" shape="883.50,523.50 883.50,527.50 885.50,527.50 885.50,512.50 883.50,512.50 883.50,516.50"/>
    </edge>
    <edge id=":c5r3_w2" function="walkingarea">
        <lane id=":c5r3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="876.50,512.50 874.50,512.50 872.50,514.50 872.50,516.50 873.72,516.39 874.72,516.06 875.50,515.50 876.06,514.72 876.39,513.72"/>
    </edge>
    <edge id=":c5r4_0" function="internal">
        <lane id=":c5r4_0_0" index="0" disallow="pedestrian" speed="7.34" length="11.69" width="3.50" shape="881.75,694.50 881.30,697.67 879.94,699.94 877.67,701.30 874.50,701.75"/>
    </edge>
    <edge id=":c5r4_1" function="internal">
        <lane id=":c5r4_1_0" index="0" disallow="pedestrian" speed="5.50" length="6.05" width="3.50" shape="874.50,698.25 876.14,698.02 877.31,697.31 878.02,696.14 878.25,694.50"/>
    </edge>
    <edge id=":c5r4_c0" function="crossing" crossingEdges="c5r4_c5r3 c5r3_c5r4">
        <lane id=":c5r4_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="876.50,696.50 883.50,696.50" outlineShape="876.50,694.50 883.50,694.50 884.98,698.50 885.19,697.86 885.50,694.50 883.50,694.50 883.50,698.50 876.50,698.50 874.50,696.50 875.11,696.44 875.61,696.28 876.00,696.00 876.28,695.61 876.44,695.11"/>
    </edge>
    <edge id=":c5r4_w0" function="walkingarea">
        <lane id=":c5r4_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.47" width="4.00" shape="874.50,703.50 874.50,705.50 877.86,705.19 880.61,704.28 882.75,702.75 884.28,700.61 885.19,697.86 885.50,694.50 883.50,694.50 883.25,697.25 882.50,699.50 881.25,701.25 879.50,702.50 877.25,703.25"/>
    </edge>
    <edge id=":c5r4_w1" function="walkingarea">
        <lane id=":c5r4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="876.50,694.50 874.50,694.50 874.50,696.50 875.11,696.44 875.61,696.28 876.00,696.00 876.28,695.61 876.44,695.11"/>
    </edge>
    <edge id=":mid_c0_e_0" function="internal">
        <lane id=":mid_c0_e_0_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.50" shape="-1.75,612.00 -1.75,608.00">
            <neigh lane=":mid_c0_e_1_0"/>
        </lane>
    </edge>
    <edge id=":mid_c0_e_1" function="internal">
        <lane id=":mid_c0_e_1_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.50" shape="1.75,608.00 1.75,612.00">
            <neigh lane=":mid_c0_e_0_0"/>
        </lane>
    </edge>
    <edge id=":mid_c0_e_c0" function="crossing" crossingEdges="mid_c0_e_c0r3 c0r3_mid_c0_e">
        <lane id=":mid_c0_e_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,610.00 3.50,610.00" outlineShape="-3.50,608.00 3.50,608.00 4.50,612.00 5.50,612.00 5.50,608.00 3.50,608.00 3.50,612.00 -3.50,612.00"/>
    </edge>
    <edge id=":mid_c0_e_w0" function="walkingarea">
        <lane id=":mid_c0_e_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="-3.50,612.00 -3.50,608.00 -5.50,608.00 -5.50,612.00 -3.50,612.00"/>
    </edge>
    <edge id=":mid_c0_e_w1" function="walkingarea">
        <lane id=":mid_c0_e_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="3.50,612.00 5.50,612.00 5.50,608.00 3.50,608.00 3.50,612.00"/>
    </edge>
    <edge id=":mid_c3_c_0" function="internal">
        <lane id=":mid_c3_c_0_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.50" shape="528.25,612.00 528.25,608.00">
            <neigh lane=":mid_c3_c_1_0"/>
        </lane>
    </edge>
    <edge id=":mid_c3_c_1" function="internal">
        <lane id=":mid_c3_c_1_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.50" shape="531.75,608.00 531.75,612.00">
            <neigh lane=":mid_c3_c_0_0"/>
        </lane>
    </edge>
    <edge id=":mid_c3_c_c0" function="crossing" crossingEdges="mid_c3_c_c3r3 c3r3_mid_c3_c">
        <lane id=":mid_c3_c_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="526.50,610.00 533.50,610.00" outlineShape="526.50,608.00 533.50,608.00 534.50,612.00 535.50,612.00 535.50,608.00 533.50,608.00 533.50,612.00 526.50,612.00"/>
    </edge>
    <edge id=":mid_c3_c_w0" function="walkingarea">
        <lane id=":mid_c3_c_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="526.50,612.00 526.50,608.00 524.50,608.00 524.50,612.00 526.50,612.00"/>
    </edge>
    <edge id=":mid_c3_c_w1" function="walkingarea">
        <lane id=":mid_c3_c_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="533.50,612.00 535.50,612.00 535.50,608.00 533.50,608.00 533.50,612.00"/>
    </edge>
    <edge id=":mid_r1_a_0" function="internal">
        <lane id=":mid_r1_a_0_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.50" shape="92.00,171.75 88.00,171.75">
            <neigh lane=":mid_r1_a_1_0"/>
        </lane>
    </edge>
    <edge id=":mid_r1_a_1" function="internal">
        <lane id=":mid_r1_a_1_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.50" shape="88.00,168.25 92.00,168.25">
            <neigh lane=":mid_r1_a_0_0"/>
        </lane>
    </edge>
    <edge id=":mid_r1_a_c0" function="crossing" crossingEdges="mid_r1_a_c0r1 c0r1_mid_r1_a">
        <lane id=":mid_r1_a_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="90.00,173.50 90.00,166.50" outlineShape="88.00,173.60 88.00,166.40 92.00,165.50 92.00,164.50 88.00,164.50 88.00,166.50 92.00,166.50 92.00,173.50"/>
    </edge>
    <edge id=":mid_r1_a_w0" function="walkingarea">
        <lane id=":mid_r1_a_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="92.00,173.50 88.00,173.50 88.00,175.50 92.00,175.50 92.00,173.50"/>
    </edge>
    <edge id=":mid_r1_a_w1" function="walkingarea">
        <lane id=":mid_r1_a_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="92.00,166.50 92.00,164.50 88.00,164.50 88.00,166.50 92.00,166.50"/>
    </edge>
    <edge id=":mid_r2_b_0" function="internal">
        <lane id=":mid_r2_b_0_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.50" shape="442.00,355.25 438.00,355.25"/>
        <lane id=":mid_r2_b_0_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.50" shape="442.00,351.75 438.00,351.75">
            <neigh lane=":mid_r2_b_2_1"/>
        </lane>
    </edge>
    <edge id=":mid_r2_b_2" function="internal">
        <lane id=":mid_r2_b_2_0" index="0" disallow="pedestrian" speed="13.89" length="4.00" width="3.50" shape="438.00,344.75 442.00,344.75"/>
        <lane id=":mid_r2_b_2_1" index="1" disallow="pedestrian" speed="13.89" length="4.00" width="3.50" shape="438.00,348.25 442.00,348.25">
            <neigh lane=":mid_r2_b_0_1"/>
        </lane>
    </edge>
    <edge id=":mid_r2_b_c0" function="crossing" crossingEdges="mid_r2_b_c2r2 c2r2_mid_r2_b">
        <lane id=":mid_r2_b_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="440.00,357.00 440.00,343.00" outlineShape="438.00,357.00 438.00,343.00 442.00,342.00 442.00,340.00 438.00,340.00 438.00,343.00 442.00,343.00 442.00,357.00"/>
    </edge>
    <edge id=":mid_r2_b_w0" function="walkingarea">
        <lane id=":mid_r2_b_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.00" width="4.00" shape="442.00,357.00 438.00,357.00 438.00,360.00 442.00,360.00 442.00,357.00"/>
    </edge>
    <edge id=":mid_r2_b_w1" function="walkingarea">
        <lane id=":mid_r2_b_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.00" width="4.00" shape="442.00,343.00 442.00,340.00 438.00,340.00 438.00,343.00 442.00,343.00"/>
    </edge>
    <edge id=":mid_r3_d_0" function="internal">
        <lane id=":mid_r3_d_0_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.50" shape="792.00,521.75 788.00,521.75">
            <neigh lane=":mid_r3_d_1_0"/>
        </lane>
    </edge>
    <edge id=":mid_r3_d_1" function="internal">
        <lane id=":mid_r3_d_1_0" index="0" disallow="pedestrian" speed="11.11" length="4.00" width="3.50" shape="788.00,518.25 792.00,518.25">
            <neigh lane=":mid_r3_d_0_0"/>
        </lane>
    </edge>
    <edge id=":mid_r3_d_c0" function="crossing" crossingEdges="mid_r3_d_c4r3 c4r3_mid_r3_d">
        <lane id=":mid_r3_d_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="790.00,523.50 790.00,516.50" outlineShape="788.00,523.50 788.00,516.50 792.00,515.50 792.00,514.50 788.00,514.50 788.00,516.50 792.00,516.50 792.00,523.50"/>
    </edge>
    <edge id=":mid_r3_d_w0" function="walkingarea">
        <lane id=":mid_r3_d_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="792.00,523.50 788.00,523.50 788.00,525.50 792.00,525.50 792.00,523.50"/>
    </edge>
    <edge id=":mid_r3_d_w1" function="walkingarea">
        <lane id=":mid_r3_d_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="792.00,516.50 792.00,514.50 788.00,514.50 788.00,516.50 792.00,516.50"/>
    </edge>

    <edge id="c0r0_c0r1" from="c0r0" to="c0r1" priority="1" type="street">
        <lane id="c0r0_c0r1_0" index="0" allow="pedestrian" speed="11.11" length="157.00" width="2.00" shape="4.50,5.50 4.50,162.50"/>
        <lane id="c0r0_c0r1_1" index="1" disallow="pedestrian" speed="11.11" length="157.00" width="3.50" shape="1.75,5.50 1.75,162.50">
            <neigh lane="c0r1_c0r0_1"/>
        </lane>
    </edge>
    <edge id="c0r0_c1r0" from="c0r0" to="c1r0" priority="2" type="street">
        <lane id="c0r0_c1r0_0" index="0" allow="pedestrian" speed="11.11" length="163.00" width="2.00" shape="5.50,-4.50 168.50,-4.50"/>
        <lane id="c0r0_c1r0_1" index="1" disallow="pedestrian" speed="11.11" length="163.00" width="3.50" shape="5.50,-1.75 168.50,-1.75">
            <neigh lane="c1r0_c0r0_1"/>
        </lane>
    </edge>
    <edge id="c0r1_c0r0" from="c0r1" to="c0r0" priority="1" type="street">
        <lane id="c0r1_c0r0_0" index="0" allow="pedestrian" speed="11.11" length="157.00" width="2.00" shape="-4.50,162.50 -4.50,5.50"/>
        <lane id="c0r1_c0r0_1" index="1" disallow="pedestrian" speed="11.11" length="157.00" width="3.50" shape="-1.75,162.50 -1.75,5.50">
            <neigh lane="c0r0_c0r1_1"/>
        </lane>
    </edge>
    <edge id="c0r1_c0r2" from="c0r1" to="c0r2" priority="1" type="street">
        <lane id="c0r1_c0r2_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="4.50,177.50 4.50,338.50"/>
        <lane id="c0r1_c0r2_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="1.75,177.50 1.75,338.50">
            <neigh lane="c0r2_c0r1_1"/>
        </lane>
    </edge>
    <edge id="c0r1_mid_r1_a" from="c0r1" to="mid_r1_a" priority="2" type="street">
        <lane id="c0r1_mid_r1_a_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="7.50,165.50 88.00,165.50"/>
        <lane id="c0r1_mid_r1_a_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="7.50,168.25 88.00,168.25">
            <neigh lane="mid_r1_a_c0r1_1"/>
        </lane>
    </edge>
    <edge id="c0r2_c0r1" from="c0r2" to="c0r1" priority="1" type="street">
        <lane id="c0r2_c0r1_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="-4.50,338.50 -4.50,177.50"/>
        <lane id="c0r2_c0r1_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="-1.75,338.50 -1.75,177.50">
            <neigh lane="c0r1_c0r2_1"/>
        </lane>
    </edge>
    <edge id="c0r2_c0r3" from="c0r2" to="c0r3" priority="1" type="street">
        <lane id="c0r2_c0r3_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="4.50,361.50 4.50,512.50"/>
        <lane id="c0r2_c0r3_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="1.75,361.50 1.75,512.50">
            <neigh lane="c0r3_c0r2_1"/>
        </lane>
    </edge>
    <edge id="c0r2_c1r2" from="c0r2" to="c1r2" priority="3" type="arterial">
        <lane id="c0r2_c1r2_0" index="0" allow="pedestrian" speed="13.89" length="161.50" width="3.00" shape="7.00,341.50 168.50,341.50"/>
        <lane id="c0r2_c1r2_1" index="1" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="7.00,344.75 168.50,344.75"/>
        <lane id="c0r2_c1r2_2" index="2" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="7.00,348.25 168.50,348.25">
            <neigh lane="c1r2_c0r2_2"/>
        </lane>
    </edge>
    <edge id="c0r3_c0r2" from="c0r3" to="c0r2" priority="1" type="street">
        <lane id="c0r3_c0r2_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="-4.50,512.50 -4.50,361.50"/>
        <lane id="c0r3_c0r2_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="-1.75,512.50 -1.75,361.50">
            <neigh lane="c0r2_c0r3_1"/>
        </lane>
    </edge>
    <edge id="c0r3_c1r3" from="c0r3" to="c1r3" priority="2" type="street">
        <lane id="c0r3_c1r3_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="7.50,515.50 168.50,515.50"/>
        <lane id="c0r3_c1r3_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="7.50,518.25 168.50,518.25">
            <neigh lane="c1r3_c0r3_1"/>
        </lane>
    </edge>
    <edge id="c0r3_mid_c0_e" from="c0r3" to="mid_c0_e" priority="1" type="street">
        <lane id="c0r3_mid_c0_e_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="4.50,527.50 4.50,608.00"/>
        <lane id="c0r3_mid_c0_e_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="1.75,527.50 1.75,608.00">
            <neigh lane="mid_c0_e_c0r3_1"/>
        </lane>
    </edge>
    <edge id="c0r4_c1r4" from="c0r4" to="c1r4" priority="2" type="street">
        <lane id="c0r4_c1r4_0" index="0" allow="pedestrian" speed="11.11" length="163.00" width="2.00" shape="5.50,695.50 168.50,695.50"/>
        <lane id="c0r4_c1r4_1" index="1" disallow="pedestrian" speed="11.11" length="163.00" width="3.50" shape="5.50,698.25 168.50,698.25">
            <neigh lane="c1r4_c0r4_1"/>
        </lane>
    </edge>
    <edge id="c0r4_mid_c0_e" from="c0r4" to="mid_c0_e" priority="1" type="street">
        <lane id="c0r4_mid_c0_e_0" index="0" allow="pedestrian" speed="11.11" length="82.50" width="2.00" shape="-4.50,694.50 -4.50,612.00"/>
        <lane id="c0r4_mid_c0_e_1" index="1" disallow="pedestrian" speed="11.11" length="82.50" width="3.50" shape="-1.75,694.50 -1.75,612.00">
            <neigh lane="mid_c0_e_c0r4_1"/>
        </lane>
    </edge>
    <edge id="c1r0_c0r0" from="c1r0" to="c0r0" priority="2" type="street">
        <lane id="c1r0_c0r0_0" index="0" allow="pedestrian" speed="11.11" length="163.00" width="2.00" shape="168.50,4.50 5.50,4.50"/>
        <lane id="c1r0_c0r0_1" index="1" disallow="pedestrian" speed="11.11" length="163.00" width="3.50" shape="168.50,1.75 5.50,1.75">
            <neigh lane="c0r0_c1r0_1"/>
        </lane>
    </edge>
    <edge id="c1r0_c1r1" from="c1r0" to="c1r1" priority="3" type="arterial">
        <lane id="c1r0_c1r1_0" index="0" allow="pedestrian" speed="13.89" length="156.00" width="3.00" shape="188.50,7.00 188.50,163.00"/>
        <lane id="c1r0_c1r1_1" index="1" disallow="pedestrian" speed="13.89" length="156.00" width="3.50" shape="185.25,7.00 185.25,163.00"/>
        <lane id="c1r0_c1r1_2" index="2" disallow="pedestrian" speed="13.89" length="156.00" width="3.50" shape="181.75,7.00 181.75,163.00">
            <neigh lane="c1r1_c1r0_2"/>
        </lane>
    </edge>
    <edge id="c1r0_c2r0" from="c1r0" to="c2r0" priority="2" type="street">
        <lane id="c1r0_c2r0_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="191.50,-4.50 342.50,-4.50"/>
        <lane id="c1r0_c2r0_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="191.50,-1.75 342.50,-1.75">
            <neigh lane="c2r0_c1r0_1"/>
        </lane>
    </edge>
    <edge id="c1r1_c1r0" from="c1r1" to="c1r0" priority="3" type="arterial">
        <lane id="c1r1_c1r0_0" index="0" allow="pedestrian" speed="13.89" length="156.00" width="3.00" shape="171.50,163.00 171.50,7.00"/>
        <lane id="c1r1_c1r0_1" index="1" disallow="pedestrian" speed="13.89" length="156.00" width="3.50" shape="174.75,163.00 174.75,7.00"/>
        <lane id="c1r1_c1r0_2" index="2" disallow="pedestrian" speed="13.89" length="156.00" width="3.50" shape="178.25,163.00 178.25,7.00">
            <neigh lane="c1r0_c1r1_2"/>
        </lane>
    </edge>
    <edge id="c1r1_c1r2" from="c1r1" to="c1r2" priority="3" type="arterial">
        <lane id="c1r1_c1r2_0" index="0" allow="pedestrian" speed="13.89" length="161.50" width="3.00" shape="188.50,177.00 188.50,338.50"/>
        <lane id="c1r1_c1r2_1" index="1" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="185.25,177.00 185.25,338.50"/>
        <lane id="c1r1_c1r2_2" index="2" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="181.75,177.00 181.75,338.50">
            <neigh lane="c1r2_c1r1_2"/>
        </lane>
    </edge>
    <edge id="c1r1_c2r1" from="c1r1" to="c2r1" priority="2" type="street">
        <lane id="c1r1_c2r1_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="191.50,165.50 342.50,165.50"/>
        <lane id="c1r1_c2r1_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="191.50,168.25 342.50,168.25">
            <neigh lane="c2r1_c1r1_1"/>
        </lane>
    </edge>
    <edge id="c1r1_mid_r1_a" from="c1r1" to="mid_r1_a" priority="2" type="street">
        <lane id="c1r1_mid_r1_a_0" index="0" allow="pedestrian" speed="11.11" length="76.50" width="2.00" shape="168.50,174.50 92.00,174.50"/>
        <lane id="c1r1_mid_r1_a_1" index="1" disallow="pedestrian" speed="11.11" length="76.50" width="3.50" shape="168.50,171.75 92.00,171.75">
            <neigh lane="mid_r1_a_c1r1_1"/>
        </lane>
    </edge>
    <edge id="c1r2_c0r2" from="c1r2" to="c0r2" priority="3" type="arterial">
        <lane id="c1r2_c0r2_0" index="0" allow="pedestrian" speed="13.89" length="161.50" width="3.00" shape="168.50,358.50 7.00,358.50"/>
        <lane id="c1r2_c0r2_1" index="1" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="168.50,355.25 7.00,355.25"/>
        <lane id="c1r2_c0r2_2" index="2" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="168.50,351.75 7.00,351.75">
            <neigh lane="c0r2_c1r2_2"/>
        </lane>
    </edge>
    <edge id="c1r2_c1r1" from="c1r2" to="c1r1" priority="3" type="arterial">
        <lane id="c1r2_c1r1_0" index="0" allow="pedestrian" speed="13.89" length="161.50" width="3.00" shape="171.50,338.50 171.50,177.00"/>
        <lane id="c1r2_c1r1_1" index="1" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="174.75,338.50 174.75,177.00"/>
        <lane id="c1r2_c1r1_2" index="2" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="178.25,338.50 178.25,177.00">
            <neigh lane="c1r1_c1r2_2"/>
        </lane>
    </edge>
    <edge id="c1r2_c1r3" from="c1r2" to="c1r3" priority="3" type="arterial">
        <lane id="c1r2_c1r3_0" index="0" allow="pedestrian" speed="13.89" length="151.50" width="3.00" shape="188.50,361.50 188.50,513.00"/>
        <lane id="c1r2_c1r3_1" index="1" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="185.25,361.50 185.25,513.00"/>
        <lane id="c1r2_c1r3_2" index="2" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="181.75,361.50 181.75,513.00">
            <neigh lane="c1r3_c1r2_2"/>
        </lane>
    </edge>
    <edge id="c1r2_c2r2" from="c1r2" to="c2r2" priority="3" type="arterial">
        <lane id="c1r2_c2r2_0" index="0" allow="pedestrian" speed="13.89" length="151.50" width="3.00" shape="191.50,341.50 343.00,341.50"/>
        <lane id="c1r2_c2r2_1" index="1" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="191.50,344.75 343.00,344.75"/>
        <lane id="c1r2_c2r2_2" index="2" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="191.50,348.25 343.00,348.25">
            <neigh lane="c2r2_c1r2_2"/>
        </lane>
    </edge>
    <edge id="c1r3_c0r3" from="c1r3" to="c0r3" priority="2" type="street">
        <lane id="c1r3_c0r3_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="168.50,524.50 7.50,524.50"/>
        <lane id="c1r3_c0r3_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="168.50,521.75 7.50,521.75">
            <neigh lane="c0r3_c1r3_1"/>
        </lane>
    </edge>
    <edge id="c1r3_c1r2" from="c1r3" to="c1r2" priority="3" type="arterial">
        <lane id="c1r3_c1r2_0" index="0" allow="pedestrian" speed="13.89" length="151.50" width="3.00" shape="171.50,513.00 171.50,361.50"/>
        <lane id="c1r3_c1r2_1" index="1" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="174.75,513.00 174.75,361.50"/>
        <lane id="c1r3_c1r2_2" index="2" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="178.25,513.00 178.25,361.50">
            <neigh lane="c1r2_c1r3_2"/>
        </lane>
    </edge>
    <edge id="c1r3_c1r4" from="c1r3" to="c1r4" priority="3" type="arterial">
        <lane id="c1r3_c1r4_0" index="0" allow="pedestrian" speed="13.89" length="166.00" width="3.00" shape="188.50,527.00 188.50,693.00"/>
        <lane id="c1r3_c1r4_1" index="1" disallow="pedestrian" speed="13.89" length="166.00" width="3.50" shape="185.25,527.00 185.25,693.00"/>
        <lane id="c1r3_c1r4_2" index="2" disallow="pedestrian" speed="13.89" length="166.00" width="3.50" shape="181.75,527.00 181.75,693.00">
            <neigh lane="c1r4_c1r3_2"/>
        </lane>
    </edge>
    <edge id="c1r3_c2r3" from="c1r3" to="c2r3" priority="2" type="street">
        <lane id="c1r3_c2r3_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="191.50,515.50 342.50,515.50"/>
        <lane id="c1r3_c2r3_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="191.50,518.25 342.50,518.25">
            <neigh lane="c2r3_c1r3_1"/>
        </lane>
    </edge>
    <edge id="c1r4_c0r4" from="c1r4" to="c0r4" priority="2" type="street">
        <lane id="c1r4_c0r4_0" index="0" allow="pedestrian" speed="11.11" length="163.00" width="2.00" shape="168.50,704.50 5.50,704.50"/>
        <lane id="c1r4_c0r4_1" index="1" disallow="pedestrian" speed="11.11" length="163.00" width="3.50" shape="168.50,701.75 5.50,701.75">
            <neigh lane="c0r4_c1r4_1"/>
        </lane>
    </edge>
    <edge id="c1r4_c1r3" from="c1r4" to="c1r3" priority="3" type="arterial">
        <lane id="c1r4_c1r3_0" index="0" allow="pedestrian" speed="13.89" length="166.00" width="3.00" shape="171.50,693.00 171.50,527.00"/>
        <lane id="c1r4_c1r3_1" index="1" disallow="pedestrian" speed="13.89" length="166.00" width="3.50" shape="174.75,693.00 174.75,527.00"/>
        <lane id="c1r4_c1r3_2" index="2" disallow="pedestrian" speed="13.89" length="166.00" width="3.50" shape="178.25,693.00 178.25,527.00">
            <neigh lane="c1r3_c1r4_2"/>
        </lane>
    </edge>
    <edge id="c1r4_c2r4" from="c1r4" to="c2r4" priority="2" type="street">
        <lane id="c1r4_c2r4_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="191.50,695.50 342.50,695.50"/>
        <lane id="c1r4_c2r4_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="191.50,698.25 342.50,698.25">
            <neigh lane="c2r4_c1r4_1"/>
        </lane>
    </edge>
    <edge id="c2r0_c1r0" from="c2r0" to="c1r0" priority="2" type="street">
        <lane id="c2r0_c1r0_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="342.50,4.50 191.50,4.50"/>
        <lane id="c2r0_c1r0_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="342.50,1.75 191.50,1.75">
            <neigh lane="c1r0_c2r0_1"/>
        </lane>
    </edge>
    <edge id="c2r0_c2r1" from="c2r0" to="c2r1" priority="1" type="street">
        <lane id="c2r0_c2r1_0" index="0" allow="pedestrian" speed="11.11" length="155.00" width="2.00" shape="354.50,7.50 354.50,162.50"/>
        <lane id="c2r0_c2r1_1" index="1" disallow="pedestrian" speed="11.11" length="155.00" width="3.50" shape="351.75,7.50 351.75,162.50">
            <neigh lane="c2r1_c2r0_1"/>
        </lane>
    </edge>
    <edge id="c2r0_c3r0" from="c2r0" to="c3r0" priority="2" type="street">
        <lane id="c2r0_c3r0_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="357.50,-4.50 522.50,-4.50"/>
        <lane id="c2r0_c3r0_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="357.50,-1.75 522.50,-1.75">
            <neigh lane="c3r0_c2r0_1"/>
        </lane>
    </edge>
    <edge id="c2r1_c1r1" from="c2r1" to="c1r1" priority="2" type="street">
        <lane id="c2r1_c1r1_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="342.50,174.50 191.50,174.50"/>
        <lane id="c2r1_c1r1_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="342.50,171.75 191.50,171.75">
            <neigh lane="c1r1_c2r1_1"/>
        </lane>
    </edge>
    <edge id="c2r1_c2r0" from="c2r1" to="c2r0" priority="1" type="street">
        <lane id="c2r1_c2r0_0" index="0" allow="pedestrian" speed="11.11" length="155.00" width="2.00" shape="345.50,162.50 345.50,7.50"/>
        <lane id="c2r1_c2r0_1" index="1" disallow="pedestrian" speed="11.11" length="155.00" width="3.50" shape="348.25,162.50 348.25,7.50">
            <neigh lane="c2r0_c2r1_1"/>
        </lane>
    </edge>
    <edge id="c2r1_c2r2" from="c2r1" to="c2r2" priority="1" type="street">
        <lane id="c2r1_c2r2_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="354.50,177.50 354.50,338.50"/>
        <lane id="c2r1_c2r2_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="351.75,177.50 351.75,338.50">
            <neigh lane="c2r2_c2r1_1"/>
        </lane>
    </edge>
    <edge id="c2r1_c3r1" from="c2r1" to="c3r1" priority="2" type="street">
        <lane id="c2r1_c3r1_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="357.50,165.50 522.50,165.50"/>
        <lane id="c2r1_c3r1_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="357.50,168.25 522.50,168.25">
            <neigh lane="c3r1_c2r1_1"/>
        </lane>
    </edge>
    <edge id="c2r2_c1r2" from="c2r2" to="c1r2" priority="3" type="arterial">
        <lane id="c2r2_c1r2_0" index="0" allow="pedestrian" speed="13.89" length="151.50" width="3.00" shape="343.00,358.50 191.50,358.50"/>
        <lane id="c2r2_c1r2_1" index="1" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="343.00,355.25 191.50,355.25"/>
        <lane id="c2r2_c1r2_2" index="2" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="343.00,351.75 191.50,351.75">
            <neigh lane="c1r2_c2r2_2"/>
        </lane>
    </edge>
    <edge id="c2r2_c2r1" from="c2r2" to="c2r1" priority="1" type="street">
        <lane id="c2r2_c2r1_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="345.50,338.50 345.50,177.50"/>
        <lane id="c2r2_c2r1_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="348.25,338.50 348.25,177.50">
            <neigh lane="c2r1_c2r2_1"/>
        </lane>
    </edge>
    <edge id="c2r2_c2r3" from="c2r2" to="c2r3" priority="1" type="street">
        <lane id="c2r2_c2r3_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="354.50,361.50 354.50,512.50"/>
        <lane id="c2r2_c2r3_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="351.75,361.50 351.75,512.50">
            <neigh lane="c2r3_c2r2_1"/>
        </lane>
    </edge>
    <edge id="c2r2_mid_r2_b" from="c2r2" to="mid_r2_b" priority="3" type="arterial">
        <lane id="c2r2_mid_r2_b_0" index="0" allow="pedestrian" speed="13.89" length="81.00" width="3.00" shape="357.00,341.50 438.00,341.50"/>
        <lane id="c2r2_mid_r2_b_1" index="1" disallow="pedestrian" speed="13.89" length="81.00" width="3.50" shape="357.00,344.75 438.00,344.75"/>
        <lane id="c2r2_mid_r2_b_2" index="2" disallow="pedestrian" speed="13.89" length="81.00" width="3.50" shape="357.00,348.25 438.00,348.25">
            <neigh lane="mid_r2_b_c2r2_2"/>
        </lane>
    </edge>
    <edge id="c2r3_c1r3" from="c2r3" to="c1r3" priority="2" type="street">
        <lane id="c2r3_c1r3_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="342.50,524.50 191.50,524.50"/>
        <lane id="c2r3_c1r3_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="342.50,521.75 191.50,521.75">
            <neigh lane="c1r3_c2r3_1"/>
        </lane>
    </edge>
    <edge id="c2r3_c2r2" from="c2r3" to="c2r2" priority="1" type="street">
        <lane id="c2r3_c2r2_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="345.50,512.50 345.50,361.50"/>
        <lane id="c2r3_c2r2_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="348.25,512.50 348.25,361.50">
            <neigh lane="c2r2_c2r3_1"/>
        </lane>
    </edge>
    <edge id="c2r3_c2r4" from="c2r3" to="c2r4" priority="1" type="street">
        <lane id="c2r3_c2r4_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="354.50,527.50 354.50,692.50"/>
        <lane id="c2r3_c2r4_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="351.75,527.50 351.75,692.50">
            <neigh lane="c2r4_c2r3_1"/>
        </lane>
    </edge>
    <edge id="c2r3_c3r3" from="c2r3" to="c3r3" priority="2" type="street">
        <lane id="c2r3_c3r3_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="357.50,515.50 522.50,515.50"/>
        <lane id="c2r3_c3r3_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="357.50,518.25 522.50,518.25">
            <neigh lane="c3r3_c2r3_1"/>
        </lane>
    </edge>
    <edge id="c2r4_c1r4" from="c2r4" to="c1r4" priority="2" type="street">
        <lane id="c2r4_c1r4_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="342.50,704.50 191.50,704.50"/>
        <lane id="c2r4_c1r4_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="342.50,701.75 191.50,701.75">
            <neigh lane="c1r4_c2r4_1"/>
        </lane>
    </edge>
    <edge id="c2r4_c2r3" from="c2r4" to="c2r3" priority="1" type="street">
        <lane id="c2r4_c2r3_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="345.50,692.50 345.50,527.50"/>
        <lane id="c2r4_c2r3_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="348.25,692.50 348.25,527.50">
            <neigh lane="c2r3_c2r4_1"/>
        </lane>
    </edge>
    <edge id="c2r4_c3r4" from="c2r4" to="c3r4" priority="2" type="street">
        <lane id="c2r4_c3r4_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="357.50,695.50 522.50,695.50"/>
        <lane id="c2r4_c3r4_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="357.50,698.25 522.50,698.25">
            <neigh lane="c3r4_c2r4_1"/>
        </lane>
    </edge>
    <edge id="c3r0_c2r0" from="c3r0" to="c2r0" priority="2" type="street">
        <lane id="c3r0_c2r0_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="522.50,4.50 357.50,4.50"/>
        <lane id="c3r0_c2r0_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="522.50,1.75 357.50,1.75">
            <neigh lane="c2r0_c3r0_1"/>
        </lane>
    </edge>
    <edge id="c3r0_c3r1" from="c3r0" to="c3r1" priority="1" type="street">
        <lane id="c3r0_c3r1_0" index="0" allow="pedestrian" speed="11.11" length="155.00" width="2.00" shape="534.50,7.50 534.50,162.50"/>
        <lane id="c3r0_c3r1_1" index="1" disallow="pedestrian" speed="11.11" length="155.00" width="3.50" shape="531.75,7.50 531.75,162.50">
            <neigh lane="c3r1_c3r0_1"/>
        </lane>
    </edge>
    <edge id="c3r0_c4r0" from="c3r0" to="c4r0" priority="2" type="street">
        <lane id="c3r0_c4r0_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="537.50,-4.50 688.50,-4.50"/>
        <lane id="c3r0_c4r0_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="537.50,-1.75 688.50,-1.75">
            <neigh lane="c4r0_c3r0_1"/>
        </lane>
    </edge>
    <edge id="c3r1_c2r1" from="c3r1" to="c2r1" priority="2" type="street">
        <lane id="c3r1_c2r1_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="522.50,174.50 357.50,174.50"/>
        <lane id="c3r1_c2r1_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="522.50,171.75 357.50,171.75">
            <neigh lane="c2r1_c3r1_1"/>
        </lane>
    </edge>
    <edge id="c3r1_c3r0" from="c3r1" to="c3r0" priority="1" type="street">
        <lane id="c3r1_c3r0_0" index="0" allow="pedestrian" speed="11.11" length="155.00" width="2.00" shape="525.50,162.50 525.50,7.50"/>
        <lane id="c3r1_c3r0_1" index="1" disallow="pedestrian" speed="11.11" length="155.00" width="3.50" shape="528.25,162.50 528.25,7.50">
            <neigh lane="c3r0_c3r1_1"/>
        </lane>
    </edge>
    <edge id="c3r1_c3r2" from="c3r1" to="c3r2" priority="1" type="street">
        <lane id="c3r1_c3r2_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="534.50,177.50 534.50,338.50"/>
        <lane id="c3r1_c3r2_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="531.75,177.50 531.75,338.50">
            <neigh lane="c3r2_c3r1_1"/>
        </lane>
    </edge>
    <edge id="c3r1_c4r1" from="c3r1" to="c4r1" priority="2" type="street">
        <lane id="c3r1_c4r1_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="537.50,165.50 688.50,165.50"/>
        <lane id="c3r1_c4r1_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="537.50,168.25 688.50,168.25">
            <neigh lane="c4r1_c3r1_1"/>
        </lane>
    </edge>
    <edge id="c3r2_c3r1" from="c3r2" to="c3r1" priority="1" type="street">
        <lane id="c3r2_c3r1_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="525.50,338.50 525.50,177.50"/>
        <lane id="c3r2_c3r1_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="528.25,338.50 528.25,177.50">
            <neigh lane="c3r1_c3r2_1"/>
        </lane>
    </edge>
    <edge id="c3r2_c3r3" from="c3r2" to="c3r3" priority="1" type="street">
        <lane id="c3r2_c3r3_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="534.50,361.50 534.50,512.50"/>
        <lane id="c3r2_c3r3_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="531.75,361.50 531.75,512.50">
            <neigh lane="c3r3_c3r2_1"/>
        </lane>
    </edge>
    <edge id="c3r2_c4r2" from="c3r2" to="c4r2" priority="3" type="arterial">
        <lane id="c3r2_c4r2_0" index="0" allow="pedestrian" speed="13.89" length="151.50" width="3.00" shape="537.00,341.50 688.50,341.50"/>
        <lane id="c3r2_c4r2_1" index="1" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="537.00,344.75 688.50,344.75"/>
        <lane id="c3r2_c4r2_2" index="2" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="537.00,348.25 688.50,348.25">
            <neigh lane="c4r2_c3r2_2"/>
        </lane>
    </edge>
    <edge id="c3r2_mid_r2_b" from="c3r2" to="mid_r2_b" priority="3" type="arterial">
        <lane id="c3r2_mid_r2_b_0" index="0" allow="pedestrian" speed="13.89" length="81.00" width="3.00" shape="523.00,358.50 442.00,358.50"/>
        <lane id="c3r2_mid_r2_b_1" index="1" disallow="pedestrian" speed="13.89" length="81.00" width="3.50" shape="523.00,355.25 442.00,355.25"/>
        <lane id="c3r2_mid_r2_b_2" index="2" disallow="pedestrian" speed="13.89" length="81.00" width="3.50" shape="523.00,351.75 442.00,351.75">
            <neigh lane="mid_r2_b_c3r2_2"/>
        </lane>
    </edge>
    <edge id="c3r3_c2r3" from="c3r3" to="c2r3" priority="2" type="street">
        <lane id="c3r3_c2r3_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="522.50,524.50 357.50,524.50"/>
        <lane id="c3r3_c2r3_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="522.50,521.75 357.50,521.75">
            <neigh lane="c2r3_c3r3_1"/>
        </lane>
    </edge>
    <edge id="c3r3_c3r2" from="c3r3" to="c3r2" priority="1" type="street">
        <lane id="c3r3_c3r2_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="525.50,512.50 525.50,361.50"/>
        <lane id="c3r3_c3r2_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="528.25,512.50 528.25,361.50">
            <neigh lane="c3r2_c3r3_1"/>
        </lane>
    </edge>
    <edge id="c3r3_c4r3" from="c3r3" to="c4r3" priority="2" type="street">
        <lane id="c3r3_c4r3_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="537.50,515.50 688.50,515.50"/>
        <lane id="c3r3_c4r3_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="537.50,518.25 688.50,518.25">
            <neigh lane="c4r3_c3r3_1"/>
        </lane>
    </edge>
    <edge id="c3r3_mid_c3_c" from="c3r3" to="mid_c3_c" priority="1" type="street">
        <lane id="c3r3_mid_c3_c_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="534.50,527.50 534.50,608.00"/>
        <lane id="c3r3_mid_c3_c_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="531.75,527.50 531.75,608.00">
            <neigh lane="mid_c3_c_c3r3_1"/>
        </lane>
    </edge>
    <edge id="c3r4_c2r4" from="c3r4" to="c2r4" priority="2" type="street">
        <lane id="c3r4_c2r4_0" index="0" allow="pedestrian" speed="11.11" length="165.00" width="2.00" shape="522.50,704.50 357.50,704.50"/>
        <lane id="c3r4_c2r4_1" index="1" disallow="pedestrian" speed="11.11" length="165.00" width="3.50" shape="522.50,701.75 357.50,701.75">
            <neigh lane="c2r4_c3r4_1"/>
        </lane>
    </edge>
    <edge id="c3r4_c4r4" from="c3r4" to="c4r4" priority="2" type="street">
        <lane id="c3r4_c4r4_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="537.50,695.50 688.50,695.50"/>
        <lane id="c3r4_c4r4_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="537.50,698.25 688.50,698.25">
            <neigh lane="c4r4_c3r4_1"/>
        </lane>
    </edge>
    <edge id="c3r4_mid_c3_c" from="c3r4" to="mid_c3_c" priority="1" type="street">
        <lane id="c3r4_mid_c3_c_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="525.50,692.50 525.50,612.00"/>
        <lane id="c3r4_mid_c3_c_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="528.25,692.50 528.25,612.00">
            <neigh lane="mid_c3_c_c3r4_1"/>
        </lane>
    </edge>
    <edge id="c4r0_c3r0" from="c4r0" to="c3r0" priority="2" type="street">
        <lane id="c4r0_c3r0_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="688.50,4.50 537.50,4.50"/>
        <lane id="c4r0_c3r0_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="688.50,1.75 537.50,1.75">
            <neigh lane="c3r0_c4r0_1"/>
        </lane>
    </edge>
    <edge id="c4r0_c4r1" from="c4r0" to="c4r1" priority="3" type="arterial">
        <lane id="c4r0_c4r1_0" index="0" allow="pedestrian" speed="13.89" length="156.00" width="3.00" shape="708.50,7.00 708.50,163.00"/>
        <lane id="c4r0_c4r1_1" index="1" disallow="pedestrian" speed="13.89" length="156.00" width="3.50" shape="705.25,7.00 705.25,163.00"/>
        <lane id="c4r0_c4r1_2" index="2" disallow="pedestrian" speed="13.89" length="156.00" width="3.50" shape="701.75,7.00 701.75,163.00">
            <neigh lane="c4r1_c4r0_2"/>
        </lane>
    </edge>
    <edge id="c4r0_c5r0" from="c4r0" to="c5r0" priority="2" type="street">
        <lane id="c4r0_c5r0_0" index="0" allow="pedestrian" speed="11.11" length="163.00" width="2.00" shape="711.50,-4.50 874.50,-4.50"/>
        <lane id="c4r0_c5r0_1" index="1" disallow="pedestrian" speed="11.11" length="163.00" width="3.50" shape="711.50,-1.75 874.50,-1.75">
            <neigh lane="c5r0_c4r0_1"/>
        </lane>
    </edge>
    <edge id="c4r1_c3r1" from="c4r1" to="c3r1" priority="2" type="street">
        <lane id="c4r1_c3r1_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="688.50,174.50 537.50,174.50"/>
        <lane id="c4r1_c3r1_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="688.50,171.75 537.50,171.75">
            <neigh lane="c3r1_c4r1_1"/>
        </lane>
    </edge>
    <edge id="c4r1_c4r0" from="c4r1" to="c4r0" priority="3" type="arterial">
        <lane id="c4r1_c4r0_0" index="0" allow="pedestrian" speed="13.89" length="156.00" width="3.00" shape="691.50,163.00 691.50,7.00"/>
        <lane id="c4r1_c4r0_1" index="1" disallow="pedestrian" speed="13.89" length="156.00" width="3.50" shape="694.75,163.00 694.75,7.00"/>
        <lane id="c4r1_c4r0_2" index="2" disallow="pedestrian" speed="13.89" length="156.00" width="3.50" shape="698.25,163.00 698.25,7.00">
            <neigh lane="c4r0_c4r1_2"/>
        </lane>
    </edge>
    <edge id="c4r1_c4r2" from="c4r1" to="c4r2" priority="3" type="arterial">
        <lane id="c4r1_c4r2_0" index="0" allow="pedestrian" speed="13.89" length="161.50" width="3.00" shape="708.50,177.00 708.50,338.50"/>
        <lane id="c4r1_c4r2_1" index="1" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="705.25,177.00 705.25,338.50"/>
        <lane id="c4r1_c4r2_2" index="2" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="701.75,177.00 701.75,338.50">
            <neigh lane="c4r2_c4r1_2"/>
        </lane>
    </edge>
    <edge id="c4r1_c5r1" from="c4r1" to="c5r1" priority="2" type="street">
        <lane id="c4r1_c5r1_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="711.50,165.50 872.50,165.50"/>
        <lane id="c4r1_c5r1_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="711.50,168.25 872.50,168.25">
            <neigh lane="c5r1_c4r1_1"/>
        </lane>
    </edge>
    <edge id="c4r2_c3r2" from="c4r2" to="c3r2" priority="3" type="arterial">
        <lane id="c4r2_c3r2_0" index="0" allow="pedestrian" speed="13.89" length="151.50" width="3.00" shape="688.50,358.50 537.00,358.50"/>
        <lane id="c4r2_c3r2_1" index="1" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="688.50,355.25 537.00,355.25"/>
        <lane id="c4r2_c3r2_2" index="2" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="688.50,351.75 537.00,351.75">
            <neigh lane="c3r2_c4r2_2"/>
        </lane>
    </edge>
    <edge id="c4r2_c4r1" from="c4r2" to="c4r1" priority="3" type="arterial">
        <lane id="c4r2_c4r1_0" index="0" allow="pedestrian" speed="13.89" length="161.50" width="3.00" shape="691.50,338.50 691.50,177.00"/>
        <lane id="c4r2_c4r1_1" index="1" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="694.75,338.50 694.75,177.00"/>
        <lane id="c4r2_c4r1_2" index="2" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="698.25,338.50 698.25,177.00">
            <neigh lane="c4r1_c4r2_2"/>
        </lane>
    </edge>
    <edge id="c4r2_c4r3" from="c4r2" to="c4r3" priority="3" type="arterial">
        <lane id="c4r2_c4r3_0" index="0" allow="pedestrian" speed="13.89" length="151.50" width="3.00" shape="708.50,361.50 708.50,513.00"/>
        <lane id="c4r2_c4r3_1" index="1" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="705.25,361.50 705.25,513.00"/>
        <lane id="c4r2_c4r3_2" index="2" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="701.75,361.50 701.75,513.00">
            <neigh lane="c4r3_c4r2_2"/>
        </lane>
    </edge>
    <edge id="c4r2_c5r2" from="c4r2" to="c5r2" priority="3" type="arterial">
        <lane id="c4r2_c5r2_0" index="0" allow="pedestrian" speed="13.89" length="161.50" width="3.00" shape="711.50,341.50 873.00,341.50"/>
        <lane id="c4r2_c5r2_1" index="1" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="711.50,344.75 873.00,344.75"/>
        <lane id="c4r2_c5r2_2" index="2" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="711.50,348.25 873.00,348.25">
            <neigh lane="c5r2_c4r2_2"/>
        </lane>
    </edge>
    <edge id="c4r3_c3r3" from="c4r3" to="c3r3" priority="2" type="street">
        <lane id="c4r3_c3r3_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="688.50,524.50 537.50,524.50"/>
        <lane id="c4r3_c3r3_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="688.50,521.75 537.50,521.75">
            <neigh lane="c3r3_c4r3_1"/>
        </lane>
    </edge>
    <edge id="c4r3_c4r2" from="c4r3" to="c4r2" priority="3" type="arterial">
        <lane id="c4r3_c4r2_0" index="0" allow="pedestrian" speed="13.89" length="151.50" width="3.00" shape="691.50,513.00 691.50,361.50"/>
        <lane id="c4r3_c4r2_1" index="1" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="694.75,513.00 694.75,361.50"/>
        <lane id="c4r3_c4r2_2" index="2" disallow="pedestrian" speed="13.89" length="151.50" width="3.50" shape="698.25,513.00 698.25,361.50">
            <neigh lane="c4r2_c4r3_2"/>
        </lane>
    </edge>
    <edge id="c4r3_c4r4" from="c4r3" to="c4r4" priority="3" type="arterial">
        <lane id="c4r3_c4r4_0" index="0" allow="pedestrian" speed="13.89" length="166.00" width="3.00" shape="708.50,527.00 708.50,693.00"/>
        <lane id="c4r3_c4r4_1" index="1" disallow="pedestrian" speed="13.89" length="166.00" width="3.50" shape="705.25,527.00 705.25,693.00"/>
        <lane id="c4r3_c4r4_2" index="2" disallow="pedestrian" speed="13.89" length="166.00" width="3.50" shape="701.75,527.00 701.75,693.00">
            <neigh lane="c4r4_c4r3_2"/>
        </lane>
    </edge>
    <edge id="c4r3_mid_r3_d" from="c4r3" to="mid_r3_d" priority="2" type="street">
        <lane id="c4r3_mid_r3_d_0" index="0" allow="pedestrian" speed="11.11" length="76.50" width="2.00" shape="711.50,515.50 788.00,515.50"/>
        <lane id="c4r3_mid_r3_d_1" index="1" disallow="pedestrian" speed="11.11" length="76.50" width="3.50" shape="711.50,518.25 788.00,518.25">
            <neigh lane="mid_r3_d_c4r3_1"/>
        </lane>
    </edge>
    <edge id="c4r4_c3r4" from="c4r4" to="c3r4" priority="2" type="street">
        <lane id="c4r4_c3r4_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="688.50,704.50 537.50,704.50"/>
        <lane id="c4r4_c3r4_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="688.50,701.75 537.50,701.75">
            <neigh lane="c3r4_c4r4_1"/>
        </lane>
    </edge>
    <edge id="c4r4_c4r3" from="c4r4" to="c4r3" priority="3" type="arterial">
        <lane id="c4r4_c4r3_0" index="0" allow="pedestrian" speed="13.89" length="166.00" width="3.00" shape="691.50,693.00 691.50,527.00"/>
        <lane id="c4r4_c4r3_1" index="1" disallow="pedestrian" speed="13.89" length="166.00" width="3.50" shape="694.75,693.00 694.75,527.00"/>
        <lane id="c4r4_c4r3_2" index="2" disallow="pedestrian" speed="13.89" length="166.00" width="3.50" shape="698.25,693.00 698.25,527.00">
            <neigh lane="c4r3_c4r4_2"/>
        </lane>
    </edge>
    <edge id="c4r4_c5r4" from="c4r4" to="c5r4" priority="2" type="street">
        <lane id="c4r4_c5r4_0" index="0" allow="pedestrian" speed="11.11" length="163.00" width="2.00" shape="711.50,695.50 874.50,695.50"/>
        <lane id="c4r4_c5r4_1" index="1" disallow="pedestrian" speed="11.11" length="163.00" width="3.50" shape="711.50,698.25 874.50,698.25">
            <neigh lane="c5r4_c4r4_1"/>
        </lane>
    </edge>
    <edge id="c5r0_c4r0" from="c5r0" to="c4r0" priority="2" type="street">
        <lane id="c5r0_c4r0_0" index="0" allow="pedestrian" speed="11.11" length="163.00" width="2.00" shape="874.50,4.50 711.50,4.50"/>
        <lane id="c5r0_c4r0_1" index="1" disallow="pedestrian" speed="11.11" length="163.00" width="3.50" shape="874.50,1.75 711.50,1.75">
            <neigh lane="c4r0_c5r0_1"/>
        </lane>
    </edge>
    <edge id="c5r0_c5r1" from="c5r0" to="c5r1" priority="1" type="street">
        <lane id="c5r0_c5r1_0" index="0" allow="pedestrian" speed="11.11" length="157.00" width="2.00" shape="884.50,5.50 884.50,162.50"/>
        <lane id="c5r0_c5r1_1" index="1" disallow="pedestrian" speed="11.11" length="157.00" width="3.50" shape="881.75,5.50 881.75,162.50">
            <neigh lane="c5r1_c5r0_1"/>
        </lane>
    </edge>
    <edge id="c5r1_c4r1" from="c5r1" to="c4r1" priority="2" type="street">
        <lane id="c5r1_c4r1_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="872.50,174.50 711.50,174.50"/>
        <lane id="c5r1_c4r1_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="872.50,171.75 711.50,171.75">
            <neigh lane="c4r1_c5r1_1"/>
        </lane>
    </edge>
    <edge id="c5r1_c5r0" from="c5r1" to="c5r0" priority="1" type="street">
        <lane id="c5r1_c5r0_0" index="0" allow="pedestrian" speed="11.11" length="157.00" width="2.00" shape="875.50,162.50 875.50,5.50"/>
        <lane id="c5r1_c5r0_1" index="1" disallow="pedestrian" speed="11.11" length="157.00" width="3.50" shape="878.25,162.50 878.25,5.50">
            <neigh lane="c5r0_c5r1_1"/>
        </lane>
    </edge>
    <edge id="c5r1_c5r2" from="c5r1" to="c5r2" priority="1" type="street">
        <lane id="c5r1_c5r2_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="884.50,177.50 884.50,338.50"/>
        <lane id="c5r1_c5r2_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="881.75,177.50 881.75,338.50">
            <neigh lane="c5r2_c5r1_1"/>
        </lane>
    </edge>
    <edge id="c5r2_c4r2" from="c5r2" to="c4r2" priority="3" type="arterial">
        <lane id="c5r2_c4r2_0" index="0" allow="pedestrian" speed="13.89" length="161.50" width="3.00" shape="873.00,358.50 711.50,358.50"/>
        <lane id="c5r2_c4r2_1" index="1" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="873.00,355.25 711.50,355.25"/>
        <lane id="c5r2_c4r2_2" index="2" disallow="pedestrian" speed="13.89" length="161.50" width="3.50" shape="873.00,351.75 711.50,351.75">
            <neigh lane="c4r2_c5r2_2"/>
        </lane>
    </edge>
    <edge id="c5r2_c5r1" from="c5r2" to="c5r1" priority="1" type="street">
        <lane id="c5r2_c5r1_0" index="0" allow="pedestrian" speed="11.11" length="161.00" width="2.00" shape="875.50,338.50 875.50,177.50"/>
        <lane id="c5r2_c5r1_1" index="1" disallow="pedestrian" speed="11.11" length="161.00" width="3.50" shape="878.25,338.50 878.25,177.50">
            <neigh lane="c5r1_c5r2_1"/>
        </lane>
    </edge>
    <edge id="c5r2_c5r3" from="c5r2" to="c5r3" priority="1" type="street">
        <lane id="c5r2_c5r3_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="884.50,361.50 884.50,512.50"/>
        <lane id="c5r2_c5r3_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="881.75,361.50 881.75,512.50">
            <neigh lane="c5r3_c5r2_1"/>
        </lane>
    </edge>
    <edge id="c5r3_c5r2" from="c5r3" to="c5r2" priority="1" type="street">
        <lane id="c5r3_c5r2_0" index="0" allow="pedestrian" speed="11.11" length="151.00" width="2.00" shape="875.50,512.50 875.50,361.50"/>
        <lane id="c5r3_c5r2_1" index="1" disallow="pedestrian" speed="11.11" length="151.00" width="3.50" shape="878.25,512.50 878.25,361.50">
            <neigh lane="c5r2_c5r3_1"/>
        </lane>
    </edge>
    <edge id="c5r3_c5r4" from="c5r3" to="c5r4" priority="1" type="street">
        <lane id="c5r3_c5r4_0" index="0" allow="pedestrian" speed="11.11" length="167.00" width="2.00" shape="884.50,527.50 884.50,694.50"/>
        <lane id="c5r3_c5r4_1" index="1" disallow="pedestrian" speed="11.11" length="167.00" width="3.50" shape="881.75,527.50 881.75,694.50">
            <neigh lane="c5r4_c5r3_1"/>
        </lane>
    </edge>
    <edge id="c5r3_mid_r3_d" from="c5r3" to="mid_r3_d" priority="2" type="street">
        <lane id="c5r3_mid_r3_d_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="872.50,524.50 792.00,524.50"/>
        <lane id="c5r3_mid_r3_d_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="872.50,521.75 792.00,521.75">
            <neigh lane="mid_r3_d_c5r3_1"/>
        </lane>
    </edge>
    <edge id="c5r4_c4r4" from="c5r4" to="c4r4" priority="2" type="street">
        <lane id="c5r4_c4r4_0" index="0" allow="pedestrian" speed="11.11" length="163.00" width="2.00" shape="874.50,704.50 711.50,704.50"/>
        <lane id="c5r4_c4r4_1" index="1" disallow="pedestrian" speed="11.11" length="163.00" width="3.50" shape="874.50,701.75 711.50,701.75">
            <neigh lane="c4r4_c5r4_1"/>
        </lane>
    </edge>
    <edge id="c5r4_c5r3" from="c5r4" to="c5r3" priority="1" type="street">
        <lane id="c5r4_c5r3_0" index="0" allow="pedestrian" speed="11.11" length="167.00" width="2.00" shape="875.50,694.50 875.50,527.50"/>
        <lane id="c5r4_c5r3_1" index="1" disallow="pedestrian" speed="11.11" length="167.00" width="3.50" shape="878.25,694.50 878.25,527.50">
            <neigh lane="c5r3_c5r4_1"/>
        </lane>
    </edge>
    <edge id="mid_c0_e_c0r3" from="mid_c0_e" to="c0r3" priority="1" type="street">
        <lane id="mid_c0_e_c0r3_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="-4.50,608.00 -4.50,527.50"/>
        <lane id="mid_c0_e_c0r3_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="-1.75,608.00 -1.75,527.50">
            <neigh lane="c0r3_mid_c0_e_1"/>
        </lane>
    </edge>
    <edge id="mid_c0_e_c0r4" from="mid_c0_e" to="c0r4" priority="1" type="street">
        <lane id="mid_c0_e_c0r4_0" index="0" allow="pedestrian" speed="11.11" length="82.50" width="2.00" shape="4.50,612.00 4.50,694.50"/>
        <lane id="mid_c0_e_c0r4_1" index="1" disallow="pedestrian" speed="11.11" length="82.50" width="3.50" shape="1.75,612.00 1.75,694.50">
            <neigh lane="c0r4_mid_c0_e_1"/>
        </lane>
    </edge>
    <edge id="mid_c3_c_c3r3" from="mid_c3_c" to="c3r3" priority="1" type="street">
        <lane id="mid_c3_c_c3r3_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="525.50,608.00 525.50,527.50"/>
        <lane id="mid_c3_c_c3r3_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="528.25,608.00 528.25,527.50">
            <neigh lane="c3r3_mid_c3_c_1"/>
        </lane>
    </edge>
    <edge id="mid_c3_c_c3r4" from="mid_c3_c" to="c3r4" priority="1" type="street">
        <lane id="mid_c3_c_c3r4_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="534.50,612.00 534.50,692.50"/>
        <lane id="mid_c3_c_c3r4_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="531.75,612.00 531.75,692.50">
            <neigh lane="c3r4_mid_c3_c_1"/>
        </lane>
    </edge>
    <edge id="mid_r1_a_c0r1" from="mid_r1_a" to="c0r1" priority="2" type="street">
        <lane id="mid_r1_a_c0r1_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="88.00,174.50 7.50,174.50"/>
        <lane id="mid_r1_a_c0r1_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="88.00,171.75 7.50,171.75">
            <neigh lane="c0r1_mid_r1_a_1"/>
        </lane>
    </edge>
    <edge id="mid_r1_a_c1r1" from="mid_r1_a" to="c1r1" priority="2" type="street">
        <lane id="mid_r1_a_c1r1_0" index="0" allow="pedestrian" speed="11.11" length="76.50" width="2.00" shape="92.00,165.50 168.50,165.50"/>
        <lane id="mid_r1_a_c1r1_1" index="1" disallow="pedestrian" speed="11.11" length="76.50" width="3.50" shape="92.00,168.25 168.50,168.25">
            <neigh lane="c1r1_mid_r1_a_1"/>
        </lane>
    </edge>
    <edge id="mid_r2_b_c2r2" from="mid_r2_b" to="c2r2" priority="3" type="arterial">
        <lane id="mid_r2_b_c2r2_0" index="0" allow="pedestrian" speed="13.89" length="81.00" width="3.00" shape="438.00,358.50 357.00,358.50"/>
        <lane id="mid_r2_b_c2r2_1" index="1" disallow="pedestrian" speed="13.89" length="81.00" width="3.50" shape="438.00,355.25 357.00,355.25"/>
        <lane id="mid_r2_b_c2r2_2" index="2" disallow="pedestrian" speed="13.89" length="81.00" width="3.50" shape="438.00,351.75 357.00,351.75">
            <neigh lane="c2r2_mid_r2_b_2"/>
        </lane>
    </edge>
    <edge id="mid_r2_b_c3r2" from="mid_r2_b" to="c3r2" priority="3" type="arterial">
        <lane id="mid_r2_b_c3r2_0" index="0" allow="pedestrian" speed="13.89" length="81.00" width="3.00" shape="442.00,341.50 523.00,341.50"/>
        <lane id="mid_r2_b_c3r2_1" index="1" disallow="pedestrian" speed="13.89" length="81.00" width="3.50" shape="442.00,344.75 523.00,344.75"/>
        <lane id="mid_r2_b_c3r2_2" index="2" disallow="pedestrian" speed="13.89" length="81.00" width="3.50" shape="442.00,348.25 523.00,348.25">
            <neigh lane="c3r2_mid_r2_b_2"/>
        </lane>
    </edge>
    <edge id="mid_r3_d_c4r3" from="mid_r3_d" to="c4r3" priority="2" type="street">
        <lane id="mid_r3_d_c4r3_0" index="0" allow="pedestrian" speed="11.11" length="76.50" width="2.00" shape="788.00,524.50 711.50,524.50"/>
        <lane id="mid_r3_d_c4r3_1" index="1" disallow="pedestrian" speed="11.11" length="76.50" width="3.50" shape="788.00,521.75 711.50,521.75">
            <neigh lane="c4r3_mid_r3_d_1"/>
        </lane>
    </edge>
    <edge id="mid_r3_d_c5r3" from="mid_r3_d" to="c5r3" priority="2" type="street">
        <lane id="mid_r3_d_c5r3_0" index="0" allow="pedestrian" speed="11.11" length="80.50" width="2.00" shape="792.00,515.50 872.50,515.50"/>
        <lane id="mid_r3_d_c5r3_1" index="1" disallow="pedestrian" speed="11.11" length="80.50" width="3.50" shape="792.00,518.25 872.50,518.25">
            <neigh lane="c5r3_mid_r3_d_1"/>
        </lane>
    </edge>

    <tlLogic id="c0r2" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="c1r0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c1r1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="c1r2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="c1r3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="c1r4" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="c2r2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c3r2" type="static" programID="0" offset="0">
        <phase duration="37" state="rrrgGGgrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrgGGgrrrgGGgrrrr"/>
        <phase duration="3"  state="rrryyyyrrryyyyrrrr"/>
        <phase duration="37" state="gGgrrrrgGgrrrrrGrG"/>
        <phase duration="5"  state="gGgrrrrgGgrrrrrrrr"/>
        <phase duration="3"  state="yyyrrrryyyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c4r0" type="static" programID="0" offset="0">
        <phase duration="37" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="37" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="c4r1" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="c4r2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrgGGgrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrryyyyrrrrrrrr"/>
        <phase duration="37" state="rrrrgGGgrrrrgGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGgrrrrgGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyrrrryyyyrrrr"/>
    </tlLogic>
    <tlLogic id="c4r3" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrgGGgrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrgGGgrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrr"/>
        <phase duration="37" state="rrrrgGgrrrrgGgGrGr"/>
        <phase duration="5"  state="rrrrgGgrrrrgGgrrrr"/>
        <phase duration="3"  state="rrrryyyrrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="c4r4" type="static" programID="0" offset="0">
        <phase duration="37" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="37" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="c5r2" type="static" programID="0" offset="0">
        <phase duration="37" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="37" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="c0r0" type="priority" x="0.00" y="0.00" incLanes="c0r1_c0r0_0 c0r1_c0r0_1 c1r0_c0r0_0 c1r0_c0r0_1 :c0r0_w1_0" intLanes=":c0r0_0_0 :c0r0_1_0 :c0r0_c0_0" shape="-5.50,5.50 5.50,5.50 5.50,-5.50 2.14,-5.19 -0.61,-4.28 -2.75,-2.75 -4.28,-0.61 -5.19,2.14">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c0r1" type="priority" x="0.00" y="170.00" incLanes="c0r2_c0r1_0 c0r2_c0r1_1 mid_r1_a_c0r1_0 mid_r1_a_c0r1_1 c0r0_c0r1_0 c0r0_c0r1_1 :c0r1_w1_0 :c0r1_w2_0 :c0r1_w0_0" intLanes=":c0r1_0_0 :c0r1_1_0 :c0r1_6_0 :c0r1_3_0 :c0r1_4_0 :c0r1_5_0 :c0r1_c0_0 :c0r1_c1_0 :c0r1_c2_0" shape="-5.50,177.50 5.50,177.50 5.72,176.39 6.00,176.00 6.39,175.72 6.89,175.56 7.50,175.50 7.50,164.50 6.39,164.28 6.00,164.00 5.72,163.61 5.56,163.11 5.50,162.50 -5.50,162.50">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="c0r2" type="traffic_light" x="0.00" y="350.00" incLanes="c0r3_c0r2_0 c0r3_c0r2_1 c1r2_c0r2_0 c1r2_c0r2_1 c1r2_c0r2_2 c0r1_c0r2_0 c0r1_c0r2_1 :c0r2_w1_0 :c0r2_w2_0 :c0r2_w0_0" intLanes=":c0r2_0_0 :c0r2_6_0 :c0r2_7_0 :c0r2_8_0 :c0r2_9_0 :c0r2_5_0 :c0r2_c0_0 :c0r2_c1_0 :c0r2_c2_0" shape="-5.50,361.50 5.50,361.50 5.67,360.67 5.87,360.38 6.17,360.17 6.54,360.04 7.00,360.00 7.00,340.00 6.17,339.83 5.88,339.62 5.67,339.33 5.54,338.96 5.50,338.50 -5.50,338.50">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c0r3" type="priority" x="0.00" y="520.00" incLanes="mid_c0_e_c0r3_0 mid_c0_e_c0r3_1 c1r3_c0r3_0 c1r3_c0r3_1 c0r2_c0r3_0 c0r2_c0r3_1 :c0r3_w1_0 :c0r3_w2_0 :c0r3_w0_0" intLanes=":c0r3_0_0 :c0r3_1_0 :c0r3_6_0 :c0r3_3_0 :c0r3_4_0 :c0r3_5_0 :c0r3_c0_0 :c0r3_c1_0 :c0r3_c2_0" shape="-5.50,527.50 5.50,527.50 5.72,526.39 6.00,526.00 6.39,525.72 6.89,525.56 7.50,525.50 7.50,514.50 6.39,514.28 6.00,514.00 5.72,513.61 5.56,513.11 5.50,512.50 -5.50,512.50">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="100000000" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="0"/>
        <request index="5" response="000001100" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="c0r4" type="priority" x="0.00" y="700.00" incLanes="c1r4_c0r4_0 c1r4_c0r4_1 mid_c0_e_c0r4_0 mid_c0_e_c0r4_1 :c0r4_w1_0" intLanes=":c0r4_0_0 :c0r4_1_0 :c0r4_c0_0" shape="5.50,705.50 5.50,694.50 -5.50,694.50 -5.19,697.86 -4.28,700.61 -2.75,702.75 -0.61,704.28 2.14,705.19">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c1r0" type="traffic_light" x="180.00" y="0.00" incLanes="c1r1_c1r0_0 c1r1_c1r0_1 c1r1_c1r0_2 c2r0_c1r0_0 c2r0_c1r0_1 c0r0_c1r0_0 c0r0_c1r0_1 :c1r0_w1_0 :c1r0_w2_0 :c1r0_w0_0" intLanes=":c1r0_6_0 :c1r0_7_0 :c1r0_8_0 :c1r0_3_0 :c1r0_4_0 :c1r0_9_0 :c1r0_c0_0 :c1r0_c1_0 :c1r0_c2_0" shape="170.00,7.00 190.00,7.00 190.17,6.17 190.38,5.88 190.67,5.67 191.04,5.54 191.50,5.50 191.50,-5.50 168.50,-5.50 168.50,5.50 169.33,5.67 169.62,5.87 169.83,6.17 169.96,6.54">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011000000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001010" foes="101001010" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c1r1" type="traffic_light" x="180.00" y="170.00" incLanes="c1r2_c1r1_0 c1r2_c1r1_1 c1r2_c1r1_2 c2r1_c1r1_0 c2r1_c1r1_1 c1r0_c1r1_0 c1r0_c1r1_1 c1r0_c1r1_2 mid_r1_a_c1r1_0 mid_r1_a_c1r1_1 :c1r1_w1_0 :c1r1_w2_0 :c1r1_w3_0 :c1r1_w0_0" intLanes=":c1r1_14_0 :c1r1_1_0 :c1r1_1_1 :c1r1_15_0 :c1r1_16_0 :c1r1_5_0 :c1r1_17_0 :c1r1_18_0 :c1r1_8_0 :c1r1_8_1 :c1r1_19_0 :c1r1_20_0 :c1r1_12_0 :c1r1_21_0 :c1r1_c0_0 :c1r1_c1_0 :c1r1_c2_0 :c1r1_c3_0" shape="170.00,177.00 190.00,177.00 190.17,176.17 190.38,175.88 190.67,175.67 191.04,175.54 191.50,175.50 191.50,164.50 190.67,164.33 190.38,164.12 190.17,163.83 190.04,163.46 190.00,163.00 170.00,163.00 169.83,163.83 169.62,164.12 169.33,164.33 168.96,164.46 168.50,164.50 168.50,175.50 169.33,175.67 169.62,175.88 169.83,176.17 169.96,176.54">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="c1r2" type="traffic_light" x="180.00" y="350.00" incLanes="c1r3_c1r2_0 c1r3_c1r2_1 c1r3_c1r2_2 c2r2_c1r2_0 c2r2_c1r2_1 c2r2_c1r2_2 c1r1_c1r2_0 c1r1_c1r2_1 c1r1_c1r2_2 c0r2_c1r2_0 c0r2_c1r2_1 c0r2_c1r2_2 :c1r2_w1_0 :c1r2_w2_0 :c1r2_w3_0 :c1r2_w0_0" intLanes=":c1r2_16_0 :c1r2_1_0 :c1r2_1_1 :c1r2_17_0 :c1r2_18_0 :c1r2_5_0 :c1r2_5_1 :c1r2_19_0 :c1r2_20_0 :c1r2_9_0 :c1r2_9_1 :c1r2_21_0 :c1r2_22_0 :c1r2_13_0 :c1r2_13_1 :c1r2_23_0 :c1r2_c0_0 :c1r2_c1_0 :c1r2_c2_0 :c1r2_c3_0" shape="170.00,361.50 190.00,361.50 190.17,360.67 190.38,360.38 190.67,360.17 191.04,360.04 191.50,360.00 191.50,340.00 190.67,339.83 190.38,339.62 190.17,339.33 190.04,338.96 190.00,338.50 170.00,338.50 169.83,339.33 169.62,339.62 169.33,339.83 168.96,339.96 168.50,340.00 168.50,360.00 169.33,360.17 169.62,360.38 169.83,360.67 169.96,361.04">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="c1r3" type="traffic_light" x="180.00" y="520.00" incLanes="c1r4_c1r3_0 c1r4_c1r3_1 c1r4_c1r3_2 c2r3_c1r3_0 c2r3_c1r3_1 c1r2_c1r3_0 c1r2_c1r3_1 c1r2_c1r3_2 c0r3_c1r3_0 c0r3_c1r3_1 :c1r3_w1_0 :c1r3_w2_0 :c1r3_w3_0 :c1r3_w0_0" intLanes=":c1r3_14_0 :c1r3_1_0 :c1r3_1_1 :c1r3_15_0 :c1r3_16_0 :c1r3_5_0 :c1r3_17_0 :c1r3_18_0 :c1r3_8_0 :c1r3_8_1 :c1r3_19_0 :c1r3_20_0 :c1r3_12_0 :c1r3_21_0 :c1r3_c0_0 :c1r3_c1_0 :c1r3_c2_0 :c1r3_c3_0" shape="170.00,527.00 190.00,527.00 190.17,526.17 190.38,525.88 190.67,525.67 191.04,525.54 191.50,525.50 191.50,514.50 190.67,514.33 190.38,514.12 190.17,513.83 190.04,513.46 190.00,513.00 170.00,513.00 169.83,513.83 169.62,514.12 169.33,514.33 168.96,514.46 168.50,514.50 168.50,525.50 169.33,525.67 169.62,525.88 169.83,526.17 169.96,526.54">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="c1r4" type="traffic_light" x="180.00" y="700.00" incLanes="c2r4_c1r4_0 c2r4_c1r4_1 c1r3_c1r4_0 c1r3_c1r4_1 c1r3_c1r4_2 c0r4_c1r4_0 c0r4_c1r4_1 :c1r4_w1_0 :c1r4_w2_0 :c1r4_w0_0" intLanes=":c1r4_0_0 :c1r4_6_0 :c1r4_7_0 :c1r4_8_0 :c1r4_9_0 :c1r4_5_0 :c1r4_c0_0 :c1r4_c1_0 :c1r4_c2_0" shape="191.50,705.50 191.50,694.50 190.67,694.33 190.38,694.12 190.17,693.83 190.04,693.46 190.00,693.00 170.00,693.00 169.83,693.83 169.62,694.12 169.33,694.33 168.96,694.46 168.50,694.50 168.50,705.50">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c2r0" type="priority" x="350.00" y="0.00" incLanes="c2r1_c2r0_0 c2r1_c2r0_1 c3r0_c2r0_0 c3r0_c2r0_1 c1r0_c2r0_0 c1r0_c2r0_1 :c2r0_w1_0 :c2r0_w2_0 :c2r0_w0_0" intLanes=":c2r0_0_0 :c2r0_1_0 :c2r0_6_0 :c2r0_3_0 :c2r0_4_0 :c2r0_7_0 :c2r0_c0_0 :c2r0_c1_0 :c2r0_c2_0" shape="344.50,7.50 355.50,7.50 355.72,6.39 356.00,6.00 356.39,5.72 356.89,5.56 357.50,5.50 357.50,-5.50 342.50,-5.50 342.50,5.50 343.61,5.72 344.00,6.00 344.28,6.39 344.44,6.89">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c2r1" type="priority" x="350.00" y="170.00" incLanes="c2r2_c2r1_0 c2r2_c2r1_1 c3r1_c2r1_0 c3r1_c2r1_1 c2r0_c2r1_0 c2r0_c2r1_1 c1r1_c2r1_0 c1r1_c2r1_1 :c2r1_w1_0 :c2r1_w2_0 :c2r1_w3_0 :c2r1_w0_0" intLanes=":c2r1_0_0 :c2r1_1_0 :c2r1_2_0 :c2r1_12_0 :c2r1_4_0 :c2r1_13_0 :c2r1_6_0 :c2r1_7_0 :c2r1_8_0 :c2r1_14_0 :c2r1_10_0 :c2r1_15_0 :c2r1_c0_0 :c2r1_c1_0 :c2r1_c2_0 :c2r1_c3_0" shape="344.50,177.50 355.50,177.50 355.72,176.39 356.00,176.00 356.39,175.72 356.89,175.56 357.50,175.50 357.50,164.50 356.39,164.28 356.00,164.00 355.72,163.61 355.56,163.11 355.50,162.50 344.50,162.50 344.28,163.61 344.00,164.00 343.61,164.28 343.11,164.44 342.50,164.50 342.50,175.50 343.61,175.72 344.00,176.00 344.28,176.39 344.44,176.89">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011000000000" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="c2r2" type="traffic_light" x="350.00" y="350.00" incLanes="c2r3_c2r2_0 c2r3_c2r2_1 mid_r2_b_c2r2_0 mid_r2_b_c2r2_1 mid_r2_b_c2r2_2 c2r1_c2r2_0 c2r1_c2r2_1 c1r2_c2r2_0 c1r2_c2r2_1 c1r2_c2r2_2 :c2r2_w1_0 :c2r2_w2_0 :c2r2_w3_0 :c2r2_w0_0" intLanes=":c2r2_14_0 :c2r2_1_0 :c2r2_15_0 :c2r2_16_0 :c2r2_4_0 :c2r2_4_1 :c2r2_17_0 :c2r2_18_0 :c2r2_8_0 :c2r2_19_0 :c2r2_20_0 :c2r2_11_0 :c2r2_11_1 :c2r2_21_0 :c2r2_c0_0 :c2r2_c1_0 :c2r2_c2_0 :c2r2_c3_0" shape="344.50,361.50 355.50,361.50 355.67,360.67 355.88,360.38 356.17,360.17 356.54,360.04 357.00,360.00 357.00,340.00 356.17,339.83 355.88,339.62 355.67,339.33 355.54,338.96 355.50,338.50 344.50,338.50 344.33,339.33 344.12,339.62 343.83,339.83 343.46,339.96 343.00,340.00 343.00,360.00 343.83,360.17 344.12,360.38 344.33,360.67 344.46,361.04">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="c2r3" type="priority" x="350.00" y="520.00" incLanes="c2r4_c2r3_0 c2r4_c2r3_1 c3r3_c2r3_0 c3r3_c2r3_1 c2r2_c2r3_0 c2r2_c2r3_1 c1r3_c2r3_0 c1r3_c2r3_1 :c2r3_w1_0 :c2r3_w2_0 :c2r3_w3_0 :c2r3_w0_0" intLanes=":c2r3_0_0 :c2r3_1_0 :c2r3_2_0 :c2r3_12_0 :c2r3_4_0 :c2r3_13_0 :c2r3_6_0 :c2r3_7_0 :c2r3_8_0 :c2r3_14_0 :c2r3_10_0 :c2r3_15_0 :c2r3_c0_0 :c2r3_c1_0 :c2r3_c2_0 :c2r3_c3_0" shape="344.50,527.50 355.50,527.50 355.72,526.39 356.00,526.00 356.39,525.72 356.89,525.56 357.50,525.50 357.50,514.50 356.39,514.28 356.00,514.00 355.72,513.61 355.56,513.11 355.50,512.50 344.50,512.50 344.28,513.61 344.00,514.00 343.61,514.28 343.11,514.44 342.50,514.50 342.50,525.50 343.61,525.72 344.00,526.00 344.28,526.39 344.44,526.89">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011000000000" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="c2r4" type="priority" x="350.00" y="700.00" incLanes="c3r4_c2r4_0 c3r4_c2r4_1 c2r3_c2r4_0 c2r3_c2r4_1 c1r4_c2r4_0 c1r4_c2r4_1 :c2r4_w1_0 :c2r4_w2_0 :c2r4_w0_0" intLanes=":c2r4_0_0 :c2r4_6_0 :c2r4_2_0 :c2r4_3_0 :c2r4_7_0 :c2r4_5_0 :c2r4_c0_0 :c2r4_c1_0 :c2r4_c2_0" shape="357.50,705.50 357.50,694.50 356.39,694.28 356.00,694.00 355.72,693.61 355.56,693.11 355.50,692.50 344.50,692.50 344.28,693.61 344.00,694.00 343.61,694.28 343.11,694.44 342.50,694.50 342.50,705.50">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="c3r0" type="priority" x="530.00" y="0.00" incLanes="c3r1_c3r0_0 c3r1_c3r0_1 c4r0_c3r0_0 c4r0_c3r0_1 c2r0_c3r0_0 c2r0_c3r0_1 :c3r0_w1_0 :c3r0_w2_0 :c3r0_w0_0" intLanes=":c3r0_0_0 :c3r0_1_0 :c3r0_6_0 :c3r0_3_0 :c3r0_4_0 :c3r0_7_0 :c3r0_c0_0 :c3r0_c1_0 :c3r0_c2_0" shape="524.50,7.50 535.50,7.50 535.72,6.39 536.00,6.00 536.39,5.72 536.89,5.56 537.50,5.50 537.50,-5.50 522.50,-5.50 522.50,5.50 523.61,5.72 524.00,6.00 524.28,6.39 524.44,6.89">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c3r1" type="priority" x="530.00" y="170.00" incLanes="c3r2_c3r1_0 c3r2_c3r1_1 c4r1_c3r1_0 c4r1_c3r1_1 c3r0_c3r1_0 c3r0_c3r1_1 c2r1_c3r1_0 c2r1_c3r1_1 :c3r1_w1_0 :c3r1_w2_0 :c3r1_w3_0 :c3r1_w0_0" intLanes=":c3r1_0_0 :c3r1_1_0 :c3r1_2_0 :c3r1_12_0 :c3r1_4_0 :c3r1_13_0 :c3r1_6_0 :c3r1_7_0 :c3r1_8_0 :c3r1_14_0 :c3r1_10_0 :c3r1_15_0 :c3r1_c0_0 :c3r1_c1_0 :c3r1_c2_0 :c3r1_c3_0" shape="524.50,177.50 535.50,177.50 535.72,176.39 536.00,176.00 536.39,175.72 536.89,175.56 537.50,175.50 537.50,164.50 536.39,164.28 536.00,164.00 535.72,163.61 535.56,163.11 535.50,162.50 524.50,162.50 524.28,163.61 524.00,164.00 523.61,164.28 523.11,164.44 522.50,164.50 522.50,175.50 523.61,175.72 524.00,176.00 524.28,176.39 524.44,176.89">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011000000000" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="c3r2" type="traffic_light" x="530.00" y="350.00" incLanes="c3r3_c3r2_0 c3r3_c3r2_1 c4r2_c3r2_0 c4r2_c3r2_1 c4r2_c3r2_2 c3r1_c3r2_0 c3r1_c3r2_1 mid_r2_b_c3r2_0 mid_r2_b_c3r2_1 mid_r2_b_c3r2_2 :c3r2_w1_0 :c3r2_w2_0 :c3r2_w3_0 :c3r2_w0_0" intLanes=":c3r2_14_0 :c3r2_1_0 :c3r2_15_0 :c3r2_16_0 :c3r2_4_0 :c3r2_4_1 :c3r2_17_0 :c3r2_18_0 :c3r2_8_0 :c3r2_19_0 :c3r2_20_0 :c3r2_11_0 :c3r2_11_1 :c3r2_21_0 :c3r2_c0_0 :c3r2_c1_0 :c3r2_c2_0 :c3r2_c3_0" shape="524.50,361.50 535.50,361.50 535.67,360.67 535.88,360.38 536.17,360.17 536.54,360.04 537.00,360.00 537.00,340.00 536.17,339.83 535.88,339.62 535.67,339.33 535.54,338.96 535.50,338.50 524.50,338.50 524.33,339.33 524.12,339.62 523.83,339.83 523.46,339.96 523.00,340.00 523.00,360.00 523.83,360.17 524.12,360.38 524.33,360.67 524.46,361.04">
        <request index="0"  response="100100000000110000" foes="100100000000110000" cont="1"/>
        <request index="1"  response="010111110001110000" foes="010111111001110000" cont="0"/>
        <request index="2"  response="001111100101110000" foes="001111100101110000" cont="1"/>
        <request index="3"  response="001100000000000000" foes="001110000100000000" cont="1"/>
        <request index="4"  response="101000000000000101" foes="101010001100000111" cont="0"/>
        <request index="5"  response="101000001000000100" foes="101010001100000111" cont="0"/>
        <request index="6"  response="011001111000000100" foes="011001111100000110" cont="1"/>
        <request index="7"  response="011001100000000000" foes="011001100000000000" cont="1"/>
        <request index="8"  response="010111100001111000" foes="010111100001111100" cont="0"/>
        <request index="9"  response="110011100001110010" foes="110011100001110010" cont="1"/>
        <request index="10" response="110000000000000000" foes="110000000001000010" cont="1"/>
        <request index="11" response="101000001010000000" foes="101000001111000110" cont="0"/>
        <request index="12" response="101000001000000100" foes="101000001111000110" cont="0"/>
        <request index="13" response="100100001000111100" foes="100100001100111110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010000100001111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001100011111100" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000011111000010" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011111000110001" cont="0"/>
    </junction>
    <junction id="c3r3" type="priority" x="530.00" y="520.00" incLanes="mid_c3_c_c3r3_0 mid_c3_c_c3r3_1 c4r3_c3r3_0 c4r3_c3r3_1 c3r2_c3r3_0 c3r2_c3r3_1 c2r3_c3r3_0 c2r3_c3r3_1 :c3r3_w1_0 :c3r3_w2_0 :c3r3_w3_0 :c3r3_w0_0" intLanes=":c3r3_0_0 :c3r3_1_0 :c3r3_2_0 :c3r3_12_0 :c3r3_4_0 :c3r3_13_0 :c3r3_6_0 :c3r3_7_0 :c3r3_8_0 :c3r3_14_0 :c3r3_10_0 :c3r3_15_0 :c3r3_c0_0 :c3r3_c1_0 :c3r3_c2_0 :c3r3_c3_0" shape="524.50,527.50 535.50,527.50 535.72,526.39 536.00,526.00 536.39,525.72 536.89,525.56 537.50,525.50 537.50,514.50 536.39,514.28 536.00,514.00 535.72,513.61 535.56,513.11 535.50,512.50 524.50,512.50 524.28,513.61 524.00,514.00 523.61,514.28 523.11,514.44 522.50,514.50 522.50,525.50 523.61,525.72 524.00,526.00 524.28,526.39 524.44,526.89">
        <request index="0"  response="1000000000010000" foes="1001000100010000" cont="0"/>
        <request index="1"  response="0000111000110000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0010110011110000" foes="0011110011110000" cont="0"/>
        <request index="3"  response="0001000000000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="0000000000000000" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0100011000000000" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0010010000000000" foes="0110010000000100" cont="0"/>
        <request index="7"  response="0000110000111000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1000110000110011" foes="1100110000110011" cont="0"/>
        <request index="9"  response="0100000000000000" foes="1100000000100010" cont="1"/>
        <request index="10" response="0000000000000000" foes="1010000111100110" cont="0"/>
        <request index="11" response="0001000000011000" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000010000111" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000010000111000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000111000010" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000111000010000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="c3r4" type="priority" x="530.00" y="700.00" incLanes="c4r4_c3r4_0 c4r4_c3r4_1 mid_c3_c_c3r4_0 mid_c3_c_c3r4_1 c2r4_c3r4_0 c2r4_c3r4_1 :c3r4_w1_0 :c3r4_w2_0 :c3r4_w0_0" intLanes=":c3r4_0_0 :c3r4_6_0 :c3r4_2_0 :c3r4_3_0 :c3r4_7_0 :c3r4_5_0 :c3r4_c0_0 :c3r4_c1_0 :c3r4_c2_0" shape="537.50,705.50 537.50,694.50 536.39,694.28 536.00,694.00 535.72,693.61 535.56,693.11 535.50,692.50 524.50,692.50 524.28,693.61 524.00,694.00 523.61,694.28 523.11,694.44 522.50,694.50 522.50,705.50">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="c4r0" type="traffic_light" x="700.00" y="0.00" incLanes="c4r1_c4r0_0 c4r1_c4r0_1 c4r1_c4r0_2 c5r0_c4r0_0 c5r0_c4r0_1 c3r0_c4r0_0 c3r0_c4r0_1 :c4r0_w1_0 :c4r0_w2_0 :c4r0_w0_0" intLanes=":c4r0_6_0 :c4r0_7_0 :c4r0_8_0 :c4r0_3_0 :c4r0_4_0 :c4r0_9_0 :c4r0_c0_0 :c4r0_c1_0 :c4r0_c2_0" shape="690.00,7.00 710.00,7.00 710.17,6.17 710.38,5.88 710.67,5.67 711.04,5.54 711.50,5.50 711.50,-5.50 688.50,-5.50 688.50,5.50 689.33,5.67 689.62,5.87 689.83,6.17 689.96,6.54">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011000000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001010" foes="101001010" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c4r1" type="traffic_light" x="700.00" y="170.00" incLanes="c4r2_c4r1_0 c4r2_c4r1_1 c4r2_c4r1_2 c5r1_c4r1_0 c5r1_c4r1_1 c4r0_c4r1_0 c4r0_c4r1_1 c4r0_c4r1_2 c3r1_c4r1_0 c3r1_c4r1_1 :c4r1_w1_0 :c4r1_w2_0 :c4r1_w3_0 :c4r1_w0_0" intLanes=":c4r1_14_0 :c4r1_1_0 :c4r1_1_1 :c4r1_15_0 :c4r1_16_0 :c4r1_5_0 :c4r1_17_0 :c4r1_18_0 :c4r1_8_0 :c4r1_8_1 :c4r1_19_0 :c4r1_20_0 :c4r1_12_0 :c4r1_21_0 :c4r1_c0_0 :c4r1_c1_0 :c4r1_c2_0 :c4r1_c3_0" shape="690.00,177.00 710.00,177.00 710.17,176.17 710.38,175.88 710.67,175.67 711.04,175.54 711.50,175.50 711.50,164.50 710.67,164.33 710.38,164.12 710.17,163.83 710.04,163.46 710.00,163.00 690.00,163.00 689.83,163.83 689.62,164.12 689.33,164.33 688.96,164.46 688.50,164.50 688.50,175.50 689.33,175.67 689.62,175.88 689.83,176.17 689.96,176.54">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="c4r2" type="traffic_light" x="700.00" y="350.00" incLanes="c4r3_c4r2_0 c4r3_c4r2_1 c4r3_c4r2_2 c5r2_c4r2_0 c5r2_c4r2_1 c5r2_c4r2_2 c4r1_c4r2_0 c4r1_c4r2_1 c4r1_c4r2_2 c3r2_c4r2_0 c3r2_c4r2_1 c3r2_c4r2_2 :c4r2_w1_0 :c4r2_w2_0 :c4r2_w3_0 :c4r2_w0_0" intLanes=":c4r2_16_0 :c4r2_1_0 :c4r2_1_1 :c4r2_17_0 :c4r2_18_0 :c4r2_5_0 :c4r2_5_1 :c4r2_19_0 :c4r2_20_0 :c4r2_9_0 :c4r2_9_1 :c4r2_21_0 :c4r2_22_0 :c4r2_13_0 :c4r2_13_1 :c4r2_23_0 :c4r2_c0_0 :c4r2_c1_0 :c4r2_c2_0 :c4r2_c3_0" shape="690.00,361.50 710.00,361.50 710.17,360.67 710.38,360.38 710.67,360.17 711.04,360.04 711.50,360.00 711.50,340.00 710.67,339.83 710.38,339.62 710.17,339.33 710.04,338.96 710.00,338.50 690.00,338.50 689.83,339.33 689.62,339.62 689.33,339.83 688.96,339.96 688.50,340.00 688.50,360.00 689.33,360.17 689.62,360.38 689.83,360.67 689.96,361.04">
        <request index="0"  response="10010000000000000000" foes="10010000000001100000" cont="1"/>
        <request index="1"  response="01011001000000000000" foes="01011111100011100000" cont="0"/>
        <request index="2"  response="01011000000010000000" foes="01011111100011100000" cont="0"/>
        <request index="3"  response="00111000011010000000" foes="00111110011011100000" cont="1"/>
        <request index="4"  response="00110000011000000000" foes="00110000011000000000" cont="1"/>
        <request index="5"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="6"  response="10100000111000001111" foes="10101000111000001111" cont="0"/>
        <request index="7"  response="01100110111000001110" foes="01100110111000001110" cont="1"/>
        <request index="8"  response="01100000000000000000" foes="01100110000000000000" cont="1"/>
        <request index="9"  response="01010000000010010000" foes="01011110000011111000" cont="0"/>
        <request index="10" response="01011000000010000000" foes="01011110000011111000" cont="0"/>
        <request index="11" response="11001000000010000110" foes="11001110000011100110" cont="1"/>
        <request index="12" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="13" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="14" response="10100000111100001110" foes="10100000111110001110" cont="0"/>
        <request index="15" response="10010000111001101110" foes="10010000111001101110" cont="1"/>
        <request index="16" response="00000000000000000000" foes="00001000011000011111" cont="0"/>
        <request index="17" response="00000000000000000000" foes="00000110000111111000" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000001111110000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00001111100001100001" cont="0"/>
    </junction>
    <junction id="c4r3" type="traffic_light" x="700.00" y="520.00" incLanes="c4r4_c4r3_0 c4r4_c4r3_1 c4r4_c4r3_2 mid_r3_d_c4r3_0 mid_r3_d_c4r3_1 c4r2_c4r3_0 c4r2_c4r3_1 c4r2_c4r3_2 c3r3_c4r3_0 c3r3_c4r3_1 :c4r3_w1_0 :c4r3_w2_0 :c4r3_w3_0 :c4r3_w0_0" intLanes=":c4r3_14_0 :c4r3_1_0 :c4r3_1_1 :c4r3_15_0 :c4r3_16_0 :c4r3_5_0 :c4r3_17_0 :c4r3_18_0 :c4r3_8_0 :c4r3_8_1 :c4r3_19_0 :c4r3_20_0 :c4r3_12_0 :c4r3_21_0 :c4r3_c0_0 :c4r3_c1_0 :c4r3_c2_0 :c4r3_c3_0" shape="690.00,527.00 710.00,527.00 710.17,526.17 710.38,525.88 710.67,525.67 711.04,525.54 711.50,525.50 711.50,514.50 710.67,514.33 710.38,514.12 710.17,513.83 710.04,513.46 710.00,513.00 690.00,513.00 689.83,513.83 689.62,514.12 689.33,514.33 688.96,514.46 688.50,514.50 688.50,525.50 689.33,525.67 689.62,525.88 689.83,526.17 689.96,526.54">
        <request index="0"  response="100100000000000000" foes="100100010000100000" cont="1"/>
        <request index="1"  response="010110100000000000" foes="010111110001100000" cont="0"/>
        <request index="2"  response="010110000001000000" foes="010111110001100000" cont="0"/>
        <request index="3"  response="001110001111000000" foes="001111001111100000" cont="1"/>
        <request index="4"  response="001100001100000000" foes="001100001100000000" cont="1"/>
        <request index="5"  response="101000011100001111" foes="101010011100001111" cont="0"/>
        <request index="6"  response="011001011100001110" foes="011001011100001110" cont="1"/>
        <request index="7"  response="011000000000000000" foes="011001000000001000" cont="1"/>
        <request index="8"  response="010100000001010000" foes="010111000001111000" cont="0"/>
        <request index="9"  response="010110000001000000" foes="010111000001111000" cont="0"/>
        <request index="10" response="110010000001000111" foes="110011000001100111" cont="1"/>
        <request index="11" response="110000000000000110" foes="110000000000000110" cont="1"/>
        <request index="12" response="101000011110001110" foes="101000011111001110" cont="0"/>
        <request index="13" response="100100011100101110" foes="100100011100101110" cont="1"/>
        <request index="14" response="000000000000000000" foes="000010001100011111" cont="0"/>
        <request index="15" response="000000000000000000" foes="000001000011111000" cont="0"/>
        <request index="16" response="000000000000000000" foes="000000111111000110" cont="0"/>
        <request index="17" response="000000000000000000" foes="000011110000100001" cont="0"/>
    </junction>
    <junction id="c4r4" type="traffic_light" x="700.00" y="700.00" incLanes="c5r4_c4r4_0 c5r4_c4r4_1 c4r3_c4r4_0 c4r3_c4r4_1 c4r3_c4r4_2 c3r4_c4r4_0 c3r4_c4r4_1 :c4r4_w1_0 :c4r4_w2_0 :c4r4_w0_0" intLanes=":c4r4_0_0 :c4r4_6_0 :c4r4_7_0 :c4r4_8_0 :c4r4_9_0 :c4r4_5_0 :c4r4_c0_0 :c4r4_c1_0 :c4r4_c2_0" shape="711.50,705.50 711.50,694.50 710.67,694.33 710.38,694.12 710.17,693.83 710.04,693.46 710.00,693.00 690.00,693.00 689.83,693.83 689.62,694.12 689.33,694.33 688.96,694.46 688.50,694.50 688.50,705.50">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011101000" foes="011101000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000000" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c5r0" type="priority" x="880.00" y="0.00" incLanes="c5r1_c5r0_0 c5r1_c5r0_1 c4r0_c5r0_0 c4r0_c5r0_1 :c5r0_w1_0" intLanes=":c5r0_0_0 :c5r0_1_0 :c5r0_c0_0" shape="874.50,5.50 885.50,5.50 885.19,2.14 884.28,-0.61 882.75,-2.75 880.61,-4.28 877.86,-5.19 874.50,-5.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="c5r1" type="priority" x="880.00" y="170.00" incLanes="c5r2_c5r1_0 c5r2_c5r1_1 c5r0_c5r1_0 c5r0_c5r1_1 c4r1_c5r1_0 c4r1_c5r1_1 :c5r1_w1_0 :c5r1_w2_0 :c5r1_w0_0" intLanes=":c5r1_0_0 :c5r1_1_0 :c5r1_2_0 :c5r1_3_0 :c5r1_6_0 :c5r1_5_0 :c5r1_c0_0 :c5r1_c1_0 :c5r1_c2_0" shape="874.50,177.50 885.50,177.50 885.50,162.50 874.50,162.50 874.28,163.61 874.00,164.00 873.61,164.28 873.11,164.44 872.50,164.50 872.50,175.50 873.61,175.72 874.00,176.00 874.28,176.39 874.44,176.89">
        <request index="0" response="100000000" foes="101001000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c5r2" type="traffic_light" x="880.00" y="350.00" incLanes="c5r3_c5r2_0 c5r3_c5r2_1 c5r1_c5r2_0 c5r1_c5r2_1 c4r2_c5r2_0 c4r2_c5r2_1 c4r2_c5r2_2 :c5r2_w1_0 :c5r2_w2_0 :c5r2_w0_0" intLanes=":c5r2_6_0 :c5r2_1_0 :c5r2_2_0 :c5r2_7_0 :c5r2_8_0 :c5r2_9_0 :c5r2_c0_0 :c5r2_c1_0 :c5r2_c2_0" shape="874.50,361.50 885.50,361.50 885.50,338.50 874.50,338.50 874.33,339.33 874.12,339.62 873.83,339.83 873.46,339.96 873.00,340.00 873.00,360.00 873.83,360.17 874.12,360.38 874.33,360.67 874.46,361.04">
        <request index="0" response="101000000" foes="101000000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100010" foes="110100010" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c5r3" type="priority" x="880.00" y="520.00" incLanes="c5r4_c5r3_0 c5r4_c5r3_1 c5r2_c5r3_0 c5r2_c5r3_1 mid_r3_d_c5r3_0 mid_r3_d_c5r3_1 :c5r3_w1_0 :c5r3_w2_0 :c5r3_w0_0" intLanes=":c5r3_0_0 :c5r3_1_0 :c5r3_2_0 :c5r3_3_0 :c5r3_6_0 :c5r3_5_0 :c5r3_c0_0 :c5r3_c1_0 :c5r3_c2_0" shape="874.50,527.50 885.50,527.50 885.50,512.50 874.50,512.50 874.28,513.61 874.00,514.00 873.61,514.28 873.11,514.44 872.50,514.50 872.50,525.50 873.61,525.72 874.00,526.00 874.28,526.39 874.44,526.89">
        <request index="0" response="100000000" foes="101001000" cont="0"/>
        <request index="1" response="000110000" foes="011111000" cont="0"/>
        <request index="2" response="000100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="001000000" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="c5r4" type="priority" x="880.00" y="700.00" incLanes="c5r3_c5r4_0 c5r3_c5r4_1 c4r4_c5r4_0 c4r4_c5r4_1 :c5r4_w1_0" intLanes=":c5r4_0_0 :c5r4_1_0 :c5r4_c0_0" shape="885.50,694.50 874.50,694.50 874.50,705.50 877.86,705.19 880.61,704.28 882.75,702.75 884.28,700.61 885.19,697.86">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="mid_c0_e" type="priority" x="0.00" y="610.00" incLanes="c0r4_mid_c0_e_0 c0r4_mid_c0_e_1 c0r3_mid_c0_e_0 c0r3_mid_c0_e_1 :mid_c0_e_w0_0" intLanes=":mid_c0_e_0_0 :mid_c0_e_1_0 :mid_c0_e_c0_0" shape="-5.50,612.00 5.50,612.00 5.50,608.00 -5.50,608.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="mid_c3_c" type="priority" x="530.00" y="610.00" incLanes="c3r4_mid_c3_c_0 c3r4_mid_c3_c_1 c3r3_mid_c3_c_0 c3r3_mid_c3_c_1 :mid_c3_c_w0_0" intLanes=":mid_c3_c_0_0 :mid_c3_c_1_0 :mid_c3_c_c0_0" shape="524.50,612.00 535.50,612.00 535.50,608.00 524.50,608.00">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="mid_r1_a" type="priority" x="90.00" y="170.00" incLanes="c1r1_mid_r1_a_0 c1r1_mid_r1_a_1 c0r1_mid_r1_a_0 c0r1_mid_r1_a_1 :mid_r1_a_w0_0" intLanes=":mid_r1_a_0_0 :mid_r1_a_1_0 :mid_r1_a_c0_0" shape="92.00,175.50 92.00,164.50 88.00,164.50 88.00,175.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="mid_r2_b" type="priority" x="440.00" y="350.00" incLanes="c3r2_mid_r2_b_0 c3r2_mid_r2_b_1 c3r2_mid_r2_b_2 c2r2_mid_r2_b_0 c2r2_mid_r2_b_1 c2r2_mid_r2_b_2 :mid_r2_b_w0_0" intLanes=":mid_r2_b_0_0 :mid_r2_b_0_1 :mid_r2_b_2_0 :mid_r2_b_2_1 :mid_r2_b_c0_0" shape="442.00,360.00 442.00,340.00 438.00,340.00 438.00,360.00">
        <request index="0" response="00000" foes="10000" cont="0"/>
        <request index="1" response="00000" foes="10000" cont="0"/>
        <request index="2" response="00000" foes="10000" cont="0"/>
        <request index="3" response="00000" foes="10000" cont="0"/>
        <request index="4" response="01111" foes="01111" cont="0"/>
    </junction>
    <junction id="mid_r3_d" type="priority" x="790.00" y="520.00" incLanes="c5r3_mid_r3_d_0 c5r3_mid_r3_d_1 c4r3_mid_r3_d_0 c4r3_mid_r3_d_1 :mid_r3_d_w0_0" intLanes=":mid_r3_d_0_0 :mid_r3_d_1_0 :mid_r3_d_c0_0" shape="792.00,525.50 792.00,514.50 788.00,514.50 788.00,525.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>

    <junction id=":c0r1_6_0" type="internal" x="3.00" y="173.50" incLanes=":c0r1_2_0" intLanes=":c0r1_5_0 :c0r1_c0_0 :c0r1_c1_0"/>
    <junction id=":c0r2_6_0" type="internal" x="-0.93" y="355.02" incLanes=":c0r2_1_0 c0r1_c0r2_1" intLanes=":c0r2_3_0 :c0r2_5_0 :c0r2_c0_0 :c0r2_c1_0"/>
    <junction id=":c0r2_7_0" type="internal" x="2.72" y="357.50" incLanes=":c0r2_2_0" intLanes=":c0r2_5_0 :c0r2_c0_0 :c0r2_c1_0"/>
    <junction id=":c0r2_8_0" type="internal" x="-1.37" y="342.50" incLanes=":c0r2_3_0" intLanes=":c0r2_0_0 :c0r2_1_0 :c0r2_5_0 :c0r2_c1_0 :c0r2_c2_0"/>
    <junction id=":c0r2_9_0" type="internal" x="3.00" y="343.06" incLanes=":c0r2_4_0" intLanes=":c0r2_c1_0 :c0r2_c2_0"/>
    <junction id=":c0r3_6_0" type="internal" x="3.00" y="523.50" incLanes=":c0r3_2_0" intLanes=":c0r3_5_0 :c0r3_c0_0 :c0r3_c1_0"/>
    <junction id=":c1r0_6_0" type="internal" x="172.50" y="2.72" incLanes=":c1r0_0_0" intLanes=":c1r0_3_0 :c1r0_c0_0 :c1r0_c2_0"/>
    <junction id=":c1r0_7_0" type="internal" x="187.50" y="-1.37" incLanes=":c1r0_1_0" intLanes=":c1r0_3_0 :c1r0_4_0 :c1r0_5_0 :c1r0_c0_0 :c1r0_c1_0"/>
    <junction id=":c1r0_8_0" type="internal" x="186.94" y="3.00" incLanes=":c1r0_2_0" intLanes=":c1r0_c0_0 :c1r0_c1_0"/>
    <junction id=":c1r0_9_0" type="internal" x="174.98" y="-0.93" incLanes=":c1r0_5_0 c2r0_c1r0_1" intLanes=":c1r0_1_0 :c1r0_3_0 :c1r0_c0_0 :c1r0_c2_0"/>
    <junction id=":c1r1_14_0" type="internal" x="172.50" y="172.72" incLanes=":c1r1_0_0" intLanes=":c1r1_5_0 :c1r1_10_0 :c1r1_c0_0 :c1r1_c3_0"/>
    <junction id=":c1r1_15_0" type="internal" x="179.06" y="173.27" incLanes=":c1r1_3_0 c1r0_c1r1_1 c1r0_c1r1_2" intLanes=":c1r1_5_0 :c1r1_6_0 :c1r1_7_0 :c1r1_8_0 :c1r1_8_1 :c1r1_12_0 :c1r1_13_0 :c1r1_c0_0 :c1r1_c1_0"/>
    <junction id=":c1r1_16_0" type="internal" x="186.94" y="173.00" incLanes=":c1r1_4_0" intLanes=":c1r1_8_0 :c1r1_8_1 :c1r1_13_0 :c1r1_c0_0 :c1r1_c1_0"/>
    <junction id=":c1r1_17_0" type="internal" x="185.02" y="170.93" incLanes=":c1r1_6_0 mid_r1_a_c1r1_1" intLanes=":c1r1_1_0 :c1r1_1_1 :c1r1_3_0 :c1r1_8_0 :c1r1_8_1 :c1r1_10_0 :c1r1_11_0 :c1r1_12_0 :c1r1_c1_0 :c1r1_c2_0"/>
    <junction id=":c1r1_18_0" type="internal" x="187.50" y="167.28" incLanes=":c1r1_7_0" intLanes=":c1r1_3_0 :c1r1_12_0 :c1r1_c1_0 :c1r1_c2_0"/>
    <junction id=":c1r1_19_0" type="internal" x="180.94" y="166.73" incLanes=":c1r1_10_0 c1r2_c1r1_1 c1r2_c1r1_2" intLanes=":c1r1_0_0 :c1r1_1_0 :c1r1_1_1 :c1r1_5_0 :c1r1_6_0 :c1r1_12_0 :c1r1_13_0 :c1r1_c2_0 :c1r1_c3_0"/>
    <junction id=":c1r1_20_0" type="internal" x="173.06" y="167.00" incLanes=":c1r1_11_0" intLanes=":c1r1_1_0 :c1r1_1_1 :c1r1_6_0 :c1r1_c2_0 :c1r1_c3_0"/>
    <junction id=":c1r1_21_0" type="internal" x="174.98" y="169.07" incLanes=":c1r1_13_0 c2r1_c1r1_1" intLanes=":c1r1_1_0 :c1r1_1_1 :c1r1_3_0 :c1r1_4_0 :c1r1_5_0 :c1r1_8_0 :c1r1_8_1 :c1r1_10_0 :c1r1_c0_0 :c1r1_c3_0"/>
    <junction id=":c1r2_16_0" type="internal" x="172.50" y="356.40" incLanes=":c1r2_0_0" intLanes=":c1r2_5_0 :c1r2_5_1 :c1r2_11_0 :c1r2_c0_0 :c1r2_c3_0"/>
    <junction id=":c1r2_17_0" type="internal" x="179.08" y="355.70" incLanes=":c1r2_3_0 c1r1_c1r2_1 c1r1_c1r2_2" intLanes=":c1r2_5_0 :c1r2_5_1 :c1r2_7_0 :c1r2_8_0 :c1r2_9_0 :c1r2_9_1 :c1r2_13_0 :c1r2_13_1 :c1r2_15_0 :c1r2_c0_0 :c1r2_c1_0"/>
    <junction id=":c1r2_18_0" type="internal" x="186.40" y="357.50" incLanes=":c1r2_4_0" intLanes=":c1r2_9_0 :c1r2_9_1 :c1r2_15_0 :c1r2_c0_0 :c1r2_c1_0"/>
    <junction id=":c1r2_19_0" type="internal" x="185.70" y="350.92" incLanes=":c1r2_7_0 c0r2_c1r2_1 c0r2_c1r2_2" intLanes=":c1r2_1_0 :c1r2_1_1 :c1r2_3_0 :c1r2_9_0 :c1r2_9_1 :c1r2_11_0 :c1r2_12_0 :c1r2_13_0 :c1r2_13_1 :c1r2_c1_0 :c1r2_c2_0"/>
    <junction id=":c1r2_20_0" type="internal" x="187.50" y="343.60" incLanes=":c1r2_8_0" intLanes=":c1r2_3_0 :c1r2_13_0 :c1r2_13_1 :c1r2_c1_0 :c1r2_c2_0"/>
    <junction id=":c1r2_21_0" type="internal" x="180.92" y="344.30" incLanes=":c1r2_11_0 c1r3_c1r2_1 c1r3_c1r2_2" intLanes=":c1r2_0_0 :c1r2_1_0 :c1r2_1_1 :c1r2_5_0 :c1r2_5_1 :c1r2_7_0 :c1r2_13_0 :c1r2_13_1 :c1r2_15_0 :c1r2_c2_0 :c1r2_c3_0"/>
    <junction id=":c1r2_22_0" type="internal" x="173.60" y="342.50" incLanes=":c1r2_12_0" intLanes=":c1r2_1_0 :c1r2_1_1 :c1r2_7_0 :c1r2_c2_0 :c1r2_c3_0"/>
    <junction id=":c1r2_23_0" type="internal" x="174.30" y="349.08" incLanes=":c1r2_15_0 c2r2_c1r2_1 c2r2_c1r2_2" intLanes=":c1r2_1_0 :c1r2_1_1 :c1r2_3_0 :c1r2_4_0 :c1r2_5_0 :c1r2_5_1 :c1r2_9_0 :c1r2_9_1 :c1r2_11_0 :c1r2_c0_0 :c1r2_c3_0"/>
    <junction id=":c1r3_14_0" type="internal" x="172.50" y="522.72" incLanes=":c1r3_0_0" intLanes=":c1r3_5_0 :c1r3_10_0 :c1r3_c0_0 :c1r3_c3_0"/>
    <junction id=":c1r3_15_0" type="internal" x="179.06" y="523.27" incLanes=":c1r3_3_0 c1r2_c1r3_1 c1r2_c1r3_2" intLanes=":c1r3_5_0 :c1r3_6_0 :c1r3_7_0 :c1r3_8_0 :c1r3_8_1 :c1r3_12_0 :c1r3_13_0 :c1r3_c0_0 :c1r3_c1_0"/>
    <junction id=":c1r3_16_0" type="internal" x="186.94" y="523.00" incLanes=":c1r3_4_0" intLanes=":c1r3_8_0 :c1r3_8_1 :c1r3_13_0 :c1r3_c0_0 :c1r3_c1_0"/>
    <junction id=":c1r3_17_0" type="internal" x="185.02" y="520.93" incLanes=":c1r3_6_0 c0r3_c1r3_1" intLanes=":c1r3_1_0 :c1r3_1_1 :c1r3_3_0 :c1r3_8_0 :c1r3_8_1 :c1r3_10_0 :c1r3_11_0 :c1r3_12_0 :c1r3_c1_0 :c1r3_c2_0"/>
    <junction id=":c1r3_18_0" type="internal" x="187.50" y="517.28" incLanes=":c1r3_7_0" intLanes=":c1r3_3_0 :c1r3_12_0 :c1r3_c1_0 :c1r3_c2_0"/>
    <junction id=":c1r3_19_0" type="internal" x="180.94" y="516.73" incLanes=":c1r3_10_0 c1r4_c1r3_1 c1r4_c1r3_2" intLanes=":c1r3_0_0 :c1r3_1_0 :c1r3_1_1 :c1r3_5_0 :c1r3_6_0 :c1r3_12_0 :c1r3_13_0 :c1r3_c2_0 :c1r3_c3_0"/>
    <junction id=":c1r3_20_0" type="internal" x="173.06" y="517.00" incLanes=":c1r3_11_0" intLanes=":c1r3_1_0 :c1r3_1_1 :c1r3_6_0 :c1r3_c2_0 :c1r3_c3_0"/>
    <junction id=":c1r3_21_0" type="internal" x="174.98" y="519.07" incLanes=":c1r3_13_0 c2r3_c1r3_1" intLanes=":c1r3_1_0 :c1r3_1_1 :c1r3_3_0 :c1r3_4_0 :c1r3_5_0 :c1r3_8_0 :c1r3_8_1 :c1r3_10_0 :c1r3_c0_0 :c1r3_c3_0"/>
    <junction id=":c1r4_6_0" type="internal" x="185.02" y="700.93" incLanes=":c1r4_1_0 c0r4_c1r4_1" intLanes=":c1r4_3_0 :c1r4_5_0 :c1r4_c0_0 :c1r4_c1_0"/>
    <junction id=":c1r4_7_0" type="internal" x="187.50" y="697.28" incLanes=":c1r4_2_0" intLanes=":c1r4_5_0 :c1r4_c0_0 :c1r4_c1_0"/>
    <junction id=":c1r4_8_0" type="internal" x="172.50" y="701.37" incLanes=":c1r4_3_0" intLanes=":c1r4_0_0 :c1r4_1_0 :c1r4_5_0 :c1r4_c1_0 :c1r4_c2_0"/>
    <junction id=":c1r4_9_0" type="internal" x="173.06" y="697.00" incLanes=":c1r4_4_0" intLanes=":c1r4_c1_0 :c1r4_c2_0"/>
    <junction id=":c2r0_6_0" type="internal" x="353.00" y="3.50" incLanes=":c2r0_2_0" intLanes=":c2r0_5_0 :c2r0_c0_0 :c2r0_c1_0"/>
    <junction id=":c2r0_7_0" type="internal" x="346.90" y="-0.96" incLanes=":c2r0_5_0 c3r0_c2r0_1" intLanes=":c2r0_1_0 :c2r0_2_0 :c2r0_3_0 :c2r0_c0_0 :c2r0_c2_0"/>
    <junction id=":c2r1_12_0" type="internal" x="353.00" y="173.50" incLanes=":c2r1_3_0" intLanes=":c2r1_7_0 :c2r1_11_0 :c2r1_c0_0 :c2r1_c1_0"/>
    <junction id=":c2r1_13_0" type="internal" x="353.31" y="170.26" incLanes=":c2r1_5_0 c1r1_c2r1_1" intLanes=":c2r1_1_0 :c2r1_2_0 :c2r1_7_0 :c2r1_8_0 :c2r1_9_0 :c2r1_10_0 :c2r1_c1_0 :c2r1_c2_0"/>
    <junction id=":c2r1_14_0" type="internal" x="347.00" y="166.50" incLanes=":c2r1_9_0" intLanes=":c2r1_1_0 :c2r1_5_0 :c2r1_c2_0 :c2r1_c3_0"/>
    <junction id=":c2r1_15_0" type="internal" x="346.69" y="169.74" incLanes=":c2r1_11_0 c3r1_c2r1_1" intLanes=":c2r1_1_0 :c2r1_2_0 :c2r1_3_0 :c2r1_4_0 :c2r1_7_0 :c2r1_8_0 :c2r1_c0_0 :c2r1_c3_0"/>
    <junction id=":c2r2_14_0" type="internal" x="347.00" y="356.94" incLanes=":c2r2_0_0" intLanes=":c2r2_4_0 :c2r2_4_1 :c2r2_9_0 :c2r2_c0_0 :c2r2_c3_0"/>
    <junction id=":c2r2_15_0" type="internal" x="349.07" y="355.02" incLanes=":c2r2_2_0 c2r1_c2r2_1" intLanes=":c2r2_4_0 :c2r2_4_1 :c2r2_6_0 :c2r2_7_0 :c2r2_8_0 :c2r2_11_0 :c2r2_11_1 :c2r2_13_0 :c2r2_c0_0 :c2r2_c1_0"/>
    <junction id=":c2r2_16_0" type="internal" x="352.72" y="357.50" incLanes=":c2r2_3_0" intLanes=":c2r2_8_0 :c2r2_13_0 :c2r2_c0_0 :c2r2_c1_0"/>
    <junction id=":c2r2_17_0" type="internal" x="353.27" y="350.94" incLanes=":c2r2_6_0 c1r2_c2r2_1 c1r2_c2r2_2" intLanes=":c2r2_1_0 :c2r2_2_0 :c2r2_8_0 :c2r2_9_0 :c2r2_10_0 :c2r2_11_0 :c2r2_11_1 :c2r2_c1_0 :c2r2_c2_0"/>
    <junction id=":c2r2_18_0" type="internal" x="353.00" y="343.06" incLanes=":c2r2_7_0" intLanes=":c2r2_2_0 :c2r2_11_0 :c2r2_11_1 :c2r2_c1_0 :c2r2_c2_0"/>
    <junction id=":c2r2_19_0" type="internal" x="350.93" y="344.98" incLanes=":c2r2_9_0 c2r3_c2r2_1" intLanes=":c2r2_0_0 :c2r2_1_0 :c2r2_4_0 :c2r2_4_1 :c2r2_6_0 :c2r2_11_0 :c2r2_11_1 :c2r2_13_0 :c2r2_c2_0 :c2r2_c3_0"/>
    <junction id=":c2r2_20_0" type="internal" x="347.28" y="342.50" incLanes=":c2r2_10_0" intLanes=":c2r2_1_0 :c2r2_6_0 :c2r2_c2_0 :c2r2_c3_0"/>
    <junction id=":c2r2_21_0" type="internal" x="346.73" y="349.06" incLanes=":c2r2_13_0 mid_r2_b_c2r2_1 mid_r2_b_c2r2_2" intLanes=":c2r2_1_0 :c2r2_2_0 :c2r2_3_0 :c2r2_4_0 :c2r2_4_1 :c2r2_8_0 :c2r2_9_0 :c2r2_c0_0 :c2r2_c3_0"/>
    <junction id=":c2r3_12_0" type="internal" x="353.00" y="523.50" incLanes=":c2r3_3_0" intLanes=":c2r3_7_0 :c2r3_11_0 :c2r3_c0_0 :c2r3_c1_0"/>
    <junction id=":c2r3_13_0" type="internal" x="353.31" y="520.26" incLanes=":c2r3_5_0 c1r3_c2r3_1" intLanes=":c2r3_1_0 :c2r3_2_0 :c2r3_7_0 :c2r3_8_0 :c2r3_9_0 :c2r3_10_0 :c2r3_c1_0 :c2r3_c2_0"/>
    <junction id=":c2r3_14_0" type="internal" x="347.00" y="516.50" incLanes=":c2r3_9_0" intLanes=":c2r3_1_0 :c2r3_5_0 :c2r3_c2_0 :c2r3_c3_0"/>
    <junction id=":c2r3_15_0" type="internal" x="346.69" y="519.74" incLanes=":c2r3_11_0 c3r3_c2r3_1" intLanes=":c2r3_1_0 :c2r3_2_0 :c2r3_3_0 :c2r3_4_0 :c2r3_7_0 :c2r3_8_0 :c2r3_c0_0 :c2r3_c3_0"/>
    <junction id=":c2r4_6_0" type="internal" x="353.10" y="700.96" incLanes=":c2r4_1_0 c1r4_c2r4_1" intLanes=":c2r4_3_0 :c2r4_4_0 :c2r4_5_0 :c2r4_c0_0 :c2r4_c1_0"/>
    <junction id=":c2r4_7_0" type="internal" x="347.00" y="696.50" incLanes=":c2r4_4_0" intLanes=":c2r4_1_0 :c2r4_c1_0 :c2r4_c2_0"/>
    <junction id=":c3r0_6_0" type="internal" x="533.00" y="3.50" incLanes=":c3r0_2_0" intLanes=":c3r0_5_0 :c3r0_c0_0 :c3r0_c1_0"/>
    <junction id=":c3r0_7_0" type="internal" x="526.90" y="-0.96" incLanes=":c3r0_5_0 c4r0_c3r0_1" intLanes=":c3r0_1_0 :c3r0_2_0 :c3r0_3_0 :c3r0_c0_0 :c3r0_c2_0"/>
    <junction id=":c3r1_12_0" type="internal" x="533.00" y="173.50" incLanes=":c3r1_3_0" intLanes=":c3r1_7_0 :c3r1_11_0 :c3r1_c0_0 :c3r1_c1_0"/>
    <junction id=":c3r1_13_0" type="internal" x="533.31" y="170.26" incLanes=":c3r1_5_0 c2r1_c3r1_1" intLanes=":c3r1_1_0 :c3r1_2_0 :c3r1_7_0 :c3r1_8_0 :c3r1_9_0 :c3r1_10_0 :c3r1_c1_0 :c3r1_c2_0"/>
    <junction id=":c3r1_14_0" type="internal" x="527.00" y="166.50" incLanes=":c3r1_9_0" intLanes=":c3r1_1_0 :c3r1_5_0 :c3r1_c2_0 :c3r1_c3_0"/>
    <junction id=":c3r1_15_0" type="internal" x="526.69" y="169.74" incLanes=":c3r1_11_0 c4r1_c3r1_1" intLanes=":c3r1_1_0 :c3r1_2_0 :c3r1_3_0 :c3r1_4_0 :c3r1_7_0 :c3r1_8_0 :c3r1_c0_0 :c3r1_c3_0"/>
    <junction id=":c3r2_14_0" type="internal" x="527.00" y="356.94" incLanes=":c3r2_0_0" intLanes=":c3r2_4_0 :c3r2_4_1 :c3r2_9_0 :c3r2_c0_0 :c3r2_c3_0"/>
    <junction id=":c3r2_15_0" type="internal" x="529.07" y="355.02" incLanes=":c3r2_2_0 c3r1_c3r2_1" intLanes=":c3r2_4_0 :c3r2_4_1 :c3r2_6_0 :c3r2_7_0 :c3r2_8_0 :c3r2_11_0 :c3r2_11_1 :c3r2_13_0 :c3r2_c0_0 :c3r2_c1_0"/>
    <junction id=":c3r2_16_0" type="internal" x="532.72" y="357.50" incLanes=":c3r2_3_0" intLanes=":c3r2_8_0 :c3r2_13_0 :c3r2_c0_0 :c3r2_c1_0"/>
    <junction id=":c3r2_17_0" type="internal" x="533.27" y="350.94" incLanes=":c3r2_6_0 mid_r2_b_c3r2_1 mid_r2_b_c3r2_2" intLanes=":c3r2_1_0 :c3r2_2_0 :c3r2_8_0 :c3r2_9_0 :c3r2_10_0 :c3r2_11_0 :c3r2_11_1 :c3r2_c1_0 :c3r2_c2_0"/>
    <junction id=":c3r2_18_0" type="internal" x="533.00" y="343.06" incLanes=":c3r2_7_0" intLanes=":c3r2_2_0 :c3r2_11_0 :c3r2_11_1 :c3r2_c1_0 :c3r2_c2_0"/>
    <junction id=":c3r2_19_0" type="internal" x="530.93" y="344.98" incLanes=":c3r2_9_0 c3r3_c3r2_1" intLanes=":c3r2_0_0 :c3r2_1_0 :c3r2_4_0 :c3r2_4_1 :c3r2_6_0 :c3r2_11_0 :c3r2_11_1 :c3r2_13_0 :c3r2_c2_0 :c3r2_c3_0"/>
    <junction id=":c3r2_20_0" type="internal" x="527.28" y="342.50" incLanes=":c3r2_10_0" intLanes=":c3r2_1_0 :c3r2_6_0 :c3r2_c2_0 :c3r2_c3_0"/>
    <junction id=":c3r2_21_0" type="internal" x="526.73" y="349.06" incLanes=":c3r2_13_0 c4r2_c3r2_1 c4r2_c3r2_2" intLanes=":c3r2_1_0 :c3r2_2_0 :c3r2_3_0 :c3r2_4_0 :c3r2_4_1 :c3r2_8_0 :c3r2_9_0 :c3r2_c0_0 :c3r2_c3_0"/>
    <junction id=":c3r3_12_0" type="internal" x="533.00" y="523.50" incLanes=":c3r3_3_0" intLanes=":c3r3_7_0 :c3r3_11_0 :c3r3_c0_0 :c3r3_c1_0"/>
    <junction id=":c3r3_13_0" type="internal" x="533.31" y="520.26" incLanes=":c3r3_5_0 c2r3_c3r3_1" intLanes=":c3r3_1_0 :c3r3_2_0 :c3r3_7_0 :c3r3_8_0 :c3r3_9_0 :c3r3_10_0 :c3r3_c1_0 :c3r3_c2_0"/>
    <junction id=":c3r3_14_0" type="internal" x="527.00" y="516.50" incLanes=":c3r3_9_0" intLanes=":c3r3_1_0 :c3r3_5_0 :c3r3_c2_0 :c3r3_c3_0"/>
    <junction id=":c3r3_15_0" type="internal" x="526.69" y="519.74" incLanes=":c3r3_11_0 c4r3_c3r3_1" intLanes=":c3r3_1_0 :c3r3_2_0 :c3r3_3_0 :c3r3_4_0 :c3r3_7_0 :c3r3_8_0 :c3r3_c0_0 :c3r3_c3_0"/>
    <junction id=":c3r4_6_0" type="internal" x="533.10" y="700.96" incLanes=":c3r4_1_0 c2r4_c3r4_1" intLanes=":c3r4_3_0 :c3r4_4_0 :c3r4_5_0 :c3r4_c0_0 :c3r4_c1_0"/>
    <junction id=":c3r4_7_0" type="internal" x="527.00" y="696.50" incLanes=":c3r4_4_0" intLanes=":c3r4_1_0 :c3r4_c1_0 :c3r4_c2_0"/>
    <junction id=":c4r0_6_0" type="internal" x="692.50" y="2.72" incLanes=":c4r0_0_0" intLanes=":c4r0_3_0 :c4r0_c0_0 :c4r0_c2_0"/>
    <junction id=":c4r0_7_0" type="internal" x="707.50" y="-1.37" incLanes=":c4r0_1_0" intLanes=":c4r0_3_0 :c4r0_4_0 :c4r0_5_0 :c4r0_c0_0 :c4r0_c1_0"/>
    <junction id=":c4r0_8_0" type="internal" x="706.94" y="3.00" incLanes=":c4r0_2_0" intLanes=":c4r0_c0_0 :c4r0_c1_0"/>
    <junction id=":c4r0_9_0" type="internal" x="694.98" y="-0.93" incLanes=":c4r0_5_0 c5r0_c4r0_1" intLanes=":c4r0_1_0 :c4r0_3_0 :c4r0_c0_0 :c4r0_c2_0"/>
    <junction id=":c4r1_14_0" type="internal" x="692.50" y="172.72" incLanes=":c4r1_0_0" intLanes=":c4r1_5_0 :c4r1_10_0 :c4r1_c0_0 :c4r1_c3_0"/>
    <junction id=":c4r1_15_0" type="internal" x="699.06" y="173.27" incLanes=":c4r1_3_0 c4r0_c4r1_1 c4r0_c4r1_2" intLanes=":c4r1_5_0 :c4r1_6_0 :c4r1_7_0 :c4r1_8_0 :c4r1_8_1 :c4r1_12_0 :c4r1_13_0 :c4r1_c0_0 :c4r1_c1_0"/>
    <junction id=":c4r1_16_0" type="internal" x="706.94" y="173.00" incLanes=":c4r1_4_0" intLanes=":c4r1_8_0 :c4r1_8_1 :c4r1_13_0 :c4r1_c0_0 :c4r1_c1_0"/>
    <junction id=":c4r1_17_0" type="internal" x="705.02" y="170.93" incLanes=":c4r1_6_0 c3r1_c4r1_1" intLanes=":c4r1_1_0 :c4r1_1_1 :c4r1_3_0 :c4r1_8_0 :c4r1_8_1 :c4r1_10_0 :c4r1_11_0 :c4r1_12_0 :c4r1_c1_0 :c4r1_c2_0"/>
    <junction id=":c4r1_18_0" type="internal" x="707.50" y="167.28" incLanes=":c4r1_7_0" intLanes=":c4r1_3_0 :c4r1_12_0 :c4r1_c1_0 :c4r1_c2_0"/>
    <junction id=":c4r1_19_0" type="internal" x="700.94" y="166.73" incLanes=":c4r1_10_0 c4r2_c4r1_1 c4r2_c4r1_2" intLanes=":c4r1_0_0 :c4r1_1_0 :c4r1_1_1 :c4r1_5_0 :c4r1_6_0 :c4r1_12_0 :c4r1_13_0 :c4r1_c2_0 :c4r1_c3_0"/>
    <junction id=":c4r1_20_0" type="internal" x="693.06" y="167.00" incLanes=":c4r1_11_0" intLanes=":c4r1_1_0 :c4r1_1_1 :c4r1_6_0 :c4r1_c2_0 :c4r1_c3_0"/>
    <junction id=":c4r1_21_0" type="internal" x="694.98" y="169.07" incLanes=":c4r1_13_0 c5r1_c4r1_1" intLanes=":c4r1_1_0 :c4r1_1_1 :c4r1_3_0 :c4r1_4_0 :c4r1_5_0 :c4r1_8_0 :c4r1_8_1 :c4r1_10_0 :c4r1_c0_0 :c4r1_c3_0"/>
    <junction id=":c4r2_16_0" type="internal" x="692.50" y="356.40" incLanes=":c4r2_0_0" intLanes=":c4r2_5_0 :c4r2_5_1 :c4r2_11_0 :c4r2_c0_0 :c4r2_c3_0"/>
    <junction id=":c4r2_17_0" type="internal" x="699.08" y="355.70" incLanes=":c4r2_3_0 c4r1_c4r2_1 c4r1_c4r2_2" intLanes=":c4r2_5_0 :c4r2_5_1 :c4r2_7_0 :c4r2_8_0 :c4r2_9_0 :c4r2_9_1 :c4r2_13_0 :c4r2_13_1 :c4r2_15_0 :c4r2_c0_0 :c4r2_c1_0"/>
    <junction id=":c4r2_18_0" type="internal" x="706.40" y="357.50" incLanes=":c4r2_4_0" intLanes=":c4r2_9_0 :c4r2_9_1 :c4r2_15_0 :c4r2_c0_0 :c4r2_c1_0"/>
    <junction id=":c4r2_19_0" type="internal" x="705.70" y="350.92" incLanes=":c4r2_7_0 c3r2_c4r2_1 c3r2_c4r2_2" intLanes=":c4r2_1_0 :c4r2_1_1 :c4r2_3_0 :c4r2_9_0 :c4r2_9_1 :c4r2_11_0 :c4r2_12_0 :c4r2_13_0 :c4r2_13_1 :c4r2_c1_0 :c4r2_c2_0"/>
    <junction id=":c4r2_20_0" type="internal" x="707.50" y="343.60" incLanes=":c4r2_8_0" intLanes=":c4r2_3_0 :c4r2_13_0 :c4r2_13_1 :c4r2_c1_0 :c4r2_c2_0"/>
    <junction id=":c4r2_21_0" type="internal" x="700.92" y="344.30" incLanes=":c4r2_11_0 c4r3_c4r2_1 c4r3_c4r2_2" intLanes=":c4r2_0_0 :c4r2_1_0 :c4r2_1_1 :c4r2_5_0 :c4r2_5_1 :c4r2_7_0 :c4r2_13_0 :c4r2_13_1 :c4r2_15_0 :c4r2_c2_0 :c4r2_c3_0"/>
    <junction id=":c4r2_22_0" type="internal" x="693.60" y="342.50" incLanes=":c4r2_12_0" intLanes=":c4r2_1_0 :c4r2_1_1 :c4r2_7_0 :c4r2_c2_0 :c4r2_c3_0"/>
    <junction id=":c4r2_23_0" type="internal" x="694.30" y="349.08" incLanes=":c4r2_15_0 c5r2_c4r2_1 c5r2_c4r2_2" intLanes=":c4r2_1_0 :c4r2_1_1 :c4r2_3_0 :c4r2_4_0 :c4r2_5_0 :c4r2_5_1 :c4r2_9_0 :c4r2_9_1 :c4r2_11_0 :c4r2_c0_0 :c4r2_c3_0"/>
    <junction id=":c4r3_14_0" type="internal" x="692.50" y="522.72" incLanes=":c4r3_0_0" intLanes=":c4r3_5_0 :c4r3_10_0 :c4r3_c0_0 :c4r3_c3_0"/>
    <junction id=":c4r3_15_0" type="internal" x="699.06" y="523.27" incLanes=":c4r3_3_0 c4r2_c4r3_1 c4r2_c4r3_2" intLanes=":c4r3_5_0 :c4r3_6_0 :c4r3_7_0 :c4r3_8_0 :c4r3_8_1 :c4r3_12_0 :c4r3_13_0 :c4r3_c0_0 :c4r3_c1_0"/>
    <junction id=":c4r3_16_0" type="internal" x="706.94" y="523.00" incLanes=":c4r3_4_0" intLanes=":c4r3_8_0 :c4r3_8_1 :c4r3_13_0 :c4r3_c0_0 :c4r3_c1_0"/>
    <junction id=":c4r3_17_0" type="internal" x="705.02" y="520.93" incLanes=":c4r3_6_0 c3r3_c4r3_1" intLanes=":c4r3_1_0 :c4r3_1_1 :c4r3_3_0 :c4r3_8_0 :c4r3_8_1 :c4r3_10_0 :c4r3_11_0 :c4r3_12_0 :c4r3_c1_0 :c4r3_c2_0"/>
    <junction id=":c4r3_18_0" type="internal" x="707.50" y="517.28" incLanes=":c4r3_7_0" intLanes=":c4r3_3_0 :c4r3_12_0 :c4r3_c1_0 :c4r3_c2_0"/>
    <junction id=":c4r3_19_0" type="internal" x="700.94" y="516.73" incLanes=":c4r3_10_0 c4r4_c4r3_1 c4r4_c4r3_2" intLanes=":c4r3_0_0 :c4r3_1_0 :c4r3_1_1 :c4r3_5_0 :c4r3_6_0 :c4r3_12_0 :c4r3_13_0 :c4r3_c2_0 :c4r3_c3_0"/>
    <junction id=":c4r3_20_0" type="internal" x="693.06" y="517.00" incLanes=":c4r3_11_0" intLanes=":c4r3_1_0 :c4r3_1_1 :c4r3_6_0 :c4r3_c2_0 :c4r3_c3_0"/>
    <junction id=":c4r3_21_0" type="internal" x="694.98" y="519.07" incLanes=":c4r3_13_0 mid_r3_d_c4r3_1" intLanes=":c4r3_1_0 :c4r3_1_1 :c4r3_3_0 :c4r3_4_0 :c4r3_5_0 :c4r3_8_0 :c4r3_8_1 :c4r3_10_0 :c4r3_c0_0 :c4r3_c3_0"/>
    <junction id=":c4r4_6_0" type="internal" x="705.02" y="700.93" incLanes=":c4r4_1_0 c3r4_c4r4_1" intLanes=":c4r4_3_0 :c4r4_5_0 :c4r4_c0_0 :c4r4_c1_0"/>
    <junction id=":c4r4_7_0" type="internal" x="707.50" y="697.28" incLanes=":c4r4_2_0" intLanes=":c4r4_5_0 :c4r4_c0_0 :c4r4_c1_0"/>
    <junction id=":c4r4_8_0" type="internal" x="692.50" y="701.37" incLanes=":c4r4_3_0" intLanes=":c4r4_0_0 :c4r4_1_0 :c4r4_5_0 :c4r4_c1_0 :c4r4_c2_0"/>
    <junction id=":c4r4_9_0" type="internal" x="693.06" y="697.00" incLanes=":c4r4_4_0" intLanes=":c4r4_c1_0 :c4r4_c2_0"/>
    <junction id=":c5r1_6_0" type="internal" x="877.00" y="166.50" incLanes=":c5r1_4_0" intLanes=":c5r1_1_0 :c5r1_c1_0 :c5r1_c2_0"/>
    <junction id=":c5r2_6_0" type="internal" x="877.00" y="356.94" incLanes=":c5r2_0_0" intLanes=":c5r2_c0_0 :c5r2_c2_0"/>
    <junction id=":c5r2_7_0" type="internal" x="880.93" y="344.98" incLanes=":c5r2_3_0 c5r3_c5r2_1" intLanes=":c5r2_1_0 :c5r2_5_0 :c5r2_c1_0 :c5r2_c2_0"/>
    <junction id=":c5r2_8_0" type="internal" x="877.28" y="342.50" incLanes=":c5r2_4_0" intLanes=":c5r2_1_0 :c5r2_c1_0 :c5r2_c2_0"/>
    <junction id=":c5r2_9_0" type="internal" x="881.37" y="357.50" incLanes=":c5r2_5_0" intLanes=":c5r2_1_0 :c5r2_2_0 :c5r2_3_0 :c5r2_c0_0 :c5r2_c2_0"/>
    <junction id=":c5r3_6_0" type="internal" x="877.00" y="516.50" incLanes=":c5r3_4_0" intLanes=":c5r3_1_0 :c5r3_c1_0 :c5r3_c2_0"/>

    <connection from="c0r0_c0r1" to="c0r1_mid_r1_a" fromLane="1" toLane="1" via=":c0r1_4_0" dir="r" state="m"/>
    <connection from="c0r0_c0r1" to="c0r1_c0r2" fromLane="1" toLane="1" via=":c0r1_5_0" dir="s" state="m"/>
    <connection from="c0r0_c1r0" to="c1r0_c2r0" fromLane="1" toLane="1" via=":c1r0_4_0" tl="c1r0" linkIndex="4" dir="s" state="o"/>
    <connection from="c0r0_c1r0" to="c1r0_c1r1" fromLane="1" toLane="2" via=":c1r0_5_0" tl="c1r0" linkIndex="5" dir="l" state="o"/>
    <connection from="c0r1_c0r0" to="c0r0_c1r0" fromLane="1" toLane="1" via=":c0r0_0_0" dir="l" state="M"/>
    <connection from="c0r1_c0r2" to="c0r2_c1r2" fromLane="1" toLane="1" via=":c0r2_4_0" tl="c0r2" linkIndex="4" dir="r" state="o"/>
    <connection from="c0r1_c0r2" to="c0r2_c0r3" fromLane="1" toLane="1" via=":c0r2_5_0" tl="c0r2" linkIndex="5" dir="s" state="o"/>
    <connection from="c0r1_mid_r1_a" to="mid_r1_a_c1r1" fromLane="1" toLane="1" via=":mid_r1_a_1_0" dir="s" state="M"/>
    <connection from="c0r2_c0r1" to="c0r1_c0r0" fromLane="1" toLane="1" via=":c0r1_0_0" dir="s" state="m"/>
    <connection from="c0r2_c0r1" to="c0r1_mid_r1_a" fromLane="1" toLane="1" via=":c0r1_1_0" dir="l" state="m"/>
    <connection from="c0r2_c0r3" to="c0r3_c1r3" fromLane="1" toLane="1" via=":c0r3_4_0" dir="r" state="m"/>
    <connection from="c0r2_c0r3" to="c0r3_mid_c0_e" fromLane="1" toLane="1" via=":c0r3_5_0" dir="s" state="m"/>
    <connection from="c0r2_c1r2" to="c1r2_c1r1" fromLane="1" toLane="1" via=":c1r2_12_0" tl="c1r2" linkIndex="12" dir="r" state="o"/>
    <connection from="c0r2_c1r2" to="c1r2_c2r2" fromLane="1" toLane="1" via=":c1r2_13_0" tl="c1r2" linkIndex="13" dir="s" state="o"/>
    <connection from="c0r2_c1r2" to="c1r2_c2r2" fromLane="2" toLane="2" via=":c1r2_13_1" tl="c1r2" linkIndex="14" dir="s" state="o"/>
    <connection from="c0r2_c1r2" to="c1r2_c1r3" fromLane="2" toLane="2" via=":c1r2_15_0" tl="c1r2" linkIndex="15" dir="l" state="o"/>
    <connection from="c0r3_c0r2" to="c0r2_c0r1" fromLane="1" toLane="1" via=":c0r2_0_0" tl="c0r2" linkIndex="0" dir="s" state="o"/>
    <connection from="c0r3_c0r2" to="c0r2_c1r2" fromLane="1" toLane="2" via=":c0r2_1_0" tl="c0r2" linkIndex="1" dir="l" state="o"/>
    <connection from="c0r3_c1r3" to="c1r3_c1r2" fromLane="1" toLane="1" via=":c1r3_11_0" tl="c1r3" linkIndex="11" dir="r" state="o"/>
    <connection from="c0r3_c1r3" to="c1r3_c2r3" fromLane="1" toLane="1" via=":c1r3_12_0" tl="c1r3" linkIndex="12" dir="s" state="o"/>
    <connection from="c0r3_c1r3" to="c1r3_c1r4" fromLane="1" toLane="2" via=":c1r3_13_0" tl="c1r3" linkIndex="13" dir="l" state="o"/>
    <connection from="c0r3_mid_c0_e" to="mid_c0_e_c0r4" fromLane="1" toLane="1" via=":mid_c0_e_1_0" dir="s" state="M"/>
    <connection from="c0r4_c1r4" to="c1r4_c1r3" fromLane="1" toLane="1" via=":c1r4_4_0" tl="c1r4" linkIndex="4" dir="r" state="o"/>
    <connection from="c0r4_c1r4" to="c1r4_c2r4" fromLane="1" toLane="1" via=":c1r4_5_0" tl="c1r4" linkIndex="5" dir="s" state="o"/>
    <connection from="c0r4_mid_c0_e" to="mid_c0_e_c0r3" fromLane="1" toLane="1" via=":mid_c0_e_0_0" dir="s" state="M"/>
    <connection from="c1r0_c0r0" to="c0r0_c0r1" fromLane="1" toLane="1" via=":c0r0_1_0" dir="r" state="m"/>
    <connection from="c1r0_c1r1" to="c1r1_c2r1" fromLane="1" toLane="1" via=":c1r1_7_0" tl="c1r1" linkIndex="7" dir="r" state="o"/>
    <connection from="c1r0_c1r1" to="c1r1_c1r2" fromLane="1" toLane="1" via=":c1r1_8_0" tl="c1r1" linkIndex="8" dir="s" state="o"/>
    <connection from="c1r0_c1r1" to="c1r1_c1r2" fromLane="2" toLane="2" via=":c1r1_8_1" tl="c1r1" linkIndex="9" dir="s" state="o"/>
    <connection from="c1r0_c1r1" to="c1r1_mid_r1_a" fromLane="2" toLane="1" via=":c1r1_10_0" tl="c1r1" linkIndex="10" dir="l" state="o"/>
    <connection from="c1r0_c2r0" to="c2r0_c3r0" fromLane="1" toLane="1" via=":c2r0_4_0" dir="s" state="M"/>
    <connection from="c1r0_c2r0" to="c2r0_c2r1" fromLane="1" toLane="1" via=":c2r0_5_0" dir="l" state="m"/>
    <connection from="c1r1_c1r0" to="c1r0_c0r0" fromLane="1" toLane="1" via=":c1r0_0_0" tl="c1r0" linkIndex="0" dir="r" state="o"/>
    <connection from="c1r1_c1r0" to="c1r0_c2r0" fromLane="2" toLane="1" via=":c1r0_1_0" tl="c1r0" linkIndex="1" dir="l" state="o"/>
    <connection from="c1r1_c1r2" to="c1r2_c2r2" fromLane="1" toLane="1" via=":c1r2_8_0" tl="c1r2" linkIndex="8" dir="r" state="o"/>
    <connection from="c1r1_c1r2" to="c1r2_c1r3" fromLane="1" toLane="1" via=":c1r2_9_0" tl="c1r2" linkIndex="9" dir="s" state="o"/>
    <connection from="c1r1_c1r2" to="c1r2_c1r3" fromLane="2" toLane="2" via=":c1r2_9_1" tl="c1r2" linkIndex="10" dir="s" state="o"/>
    <connection from="c1r1_c1r2" to="c1r2_c0r2" fromLane="2" toLane="2" via=":c1r2_11_0" tl="c1r2" linkIndex="11" dir="l" state="o"/>
    <connection from="c1r1_c2r1" to="c2r1_c2r0" fromLane="1" toLane="1" via=":c2r1_9_0" dir="r" state="m"/>
    <connection from="c1r1_c2r1" to="c2r1_c3r1" fromLane="1" toLane="1" via=":c2r1_10_0" dir="s" state="M"/>
    <connection from="c1r1_c2r1" to="c2r1_c2r2" fromLane="1" toLane="1" via=":c2r1_11_0" dir="l" state="m"/>
    <connection from="c1r1_mid_r1_a" to="mid_r1_a_c0r1" fromLane="1" toLane="1" via=":mid_r1_a_0_0" dir="s" state="M"/>
    <connection from="c1r2_c0r2" to="c0r2_c0r3" fromLane="1" toLane="1" via=":c0r2_2_0" tl="c0r2" linkIndex="2" dir="r" state="o"/>
    <connection from="c1r2_c0r2" to="c0r2_c0r1" fromLane="2" toLane="1" via=":c0r2_3_0" tl="c0r2" linkIndex="3" dir="l" state="o"/>
    <connection from="c1r2_c1r1" to="c1r1_mid_r1_a" fromLane="1" toLane="1" via=":c1r1_0_0" tl="c1r1" linkIndex="0" dir="r" state="o"/>
    <connection from="c1r2_c1r1" to="c1r1_c1r0" fromLane="1" toLane="1" via=":c1r1_1_0" tl="c1r1" linkIndex="1" dir="s" state="o"/>
    <connection from="c1r2_c1r1" to="c1r1_c1r0" fromLane="2" toLane="2" via=":c1r1_1_1" tl="c1r1" linkIndex="2" dir="s" state="o"/>
    <connection from="c1r2_c1r1" to="c1r1_c2r1" fromLane="2" toLane="1" via=":c1r1_3_0" tl="c1r1" linkIndex="3" dir="l" state="o"/>
    <connection from="c1r2_c1r3" to="c1r3_c2r3" fromLane="1" toLane="1" via=":c1r3_7_0" tl="c1r3" linkIndex="7" dir="r" state="o"/>
    <connection from="c1r2_c1r3" to="c1r3_c1r4" fromLane="1" toLane="1" via=":c1r3_8_0" tl="c1r3" linkIndex="8" dir="s" state="o"/>
    <connection from="c1r2_c1r3" to="c1r3_c1r4" fromLane="2" toLane="2" via=":c1r3_8_1" tl="c1r3" linkIndex="9" dir="s" state="o"/>
    <connection from="c1r2_c1r3" to="c1r3_c0r3" fromLane="2" toLane="1" via=":c1r3_10_0" tl="c1r3" linkIndex="10" dir="l" state="o"/>
    <connection from="c1r2_c2r2" to="c2r2_c2r1" fromLane="1" toLane="1" via=":c2r2_10_0" tl="c2r2" linkIndex="10" dir="r" state="o"/>
    <connection from="c1r2_c2r2" to="c2r2_mid_r2_b" fromLane="1" toLane="1" via=":c2r2_11_0" tl="c2r2" linkIndex="11" dir="s" state="o"/>
    <connection from="c1r2_c2r2" to="c2r2_mid_r2_b" fromLane="2" toLane="2" via=":c2r2_11_1" tl="c2r2" linkIndex="12" dir="s" state="o"/>
    <connection from="c1r2_c2r2" to="c2r2_c2r3" fromLane="2" toLane="1" via=":c2r2_13_0" tl="c2r2" linkIndex="13" dir="l" state="o"/>
    <connection from="c1r3_c0r3" to="c0r3_mid_c0_e" fromLane="1" toLane="1" via=":c0r3_2_0" dir="r" state="m"/>
    <connection from="c1r3_c0r3" to="c0r3_c0r2" fromLane="1" toLane="1" via=":c0r3_3_0" dir="l" state="m"/>
    <connection from="c1r3_c1r2" to="c1r2_c0r2" fromLane="1" toLane="1" via=":c1r2_0_0" tl="c1r2" linkIndex="0" dir="r" state="o"/>
    <connection from="c1r3_c1r2" to="c1r2_c1r1" fromLane="1" toLane="1" via=":c1r2_1_0" tl="c1r2" linkIndex="1" dir="s" state="o"/>
    <connection from="c1r3_c1r2" to="c1r2_c1r1" fromLane="2" toLane="2" via=":c1r2_1_1" tl="c1r2" linkIndex="2" dir="s" state="o"/>
    <connection from="c1r3_c1r2" to="c1r2_c2r2" fromLane="2" toLane="2" via=":c1r2_3_0" tl="c1r2" linkIndex="3" dir="l" state="o"/>
    <connection from="c1r3_c1r4" to="c1r4_c2r4" fromLane="1" toLane="1" via=":c1r4_2_0" tl="c1r4" linkIndex="2" dir="r" state="o"/>
    <connection from="c1r3_c1r4" to="c1r4_c0r4" fromLane="2" toLane="1" via=":c1r4_3_0" tl="c1r4" linkIndex="3" dir="l" state="o"/>
    <connection from="c1r3_c2r3" to="c2r3_c2r2" fromLane="1" toLane="1" via=":c2r3_9_0" dir="r" state="m"/>
    <connection from="c1r3_c2r3" to="c2r3_c3r3" fromLane="1" toLane="1" via=":c2r3_10_0" dir="s" state="M"/>
    <connection from="c1r3_c2r3" to="c2r3_c2r4" fromLane="1" toLane="1" via=":c2r3_11_0" dir="l" state="m"/>
    <connection from="c1r4_c0r4" to="c0r4_mid_c0_e" fromLane="1" toLane="1" via=":c0r4_0_0" dir="l" state="M"/>
    <connection from="c1r4_c1r3" to="c1r3_c0r3" fromLane="1" toLane="1" via=":c1r3_0_0" tl="c1r3" linkIndex="0" dir="r" state="o"/>
    <connection from="c1r4_c1r3" to="c1r3_c1r2" fromLane="1" toLane="1" via=":c1r3_1_0" tl="c1r3" linkIndex="1" dir="s" state="o"/>
    <connection from="c1r4_c1r3" to="c1r3_c1r2" fromLane="2" toLane="2" via=":c1r3_1_1" tl="c1r3" linkIndex="2" dir="s" state="o"/>
    <connection from="c1r4_c1r3" to="c1r3_c2r3" fromLane="2" toLane="1" via=":c1r3_3_0" tl="c1r3" linkIndex="3" dir="l" state="o"/>
    <connection from="c1r4_c2r4" to="c2r4_c2r3" fromLane="1" toLane="1" via=":c2r4_4_0" dir="r" state="m"/>
    <connection from="c1r4_c2r4" to="c2r4_c3r4" fromLane="1" toLane="1" via=":c2r4_5_0" dir="s" state="M"/>
    <connection from="c2r0_c1r0" to="c1r0_c1r1" fromLane="1" toLane="1" via=":c1r0_2_0" tl="c1r0" linkIndex="2" dir="r" state="o"/>
    <connection from="c2r0_c1r0" to="c1r0_c0r0" fromLane="1" toLane="1" via=":c1r0_3_0" tl="c1r0" linkIndex="3" dir="s" state="o"/>
    <connection from="c2r0_c2r1" to="c2r1_c3r1" fromLane="1" toLane="1" via=":c2r1_6_0" dir="r" state="m"/>
    <connection from="c2r0_c2r1" to="c2r1_c2r2" fromLane="1" toLane="1" via=":c2r1_7_0" dir="s" state="m"/>
    <connection from="c2r0_c2r1" to="c2r1_c1r1" fromLane="1" toLane="1" via=":c2r1_8_0" dir="l" state="m"/>
    <connection from="c2r0_c3r0" to="c3r0_c4r0" fromLane="1" toLane="1" via=":c3r0_4_0" dir="s" state="M"/>
    <connection from="c2r0_c3r0" to="c3r0_c3r1" fromLane="1" toLane="1" via=":c3r0_5_0" dir="l" state="m"/>
    <connection from="c2r1_c1r1" to="c1r1_c1r2" fromLane="1" toLane="1" via=":c1r1_4_0" tl="c1r1" linkIndex="4" dir="r" state="o"/>
    <connection from="c2r1_c1r1" to="c1r1_mid_r1_a" fromLane="1" toLane="1" via=":c1r1_5_0" tl="c1r1" linkIndex="5" dir="s" state="o"/>
    <connection from="c2r1_c1r1" to="c1r1_c1r0" fromLane="1" toLane="2" via=":c1r1_6_0" tl="c1r1" linkIndex="6" dir="l" state="o"/>
    <connection from="c2r1_c2r0" to="c2r0_c1r0" fromLane="1" toLane="1" via=":c2r0_0_0" dir="r" state="m"/>
    <connection from="c2r1_c2r0" to="c2r0_c3r0" fromLane="1" toLane="1" via=":c2r0_1_0" dir="l" state="m"/>
    <connection from="c2r1_c2r2" to="c2r2_mid_r2_b" fromLane="1" toLane="1" via=":c2r2_7_0" tl="c2r2" linkIndex="7" dir="r" state="o"/>
    <connection from="c2r1_c2r2" to="c2r2_c2r3" fromLane="1" toLane="1" via=":c2r2_8_0" tl="c2r2" linkIndex="8" dir="s" state="o"/>
    <connection from="c2r1_c2r2" to="c2r2_c1r2" fromLane="1" toLane="2" via=":c2r2_9_0" tl="c2r2" linkIndex="9" dir="l" state="o"/>
    <connection from="c2r1_c3r1" to="c3r1_c3r0" fromLane="1" toLane="1" via=":c3r1_9_0" dir="r" state="m"/>
    <connection from="c2r1_c3r1" to="c3r1_c4r1" fromLane="1" toLane="1" via=":c3r1_10_0" dir="s" state="M"/>
    <connection from="c2r1_c3r1" to="c3r1_c3r2" fromLane="1" toLane="1" via=":c3r1_11_0" dir="l" state="m"/>
    <connection from="c2r2_c1r2" to="c1r2_c1r3" fromLane="1" toLane="1" via=":c1r2_4_0" tl="c1r2" linkIndex="4" dir="r" state="o"/>
    <connection from="c2r2_c1r2" to="c1r2_c0r2" fromLane="1" toLane="1" via=":c1r2_5_0" tl="c1r2" linkIndex="5" dir="s" state="o"/>
    <connection from="c2r2_c1r2" to="c1r2_c0r2" fromLane="2" toLane="2" via=":c1r2_5_1" tl="c1r2" linkIndex="6" dir="s" state="o"/>
    <connection from="c2r2_c1r2" to="c1r2_c1r1" fromLane="2" toLane="2" via=":c1r2_7_0" tl="c1r2" linkIndex="7" dir="l" state="o"/>
    <connection from="c2r2_c2r1" to="c2r1_c1r1" fromLane="1" toLane="1" via=":c2r1_0_0" dir="r" state="m"/>
    <connection from="c2r2_c2r1" to="c2r1_c2r0" fromLane="1" toLane="1" via=":c2r1_1_0" dir="s" state="m"/>
    <connection from="c2r2_c2r1" to="c2r1_c3r1" fromLane="1" toLane="1" via=":c2r1_2_0" dir="l" state="m"/>
    <connection from="c2r2_c2r3" to="c2r3_c3r3" fromLane="1" toLane="1" via=":c2r3_6_0" dir="r" state="m"/>
    <connection from="c2r2_c2r3" to="c2r3_c2r4" fromLane="1" toLane="1" via=":c2r3_7_0" dir="s" state="m"/>
    <connection from="c2r2_c2r3" to="c2r3_c1r3" fromLane="1" toLane="1" via=":c2r3_8_0" dir="l" state="m"/>
    <connection from="c2r2_mid_r2_b" to="mid_r2_b_c3r2" fromLane="1" toLane="1" via=":mid_r2_b_2_0" dir="s" state="M"/>
    <connection from="c2r2_mid_r2_b" to="mid_r2_b_c3r2" fromLane="2" toLane="2" via=":mid_r2_b_2_1" dir="s" state="M"/>
    <connection from="c2r3_c1r3" to="c1r3_c1r4" fromLane="1" toLane="1" via=":c1r3_4_0" tl="c1r3" linkIndex="4" dir="r" state="o"/>
    <connection from="c2r3_c1r3" to="c1r3_c0r3" fromLane="1" toLane="1" via=":c1r3_5_0" tl="c1r3" linkIndex="5" dir="s" state="o"/>
    <connection from="c2r3_c1r3" to="c1r3_c1r2" fromLane="1" toLane="2" via=":c1r3_6_0" tl="c1r3" linkIndex="6" dir="l" state="o"/>
    <connection from="c2r3_c2r2" to="c2r2_c1r2" fromLane="1" toLane="1" via=":c2r2_0_0" tl="c2r2" linkIndex="0" dir="r" state="o"/>
    <connection from="c2r3_c2r2" to="c2r2_c2r1" fromLane="1" toLane="1" via=":c2r2_1_0" tl="c2r2" linkIndex="1" dir="s" state="o"/>
    <connection from="c2r3_c2r2" to="c2r2_mid_r2_b" fromLane="1" toLane="2" via=":c2r2_2_0" tl="c2r2" linkIndex="2" dir="l" state="o"/>
    <connection from="c2r3_c2r4" to="c2r4_c3r4" fromLane="1" toLane="1" via=":c2r4_2_0" dir="r" state="m"/>
    <connection from="c2r3_c2r4" to="c2r4_c1r4" fromLane="1" toLane="1" via=":c2r4_3_0" dir="l" state="m"/>
    <connection from="c2r3_c3r3" to="c3r3_c3r2" fromLane="1" toLane="1" via=":c3r3_9_0" dir="r" state="m"/>
    <connection from="c2r3_c3r3" to="c3r3_c4r3" fromLane="1" toLane="1" via=":c3r3_10_0" dir="s" state="M"/>
    <connection from="c2r3_c3r3" to="c3r3_mid_c3_c" fromLane="1" toLane="1" via=":c3r3_11_0" dir="l" state="m"/>
    <connection from="c2r4_c1r4" to="c1r4_c0r4" fromLane="1" toLane="1" via=":c1r4_0_0" tl="c1r4" linkIndex="0" dir="s" state="o"/>
    <connection from="c2r4_c1r4" to="c1r4_c1r3" fromLane="1" toLane="2" via=":c1r4_1_0" tl="c1r4" linkIndex="1" dir="l" state="o"/>
    <connection from="c2r4_c2r3" to="c2r3_c1r3" fromLane="1" toLane="1" via=":c2r3_0_0" dir="r" state="m"/>
    <connection from="c2r4_c2r3" to="c2r3_c2r2" fromLane="1" toLane="1" via=":c2r3_1_0" dir="s" state="m"/>
    <connection from="c2r4_c2r3" to="c2r3_c3r3" fromLane="1" toLane="1" via=":c2r3_2_0" dir="l" state="m"/>
    <connection from="c2r4_c3r4" to="c3r4_mid_c3_c" fromLane="1" toLane="1" via=":c3r4_4_0" dir="r" state="m"/>
    <connection from="c2r4_c3r4" to="c3r4_c4r4" fromLane="1" toLane="1" via=":c3r4_5_0" dir="s" state="M"/>
    <connection from="c3r0_c2r0" to="c2r0_c2r1" fromLane="1" toLane="1" via=":c2r0_2_0" dir="r" state="m"/>
    <connection from="c3r0_c2r0" to="c2r0_c1r0" fromLane="1" toLane="1" via=":c2r0_3_0" dir="s" state="M"/>
    <connection from="c3r0_c3r1" to="c3r1_c4r1" fromLane="1" toLane="1" via=":c3r1_6_0" dir="r" state="m"/>
    <connection from="c3r0_c3r1" to="c3r1_c3r2" fromLane="1" toLane="1" via=":c3r1_7_0" dir="s" state="m"/>
    <connection from="c3r0_c3r1" to="c3r1_c2r1" fromLane="1" toLane="1" via=":c3r1_8_0" dir="l" state="m"/>
    <connection from="c3r0_c4r0" to="c4r0_c5r0" fromLane="1" toLane="1" via=":c4r0_4_0" tl="c4r0" linkIndex="4" dir="s" state="o"/>
    <connection from="c3r0_c4r0" to="c4r0_c4r1" fromLane="1" toLane="2" via=":c4r0_5_0" tl="c4r0" linkIndex="5" dir="l" state="o"/>
    <connection from="c3r1_c2r1" to="c2r1_c2r2" fromLane="1" toLane="1" via=":c2r1_3_0" dir="r" state="m"/>
    <connection from="c3r1_c2r1" to="c2r1_c1r1" fromLane="1" toLane="1" via=":c2r1_4_0" dir="s" state="M"/>
    <connection from="c3r1_c2r1" to="c2r1_c2r0" fromLane="1" toLane="1" via=":c2r1_5_0" dir="l" state="m"/>
    <connection from="c3r1_c3r0" to="c3r0_c2r0" fromLane="1" toLane="1" via=":c3r0_0_0" dir="r" state="m"/>
    <connection from="c3r1_c3r0" to="c3r0_c4r0" fromLane="1" toLane="1" via=":c3r0_1_0" dir="l" state="m"/>
    <connection from="c3r1_c3r2" to="c3r2_c4r2" fromLane="1" toLane="1" via=":c3r2_7_0" tl="c3r2" linkIndex="7" dir="r" state="o"/>
    <connection from="c3r1_c3r2" to="c3r2_c3r3" fromLane="1" toLane="1" via=":c3r2_8_0" tl="c3r2" linkIndex="8" dir="s" state="o"/>
    <connection from="c3r1_c3r2" to="c3r2_mid_r2_b" fromLane="1" toLane="2" via=":c3r2_9_0" tl="c3r2" linkIndex="9" dir="l" state="o"/>
    <connection from="c3r1_c4r1" to="c4r1_c4r0" fromLane="1" toLane="1" via=":c4r1_11_0" tl="c4r1" linkIndex="11" dir="r" state="o"/>
    <connection from="c3r1_c4r1" to="c4r1_c5r1" fromLane="1" toLane="1" via=":c4r1_12_0" tl="c4r1" linkIndex="12" dir="s" state="o"/>
    <connection from="c3r1_c4r1" to="c4r1_c4r2" fromLane="1" toLane="2" via=":c4r1_13_0" tl="c4r1" linkIndex="13" dir="l" state="o"/>
    <connection from="c3r2_c3r1" to="c3r1_c2r1" fromLane="1" toLane="1" via=":c3r1_0_0" dir="r" state="m"/>
    <connection from="c3r2_c3r1" to="c3r1_c3r0" fromLane="1" toLane="1" via=":c3r1_1_0" dir="s" state="m"/>
    <connection from="c3r2_c3r1" to="c3r1_c4r1" fromLane="1" toLane="1" via=":c3r1_2_0" dir="l" state="m"/>
    <connection from="c3r2_c3r3" to="c3r3_c4r3" fromLane="1" toLane="1" via=":c3r3_6_0" dir="r" state="m"/>
    <connection from="c3r2_c3r3" to="c3r3_mid_c3_c" fromLane="1" toLane="1" via=":c3r3_7_0" dir="s" state="m"/>
    <connection from="c3r2_c3r3" to="c3r3_c2r3" fromLane="1" toLane="1" via=":c3r3_8_0" dir="l" state="m"/>
    <connection from="c3r2_c4r2" to="c4r2_c4r1" fromLane="1" toLane="1" via=":c4r2_12_0" tl="c4r2" linkIndex="12" dir="r" state="o"/>
    <connection from="c3r2_c4r2" to="c4r2_c5r2" fromLane="1" toLane="1" via=":c4r2_13_0" tl="c4r2" linkIndex="13" dir="s" state="o"/>
    <connection from="c3r2_c4r2" to="c4r2_c5r2" fromLane="2" toLane="2" via=":c4r2_13_1" tl="c4r2" linkIndex="14" dir="s" state="o"/>
    <connection from="c3r2_c4r2" to="c4r2_c4r3" fromLane="2" toLane="2" via=":c4r2_15_0" tl="c4r2" linkIndex="15" dir="l" state="o"/>
    <connection from="c3r2_mid_r2_b" to="mid_r2_b_c2r2" fromLane="1" toLane="1" via=":mid_r2_b_0_0" dir="s" state="M"/>
    <connection from="c3r2_mid_r2_b" to="mid_r2_b_c2r2" fromLane="2" toLane="2" via=":mid_r2_b_0_1" dir="s" state="M"/>
    <connection from="c3r3_c2r3" to="c2r3_c2r4" fromLane="1" toLane="1" via=":c2r3_3_0" dir="r" state="m"/>
    <connection from="c3r3_c2r3" to="c2r3_c1r3" fromLane="1" toLane="1" via=":c2r3_4_0" dir="s" state="M"/>
    <connection from="c3r3_c2r3" to="c2r3_c2r2" fromLane="1" toLane="1" via=":c2r3_5_0" dir="l" state="m"/>
    <connection from="c3r3_c3r2" to="c3r2_mid_r2_b" fromLane="1" toLane="1" via=":c3r2_0_0" tl="c3r2" linkIndex="0" dir="r" state="o"/>
    <connection from="c3r3_c3r2" to="c3r2_c3r1" fromLane="1" toLane="1" via=":c3r2_1_0" tl="c3r2" linkIndex="1" dir="s" state="o"/>
    <connection from="c3r3_c3r2" to="c3r2_c4r2" fromLane="1" toLane="2" via=":c3r2_2_0" tl="c3r2" linkIndex="2" dir="l" state="o"/>
    <connection from="c3r3_c4r3" to="c4r3_c4r2" fromLane="1" toLane="1" via=":c4r3_11_0" tl="c4r3" linkIndex="11" dir="r" state="o"/>
    <connection from="c3r3_c4r3" to="c4r3_mid_r3_d" fromLane="1" toLane="1" via=":c4r3_12_0" tl="c4r3" linkIndex="12" dir="s" state="o"/>
    <connection from="c3r3_c4r3" to="c4r3_c4r4" fromLane="1" toLane="2" via=":c4r3_13_0" tl="c4r3" linkIndex="13" dir="l" state="o"/>
    <connection from="c3r3_mid_c3_c" to="mid_c3_c_c3r4" fromLane="1" toLane="1" via=":mid_c3_c_1_0" dir="s" state="M"/>
    <connection from="c3r4_c2r4" to="c2r4_c1r4" fromLane="1" toLane="1" via=":c2r4_0_0" dir="s" state="M"/>
    <connection from="c3r4_c2r4" to="c2r4_c2r3" fromLane="1" toLane="1" via=":c2r4_1_0" dir="l" state="m"/>
    <connection from="c3r4_c4r4" to="c4r4_c4r3" fromLane="1" toLane="1" via=":c4r4_4_0" tl="c4r4" linkIndex="4" dir="r" state="o"/>
    <connection from="c3r4_c4r4" to="c4r4_c5r4" fromLane="1" toLane="1" via=":c4r4_5_0" tl="c4r4" linkIndex="5" dir="s" state="o"/>
    <connection from="c3r4_mid_c3_c" to="mid_c3_c_c3r3" fromLane="1" toLane="1" via=":mid_c3_c_0_0" dir="s" state="M"/>
    <connection from="c4r0_c3r0" to="c3r0_c3r1" fromLane="1" toLane="1" via=":c3r0_2_0" dir="r" state="m"/>
    <connection from="c4r0_c3r0" to="c3r0_c2r0" fromLane="1" toLane="1" via=":c3r0_3_0" dir="s" state="M"/>
    <connection from="c4r0_c4r1" to="c4r1_c5r1" fromLane="1" toLane="1" via=":c4r1_7_0" tl="c4r1" linkIndex="7" dir="r" state="o"/>
    <connection from="c4r0_c4r1" to="c4r1_c4r2" fromLane="1" toLane="1" via=":c4r1_8_0" tl="c4r1" linkIndex="8" dir="s" state="o"/>
    <connection from="c4r0_c4r1" to="c4r1_c4r2" fromLane="2" toLane="2" via=":c4r1_8_1" tl="c4r1" linkIndex="9" dir="s" state="o"/>
    <connection from="c4r0_c4r1" to="c4r1_c3r1" fromLane="2" toLane="1" via=":c4r1_10_0" tl="c4r1" linkIndex="10" dir="l" state="o"/>
    <connection from="c4r0_c5r0" to="c5r0_c5r1" fromLane="1" toLane="1" via=":c5r0_1_0" dir="l" state="m"/>
    <connection from="c4r1_c3r1" to="c3r1_c3r2" fromLane="1" toLane="1" via=":c3r1_3_0" dir="r" state="m"/>
    <connection from="c4r1_c3r1" to="c3r1_c2r1" fromLane="1" toLane="1" via=":c3r1_4_0" dir="s" state="M"/>
    <connection from="c4r1_c3r1" to="c3r1_c3r0" fromLane="1" toLane="1" via=":c3r1_5_0" dir="l" state="m"/>
    <connection from="c4r1_c4r0" to="c4r0_c3r0" fromLane="1" toLane="1" via=":c4r0_0_0" tl="c4r0" linkIndex="0" dir="r" state="o"/>
    <connection from="c4r1_c4r0" to="c4r0_c5r0" fromLane="2" toLane="1" via=":c4r0_1_0" tl="c4r0" linkIndex="1" dir="l" state="o"/>
    <connection from="c4r1_c4r2" to="c4r2_c5r2" fromLane="1" toLane="1" via=":c4r2_8_0" tl="c4r2" linkIndex="8" dir="r" state="o"/>
    <connection from="c4r1_c4r2" to="c4r2_c4r3" fromLane="1" toLane="1" via=":c4r2_9_0" tl="c4r2" linkIndex="9" dir="s" state="o"/>
    <connection from="c4r1_c4r2" to="c4r2_c4r3" fromLane="2" toLane="2" via=":c4r2_9_1" tl="c4r2" linkIndex="10" dir="s" state="o"/>
    <connection from="c4r1_c4r2" to="c4r2_c3r2" fromLane="2" toLane="2" via=":c4r2_11_0" tl="c4r2" linkIndex="11" dir="l" state="o"/>
    <connection from="c4r1_c5r1" to="c5r1_c5r0" fromLane="1" toLane="1" via=":c5r1_4_0" dir="r" state="m"/>
    <connection from="c4r1_c5r1" to="c5r1_c5r2" fromLane="1" toLane="1" via=":c5r1_5_0" dir="l" state="m"/>
    <connection from="c4r2_c3r2" to="c3r2_c3r3" fromLane="1" toLane="1" via=":c3r2_3_0" tl="c3r2" linkIndex="3" dir="r" state="o"/>
    <connection from="c4r2_c3r2" to="c3r2_mid_r2_b" fromLane="1" toLane="1" via=":c3r2_4_0" tl="c3r2" linkIndex="4" dir="s" state="o"/>
    <connection from="c4r2_c3r2" to="c3r2_mid_r2_b" fromLane="2" toLane="2" via=":c3r2_4_1" tl="c3r2" linkIndex="5" dir="s" state="o"/>
    <connection from="c4r2_c3r2" to="c3r2_c3r1" fromLane="2" toLane="1" via=":c3r2_6_0" tl="c3r2" linkIndex="6" dir="l" state="o"/>
    <connection from="c4r2_c4r1" to="c4r1_c3r1" fromLane="1" toLane="1" via=":c4r1_0_0" tl="c4r1" linkIndex="0" dir="r" state="o"/>
    <connection from="c4r2_c4r1" to="c4r1_c4r0" fromLane="1" toLane="1" via=":c4r1_1_0" tl="c4r1" linkIndex="1" dir="s" state="o"/>
    <connection from="c4r2_c4r1" to="c4r1_c4r0" fromLane="2" toLane="2" via=":c4r1_1_1" tl="c4r1" linkIndex="2" dir="s" state="o"/>
    <connection from="c4r2_c4r1" to="c4r1_c5r1" fromLane="2" toLane="1" via=":c4r1_3_0" tl="c4r1" linkIndex="3" dir="l" state="o"/>
    <connection from="c4r2_c4r3" to="c4r3_mid_r3_d" fromLane="1" toLane="1" via=":c4r3_7_0" tl="c4r3" linkIndex="7" dir="r" state="o"/>
    <connection from="c4r2_c4r3" to="c4r3_c4r4" fromLane="1" toLane="1" via=":c4r3_8_0" tl="c4r3" linkIndex="8" dir="s" state="o"/>
    <connection from="c4r2_c4r3" to="c4r3_c4r4" fromLane="2" toLane="2" via=":c4r3_8_1" tl="c4r3" linkIndex="9" dir="s" state="o"/>
    <connection from="c4r2_c4r3" to="c4r3_c3r3" fromLane="2" toLane="1" via=":c4r3_10_0" tl="c4r3" linkIndex="10" dir="l" state="o"/>
    <connection from="c4r2_c5r2" to="c5r2_c5r1" fromLane="1" toLane="1" via=":c5r2_4_0" tl="c5r2" linkIndex="4" dir="r" state="o"/>
    <connection from="c4r2_c5r2" to="c5r2_c5r3" fromLane="2" toLane="1" via=":c5r2_5_0" tl="c5r2" linkIndex="5" dir="l" state="o"/>
    <connection from="c4r3_c3r3" to="c3r3_mid_c3_c" fromLane="1" toLane="1" via=":c3r3_3_0" dir="r" state="m"/>
    <connection from="c4r3_c3r3" to="c3r3_c2r3" fromLane="1" toLane="1" via=":c3r3_4_0" dir="s" state="M"/>
    <connection from="c4r3_c3r3" to="c3r3_c3r2" fromLane="1" toLane="1" via=":c3r3_5_0" dir="l" state="m"/>
    <connection from="c4r3_c4r2" to="c4r2_c3r2" fromLane="1" toLane="1" via=":c4r2_0_0" tl="c4r2" linkIndex="0" dir="r" state="o"/>
    <connection from="c4r3_c4r2" to="c4r2_c4r1" fromLane="1" toLane="1" via=":c4r2_1_0" tl="c4r2" linkIndex="1" dir="s" state="o"/>
    <connection from="c4r3_c4r2" to="c4r2_c4r1" fromLane="2" toLane="2" via=":c4r2_1_1" tl="c4r2" linkIndex="2" dir="s" state="o"/>
    <connection from="c4r3_c4r2" to="c4r2_c5r2" fromLane="2" toLane="2" via=":c4r2_3_0" tl="c4r2" linkIndex="3" dir="l" state="o"/>
    <connection from="c4r3_c4r4" to="c4r4_c5r4" fromLane="1" toLane="1" via=":c4r4_2_0" tl="c4r4" linkIndex="2" dir="r" state="o"/>
    <connection from="c4r3_c4r4" to="c4r4_c3r4" fromLane="2" toLane="1" via=":c4r4_3_0" tl="c4r4" linkIndex="3" dir="l" state="o"/>
    <connection from="c4r3_mid_r3_d" to="mid_r3_d_c5r3" fromLane="1" toLane="1" via=":mid_r3_d_1_0" dir="s" state="M"/>
    <connection from="c4r4_c3r4" to="c3r4_c2r4" fromLane="1" toLane="1" via=":c3r4_0_0" dir="s" state="M"/>
    <connection from="c4r4_c3r4" to="c3r4_mid_c3_c" fromLane="1" toLane="1" via=":c3r4_1_0" dir="l" state="m"/>
    <connection from="c4r4_c4r3" to="c4r3_c3r3" fromLane="1" toLane="1" via=":c4r3_0_0" tl="c4r3" linkIndex="0" dir="r" state="o"/>
    <connection from="c4r4_c4r3" to="c4r3_c4r2" fromLane="1" toLane="1" via=":c4r3_1_0" tl="c4r3" linkIndex="1" dir="s" state="o"/>
    <connection from="c4r4_c4r3" to="c4r3_c4r2" fromLane="2" toLane="2" via=":c4r3_1_1" tl="c4r3" linkIndex="2" dir="s" state="o"/>
    <connection from="c4r4_c4r3" to="c4r3_mid_r3_d" fromLane="2" toLane="1" via=":c4r3_3_0" tl="c4r3" linkIndex="3" dir="l" state="o"/>
    <connection from="c4r4_c5r4" to="c5r4_c5r3" fromLane="1" toLane="1" via=":c5r4_1_0" dir="r" state="m"/>
    <connection from="c5r0_c4r0" to="c4r0_c4r1" fromLane="1" toLane="1" via=":c4r0_2_0" tl="c4r0" linkIndex="2" dir="r" state="o"/>
    <connection from="c5r0_c4r0" to="c4r0_c3r0" fromLane="1" toLane="1" via=":c4r0_3_0" tl="c4r0" linkIndex="3" dir="s" state="o"/>
    <connection from="c5r0_c5r1" to="c5r1_c5r2" fromLane="1" toLane="1" via=":c5r1_2_0" dir="s" state="m"/>
    <connection from="c5r0_c5r1" to="c5r1_c4r1" fromLane="1" toLane="1" via=":c5r1_3_0" dir="l" state="m"/>
    <connection from="c5r1_c4r1" to="c4r1_c4r2" fromLane="1" toLane="1" via=":c4r1_4_0" tl="c4r1" linkIndex="4" dir="r" state="o"/>
    <connection from="c5r1_c4r1" to="c4r1_c3r1" fromLane="1" toLane="1" via=":c4r1_5_0" tl="c4r1" linkIndex="5" dir="s" state="o"/>
    <connection from="c5r1_c4r1" to="c4r1_c4r0" fromLane="1" toLane="2" via=":c4r1_6_0" tl="c4r1" linkIndex="6" dir="l" state="o"/>
    <connection from="c5r1_c5r0" to="c5r0_c4r0" fromLane="1" toLane="1" via=":c5r0_0_0" dir="r" state="M"/>
    <connection from="c5r1_c5r2" to="c5r2_c5r3" fromLane="1" toLane="1" via=":c5r2_2_0" tl="c5r2" linkIndex="2" dir="s" state="o"/>
    <connection from="c5r1_c5r2" to="c5r2_c4r2" fromLane="1" toLane="2" via=":c5r2_3_0" tl="c5r2" linkIndex="3" dir="l" state="o"/>
    <connection from="c5r2_c4r2" to="c4r2_c4r3" fromLane="1" toLane="1" via=":c4r2_4_0" tl="c4r2" linkIndex="4" dir="r" state="o"/>
    <connection from="c5r2_c4r2" to="c4r2_c3r2" fromLane="1" toLane="1" via=":c4r2_5_0" tl="c4r2" linkIndex="5" dir="s" state="o"/>
    <connection from="c5r2_c4r2" to="c4r2_c3r2" fromLane="2" toLane="2" via=":c4r2_5_1" tl="c4r2" linkIndex="6" dir="s" state="o"/>
    <connection from="c5r2_c4r2" to="c4r2_c4r1" fromLane="2" toLane="2" via=":c4r2_7_0" tl="c4r2" linkIndex="7" dir="l" state="o"/>
    <connection from="c5r2_c5r1" to="c5r1_c4r1" fromLane="1" toLane="1" via=":c5r1_0_0" dir="r" state="m"/>
    <connection from="c5r2_c5r1" to="c5r1_c5r0" fromLane="1" toLane="1" via=":c5r1_1_0" dir="s" state="m"/>
    <connection from="c5r2_c5r3" to="c5r3_c5r4" fromLane="1" toLane="1" via=":c5r3_2_0" dir="s" state="m"/>
    <connection from="c5r2_c5r3" to="c5r3_mid_r3_d" fromLane="1" toLane="1" via=":c5r3_3_0" dir="l" state="m"/>
    <connection from="c5r3_c5r2" to="c5r2_c4r2" fromLane="1" toLane="1" via=":c5r2_0_0" tl="c5r2" linkIndex="0" dir="r" state="o"/>
    <connection from="c5r3_c5r2" to="c5r2_c5r1" fromLane="1" toLane="1" via=":c5r2_1_0" tl="c5r2" linkIndex="1" dir="s" state="o"/>
    <connection from="c5r3_c5r4" to="c5r4_c4r4" fromLane="1" toLane="1" via=":c5r4_0_0" dir="l" state="M"/>
    <connection from="c5r3_mid_r3_d" to="mid_r3_d_c4r3" fromLane="1" toLane="1" via=":mid_r3_d_0_0" dir="s" state="M"/>
    <connection from="c5r4_c4r4" to="c4r4_c3r4" fromLane="1" toLane="1" via=":c4r4_0_0" tl="c4r4" linkIndex="0" dir="s" state="o"/>
    <connection from="c5r4_c4r4" to="c4r4_c4r3" fromLane="1" toLane="2" via=":c4r4_1_0" tl="c4r4" linkIndex="1" dir="l" state="o"/>
    <connection from="c5r4_c5r3" to="c5r3_mid_r3_d" fromLane="1" toLane="1" via=":c5r3_0_0" dir="r" state="m"/>
    <connection from="c5r4_c5r3" to="c5r3_c5r2" fromLane="1" toLane="1" via=":c5r3_1_0" dir="s" state="m"/>
    <connection from="mid_c0_e_c0r3" to="c0r3_c0r2" fromLane="1" toLane="1" via=":c0r3_0_0" dir="s" state="m"/>
    <connection from="mid_c0_e_c0r3" to="c0r3_c1r3" fromLane="1" toLane="1" via=":c0r3_1_0" dir="l" state="m"/>
    <connection from="mid_c0_e_c0r4" to="c0r4_c1r4" fromLane="1" toLane="1" via=":c0r4_1_0" dir="r" state="m"/>
    <connection from="mid_c3_c_c3r3" to="c3r3_c2r3" fromLane="1" toLane="1" via=":c3r3_0_0" dir="r" state="m"/>
    <connection from="mid_c3_c_c3r3" to="c3r3_c3r2" fromLane="1" toLane="1" via=":c3r3_1_0" dir="s" state="m"/>
    <connection from="mid_c3_c_c3r3" to="c3r3_c4r3" fromLane="1" toLane="1" via=":c3r3_2_0" dir="l" state="m"/>
    <connection from="mid_c3_c_c3r4" to="c3r4_c4r4" fromLane="1" toLane="1" via=":c3r4_2_0" dir="r" state="m"/>
    <connection from="mid_c3_c_c3r4" to="c3r4_c2r4" fromLane="1" toLane="1" via=":c3r4_3_0" dir="l" state="m"/>
    <connection from="mid_r1_a_c0r1" to="c0r1_c0r2" fromLane="1" toLane="1" via=":c0r1_2_0" dir="r" state="m"/>
    <connection from="mid_r1_a_c0r1" to="c0r1_c0r0" fromLane="1" toLane="1" via=":c0r1_3_0" dir="l" state="m"/>
    <connection from="mid_r1_a_c1r1" to="c1r1_c1r0" fromLane="1" toLane="1" via=":c1r1_11_0" tl="c1r1" linkIndex="11" dir="r" state="o"/>
    <connection from="mid_r1_a_c1r1" to="c1r1_c2r1" fromLane="1" toLane="1" via=":c1r1_12_0" tl="c1r1" linkIndex="12" dir="s" state="o"/>
    <connection from="mid_r1_a_c1r1" to="c1r1_c1r2" fromLane="1" toLane="2" via=":c1r1_13_0" tl="c1r1" linkIndex="13" dir="l" state="o"/>
    <connection from="mid_r2_b_c2r2" to="c2r2_c2r3" fromLane="1" toLane="1" via=":c2r2_3_0" tl="c2r2" linkIndex="3" dir="r" state="o"/>
    <connection from="mid_r2_b_c2r2" to="c2r2_c1r2" fromLane="1" toLane="1" via=":c2r2_4_0" tl="c2r2" linkIndex="4" dir="s" state="o"/>
    <connection from="mid_r2_b_c2r2" to="c2r2_c1r2" fromLane="2" toLane="2" via=":c2r2_4_1" tl="c2r2" linkIndex="5" dir="s" state="o"/>
    <connection from="mid_r2_b_c2r2" to="c2r2_c2r1" fromLane="2" toLane="1" via=":c2r2_6_0" tl="c2r2" linkIndex="6" dir="l" state="o"/>
    <connection from="mid_r2_b_c3r2" to="c3r2_c3r1" fromLane="1" toLane="1" via=":c3r2_10_0" tl="c3r2" linkIndex="10" dir="r" state="o"/>
    <connection from="mid_r2_b_c3r2" to="c3r2_c4r2" fromLane="1" toLane="1" via=":c3r2_11_0" tl="c3r2" linkIndex="11" dir="s" state="o"/>
    <connection from="mid_r2_b_c3r2" to="c3r2_c4r2" fromLane="2" toLane="2" via=":c3r2_11_1" tl="c3r2" linkIndex="12" dir="s" state="o"/>
    <connection from="mid_r2_b_c3r2" to="c3r2_c3r3" fromLane="2" toLane="1" via=":c3r2_13_0" tl="c3r2" linkIndex="13" dir="l" state="o"/>
    <connection from="mid_r3_d_c4r3" to="c4r3_c4r4" fromLane="1" toLane="1" via=":c4r3_4_0" tl="c4r3" linkIndex="4" dir="r" state="o"/>
    <connection from="mid_r3_d_c4r3" to="c4r3_c3r3" fromLane="1" toLane="1" via=":c4r3_5_0" tl="c4r3" linkIndex="5" dir="s" state="o"/>
    <connection from="mid_r3_d_c4r3" to="c4r3_c4r2" fromLane="1" toLane="2" via=":c4r3_6_0" tl="c4r3" linkIndex="6" dir="l" state="o"/>
    <connection from="mid_r3_d_c5r3" to="c5r3_c5r2" fromLane="1" toLane="1" via=":c5r3_4_0" dir="r" state="m"/>
    <connection from="mid_r3_d_c5r3" to="c5r3_c5r4" fromLane="1" toLane="1" via=":c5r3_5_0" dir="l" state="m"/>

    <connection from=":c0r0_0" to="c0r0_c1r0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c0r0_1" to="c0r0_c0r1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c0r1_0" to="c0r1_c0r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0r1_1" to="c0r1_mid_r1_a" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c0r1_2" to="c0r1_c0r2" fromLane="0" toLane="1" via=":c0r1_6_0" dir="r" state="m"/>
    <connection from=":c0r1_6" to="c0r1_c0r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c0r1_3" to="c0r1_c0r0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c0r1_4" to="c0r1_mid_r1_a" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c0r1_5" to="c0r1_c0r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0r2_0" to="c0r2_c0r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0r2_1" to="c0r2_c1r2" fromLane="0" toLane="2" via=":c0r2_6_0" dir="l" state="m"/>
    <connection from=":c0r2_6" to="c0r2_c1r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c0r2_2" to="c0r2_c0r3" fromLane="0" toLane="1" via=":c0r2_7_0" dir="r" state="m"/>
    <connection from=":c0r2_7" to="c0r2_c0r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c0r2_3" to="c0r2_c0r1" fromLane="0" toLane="1" via=":c0r2_8_0" dir="l" state="m"/>
    <connection from=":c0r2_8" to="c0r2_c0r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c0r2_4" to="c0r2_c1r2" fromLane="0" toLane="1" via=":c0r2_9_0" dir="r" state="m"/>
    <connection from=":c0r2_9" to="c0r2_c1r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c0r2_5" to="c0r2_c0r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0r3_0" to="c0r3_c0r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0r3_1" to="c0r3_c1r3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c0r3_2" to="c0r3_mid_c0_e" fromLane="0" toLane="1" via=":c0r3_6_0" dir="r" state="m"/>
    <connection from=":c0r3_6" to="c0r3_mid_c0_e" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c0r3_3" to="c0r3_c0r2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c0r3_4" to="c0r3_c1r3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c0r3_5" to="c0r3_mid_c0_e" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c0r4_0" to="c0r4_mid_c0_e" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c0r4_1" to="c0r4_c1r4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c1r0_0" to="c1r0_c0r0" fromLane="0" toLane="1" via=":c1r0_6_0" dir="r" state="m"/>
    <connection from=":c1r0_6" to="c1r0_c0r0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r0_1" to="c1r0_c2r0" fromLane="0" toLane="1" via=":c1r0_7_0" dir="l" state="m"/>
    <connection from=":c1r0_7" to="c1r0_c2r0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c1r0_2" to="c1r0_c1r1" fromLane="0" toLane="1" via=":c1r0_8_0" dir="r" state="m"/>
    <connection from=":c1r0_8" to="c1r0_c1r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r0_3" to="c1r0_c0r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r0_4" to="c1r0_c2r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r0_5" to="c1r0_c1r1" fromLane="0" toLane="2" via=":c1r0_9_0" dir="l" state="m"/>
    <connection from=":c1r0_9" to="c1r0_c1r1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r1_0" to="c1r1_mid_r1_a" fromLane="0" toLane="1" via=":c1r1_14_0" dir="r" state="m"/>
    <connection from=":c1r1_14" to="c1r1_mid_r1_a" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r1_1" to="c1r1_c1r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r1_1" to="c1r1_c1r0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1r1_3" to="c1r1_c2r1" fromLane="0" toLane="1" via=":c1r1_15_0" dir="l" state="m"/>
    <connection from=":c1r1_15" to="c1r1_c2r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c1r1_4" to="c1r1_c1r2" fromLane="0" toLane="1" via=":c1r1_16_0" dir="r" state="m"/>
    <connection from=":c1r1_16" to="c1r1_c1r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r1_5" to="c1r1_mid_r1_a" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r1_6" to="c1r1_c1r0" fromLane="0" toLane="2" via=":c1r1_17_0" dir="l" state="m"/>
    <connection from=":c1r1_17" to="c1r1_c1r0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r1_7" to="c1r1_c2r1" fromLane="0" toLane="1" via=":c1r1_18_0" dir="r" state="m"/>
    <connection from=":c1r1_18" to="c1r1_c2r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r1_8" to="c1r1_c1r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r1_8" to="c1r1_c1r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1r1_10" to="c1r1_mid_r1_a" fromLane="0" toLane="1" via=":c1r1_19_0" dir="l" state="m"/>
    <connection from=":c1r1_19" to="c1r1_mid_r1_a" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c1r1_11" to="c1r1_c1r0" fromLane="0" toLane="1" via=":c1r1_20_0" dir="r" state="m"/>
    <connection from=":c1r1_20" to="c1r1_c1r0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r1_12" to="c1r1_c2r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r1_13" to="c1r1_c1r2" fromLane="0" toLane="2" via=":c1r1_21_0" dir="l" state="m"/>
    <connection from=":c1r1_21" to="c1r1_c1r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r2_0" to="c1r2_c0r2" fromLane="0" toLane="1" via=":c1r2_16_0" dir="r" state="m"/>
    <connection from=":c1r2_16" to="c1r2_c0r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r2_1" to="c1r2_c1r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r2_1" to="c1r2_c1r1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1r2_3" to="c1r2_c2r2" fromLane="0" toLane="2" via=":c1r2_17_0" dir="l" state="m"/>
    <connection from=":c1r2_17" to="c1r2_c2r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r2_4" to="c1r2_c1r3" fromLane="0" toLane="1" via=":c1r2_18_0" dir="r" state="m"/>
    <connection from=":c1r2_18" to="c1r2_c1r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r2_5" to="c1r2_c0r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r2_5" to="c1r2_c0r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1r2_7" to="c1r2_c1r1" fromLane="0" toLane="2" via=":c1r2_19_0" dir="l" state="m"/>
    <connection from=":c1r2_19" to="c1r2_c1r1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r2_8" to="c1r2_c2r2" fromLane="0" toLane="1" via=":c1r2_20_0" dir="r" state="m"/>
    <connection from=":c1r2_20" to="c1r2_c2r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r2_9" to="c1r2_c1r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r2_9" to="c1r2_c1r3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1r2_11" to="c1r2_c0r2" fromLane="0" toLane="2" via=":c1r2_21_0" dir="l" state="m"/>
    <connection from=":c1r2_21" to="c1r2_c0r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r2_12" to="c1r2_c1r1" fromLane="0" toLane="1" via=":c1r2_22_0" dir="r" state="m"/>
    <connection from=":c1r2_22" to="c1r2_c1r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r2_13" to="c1r2_c2r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r2_13" to="c1r2_c2r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1r2_15" to="c1r2_c1r3" fromLane="0" toLane="2" via=":c1r2_23_0" dir="l" state="m"/>
    <connection from=":c1r2_23" to="c1r2_c1r3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r3_0" to="c1r3_c0r3" fromLane="0" toLane="1" via=":c1r3_14_0" dir="r" state="m"/>
    <connection from=":c1r3_14" to="c1r3_c0r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r3_1" to="c1r3_c1r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r3_1" to="c1r3_c1r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1r3_3" to="c1r3_c2r3" fromLane="0" toLane="1" via=":c1r3_15_0" dir="l" state="m"/>
    <connection from=":c1r3_15" to="c1r3_c2r3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c1r3_4" to="c1r3_c1r4" fromLane="0" toLane="1" via=":c1r3_16_0" dir="r" state="m"/>
    <connection from=":c1r3_16" to="c1r3_c1r4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r3_5" to="c1r3_c0r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r3_6" to="c1r3_c1r2" fromLane="0" toLane="2" via=":c1r3_17_0" dir="l" state="m"/>
    <connection from=":c1r3_17" to="c1r3_c1r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r3_7" to="c1r3_c2r3" fromLane="0" toLane="1" via=":c1r3_18_0" dir="r" state="m"/>
    <connection from=":c1r3_18" to="c1r3_c2r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r3_8" to="c1r3_c1r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r3_8" to="c1r3_c1r4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c1r3_10" to="c1r3_c0r3" fromLane="0" toLane="1" via=":c1r3_19_0" dir="l" state="m"/>
    <connection from=":c1r3_19" to="c1r3_c0r3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c1r3_11" to="c1r3_c1r2" fromLane="0" toLane="1" via=":c1r3_20_0" dir="r" state="m"/>
    <connection from=":c1r3_20" to="c1r3_c1r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r3_12" to="c1r3_c2r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r3_13" to="c1r3_c1r4" fromLane="0" toLane="2" via=":c1r3_21_0" dir="l" state="m"/>
    <connection from=":c1r3_21" to="c1r3_c1r4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r4_0" to="c1r4_c0r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c1r4_1" to="c1r4_c1r3" fromLane="0" toLane="2" via=":c1r4_6_0" dir="l" state="m"/>
    <connection from=":c1r4_6" to="c1r4_c1r3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c1r4_2" to="c1r4_c2r4" fromLane="0" toLane="1" via=":c1r4_7_0" dir="r" state="m"/>
    <connection from=":c1r4_7" to="c1r4_c2r4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r4_3" to="c1r4_c0r4" fromLane="0" toLane="1" via=":c1r4_8_0" dir="l" state="m"/>
    <connection from=":c1r4_8" to="c1r4_c0r4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c1r4_4" to="c1r4_c1r3" fromLane="0" toLane="1" via=":c1r4_9_0" dir="r" state="m"/>
    <connection from=":c1r4_9" to="c1r4_c1r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c1r4_5" to="c1r4_c2r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r0_0" to="c2r0_c1r0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2r0_1" to="c2r0_c3r0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2r0_2" to="c2r0_c2r1" fromLane="0" toLane="1" via=":c2r0_6_0" dir="r" state="m"/>
    <connection from=":c2r0_6" to="c2r0_c2r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r0_3" to="c2r0_c1r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r0_4" to="c2r0_c3r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r0_5" to="c2r0_c2r1" fromLane="0" toLane="1" via=":c2r0_7_0" dir="l" state="m"/>
    <connection from=":c2r0_7" to="c2r0_c2r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2r1_0" to="c2r1_c1r1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2r1_1" to="c2r1_c2r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r1_2" to="c2r1_c3r1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2r1_3" to="c2r1_c2r2" fromLane="0" toLane="1" via=":c2r1_12_0" dir="r" state="m"/>
    <connection from=":c2r1_12" to="c2r1_c2r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r1_4" to="c2r1_c1r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r1_5" to="c2r1_c2r0" fromLane="0" toLane="1" via=":c2r1_13_0" dir="l" state="m"/>
    <connection from=":c2r1_13" to="c2r1_c2r0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2r1_6" to="c2r1_c3r1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2r1_7" to="c2r1_c2r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r1_8" to="c2r1_c1r1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2r1_9" to="c2r1_c2r0" fromLane="0" toLane="1" via=":c2r1_14_0" dir="r" state="m"/>
    <connection from=":c2r1_14" to="c2r1_c2r0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r1_10" to="c2r1_c3r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r1_11" to="c2r1_c2r2" fromLane="0" toLane="1" via=":c2r1_15_0" dir="l" state="m"/>
    <connection from=":c2r1_15" to="c2r1_c2r2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2r2_0" to="c2r2_c1r2" fromLane="0" toLane="1" via=":c2r2_14_0" dir="r" state="m"/>
    <connection from=":c2r2_14" to="c2r2_c1r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r2_1" to="c2r2_c2r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r2_2" to="c2r2_mid_r2_b" fromLane="0" toLane="2" via=":c2r2_15_0" dir="l" state="m"/>
    <connection from=":c2r2_15" to="c2r2_mid_r2_b" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c2r2_3" to="c2r2_c2r3" fromLane="0" toLane="1" via=":c2r2_16_0" dir="r" state="m"/>
    <connection from=":c2r2_16" to="c2r2_c2r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r2_4" to="c2r2_c1r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r2_4" to="c2r2_c1r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c2r2_6" to="c2r2_c2r1" fromLane="0" toLane="1" via=":c2r2_17_0" dir="l" state="m"/>
    <connection from=":c2r2_17" to="c2r2_c2r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2r2_7" to="c2r2_mid_r2_b" fromLane="0" toLane="1" via=":c2r2_18_0" dir="r" state="m"/>
    <connection from=":c2r2_18" to="c2r2_mid_r2_b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r2_8" to="c2r2_c2r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r2_9" to="c2r2_c1r2" fromLane="0" toLane="2" via=":c2r2_19_0" dir="l" state="m"/>
    <connection from=":c2r2_19" to="c2r2_c1r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c2r2_10" to="c2r2_c2r1" fromLane="0" toLane="1" via=":c2r2_20_0" dir="r" state="m"/>
    <connection from=":c2r2_20" to="c2r2_c2r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r2_11" to="c2r2_mid_r2_b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r2_11" to="c2r2_mid_r2_b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c2r2_13" to="c2r2_c2r3" fromLane="0" toLane="1" via=":c2r2_21_0" dir="l" state="m"/>
    <connection from=":c2r2_21" to="c2r2_c2r3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2r3_0" to="c2r3_c1r3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2r3_1" to="c2r3_c2r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r3_2" to="c2r3_c3r3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2r3_3" to="c2r3_c2r4" fromLane="0" toLane="1" via=":c2r3_12_0" dir="r" state="m"/>
    <connection from=":c2r3_12" to="c2r3_c2r4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r3_4" to="c2r3_c1r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r3_5" to="c2r3_c2r2" fromLane="0" toLane="1" via=":c2r3_13_0" dir="l" state="m"/>
    <connection from=":c2r3_13" to="c2r3_c2r2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2r3_6" to="c2r3_c3r3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2r3_7" to="c2r3_c2r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r3_8" to="c2r3_c1r3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2r3_9" to="c2r3_c2r2" fromLane="0" toLane="1" via=":c2r3_14_0" dir="r" state="m"/>
    <connection from=":c2r3_14" to="c2r3_c2r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r3_10" to="c2r3_c3r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r3_11" to="c2r3_c2r4" fromLane="0" toLane="1" via=":c2r3_15_0" dir="l" state="m"/>
    <connection from=":c2r3_15" to="c2r3_c2r4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2r4_0" to="c2r4_c1r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c2r4_1" to="c2r4_c2r3" fromLane="0" toLane="1" via=":c2r4_6_0" dir="l" state="m"/>
    <connection from=":c2r4_6" to="c2r4_c2r3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c2r4_2" to="c2r4_c3r4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c2r4_3" to="c2r4_c1r4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c2r4_4" to="c2r4_c2r3" fromLane="0" toLane="1" via=":c2r4_7_0" dir="r" state="m"/>
    <connection from=":c2r4_7" to="c2r4_c2r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c2r4_5" to="c2r4_c3r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r0_0" to="c3r0_c2r0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3r0_1" to="c3r0_c4r0" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3r0_2" to="c3r0_c3r1" fromLane="0" toLane="1" via=":c3r0_6_0" dir="r" state="m"/>
    <connection from=":c3r0_6" to="c3r0_c3r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r0_3" to="c3r0_c2r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r0_4" to="c3r0_c4r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r0_5" to="c3r0_c3r1" fromLane="0" toLane="1" via=":c3r0_7_0" dir="l" state="m"/>
    <connection from=":c3r0_7" to="c3r0_c3r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3r1_0" to="c3r1_c2r1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3r1_1" to="c3r1_c3r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r1_2" to="c3r1_c4r1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3r1_3" to="c3r1_c3r2" fromLane="0" toLane="1" via=":c3r1_12_0" dir="r" state="m"/>
    <connection from=":c3r1_12" to="c3r1_c3r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r1_4" to="c3r1_c2r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r1_5" to="c3r1_c3r0" fromLane="0" toLane="1" via=":c3r1_13_0" dir="l" state="m"/>
    <connection from=":c3r1_13" to="c3r1_c3r0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3r1_6" to="c3r1_c4r1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3r1_7" to="c3r1_c3r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r1_8" to="c3r1_c2r1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3r1_9" to="c3r1_c3r0" fromLane="0" toLane="1" via=":c3r1_14_0" dir="r" state="m"/>
    <connection from=":c3r1_14" to="c3r1_c3r0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r1_10" to="c3r1_c4r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r1_11" to="c3r1_c3r2" fromLane="0" toLane="1" via=":c3r1_15_0" dir="l" state="m"/>
    <connection from=":c3r1_15" to="c3r1_c3r2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3r2_0" to="c3r2_mid_r2_b" fromLane="0" toLane="1" via=":c3r2_14_0" dir="r" state="m"/>
    <connection from=":c3r2_14" to="c3r2_mid_r2_b" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r2_1" to="c3r2_c3r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r2_2" to="c3r2_c4r2" fromLane="0" toLane="2" via=":c3r2_15_0" dir="l" state="m"/>
    <connection from=":c3r2_15" to="c3r2_c4r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c3r2_3" to="c3r2_c3r3" fromLane="0" toLane="1" via=":c3r2_16_0" dir="r" state="m"/>
    <connection from=":c3r2_16" to="c3r2_c3r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r2_4" to="c3r2_mid_r2_b" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r2_4" to="c3r2_mid_r2_b" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c3r2_6" to="c3r2_c3r1" fromLane="0" toLane="1" via=":c3r2_17_0" dir="l" state="m"/>
    <connection from=":c3r2_17" to="c3r2_c3r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3r2_7" to="c3r2_c4r2" fromLane="0" toLane="1" via=":c3r2_18_0" dir="r" state="m"/>
    <connection from=":c3r2_18" to="c3r2_c4r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r2_8" to="c3r2_c3r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r2_9" to="c3r2_mid_r2_b" fromLane="0" toLane="2" via=":c3r2_19_0" dir="l" state="m"/>
    <connection from=":c3r2_19" to="c3r2_mid_r2_b" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c3r2_10" to="c3r2_c3r1" fromLane="0" toLane="1" via=":c3r2_20_0" dir="r" state="m"/>
    <connection from=":c3r2_20" to="c3r2_c3r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r2_11" to="c3r2_c4r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r2_11" to="c3r2_c4r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c3r2_13" to="c3r2_c3r3" fromLane="0" toLane="1" via=":c3r2_21_0" dir="l" state="m"/>
    <connection from=":c3r2_21" to="c3r2_c3r3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3r3_0" to="c3r3_c2r3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3r3_1" to="c3r3_c3r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r3_2" to="c3r3_c4r3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3r3_3" to="c3r3_mid_c3_c" fromLane="0" toLane="1" via=":c3r3_12_0" dir="r" state="m"/>
    <connection from=":c3r3_12" to="c3r3_mid_c3_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r3_4" to="c3r3_c2r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r3_5" to="c3r3_c3r2" fromLane="0" toLane="1" via=":c3r3_13_0" dir="l" state="m"/>
    <connection from=":c3r3_13" to="c3r3_c3r2" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3r3_6" to="c3r3_c4r3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3r3_7" to="c3r3_mid_c3_c" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r3_8" to="c3r3_c2r3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3r3_9" to="c3r3_c3r2" fromLane="0" toLane="1" via=":c3r3_14_0" dir="r" state="m"/>
    <connection from=":c3r3_14" to="c3r3_c3r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r3_10" to="c3r3_c4r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r3_11" to="c3r3_mid_c3_c" fromLane="0" toLane="1" via=":c3r3_15_0" dir="l" state="m"/>
    <connection from=":c3r3_15" to="c3r3_mid_c3_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3r4_0" to="c3r4_c2r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c3r4_1" to="c3r4_mid_c3_c" fromLane="0" toLane="1" via=":c3r4_6_0" dir="l" state="m"/>
    <connection from=":c3r4_6" to="c3r4_mid_c3_c" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c3r4_2" to="c3r4_c4r4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c3r4_3" to="c3r4_c2r4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c3r4_4" to="c3r4_mid_c3_c" fromLane="0" toLane="1" via=":c3r4_7_0" dir="r" state="m"/>
    <connection from=":c3r4_7" to="c3r4_mid_c3_c" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c3r4_5" to="c3r4_c4r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r0_0" to="c4r0_c3r0" fromLane="0" toLane="1" via=":c4r0_6_0" dir="r" state="m"/>
    <connection from=":c4r0_6" to="c4r0_c3r0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r0_1" to="c4r0_c5r0" fromLane="0" toLane="1" via=":c4r0_7_0" dir="l" state="m"/>
    <connection from=":c4r0_7" to="c4r0_c5r0" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4r0_2" to="c4r0_c4r1" fromLane="0" toLane="1" via=":c4r0_8_0" dir="r" state="m"/>
    <connection from=":c4r0_8" to="c4r0_c4r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r0_3" to="c4r0_c3r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r0_4" to="c4r0_c5r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r0_5" to="c4r0_c4r1" fromLane="0" toLane="2" via=":c4r0_9_0" dir="l" state="m"/>
    <connection from=":c4r0_9" to="c4r0_c4r1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r1_0" to="c4r1_c3r1" fromLane="0" toLane="1" via=":c4r1_14_0" dir="r" state="m"/>
    <connection from=":c4r1_14" to="c4r1_c3r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r1_1" to="c4r1_c4r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r1_1" to="c4r1_c4r0" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c4r1_3" to="c4r1_c5r1" fromLane="0" toLane="1" via=":c4r1_15_0" dir="l" state="m"/>
    <connection from=":c4r1_15" to="c4r1_c5r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4r1_4" to="c4r1_c4r2" fromLane="0" toLane="1" via=":c4r1_16_0" dir="r" state="m"/>
    <connection from=":c4r1_16" to="c4r1_c4r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r1_5" to="c4r1_c3r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r1_6" to="c4r1_c4r0" fromLane="0" toLane="2" via=":c4r1_17_0" dir="l" state="m"/>
    <connection from=":c4r1_17" to="c4r1_c4r0" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r1_7" to="c4r1_c5r1" fromLane="0" toLane="1" via=":c4r1_18_0" dir="r" state="m"/>
    <connection from=":c4r1_18" to="c4r1_c5r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r1_8" to="c4r1_c4r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r1_8" to="c4r1_c4r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c4r1_10" to="c4r1_c3r1" fromLane="0" toLane="1" via=":c4r1_19_0" dir="l" state="m"/>
    <connection from=":c4r1_19" to="c4r1_c3r1" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4r1_11" to="c4r1_c4r0" fromLane="0" toLane="1" via=":c4r1_20_0" dir="r" state="m"/>
    <connection from=":c4r1_20" to="c4r1_c4r0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r1_12" to="c4r1_c5r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r1_13" to="c4r1_c4r2" fromLane="0" toLane="2" via=":c4r1_21_0" dir="l" state="m"/>
    <connection from=":c4r1_21" to="c4r1_c4r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r2_0" to="c4r2_c3r2" fromLane="0" toLane="1" via=":c4r2_16_0" dir="r" state="m"/>
    <connection from=":c4r2_16" to="c4r2_c3r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r2_1" to="c4r2_c4r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r2_1" to="c4r2_c4r1" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c4r2_3" to="c4r2_c5r2" fromLane="0" toLane="2" via=":c4r2_17_0" dir="l" state="m"/>
    <connection from=":c4r2_17" to="c4r2_c5r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r2_4" to="c4r2_c4r3" fromLane="0" toLane="1" via=":c4r2_18_0" dir="r" state="m"/>
    <connection from=":c4r2_18" to="c4r2_c4r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r2_5" to="c4r2_c3r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r2_5" to="c4r2_c3r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c4r2_7" to="c4r2_c4r1" fromLane="0" toLane="2" via=":c4r2_19_0" dir="l" state="m"/>
    <connection from=":c4r2_19" to="c4r2_c4r1" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r2_8" to="c4r2_c5r2" fromLane="0" toLane="1" via=":c4r2_20_0" dir="r" state="m"/>
    <connection from=":c4r2_20" to="c4r2_c5r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r2_9" to="c4r2_c4r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r2_9" to="c4r2_c4r3" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c4r2_11" to="c4r2_c3r2" fromLane="0" toLane="2" via=":c4r2_21_0" dir="l" state="m"/>
    <connection from=":c4r2_21" to="c4r2_c3r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r2_12" to="c4r2_c4r1" fromLane="0" toLane="1" via=":c4r2_22_0" dir="r" state="m"/>
    <connection from=":c4r2_22" to="c4r2_c4r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r2_13" to="c4r2_c5r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r2_13" to="c4r2_c5r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c4r2_15" to="c4r2_c4r3" fromLane="0" toLane="2" via=":c4r2_23_0" dir="l" state="m"/>
    <connection from=":c4r2_23" to="c4r2_c4r3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r3_0" to="c4r3_c3r3" fromLane="0" toLane="1" via=":c4r3_14_0" dir="r" state="m"/>
    <connection from=":c4r3_14" to="c4r3_c3r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r3_1" to="c4r3_c4r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r3_1" to="c4r3_c4r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c4r3_3" to="c4r3_mid_r3_d" fromLane="0" toLane="1" via=":c4r3_15_0" dir="l" state="m"/>
    <connection from=":c4r3_15" to="c4r3_mid_r3_d" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4r3_4" to="c4r3_c4r4" fromLane="0" toLane="1" via=":c4r3_16_0" dir="r" state="m"/>
    <connection from=":c4r3_16" to="c4r3_c4r4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r3_5" to="c4r3_c3r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r3_6" to="c4r3_c4r2" fromLane="0" toLane="2" via=":c4r3_17_0" dir="l" state="m"/>
    <connection from=":c4r3_17" to="c4r3_c4r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r3_7" to="c4r3_mid_r3_d" fromLane="0" toLane="1" via=":c4r3_18_0" dir="r" state="m"/>
    <connection from=":c4r3_18" to="c4r3_mid_r3_d" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r3_8" to="c4r3_c4r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r3_8" to="c4r3_c4r4" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":c4r3_10" to="c4r3_c3r3" fromLane="0" toLane="1" via=":c4r3_19_0" dir="l" state="m"/>
    <connection from=":c4r3_19" to="c4r3_c3r3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4r3_11" to="c4r3_c4r2" fromLane="0" toLane="1" via=":c4r3_20_0" dir="r" state="m"/>
    <connection from=":c4r3_20" to="c4r3_c4r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r3_12" to="c4r3_mid_r3_d" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r3_13" to="c4r3_c4r4" fromLane="0" toLane="2" via=":c4r3_21_0" dir="l" state="m"/>
    <connection from=":c4r3_21" to="c4r3_c4r4" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r4_0" to="c4r4_c3r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c4r4_1" to="c4r4_c4r3" fromLane="0" toLane="2" via=":c4r4_6_0" dir="l" state="m"/>
    <connection from=":c4r4_6" to="c4r4_c4r3" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c4r4_2" to="c4r4_c5r4" fromLane="0" toLane="1" via=":c4r4_7_0" dir="r" state="m"/>
    <connection from=":c4r4_7" to="c4r4_c5r4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r4_3" to="c4r4_c3r4" fromLane="0" toLane="1" via=":c4r4_8_0" dir="l" state="m"/>
    <connection from=":c4r4_8" to="c4r4_c3r4" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c4r4_4" to="c4r4_c4r3" fromLane="0" toLane="1" via=":c4r4_9_0" dir="r" state="m"/>
    <connection from=":c4r4_9" to="c4r4_c4r3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c4r4_5" to="c4r4_c5r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c5r0_0" to="c5r0_c4r0" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c5r0_1" to="c5r0_c5r1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c5r1_0" to="c5r1_c4r1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c5r1_1" to="c5r1_c5r0" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c5r1_2" to="c5r1_c5r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c5r1_3" to="c5r1_c4r1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c5r1_4" to="c5r1_c5r0" fromLane="0" toLane="1" via=":c5r1_6_0" dir="r" state="m"/>
    <connection from=":c5r1_6" to="c5r1_c5r0" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c5r1_5" to="c5r1_c5r2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c5r2_0" to="c5r2_c4r2" fromLane="0" toLane="1" via=":c5r2_6_0" dir="r" state="m"/>
    <connection from=":c5r2_6" to="c5r2_c4r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c5r2_1" to="c5r2_c5r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c5r2_2" to="c5r2_c5r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c5r2_3" to="c5r2_c4r2" fromLane="0" toLane="2" via=":c5r2_7_0" dir="l" state="m"/>
    <connection from=":c5r2_7" to="c5r2_c4r2" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":c5r2_4" to="c5r2_c5r1" fromLane="0" toLane="1" via=":c5r2_8_0" dir="r" state="m"/>
    <connection from=":c5r2_8" to="c5r2_c5r1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c5r2_5" to="c5r2_c5r3" fromLane="0" toLane="1" via=":c5r2_9_0" dir="l" state="m"/>
    <connection from=":c5r2_9" to="c5r2_c5r3" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":c5r3_0" to="c5r3_mid_r3_d" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":c5r3_1" to="c5r3_c5r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c5r3_2" to="c5r3_c5r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":c5r3_3" to="c5r3_mid_r3_d" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c5r3_4" to="c5r3_c5r2" fromLane="0" toLane="1" via=":c5r3_6_0" dir="r" state="m"/>
    <connection from=":c5r3_6" to="c5r3_c5r2" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":c5r3_5" to="c5r3_c5r4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c5r4_0" to="c5r4_c4r4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":c5r4_1" to="c5r4_c5r3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":mid_c0_e_0" to="mid_c0_e_c0r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_c0_e_1" to="mid_c0_e_c0r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_c3_c_0" to="mid_c3_c_c3r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_c3_c_1" to="mid_c3_c_c3r4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_r1_a_0" to="mid_r1_a_c0r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_r1_a_1" to="mid_r1_a_c1r1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_r2_b_0" to="mid_r2_b_c2r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_r2_b_0" to="mid_r2_b_c2r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":mid_r2_b_2" to="mid_r2_b_c3r2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_r2_b_2" to="mid_r2_b_c3r2" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":mid_r3_d_0" to="mid_r3_d_c4r3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":mid_r3_d_1" to="mid_r3_d_c5r3" fromLane="0" toLane="1" dir="s" state="M"/>

    <connection from=":c0r0_c0" to=":c0r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r0_w0" to="c0r0_c1r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r1_c0r0" to=":c0r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r0_w1" to=":c0r0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c0r0_w1" to="c0r0_c0r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r0_c0r0" to=":c0r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r1_c0" to=":c0r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r1_c1" to=":c0r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r1_c2" to=":c0r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r1_w0" to=":c0r1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c0r1_w0" to="c0r1_c0r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r2_c0r1" to=":c0r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r1_w1" to=":c0r1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c0r1_w1" to="c0r1_c0r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_r1_a_c0r1" to=":c0r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r1_w2" to=":c0r1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c0r1_w2" to="c0r1_mid_r1_a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r0_c0r1" to=":c0r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r2_c0" to=":c0r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r2_c1" to=":c0r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r2_c2" to=":c0r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r2_w0" to=":c0r2_c2" fromLane="0" toLane="0" tl="c0r2" linkIndex="8" dir="s" state="M"/>
    <connection from=":c0r2_w0" to="c0r2_c0r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r3_c0r2" to=":c0r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r2_w1" to=":c0r2_c0" fromLane="0" toLane="0" tl="c0r2" linkIndex="6" dir="s" state="M"/>
    <connection from=":c0r2_w1" to="c0r2_c0r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r2_c0r2" to=":c0r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r2_w2" to=":c0r2_c1" fromLane="0" toLane="0" tl="c0r2" linkIndex="7" dir="s" state="M"/>
    <connection from=":c0r2_w2" to="c0r2_c1r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r1_c0r2" to=":c0r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r3_c0" to=":c0r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r3_c1" to=":c0r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r3_c2" to=":c0r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r3_w0" to=":c0r3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c0r3_w0" to="c0r3_c0r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_c0_e_c0r3" to=":c0r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r3_w1" to=":c0r3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c0r3_w1" to="c0r3_mid_c0_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r3_c0r3" to=":c0r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r3_w2" to=":c0r3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c0r3_w2" to="c0r3_c1r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r2_c0r3" to=":c0r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r4_c0" to=":c0r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r4_w0" to="c0r4_mid_c0_e" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r4_c0r4" to=":c0r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c0r4_w1" to=":c0r4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c0r4_w1" to="c0r4_c1r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_c0_e_c0r4" to=":c0r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r0_c0" to=":c1r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r0_c1" to=":c1r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r0_c2" to=":c1r0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r0_w0" to=":c1r0_c2" fromLane="0" toLane="0" tl="c1r0" linkIndex="8" dir="s" state="M"/>
    <connection from=":c1r0_w0" to="c1r0_c0r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r1_c1r0" to=":c1r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r0_w1" to=":c1r0_c0" fromLane="0" toLane="0" tl="c1r0" linkIndex="6" dir="s" state="M"/>
    <connection from=":c1r0_w1" to="c1r0_c1r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r0_c1r0" to=":c1r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r0_w2" to=":c1r0_c1" fromLane="0" toLane="0" tl="c1r0" linkIndex="7" dir="s" state="M"/>
    <connection from=":c1r0_w2" to="c1r0_c2r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r0_c1r0" to=":c1r0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r1_c0" to=":c1r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r1_c1" to=":c1r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r1_c2" to=":c1r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r1_c3" to=":c1r1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r1_w0" to=":c1r1_c3" fromLane="0" toLane="0" tl="c1r1" linkIndex="17" dir="s" state="M"/>
    <connection from=":c1r1_w0" to="c1r1_mid_r1_a" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r2_c1r1" to=":c1r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r1_w1" to=":c1r1_c0" fromLane="0" toLane="0" tl="c1r1" linkIndex="14" dir="s" state="M"/>
    <connection from=":c1r1_w1" to="c1r1_c1r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r1_c1r1" to=":c1r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r1_w2" to=":c1r1_c1" fromLane="0" toLane="0" tl="c1r1" linkIndex="15" dir="s" state="M"/>
    <connection from=":c1r1_w2" to="c1r1_c2r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r0_c1r1" to=":c1r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r1_w3" to=":c1r1_c2" fromLane="0" toLane="0" tl="c1r1" linkIndex="16" dir="s" state="M"/>
    <connection from=":c1r1_w3" to="c1r1_c1r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_r1_a_c1r1" to=":c1r1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r2_c0" to=":c1r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r2_c1" to=":c1r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r2_c2" to=":c1r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r2_c3" to=":c1r2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r2_w0" to=":c1r2_c3" fromLane="0" toLane="0" tl="c1r2" linkIndex="19" dir="s" state="M"/>
    <connection from=":c1r2_w0" to="c1r2_c0r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r3_c1r2" to=":c1r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r2_w1" to=":c1r2_c0" fromLane="0" toLane="0" tl="c1r2" linkIndex="16" dir="s" state="M"/>
    <connection from=":c1r2_w1" to="c1r2_c1r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r2_c1r2" to=":c1r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r2_w2" to=":c1r2_c1" fromLane="0" toLane="0" tl="c1r2" linkIndex="17" dir="s" state="M"/>
    <connection from=":c1r2_w2" to="c1r2_c2r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r1_c1r2" to=":c1r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r2_w3" to=":c1r2_c2" fromLane="0" toLane="0" tl="c1r2" linkIndex="18" dir="s" state="M"/>
    <connection from=":c1r2_w3" to="c1r2_c1r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r2_c1r2" to=":c1r2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r3_c0" to=":c1r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r3_c1" to=":c1r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r3_c2" to=":c1r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r3_c3" to=":c1r3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r3_w0" to=":c1r3_c3" fromLane="0" toLane="0" tl="c1r3" linkIndex="17" dir="s" state="M"/>
    <connection from=":c1r3_w0" to="c1r3_c0r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r4_c1r3" to=":c1r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r3_w1" to=":c1r3_c0" fromLane="0" toLane="0" tl="c1r3" linkIndex="14" dir="s" state="M"/>
    <connection from=":c1r3_w1" to="c1r3_c1r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r3_c1r3" to=":c1r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r3_w2" to=":c1r3_c1" fromLane="0" toLane="0" tl="c1r3" linkIndex="15" dir="s" state="M"/>
    <connection from=":c1r3_w2" to="c1r3_c2r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r2_c1r3" to=":c1r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r3_w3" to=":c1r3_c2" fromLane="0" toLane="0" tl="c1r3" linkIndex="16" dir="s" state="M"/>
    <connection from=":c1r3_w3" to="c1r3_c1r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r3_c1r3" to=":c1r3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r4_c0" to=":c1r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r4_c1" to=":c1r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r4_c2" to=":c1r4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r4_w0" to=":c1r4_c2" fromLane="0" toLane="0" tl="c1r4" linkIndex="8" dir="s" state="M"/>
    <connection from=":c1r4_w0" to="c1r4_c0r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r4_c1r4" to=":c1r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r4_w1" to=":c1r4_c0" fromLane="0" toLane="0" tl="c1r4" linkIndex="6" dir="s" state="M"/>
    <connection from=":c1r4_w1" to="c1r4_c2r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r3_c1r4" to=":c1r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c1r4_w2" to=":c1r4_c1" fromLane="0" toLane="0" tl="c1r4" linkIndex="7" dir="s" state="M"/>
    <connection from=":c1r4_w2" to="c1r4_c1r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r4_c1r4" to=":c1r4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r0_c0" to=":c2r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r0_c1" to=":c2r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r0_c2" to=":c2r0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r0_w0" to=":c2r0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r0_w0" to="c2r0_c1r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r1_c2r0" to=":c2r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r0_w1" to=":c2r0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r0_w1" to="c2r0_c2r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r0_c2r0" to=":c2r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r0_w2" to=":c2r0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r0_w2" to="c2r0_c3r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r0_c2r0" to=":c2r0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r1_c0" to=":c2r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r1_c1" to=":c2r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r1_c2" to=":c2r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r1_c3" to=":c2r1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r1_w0" to=":c2r1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r1_w0" to="c2r1_c1r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r2_c2r1" to=":c2r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r1_w1" to=":c2r1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r1_w1" to="c2r1_c2r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r1_c2r1" to=":c2r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r1_w2" to=":c2r1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r1_w2" to="c2r1_c3r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r0_c2r1" to=":c2r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r1_w3" to=":c2r1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r1_w3" to="c2r1_c2r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r1_c2r1" to=":c2r1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r2_c0" to=":c2r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r2_c1" to=":c2r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r2_c2" to=":c2r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r2_c3" to=":c2r2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r2_w0" to=":c2r2_c3" fromLane="0" toLane="0" tl="c2r2" linkIndex="17" dir="s" state="M"/>
    <connection from=":c2r2_w0" to="c2r2_c1r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r3_c2r2" to=":c2r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r2_w1" to=":c2r2_c0" fromLane="0" toLane="0" tl="c2r2" linkIndex="14" dir="s" state="M"/>
    <connection from=":c2r2_w1" to="c2r2_c2r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_r2_b_c2r2" to=":c2r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r2_w2" to=":c2r2_c1" fromLane="0" toLane="0" tl="c2r2" linkIndex="15" dir="s" state="M"/>
    <connection from=":c2r2_w2" to="c2r2_mid_r2_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r1_c2r2" to=":c2r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r2_w3" to=":c2r2_c2" fromLane="0" toLane="0" tl="c2r2" linkIndex="16" dir="s" state="M"/>
    <connection from=":c2r2_w3" to="c2r2_c2r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r2_c2r2" to=":c2r2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r3_c0" to=":c2r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r3_c1" to=":c2r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r3_c2" to=":c2r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r3_c3" to=":c2r3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r3_w0" to=":c2r3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r3_w0" to="c2r3_c1r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r4_c2r3" to=":c2r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r3_w1" to=":c2r3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r3_w1" to="c2r3_c2r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r3_c2r3" to=":c2r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r3_w2" to=":c2r3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r3_w2" to="c2r3_c3r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r2_c2r3" to=":c2r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r3_w3" to=":c2r3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r3_w3" to="c2r3_c2r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r3_c2r3" to=":c2r3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r4_c0" to=":c2r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r4_c1" to=":c2r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r4_c2" to=":c2r4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r4_w0" to=":c2r4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r4_w0" to="c2r4_c1r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r4_c2r4" to=":c2r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r4_w1" to=":c2r4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r4_w1" to="c2r4_c3r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r3_c2r4" to=":c2r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c2r4_w2" to=":c2r4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c2r4_w2" to="c2r4_c2r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r4_c2r4" to=":c2r4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r0_c0" to=":c3r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r0_c1" to=":c3r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r0_c2" to=":c3r0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r0_w0" to=":c3r0_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r0_w0" to="c3r0_c2r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r1_c3r0" to=":c3r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r0_w1" to=":c3r0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r0_w1" to="c3r0_c3r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r0_c3r0" to=":c3r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r0_w2" to=":c3r0_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r0_w2" to="c3r0_c4r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r0_c3r0" to=":c3r0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r1_c0" to=":c3r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r1_c1" to=":c3r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r1_c2" to=":c3r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r1_c3" to=":c3r1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r1_w0" to=":c3r1_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r1_w0" to="c3r1_c2r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r2_c3r1" to=":c3r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r1_w1" to=":c3r1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r1_w1" to="c3r1_c3r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r1_c3r1" to=":c3r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r1_w2" to=":c3r1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r1_w2" to="c3r1_c4r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r0_c3r1" to=":c3r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r1_w3" to=":c3r1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r1_w3" to="c3r1_c3r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r1_c3r1" to=":c3r1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r2_c0" to=":c3r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r2_c1" to=":c3r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r2_c2" to=":c3r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r2_c3" to=":c3r2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r2_w0" to=":c3r2_c3" fromLane="0" toLane="0" tl="c3r2" linkIndex="17" dir="s" state="M"/>
    <connection from=":c3r2_w0" to="c3r2_mid_r2_b" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r3_c3r2" to=":c3r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r2_w1" to=":c3r2_c0" fromLane="0" toLane="0" tl="c3r2" linkIndex="14" dir="s" state="M"/>
    <connection from=":c3r2_w1" to="c3r2_c3r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r2_c3r2" to=":c3r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r2_w2" to=":c3r2_c1" fromLane="0" toLane="0" tl="c3r2" linkIndex="15" dir="s" state="M"/>
    <connection from=":c3r2_w2" to="c3r2_c4r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r1_c3r2" to=":c3r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r2_w3" to=":c3r2_c2" fromLane="0" toLane="0" tl="c3r2" linkIndex="16" dir="s" state="M"/>
    <connection from=":c3r2_w3" to="c3r2_c3r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_r2_b_c3r2" to=":c3r2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r3_c0" to=":c3r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r3_c1" to=":c3r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r3_c2" to=":c3r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r3_c3" to=":c3r3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r3_w0" to=":c3r3_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r3_w0" to="c3r3_c2r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_c3_c_c3r3" to=":c3r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r3_w1" to=":c3r3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r3_w1" to="c3r3_mid_c3_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r3_c3r3" to=":c3r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r3_w2" to=":c3r3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r3_w2" to="c3r3_c4r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r2_c3r3" to=":c3r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r3_w3" to=":c3r3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r3_w3" to="c3r3_c3r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r3_c3r3" to=":c3r3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r4_c0" to=":c3r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r4_c1" to=":c3r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r4_c2" to=":c3r4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r4_w0" to=":c3r4_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r4_w0" to="c3r4_c2r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r4_c3r4" to=":c3r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r4_w1" to=":c3r4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r4_w1" to="c3r4_c4r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_c3_c_c3r4" to=":c3r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c3r4_w2" to=":c3r4_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c3r4_w2" to="c3r4_mid_c3_c" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r4_c3r4" to=":c3r4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r0_c0" to=":c4r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r0_c1" to=":c4r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r0_c2" to=":c4r0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r0_w0" to=":c4r0_c2" fromLane="0" toLane="0" tl="c4r0" linkIndex="8" dir="s" state="M"/>
    <connection from=":c4r0_w0" to="c4r0_c3r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r1_c4r0" to=":c4r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r0_w1" to=":c4r0_c0" fromLane="0" toLane="0" tl="c4r0" linkIndex="6" dir="s" state="M"/>
    <connection from=":c4r0_w1" to="c4r0_c4r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r0_c4r0" to=":c4r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r0_w2" to=":c4r0_c1" fromLane="0" toLane="0" tl="c4r0" linkIndex="7" dir="s" state="M"/>
    <connection from=":c4r0_w2" to="c4r0_c5r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r0_c4r0" to=":c4r0_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r1_c0" to=":c4r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r1_c1" to=":c4r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r1_c2" to=":c4r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r1_c3" to=":c4r1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r1_w0" to=":c4r1_c3" fromLane="0" toLane="0" tl="c4r1" linkIndex="17" dir="s" state="M"/>
    <connection from=":c4r1_w0" to="c4r1_c3r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r2_c4r1" to=":c4r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r1_w1" to=":c4r1_c0" fromLane="0" toLane="0" tl="c4r1" linkIndex="14" dir="s" state="M"/>
    <connection from=":c4r1_w1" to="c4r1_c4r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r1_c4r1" to=":c4r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r1_w2" to=":c4r1_c1" fromLane="0" toLane="0" tl="c4r1" linkIndex="15" dir="s" state="M"/>
    <connection from=":c4r1_w2" to="c4r1_c5r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r0_c4r1" to=":c4r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r1_w3" to=":c4r1_c2" fromLane="0" toLane="0" tl="c4r1" linkIndex="16" dir="s" state="M"/>
    <connection from=":c4r1_w3" to="c4r1_c4r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r1_c4r1" to=":c4r1_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r2_c0" to=":c4r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r2_c1" to=":c4r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r2_c2" to=":c4r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r2_c3" to=":c4r2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r2_w0" to=":c4r2_c3" fromLane="0" toLane="0" tl="c4r2" linkIndex="19" dir="s" state="M"/>
    <connection from=":c4r2_w0" to="c4r2_c3r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r3_c4r2" to=":c4r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r2_w1" to=":c4r2_c0" fromLane="0" toLane="0" tl="c4r2" linkIndex="16" dir="s" state="M"/>
    <connection from=":c4r2_w1" to="c4r2_c4r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r2_c4r2" to=":c4r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r2_w2" to=":c4r2_c1" fromLane="0" toLane="0" tl="c4r2" linkIndex="17" dir="s" state="M"/>
    <connection from=":c4r2_w2" to="c4r2_c5r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r1_c4r2" to=":c4r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r2_w3" to=":c4r2_c2" fromLane="0" toLane="0" tl="c4r2" linkIndex="18" dir="s" state="M"/>
    <connection from=":c4r2_w3" to="c4r2_c4r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r2_c4r2" to=":c4r2_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r3_c0" to=":c4r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r3_c1" to=":c4r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r3_c2" to=":c4r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r3_c3" to=":c4r3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r3_w0" to=":c4r3_c3" fromLane="0" toLane="0" tl="c4r3" linkIndex="17" dir="s" state="M"/>
    <connection from=":c4r3_w0" to="c4r3_c3r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r4_c4r3" to=":c4r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r3_w1" to=":c4r3_c0" fromLane="0" toLane="0" tl="c4r3" linkIndex="14" dir="s" state="M"/>
    <connection from=":c4r3_w1" to="c4r3_c4r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_r3_d_c4r3" to=":c4r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r3_w2" to=":c4r3_c1" fromLane="0" toLane="0" tl="c4r3" linkIndex="15" dir="s" state="M"/>
    <connection from=":c4r3_w2" to="c4r3_mid_r3_d" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r2_c4r3" to=":c4r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r3_w3" to=":c4r3_c2" fromLane="0" toLane="0" tl="c4r3" linkIndex="16" dir="s" state="M"/>
    <connection from=":c4r3_w3" to="c4r3_c4r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r3_c4r3" to=":c4r3_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r4_c0" to=":c4r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r4_c1" to=":c4r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r4_c2" to=":c4r4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r4_w0" to=":c4r4_c2" fromLane="0" toLane="0" tl="c4r4" linkIndex="8" dir="s" state="M"/>
    <connection from=":c4r4_w0" to="c4r4_c3r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r4_c4r4" to=":c4r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r4_w1" to=":c4r4_c0" fromLane="0" toLane="0" tl="c4r4" linkIndex="6" dir="s" state="M"/>
    <connection from=":c4r4_w1" to="c4r4_c5r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r3_c4r4" to=":c4r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c4r4_w2" to=":c4r4_c1" fromLane="0" toLane="0" tl="c4r4" linkIndex="7" dir="s" state="M"/>
    <connection from=":c4r4_w2" to="c4r4_c4r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r4_c4r4" to=":c4r4_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r0_c0" to=":c5r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r0_w0" to="c5r0_c4r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r1_c5r0" to=":c5r0_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r0_w1" to=":c5r0_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c5r0_w1" to="c5r0_c5r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r0_c5r0" to=":c5r0_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r1_c0" to=":c5r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r1_c1" to=":c5r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r1_c2" to=":c5r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r1_w0" to=":c5r1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c5r1_w0" to="c5r1_c4r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r2_c5r1" to=":c5r1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r1_w1" to=":c5r1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c5r1_w1" to="c5r1_c5r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r0_c5r1" to=":c5r1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r1_w2" to=":c5r1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c5r1_w2" to="c5r1_c5r0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r1_c5r1" to=":c5r1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r2_c0" to=":c5r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r2_c1" to=":c5r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r2_c2" to=":c5r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r2_w0" to=":c5r2_c2" fromLane="0" toLane="0" tl="c5r2" linkIndex="8" dir="s" state="M"/>
    <connection from=":c5r2_w0" to="c5r2_c4r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r3_c5r2" to=":c5r2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r2_w1" to=":c5r2_c0" fromLane="0" toLane="0" tl="c5r2" linkIndex="6" dir="s" state="M"/>
    <connection from=":c5r2_w1" to="c5r2_c5r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r1_c5r2" to=":c5r2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r2_w2" to=":c5r2_c1" fromLane="0" toLane="0" tl="c5r2" linkIndex="7" dir="s" state="M"/>
    <connection from=":c5r2_w2" to="c5r2_c5r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r2_c5r2" to=":c5r2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r3_c0" to=":c5r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r3_c1" to=":c5r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r3_c2" to=":c5r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r3_w0" to=":c5r3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c5r3_w0" to="c5r3_mid_r3_d" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r4_c5r3" to=":c5r3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r3_w1" to=":c5r3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c5r3_w1" to="c5r3_c5r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r2_c5r3" to=":c5r3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r3_w2" to=":c5r3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c5r3_w2" to="c5r3_c5r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="mid_r3_d_c5r3" to=":c5r3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r4_c0" to=":c5r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r4_w0" to="c5r4_c4r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r3_c5r4" to=":c5r4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":c5r4_w1" to=":c5r4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":c5r4_w1" to="c5r4_c5r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r4_c5r4" to=":c5r4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_c0_e_c0" to=":mid_c0_e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_c0_e_w0" to=":mid_c0_e_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mid_c0_e_w0" to="mid_c0_e_c0r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r4_mid_c0_e" to=":mid_c0_e_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_c0_e_w1" to="mid_c0_e_c0r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r3_mid_c0_e" to=":mid_c0_e_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_c3_c_c0" to=":mid_c3_c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_c3_c_w0" to=":mid_c3_c_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mid_c3_c_w0" to="mid_c3_c_c3r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r4_mid_c3_c" to=":mid_c3_c_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_c3_c_w1" to="mid_c3_c_c3r4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r3_mid_c3_c" to=":mid_c3_c_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r1_a_c0" to=":mid_r1_a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r1_a_w0" to=":mid_r1_a_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mid_r1_a_w0" to="mid_r1_a_c0r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c1r1_mid_r1_a" to=":mid_r1_a_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r1_a_w1" to="mid_r1_a_c1r1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c0r1_mid_r1_a" to=":mid_r1_a_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r2_b_c0" to=":mid_r2_b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r2_b_w0" to=":mid_r2_b_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mid_r2_b_w0" to="mid_r2_b_c2r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c3r2_mid_r2_b" to=":mid_r2_b_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r2_b_w1" to="mid_r2_b_c3r2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c2r2_mid_r2_b" to=":mid_r2_b_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r3_d_c0" to=":mid_r3_d_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r3_d_w0" to=":mid_r3_d_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":mid_r3_d_w0" to="mid_r3_d_c4r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c5r3_mid_r3_d" to=":mid_r3_d_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":mid_r3_d_w1" to="mid_r3_d_c5r3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="c4r3_mid_r3_d" to=":mid_r3_d_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
