<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_30_s0.mcap (t=235.35 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c2r2_c2r3 c2r3_c3r3 c3r3_c4r3 c4r3_mid_r3_d" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="580 m, 1 scenarios: stuck_vehicle" />
        <param key="defix.route_id" value="mini_f016_agent_blocked_train_30_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="364.13" />
        <param key="defix.mini.pass_progress_m" value="390.27" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3.75" />
        <param key="defix.mini.start_max_m" value="10.75" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="561.35" />
        <param key="defix.mini.spot_y" value="518.25" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_30_s0.mcap" />
        <param key="defix.mini.source_time_s" value="235.35" />
        <param key="defix.mini.group" value="f016_agent_blocked_train_30_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="35.0" departLane="1">
        <route edges="c3r3_c4r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="53.550" />
    <param key="defix.surroundings.ego_x" value="554.013" />
    <param key="defix.surroundings.ego_y" value="518.250" />
    <param key="defix.surroundings.ego_progress_m" value="356.785" />
    <param key="defix.signal.c0r2" value="0 3 8.450 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 8.450 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 8.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 8.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 8.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 8.450 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 8.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 8.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 8.450 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 8.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 8.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 8.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 8.450 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 8.450 rrrrggGGr" />
    <vehicle id="bg_v59" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="5.823" departSpeed="8.972">
        <route edges="c3r3_c2r3 c2r3_c1r3 c1r3_c0r3 c0r3_c0r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r3_c2r3_1" />
        <param key="defix.pose" value="519.177 521.750 -3.1416" />
    </vehicle>
    <vehicle id="bg_v66" type="DEFAULT_VEHTYPE" depart="0" departLane="best" departPos="0" departSpeed="2.235">
        <route edges="mid_c3_c_c3r3 c3r3_c3r2 c3r2_c3r1 c3r1_c3r0 c3r0_c4r0 c4r0_c4r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value=":c3r3_1_0" />
        <param key="defix.lane_pos_m" value="2.128" />
        <param key="defix.pose" value="528.250 527.872 -1.5708" />
    </vehicle>
    <person id="bg_p14" type="DEFAULT_PEDTYPE" depart="0" departPos="41.610">
        <walk edges="c3r3_c3r2 c3r2_mid_r2_b c2r2_mid_r2_b c2r1_c2r2 c1r1_c2r1 c1r1_c1r0" arrivalPos="78.000" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.394" />
        <param key="defix.pose" value="525.540 470.890 -1.5708" />
    </person>
    <person id="bg_p27" type="DEFAULT_PEDTYPE" depart="0" departPos="41.775">
        <walk edges="c3r3_mid_c3_c c4r3_c3r3 mid_r3_d_c4r3 c5r3_mid_r3_d c5r2_c5r3 c5r1_c5r2 c5r0_c5r1" arrivalPos="78.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.160" />
        <param key="defix.pose" value="533.820 569.275 -1.5708" />
    </person>
    <person id="bg_p9" type="DEFAULT_PEDTYPE" depart="0" departPos="142.480">
        <walk edges="c2r3_c3r3 mid_c3_c_c3r3 mid_c3_c_c3r4 c3r4_c4r4" arrivalPos="75.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.232" />
        <param key="defix.pose" value="499.980 514.900 0.0000" />
    </person>
</routes>
