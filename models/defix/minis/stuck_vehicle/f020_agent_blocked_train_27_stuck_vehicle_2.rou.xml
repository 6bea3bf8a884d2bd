<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_27_s0.mcap (t=256.05 s): agent_blocked at stuck_vehicle_2; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c4r0_c3r0 c3r0_c3r1 c3r1_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c2r1 c2r1_c3r1" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1021 m, 4 scenarios: jaywalker, leading_brake, stuck_vehicle, jaywalker" />
        <param key="defix.route_id" value="mini_f020_agent_blocked_train_27_stuck_vehicle_2" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="523.15" />
        <param key="defix.mini.pass_progress_m" value="562.66" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_2" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="512.51" />
        <param key="defix.mini.spot_y" value="355.56" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_27_s0.mcap" />
        <param key="defix.mini.source_time_s" value="256.05" />
        <param key="defix.mini.group" value="f020_agent_blocked_train_27_stuck_vehicle_2" />
    </vehicle>
    <person id="jaywalker_0" type="jaywalker_ped" depart="0" departPos="2.0">
        <walk edges="c3r0_c3r1 c3r1_c3r0" arrivalPos="153.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c3r0_c3r1" />
        <param key="defix.cross_pos_m" value="0.0" />
    </person>
    <vehicle id="leading_brake_1" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c3r1_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c2r1" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="35.0" departLane="1">
        <route edges="c3r2_mid_r2_b" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <person id="jaywalker_3" type="jaywalker_ped" depart="0" departPos="2.0">
        <walk edges="mid_r2_b_c2r2 c2r2_mid_r2_b" arrivalPos="79.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="mid_r2_b_c2r2" />
        <param key="defix.cross_pos_m" value="0.0" />
    </person>
</routes>
