"""The gymnasium environments: contract, determinism, actions, success and failure."""

from __future__ import annotations

from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import defix_sumo.envs  # noqa: F401  (registers the ids)
from defix_sumo.agents.base import ACTION_NAMES
from defix_sumo.envs.driving import EnvConfig, action_decision
from defix_sumo.resources import project_root
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.sim.traffic import TrafficConfig

ROOT = project_root()
MINI = ROOT / "routes" / "mini" / "stuck_arterial.rou.xml"
QUIET = EnvConfig(
    episode=EpisodeConfig(camera_every_n=0, traffic=TrafficConfig(vehicles=0, pedestrians=0))
)


def test_actions_are_the_papers_high_level_commands() -> None:
    assert ACTION_NAMES == ("brake", "lane_left", "keep_lane", "lane_right")
    shifts = [(action_decision(a).brake, action_decision(a).lane_shift) for a in range(4)]
    assert shifts == [(True, 0), (False, +1), (False, 0), (False, -1)]
    assert action_decision(1, "rl:stuck").policy == "rl:stuck"


@pytest.mark.filterwarnings("ignore::UserWarning")
@pytest.mark.parametrize(
    ("env_id", "kwargs"),
    [
        ("defix_sumo/MiniScenario-v0", {}),
        ("defix_sumo/Route-v0", {"routes": str(ROOT / "routes" / "short" / "short_04.rou.xml")}),
    ],
)
def test_registered_envs_pass_the_gymnasium_checker(env_id: str, kwargs: dict) -> None:
    env = gym.make(env_id, **kwargs)
    check_env(env.unwrapped, skip_render_check=False)
    obs, _ = env.reset(seed=3)
    assert env.observation_space.contains(obs)
    assert set(obs) == {"raster", "target", "speed_history"}  # nothing privileged
    env.close()


def _rollout(seed: int, actions: list[int]) -> list[tuple]:
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(MINI))
    obs, info = env.reset(seed=seed)
    trace = [(info["start_m"], info["sumo_seed"], obs["raster"].tobytes(), obs["target"].tobytes())]
    for a in actions:
        obs, r, term, trunc, info = env.step(a)
        trace.append((r, term, trunc, obs["raster"].tobytes(), obs["speed_history"].tobytes()))
        if term or trunc:
            break
    env.close()
    return trace


def test_same_seed_same_episode_other_seed_other_start() -> None:
    actions = [2, 2, 1, 1, 1, 2, 0, 2, 3, 2]
    a, b = _rollout(7, actions), _rollout(7, actions)
    assert a == b
    assert _rollout(8, actions)[0][:2] != a[0][:2]


def _drive(env: gym.Env, policy) -> tuple[float, dict, bool, bool]:  # noqa: ANN001
    total = 0.0
    while True:
        state = env.unwrapped._episode.privileged_inputs.state
        obs, r, term, trunc, info = env.step(policy(state))
        total += r
        if term or trunc:
            return total, info, term, trunc


def test_lane_left_shifts_the_ego_one_lane_and_passing_the_stuck_car_succeeds() -> None:
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(MINI), config=QUIET)
    env.reset(seed=0)
    offsets = []
    for _ in range(12):  # 3 s of "lane left"
        env.step(1)
        offsets.append(env.unwrapped._episode.privileged_inputs.state.distance_to_route_m)
    assert 3.0 < offsets[-1] < 4.0  # one lane (3.5 m) left of the route
    total, info, term, trunc = _drive(env, lambda s: 1 if s.route_progress_m < 66.0 else 2)
    # success cuts the episode (truncated: the drive goes on, a learner bootstraps past it)
    assert trunc and not term and info["is_success"], info
    assert info["infractions"] == [] and total > 0
    assert info["reward_terms"]["success"] == env.unwrapped.config.success_bonus > 0
    env.close()


def test_passing_and_rejoining_pays_more_than_braking_or_staying_a_lane_over() -> None:
    """The reward must rank the three ways of meeting a stuck car the way the task does.

    Compared per simulation step: success truncates the episode (the drive, and its reward, go
    on), so raw episode sums would favour whatever lasts longest.
    """
    returns = {}
    policies = {
        "overtake": lambda s: 1 if s.route_progress_m < 66.0 else 2,
        "stay_left": lambda s: 1,
        "brake": lambda s: 0,
    }
    for name, policy in policies.items():
        env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(MINI), config=QUIET)
        env.reset(seed=0)
        total, info, _, _ = _drive(env, policy)
        returns[name] = total / info["sim_steps"]
        env.close()
    # staying a lane over is not paid for by the along-route progress term (the paper's
    # Euclidean δ paid it more than rejoining)
    assert returns["overtake"] > returns["stay_left"] > returns["brake"], returns


