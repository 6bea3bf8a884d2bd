<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_14_s0.mcap (t=233.95 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c5r0_c5r1 c5r1_c4r1 c4r1_c4r0 c4r0_c5r0" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="672 m, 3 scenarios: stuck_vehicle, static_obstacle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f009_agent_blocked_train_14_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="359.28" />
        <param key="defix.mini.pass_progress_m" value="385.81" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3.37" />
        <param key="defix.mini.start_max_m" value="10.37" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="698.15" />
        <param key="defix.mini.spot_y" value="154.53" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_14_s0.mcap" />
        <param key="defix.mini.source_time_s" value="233.95" />
        <param key="defix.mini.group" value="f009_agent_blocked_train_14_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="20.0" departLane="2">
        <route edges="c4r1_c4r0" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="static_obstacle_1" type="obstacle_box" depart="0" departPos="80.0" departLane="2">
        <route edges="c4r1_c4r0" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="stuck_vehicle_2" type="adversary_car" depart="0" departPos="125.0" departLane="2">
        <route edges="c4r1_c4r0" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="51.550" />
    <param key="defix.surroundings.ego_x" value="698.076" />
    <param key="defix.surroundings.ego_y" value="162.084" />
    <param key="defix.surroundings.ego_progress_m" value="351.750" />
    <param key="defix.signal.c0r2" value="0 3 10.450 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 10.450 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 10.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 10.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 10.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 10.450 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 10.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 10.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 10.450 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 10.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 10.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 10.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 10.450 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 10.450 rrrrggGGr" />
    <vehicle id="bg_v10" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="154.999" departSpeed="0.000">
        <route edges="c4r0_c4r1 c4r1_c4r2 c4r2_c4r3 c4r3_c4r4 c4r4_c5r4 c5r4_c5r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r0_c4r1_1" />
        <param key="defix.pose" value="705.250 159.499 1.5708" />
    </vehicle>
    <vehicle id="bg_v13" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="159.573" departSpeed="2.886">
        <route edges="c4r2_c4r1 c4r1_c4r0 c4r0_c3r0 c3r0_c3r1 c3r1_c4r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r2_c4r1_1" />
        <param key="defix.pose" value="694.750 181.427 -1.5708" />
    </vehicle>
    <vehicle id="bg_v42" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="154.999" departSpeed="0.000">
        <route edges="c4r0_c4r1 c4r1_c3r1" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r0_c4r1_2" />
        <param key="defix.pose" value="701.750 159.499 1.5708" />
    </vehicle>
    <vehicle id="bg_v6" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="143.784" departSpeed="8.120">
        <route edges="c4r2_c4r1 c4r1_c4r0 c4r0_c3r0" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c4r2_c4r1_1" />
        <param key="defix.pose" value="694.750 197.216 -1.5708" />
    </vehicle>
    <person id="bg_p10" type="DEFAULT_PEDTYPE" depart="0" departPos="11.588">
        <walk edges="c4r1_c5r1 c5r0_c5r1" arrivalPos="78.500" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.239" />
        <param key="defix.pose" value="723.088 164.900 0.0000" />
    </person>
</routes>
