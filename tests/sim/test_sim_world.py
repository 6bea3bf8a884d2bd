"""World and ScenarioDirector driven directly: ego placement, lane mapping, actor spawning."""

from __future__ import annotations

import math

import libsumo
import pytest
import sim_kit as kit

from defix_sumo.sim.director import ScenarioDirector
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.world import EGO_ID, World


def test_ego_is_placed_exactly_and_mapped_onto_the_lane_it_covers(
    town: NetworkMap, scenario_file: object
) -> None:
    path = scenario_file(  # type: ignore[operator]
        "place", kit.ego_xml(kit.STREET, depart_pos=20.0), kit.stuck_xml("stuck", kit.STREET, 100.0)
    )
    scenario = load_scenario(path, town)
    with World(town, scenario, seed=0) as world:
        state = world.start()
        director = ScenarioDirector(world)
        director.update(0.0, 0.0)
        assert state.ego.lane_id == f"{kit.STREET}_1"
        # the start pose is the depart position, centre = front bumper − half a length
        assert state.ego.x == pytest.approx(191.5 + 20.0 - 2.3, abs=1e-6)
        assert state.ego.y == pytest.approx(168.25, abs=1e-6)
        assert state.ego.yaw == pytest.approx(0.0, abs=1e-9)

        poses = [
            (230.0, 168.25, f"{kit.STREET}_1", (kit.STREET,)),  # own lane
            (240.0, 171.75, f"{kit.STREET_OPPOSITE}_1", None),  # opposite lane, heading east
            (250.0, 168.25, f"{kit.STREET}_1", (kit.STREET,)),  # back: route repaired
        ]
        for x, y, lane, route in poses:
            world.place_ego(x, y, 0.0, 5.0)
            world.step()
            state = world.state()
            fx, fy = libsumo.vehicle.getPosition(EGO_ID)
            assert (fx, fy) == pytest.approx((x + 2.3, y), abs=1e-6)
            assert libsumo.vehicle.getAngle(EGO_ID) == pytest.approx(90.0, abs=1e-6)
            assert state.ego.lane_id == lane
            assert (state.ego.x, state.ego.y, state.ego.speed) == (x, y, 5.0)
            if route is not None:
                assert tuple(libsumo.vehicle.getRoute(EGO_ID)) == route
            assert state.on_route_lanes == lane.startswith(kit.STREET + "_")
        # the stuck car was spawned by the director, stands still and is labelled
        stuck = next(a for a in state.actors if a.actor_id == "stuck")
        assert stuck.role == "stuck_vehicle" and stuck.kind == "vehicle"
        assert stuck.x == pytest.approx(191.5 + 100.0 - 2.3, abs=0.05)
        for _ in range(40):
            world.place_ego(250.0, 168.25, 0.0, 0.0)
            world.step()
        assert libsumo.vehicle.getSpeed("stuck") == 0.0
        assert libsumo.vehicle.getLanePosition("stuck") == pytest.approx(100.0, abs=0.05)


def test_lane_line_projects_onto_a_lane_and_walks_along_it(town: NetworkMap) -> None:
    """The opposite lane of the test street runs west at y = 171.75 from x = 342.5."""
    line = town.lane_line(f"{kit.STREET_OPPOSITE}_1")
    assert line.width_m == pytest.approx(3.5)
    assert town.lane_line(f"{kit.STREET_OPPOSITE}_1") is line  # built once
    s, off, yaw = line.project(300.0, 168.25)  # a point on the ego's lane, 3.5 m to the side
    assert s == pytest.approx(342.5 - 300.0, abs=1e-6)
    assert off == pytest.approx(3.5, abs=1e-6)
    assert math.cos(yaw) == pytest.approx(-1.0)
    x, y, yaw_at = line.point_at(s + 4.6)
    assert (x, y) == pytest.approx((300.0 - 4.6, 171.75), abs=1e-6)
    assert yaw_at == pytest.approx(yaw)
    assert line.point_at(-5.0)[:2] == pytest.approx(line.points[0])  # clamped to the lane
    assert line.point_at(1e6)[:2] == pytest.approx(line.points[-1])
    assert line.point_at(1e6)[2] == pytest.approx(yaw)  # the heading at the very end too


def test_world_reports_a_junction_stop_line_and_its_signal(
    town: NetworkMap, scenario_file: object
) -> None:
    path = scenario_file("signal", kit.ego_xml("mid_r3_d_c4r3 c4r3_c3r3", depart_pos=10.0))  # type: ignore[operator]
    scenario = load_scenario(path, town)
    with World(town, scenario, seed=0) as world:
        world.start()
        state = world.state(progress_m=10.0 - 2.3)  # the ego centre along its route
        tls = state.next_tls
        assert tls is not None
        stop = world.route.stop_lines[0]
        assert (tls.tls_id, tls.link_index) == (stop.tls_id, stop.link_index)
        assert (
            tls.state == libsumo.trafficlight.getRedYellowGreenState(stop.tls_id)[stop.link_index]
        )
        # distance from the front bumper to the lane end, as SUMO measures it to its next light
        sumo_next = libsumo.vehicle.getNextTLS(EGO_ID)[0]
        assert sumo_next[0] == stop.tls_id and sumo_next[1] == stop.link_index
        assert tls.distance_m == pytest.approx(sumo_next[2], abs=0.5)
        assert math.isfinite(tls.distance_m) and tls.distance_m > 0


def test_a_second_world_replaces_the_first_and_closing_the_first_spares_it(
    town: NetworkMap, scenario_file
) -> None:
    """libsumo runs one simulation per process: the replaced world must neither step on the
    new simulation nor close it (the gym checker builds a second env in-process)."""
    from defix_sumo.sim.world import SimulationError

    path = scenario_file("two_worlds", kit.ego_xml(kit.ARTERIAL))
    first = World(town, load_scenario(path, town), seed=0)
    first.start()
    second = World(town, load_scenario(path, town), seed=1)
    second.start()
    with pytest.raises(SimulationError, match="replaced"):
        first.step()
    first.close()
    second.step()  # still running
    assert second.step_index == 1
    second.close()
