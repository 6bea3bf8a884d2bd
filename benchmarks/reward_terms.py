"""What the reward pays a fixed drive through a mini: each term summed over the episode.

    python benchmarks/reward_terms.py MINI.rou.xml [MINI ...] [--seed 0] [--plan pull-out|brake]
        [--config RL.yaml]

``pull-out``: *lane left* at the first decision, then *keep lane* (the start of a pass);
``brake``: *brake* throughout. The terms are ``sim/reward.py``'s (``REWARD_TERMS``), in the
units the trainer sees before ``reward_scale``, with the reward weights of ``--config`` (a
``train-rl`` config; default ``configs/rl.yaml``). Use it to read what a policy is paid for: the
sign of ``speed_hazard`` against ``speed_stuck`` says whether driving on is charged or paid.
"""

from __future__ import annotations

import argparse
import collections
from pathlib import Path


def main() -> None:
    import gymnasium as gym

    import defix_sumo.envs  # noqa: F401  (registers the ids)
    from defix_sumo.agents.base import ACTION_NAMES
    from defix_sumo.stage2.rl_config import TrainRLConfig, env_config

    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("minis", type=Path, nargs="+")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--plan", choices=("pull-out", "brake"), default="pull-out")
    p.add_argument("--config", type=Path, help="a train-rl config (default: configs/rl.yaml)")
    args = p.parse_args()
    cfg = TrainRLConfig.load(args.config)
    brake, left, keep = (ACTION_NAMES.index(a) for a in ("brake", "lane_left", "keep_lane"))
    for mini in args.minis:
        env = gym.make(
            "defix_sumo/MiniScenario-v0", scenarios=str(mini), config=env_config(cfg, training=True)
        )
        env.reset(seed=args.seed)
        terms: collections.Counter[str] = collections.Counter()
        total, decisions, done, info = 0.0, 0, False, {}
        while not done:
            action = brake if args.plan == "brake" else (left if decisions == 0 else keep)
            _, reward, terminated, truncated, info = env.step(action)
            total += float(reward)
            decisions += 1
            terms.update(info.get("reward_terms") or {})
            done = terminated or truncated
        env.close()
        shown = ", ".join(f"{k} {v:+.1f}" for k, v in terms.items() if v)
        ended = info.get("termination")
        print(f"{mini.name}: {decisions} decisions, {ended}, R {total:+.1f} ({shown})")


if __name__ == "__main__":
    main()
