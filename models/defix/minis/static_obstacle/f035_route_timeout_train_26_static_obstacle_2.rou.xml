<?xml version="1.0" encoding="UTF-8"?>
<!-- mini-scenario mined by defix_sumo.stage2.mine from iter_1/eval_train/logs/train_26_s0.mcap (t=273.1 s): route_timeout at static_obstacle_2; edit freely (docs/scenarios.md) -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89" />
    <vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0" />
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c0r3_c1r3 c1r3_c2r3" />
        <param key="defix.role" value="ego" />
        <param key="defix.description" value="325 m, 4 scenarios: stuck_vehicle, red_light_runner, static_obstacle, stuck_vehicle" />
        <param key="defix.route_id" value="mini_f035_route_timeout_train_26_static_obstacle_2" />
        <param key="defix.mini.failure" value="route_timeout" />
        <param key="defix.mini.spot_progress_m" value="208.07" />
        <param key="defix.mini.pass_progress_m" value="234" />
        <param key="defix.mini.scenario_kind" value="static_obstacle" />
        <param key="defix.mini.actor" value="static_obstacle_2" />
        <param key="defix.mini.start_min_m" value="3" />
        <param key="defix.mini.start_max_m" value="10" />
        <param key="defix.mini.start_speed_mps" value="0" />
        <param key="defix.mini.max_steps" value="250" />
        <param key="defix.mini.back_on_route_m" value="1" />
        <param key="defix.mini.forbid" value="" />
        <param key="defix.mini.spot_x" value="215.57" />
        <param key="defix.mini.spot_y" value="518.2" />
        <param key="defix.mini.source_log" value="iter_1/eval_train/logs/train_26_s0.mcap" />
        <param key="defix.mini.source_time_s" value="273.1" />
        <param key="defix.mini.group" value="f035_route_timeout_train_26_static_obstacle_2" />
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="80.0" departLane="1">
        <route edges="c0r3_c1r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <vehicle id="red_light_runner_1" type="runner_car" depart="0" departPos="91.5" departLane="1">
        <route edges="c1r2_c1r3 c1r3_c1r4" />
        <param key="defix.kind" value="red_light_runner" />
        <param key="defix.junction" value="c1r3" />
        <param key="defix.speed_mps" value="12" />
    </vehicle>
    <vehicle id="static_obstacle_2" type="obstacle_box" depart="0" departPos="35.0" departLane="1">
        <route edges="c1r3_c2r3" />
        <param key="defix.kind" value="static_obstacle" />
        <param key="defix.length_m" value="2.0" />
        <param key="defix.width_m" value="1.5" />
    </vehicle>
    <vehicle id="stuck_vehicle_3" type="adversary_car" depart="0" departPos="65.0" departLane="1">
        <route edges="c1r3_c2r3" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="159.050" />
    <param key="defix.surroundings.ego_x" value="209.019" />
    <param key="defix.surroundings.ego_y" value="518.101" />
    <param key="defix.surroundings.ego_progress_m" value="201.519" />
    <param key="defix.signal.c0r2" value="0 5 0.950 rryyrrrrr" />
    <param key="defix.signal.c1r0" value="0 5 0.950 yyrrrrrrr" />
    <param key="defix.signal.c1r1" value="0 5 0.950 rrrryyyrrrryyyrrrr" />
    <param key="defix.signal.c1r2" value="0 5 0.950 rrrryyyyrrrryyyyrrrr" />
    <param key="defix.signal.c1r3" value="0 5 0.700 rrrryyyrrrryyyrrrr" />
    <param key="defix.signal.c1r4" value="0 5 0.950 rryyrrrrr" />
    <param key="defix.signal.c2r2" value="0 5 0.950 yyyrrrryyyrrrrrrrr" />
    <param key="defix.signal.c3r2" value="0 5 0.950 yyyrrrryyyrrrrrrrr" />
    <param key="defix.signal.c4r0" value="0 5 0.950 yyrrrrrrr" />
    <param key="defix.signal.c4r1" value="0 5 0.950 rrrryyyrrrryyyrrrr" />
    <param key="defix.signal.c4r2" value="0 5 0.950 rrrryyyyrrrryyyyrrrr" />
    <param key="defix.signal.c4r3" value="0 5 0.950 rrrryyyrrrryyyrrrr" />
    <param key="defix.signal.c4r4" value="0 5 0.950 rryyrrrrr" />
    <param key="defix.signal.c5r2" value="0 5 0.950 rrrryyrrr" />
    <vehicle id="bg_v27" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="150.499" departSpeed="0.000">
        <route edges="c1r2_c1r3 c1r3_c1r4" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r2_c1r3_1" />
        <param key="defix.pose" value="185.250 509.499 1.5708" />
    </vehicle>
    <vehicle id="bg_v38" type="DEFAULT_VEHTYPE" depart="0" departLane="2" departPos="150.499" departSpeed="0.000">
        <route edges="c1r2_c1r3 c1r3_c1r4 c1r4_c0r4 c0r4_mid_c0_e mid_c0_e_c0r3" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r2_c1r3_2" />
        <param key="defix.pose" value="181.750 509.499 1.5708" />
    </vehicle>
    <vehicle id="bg_v4" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="74.722" departSpeed="8.365">
        <route edges="c1r3_c2r3 c2r3_c2r2 c2r2_c1r2 c1r2_c1r1 c1r1_c2r1 c2r1_c2r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r3_c2r3_1" />
        <param key="defix.pose" value="263.722 518.250 0.0000" />
    </vehicle>
    <vehicle id="bg_v56" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="30.499" departSpeed="0.000">
        <route edges="c1r3_c2r3 c2r3_c3r3 c3r3_c4r3 c4r3_mid_r3_d mid_r3_d_c5r3 c5r3_c5r2 c5r2_c4r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c1r3_c2r3_1" />
        <param key="defix.pose" value="219.499 518.250 0.0000" />
    </vehicle>
    <person id="bg_p12" type="DEFAULT_PEDTYPE" depart="0" departPos="118.199">
        <walk edges="c1r4_c1r3 c1r3_c1r2 c1r2_c0r2" arrivalPos="80.750" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.speed_mps" value="1.445" />
        <param key="defix.pose" value="170.760 574.801 -1.5708" />
    </person>
</routes>
