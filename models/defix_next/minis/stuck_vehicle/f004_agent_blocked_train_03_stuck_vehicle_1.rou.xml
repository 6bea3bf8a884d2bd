<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_03_s0.mcap (t=257.5 s): agent_blocked at stuck_vehicle_1; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c4r3_c4r2 c4r2_c3r2 c3r2_c3r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="461 m, 3 scenarios: leading_brake, stuck_vehicle, static_obstacle" />
        <param key="defix.route_id" value="mini_f004_agent_blocked_train_03_stuck_vehicle_1" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="104.32" />
        <param key="defix.mini.pass_progress_m" value="140" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_1" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="red_light" />
        <param key="defix.mini.stop_line_progress_m" value="151.5" />
        <param key="defix.mini.spot_x" value="694.75" />
        <param key="defix.mini.spot_y" value="408.68" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_03_s0.mcap" />
        <param key="defix.mini.source_time_s" value="257.5" />
        <param key="defix.mini.group" value="f004_agent_blocked_train_03_stuck_vehicle_1" />
    </vehicle>
    <vehicle id="leading_brake_0" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c4r3_c4r2 c4r2_c3r2 c3r2_c3r3" />
        <param key="defix.kind" value="leading_brake" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="125.0" departLane="1">
        <route edges="c4r3_c4r2" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="static_obstacle_2" type="obstacle_box" depart="0" departPos="20.0" departLane="1">
        <route edges="c4r2_c3r2" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="14.050" />
    <param key="defix.surroundings.ego_x" value="694.750" />
    <param key="defix.surroundings.ego_y" value="415.902" />
    <param key="defix.surroundings.ego_progress_m" value="97.098" />
    <param key="defix.signal.c0r2" value="0 0 2.950 GgrrgGrGr" />
    <param key="defix.signal.c1r0" value="0 0 2.950 rrgGGgGrr" />
    <param key="defix.signal.c1r1" value="0 0 2.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r2" value="0 0 2.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c1r3" value="0 0 2.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c1r4" value="0 0 2.950 GgrrgGrGr" />
    <param key="defix.signal.c2r2" value="0 0 2.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c3r2" value="0 0 2.950 rrrgGGgrrrgGGgGrGr" />
    <param key="defix.signal.c4r0" value="0 0 2.950 rrgGGgGrr" />
    <param key="defix.signal.c4r1" value="0 0 2.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r2" value="0 0 2.950 gGGgrrrrgGGgrrrrrGrG" />
    <param key="defix.signal.c4r3" value="0 0 2.950 gGGgrrrgGGgrrrrGrG" />
    <param key="defix.signal.c4r4" value="0 0 2.950 GgrrgGrGr" />
    <param key="defix.signal.c5r2" value="0 0 2.950 gGGgrrrrG" />
    <vehicle id="bg_v13" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="150.499" departSpeed="0.000">
        <route edges="c3r2_c4r2 c4r2_c4r1 c4r1_c4r0 c4r0_c3r0 c3r0_c3r1 c3r1_c4r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r2_c4r2_1" />
        <param key="defix.pose" value="684.999 344.750 0.0000" />
    </vehicle>
    <vehicle id="bg_v28" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="150.499" departSpeed="0.000">
        <route edges="c3r2_c4r2 c4r2_c4r3 c4r3_c3r3 c3r3_c3r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r2_c4r2_2" />
        <param key="defix.pose" value="684.999 348.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v32" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="142.998" departSpeed="0.000">
        <route edges="c3r2_c4r2 c4r2_c4r3 c4r3_c3r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r2_c4r2_2" />
        <param key="defix.pose" value="677.498 348.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v39" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="1.691" departSpeed="7.239">
        <route edges="c4r2_c3r2 c3r2_mid_r2_b" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r2_c3r2_2" />
        <param key="defix.pose" value="689.298 351.515 -3.2357" />
    </vehicle>
    <vehicle id="bg_v52" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="160.499" departSpeed="0.000">
        <route edges="c5r2_c4r2 c4r2_c3r2 c3r2_mid_r2_b mid_r2_b_c2r2 c2r2_c1r2 c1r2_c1r1 c1r1_c1r0 c1r0_c0r0 c0r0_c0r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c5r2_c4r2_2" />
        <param key="defix.pose" value="715.001 351.750 -3.1416" />
    </vehicle>
    <vehicle id="bg_v6" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="142.998" departSpeed="0.000">
        <route edges="c3r2_c4r2 c4r2_c4r1 c4r1_c4r0 c4r0_c3r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r2_c4r2_1" />
        <param key="defix.pose" value="677.498 344.750 0.0000" />
    </vehicle>
</routes>
