import math

import numpy as np
import pytest

from defix_sumo.metrics import (
    BLOCKED_SPEED_MPS,
    BLOCKED_TIME_S,
    PENALTIES,
    RED_LIGHT_DISTANCE_M,
    ROUTE_DEVIATION_M,
    deduplicate_collisions,
    driving_score,
    infraction_score,
    infractions_per_km,
    route_completion,
    route_timeout_s,
    waypoints_passed,
)
from defix_sumo.sim.state import Infraction


def ev(kind, t=0.0, x=0.0, y=0.0, other=""):
    return Infraction(type=kind, time_s=t, x=x, y=y, other=other)


@pytest.mark.parametrize(
    ("kind", "coef"),
    [
        ("collision_pedestrian", 0.50),
        ("collision_vehicle", 0.60),
        ("collision_static", 0.65),
        ("red_light", 0.70),
        ("stop_sign", 0.80),
    ],
)
def test_each_coefficient(kind, coef):
    assert PENALTIES[kind] == coef
    assert infraction_score([ev(kind, other="a")]) == pytest.approx(coef)


@pytest.mark.parametrize(
    "kind", ["route_deviation", "agent_blocked", "route_timeout", "outside_lanes"]
)
def test_no_penalty_types(kind):
    assert infraction_score([ev(kind)]) == 1.0


def test_events_multiply():
    events = [
        ev("collision_vehicle", 0.0, other="v1"),
        ev("red_light", 10.0, other="tls1"),
        ev("red_light", 30.0, other="tls2"),
        ev("collision_pedestrian", 40.0, other="p1"),
    ]
    assert infraction_score(events) == pytest.approx(0.6 * 0.7 * 0.7 * 0.5)
    assert infraction_score([]) == 1.0


def test_outside_lanes_fraction():
    assert infraction_score([], 25.0) == pytest.approx(0.75)
    assert infraction_score([ev("red_light", other="t")], 50.0) == pytest.approx(0.35)
    assert infraction_score([], 100.0) == 0.0


def test_dedup_same_actor_within_5s_same_spot():
    events = [ev("collision_vehicle", 0.0, other="v1"), ev("collision_vehicle", 2.0, other="v1")]
    assert len(deduplicate_collisions(events)) == 1
    assert infraction_score(events) == pytest.approx(0.6)


def test_dedup_same_actor_after_5s_and_5m_apart():
    events = [
        ev("collision_vehicle", 0.0, 0.0, 0.0, "v1"),
        ev("collision_vehicle", 6.0, 5.0, 0.0, "v1"),
    ]
    assert len(deduplicate_collisions(events)) == 2


def test_dedup_same_actor_after_5s_but_within_3m():
    events = [
        ev("collision_vehicle", 0.0, 0.0, 0.0, "v1"),
        ev("collision_vehicle", 6.0, 1.0, 0.0, "v1"),
    ]
    assert len(deduplicate_collisions(events)) == 1


def test_dedup_different_actors():
    events = [ev("collision_vehicle", 0.0, other="v1"), ev("collision_vehicle", 0.5, other="v2")]
    assert len(deduplicate_collisions(events)) == 2


def test_dedup_compares_with_last_counted_and_keeps_others():
    events = [
        ev("collision_static", 0.0, 0.0, 0.0, "s"),
        ev("collision_static", 4.0, 10.0, 0.0, "s"),  # dropped: < 5 s after t=0
        ev("collision_static", 5.5, 10.0, 0.0, "s"),  # 5.5 s and 10 m after t=0: counted
        ev("red_light", 1.0, other="tls"),
    ]
    out = deduplicate_collisions(list(reversed(events)))
    assert [(e.type, e.time_s) for e in out] == [
        ("collision_static", 0.0),
        ("red_light", 1.0),
        ("collision_static", 5.5),
    ]


def test_dedup_accepts_dicts():
    events = [
        {"type": "collision_vehicle", "time_s": 0.0, "x": 0, "y": 0, "other": "v"},
        {"type": "collision_vehicle", "time_s": 1.0, "x": 0, "y": 0, "other": "v"},
    ]
    assert len(deduplicate_collisions(events)) == 1


def test_rc_distance_weighted():
    # waypoints at 0, 10, 90, 100 m: passing the first three is 90 %, not 75 %.
    cum = [0.0, 10.0, 90.0, 100.0]
    assert route_completion([True, True, True, False], cumulative_m=cum) == pytest.approx(90.0)
    assert route_completion(
        [True, True, False, False], segment_lengths_m=[10.0, 80.0, 10.0]
    ) == pytest.approx(10.0)
    assert route_completion([False] * 4, cumulative_m=cum) == 0.0


