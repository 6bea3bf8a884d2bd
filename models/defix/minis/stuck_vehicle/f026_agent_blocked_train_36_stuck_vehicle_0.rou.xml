<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_36_s0.mcap (t=287.2 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c5r1_c5r0 c5r0_c4r0 c4r0_c4r1 c4r1_c5r1 c5r1_c5r2 c5r2_c4r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1003 m, 1 scenarios: stuck_vehicle" />
        <param key="defix.route_id" value="mini_f026_agent_blocked_train_36_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="543.72" />
        <param key="defix.mini.pass_progress_m" value="565.63" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="754.6" />
        <param key="defix.mini.spot_y" value="168.21" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_36_s0.mcap" />
        <param key="defix.mini.source_time_s" value="287.2" />
        <param key="defix.mini.group" value="f026_agent_blocked_train_36_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="50.0" departLane="1">
        <route edges="c4r1_c5r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
</routes>
