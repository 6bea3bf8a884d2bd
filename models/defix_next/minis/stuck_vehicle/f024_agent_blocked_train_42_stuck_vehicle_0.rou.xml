<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_42_s0.mcap (t=453.95 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c1r3_c0r3 c0r3_c0r2 c0r2_c0r1 c0r1_mid_r1_a mid_r1_a_c1r1 c1r1_c2r1 c2r1_c2r2 c2r2_c1r2 c1r2_c1r1 c1r1_mid_r1_a" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1456 m, 4 scenarios: stuck_vehicle, stuck_vehicle, stuck_vehicle, leading_brake" />
        <param key="defix.route_id" value="mini_f024_agent_blocked_train_42_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="53.37" />
        <param key="defix.mini.pass_progress_m" value="80" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3.27" />
        <param key="defix.mini.start_max_m" value="10.27" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="115.13" />
        <param key="defix.mini.spot_y" value="521.75" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_42_s0.mcap" />
        <param key="defix.mini.source_time_s" value="453.95" />
        <param key="defix.mini.group" value="f024_agent_blocked_train_42_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c1r3_c0r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c1r3_c0r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c0r2_c0r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="leading_brake_3" type="adversary_car" depart="0" departPos="95.0" departLane="1">
        <route edges="c1r2_c1r1 c1r1_mid_r1_a" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="8.050" />
    <param key="defix.surroundings.ego_x" value="122.598" />
    <param key="defix.surroundings.ego_y" value="521.750" />
    <param key="defix.surroundings.ego_progress_m" value="45.902" />
    <param key="defix.signal.c0r2" value="0 0 8.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 8.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 8.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 8.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 8.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 8.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 8.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 8.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 8.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 8.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 8.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 8.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 8.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 8.950 gGGgrrrrG" />
    <vehicle id="bg_v36" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="159.999" departSpeed="0.000">
        <route edges="c0r3_c1r3 c1r3_c1r4 c1r4_c2r4 c2r4_c3r4 c3r4_c4r4" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c0r3_c1r3_1" />
        <param key="defix.pose" value="164.999 518.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v47" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="37.633" departSpeed="15.308">
        <route edges="c1r3_c1r2 c1r2_c1r1 c1r1_c2r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r3_c1r2_2" />
        <param key="defix.pose" value="178.250 477.867 -1.5708" />
    </vehicle>
    <person id="bg_p28" type="DEFAULT_PEDTYPE" depart="0" departPos="11.664">
        <walk edges="c1r3_c1r2 c2r2_c1r2 c2r2_c2r1 c2r1_c3r1 c3r1_c4r1 c4r1_c5r1 c5r1_c5r0" arrivalPos="78.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.308" />
        <param key="defix.pose" value="170.760 501.336 -1.5708" />
    </person>
    <person id="bg_p6" type="DEFAULT_PEDTYPE" depart="0" departPos="1.512">
        <walk edges="c1r3_c1r4 c1r2_c1r3 c1r2_c0r2" arrivalPos="80.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.419" />
        <param key="defix.pose" value="187.320 528.512 -1.5708" />
    </person>
</routes>
