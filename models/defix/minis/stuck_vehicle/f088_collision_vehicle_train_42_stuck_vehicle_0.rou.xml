<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_42_s0.mcap (t=8.4 s): collision_vehicle at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c1r3_c0r3 c0r3_c0r2 c0r2_c0r1 c0r1_mid_r1_a mid_r1_a_c1r1 c1r1_c2r1 c2r1_c2r2 c2r2_c1r2 c1r2_c1r1 c1r1_mid_r1_a" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1456 m, 4 scenarios: stuck_vehicle, stuck_vehicle, stuck_vehicle, leading_brake" />
        <param key="defix.route_id" value="mini_f088_collision_vehicle_train_42_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="collision_vehicle" />
        <param key="defix.mini.spot_progress_m" value="58.1" />
        <param key="defix.mini.pass_progress_m" value="80" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="8" />
        <param key="defix.mini.start_max_m" value="15" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="110.4" />
        <param key="defix.mini.spot_y" value="521.75" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_42_s0.mcap" />
        <param key="defix.mini.source_time_s" value="8.4" />
        <param key="defix.mini.group" value="f088_collision_vehicle_train_42_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c1r3_c0r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c1r3_c0r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c0r2_c0r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="leading_brake_3" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c1r2_c1r1 c1r1_mid_r1_a" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
</routes>
