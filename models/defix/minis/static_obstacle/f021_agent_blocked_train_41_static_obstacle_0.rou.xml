<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_1/eval_train/logs/train_41_s0.mcap (t=189.1 s): agent_blocked at static_obstacle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="2">
        <route edges="c4r3_c4r4 c4r4_c3r4 c3r4_mid_c3_c" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="416 m, 4 scenarios: static_obstacle, stuck_vehicle, leading_brake, oncoming_left_turn" />
        <param key="defix.route_id" value="mini_f021_agent_blocked_train_41_static_obstacle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="60.62" />
        <param key="defix.mini.pass_progress_m" value="80" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="701.9" />
        <param key="defix.mini.spot_y" value="587.62" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_41_s0.mcap" />
        <param key="defix.mini.source_time_s" value="189.1" />
        <param key="defix.mini.group" value="f021_agent_blocked_train_41_static_obstacle_0" />
    </vehicle>
    <vehicle id="static_obstacle_0" type="obstacle_box" depart="0" departPos="65.0" departLane="2">
        <route edges="c4r3_c4r4" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="110.0" departLane="2">
        <route edges="c4r3_c4r4" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="leading_brake_2" type="adversary_car" depart="0" departPos="140.0" departLane="2">
        <route edges="c4r3_c4r4 c4r4_c3r4 c3r4_mid_c3_c" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="oncoming_left_turn_3" type="adversary_car" depart="0" departPos="105.0" departLane="1">
        <route edges="c2r4_c3r4 c3r4_c4r4" />
        <param key="defix.kind" value="oncoming_left_turn" />
        <param key="defix.junction" value="c3r4" />
        <param key="defix.speed_mps" value="11" />
    </vehicle>
</routes>
