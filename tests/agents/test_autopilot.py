import math

import numpy as np
import pytest

from defix_sumo.agents.autopilot import Autopilot, AutopilotConfig, hazard_flags
from defix_sumo.agents.base import PrivilegedInputs, SensorObservation
from defix_sumo.sim.state import ActorState, EgoState, PrivilegedState, TrafficLightState


def _state(actors=(), tls=None, speed=5.0, yaw=0.0):
    ego = EgoState(
        x=0.0, y=0.0, yaw=yaw, speed=speed, length=4.8, width=1.9, lane_id="e_1", edge_id="e"
    )
    return PrivilegedState(time_s=0.0, step=0, ego=ego, actors=tuple(actors), next_tls=tls)


def _car(x, y, yaw=0.0, speed=0.0, role="background", kind="vehicle", length=4.8, aid="v"):
    return ActorState(
        actor_id=aid, kind=kind, x=x, y=y, yaw=yaw, speed=speed, length=length, width=1.9, role=role
    )


def _walker(x, y, yaw, speed=1.3, aid="p"):
    return ActorState(
        actor_id=aid, kind="pedestrian", x=x, y=y, yaw=yaw, speed=speed, length=0.5, width=0.5
    )


def _decide(state, config=None):
    ap = Autopilot(config)
    ap.reset()
    d = ap.decide(
        PrivilegedInputs(
            state=state,
            sensors=SensorObservation(None, np.zeros(2, np.float32), np.zeros(120, np.float32)),
            hazard={},
        )
    )
    assert d.lane_shift == 0 and d.policy == "autopilot"
    return d.brake, ap.last_flags


def test_no_hazard_goes():
    brake, flags = _decide(_state())
    assert not brake and not any(flags[k] for k in ("red_light", "pedestrian", "vehicle"))


def test_stopped_car_8m_ahead_in_lane():
    brake, flags = _decide(_state([_car(8.0, 0.0, aid="lead")]))
    assert brake and flags["vehicle"] and flags["vehicle_id"] == "lead"
    assert not flags["is_stuck_vehicle_hazard"]


def test_a_standing_queue_behind_a_stuck_car_is_told_apart_from_one_at_a_light():
    """The expert brakes for the queue's last car; the flag says whether a stuck car heads it."""
    queue = [_car(8.0, 0.0, aid="q1"), _car(15.3, 0.2, aid="q2")]  # 2.5 m gaps
    stuck = _car(22.6, 0.0, role="stuck_vehicle", aid="stuck")
    flags = hazard_flags(_state([*queue, stuck]))
    assert flags["vehicle_id"] == "q1" and not flags["is_stuck_vehicle_hazard"]
    assert flags["is_stuck_queue_hazard"]
    box = _car(22.6, 0.0, yaw=1.2, role="static_obstacle", kind="static", aid="box")
    assert hazard_flags(_state([*queue, box]))["is_stuck_queue_hazard"]
    at_light = _car(22.6, 0.0, aid="first")  # an ordinary car heads it
    assert not hazard_flags(_state([*queue, at_light]))["is_stuck_queue_hazard"]
    gap = _car(22.6 + 8.0, 0.0, role="stuck_vehicle", aid="far")  # 10.5 m gap: not one queue
    assert not hazard_flags(_state([*queue, gap]))["is_stuck_queue_hazard"]
    beside = _car(22.6, 3.2, role="stuck_vehicle", aid="beside")  # in the next lane
    assert not hazard_flags(_state([*queue, beside]))["is_stuck_queue_hazard"]
    rolling = [_car(8.0, 0.0, speed=2.0, aid="q1"), queue[1]]  # the queue moves off
    assert not hazard_flags(_state([*rolling, stuck]))["is_stuck_queue_hazard"]
    assert not hazard_flags(_state([stuck]))["is_stuck_queue_hazard"]  # ξ's own case


def test_stuck_vehicle_role_sets_xi_flag():
    state = _state([_car(8.0, 0.0, role="stuck_vehicle", aid="stuck")])
    brake, flags = _decide(state)
    assert brake and flags["is_stuck_vehicle_hazard"]
    assert Autopilot().is_stuck_vehicle_hazard(state)
    static = _state([_car(8.0, 0.3, yaw=1.2, role="static_obstacle", kind="static", aid="cone")])
    assert hazard_flags(static)["is_stuck_vehicle_hazard"]


def test_far_car_and_behind_car_ignored():
    assert not _decide(_state([_car(30.0, 0.0)], speed=5.0))[0]  # range max(10, 15) m
    assert not _decide(_state([_car(-6.0, 0.0)]))[0]
    assert _decide(_state([_car(30.0, 0.0)], speed=11.0))[0]  # range 33 m at 11 m/s


def test_oncoming_and_crossing_cars_ignored():
    assert not _decide(_state([_car(8.0, 0.0, yaw=math.pi)]))[0]
    assert not _decide(_state([_car(8.0, 0.0, yaw=math.pi / 2)]))[0]


