<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_02_s0.mcap (t=191.7 s): agent_blocked at stuck_vehicle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c1r4_c0r4 c0r4_mid_c0_e mid_c0_e_c0r3 c0r3_c0r2 c0r2_c0r1 c0r1_mid_r1_a mid_r1_a_c1r1" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="854 m, 4 scenarios: leading_brake, stuck_vehicle, stuck_vehicle, leading_brake" />
        <param key="defix.route_id" value="mini_f005_agent_blocked_train_02_stuck_vehicle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="81" />
        <param key="defix.mini.pass_progress_m" value="110" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_1" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="87.5" />
        <param key="defix.mini.spot_y" value="701.75" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_02_s0.mcap" />
        <param key="defix.mini.source_time_s" value="191.7" />
        <param key="defix.mini.group" value="f005_agent_blocked_train_02_stuck_vehicle_1" />
    </vehicle>
    <vehicle id="leading_brake_0" type="adversary_car" depart="0" departPos="50.0" departLane="1">
        <route edges="c1r4_c0r4 c0r4_mid_c0_e mid_c0_e_c0r3 c0r3_c0r2" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c1r4_c0r4" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c0r3_c0r2" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="leading_brake_3" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c0r2_c0r1 c0r1_mid_r1_a mid_r1_a_c1r1" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
</routes>
