"""A one-lane waypoint shift (the RL agents' action) drives the ego around a stuck car."""

from __future__ import annotations

import math

import libsumo
import pytest
import sim_kit as kit

from defix_sumo.sim.infractions import COLLISION_TYPE_BY_KIND
from defix_sumo.sim.network import NetworkMap

COLLISIONS = set(COLLISION_TYPE_BY_KIND.values())
STUCK_POS_M = 80.0


def _sumo_front(record: object) -> tuple[float, float, float, float, tuple[str, ...]]:
    """SUMO's own ego front bumper, where our pose puts it, and the ego's SUMO route."""
    ego = record.state.ego  # type: ignore[attr-defined]
    fx, fy = libsumo.vehicle.getPosition("ego")
    ex = ego.x + 0.5 * ego.length * math.cos(ego.yaw)
    ey = ego.y + 0.5 * ego.length * math.sin(ego.yaw)
    return fx, fy, ex, ey, tuple(libsumo.vehicle.getRoute("ego"))


def _pass_stuck_car(
    town: NetworkMap, directory: object, edge: str, *extra: str
) -> tuple[kit.Run, object]:
    path = kit.write_scenario(
        directory,  # type: ignore[arg-type]
        f"pass_{edge}",
        kit.ego_xml(edge, depart_pos=5.0),
        kit.stuck_xml("stuck", edge, STUCK_POS_M),
        *extra,
    )
    agent = kit.ShiftPastStuck(start_gap_m=30.0, clear_m=3.0)
    run = kit.run_scenario(
        town, path, agent, config=kit.quiet_config(max_steps=600), probe=_sumo_front
    )
    return run, agent


def _assert_passed(run: kit.Run, agent: kit.ShiftPastStuck) -> None:
    result = run.result
    assert agent.shifted_steps > 20
    assert not COLLISIONS & set(run.infraction_types()), run.result.infractions
    assert not any(r.reward_terms["collision"] for r in run.records)
    assert result.termination == "completed", result.termination
    assert result.rc == 100.0
    # progress beyond the stuck car: the ego's rear ends up well past its front
    stuck = next(kit.actor(r, "stuck") for r in run.records if kit.actor(r, "stuck"))
    last = run.records[-1].state.ego
    fwd, _ = kit.ego_frame(last, stuck.x, stuck.y)
    assert fwd < -(0.5 * last.length + 0.5 * stuck.length + 20.0)
    # while level with the stuck car, the ego is about one lane (3.5 m) to its left
    beside = []
    for r in run.records:
        a = kit.actor(r, "stuck")
        if a is not None:
            fwd, lat = kit.ego_frame(r.state.ego, a.x, a.y)
            if abs(fwd) < 0.5 * (a.length + r.state.ego.length):
                beside.append(-lat)
    assert beside, "never level with the stuck car"
    assert min(beside) > 0.5 * (1.9 + 1.9), f"closest lateral offset {min(beside):.2f} m"
    assert 2.5 < sum(beside) / len(beside) < 4.5
    # SUMO holds the ego exactly where the loop placed it (no snapping, no jitter)
    worst = max(math.hypot(fx - ex, fy - ey) for fx, fy, ex, ey, _ in run.probes)
    assert worst < 1e-3, f"SUMO moved the ego {worst:.3f} m off its pose"


def test_lane_shift_passes_stuck_car_on_two_lane_arterial(
    town: NetworkMap, tmp_path: object
) -> None:
    run, agent = _pass_stuck_car(town, tmp_path, kit.ARTERIAL)
    _assert_passed(run, agent)
    # the left lane of the same direction is a route lane: nothing charged for using it
    lanes = {r.state.ego.lane_id for r in run.records}
    assert f"{kit.ARTERIAL}_2" in lanes
    assert run.result.outside_lanes_pct == 0.0
    assert "outside_lanes" not in run.infraction_types()


def test_lane_shift_passes_stuck_car_through_opposite_lane(
    town: NetworkMap, tmp_path: object
) -> None:
    run, agent = _pass_stuck_car(town, tmp_path, kit.STREET)
    _assert_passed(run, agent)
    # SUMO maps the ego onto the opposite edge while it is over there, and the route is repaired
    lanes = [r.state.ego.lane_id for r in run.records]
    assert f"{kit.STREET_OPPOSITE}_1" in lanes
    last_opposite = max(i for i, lane in enumerate(lanes) if lane.startswith(kit.STREET_OPPOSITE))
    assert f"{kit.STREET}_1" in lanes[last_opposite:]
    routes = [p[4] for p in run.probes]
    assert routes[0] == (kit.STREET,)
    assert any(kit.STREET_OPPOSITE in r for r in routes)  # moveToXY replaced it over there
    back = max(i for i, lane in enumerate(lanes) if lane == f"{kit.STREET}_1")
    assert routes[back] == (kit.STREET,)  # and World repaired it on the way back
    # driving in the opposite lane is charged as leaving the route lanes (IS factor)
    assert "outside_lanes" in run.infraction_types()
    assert 5.0 < run.result.outside_lanes_pct < 60.0
    assert run.result.is_ == pytest.approx(1.0 - run.result.outside_lanes_pct / 100.0, abs=1e-3)


def test_oncoming_car_and_ego_in_its_lane_is_caught_as_a_collision(
    town: NetworkMap, tmp_path: object
) -> None:
    """A SUMO car meeting the ego head-on in its own lane brakes, too late: our box check
    catches the contact (SUMO's lane model would not: World runs it without collision checks).
    """
    oncoming = (
        '    <vehicle id="oncoming" type="adversary_car" depart="3" departPos="0" '
        f'departSpeed="max" departLane="1"><route edges="{kit.STREET_OPPOSITE}"/></vehicle>\n'
    )
    run, _ = _pass_stuck_car(town, tmp_path, kit.STREET, oncoming)
    hits = [i for i in run.result.infractions if i["type"] == "collision_vehicle"]
    assert [h["other"] for h in hits] == ["oncoming"]
    speeds = [a.speed for r in run.records if (a := kit.actor(r, "oncoming")) is not None]
    assert max(speeds) > 10.0
    assert min(speeds) < 1.0, "the oncoming SUMO car did not react to the ego in its lane"
