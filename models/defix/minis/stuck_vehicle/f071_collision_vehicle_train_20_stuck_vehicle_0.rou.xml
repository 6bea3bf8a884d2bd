<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_20_s0.mcap (t=8.4 s): collision_vehicle at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c3r1_c4r1 c4r1_c4r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="321 m, 1 scenarios: stuck_vehicle" />
        <param key="defix.route_id" value="mini_f071_collision_vehicle_train_20_stuck_vehicle_0" />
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
        <param key="defix.mini.spot_x" value="595.6" />
        <param key="defix.mini.spot_y" value="168.25" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_20_s0.mcap" />
        <param key="defix.mini.source_time_s" value="8.4" />
        <param key="defix.mini.group" value="f071_collision_vehicle_train_20_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c3r1_c4r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
</routes>
