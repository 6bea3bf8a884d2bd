<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_3/eval_train/logs/train_37_s0.mcap (t=142.55 s): collision_pedestrian at jaywalker_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="2">
        <route edges="c3r2_c4r2 c4r2_c4r3 c4r3_c3r3 c3r3_c2r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="659 m, 2 scenarios: oncoming_left_turn, jaywalker" />
        <param key="defix.route_id" value="mini_f018_collision_pedestrian_train_37_jaywalker_1" />
        <param key="defix.mini.failure" value="collision_pedestrian" />
        <param key="defix.mini.spot_progress_m" value="493.86" />
        <param key="defix.mini.pass_progress_m" value="508.86" />
        <param key="defix.mini.scenario_kind" value="jaywalker" />
        <param key="defix.mini.actor" value="jaywalker_1" />
        <param key="defix.mini.start_min_m" value="35" />
        <param key="defix.mini.start_max_m" value="45" />
        <param key="defix.mini.start_speed_mps" value="7" />
        <param key="defix.mini.max_steps" value="258" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="536.9" />
        <param key="defix.mini.spot_y" value="520.8" />
        <param key="defix.mini.source_log" value="iter_3/eval_train/logs/train_37_s0.mcap" />
        <param key="defix.mini.source_time_s" value="142.55" />
        <param key="defix.mini.group" value="f018_collision_pedestrian_train_37_jaywalker_1" />
    </vehicle>
    <vehicle id="oncoming_left_turn_0" type="adversary_car" depart="0" departPos="101.5" departLane="1">
        <route edges="c5r2_c4r2 c4r2_c3r2" />
        <param key="defix.kind" value="oncoming_left_turn" />
        <param key="defix.junction" value="c4r2" />
        <param key="defix.speed_mps" value="11" />
    </vehicle>
    <person id="jaywalker_1" type="jaywalker_ped" depart="0" departPos="149.0">
        <walk edges="c4r3_c3r3 c3r3_c4r3" arrivalPos="2.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c4r3_c3r3" />
        <param key="defix.cross_pos_m" value="151.0" />
    </person>
    <param key="defix.surroundings.time_s" value="136.050" />
    <param key="defix.surroundings.ego_x" value="578.170" />
    <param key="defix.surroundings.ego_y" value="521.750" />
    <param key="defix.surroundings.ego_progress_m" value="452.586" />
    <param key="defix.signal.c0r2" value="0 3 15.950 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 15.950 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 15.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 15.950 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 15.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 15.950 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 15.950 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 15.950 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 15.950 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 15.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 15.950 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 15.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 15.950 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 15.950 rrrrggGGr" />
    <vehicle id="bg_v81" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="93.977" departSpeed="8.967">
        <route edges="c3r3_c4r3 c4r3_mid_r3_d" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r3_c4r3_1" />
        <param key="defix.pose" value="628.977 518.250 0.0000" />
    </vehicle>
    <person id="bg_p27" type="DEFAULT_PEDTYPE" depart="0" departPos="136.614">
        <walk edges="c4r3_c3r3 mid_r3_d_c4r3 c5r3_mid_r3_d c5r2_c5r3 c5r1_c5r2 c5r0_c5r1" arrivalPos="78.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="0.920" />
        <param key="defix.pose" value="551.886 523.820 0.0000" />
    </person>
</routes>