def test_rc_99_pct_and_10m_rule():
    cum = np.linspace(0.0, 1000.0, 1001)
    passed = cum <= 995.0  # 99.5 %
    assert route_completion(passed, cumulative_m=cum) == pytest.approx(99.5)
    assert route_completion(passed, cumulative_m=cum, ego_distance_to_goal_m=5.0) == 100.0
    assert route_completion(passed, cumulative_m=cum, ego_distance_to_goal_m=12.0) == (
        pytest.approx(99.5)
    )
    low = cum <= 980.0  # 98 %: not rounded up even near the goal
    assert route_completion(low, cumulative_m=cum, ego_distance_to_goal_m=1.0) == (
        pytest.approx(98.0)
    )


def test_rc_requires_exactly_one_distance_form():
    with pytest.raises(ValueError):
        route_completion([True, False])
    with pytest.raises(ValueError):
        route_completion([True, False], cumulative_m=[0, 1], segment_lengths_m=[1])


def _straight_route(n=5, spacing=10.0):
    xy = np.stack([np.arange(n) * spacing, np.zeros(n)], axis=1)
    return xy, np.zeros(n)


def test_waypoint_not_passed_when_behind():
    xy, hdg = _straight_route()
    mask = waypoints_passed(xy, hdg, (-1.0, 0.0))
    assert not mask.any()


def test_waypoint_passed_when_beyond():
    xy, hdg = _straight_route()
    mask = waypoints_passed(xy, hdg, (0.5, 0.0))
    assert mask.tolist() == [True, False, False, False, False]
    mask = waypoints_passed(xy, hdg, (15.0, 1.0), mask)
    assert mask.tolist() == [True, True, False, False, False]


def test_waypoint_heading_matters():
    # route heading -x: an ego at +x of the waypoint is behind it.
    xy = np.array([[0.0, 0.0], [-10.0, 0.0]])
    hdg = np.array([math.pi, math.pi])
    assert not waypoints_passed(xy, hdg, (1.0, 0.0)).any()
    assert waypoints_passed(xy, hdg, (-1.0, 0.0)).tolist() == [True, False]


def test_waypoint_on_parallel_road_not_passed():
    xy, hdg = _straight_route()
    assert not waypoints_passed(xy, hdg, (5.0, 20.0)).any()
    assert waypoints_passed(xy, hdg, (5.0, 8.0)).any()


def test_waypoint_window_keeps_progress_monotonic():
    xy, hdg = _straight_route(n=10)
    # ego far ahead: only the first `window` waypoints can be passed in one step.
    mask = waypoints_passed(xy, hdg, (85.0, 0.0), window=3)
    assert mask.tolist() == [True] * 3 + [False] * 7
    # already-passed entries never get unset, even when the ego goes back.
    back = waypoints_passed(xy, hdg, (-50.0, 0.0), mask)
    assert back.tolist() == mask.tolist()


def test_waypoints_feed_route_completion():
    xy, hdg = _straight_route(n=11)
    cum = np.arange(11) * 10.0
    mask = None
    for x in np.arange(0.0, 100.0, 1.0):
        mask = waypoints_passed(xy, hdg, (x + 0.5, 0.0), mask)
    assert mask[:10].all() and not mask[10]
    assert route_completion(mask, cumulative_m=cum) == pytest.approx(90.0)


def test_ds_floor_and_product():
    assert driving_score(80.0, 0.5) == pytest.approx(40.0)
    assert driving_score(-5.0, 0.5) == 0.0
    assert driving_score(0.0, 1.0) == 0.0


def test_infractions_per_km():
    events = [ev("collision_vehicle", other="v"), ev("red_light"), ev("red_light")]
    rates = infractions_per_km(events, route_length_m=2000.0, rc_pct=50.0)
    assert rates["collision_vehicle"] == pytest.approx(1.0)
    assert rates["red_light"] == pytest.approx(2.0)
    assert rates["collision_pedestrian"] == 0.0
    assert rates["stop_sign"] == 0.0


def test_infractions_per_km_guard_rc_zero():
    assert infractions_per_km([], 1000.0, 0.0)["red_light"] == 0.0
    rates = infractions_per_km([ev("collision_static")], 1000.0, 0.0)
    assert math.isfinite(rates["collision_static"]) and rates["collision_static"] > 0


def test_termination_constants():
    assert route_timeout_s(1000.0) == pytest.approx(805.0)
    assert route_timeout_s(0.0) == pytest.approx(5.0)
    assert BLOCKED_SPEED_MPS == 0.1
    assert BLOCKED_TIME_S == 180
    assert ROUTE_DEVIATION_M == 30
    assert RED_LIGHT_DISTANCE_M == 15
