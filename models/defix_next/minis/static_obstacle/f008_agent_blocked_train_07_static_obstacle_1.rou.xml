<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_1/eval_train/logs/train_07_s0.mcap (t=469.35 s): agent_blocked at static_obstacle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c2r1_c3r1 c3r1_c3r0 c3r0_c2r0 c2r0_c2r1 c2r1_c1r1 c1r1_c1r0 c1r0_c0r0 c0r0_c0r1" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1327 m, 2 scenarios: static_obstacle, static_obstacle" />
        <param key="defix.route_id" value="mini_f008_agent_blocked_train_07_static_obstacle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="1228.64" />
        <param key="defix.mini.pass_progress_m" value="1253.67" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_1" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="4.9" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="1.72" />
        <param key="defix.mini.spot_y" value="45.47" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_07_s0.mcap" />
        <param key="defix.mini.source_time_s" value="469.35" />
        <param key="defix.mini.group" value="f008_agent_blocked_train_07_static_obstacle_1" />
    </vehicle>
    <vehicle id="static_obstacle_0" type="obstacle_box" depart="0" departPos="95.0" departLane="1">
        <route edges="c2r1_c1r1" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="static_obstacle_1" type="obstacle_box" depart="0" departPos="50.0" departLane="1">
        <route edges="c0r0_c0r1" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="287.050" />
    <param key="defix.surroundings.ego_x" value="1.571" />
    <param key="defix.surroundings.ego_y" value="38.390" />
    <param key="defix.surroundings.ego_progress_m" value="1221.559" />
    <param key="defix.signal.c0r2" value="0 1 4.950 GgrrgGrrr" />
    <param key="defix.signal.c1r0" value="0 1 4.950 rrgGGgrrr" />
    <param key="defix.signal.c1r1" value="0 1 4.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c1r2" value="0 1 4.950 gGGgrrrrgGGgrrrrrrrr" />
    <param key="defix.signal.c1r3" value="0 1 4.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c1r4" value="0 1 4.950 GgrrgGrrr" />
    <param key="defix.signal.c2r2" value="0 1 4.950 rrrgGGgrrrgGGgrrrr" />
    <param key="defix.signal.c3r2" value="0 1 4.950 rrrgGGgrrrgGGgrrrr" />
    <param key="defix.signal.c4r0" value="0 1 4.950 rrgGGgrrr" />
    <param key="defix.signal.c4r1" value="0 1 4.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c4r2" value="0 1 4.950 gGGgrrrrgGGgrrrrrrrr" />
    <param key="defix.signal.c4r3" value="0 1 4.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c4r4" value="0 1 4.950 GgrrgGrrr" />
    <param key="defix.signal.c5r2" value="0 1 4.950 gGGgrrrrr" />
    <vehicle id="bg_v122" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="18.954" departSpeed="6.552">
        <route edges="c0r0_c0r1 c0r1_c0r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c0r0_c0r1_1" />
        <param key="defix.pose" value="1.750 21.954 1.5708" />
    </vehicle>
</routes>
