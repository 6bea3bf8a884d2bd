"""Unit tests of the infraction monitor on hand-made states (no SUMO)."""

from __future__ import annotations

from defix_sumo.sim.infractions import InfractionMonitor
from defix_sumo.sim.state import ActorState, EgoState, PrivilegedState


def _state(
    t: float, actors: tuple[ActorState, ...] = (), progress_m: float = 0.0
) -> PrivilegedState:
    """The ego ``progress_m`` along a straight route (moving at 5 m/s when past its start)."""
    speed = 5.0 if progress_m else 0.0
    ego = EgoState(
        x=progress_m,
        y=0.0,
        yaw=0.0,
        speed=speed,
        length=4.6,
        width=1.9,
        lane_id="e_1",
        edge_id="e",
    )
    return PrivilegedState(
        time_s=t,
        step=int(t * 20),
        ego=ego,
        actors=actors,
        next_tls=None,
        route_progress_m=progress_m,
    )


def _car(actor_id: str, x: float, role: str) -> ActorState:
    return ActorState(actor_id, "vehicle", x, 0.0, 0.0, 0.0, 4.6, 1.9, role=role)


def test_blocked_in_a_queue_is_blamed_on_the_stuck_car_at_its_head() -> None:
    monitor = InfractionMonitor(500.0, [], 0.05)
    actors = (_car("leader", 7.0, "leading_brake"), _car("stuck", 14.0, "stuck_vehicle"))
    assert not monitor.update(_state(0.0, actors), lambda *_: "G").terminated
    out = monitor.update(_state(181.0, actors), lambda *_: "G")
    assert out.terminated == "agent_blocked"
    (event,) = out.events
    assert event.other == "leader"  # the car in front of the ego
    assert event.details["scenario_kind"] == "stuck_vehicle"  # ... queued behind the stuck car
    assert event.details["root_cause"]["id"] == "stuck"


def test_blocked_without_a_stuck_car_keeps_the_immediate_blocker() -> None:
    monitor = InfractionMonitor(500.0, [], 0.05)
    actors = (_car("bg", 7.0, "background"),)
    monitor.update(_state(0.0, actors), lambda *_: "G")
    (event,) = monitor.update(_state(181.0, actors), lambda *_: "G").events
    assert event.details["scenario_kind"] == "background" and event.details["root_cause"] is None


def test_a_collision_is_reported_once_while_touching() -> None:
    monitor = InfractionMonitor(500.0, [], 0.05)
    touching = (_car("v", 3.0, "background"),)
    first = monitor.update(_state(0.0, touching), lambda *_: "G")
    second = monitor.update(_state(0.05, touching), lambda *_: "G")
    assert [e.type for e in first.events] == ["collision_vehicle"] and first.collided
    assert second.events == [] and second.collided


def test_stop_lines_behind_a_mid_route_start_are_not_run() -> None:
    """A mini starts the ego past two of its route's stop lines, both red: not a red light the
    ego ran. The next one it crosses at red is."""
    lines = [("tls", 0, 50.0), ("tls", 1, 80.0), ("tls", 2, 120.0)]
    monitor = InfractionMonitor(500.0, lines, 0.05)
    assert monitor.update(_state(10.0, progress_m=100.0), lambda *_: "r").events == []
    assert monitor.update(_state(10.05, progress_m=110.0), lambda *_: "r").events == []
    (event,) = monitor.update(_state(10.1, progress_m=120.0), lambda *_: "r").events
    assert event.type == "red_light" and event.other == "tls"
    assert event.details["link_index"] == 2
