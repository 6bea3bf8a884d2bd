<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_17_s0.mcap (t=326.0 s): agent_blocked at stuck_vehicle_3; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r3_mid_c0_e mid_c0_e_c0r4 c0r4_c1r4 c1r4_c2r4 c2r4_c3r4 c3r4_mid_c3_c mid_c3_c_c3r3 c3r3_c4r3 c4r3_mid_r3_d" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1116 m, 4 scenarios: jaywalker, jaywalker, oncoming_left_turn, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f014_agent_blocked_train_17_stuck_vehicle_3" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="981.55" />
        <param key="defix.mini.pass_progress_m" value="1018.45" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_3" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="640.6" />
        <param key="defix.mini.spot_y" value="518.25" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_17_s0.mcap" />
        <param key="defix.mini.source_time_s" value="326" />
        <param key="defix.mini.group" value="f014_agent_blocked_train_17_stuck_vehicle_3" />
    </vehicle>
    <person id="jaywalker_0" type="jaywalker_ped" depart="0" departPos="78.5">
        <walk edges="c0r3_mid_c0_e mid_c0_e_c0r3" arrivalPos="2.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c0r3_mid_c0_e" />
        <param key="defix.cross_pos_m" value="80.5" />
    </person>
    <person id="jaywalker_1" type="jaywalker_ped" depart="0" departPos="2.0">
        <walk edges="c0r4_c1r4 c1r4_c0r4" arrivalPos="161.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c0r4_c1r4" />
        <param key="defix.cross_pos_m" value="0.0" />
    </person>
    <vehicle id="oncoming_left_turn_2" type="adversary_car" depart="0" departPos="91.0" departLane="1">
        <route edges="c3r2_c3r3 c3r3_mid_c3_c" />
        <param key="defix.kind" value="oncoming_left_turn" />
        <param key="defix.junction" value="c3r3" />
        <param key="defix.speed_mps" value="11" />
    </vehicle>
    <vehicle id="stuck_vehicle_3" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c3r3_c4r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
</routes>
