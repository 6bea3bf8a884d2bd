<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_00_s0.mcap (t=162.75 s): collision_vehicle at stuck_vehicle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r2_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c3r1 c3r1_c4r1 c4r1_c4r2 c4r2_c3r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1189 m, 2 scenarios: red_light_runner, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f052_collision_vehicle_train_00_stuck_vehicle_1" />
        <param key="defix.mini.failure" value="collision_vehicle" />
        <param key="defix.mini.spot_progress_m" value="713.49" />
        <param key="defix.mini.pass_progress_m" value="735.42" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_1" />
        <param key="defix.mini.start_min_m" value="8" />
        <param key="defix.mini.start_max_m" value="15" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="550.57" />
        <param key="defix.mini.spot_y" value="168.5" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_00_s0.mcap" />
        <param key="defix.mini.source_time_s" value="162.75" />
        <param key="defix.mini.group" value="f052_collision_vehicle_train_00_stuck_vehicle_1" />
    </vehicle>
    <vehicle id="red_light_runner_0" type="runner_car" depart="0" departPos="101.5" departLane="1">
        <route edges="c1r1_c1r2 c1r2_c1r3" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c1r2" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="20.0" departLane="1">
        <route edges="c3r1_c4r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
</routes>
