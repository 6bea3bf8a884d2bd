<?xml version="1.0" encoding="UTF-8"?>
<!-- A hand-written mini-scenario (the format `mine` writes; docs/scenarios.md): a car stuck in
     the right lane of a two-lanes-a-direction arterial, the left lane free. The ego starts 3-10 m
     before the spot where the autopilot stops behind it and succeeds once its centre is 15 m past
     the car's front and back on its route without a collision. -->
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0"/>
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0"/>
    <vehicle id="ego" type="ego_car" depart="0" departPos="5.0" departLane="1">
        <route edges="c0r2_c1r2 c1r2_c2r2"/>
        <param key="defix.role" value="ego"/>
        <param key="defix.route_id" value="mini_stuck_arterial"/>
        <param key="defix.description" value="stuck car in the right lane of an arterial, left lane free"/>
        <param key="defix.mini.failure" value="agent_blocked"/>
        <param key="defix.mini.scenario_kind" value="stuck_vehicle"/>
        <param key="defix.mini.actor" value="stuck"/>
        <param key="defix.mini.spot_progress_m" value="48"/>
        <param key="defix.mini.pass_progress_m" value="75"/>
        <param key="defix.mini.start_min_m" value="3"/>
        <param key="defix.mini.start_max_m" value="10"/>
        <param key="defix.mini.max_steps" value="250"/>
    </vehicle>
    <vehicle id="stuck" type="adversary_car" depart="0" departPos="60.0" departLane="1">
        <route edges="c0r2_c1r2"/>
        <param key="defix.kind" value="stuck_vehicle"/>
    </vehicle>
</routes>
