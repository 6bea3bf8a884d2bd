<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_18_s0.mcap (t=230.95 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="2">
        <route edges="c1r2_c1r1 c1r1_c2r1 c2r1_c2r2 c2r2_c2r3 c2r3_c1r3 c1r3_c0r3 c0r3_c0r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1179 m, 4 scenarios: stuck_vehicle, red_light_runner, red_light_runner, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f012_agent_blocked_train_18_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="69.16" />
        <param key="defix.mini.pass_progress_m" value="95" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="4.06" />
        <param key="defix.mini.start_max_m" value="4.8" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="178.25" />
        <param key="defix.mini.spot_y" value="269.34" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_18_s0.mcap" />
        <param key="defix.mini.source_time_s" value="230.95" />
        <param key="defix.mini.group" value="f012_agent_blocked_train_18_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="80.0" departLane="2">
        <route edges="c1r2_c1r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="red_light_runner_1" type="runner_car" depart="0" departPos="21.0" departLane="1">
        <route edges="mid_r2_b_c2r2 c2r2_c1r2" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c2r2" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <vehicle id="red_light_runner_2" type="runner_car" depart="0" departPos="91.5" departLane="1">
        <route edges="c1r2_c1r3 c1r3_c1r4" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c1r3" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <vehicle id="stuck_vehicle_3" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c1r3_c0r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="47.550" />
    <param key="defix.surroundings.ego_x" value="178.250" />
    <param key="defix.surroundings.ego_y" value="277.352" />
    <param key="defix.surroundings.ego_progress_m" value="61.148" />
    <param key="defix.signal.c0r2" value="0 3 14.450 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 14.450 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 14.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 14.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 14.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 14.450 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 14.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 14.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 14.450 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 14.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 14.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 14.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 14.450 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 14.450 rrrrggGGr" />
    <vehicle id="bg_v23" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="152.998" departSpeed="0.000">
        <route edges="c1r1_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r1_c1r2_1" />
        <param key="defix.pose" value="185.250 327.498 1.5708" />
    </vehicle>
    <vehicle id="bg_v3" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="160.499" departSpeed="0.000">
        <route edges="c1r1_c1r2 c1r2_c1r3 c1r3_c1r4 c1r4_c0r4" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r1_c1r2_2" />
        <param key="defix.pose" value="181.750 334.999 1.5708" />
    </vehicle>
    <vehicle id="bg_v33" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="160.499" departSpeed="0.000">
        <route edges="c1r1_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c4r2 c4r2_c4r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r1_c1r2_1" />
        <param key="defix.pose" value="185.250 334.999 1.5708" />
    </vehicle>
    <vehicle id="bg_v4" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="34.617" departSpeed="11.145">
        <route edges="c1r2_c1r1 c1r1_c2r1 c2r1_c2r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r2_c1r1_2" />
        <param key="defix.pose" value="178.250 306.383 -1.5708" />
    </vehicle>
</routes>
