<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_2/eval_train/logs/train_25_s0.mcap (t=156.0 s): collision_vehicle at red_light_runner_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c2r1_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c3r3 c3r3_c4r3 c4r3_mid_r3_d mid_r3_d_c5r3 c5r3_c5r4" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1017 m, 3 scenarios: oncoming_left_turn, red_light_runner, jaywalker" />
        <param key="defix.route_id" value="mini_f027_collision_vehicle_train_25_red_light_runner_1" />
        <param key="defix.mini.failure" value="collision_vehicle" />
        <param key="defix.mini.spot_progress_m" value="672.14" />
        <param key="defix.mini.pass_progress_m" value="687.14" />
        <param key="defix.mini.scenario_kind" value="red_light_runner" />
        <param key="defix.mini.actor" value="red_light_runner_1" />
        <param key="defix.mini.start_min_m" value="55" />
        <param key="defix.mini.start_max_m" value="64" />
        <param key="defix.mini.start_speed_mps" value="7" />
        <param key="defix.mini.max_steps" value="343" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="691.69" />
        <param key="defix.mini.spot_y" value="518.25" />
        <param key="defix.mini.source_log" value="iter_2/eval_train/logs/train_25_s0.mcap" />
        <param key="defix.mini.source_time_s" value="156" />
        <param key="defix.mini.group" value="f027_collision_vehicle_train_25_red_light_runner_1" />
    </vehicle>
    <vehicle id="oncoming_left_turn_0" type="adversary_car" depart="0" departPos="91.5" departLane="1">
        <route edges="c4r2_c3r2 c3r2_mid_r2_b" />
        <param key="defix.kind" value="oncoming_left_turn" />
        <param key="defix.junction" value="c3r2" />
        <param key="defix.speed_mps" value="11" />
    </vehicle>
    <vehicle id="red_light_runner_1" type="runner_car" depart="0" departPos="106.0" departLane="1">
        <route edges="c4r4_c4r3 c4r3_c4r2" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c4r3" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <person id="jaywalker_2" type="jaywalker_ped" depart="0" departPos="78.5">
        <walk edges="mid_r3_d_c5r3 c5r3_mid_r3_d" arrivalPos="2.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="mid_r3_d_c5r3" />
        <param key="defix.cross_pos_m" value="80.5" />
    </person>
    <param key="defix.surroundings.time_s" value="147.050" />
    <param key="defix.surroundings.ego_x" value="629.360" />
    <param key="defix.surroundings.ego_y" value="518.251" />
    <param key="defix.surroundings.ego_progress_m" value="609.807" />
    <param key="defix.signal.c0r2" value="0 3 4.950 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 4.950 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 4.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 4.950 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 4.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 4.950 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 4.950 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 4.950 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 4.950 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 4.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 4.950 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 4.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 4.950 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 4.950 rrrrggGGr" />
    <vehicle id="bg_v41" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="150.499" departSpeed="0.000">
        <route edges="c4r2_c4r3 c4r3_mid_r3_d" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r2_c4r3_1" />
        <param key="defix.pose" value="705.250 509.499 1.5708" />
    </vehicle>
    <vehicle id="bg_v67" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="150.499" departSpeed="0.000">
        <route edges="c4r2_c4r3 c4r3_c4r4 c4r4_c3r4" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r2_c4r3_2" />
        <param key="defix.pose" value="701.750 509.499 1.5708" />
    </vehicle>
    <vehicle id="bg_v81" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="78.114" departSpeed="7.110">
        <route edges="c3r3_c4r3 c4r3_mid_r3_d" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r3_c4r3_1" />
        <param key="defix.pose" value="613.114 518.250 0.0000" />
    </vehicle>
    <person id="bg_p27" type="DEFAULT_PEDTYPE" depart="0" departPos="125.497">
        <walk edges="c4r3_c3r3 mid_r3_d_c4r3 c5r3_mid_r3_d c5r2_c5r3 c5r1_c5r2 c5r0_c5r1" arrivalPos="78.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="0.934" />
        <param key="defix.pose" value="563.003 523.820 0.0000" />
    </person>
</routes>
