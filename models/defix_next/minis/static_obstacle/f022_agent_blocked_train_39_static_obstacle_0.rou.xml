<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_1/eval_train/logs/train_39_s0.mcap (t=200.05 s): agent_blocked at static_obstacle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c3r4_c2r4 c2r4_c2r3 c2r3_c2r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="499 m, 4 scenarios: static_obstacle, jaywalker, jaywalker, leading_brake" />
        <param key="defix.route_id" value="mini_f022_agent_blocked_train_39_static_obstacle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="86.57" />
        <param key="defix.mini.pass_progress_m" value="110" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_0" />
        <param key="defix.mini.start_min_m" value="3.87" />
        <param key="defix.mini.start_max_m" value="10.87" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="435.93" />
        <param key="defix.mini.spot_y" value="701.75" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_39_s0.mcap" />
        <param key="defix.mini.source_time_s" value="200.05" />
        <param key="defix.mini.group" value="f022_agent_blocked_train_39_static_obstacle_0" />
    </vehicle>
    <vehicle id="static_obstacle_0" type="obstacle_box" depart="0" departPos="95.0" departLane="1">
        <route edges="c3r4_c2r4" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <person id="jaywalker_1" type="jaywalker_ped" depart="0" departPos="2.0">
        <walk edges="c2r4_c2r3 c2r3_c2r4" arrivalPos="163.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c2r4_c2r3" />
        <param key="defix.cross_pos_m" value="0.0" />
    </person>
    <person id="jaywalker_2" type="jaywalker_ped" depart="0" departPos="163.0">
        <walk edges="c2r4_c2r3 c2r3_c2r4" arrivalPos="2.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c2r4_c2r3" />
        <param key="defix.cross_pos_m" value="165.0" />
    </person>
    <vehicle id="leading_brake_3" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c2r3_c2r2" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="18.050" />
    <param key="defix.surroundings.ego_x" value="443.996" />
    <param key="defix.surroundings.ego_y" value="701.750" />
    <param key="defix.surroundings.ego_progress_m" value="78.504" />
    <param key="defix.signal.c0r2" value="0 1 3.950 GgrrgGrrr" />
    <param key="defix.signal.c1r0" value="0 1 3.950 rrgGGgrrr" />
    <param key="defix.signal.c1r1" value="0 1 3.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c1r2" value="0 1 3.950 gGGgrrrrgGGgrrrrrrrr" />
    <param key="defix.signal.c1r3" value="0 1 3.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c1r4" value="0 1 3.950 GgrrgGrrr" />
    <param key="defix.signal.c2r2" value="0 1 3.950 rrrgGGgrrrgGGgrrrr" />
    <param key="defix.signal.c3r2" value="0 1 3.950 rrrgGGgrrrgGGgrrrr" />
    <param key="defix.signal.c4r0" value="0 1 3.950 rrgGGgrrr" />
    <param key="defix.signal.c4r1" value="0 1 3.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c4r2" value="0 1 3.950 gGGgrrrrgGGgrrrrrrrr" />
    <param key="defix.signal.c4r3" value="0 1 3.950 gGGgrrrgGGgrrrrrrr" />
    <param key="defix.signal.c4r4" value="0 1 3.950 GgrrgGrrr" />
    <param key="defix.signal.c5r2" value="0 1 3.950 gGGgrrrrr" />
    <vehicle id="bg_v17" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="109.838" departSpeed="8.966">
        <route edges="c3r4_c2r4 c2r4_c1r4" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r4_c2r4_1" />
        <param key="defix.pose" value="415.162 701.750 -3.1416" />
    </vehicle>
</routes>
