<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_3/eval_train/logs/train_39_s0.mcap (t=62.95 s): collision_pedestrian at jaywalker_2; edit freely (docs/scenarios.md) -->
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
        <param key="defix.route_id" value="mini_f019_collision_pedestrian_train_39_jaywalker_2" />
        <param key="defix.mini.failure" value="collision_pedestrian" />
        <param key="defix.mini.spot_progress_m" value="344.72" />
        <param key="defix.mini.pass_progress_m" value="359.72" />
        <param key="defix.mini.scenario_kind" value="jaywalker" />
        <param key="defix.mini.actor" value="jaywalker_2" />
        <param key="defix.mini.start_min_m" value="35" />
        <param key="defix.mini.start_max_m" value="45" />
        <param key="defix.mini.start_speed_mps" value="7" />
        <param key="defix.mini.max_steps" value="258" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="348.7" />
        <param key="defix.mini.spot_y" value="527.7" />
        <param key="defix.mini.source_log" value="iter_3/eval_train/logs/train_39_s0.mcap" />
        <param key="defix.mini.source_time_s" value="62.95" />
        <param key="defix.mini.group" value="f019_collision_pedestrian_train_39_jaywalker_2" />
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
    <param key="defix.surroundings.time_s" value="56.550" />
    <param key="defix.surroundings.ego_x" value="348.250" />
    <param key="defix.surroundings.ego_y" value="570.698" />
    <param key="defix.surroundings.ego_progress_m" value="301.722" />
    <param key="defix.signal.c0r2" value="0 3 5.450 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 5.450 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 5.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 5.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 5.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 5.450 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 5.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 5.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 5.450 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 5.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 5.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 5.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 5.450 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 5.450 rrrrggGGr" />
    <vehicle id="bg_v26" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="105.152" departSpeed="11.361">
        <route edges="c2r3_c2r4 c2r4_c3r4 c3r4_c4r4" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r3_c2r4_1" />
        <param key="defix.pose" value="351.750 630.152 1.5708" />
    </vehicle>
    <vehicle id="bg_v34" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="37.986" departSpeed="11.556">
        <route edges="c2r3_c2r4" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r3_c2r4_1" />
        <param key="defix.pose" value="351.750 562.986 1.5708" />
    </vehicle>
    <person id="bg_p24" type="DEFAULT_PEDTYPE" depart="0" departPos="43.088">
        <walk edges="c2r4_c2r3 c1r3_c2r3 c1r2_c1r3" arrivalPos="75.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.381" />
        <param key="defix.pose" value="344.900 649.412 -1.5708" />
    </person>
</routes>
