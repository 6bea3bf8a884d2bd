<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_1/eval_train/logs/train_19_s0.mcap (t=190.3 s): agent_blocked at static_obstacle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c1r2_c0r2 c0r2_c0r3 c0r3_c1r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="480 m, 4 scenarios: static_obstacle, static_obstacle, static_obstacle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f012_agent_blocked_train_19_static_obstacle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="55.66" />
        <param key="defix.mini.pass_progress_m" value="80" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="112.84" />
        <param key="defix.mini.spot_y" value="355.25" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_19_s0.mcap" />
        <param key="defix.mini.source_time_s" value="190.3" />
        <param key="defix.mini.group" value="f012_agent_blocked_train_19_static_obstacle_0" />
    </vehicle>
    <vehicle id="static_obstacle_0" type="obstacle_box" depart="0" departPos="65.0" departLane="1">
        <route edges="c1r2_c0r2" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="static_obstacle_1" type="obstacle_box" depart="0" departPos="20.0" departLane="1">
        <route edges="c0r2_c0r3" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="static_obstacle_2" type="obstacle_box" depart="0" departPos="50.0" departLane="1">
        <route edges="c0r2_c0r3" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="stuck_vehicle_3" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c0r3_c1r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="8.550" />
    <param key="defix.surroundings.ego_x" value="120.018" />
    <param key="defix.surroundings.ego_y" value="355.250" />
    <param key="defix.surroundings.ego_progress_m" value="48.482" />
    <param key="defix.signal.c0r2" value="0 0 8.450 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 8.450 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 8.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 8.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 8.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 8.450 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 8.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 8.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 8.450 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 8.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 8.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 8.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 8.450 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 8.450 gGGgrrrrG" />
    <vehicle id="bg_v41" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="160.499" departSpeed="0.000">
        <route edges="c0r2_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c4r2 c4r2_c4r3 c4r3_mid_r3_d" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c0r2_c1r2_1" />
        <param key="defix.pose" value="164.999 344.750 0.0000" />
    </vehicle>
    <person id="bg_p25" type="DEFAULT_PEDTYPE" depart="0" departPos="11.631">
        <walk edges="c1r2_c0r2 c1r2_c1r1 mid_r1_a_c1r1" arrivalPos="38.250" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.269" />
        <param key="defix.pose" value="156.869 357.320 0.0000" />
    </person>
</routes>
