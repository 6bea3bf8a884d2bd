<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_1/eval_train/logs/train_38_s0.mcap (t=258.25 s): agent_blocked at static_obstacle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c1r3_c1r2 c1r2_c0r2 c0r2_c0r3 c0r3_c1r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="640 m, 1 scenarios: static_obstacle" />
        <param key="defix.route_id" value="mini_f021_agent_blocked_train_38_static_obstacle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="517.3" />
        <param key="defix.mini.pass_progress_m" value="542.64" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="32.16" />
        <param key="defix.mini.spot_y" value="518.17" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_38_s0.mcap" />
        <param key="defix.mini.source_time_s" value="258.25" />
        <param key="defix.mini.group" value="f021_agent_blocked_train_38_static_obstacle_0" />
    </vehicle>
    <vehicle id="static_obstacle_0" type="obstacle_box" depart="0" departPos="35.0" departLane="1">
        <route edges="c0r3_c1r3" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="76.050" />
    <param key="defix.surroundings.ego_x" value="25.469" />
    <param key="defix.surroundings.ego_y" value="517.895" />
    <param key="defix.surroundings.ego_progress_m" value="510.611" />
    <param key="defix.signal.c0r2" value="0 0 30.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 30.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 30.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 30.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 30.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 30.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 30.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 30.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 30.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 30.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 30.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 30.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 30.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 30.950 gGGgrrrrG" />
    <vehicle id="bg_v29" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="21.288" departSpeed="12.663">
        <route edges="mid_c0_e_c0r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="mid_c0_e_c0r3_1" />
        <param key="defix.pose" value="-1.750 589.212 -1.5708" />
    </vehicle>
    <vehicle id="bg_v74" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="81.890" departSpeed="11.603">
        <route edges="c0r3_c1r3 c1r3_c1r4 c1r4_c2r4 c2r4_c3r4 c3r4_c4r4 c4r4_c5r4 c5r4_c5r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c0r3_c1r3_1" />
        <param key="defix.pose" value="86.890 518.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v79" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="95.596" departSpeed="11.226">
        <route edges="c1r3_c0r3 c0r3_c0r2 c0r2_c1r2 c1r2_c1r3 c1r3_c2r3 c2r3_c3r3 c3r3_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r3_c0r3_1" />
        <param key="defix.pose" value="75.404 521.750 -3.1416" />
    </vehicle>
    <person id="bg_p1" type="DEFAULT_PEDTYPE" depart="0" departPos="86.120">
        <walk edges="c0r3_c1r3 c1r3_c1r2" arrivalPos="75.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.259" />
        <param key="defix.pose" value="93.620 514.900 0.0000" />
    </person>
    <person id="bg_p8" type="DEFAULT_PEDTYPE" depart="0" departPos="26.946">
        <walk edges="c0r3_mid_c0_e c1r3_c0r3 c2r3_c1r3 c3r3_c2r3 c4r3_c3r3 mid_r3_d_c4r3 c5r3_mid_r3_d c5r2_c5r3 c5r1_c5r2 c5r0_c5r1" arrivalPos="78.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.289" />
        <param key="defix.pose" value="3.820 554.446 -1.5708" />
    </person>
</routes>