def test_adjacent_lane_car_carla_rule_and_corridor_option():
    # CARLA's bearing cone: a car 3.5 m aside and 12 m ahead has bearing ~16° < 30°: brake.
    adjacent = _state([_car(12.0, 3.5)], speed=7.0)
    assert _decide(adjacent)[0]
    # Beside the ego (bearing ~90°) it is ignored, as is one 4 m aside and 20 m ahead at 5 m/s
    # (out of the 15 m range).
    assert not _decide(_state([_car(2.0, 3.5)], speed=7.0))[0]
    assert not _decide(_state([_car(20.0, 4.0)], speed=5.0))[0]
    # With the lane-corridor option the adjacent-lane car no longer triggers.
    assert not _decide(adjacent, AutopilotConfig(vehicle_max_lateral_m=2.0))[0]
    assert _decide(_state([_car(8.0, 0.5)]), AutopilotConfig(vehicle_max_lateral_m=2.0))[0]


def test_long_vehicle_counts_from_its_rear():
    # Distance minus the bus's extra half-length (6 − 2.4 m): 13 m counts as 9.4 m.
    bus = _car(13.0, 0.0, length=12.0, aid="bus")
    assert _decide(_state([bus], speed=0.0))[0]
    assert not _decide(_state([_car(13.0, 0.0)], speed=0.0))[0]


def test_red_light_at_5m_not_green():
    red = TrafficLightState(tls_id="J1", link_index=0, distance_m=5.0, state="r")
    brake, flags = _decide(_state(tls=red))
    assert brake and flags["red_light"] and flags["red_light_id"] == "J1"
    green = TrafficLightState(tls_id="J1", link_index=0, distance_m=5.0, state="G")
    assert not _decide(_state(tls=green))[0]


def test_red_light_far_or_passed():
    far = TrafficLightState("J1", 0, 40.0, "r")
    assert not _decide(_state(tls=far, speed=7.0))[0]
    assert _decide(_state(tls=TrafficLightState("J1", 0, 9.0, "r"), speed=7.0))[0]
    passed = TrafficLightState("J1", 0, -3.0, "r")
    assert not _decide(_state(tls=passed))[0]


def test_yellow_too_late_to_stop_is_driven_through():
    late = TrafficLightState("J1", 0, 2.0, "y")
    assert not _decide(_state(tls=late, speed=7.0))[0]
    assert _decide(_state(tls=late, speed=7.0), AutopilotConfig(yellow_max_decel_mps2=None))[0]
    assert _decide(_state(tls=TrafficLightState("J1", 0, 8.0, "y"), speed=7.0))[0]


def test_walker_crossing_6m_ahead():
    # Walking across the road (heading +y) from 2 m right of the ego axis, 6 m ahead.
    brake, flags = _decide(_state([_walker(6.0, -2.0, math.pi / 2, aid="ped")]))
    assert brake and flags["pedestrian"] and flags["pedestrian_id"] == "ped"


def test_walker_on_parallel_sidewalk_ignored():
    assert not _decide(_state([_walker(6.0, 4.0, 0.0)]))[0]
    assert not _decide(_state([_walker(6.0, -4.0, math.pi)]))[0]


def test_walker_standing_in_lane_and_on_sidewalk():
    assert _decide(_state([_walker(7.0, 0.3, math.pi / 2, speed=0.0)]))[0]
    assert not _decide(_state([_walker(7.0, 2.5, -math.pi / 2, speed=0.0)]))[0]


def test_walker_walking_along_the_lane_ahead():
    assert _decide(_state([_walker(8.0, 0.2, 0.0)]))[0]


def test_rotated_ego_frame():
    yaw = 2.0
    c, s = math.cos(yaw), math.sin(yaw)
    lead = _car(8.0 * c, 8.0 * s, yaw=yaw)
    assert _decide(_state([lead], yaw=yaw))[0]
    side = _car(-8.0 * s, 8.0 * c, yaw=yaw)  # 8 m to the left, same heading
    assert not _decide(_state([side], yaw=yaw))[0]


def test_nearest_hazard_reported():
    flags = hazard_flags(_state([_car(9.0, 0.0, aid="far"), _car(6.0, 0.0, aid="near")]))
    assert flags["vehicle_id"] == "near"


@pytest.mark.parametrize("n", [0, 1, 50])
def test_many_actors_run(n):
    rng = np.random.default_rng(0)
    actors = [_car(*rng.uniform(-50, 50, 2), yaw=rng.uniform(-3, 3), aid=f"v{i}") for i in range(n)]
    actors += [_walker(*rng.uniform(-50, 50, 2), rng.uniform(-3, 3), aid=f"p{i}") for i in range(n)]
    flags = hazard_flags(_state(actors))
    assert isinstance(flags["brake"], bool)
