<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_2/eval_train/logs/train_45_s0.mcap (t=49.5 s): collision_vehicle at red_light_runner_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r2_c0r1 c0r1_mid_r1_a mid_r1_a_c1r1 c1r1_c2r1 c2r1_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="847 m, 1 scenarios: red_light_runner" />
        <param key="defix.route_id" value="mini_f038_collision_vehicle_train_45_red_light_runner_0" />
        <param key="defix.mini.failure" value="collision_vehicle" />
        <param key="defix.mini.spot_progress_m" value="340.62" />
        <param key="defix.mini.pass_progress_m" value="355.62" />
        <param key="defix.mini.scenario_kind" value="red_light_runner" />
        <param key="defix.mini.actor" value="red_light_runner_0" />
        <param key="defix.mini.start_min_m" value="55" />
        <param key="defix.mini.start_max_m" value="65" />
        <param key="defix.mini.start_speed_mps" value="7" />
        <param key="defix.mini.max_steps" value="343" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="172.2" />
        <param key="defix.mini.spot_y" value="168.25" />
        <param key="defix.mini.source_log" value="iter_2/eval_train/logs/train_45_s0.mcap" />
        <param key="defix.mini.source_time_s" value="49.5" />
        <param key="defix.mini.group" value="f038_collision_vehicle_train_45_red_light_runner_0" />
    </vehicle>
    <vehicle id="red_light_runner_0" type="runner_car" depart="0" departPos="101.5" departLane="1">
        <route edges="c1r2_c1r1 c1r1_c1r0" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c1r1" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="40.550" />
    <param key="defix.surroundings.ego_x" value="109.824" />
    <param key="defix.surroundings.ego_y" value="168.251" />
    <param key="defix.surroundings.ego_progress_m" value="278.243" />
    <param key="defix.signal.c0r2" value="0 3 21.450 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 21.450 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 21.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 21.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 21.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 21.450 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 21.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 21.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 21.450 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 21.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 21.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 21.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 21.450 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 21.450 rrrrggGGr" />
    <vehicle id="bg_v8" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="160.499" departSpeed="0.000">
        <route edges="c1r2_c1r1 c1r1_c1r0 c1r0_c2r0 c2r0_c3r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r2_c1r1_2" />
        <param key="defix.pose" value="178.250 180.501 -1.5708" />
    </vehicle>
</routes>
