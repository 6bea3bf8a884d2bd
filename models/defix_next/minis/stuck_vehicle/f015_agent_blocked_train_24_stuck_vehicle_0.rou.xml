<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_0/eval_train/logs/train_24_s0.mcap (t=222.0 s): agent_blocked at stuck_vehicle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c2r3_c2r4 c2r4_c3r4 c3r4_mid_c3_c mid_c3_c_c3r3 c3r3_c3r2" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="667 m, 2 scenarios: stuck_vehicle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f015_agent_blocked_train_24_stuck_vehicle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="273.18" />
        <param key="defix.mini.pass_progress_m" value="299.27" />
        <param key="defix.mini.scenario_kind" value="stuck_vehicle" />
        <param key="defix.mini.actor" value="stuck_vehicle_0" />
        <param key="defix.mini.start_min_m" value="3.8" />
        <param key="defix.mini.start_max_m" value="10.8" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="456.4" />
        <param key="defix.mini.spot_y" value="698.25" />
        <param key="defix.mini.source_log" value="iter_0/eval_train/logs/train_24_s0.mcap" />
        <param key="defix.mini.source_time_s" value="222" />
        <param key="defix.mini.group" value="f015_agent_blocked_train_24_stuck_vehicle_0" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="110.0" departLane="1">
        <route edges="c2r4_c3r4" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="stuck_vehicle_1" type="adversary_car" depart="0" departPos="35.0" departLane="1">
        <route edges="c3r3_c3r2" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="40.050" />
    <param key="defix.surroundings.ego_x" value="448.899" />
    <param key="defix.surroundings.ego_y" value="698.253" />
    <param key="defix.surroundings.ego_progress_m" value="265.671" />
    <param key="defix.signal.c0r2" value="0 3 21.950 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 21.950 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 21.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 21.950 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 21.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 21.950 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 21.950 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 21.950 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 21.950 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 21.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 21.950 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 21.950 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 21.950 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 21.950 rrrrggGGr" />
</routes>
