<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_1/eval_train/logs/train_44_s0.mcap (t=244.3 s): agent_blocked at static_obstacle_1; edit freely (docs/scenarios.md) -->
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
        <param key="defix.route_id" value="mini_f025_agent_blocked_train_44_static_obstacle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="404.96" />
        <param key="defix.mini.pass_progress_m" value="429.84" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_1" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="531.75" />
        <param key="defix.mini.spot_y" value="62.62" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_44_s0.mcap" />
        <param key="defix.mini.source_time_s" value="244.3" />
        <param key="defix.mini.group" value="f025_agent_blocked_train_44_static_obstacle_1" />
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
    <param key="defix.surroundings.time_s" value="62.550" />
    <param key="defix.surroundings.ego_x" value="531.731" />
    <param key="defix.surroundings.ego_y" value="55.940" />
    <param key="defix.surroundings.ego_progress_m" value="398.279" />
    <param key="defix.signal.c0r2" value="0 4 4.450 rrggrrrrr" />
    <param key="defix.signal.c1r0" value="0 4 4.450 ggrrrrrrr" />
    <param key="defix.signal.c1r1" value="0 4 4.450 rrrrgGgrrrrgGgrrrr" />
    <param key="defix.signal.c1r2" value="0 4 4.450 rrrrgGGgrrrrgGGgrrrr" />
    <param key="defix.signal.c1r3" value="0 4 4.450 rrrrgGgrrrrgGgrrrr" />
    <param key="defix.signal.c1r4" value="0 4 4.450 rrggrrrrr" />
    <param key="defix.signal.c2r2" value="0 4 4.450 gGgrrrrgGgrrrrrrrr" />
    <param key="defix.signal.c3r2" value="0 4 4.450 gGgrrrrgGgrrrrrrrr" />
    <param key="defix.signal.c4r0" value="0 4 4.450 ggrrrrrrr" />
    <param key="defix.signal.c4r1" value="0 4 4.450 rrrrgGgrrrrgGgrrrr" />
    <param key="defix.signal.c4r2" value="0 4 4.450 rrrrgGGgrrrrgGGgrrrr" />
    <param key="defix.signal.c4r3" value="0 4 4.450 rrrrgGgrrrrgGgrrrr" />
    <param key="defix.signal.c4r4" value="0 4 4.450 rrggrrrrr" />
    <param key="defix.signal.c5r2" value="0 4 4.450 rrrrggrrr" />
    <person id="bg_p16" type="DEFAULT_PEDTYPE" depart="0" departPos="72.427">
        <walk edges="c3r0_c3r1 c4r1_c3r1 c4r1_c4r2" arrivalPos="80.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.264" />
        <param key="defix.pose" value="535.100 79.927 1.5708" />
    </person>
    <person id="bg_p17" type="DEFAULT_PEDTYPE" depart="0" departPos="112.344">
        <walk edges="c3r0_c3r1 c3r1_c2r1 c2r1_c2r2" arrivalPos="80.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.335" />
        <param key="defix.pose" value="535.100 119.844 1.5708" />
    </person>
</routes>
