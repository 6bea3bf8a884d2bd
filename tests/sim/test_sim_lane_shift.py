"""A one-lane waypoint shift (the RL agents' action) drives the ego around a stuck car."""

from __future__ import annotations

import math
from dataclasses import replace

import libsumo
import pytest
import sim_kit as kit

from defix_sumo.agents.base import Decision, PrivilegedInputs
from defix_sumo.sim.infractions import COLLISION_TYPE_BY_KIND
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.world import WorldConfig

COLLISIONS = set(COLLISION_TYPE_BY_KIND.values())
STUCK_POS_M = 80.0


def _sumo_front(record: object) -> dict[str, object]:
    """SUMO's own ego front bumper and speed, the ego's bumpers by our pose, its SUMO route."""
    ego = record.state.ego  # type: ignore[attr-defined]
    half_x = 0.5 * ego.length * math.cos(ego.yaw)
    half_y = 0.5 * ego.length * math.sin(ego.yaw)
    return {
        "sumo": libsumo.vehicle.getPosition("ego"),
        "sumo_speed": libsumo.vehicle.getSpeed("ego"),
        "sumo_lane_pos": libsumo.vehicle.getLanePosition("ego"),
        "front": (ego.x + half_x, ego.y + half_y),
        "rear": (ego.x - half_x, ego.y - half_y),
        "route": tuple(libsumo.vehicle.getRoute("ego")),
    }


def _oncoming_xml() -> str:
    """A SUMO car entering the opposite lane of the test street at full speed 3 s in."""
    return (
        '    <vehicle id="oncoming" type="adversary_car" depart="3" departPos="0" '
        f'departSpeed="max" departLane="1"><route edges="{kit.STREET_OPPOSITE}"/></vehicle>\n'
    )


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


def _assert_passed(town: NetworkMap, run: kit.Run, agent: kit.ShiftPastStuck) -> None:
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
    # SUMO holds the ego exactly where the loop placed it (no snapping, no jitter); over the
    # opposite lane as a standing car on its centre line, its tail at the ego's front, from the
    # step after SUMO first mapped it there
    opposite = [r.state.ego.lane_id.startswith(kit.STREET_OPPOSITE) for r in run.records]
    opposite_line = town.lane_shape(f"{kit.STREET_OPPOSITE}_1")
    against_lane = [a and b for a, b in zip(opposite, [False, *opposite[:-1]], strict=True)]
    for probe, against, rec in zip(run.probes, against_lane, run.records, strict=True):
        if against:  # a car facing the lane, on its centre line, its tail at the ego's front
            front_pos, _ = kit.project(opposite_line, *probe["front"])  # type: ignore[misc]
            rear_pos, _ = kit.project(opposite_line, *probe["rear"])  # type: ignore[misc]
            sumo_pos, off_line = kit.project(opposite_line, *probe["sumo"])  # type: ignore[misc]
            assert off_line < 1e-3 and probe["sumo_speed"] == 0.0, probe
            assert sumo_pos - rec.state.ego.length == pytest.approx(front_pos, abs=1e-3)
            assert probe["sumo_lane_pos"] == pytest.approx(sumo_pos, abs=1e-3)
            assert sumo_pos >= rear_pos - 1e-3  # and its body covers the ego's rear
        else:
            gap = math.dist(probe["sumo"], probe["front"])
            assert gap < 1e-3, f"SUMO moved the ego {gap:.3f} m off its pose"
            assert probe["sumo_speed"] == pytest.approx(rec.state.ego.speed, abs=1e-6)


def test_lane_shift_passes_stuck_car_on_two_lane_arterial(
    town: NetworkMap, tmp_path: object
) -> None:
    run, agent = _pass_stuck_car(town, tmp_path, kit.ARTERIAL)
    _assert_passed(town, run, agent)
    # the left lane of the same direction is a route lane: nothing charged for using it
    lanes = {r.state.ego.lane_id for r in run.records}
    assert f"{kit.ARTERIAL}_2" in lanes
    assert run.result.outside_lanes_pct == 0.0
    assert "outside_lanes" not in run.infraction_types()


