<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_1/eval_train/logs/train_32_s0.mcap (t=504.7 s): agent_blocked at static_obstacle_0; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="2">
        <route edges="c4r2_c5r2 c5r2_c5r3 c5r3_mid_r3_d mid_r3_d_c4r3 c4r3_c3r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="666 m, 2 scenarios: static_obstacle, red_light_runner" />
        <param key="defix.route_id" value="mini_f018_agent_blocked_train_32_static_obstacle_0" />
        <param key="defix.mini.failure" value="agent_blocked" />
        <param key="defix.mini.spot_progress_m" value="440.8" />
        <param key="defix.mini.pass_progress_m" value="464.81" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_0" />
        <param key="defix.mini.start_min_m" value="3.3" />
        <param key="defix.mini.start_max_m" value="10.3" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="777" />
        <param key="defix.mini.spot_y" value="521.75" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_32_s0.mcap" />
        <param key="defix.mini.source_time_s" value="504.7" />
        <param key="defix.mini.group" value="f018_agent_blocked_train_32_static_obstacle_0" />
    </vehicle>
    <vehicle id="static_obstacle_0" type="obstacle_box" depart="0" departPos="20.0" departLane="1">
        <route edges="mid_r3_d_c4r3" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="red_light_runner_1" type="runner_car" depart="0" departPos="106.0" departLane="1">
        <route edges="c4r4_c4r3 c4r3_c4r2" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c4r3" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="128.550" />
    <param key="defix.surroundings.ego_x" value="784.091" />
    <param key="defix.surroundings.ego_y" value="521.752" />
    <param key="defix.surroundings.ego_progress_m" value="433.714" />
    <param key="defix.signal.c0r2" value="0 3 23.450 rrggrrGrG" />
    <param key="defix.signal.c1r0" value="0 3 23.450 ggrrrrrGG" />
    <param key="defix.signal.c1r1" value="0 3 23.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r2" value="0 3 23.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c1r3" value="0 3 23.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c1r4" value="0 3 23.450 rrggrrGrG" />
    <param key="defix.signal.c2r2" value="0 3 23.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c3r2" value="0 3 23.450 gGgrrrrgGgrrrrrGrG" />
    <param key="defix.signal.c4r0" value="0 3 23.450 ggrrrrrGG" />
    <param key="defix.signal.c4r1" value="0 3 23.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r2" value="0 3 23.450 rrrrgGGgrrrrgGGgGrGr" />
    <param key="defix.signal.c4r3" value="0 3 23.450 rrrrgGgrrrrgGgGrGr" />
    <param key="defix.signal.c4r4" value="0 3 23.450 rrggrrGrG" />
    <param key="defix.signal.c5r2" value="0 3 23.450 rrrrggGGr" />
    <vehicle id="bg_v1" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="73.378" departSpeed="0.810">
        <route edges="c5r3_mid_r3_d mid_r3_d_c4r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c5r3_mid_r3_d_1" />
        <param key="defix.pose" value="801.622 521.750 -3.1416" />
    </vehicle>
    <vehicle id="bg_v53" type="DEFAULT_VEHTYPE" depart="0" departLane="best" departPos="0" departSpeed="1.151">
        <route edges="c5r3_mid_r3_d mid_r3_d_c4r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value=":mid_r3_d_0_0" />
        <param key="defix.lane_pos_m" value="1.508" />
        <param key="defix.pose" value="792.992 521.750 -3.1416" />
    </vehicle>
    <vehicle id="bg_v68" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="0.219" departSpeed="11.863">
        <route edges="mid_r3_d_c5r3 c5r3_c5r2 c5r2_c4r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="mid_r3_d_c5r3_1" />
        <param key="defix.pose" value="789.719 518.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v81" type="DEFAULT_VEHTYPE" depart="0" departLane="best" departPos="0" departSpeed="11.173">
        <route edges="c3r3_c4r3 c4r3_mid_r3_d" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value=":c4r3_12_0" />
        <param key="defix.lane_pos_m" value="17.430" />
        <param key="defix.pose" value="703.430 518.250 0.0000" />
    </vehicle>
</routes>