def test_keeping_the_lane_behind_a_stuck_car_is_a_terminated_collision() -> None:
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(MINI), config=QUIET)
    env.reset(seed=0)
    total, info, term, trunc = _drive(env, lambda s: 2)
    assert term and not trunc and not info["is_success"]
    assert info["infractions"] == ["collision_vehicle"]
    assert info["reward_terms"]["collision"] == -1500.0 and total < 0
    env.close()


def test_braking_until_the_limit_is_truncated() -> None:
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(MINI), config=QUIET)
    env.reset(seed=0)
    _, info, term, trunc = _drive(env, lambda s: 0)
    assert trunc and not term and not info["is_success"]
    assert info["sim_steps"] == 250 and info["termination"] == "max_steps"
    env.close()


def test_route_env_refuses_nothing_and_mini_env_refuses_plain_routes(tmp_path: Path) -> None:
    with pytest.raises(ValueError, match="not mini-scenarios"):
        gym.make("defix_sumo/MiniScenario-v0", scenarios=str(ROOT / "routes" / "short"))
    env = gym.make("defix_sumo/Route-v0", routes="short", config=QUIET)
    assert len(env.unwrapped.scenarios) == 32
    env.close()


def test_a_bad_mini_scenario_names_the_param(tmp_path: Path) -> None:
    from defix_sumo.sim.scenario_file import ScenarioError

    bad = tmp_path / "bad.rou.xml"
    bad.write_text(MINI.read_text().replace('value="250"', 'value="many"'))
    with pytest.raises(ScenarioError, match="defix.mini.max_steps"):
        gym.make("defix_sumo/MiniScenario-v0", scenarios=str(bad))


def test_render_gives_a_colour_frame() -> None:
    env = gym.make("defix_sumo/MiniScenario-v0", render_mode="rgb_array", config=QUIET)
    env.reset(seed=1)
    env.step(2)
    frame = env.render()
    assert frame.dtype == np.uint8 and frame.ndim == 3 and frame.shape[2] == 3
    assert frame.std() > 0
    env.close()


def test_a_start_that_is_over_at_once_is_drawn_again_then_refused(tmp_path: Path) -> None:
    """A reset never hands a learner an episode that already ended (a car where the ego appears)."""
    from defix_sumo.envs.driving import RESET_ATTEMPTS

    blocked = tmp_path / "blocked.rou.xml"
    # the stuck car's front at 43 m: every start in 38-45 m overlaps it
    blocked.write_text(MINI.read_text().replace('departPos="60.0"', 'departPos="43.0"'))
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(blocked), config=QUIET)
    with pytest.raises(RuntimeError, match=f"{RESET_ATTEMPTS} starts in a row"):
        env.reset(seed=0)
    env.close()
    # the bundled mini never needs a second draw, so the redraw loop leaves seeds as they were
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(MINI), config=QUIET)
    _, info = env.reset(seed=3)
    assert not env.unwrapped._episode.done and 38.0 <= info["start_m"] <= 45.0
    env.close()


def test_passing_over_the_sidewalk_ends_the_episode_off_the_road() -> None:
    """ "Lane right" from the rightmost lane is the sidewalk: a failure, not a way past the car."""
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(MINI), config=QUIET)
    env.reset(seed=0)
    total, info, term, trunc = _drive(env, lambda s: 3)
    assert term and not trunc and not info["is_success"]
    assert info["termination"] == "off_road" and info["reward_terms"]["off_road"] == -1500.0
    env.close()


def test_approach_starts_are_moving_and_farther_back_than_the_minis_own() -> None:
    from dataclasses import replace

    from defix_sumo.sim.mini_scenario import mini_spec
    from defix_sumo.sim.network import NetworkMap
    from defix_sumo.sim.scenario_file import load_scenario

    spec = mini_spec(load_scenario(MINI, NetworkMap(ROOT / "networks" / "town05.net.xml")))
    assert spec is not None
    env = gym.make(
        "defix_sumo/MiniScenario-v0", scenarios=str(MINI), config=replace(QUIET, approach_share=1.0)
    )
    try:
        for seed in (0, 1):
            _, info = env.reset(seed=seed)
            back = spec.spot_progress_m - info["start_m"]
            assert 15.0 <= back <= 25.0
            assert env.unwrapped._episode.privileged_inputs.state.ego.speed > 5.0
    finally:
        env.close()
    lo, hi = spec.start_range_m()
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=str(MINI), config=QUIET)
    try:
        _, info = env.reset(seed=0)
        assert lo <= info["start_m"] <= hi  # share 0: the mini's own start, at rest
        assert env.unwrapped._episode.privileged_inputs.state.ego.speed < 0.5
    finally:
        env.close()
