<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_18_s0.mcap (t=191.35 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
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
        <param key="defix.route_id" value="mini_f015_agent_blocked_train_18_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="73.1" />
        <param key="defix.mini.pass_progress_m" value="95" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="178.25" />
        <param key="defix.mini.spot_y" value="265.4" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_18_s0.mcap" />
        <param key="defix.mini.source_time_s" value="191.35" />
        <param key="defix.mini.group" value="f015_agent_blocked_train_18_stuck_vehicle_0" />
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
</routes>
