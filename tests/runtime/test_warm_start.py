"""Warm towns saved once and restored (runtime/warm_start.py): same episode, cheaper reset."""

from __future__ import annotations

import shutil
from pathlib import Path

import libsumo
import numpy as np
import pytest

from defix_sumo.envs.driving import EnvConfig, MiniScenarioEnv, action_decision
from defix_sumo.resources import project_root, resolve_network
from defix_sumo.runtime.episode import EgoStart, Episode, EpisodeConfig
from defix_sumo.runtime.warm_start import WarmStarts, _rebase_rng_counts, _rng_counts
from defix_sumo.sim.director import ScenarioDirector
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.traffic import BackgroundTraffic, TrafficConfig
from defix_sumo.sim.world import World

ROOT = project_root()
MINIS = ROOT / "models" / "defix" / "minis"
STUCK = MINIS / "stuck_vehicle" / "f002_agent_blocked_train_00_stuck_vehicle_1.rou.xml"
"""A mined stuck-car mini whose warm-up has a car overtaking the stuck one over the opposite
lane: the state SUMO 1.28 crashed on before those cars were replaced."""
WALKER = MINIS / "jaywalker" / "f018_collision_pedestrian_train_37_jaywalker_1.rou.xml"
ACTIONS = [2] * 6 + [1] * 14 + [2] * 10 + [0] * 4
"""Decisions held 5 steps each: keep, pull out, keep, brake."""


@pytest.fixture(scope="module")
def network() -> NetworkMap:
    return NetworkMap(resolve_network(None))


def _trace(network: NetworkMap, mini: Path, seed: int, warm: WarmStarts | None) -> list[tuple]:
    """The ego and every actor around it, step by step, over :data:`ACTIONS`."""
    scenario = load_scenario(mini, network)
    spec = mini_spec(scenario)
    assert spec is not None
    lo, hi = spec.start_range_m()
    start = EgoStart(0.5 * (lo + hi), spec.start_speed_mps)
    episode = Episode(
        network,
        scenario,
        seed,
        EpisodeConfig(camera_every_n=0),
        start=start,
        mini=spec,
        warm_starts=warm,
    )
    episode.reset()
    trace: list[tuple] = []
    for action in ACTIONS:
        for _ in range(5):
            outcome = episode.step(action_decision(action))
            state = episode.privileged_inputs.state
            actors = tuple((a.actor_id, a.x, a.y, a.speed) for a in state.actors)
            trace.append((state.ego.x, state.ego.y, actors, outcome.termination))
            if outcome.done:
                break
        if outcome.done:
            break
    episode.close()
    return trace


@pytest.mark.parametrize("mini", [STUCK, WALKER], ids=["stuck_vehicle", "jaywalker"])
def test_a_restored_episode_is_the_first_one_of_its_key_whatever_ran_before(
    network: NetworkMap, mini: Path
) -> None:
    warm = WarmStarts()
    first = _trace(network, mini, 3, warm)
    again = _trace(network, mini, 3, warm)
    assert (warm.saved, warm.restored) == (1, 2)
    assert again == first
    # another process history: other keys warmed up and restored before this one
    other = WarmStarts()
    _trace(network, WALKER if mini == STUCK else STUCK, 4, other)
    _trace(network, mini, 5, other)
    assert _trace(network, mini, 3, other) == first
    warm.close()
    other.close()


def test_the_restored_stuck_car_stays_stopped(network: NetworkMap) -> None:
    # SUMO's saved state holds no TraCI hold (speed mode, set speed): the director puts it back
    warm = WarmStarts()
    _trace(network, STUCK, 3, warm)
    trace = _trace(network, STUCK, 3, warm)
    stuck = [a for step in trace for a in step[2] if a[0] == "stuck_vehicle_1"]
    assert len(stuck) > 20
    assert {round(a[1], 6) for a in stuck} == {round(stuck[0][1], 6)}
    assert max(a[3] for a in stuck) == 0.0
    warm.close()


