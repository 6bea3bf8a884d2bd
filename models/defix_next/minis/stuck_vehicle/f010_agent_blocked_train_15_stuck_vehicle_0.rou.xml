<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_15_s0.mcap (t=342.5 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c2r0_c1r0 c1r0_c1r1 c1r1_c2r1 c2r1_c2r2 c2r2_mid_r2_b" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="728 m, 4 scenarios: stuck_vehicle, stuck_vehicle, static_obstacle, leading_brake" />
        <param key="defix.route_id" value="mini_f010_agent_blocked_train_15_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="53.05" />
        <param key="defix.mini.pass_progress_m" value="80" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="289.45" />
        <param key="defix.mini.spot_y" value="1.75" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_15_s0.mcap" />
        <param key="defix.mini.source_time_s" value="342.5" />
        <param key="defix.mini.group" value="f010_agent_blocked_train_15_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c2r0_c1r0" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c1r0_c1r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="static_obstacle_2" type="obstacle_box" depart="0" departPos="50.0" departLane="1">
        <route edges="c1r1_c2r1" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="leading_brake_3" type="adversary_car" depart="0" departPos="35.0" departLane="1">
        <route edges="c2r1_c2r2 c2r2_mid_r2_b" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="8.050" />
    <param key="defix.surroundings.ego_x" value="296.342" />
    <param key="defix.surroundings.ego_y" value="1.750" />
    <param key="defix.surroundings.ego_progress_m" value="46.158" />
    <param key="defix.signal.c0r2" value="0 0 8.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 8.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 8.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 8.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 8.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 8.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 8.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 8.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 8.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 8.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 8.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 8.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 8.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 8.950 gGGgrrrrG" />
    <vehicle id="bg_v2" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="4.420" departSpeed="8.255">
        <route edges="c2r0_c2r1 c2r1_c1r1 c1r1_c1r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c2r0_c2r1_1" />
        <param key="defix.pose" value="351.709 9.420 1.5543" />
    </vehicle>
    <person id="bg_p29" type="DEFAULT_PEDTYPE" depart="0" departPos="110.296">
        <walk edges="c1r0_c2r0 c2r0_c3r0 c3r0_c3r1 c3r1_c3r2 c4r2_c3r2" arrivalPos="75.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.232" />
        <param key="defix.pose" value="301.796 -5.100 0.0000" />
    </person>
</routes>
