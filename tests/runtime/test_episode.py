"""The steppable Episode: the one per-step loop, driven from outside.

The pinned numbers are the autopilot's results on two `short` routes, seed 0: a regression pin
of the world (``evaluate --agent autopilot --routes short --limit 8 --seeds 0``). They move only
when the world does on purpose; the last move: background traffic flowing when the ego starts
(vehicles inserted at their lane's safe speed, a 20 s warm-up before the ego; short_03 blocked
at 263.8 s instead of 214.0 s, short_04 completed in 53.0 s instead of 52.9 s). CHANGELOG.md
keeps the list of moves.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from defix_sumo.agents.autopilot import Autopilot
from defix_sumo.agents.base import Decision, PrivilegedInputs, SensorObservation
from defix_sumo.config import from_dict
from defix_sumo.resources import project_root
from defix_sumo.runtime.episode import EgoStart, Episode, EpisodeConfig, run_route
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario

ROOT = project_root()
SHORT = ROOT / "routes" / "short"

PINNED = {
    # route: (steps, rc, is, termination, sim_time_s, [(infraction, time_s, x, y)])
    "short_03": (
        5275,
        65.087,
        1.0,
        "agent_blocked",
        263.8,
        [("agent_blocked", 263.8, 650.073, 355.319)],
    ),  # noqa: E501
    "short_04": (1059, 100.0, 1.0, "completed", 53.0, []),
}


@pytest.fixture(scope="module")
def town() -> NetworkMap:
    return NetworkMap(ROOT / "networks" / "town05.net.xml")


@pytest.mark.parametrize("route", sorted(PINNED))
def test_autopilot_results_unchanged_by_the_stepping_refactor(town: NetworkMap, route: str) -> None:
    result = run_route(town, load_scenario(SHORT / f"{route}.rou.xml", town), Autopilot(), 0)
    steps, rc, is_, termination, sim_time, infractions = PINNED[route]
    assert (result.steps, result.rc, result.is_, result.termination) == (
        steps,
        rc,
        is_,
        termination,
    )
    assert result.sim_time_s == sim_time
    got = [(i["type"], i["time_s"], i["x"], i["y"]) for i in result.infractions]
    assert got == infractions


QUIET = from_dict(EpisodeConfig, {"max_steps": 60, "traffic": {"vehicles": 0, "pedestrians": 0}})


def test_episode_steps_from_outside_and_hands_learned_agents_sensors_only(
    town: NetworkMap,
) -> None:
    episode = Episode(town, load_scenario(SHORT / "short_04.rou.xml", town), 0, QUIET)
    obs = episode.reset()
    assert isinstance(obs, SensorObservation)
    assert obs.raster is not None and obs.raster.dtype == np.uint8 and obs.raster.ndim == 3
    assert obs.target_ego.shape == (2,) and obs.speed_history.shape == (120,)
    learned = type("Learned", (), {"privileged": False})()
    privileged = type("Expert", (), {"privileged": True})()
    assert episode.inputs_for(learned) is episode.observation
    assert isinstance(episode.inputs_for(privileged), PrivilegedInputs)
    outcomes = []
    while not episode.done:
        outcomes.append(episode.step(Decision(brake=False)))
    result = episode.result()
    assert result.termination == "max_steps" and result.steps == 60 == len(outcomes)
    assert outcomes[-1].done and outcomes[-1].termination == "max_steps"
    assert not any(o.done for o in outcomes[:-1])
    # driving on an empty road: positive speed reward, nothing negative
    assert outcomes[-1].reward_terms["speed_free"] > 0 and outcomes[-1].reward > 0
    assert outcomes[-1].observation.speed_history[-1] > 0
    with pytest.raises(RuntimeError, match="finished episode"):
        episode.step(Decision(brake=False))


def test_episode_can_start_mid_route_with_a_speed(town: NetworkMap) -> None:
    scenario = load_scenario(SHORT / "short_04.rou.xml", town)
    episode = Episode(
        town, scenario, 0, QUIET, needs_raster=False, start=EgoStart(progress_m=120.0, speed_mps=5)
    )
    obs = episode.reset()
    assert obs.raster is None  # no sensor asked for
    first = episode.privileged_inputs.state
    assert first.route_progress_m == pytest.approx(120.0, abs=1.0)
    assert first.ego.speed == pytest.approx(5.0)
    assert first.distance_to_route_m < 0.5
    episode.step(Decision(brake=False))
    assert episode.privileged_inputs.state.route_progress_m > first.route_progress_m
    episode.close()


def test_a_closed_episode_keeps_its_result_and_log(town: NetworkMap, tmp_path: Path) -> None:
    from defix_sumo.record.reader import read_log

    log = tmp_path / "e.mcap"
    episode = Episode(town, load_scenario(SHORT / "short_04.rou.xml", town), 0, QUIET, log_path=log)
    episode.reset()
    for _ in range(10):
        episode.step(Decision(brake=False))
    episode.close()
    result = episode.result()
    assert result.termination == "interrupted" and result.steps == 10
    assert read_log(log).complete


def test_a_looping_route_is_not_completed_at_step_0(town: NetworkMap) -> None:
    """Regression: the town's routes return near their start; a whole-route search placed an
    ego whose centre lay behind the route's first point at the goal: RC 100 at step 0.

    Scenario files can no longer ask for such an ego (sizes are validated), so the episode is
    built around a 40 m ego directly.
    """
    scenario = load_scenario(SHORT / "short_00.rou.xml", town)
    scenario = dataclasses.replace(scenario, ego=dataclasses.replace(scenario.ego, length_m=40.0))
    episode = Episode(town, scenario, 0, QUIET, needs_raster=False)
    episode.reset()
    assert not episode.done
    assert episode.privileged_inputs.state.route_progress_m < 10.0
    episode.close()
    assert episode.result().rc < 1.0


@pytest.mark.parametrize("route", ["short_03", "short_04"])
def test_brake_agreement_scores_the_agents_brakes_against_the_autopilots_rules(
    town: NetworkMap, route: str
) -> None:
    from defix_sumo.agents.baselines import CruiseAgent

    scenario = load_scenario(SHORT / f"{route}.rou.xml", town)
    config = EpisodeConfig(max_steps=900)
    expert = run_route(town, scenario, Autopilot(), 0, config).brake_agreement
    cruise = run_route(town, scenario, CruiseAgent(), 0, config).brake_agreement
    assert expert is not None and cruise is not None
    # the autopilot brakes by the very rules the metric applies: full agreement
    assert expert["expert_brakes"] > 0
    assert expert["expert_brakes"] == expert["agent_brakes"] == expert["both_brake"]
    # the never-braking peer meets hazards while moving and brakes for none
    assert cruise["expert_brakes"] > 0 and cruise["agent_brakes"] == 0
    assert all(braked == 0 for _fired, braked in cruise["by_kind"].values())
    assert 0 < cruise["moving_steps"] <= 900