def test_a_saved_warm_up_holds_no_car_sumo_cannot_restore(network: NetworkMap) -> None:
    scenario = load_scenario(STUCK, network)
    world = World(network, scenario, seed=3)
    traffic = BackgroundTraffic(network, TrafficConfig(), seed=3)
    seen: dict[str, int] = {}

    def warm_up() -> None:
        ScenarioDirector(world).update(0.0, 0.0)  # the stuck car: others overtake it
        traffic.populate()
        traffic.warm_up()
        before = len(traffic.ids())
        seen.update(gone=len(traffic.replace_unrestorable()), before=before)
        seen["after"] = len(traffic.ids())
        for vid in libsumo.vehicle.getIDList():
            road = libsumo.vehicle.getRoadID(vid)
            if vid not in traffic.ids() or not road:
                continue  # the stuck car; a replacement not inserted yet
            assert not road.startswith(":"), vid
            assert libsumo.vehicle.getLanePosition(vid) >= libsumo.vehicle.getLength(vid), vid
            assert road in libsumo.vehicle.getRoute(vid), vid

    try:
        world.start(before_ego=warm_up, ego_time_s=traffic.warmup_end_s())
    finally:
        world.close()
    assert seen["gone"] > 0  # the town's 60 cars always have some over a lane boundary
    assert seen["after"] == seen["before"]  # each replaced elsewhere


def test_rng_counters_are_rebased_to_the_simulations_own_draws() -> None:
    saved = (
        '<snapshot><rngState default="120" routeHandler="9" device="0">\n'
        '<rngLane index="0" state="70"/>\n<rngLane index="1" state="3"/>\n</rngState>'
    )
    start = _rng_counts(
        '<rngState default="100" routeHandler="4" device="0"><rngLane index="0" state="60"/>'
    )
    rebased = _rebase_rng_counts(saved, start)
    assert _rng_counts(rebased) == {
        "default": 20,
        "routeHandler": 5,
        "device": 0,
        "lane.0": 10,
        "lane.1": 3,
    }


def test_the_key_changes_with_the_scenario_the_seed_and_the_options(
    network: NetworkMap, tmp_path: Path
) -> None:
    scenario = load_scenario(STUCK, network)
    base = WarmStarts.key(scenario, 3, (TrafficConfig(),), network.path)
    assert WarmStarts.key(scenario, 3, (TrafficConfig(),), network.path) == base
    assert WarmStarts.key(scenario, 4, (TrafficConfig(),), network.path) != base
    assert WarmStarts.key(scenario, 3, (TrafficConfig(vehicles=59),), network.path) != base
    edited = tmp_path / STUCK.name
    shutil.copy(STUCK, edited)
    edited.write_text(edited.read_text().replace('departPos="20.0"', 'departPos="21.0"'))
    assert (
        WarmStarts.key(load_scenario(edited, network), 3, (TrafficConfig(),), network.path) != base
    )


def _env_trace(seed: int, pool: int, resets: int) -> list[tuple]:
    files = sorted((MINIS / "stuck_vehicle").glob("*.rou.xml"))[:3]
    env = MiniScenarioEnv(files, config=EnvConfig(warm_pool=pool))
    out = []
    try:
        obs, info = env.reset(seed=seed)
        for _ in range(resets):
            out.append((info["scenario"], info["start_m"], info["sumo_seed"], obs["raster"].sum()))
            for action in (2, 1, 1, 2):
                obs, _, term, trunc, _ = env.step(action)
                if term or trunc:
                    break
            obs, info = env.reset()
    finally:
        env.close()
    return out


def test_a_warm_pool_env_draws_its_seeds_from_the_pool_and_repeats_with_its_seed() -> None:
    a = _env_trace(7, pool=2, resets=6)
    assert _env_trace(7, pool=2, resets=6) == a
    assert len({s for _, _, s, _ in a}) <= 2
    assert len({start for _, start, _, _ in a}) == 6  # the start is drawn at every reset
    assert _env_trace(8, pool=2, resets=6) != a


def test_greedy_evaluations_never_use_the_pool() -> None:
    from defix_sumo.stage2.rl_config import TrainRLConfig, env_config

    cfg = TrainRLConfig(warm_pool=8)
    assert env_config(cfg, training=True).warm_pool == 8
    assert env_config(cfg).warm_pool == 0
    assert np.isfinite(cfg.warm_pool)
