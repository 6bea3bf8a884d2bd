<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_1/eval_train/logs/train_43_s0.mcap (t=193.0 s): agent_blocked at static_obstacle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c3r3_c2r3 c2r3_c2r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="319 m, 2 scenarios: static_obstacle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f024_agent_blocked_train_43_static_obstacle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="71.93" />
        <param key="defix.mini.pass_progress_m" value="95" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_0" />
        <param key="defix.mini.start_min_m" value="4.23" />
        <param key="defix.mini.start_max_m" value="11.23" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="450.57" />
        <param key="defix.mini.spot_y" value="521.75" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_43_s0.mcap" />
        <param key="defix.mini.source_time_s" value="193" />
        <param key="defix.mini.group" value="f024_agent_blocked_train_43_static_obstacle_0" />
    </vehicle>
    <vehicle id="static_obstacle_0" type="obstacle_box" depart="0" departPos="80.0" departLane="1">
        <route edges="c3r3_c2r3" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="140.0" departLane="1">
        <route edges="c3r3_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="11.050" />
    <param key="defix.surroundings.ego_x" value="459.034" />
    <param key="defix.surroundings.ego_y" value="521.750" />
    <param key="defix.surroundings.ego_progress_m" value="63.466" />
    <param key="defix.signal.c0r2" value="0 0 5.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 5.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 5.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 5.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 5.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 5.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 5.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 5.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 5.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 5.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 5.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 5.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 5.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 5.950 gGGgrrrrG" />
    <person id="bg_p23" type="DEFAULT_PEDTYPE" depart="0" departPos="111.376">
        <walk edges="c3r3_c2r3 c2r3_c2r2 c1r2_c2r2 c1r2_c1r1" arrivalPos="80.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.299" />
        <param key="defix.pose" value="411.124 525.100 -3.1416" />
    </person>
    <person id="bg_p9" type="DEFAULT_PEDTYPE" depart="0" departPos="81.849">
        <walk edges="c2r3_c3r3 mid_c3_c_c3r3 mid_c3_c_c3r4 c3r4_c4r4" arrivalPos="75.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.120" />
        <param key="defix.pose" value="439.349 514.900 0.0000" />
    </person>
</routes>
