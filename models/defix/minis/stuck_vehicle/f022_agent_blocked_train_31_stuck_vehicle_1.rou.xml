<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_31_s0.mcap (t=324.6 s): agent_blocked at stuck_vehicle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c4r1_c4r0 c4r0_c3r0 c3r0_c2r0 c2r0_c2r1 c2r1_c1r1 c1r1_c1r0 c1r0_c2r0 c2r0_c3r0" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1331 m, 3 scenarios: leading_brake, stuck_vehicle, leading_brake" />
        <param key="defix.route_id" value="mini_f022_agent_blocked_train_31_stuck_vehicle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="857.04" />
        <param key="defix.mini.pass_progress_m" value="908.58" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_1" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="264" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="178.57" />
        <param key="defix.mini.spot_y" value="149.53" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_31_s0.mcap" />
        <param key="defix.mini.source_time_s" value="324.6" />
        <param key="defix.mini.group" value="f022_agent_blocked_train_31_stuck_vehicle_1" />
    </vehicle>
    <vehicle id="leading_brake_0" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c3r0_c2r0 c2r0_c2r1 c2r1_c1r1 c1r1_c1r0" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="50.0" departLane="2">
        <route edges="c1r1_c1r0" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="leading_brake_2" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c1r0_c2r0 c2r0_c3r0" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
</routes>
