<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_40_s0.mcap (t=337.3 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c3r0_c3r1 c3r1_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c2r3 c2r3_c3r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="838 m, 3 scenarios: stuck_vehicle, stuck_vehicle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f023_agent_blocked_train_40_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="557.19" />
        <param key="defix.mini.pass_progress_m" value="592.68" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="351.57" />
        <param key="defix.mini.spot_y" value="391.02" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_40_s0.mcap" />
        <param key="defix.mini.source_time_s" value="337.3" />
        <param key="defix.mini.group" value="f023_agent_blocked_train_40_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="50.0" departLane="1">
        <route edges="c2r2_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c2r2_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c2r3_c3r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="85.050" />
    <param key="defix.surroundings.ego_x" value="351.827" />
    <param key="defix.surroundings.ego_y" value="382.876" />
    <param key="defix.surroundings.ego_progress_m" value="549.051" />
    <param key="defix.signal.c0r2" value="0 0 21.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 21.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 21.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 21.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 21.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 21.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 21.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 21.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 21.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 21.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 21.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 21.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 21.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 21.950 gGGgrrrrG" />
    <vehicle id="bg_v23" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="116.026" departSpeed="13.320">
        <route edges="c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r2_c2r2_1" />
        <param key="defix.pose" value="305.026 344.750 0.0000" />
    </vehicle>
    <vehicle id="bg_v52" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="71.142" departSpeed="15.128">
        <route edges="mid_r2_b_c2r2 c2r2_c1r2 c1r2_c1r1 c1r1_c1r0 c1r0_c0r0 c0r0_c0r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="mid_r2_b_c2r2_2" />
        <param key="defix.pose" value="369.358 351.750 -3.1416" />
    </vehicle>
</routes>
