<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_33_s0.mcap (t=284.8 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r1_c0r2 c0r2_c1r2 c1r2_c1r1 c1r1_c2r1 c2r1_c2r0 c2r0_c3r0 c3r0_c3r1" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1170 m, 2 scenarios: stuck_vehicle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f019_agent_blocked_train_33_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="222.84" />
        <param key="defix.mini.pass_progress_m" value="250.29" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="59.55" />
        <param key="defix.mini.spot_y" value="344.73" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_33_s0.mcap" />
        <param key="defix.mini.source_time_s" value="284.8" />
        <param key="defix.mini.group" value="f019_agent_blocked_train_33_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c0r2_c1r2" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c2r1_c2r0" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="79.550" />
    <param key="defix.surroundings.ego_x" value="52.630" />
    <param key="defix.surroundings.ego_y" value="344.709" />
    <param key="defix.surroundings.ego_progress_m" value="215.919" />
    <param key="defix.signal.c0r2" value="0 0 27.450 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 27.450 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 27.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 27.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 27.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 27.450 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 27.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 27.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 27.450 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 27.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 27.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 27.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 27.450 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 27.450 gGGgrrrrG" />
    <vehicle id="bg_v60" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="60.775" departSpeed="11.729">
        <route edges="c0r2_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c4r2 c4r2_c4r1 c4r1_c4r0 c4r0_c3r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c0r2_c1r2_2" />
        <param key="defix.pose" value="65.275 348.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v7" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="36.627" departSpeed="12.510">
        <route edges="c1r2_c0r2 c0r2_c0r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r2_c0r2_2" />
        <param key="defix.pose" value="134.373 351.750 -3.1416" />
    </vehicle>
    <person id="bg_p18" type="DEFAULT_PEDTYPE" depart="0" departPos="111.846">
        <walk edges="c0r3_c0r2 c0r2_c0r1" arrivalPos="80.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.349" />
        <param key="defix.pose" value="-4.460 400.654 -1.5708" />
    </person>
</routes>
