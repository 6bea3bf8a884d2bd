<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_2/eval_train/logs/train_13_s0.mcap (t=151.35 s): collision_vehicle at red_light_runner_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c5r1_c4r1 c4r1_c3r1 c3r1_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c1r2 c1r2_c1r1 c1r1_c2r1 c2r1_c2r0" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1355 m, 2 scenarios: jaywalker, red_light_runner" />
        <param key="defix.route_id" value="mini_f022_collision_vehicle_train_13_red_light_runner_1" />
        <param key="defix.mini.failure" value="collision_vehicle" />
        <param key="defix.mini.spot_progress_m" value="698.16" />
        <param key="defix.mini.pass_progress_m" value="713.16" />
        <param key="defix.mini.scenario_kind" value="red_light_runner" />
        <param key="defix.mini.actor" value="red_light_runner_1" />
        <param key="defix.mini.start_min_m" value="55" />
        <param key="defix.mini.start_max_m" value="65" />
        <param key="defix.mini.start_speed_mps" value="7" />
        <param key="defix.mini.max_steps" value="343" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="351.5" />
        <param key="defix.mini.spot_y" value="355.25" />
        <param key="defix.mini.source_log" value="iter_2/eval_train/logs/train_13_s0.mcap" />
        <param key="defix.mini.source_time_s" value="151.35" />
        <param key="defix.mini.group" value="f022_collision_vehicle_train_13_red_light_runner_1" />
    </vehicle>
    <person id="jaywalker_0" type="jaywalker_ped" depart="0" departPos="2.0">
        <walk edges="mid_r2_b_c2r2 c2r2_mid_r2_b" arrivalPos="79.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="mid_r2_b_c2r2" />
        <param key="defix.cross_pos_m" value="0.0" />
    </person>
    <vehicle id="red_light_runner_1" type="runner_car" depart="0" departPos="91.0" departLane="1">
        <route edges="c2r3_c2r2 c2r2_c2r1" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c2r2" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="142.550" />
    <param key="defix.surroundings.ego_x" value="412.526" />
    <param key="defix.surroundings.ego_y" value="355.250" />
    <param key="defix.surroundings.ego_progress_m" value="637.132" />
    <param key="defix.signal.c0r2" value="0 3 9.450 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 9.450 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 9.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 9.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 9.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 9.450 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 9.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 9.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 9.450 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 9.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 9.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 9.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 9.450 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 9.450 rrrrggGGr" />
    <vehicle id="bg_v103" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="40.222" departSpeed="14.192">
        <route edges="c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c4r2 c4r2_c4r1 c4r1_c4r0 c4r0_c5r0 c5r0_c5r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r2_mid_r2_b_1" />
        <param key="defix.pose" value="394.722 344.750 0.0000" />
    </vehicle>
    <vehicle id="bg_v105" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="71.806" departSpeed="14.876">
        <route edges="c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c2r1 c2r1_c3r1 c3r1_c3r2 c3r2_c3r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r2_mid_r2_b_2" />
        <param key="defix.pose" value="453.694 351.750 -3.1416" />
    </vehicle>
    <vehicle id="bg_v84" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="150.499" departSpeed="0.000">
        <route edges="c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c4r2 c4r2_c4r3 c4r3_c4r4" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r2_c2r2_1" />
        <param key="defix.pose" value="339.499 344.750 0.0000" />
    </vehicle>
</routes>
