<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_3/eval_train/logs/train_27_s0.mcap (t=22.85 s): collision_pedestrian at jaywalker_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c4r0_c3r0 c3r0_c3r1 c3r1_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c2r1 c2r1_c3r1" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1021 m, 4 scenarios: jaywalker, leading_brake, stuck_vehicle, jaywalker" />
        <param key="defix.route_id" value="mini_f017_collision_pedestrian_train_27_jaywalker_0" />
        <param key="defix.mini.failure" value="collision_pedestrian" />
        <param key="defix.mini.spot_progress_m" value="158.41" />
        <param key="defix.mini.pass_progress_m" value="173.41" />
        <param key="defix.mini.scenario_kind" value="jaywalker" />
        <param key="defix.mini.actor" value="jaywalker_0" />
        <param key="defix.mini.start_min_m" value="35" />
        <param key="defix.mini.start_max_m" value="45" />
        <param key="defix.mini.start_speed_mps" value="7" />
        <param key="defix.mini.max_steps" value="258" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="532.21" />
        <param key="defix.mini.spot_y" value="5.74" />
        <param key="defix.mini.source_log" value="iter_3/eval_train/logs/train_27_s0.mcap" />
        <param key="defix.mini.source_time_s" value="22.85" />
        <param key="defix.mini.group" value="f017_collision_pedestrian_train_27_jaywalker_0" />
    </vehicle>
    <person id="jaywalker_0" type="jaywalker_ped" depart="0" departPos="2.0">
        <walk edges="c3r0_c3r1 c3r1_c3r0" arrivalPos="153.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="c3r0_c3r1" />
        <param key="defix.cross_pos_m" value="0.0" />
    </person>
    <vehicle id="leading_brake_1" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c3r1_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c2r1" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="35.0" departLane="1">
        <route edges="c3r2_mid_r2_b" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <person id="jaywalker_3" type="jaywalker_ped" depart="0" departPos="2.0">
        <walk edges="mid_r2_b_c2r2 c2r2_mid_r2_b" arrivalPos="79.0" />
        <param key="defix.kind" value="jaywalker" />
        <param key="defix.cross_edge" value="mid_r2_b_c2r2" />
        <param key="defix.cross_pos_m" value="0.0" />
    </person>
    <param key="defix.surroundings.time_s" value="16.550" />
    <param key="defix.surroundings.ego_x" value="573.540" />
    <param key="defix.surroundings.ego_y" value="1.750" />
    <param key="defix.surroundings.ego_progress_m" value="114.960" />
    <param key="defix.signal.c0r2" value="0 0 0.450 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 0.450 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 0.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 0.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 0.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 0.450 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 0.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 0.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 0.450 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 0.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 0.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 0.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 0.450 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 0.450 gGGgrrrrG" />
    <vehicle id="bg_v6" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="151.103" departSpeed="5.815">
        <route edges="c3r1_c3r0 c3r0_c4r0 c4r0_c4r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r1_c3r0_1" />
        <param key="defix.pose" value="528.250 13.897 -1.5708" />
    </vehicle>
    <person id="bg_p16" type="DEFAULT_PEDTYPE" depart="0" departPos="6.734">
        <walk edges="c3r0_c3r1 c4r1_c3r1 c4r1_c4r2" arrivalPos="80.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.153" />
        <param key="defix.pose" value="535.100 14.234 1.5708" />
    </person>
    <person id="bg_p17" type="DEFAULT_PEDTYPE" depart="0" departPos="53.878">
        <walk edges="c3r0_c3r1 c3r1_c2r1 c2r1_c2r2" arrivalPos="80.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.390" />
        <param key="defix.pose" value="535.100 61.378 1.5708" />
    </person>
</routes>
