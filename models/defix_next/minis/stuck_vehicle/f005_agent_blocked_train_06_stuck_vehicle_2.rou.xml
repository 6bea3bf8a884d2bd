<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_06_s0.mcap (t=474.05 s): agent_blocked at stuck_vehicle_2; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="mid_r1_a_c1r1 c1r1_c2r1 c2r1_c2r2 c2r2_c2r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="589 m, 4 scenarios: red_light_runner, jaywalker, stuck_vehicle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f005_agent_blocked_train_06_stuck_vehicle_2" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="493.82" />
        <param key="defix.mini.pass_progress_m" value="539.5" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_2" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="257" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="351.75" />
        <param key="defix.mini.spot_y" value="406.69" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_06_s0.mcap" />
        <param key="defix.mini.source_time_s" value="474.05" />
        <param key="defix.mini.group" value="f005_agent_blocked_train_06_stuck_vehicle_2" />
    </vehicle>
    <vehicle id="red_light_runner_0" type="runner_car" depart="0" departPos="101.5" departLane="1">
        <route edges="c1r2_c1r1 c1r1_c1r0" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c1r1" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <person id="jaywalker_1" type="jaywalker_ped" depart="0" departPos="149.0">
        <walk edges="c1r1_c2r1 c2r1_c1r1" arrivalPos="2.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c1r1_c2r1" />
        <param key="defix.cross_pos_m" value="151.0" />
    </person>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c2r2_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_3" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c2r2_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="256.550" />
    <param key="defix.surroundings.ego_x" value="351.750" />
    <param key="defix.surroundings.ego_y" value="399.542" />
    <param key="defix.surroundings.ego_progress_m" value="486.670" />
    <param key="defix.signal.c0r2" value="0 0 30.450 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 30.450 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 10.200 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 30.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 30.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 30.450 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 30.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 30.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 30.450 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 30.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 30.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 30.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 30.450 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 30.450 gGGgrrrrG" />
    <vehicle id="bg_v135" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="28.833" departSpeed="13.511">
        <route edges="c2r2_c1r2 c1r2_c0r2 c0r2_c0r1 c0r1_c0r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r2_c1r2_2" />
        <param key="defix.pose" value="316.667 351.750 -3.1416" />
    </vehicle>
    <vehicle id="bg_v27" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="52.970" departSpeed="3.005">
        <route edges="c2r2_c2r3 c2r3_c1r3 c1r3_c1r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r2_c2r3_1" />
        <param key="defix.pose" value="351.750 411.970 1.5708" />
    </vehicle>
    <vehicle id="bg_v54" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="65.398" departSpeed="0.000">
        <route edges="c2r2_c2r3 c2r3_c3r3 c3r3_c4r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r2_c2r3_1" />
        <param key="defix.pose" value="351.750 424.398 1.5708" />
    </vehicle>
    <vehicle id="bg_v7" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="72.899" departSpeed="0.000">
        <route edges="c2r2_c2r3 c2r3_c1r3 c1r3_c1r2 c1r2_c0r2 c0r2_c0r1 c0r1_mid_r1_a" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r2_c2r3_1" />
        <param key="defix.pose" value="351.750 431.899 1.5708" />
    </vehicle>
    <vehicle id="bg_v92" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="27.621" departSpeed="13.146">
        <route edges="c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c4r2 c4r2_c5r2 c5r2_c5r3 c5r3_mid_r3_d mid_r3_d_c4r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r2_mid_r2_b_2" />
        <param key="defix.pose" value="382.121 348.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v99" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="28.585" departSpeed="12.097">
        <route edges="c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c4r2 c4r2_c4r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r2_mid_r2_b_1" />
        <param key="defix.pose" value="383.085 344.750 0.0000" />
    </vehicle>
    <person id="bg_p14" type="DEFAULT_PEDTYPE" depart="0" departPos="30.502">
        <walk edges="c2r2_mid_r2_b c2r1_c2r2 c1r1_c2r1 c1r1_c1r0" arrivalPos="78.000" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.321" />
        <param key="defix.pose" value="387.502 341.400 -3.1416" />
    </person>
    <person id="bg_p20" type="DEFAULT_PEDTYPE" depart="0" departPos="39.580">
        <walk edges="c2r2_mid_r2_b c2r2_c2r1" arrivalPos="80.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.397" />
        <param key="defix.pose" value="396.580 342.680 -3.1416" />
    </person>
    <person id="bg_p23" type="DEFAULT_PEDTYPE" depart="0" departPos="108.344">
        <walk edges="c1r2_c2r2 c1r2_c1r1" arrivalPos="80.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.244" />
        <param key="defix.pose" value="299.844 341.400 -3.1416" />
    </person>
    <person id="bg_p28" type="DEFAULT_PEDTYPE" depart="0" departPos="7.807">
        <walk edges="c2r2_c2r1 c2r1_c3r1 c3r1_c4r1 c4r1_c5r1 c5r1_c5r0" arrivalPos="78.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.424" />
        <param key="defix.pose" value="344.900 330.693 -1.5708" />
    </person>
</routes>
