<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_36_s0.mcap (t=361.95 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c5r1_c5r0 c5r0_c4r0 c4r0_c4r1 c4r1_c5r1 c5r1_c5r2 c5r2_c4r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1003 m, 1 scenarios: stuck_vehicle" />
        <param key="defix.route_id" value="mini_f020_agent_blocked_train_36_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="540.85" />
        <param key="defix.mini.pass_progress_m" value="565.63" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="5.13" />
        <param key="defix.mini.start_max_m" value="12.13" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="751.73" />
        <param key="defix.mini.spot_y" value="168.24" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_36_s0.mcap" />
        <param key="defix.mini.source_time_s" value="361.95" />
        <param key="defix.mini.group" value="f020_agent_blocked_train_36_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="50.0" departLane="1">
        <route edges="c4r1_c5r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="179.550" />
    <param key="defix.surroundings.ego_x" value="742.075" />
    <param key="defix.surroundings.ego_y" value="168.423" />
    <param key="defix.surroundings.ego_progress_m" value="531.202" />
    <param key="defix.signal.c0r2" value="0 0 17.450 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 17.450 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 17.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 17.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 17.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 17.450 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 17.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 17.450 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 17.450 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 17.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 17.450 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 17.450 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 17.450 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 17.450 gGGgrrrrG" />
    <vehicle id="bg_v125" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="136.429" departSpeed="11.604">
        <route edges="c4r0_c4r1 c4r1_c4r2 c4r2_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c1r2 c1r2_c1r3 c1r3_c1r4 c1r4_c0r4 c0r4_mid_c0_e mid_c0_e_c0r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r0_c4r1_2" />
        <param key="defix.pose" value="701.750 140.929 1.5708" />
    </vehicle>
    <vehicle id="bg_v22" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="62.740" departSpeed="8.168">
        <route edges="c4r1_c5r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r1_c5r1_1" />
        <param key="defix.pose" value="771.740 168.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v83" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="50.470" departSpeed="14.312">
        <route edges="c4r1_c4r2 c4r2_c5r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r1_c4r2_1" />
        <param key="defix.pose" value="705.250 224.970 1.5708" />
    </vehicle>
    <vehicle id="bg_v97" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="159.999" departSpeed="0.000">
        <route edges="c5r1_c4r1 c4r1_c3r1 c3r1_c2r1 c2r1_c2r0 c2r0_c3r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c5r1_c4r1_1" />
        <param key="defix.pose" value="715.001 171.750 -3.1416" />
    </vehicle>
</routes>
