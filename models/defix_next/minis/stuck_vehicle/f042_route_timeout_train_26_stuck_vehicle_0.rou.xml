<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_26_s0.mcap (t=273.1 s): route_timeout at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r3_c1r3 c1r3_c2r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="325 m, 4 scenarios: stuck_vehicle, red_light_runner, static_obstacle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f042_route_timeout_train_26_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="route_timeout" />
        <param key="defix.mini.spot_progress_m" value="67.88" />
        <param key="defix.mini.pass_progress_m" value="95" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="75.38" />
        <param key="defix.mini.spot_y" value="518.25" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_26_s0.mcap" />
        <param key="defix.mini.source_time_s" value="273.1" />
        <param key="defix.mini.group" value="f042_route_timeout_train_26_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c0r3_c1r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="red_light_runner_1" type="runner_car" depart="0" departPos="91.5" departLane="1">
        <route edges="c1r2_c1r3 c1r3_c1r4" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c1r3" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <vehicle id="static_obstacle_2" type="obstacle_box" depart="0" departPos="35.0" departLane="1">
        <route edges="c1r3_c2r3" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="stuck_vehicle_3" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c1r3_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="13.050" />
    <param key="defix.surroundings.ego_x" value="68.744" />
    <param key="defix.surroundings.ego_y" value="518.250" />
    <param key="defix.surroundings.ego_progress_m" value="61.244" />
    <param key="defix.signal.c0r2" value="0 0 3.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 3.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 3.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 3.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 3.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 3.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 3.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 3.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 3.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 3.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 3.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 3.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 3.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 3.950 gGGgrrrrG" />
    <person id="bg_p1" type="DEFAULT_PEDTYPE" depart="0" departPos="19.379">
        <walk edges="c0r3_c1r3 c1r3_c1r2" arrivalPos="75.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.386" />
        <param key="defix.pose" value="26.879 514.900 0.0000" />
    </person>
    <person id="bg_p18" type="DEFAULT_PEDTYPE" depart="0" departPos="19.040">
        <walk edges="c0r3_c0r2 c0r2_c0r1" arrivalPos="80.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.187" />
        <param key="defix.pose" value="-4.460 493.460 -1.5708" />
    </person>
</routes>
