"""Same seed, same world; another seed, other background traffic."""

from __future__ import annotations

import libsumo
import sim_kit as kit

from defix_sumo.agents.autopilot import Autopilot
from defix_sumo.sim.network import NetworkMap

STEPS = 300


def _everything(record: object) -> tuple:
    """Every vehicle and person in the whole simulation, not only those near the ego."""
    vehicles = tuple(
        (v, libsumo.vehicle.getPosition(v), libsumo.vehicle.getSpeed(v))
        for v in sorted(libsumo.vehicle.getIDList())
    )
    persons = tuple((p, libsumo.person.getPosition(p)) for p in sorted(libsumo.person.getIDList()))
    return vehicles, persons


def _trajectory(town: NetworkMap, path: object, seed: int) -> tuple[list, list]:
    run = kit.run_scenario(
        town,
        path,  # type: ignore[arg-type]
        Autopilot(),
        seed=seed,
        config=kit.quiet_config(max_steps=STEPS, vehicles=20, pedestrians=10),
        probe=_everything,
    )
    assert run.result.steps == STEPS and run.result.failed == ""
    ego = [(r.state.ego.x, r.state.ego.y, r.state.ego.yaw, r.state.ego.speed) for r in run.records]
    actors = [r.state.actors for r in run.records]
    return list(zip(ego, actors, strict=True)), run.probes


def test_same_seed_same_trajectory_other_seed_other_traffic(
    town: NetworkMap, scenario_file: object
) -> None:
    path = scenario_file(  # type: ignore[operator]
        "determinism",
        kit.ego_xml(f"{kit.ARTERIAL} c1r2_c2r2", depart_pos=5.0),
        kit.stuck_xml("stuck", "c1r2_c2r2", 60.0),
    )
    first, world_a = _trajectory(town, path, seed=3)
    again, world_b = _trajectory(town, path, seed=3)
    other, world_c = _trajectory(town, path, seed=4)

    assert len(first) == STEPS
    assert first == again  # ego poses and the actor states seen, step by step, bit for bit
    assert world_a == world_b
    assert any(actors for _, actors in first), "no actor was ever near the ego"

    background = [
        {v: pos for v, pos, _ in vehicles if v.startswith("bg_")} for vehicles, _ in world_a
    ]
    background_other = [
        {v: pos for v, pos, _ in vehicles if v.startswith("bg_")} for vehicles, _ in world_c
    ]
    assert background[-1] and background_other[-1]
    assert background != background_other
    assert background[-1] != background_other[-1]
    # the scenario itself does not depend on the seed
    stuck = [a for a in first[0][1] if a.actor_id == "stuck"]
    stuck_other = [a for a in other[0][1] if a.actor_id == "stuck"]
    assert stuck == stuck_other
