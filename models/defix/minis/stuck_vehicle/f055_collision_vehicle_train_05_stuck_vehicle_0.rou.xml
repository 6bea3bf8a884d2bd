<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_05_s0.mcap (t=55.5 s): collision_vehicle at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c2r3_c3r3 c3r3_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c2r3 c2r3_c1r3 c1r3_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1332 m, 1 scenarios: stuck_vehicle" />
        <param key="defix.route_id" value="mini_f055_collision_vehicle_train_05_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="collision_vehicle" />
        <param key="defix.mini.spot_progress_m" value="347.59" />
        <param key="defix.mini.pass_progress_m" value="369.58" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="8" />
        <param key="defix.mini.start_max_m" value="15" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="509.97" />
        <param key="defix.mini.spot_y" value="355.64" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_05_s0.mcap" />
        <param key="defix.mini.source_time_s" value="55.5" />
        <param key="defix.mini.group" value="f055_collision_vehicle_train_05_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="20.0" departLane="1">
        <route edges="c3r2_mid_r2_b" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
</routes>
