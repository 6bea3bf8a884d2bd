<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_00_s0.mcap (t=373.3 s): agent_blocked at stuck_vehicle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r2_c1r2 c1r2_c2r2 c2r2_mid_r2_b mid_r2_b_c3r2 c3r2_c3r1 c3r1_c4r1 c4r1_c4r2 c4r2_c3r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="1189 m, 2 scenarios: red_light_runner, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f002_agent_blocked_train_00_stuck_vehicle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="708.85" />
        <param key="defix.mini.pass_progress_m" value="735.42" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_1" />
        <param key="defix.mini.start_min_m" value="3.33" />
        <param key="defix.mini.start_max_m" value="10.33" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="545.93" />
        <param key="defix.mini.spot_y" value="168.15" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_00_s0.mcap" />
        <param key="defix.mini.source_time_s" value="373.3" />
        <param key="defix.mini.group" value="f002_agent_blocked_train_00_stuck_vehicle_1" />
    </vehicle>
    <vehicle id="red_light_runner_0" type="runner_car" depart="0" departPos="101.5" departLane="1">
        <route edges="c1r1_c1r2 c1r2_c1r3" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c1r2" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="20.0" departLane="1">
        <route edges="c3r1_c4r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="190.050" />
    <param key="defix.surroundings.ego_x" value="537.235" />
    <param key="defix.surroundings.ego_y" value="168.422" />
    <param key="defix.surroundings.ego_progress_m" value="700.129" />
    <param key="defix.signal.c0r2" value="0 0 6.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 6.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 6.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 1 3.400 gGGgrrrrgGGgrrrrrrrr" />
    <param key="defix.signal.c1r3" value="0 0 6.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 6.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 6.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 6.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 6.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 6.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 6.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 6.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 6.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 6.950 gGGgrrrrG" />
    <vehicle id="bg_v88" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="34.130" departSpeed="9.347">
        <route edges="c3r1_c3r0 c3r0_c2r0 c2r0_c1r0 c1r0_c1r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r1_c3r0_1" />
        <param key="defix.pose" value="528.250 130.870 -1.5708" />
    </vehicle>
    <vehicle id="bg_v91" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="86.776" departSpeed="9.158">
        <route edges="c4r1_c3r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r1_c3r1_1" />
        <param key="defix.pose" value="604.224 171.750 -3.1416" />
    </vehicle>
    <person id="bg_p17" type="DEFAULT_PEDTYPE" depart="0" departPos="51.164">
        <walk edges="c3r1_c2r1 c2r1_c2r2" arrivalPos="80.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.222" />
        <param key="defix.pose" value="471.336 175.100 -3.1416" />
    </person>
</routes>
