"""Contact physics: the ego stops at what it hits (vehicles, static obstacles) instead of
passing through, the contact is scored once, and an agent that never brakes ends blocked."""

from __future__ import annotations

import math

import pytest
import sim_kit as kit

from defix_sumo.agents.autopilot import Autopilot
from defix_sumo.agents.baselines import CruiseAgent, SumoAgent
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.sim.contact import resolve_move
from defix_sumo.sim.infractions import overlapping
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.state import ActorState, EgoState

EGO = EgoState(x=0.0, y=0.0, yaw=0.0, speed=7.0, length=4.6, width=1.9, lane_id="l", edge_id="e")


def _actor(x: float, kind: str = "vehicle", y: float = 0.0, aid: str = "a") -> ActorState:
    return ActorState(aid, kind, x, y, 0.0, 0.0, 4.6, 1.9)


# ---------------------------------------------------------------------- the rule
def test_a_move_into_a_car_stops_at_the_last_free_pose() -> None:
    car = _actor(5.0)  # rear bumper at 2.7 m, ego front at 2.3 m: 0.4 m free
    moved = resolve_move(EGO, 0.35 + 0.35, 0.0, 0.0, 7.0, (car,))
    assert moved.contacts == (car,) and moved.speed == 0.0
    assert 0.35 < moved.x <= 0.4  # up to the bumper, not into it
    free = EgoState(**{**{f: getattr(EGO, f) for f in EGO.__slots__}, "x": moved.x})
    assert not overlapping(free, (car,)).any()


@pytest.mark.parametrize("kind", ["vehicle", "static"])
def test_vehicles_and_obstacles_block_walkers_do_not(kind: str) -> None:
    assert resolve_move(EGO, 1.0, 0.0, 0.0, 7.0, (_actor(5.0, kind),)).contacts
    walker = ActorState("p", "pedestrian", 3.0, 0.0, 0.0, 1.0, 0.5, 0.5)
    moved = resolve_move(EGO, 1.0, 0.0, 0.0, 7.0, (walker,))
    assert moved.contacts == () and (moved.x, moved.speed) == (1.0, 7.0)


def test_a_car_beside_the_path_does_not_block() -> None:
    assert resolve_move(EGO, 1.0, 0.0, 0.0, 7.0, (_actor(1.0, y=3.5),)).contacts == ()


def test_an_overlap_that_came_to_the_ego_blocks_only_moves_towards_it() -> None:
    rammer = _actor(-3.0)  # a car drove into the ego's rear
    assert overlapping(EGO, (rammer,)).any()
    away = resolve_move(EGO, 0.3, 0.0, 0.0, 6.0, (rammer,))
    assert away.contacts == () and away.x == 0.3
    back = resolve_move(EGO, -0.3, 0.0, 0.0, 6.0, (rammer,))
    assert back.contacts == (rammer,) and back.x == 0.0 and back.speed == 0.0


# ---------------------------------------------------------------------- in SUMO
@pytest.fixture(scope="module")
def obstacle_file(tmp_path_factory: pytest.TempPathFactory):  # noqa: ANN201
    def write(kind: str):  # noqa: ANN202
        return kit.write_scenario(
            tmp_path_factory.mktemp(kind),
            kind,
            kit.ego_xml(f"{kit.ARTERIAL} c1r2_c2r2", depart_pos=5.0),
            kit.stuck_xml("blocker", kit.ARTERIAL, 60.0, kind=kind),
        )

    return write


@pytest.mark.parametrize("kind", ["stuck_vehicle", "static_obstacle"])
def test_cruise_hits_once_then_stays_blocked(town: NetworkMap, obstacle_file, kind: str) -> None:
    run = kit.run_scenario(
        town, obstacle_file(kind), CruiseAgent(), config=kit.quiet_config(max_steps=5000)
    )
    result = run.result
    collision = "collision_vehicle" if kind == "stuck_vehicle" else "collision_static"
    assert run.infraction_types() == [collision, "agent_blocked"]
    assert result.termination == "agent_blocked"
    assert result.infractions[0]["other"] == "blocker"
    # it never got into the other's box, and its front stayed behind the blocker's rear
    for rec in run.records:
        blocker = kit.actor(rec, "blocker")
        if blocker is not None:
            assert kit.bumper_gap(rec.state.ego, blocker) > -0.05
    # the autopilot stops short of the same car: the cruise agent's RC is the autopilot's
    # plus at most the few metres of its stopping gap
    expert = kit.run_scenario(
        town, obstacle_file(kind), Autopilot(), config=kit.quiet_config(max_steps=5000)
    )
    assert expert.result.termination == "agent_blocked"
    route_m = result.length_m
    assert expert.result.rc <= result.rc <= expert.result.rc + 100.0 * 10.0 / route_m


def test_without_contact_physics_the_ego_drives_through(town: NetworkMap, obstacle_file) -> None:
    cfg = kit.quiet_config(max_steps=900)
    ghost = EpisodeConfig(
        world=cfg.world,
        traffic=cfg.traffic,
        camera_every_n=0,
        max_steps=900,
        contact_physics=False,
    )
    run = kit.run_scenario(town, obstacle_file("stuck_vehicle"), CruiseAgent(), config=ghost)
    assert "collision_vehicle" in run.infraction_types()
    assert run.result.rc > 50.0  # well past the car: the hole contact physics closes


def test_the_sumo_peer_drives_the_ego_itself(town: NetworkMap, obstacle_file) -> None:
    run = kit.run_scenario(
        town, obstacle_file("stuck_vehicle"), SumoAgent(), config=kit.quiet_config(max_steps=3000)
    )
    xs = [r.state.ego.x for r in run.records]
    speeds = [r.state.ego.speed for r in run.records]
    assert max(speeds) <= EpisodeConfig().control.cruise_speed_mps + 1e-6
    assert xs[-1] - xs[0] > 50.0  # it moved, along the arterial
    # two lanes a direction: SUMO's lane-change model passes the stuck car in the free lane
    assert "collision_vehicle" not in run.infraction_types()
    assert run.result.termination == "completed", run.result
    assert math.isfinite(run.result.ds)


def test_the_one_by_one_box_test_agrees_with_the_vectorised_one() -> None:
    """The plain-Python separating-axis test used for a few close actors decides as the
    vectorised one over random boxes (overlapping, touching, apart; with and without margin)."""
    import dataclasses

    import numpy as np

    from defix_sumo.sim.infractions import _overlapping_exact, _overlaps_one

    rng = np.random.default_rng(0)
    overlaps = 0
    for _ in range(5000):
        x, y, yaw = rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-math.pi, math.pi)
        ego = dataclasses.replace(EGO, x=float(x), y=float(y), yaw=float(yaw), length=4.5)
        ax, ay = rng.uniform(-6, 6, 2)
        length, width = rng.uniform(0.3, 6.0), rng.uniform(0.3, 2.5)
        actor = ActorState(
            "a", "vehicle", float(ax), float(ay), float(rng.uniform(-math.pi, math.pi)), 0.0,
            float(length), float(width),
        )  # fmt: skip
        margin = float(rng.choice([0.0, 0.5]))
        vectorised = bool(_overlapping_exact(ego, (actor,), margin)[0])
        assert _overlaps_one(ego, actor, margin) is vectorised
        overlaps += vectorised
    assert 500 < overlaps < 4500  # both outcomes well represented
