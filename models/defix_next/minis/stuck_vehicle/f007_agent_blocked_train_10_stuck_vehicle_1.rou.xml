<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_10_s0.mcap (t=198.75 s): agent_blocked at stuck_vehicle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c2r4_c3r4 c3r4_mid_c3_c mid_c3_c_c3r3 c3r3_c3r2 c3r2_mid_r2_b" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="583 m, 4 scenarios: leading_brake, stuck_vehicle, stuck_vehicle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f007_agent_blocked_train_10_stuck_vehicle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="120.86" />
        <param key="defix.mini.pass_progress_m" value="155" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_1" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="478.36" />
        <param key="defix.mini.spot_y" value="698.25" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_10_s0.mcap" />
        <param key="defix.mini.source_time_s" value="198.75" />
        <param key="defix.mini.group" value="f007_agent_blocked_train_10_stuck_vehicle_1" />
    </vehicle>
    <vehicle id="leading_brake_0" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c2r4_c3r4 c3r4_mid_c3_c mid_c3_c_c3r3 c3r3_c3r2" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="140.0" departLane="1">
        <route edges="c2r4_c3r4" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c3r3_c3r2" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_3" type="adversary_car" depart="0" departPos="35.0" departLane="1">
        <route edges="c3r2_mid_r2_b" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="17.050" />
    <param key="defix.surroundings.ego_x" value="471.710" />
    <param key="defix.surroundings.ego_y" value="698.250" />
    <param key="defix.surroundings.ego_progress_m" value="114.210" />
    <param key="defix.signal.c0r2" value="0 1 4.950 GgrrgGrrr" />
    <param key="defix.signal.c1r0" value="0 1 4.950 rrgGGgrrr" />
    <param key="defix.signal.c1r1" value="0 1 4.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c1r2" value="0 1 4.950 gGGgrrrrgGGgrrrrrrrr" />
    <param key="defix.signal.c1r3" value="0 1 4.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c1r4" value="0 1 4.950 GgrrgGrrr" />
    <param key="defix.signal.c2r2" value="0 1 4.950 rrrgGGgrrrgGGgrrrr" />
    <param key="defix.signal.c3r2" value="0 1 4.950 rrrgGGgrrrgGGgrrrr" />
    <param key="defix.signal.c4r0" value="0 1 4.950 rrgGGgrrr" />
    <param key="defix.signal.c4r1" value="0 1 4.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c4r2" value="0 1 4.950 gGGgrrrrgGGgrrrrrrrr" />
    <param key="defix.signal.c4r3" value="0 1 4.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c4r4" value="0 1 4.950 GgrrgGrrr" />
    <param key="defix.signal.c5r2" value="0 1 4.950 gGGgrrrrr" />
</routes>
