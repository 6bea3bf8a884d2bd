"""Greedy evaluation of a DQN policy on mini-scenarios: the success rate a checkpoint is kept by.

Runs in the calling process (or in :mod:`~defix_sumo.stage2.background_eval`'s workers), never
through the collector: evaluation must not explore and must not touch the replay buffer.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import torch

from defix_sumo.agents.dqn import DQNPolicyNet
from defix_sumo.stage2.rl_config import OBS_KEYS, TrainRLConfig, env_config


def evaluate_greedy(
    policy: DQNPolicyNet,
    scenarios: Sequence[Path],
    cfg: TrainRLConfig,
    seeds: Sequence[int],
) -> dict[str, float]:
    """Greedy success rate of ``policy`` on the scenarios, one episode per seed."""
    return summarise_episodes(greedy_episodes(policy, scenarios, cfg, seeds))


def greedy_episodes(
    policy: DQNPolicyNet,
    scenarios: Sequence[Path],
    cfg: TrainRLConfig,
    seeds: Sequence[int],
) -> dict[str, list[float]]:
    """Each seed's greedy episode: ``success`` (0/1), ``return`` and ``length`` [decisions].

    Runs in the calling process (the Q-head argmax on the env's own observations), not through
    the collector: evaluation must not explore and must not touch the replay buffer. Each
    episode is fixed by its seed alone, so seeds can be split over processes. The global torch
    and numpy RNG states are restored afterwards, so whether a trainer evaluates in its own
    process or in another one does not change what it samples next.
    """
    numpy_state = np.random.get_state()
    with torch.random.fork_rng(devices=[]):
        try:
            return _greedy_episodes(policy, scenarios, cfg, seeds)
        finally:
            np.random.set_state(numpy_state)


def summarise_episodes(episodes: dict[str, list[float]]) -> dict[str, float]:
    """The evaluation's figures from its episodes (:func:`greedy_episodes`)."""
    return {
        "success_rate": float(np.mean(episodes["success"])),
        "return": float(np.mean(episodes["return"])),
        "length": float(np.mean(episodes["length"])),
        "episodes": float(len(episodes["success"])),
    }


def _greedy_episodes(
    policy: DQNPolicyNet,
    scenarios: Sequence[Path],
    cfg: TrainRLConfig,
    seeds: Sequence[int],
) -> dict[str, list[float]]:
    from defix_sumo.envs.driving import MiniScenarioEnv

    env = MiniScenarioEnv(list(scenarios), net=cfg.net_file, config=env_config(cfg))
    episodes: dict[str, list[float]] = {"success": [], "return": [], "length": []}
    try:
        for seed in seeds:
            obs, _ = env.reset(seed=int(seed))
            total, n = 0.0, 0
            while True:
                with torch.no_grad():
                    q = policy(*(torch.from_numpy(np.asarray(obs[k]))[None] for k in OBS_KEYS))
                obs, reward, terminated, truncated, info = env.step(int(q.argmax(-1)[0]))
                total += float(reward)
                n += 1
                if terminated or truncated:
                    break
            episodes["success"].append(float(bool(info["is_success"])))
            episodes["return"].append(total)
            episodes["length"].append(float(n))
    finally:
        env.close()
    return episodes