def test_lane_shift_passes_stuck_car_through_opposite_lane(
    town: NetworkMap, tmp_path: object
) -> None:
    run, agent = _pass_stuck_car(town, tmp_path, kit.STREET)
    _assert_passed(town, run, agent)
    # SUMO maps the ego onto the opposite edge while it is over there, and the route is repaired
    lanes = [r.state.ego.lane_id for r in run.records]
    assert f"{kit.STREET_OPPOSITE}_1" in lanes
    last_opposite = max(i for i, lane in enumerate(lanes) if lane.startswith(kit.STREET_OPPOSITE))
    assert f"{kit.STREET}_1" in lanes[last_opposite:]
    # SUMO's drivers see a standing car over the ego's footprint there (World.place_ego)
    standing = [p["sumo_speed"] == 0.0 for p in run.probes]
    assert sum(standing) > 0.5 * sum(lane.startswith(kit.STREET_OPPOSITE) for lane in lanes)
    routes = [p["route"] for p in run.probes]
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
    oncoming = _oncoming_xml()
    run, _ = _pass_stuck_car(town, tmp_path, kit.STREET, oncoming)
    hits = [i for i in run.result.infractions if i["type"] == "collision_vehicle"]
    assert [h["other"] for h in hits] == ["oncoming"]
    speeds = [a.speed for r in run.records if (a := kit.actor(r, "oncoming")) is not None]
    assert max(speeds) > 10.0
    assert min(speeds) < 1.0, "the oncoming SUMO car did not react to the ego in its lane"


class _ShiftThenStand:
    """Lane left into the opposite lane, then stand there (brake, waypoints still shifted)."""

    name = "shift_then_stand"
    privileged = True

    def reset(self) -> None:
        self.steps = 0

    def decide(self, inputs: PrivilegedInputs) -> Decision:
        self.steps += 1
        over = inputs.state.ego.lane_id.startswith(kit.STREET_OPPOSITE)
        return Decision(brake=over and self.steps > 60, lane_shift=+1, policy=self.name)


@pytest.mark.parametrize(("as_standing", "gap_m"), [(True, (1.5, 3.0)), (False, (6.0, 7.5))])
def test_oncoming_driver_stops_short_of_the_egos_real_front(
    town: NetworkMap, tmp_path: object, as_standing: bool, gap_m: tuple[float, float]
) -> None:
    """An ego standing in the opposite lane is a car standing over its own footprint to SUMO's
    drivers: the oncoming one stops about its minGap (2.5 m) short of the ego's front. Placed by
    its front bumper as on any lane (``wrong_way_as_standing=False``), SUMO put its body 4.6 m
    further up that lane and the oncoming car stood ~7 m short."""
    oncoming = _oncoming_xml()
    path = kit.write_scenario(
        tmp_path,  # type: ignore[arg-type]
        "stand_in_opposite_lane",
        kit.ego_xml(kit.STREET, depart_pos=5.0),
        kit.stuck_xml("stuck", kit.STREET, STUCK_POS_M),
        oncoming,
    )
    config = replace(
        kit.quiet_config(max_steps=400), world=WorldConfig(wrong_way_as_standing=as_standing)
    )
    run = kit.run_scenario(town, path, _ShiftThenStand(), config=config)
    assert not COLLISIONS & set(run.infraction_types())
    last = run.records[-1].state
    onc = kit.actor(run.records[-1], "oncoming")
    assert onc is not None and onc.speed == 0.0 and last.ego.speed == 0.0
    assert last.ego.lane_id == f"{kit.STREET_OPPOSITE}_1"
    gap = kit.ego_frame(last.ego, onc.x, onc.y)[0] - 0.5 * (last.ego.length + onc.length)
    assert gap_m[0] < gap < gap_m[1]
