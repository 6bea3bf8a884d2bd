<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_0/eval_train/logs/train_06_s0.mcap (t=254.05 s): agent_blocked at stuck_vehicle_2; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="mid_r1_a_c1r1 c1r1_c2r1 c2r1_c2r2 c2r2_c2r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="589 m, 4 scenarios: red_light_runner, jaywalker, stuck_vehicle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f008_agent_blocked_train_06_stuck_vehicle_2" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="499.22" />
        <param key="defix.mini.pass_progress_m" value="543.63" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_2" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="351.75" />
        <param key="defix.mini.spot_y" value="412.1" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_06_s0.mcap" />
        <param key="defix.mini.source_time_s" value="254.05" />
        <param key="defix.mini.group" value="f008_agent_blocked_train_06_stuck_vehicle_2" />
    </vehicle>
    <vehicle id="red_light_runner_0" type="runner_car" depart="0" departPos="101.5" departLane="1">
        <route edges="c1r2_c1r1 c1r1_c1r0" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c1r1" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <person id="jaywalker_1" type="jaywalker_ped" depart="0" departPos="149.0">
        <walk edges="c1r1_c2r1 c2r1_c1r1" arrivalPos="2.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c1r1_c2r1" />
        <param key="defix.cross_pos_m" value="151.0" />
    </person>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c2r2_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_3" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c2r2_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
</routes>
