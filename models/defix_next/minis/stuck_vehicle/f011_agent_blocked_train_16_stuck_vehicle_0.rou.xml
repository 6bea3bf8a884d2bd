<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_16_s0.mcap (t=275.45 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r1_c0r0 c0r0_c1r0 c1r0_c2r0 c2r0_c3r0" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="674 m, 1 scenarios: stuck_vehicle" />
        <param key="defix.route_id" value="mini_f011_agent_blocked_train_16_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="423.89" />
        <param key="defix.mini.pass_progress_m" value="449.7" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="4.1" />
        <param key="defix.mini.start_max_m" value="11.1" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="260.7" />
        <param key="defix.mini.spot_y" value="-1.75" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_16_s0.mcap" />
        <param key="defix.mini.source_time_s" value="275.45" />
        <param key="defix.mini.group" value="f011_agent_blocked_train_16_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c1r0_c2r0" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="92.550" />
    <param key="defix.surroundings.ego_x" value="251.775" />
    <param key="defix.surroundings.ego_y" value="-1.750" />
    <param key="defix.surroundings.ego_progress_m" value="414.971" />
    <param key="defix.signal.c0r2" value="0 0 14.450 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 14.450 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 14.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 14.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 14.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 14.450 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 14.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 14.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 14.450 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 14.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 14.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 14.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 14.450 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 14.450 gGGgrrrrG" />
    <vehicle id="bg_v75" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="154.999" departSpeed="0.000">
        <route edges="c1r1_c1r0 c1r0_c2r0 c2r0_c2r1 c2r1_c2r2 c2r2_c1r2 c1r2_c0r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r1_c1r0_2" />
        <param key="defix.pose" value="178.250 10.501 -1.5708" />
    </vehicle>
    <vehicle id="bg_v8" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="147.498" departSpeed="0.000">
        <route edges="c1r1_c1r0 c1r0_c2r0 c2r0_c3r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r1_c1r0_2" />
        <param key="defix.pose" value="178.250 18.002 -1.5708" />
    </vehicle>
    <person id="bg_p19" type="DEFAULT_PEDTYPE" depart="0" departPos="147.631">
        <walk edges="c2r0_c1r0 c2r0_c2r1 c2r1_c2r2 c2r2_mid_r2_b c3r2_mid_r2_b c3r3_c3r2 c4r3_c3r3 mid_r3_d_c4r3" arrivalPos="38.250" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.221" />
        <param key="defix.pose" value="194.869 3.820 0.0000" />
    </person>
</routes>
