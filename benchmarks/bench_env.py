"""Environment throughput: gymnasium steps/s of defix_sumo/Route-v0 with the raster observation.

Random actions on a whole route (long_00, default background traffic), after a warm-up; each row
gives decisions/s (env.step calls) and simulation steps/s for one decision period. The target
is ≥ 800 simulation steps/s on one core (pin with taskset). Also times the frozen-feature
forward that train-rl adds per decision.

Usage: taskset -c 1 python benchmarks/bench_env.py [--steps 600] [--periods 1,5]
Writes benchmarks/results/env.json.
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

from defix_sumo.envs.driving import EnvConfig, RouteEnv
from defix_sumo.resources import project_root
from defix_sumo.runtime.episode import EpisodeConfig

ROOT = project_root()


def run(period: int, decisions: int, warmup: int = 20) -> dict:
    env = RouteEnv(
        [ROOT / "routes" / "long" / "long_00.rou.xml"],
        config=EnvConfig(decision_period=period, episode=EpisodeConfig(camera_every_n=0)),
    )
    rng = np.random.default_rng(0)
    env.reset(seed=0)
    sim0 = n = 0
    t0 = cpu0 = 0.0
    for i in range(warmup + decisions):
        if i == warmup:
            t0, cpu0 = time.perf_counter(), time.process_time()
            sim0 = env._episode.steps  # noqa: SLF001
        # mostly keep lane / brake so the ego stays on its route for the whole run
        action = int(rng.choice(4, p=[0.2, 0.05, 0.7, 0.05]))
        _, _, term, trunc, _ = env.step(action)
        n += 1
        if term or trunc:
            break
    elapsed, cpu = time.perf_counter() - t0, time.process_time() - cpu0
    sim = env._episode.steps - sim0  # noqa: SLF001
    env.close()
    return {
        "decision_period": period,
        "decisions": n - warmup,
        "sim_steps": sim,
        "decisions_per_s": (n - warmup) / elapsed,
        "sim_steps_per_s": sim / elapsed,
        "cpu_sim_steps_per_s": sim / cpu,
    }


def feature_forward_ms(repeats: int = 200) -> float:
    """Milliseconds of one frozen-IL-feature forward at batch 1 (random weights, 1 thread)."""
    import torch

    from defix_sumo.agents.dqn import FrozenFeatures
    from defix_sumo.agents.il_net import BrakeNet
    from defix_sumo.sensors.raster_config import CHANNELS, RasterConfig

    torch.set_num_threads(1)
    feats = FrozenFeatures(BrakeNet(in_channels=len(CHANNELS), image_size=RasterConfig().shape[1:]))
    x = (
        torch.randint(0, 255, (1, *RasterConfig().shape), dtype=torch.uint8),
        torch.zeros(1, 2),
        torch.zeros(1, 120),
    )
    for _ in range(20):
        feats(*x)
    t = time.perf_counter()
    for _ in range(repeats):
        feats(*x)
    return 1000 * (time.perf_counter() - t) / repeats


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("--steps", type=int, default=600, help="decisions per row")
    p.add_argument("--periods", default="1,5")
    p.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "env.json")
    args = p.parse_args()
    rows = [run(int(k), args.steps) for k in args.periods.split(",")]
    for r in rows:
        print(
            f"period {r['decision_period']}: {r['decisions_per_s']:7.1f} decisions/s "
            f"{r['sim_steps_per_s']:7.0f} sim steps/s (CPU {r['cpu_sim_steps_per_s']:.0f})"
        )
    fwd = feature_forward_ms()
    print(f"frozen IL feature forward: {fwd:.2f} ms")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        json.dumps(
            {
                "machine": platform.platform(),
                "processor": platform.processor(),
                "results": rows,
                "feature_forward_ms": fwd,
            },
            indent=2,
        )
    )


if __name__ == "__main__":
    main()
