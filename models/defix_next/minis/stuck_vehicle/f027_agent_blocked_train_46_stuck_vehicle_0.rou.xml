<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_46_s0.mcap (t=258.0 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r3_c0r2 c0r2_c1r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="321 m, 1 scenarios: stuck_vehicle" />
        <param key="defix.route_id" value="mini_f027_agent_blocked_train_46_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="68.02" />
        <param key="defix.mini.pass_progress_m" value="95" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="-1.75" />
        <param key="defix.mini.spot_y" value="444.48" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_46_s0.mcap" />
        <param key="defix.mini.source_time_s" value="258" />
        <param key="defix.mini.group" value="f027_agent_blocked_train_46_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c0r3_c0r2" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="10.050" />
    <param key="defix.surroundings.ego_x" value="-1.750" />
    <param key="defix.surroundings.ego_y" value="451.868" />
    <param key="defix.surroundings.ego_progress_m" value="60.632" />
    <param key="defix.signal.c0r2" value="0 0 6.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 6.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 6.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 6.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 6.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 6.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 6.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 6.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 6.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 6.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 6.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 6.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 6.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 6.950 gGGgrrrrG" />
    <person id="bg_p1" type="DEFAULT_PEDTYPE" depart="0" departPos="6.665">
        <walk edges="c0r3_c1r3 c1r3_c1r2" arrivalPos="75.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.092" />
        <param key="defix.pose" value="14.165 514.900 0.0000" />
    </person>
    <person id="bg_p18" type="DEFAULT_PEDTYPE" depart="0" departPos="22.126">
        <walk edges="c0r3_c0r2 c0r2_c0r1" arrivalPos="80.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.526" />
        <param key="defix.pose" value="-4.460 490.374 -1.5708" />
    </person>
</routes>
