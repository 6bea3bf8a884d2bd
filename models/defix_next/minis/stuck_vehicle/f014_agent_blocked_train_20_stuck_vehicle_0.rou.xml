<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_20_s0.mcap (t=194.35 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c3r1_c4r1 c4r1_c4r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="321 m, 1 scenarios: stuck_vehicle" />
        <param key="defix.route_id" value="mini_f014_agent_blocked_train_20_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="53.82" />
        <param key="defix.mini.pass_progress_m" value="80" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3.72" />
        <param key="defix.mini.start_max_m" value="10.72" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="591.32" />
        <param key="defix.mini.spot_y" value="168.25" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_20_s0.mcap" />
        <param key="defix.mini.source_time_s" value="194.35" />
        <param key="defix.mini.group" value="f014_agent_blocked_train_20_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c3r1_c4r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="12.050" />
    <param key="defix.surroundings.ego_x" value="583.896" />
    <param key="defix.surroundings.ego_y" value="168.250" />
    <param key="defix.surroundings.ego_progress_m" value="46.396" />
    <param key="defix.signal.c0r2" value="0 0 4.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 4.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 4.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 4.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 4.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 4.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 4.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 4.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 4.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 4.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 4.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 4.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 4.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 4.950 gGGgrrrrG" />
    <vehicle id="bg_v3" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="23.331" departSpeed="9.638">
        <route edges="c3r1_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c1r2 c1r2_c1r3 c1r3_c2r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r1_c3r2_1" />
        <param key="defix.pose" value="531.750 198.331 1.5708" />
    </vehicle>
    <vehicle id="bg_v50" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="151.080" departSpeed="8.910">
        <route edges="c3r2_c3r1 c3r1_c4r1 c4r1_c4r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r2_c3r1_1" />
        <param key="defix.pose" value="528.250 189.920 -1.5708" />
    </vehicle>
    <vehicle id="bg_v6" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="20.501" departSpeed="8.370">
        <route edges="c3r1_c3r0 c3r0_c4r0 c4r0_c4r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r1_c3r0_1" />
        <param key="defix.pose" value="528.250 144.499 -1.5708" />
    </vehicle>
</routes>
