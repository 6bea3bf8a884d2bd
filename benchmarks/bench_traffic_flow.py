"""Is the town flowing when the ego starts, and what does the warm-up cost?

Drives the autopilot over the first N `short` routes (seed 0, default traffic) and reports the
mean speed of the background vehicles the ego sees (its 50 m context) in each of its first six
seconds and over seconds 30-90, and the warm-up's wall time as a share of the route's.

Usage: python benchmarks/bench_traffic_flow.py [--routes 12] [--warmup-s 20]
Writes benchmarks/results/traffic_flow.json. Run on a quiet machine (one process, one core).
"""

from __future__ import annotations

import argparse
import json
import platform
import time
from pathlib import Path

import numpy as np

from defix_sumo.agents.autopilot import Autopilot
from defix_sumo.resources import project_root
from defix_sumo.runtime.episode import Episode, EpisodeConfig
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.traffic import BackgroundTraffic, TrafficConfig

ROOT = project_root()
STEPS_PER_S = 20


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--routes", type=int, default=12)
    parser.add_argument("--warmup-s", type=float, default=TrafficConfig().warmup_s)
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    args = parser.parse_args()

    warmups: list[float] = []
    original = BackgroundTraffic.warm_up

    def timed(self: BackgroundTraffic) -> None:
        t0 = time.perf_counter()
        original(self)
        warmups.append(time.perf_counter() - t0)

    BackgroundTraffic.warm_up = timed  # type: ignore[method-assign]
    net = NetworkMap(ROOT / "networks" / "town05.net.xml")
    routes = sorted((ROOT / "routes" / "short").glob("*.rou.xml"))[: args.routes]
    per_second: dict[int, list[float]] = {i: [] for i in range(6)}
    late: list[float] = []
    walls: list[float] = []
    for path in routes:
        cfg = EpisodeConfig(traffic=TrafficConfig(warmup_s=args.warmup_s), camera_every_n=0)
        episode = Episode(net, load_scenario(path, net), 0, cfg, needs_raster=False)
        agent = Autopilot()
        t0 = time.perf_counter()
        episode.reset()
        agent.reset()
        while not episode.done:
            speeds = [
                a.speed
                for a in episode._state.actors
                if a.kind == "vehicle" and a.role == "background"
            ]
            k = episode.steps
            if speeds and k < 6 * STEPS_PER_S:
                per_second[k // STEPS_PER_S].append(float(np.mean(speeds)))
            elif speeds and 30 * STEPS_PER_S <= k < 90 * STEPS_PER_S:
                late.append(float(np.mean(speeds)))
            episode.step(agent.decide(episode.inputs_for(agent)))
        episode.close()
        walls.append(time.perf_counter() - t0)
    late_mean = float(np.mean(late))
    result = {
        "routes": len(routes),
        "warmup_s": args.warmup_s,
        "mean_speed_by_second_mps": {
            str(i + 1): round(float(np.mean(v)), 2) for i, v in per_second.items() if v
        },
        "mean_speed_30_90_s_mps": round(late_mean, 2),
        "first_second_ratio": round(float(np.mean(per_second[0])) / late_mean, 3),
        "route_wall_s_mean": round(float(np.mean(walls)), 3),
        "warmup_wall_s_mean": round(float(np.mean(warmups)), 4),
        "warmup_share_of_route": round(float(np.sum(warmups) / np.sum(walls)), 4),
        "machine": f"{platform.machine()} {platform.processor() or platform.node()}",
        "python": platform.python_version(),
    }
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "traffic_flow.json").write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
