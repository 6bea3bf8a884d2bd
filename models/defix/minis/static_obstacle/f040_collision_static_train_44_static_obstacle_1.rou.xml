<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.pipeline.mine from iter_1/eval_train/logs/train_44_s0.mcap (t=60.1 s): collision_static at static_obstacle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c2r1_c2r0 c2r0_c3r0 c3r0_c3r1 c3r1_c3r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="667 m, 4 scenarios: jaywalker, static_obstacle, stuck_vehicle, leading_brake" />
        <param key="defix.route_id" value="mini_f040_collision_static_train_44_static_obstacle_1" />
        <param key="defix.mini.failure" value="collision_static" />
        <param key="defix.mini.spot_progress_m" value="410.53" />
        <param key="defix.mini.pass_progress_m" value="429.84" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_1" />
        <param key="defix.mini.start_min_m" value="8" />
        <param key="defix.mini.start_max_m" value="15" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="531.76" />
        <param key="defix.mini.spot_y" value="68.19" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_44_s0.mcap" />
        <param key="defix.mini.source_time_s" value="60.1" />
        <param key="defix.mini.group" value="f040_collision_static_train_44_static_obstacle_1" />
    </vehicle>
    <person id="jaywalker_0" type="jaywalker_ped" depart="0" departPos="2.0">
        <walk edges="c2r0_c3r0 c3r0_c2r0" arrivalPos="163.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c2r0_c3r0" />
        <param key="defix.cross_pos_m" value="0.0" />
    </person>
    <vehicle id="static_obstacle_1" type="obstacle_box" depart="0" departPos="65.0" departLane="1">
        <route edges="c3r0_c3r1" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c3r0_c3r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="leading_brake_3" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c3r1_c3r2" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
</routes>
