<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_02_s0.mcap (t=193.4 s): agent_blocked at stuck_vehicle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c1r4_c0r4 c0r4_mid_c0_e mid_c0_e_c0r3 c0r3_c0r2 c0r2_c0r1 c0r1_mid_r1_a mid_r1_a_c1r1" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="854 m, 4 scenarios: leading_brake, stuck_vehicle, stuck_vehicle, leading_brake" />
        <param key="defix.route_id" value="mini_f003_agent_blocked_train_02_stuck_vehicle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="76.57" />
        <param key="defix.mini.pass_progress_m" value="110" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_1" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="91.93" />
        <param key="defix.mini.spot_y" value="701.75" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_02_s0.mcap" />
        <param key="defix.mini.source_time_s" value="193.4" />
        <param key="defix.mini.group" value="f003_agent_blocked_train_02_stuck_vehicle_1" />
    </vehicle>
    <vehicle id="leading_brake_0" type="adversary_car" depart="0" departPos="50.0" departLane="1">
        <route edges="c1r4_c0r4 c0r4_mid_c0_e mid_c0_e_c0r3 c0r3_c0r2" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c1r4_c0r4" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c0r3_c0r2" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="leading_brake_3" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c0r2_c0r1 c0r1_mid_r1_a mid_r1_a_c1r1" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="11.550" />
    <param key="defix.surroundings.ego_x" value="99.428" />
    <param key="defix.surroundings.ego_y" value="701.750" />
    <param key="defix.surroundings.ego_progress_m" value="69.072" />
    <param key="defix.signal.c0r2" value="0 0 5.450 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 5.450 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 5.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 5.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 5.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 5.450 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 5.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 5.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 5.450 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 5.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 5.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 5.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 5.450 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 5.450 gGGgrrrrG" />
    <vehicle id="bg_v57" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="157.277" departSpeed="9.314">
        <route edges="c0r4_c1r4 c1r4_c1r3 c1r3_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c0r4_c1r4_1" />
        <param key="defix.pose" value="160.277 698.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v8" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="130.001" departSpeed="10.192">
        <route edges="c0r4_c1r4 c1r4_c1r3 c1r3_c1r2 c1r2_c1r1 c1r1_c1r0 c1r0_c2r0 c2r0_c3r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c0r4_c1r4_1" />
        <param key="defix.pose" value="133.001 698.250 0.0000" />
    </vehicle>
    <person id="bg_p0" type="DEFAULT_PEDTYPE" depart="0" departPos="134.862">
        <walk edges="c1r4_c0r4 c0r4_mid_c0_e mid_c0_e_c0r3 c0r3_c0r2 c0r2_c0r1" arrivalPos="80.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.553" />
        <param key="defix.pose" value="33.638 705.100 -3.1416" />
    </person>
</routes>
