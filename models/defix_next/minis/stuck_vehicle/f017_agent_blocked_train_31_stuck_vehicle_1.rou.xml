<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_31_s0.mcap (t=451.75 s): agent_blocked at stuck_vehicle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c4r1_c4r0 c4r0_c3r0 c3r0_c2r0 c2r0_c2r1 c2r1_c1r1 c1r1_c1r0 c1r0_c2r0 c2r0_c3r0" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1331 m, 3 scenarios: leading_brake, stuck_vehicle, leading_brake" />
        <param key="defix.route_id" value="mini_f017_agent_blocked_train_31_stuck_vehicle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="851.49" />
        <param key="defix.mini.pass_progress_m" value="908.58" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_1" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="288" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="178.02" />
        <param key="defix.mini.spot_y" value="155.09" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_31_s0.mcap" />
        <param key="defix.mini.source_time_s" value="451.75" />
        <param key="defix.mini.group" value="f017_agent_blocked_train_31_stuck_vehicle_1" />
    </vehicle>
    <vehicle id="leading_brake_0" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c3r0_c2r0 c2r0_c2r1 c2r1_c1r1 c1r1_c1r0" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="50.0" departLane="2">
        <route edges="c1r1_c1r0" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="leading_brake_2" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c1r0_c2r0 c2r0_c3r0" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="129.050" />
    <param key="defix.surroundings.ego_x" value="178.250" />
    <param key="defix.surroundings.ego_y" value="162.951" />
    <param key="defix.surroundings.ego_progress_m" value="843.622" />
    <param key="defix.signal.c0r2" value="0 3 22.950 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 22.950 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 22.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 22.950 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 22.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 22.950 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 22.950 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 22.950 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 22.950 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 22.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 22.950 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 22.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 22.950 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 22.950 rrrrggGGr" />
    <vehicle id="bg_v30" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="42.899" departSpeed="0.000">
        <route edges="c1r1_c1r0 c1r0_c2r0 c2r0_c2r1 c2r1_c1r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r1_c1r0_2" />
        <param key="defix.pose" value="178.250 122.601 -1.5708" />
    </vehicle>
    <vehicle id="bg_v47" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="108.840" departSpeed="12.666">
        <route edges="c1r2_c1r1 c1r1_c2r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r2_c1r1_2" />
        <param key="defix.pose" value="178.250 232.160 -1.5708" />
    </vehicle>
    <vehicle id="bg_v63" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="35.398" departSpeed="0.000">
        <route edges="c1r1_c1r0 c1r0_c2r0 c2r0_c3r0 c3r0_c4r0 c4r0_c4r1 c4r1_c3r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r1_c1r0_2" />
        <param key="defix.pose" value="178.250 130.102 -1.5708" />
    </vehicle>
    <vehicle id="bg_v75" type="DEFAULT_VEHTYPE" depart="0" departLane="best" departPos="0" departSpeed="5.886">
        <route edges="c2r1_c1r1 c1r1_mid_r1_a" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value=":c1r1_5_0" />
        <param key="defix.lane_pos_m" value="5.714" />
        <param key="defix.pose" value="188.286 171.750 -3.1416" />
    </vehicle>
    <vehicle id="bg_v8" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="20.796" departSpeed="0.000">
        <route edges="c1r1_c1r0 c1r0_c2r0 c2r0_c2r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r1_c1r0_2" />
        <param key="defix.pose" value="178.250 144.704 -1.5708" />
    </vehicle>
    <vehicle id="bg_v92" type="DEFAULT_VEHTYPE" depart="0" departLane="best" departPos="0" departSpeed="0.000">
        <route edges="mid_r1_a_c1r1 c1r1_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c4r2 c4r2_c5r2 c5r2_c5r3 c5r3_mid_r3_d mid_r3_d_c4r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value=":c1r1_13_0" />
        <param key="defix.lane_pos_m" value="6.459" />
        <param key="defix.pose" value="172.407 168.709 0.1300" />
    </vehicle>
    <person id="bg_p25" type="DEFAULT_PEDTYPE" depart="0" departPos="126.373">
        <walk edges="c1r2_c1r1 mid_r1_a_c1r1" arrivalPos="38.250" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.181" />
        <param key="defix.pose" value="170.760 212.127 -1.5708" />
    </person>
    <person id="bg_p4" type="DEFAULT_PEDTYPE" depart="0" departPos="29.854">
        <walk edges="c1r1_c2r1 c2r1_c2r2 c2r2_mid_r2_b c3r2_mid_r2_b c3r3_c3r2 c4r3_c3r3 c4r3_c4r4 c4r4_c5r4" arrivalPos="81.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.245" />
        <param key="defix.pose" value="221.354 164.900 0.0000" />
    </person>
</routes>
