"""What restarting SUMO costs, three ways: a fresh start, a `load`, and a `loadState`.

Every episode (`runtime/episode.py`: `World.start`) starts SUMO afresh on the town's network
with its own seed and route file: 50 of the 176 ms a training episode's reset takes
(`bench_train_rl.py --collect`). This times that start (+ close), libsumo's
`simulation.load` with new arguments in the running process (both with the options
`World.start` uses, `sim/world.sumo_command`), and `simulation.loadState` of a
state saved right after the start — the cheaper way back to time 0, which keeps the seed and
the routes it was saved with (the reason episodes do not use it).

Usage:
  taskset -c 1 python benchmarks/bench_sumo_restart.py [--repeats 20]

Writes benchmarks/results/sumo_restart.json (or --out).
"""

from __future__ import annotations

import argparse
import json
import tempfile
import time
from pathlib import Path

import libsumo

from defix_sumo.provenance import cpu_model
from defix_sumo.resources import resolve_network
from defix_sumo.sim.world import WorldConfig, sumo_command


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--repeats", type=int, default=20)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/sumo_restart.json"))
    args = ap.parse_args()
    net = resolve_network(None)
    config = WorldConfig()
    with tempfile.TemporaryDirectory(prefix="bench_restart_") as tmp:
        routes = Path(tmp) / "empty.rou.xml"
        routes.write_text("<routes/>\n")
        state = Path(tmp) / "time0.xml"
        n = args.repeats
        t = time.perf_counter()
        for seed in range(n):
            libsumo.start(sumo_command(net, routes, seed, config))
            libsumo.close()
        start_ms = (time.perf_counter() - t) / n * 1e3
        libsumo.start(sumo_command(net, routes, 0, config))
        try:
            t = time.perf_counter()
            for seed in range(n):
                libsumo.load(sumo_command(net, routes, seed, config)[1:])
            load_ms = (time.perf_counter() - t) / n * 1e3
            libsumo.simulation.saveState(str(state))
            t = time.perf_counter()
            for _ in range(n):
                libsumo.simulation.loadState(str(state))
            load_state_ms = (time.perf_counter() - t) / n * 1e3
        finally:
            libsumo.close()
    record = {
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "cpu": cpu_model(),
        "network": str(net),
        "repeats": n,
        "start_and_close_ms": start_ms,
        "load_ms": load_ms,
        "load_state_ms": load_state_ms,
    }
    print(
        f"start + close {start_ms:.1f} ms, load {load_ms:.1f} ms, "
        f"loadState {load_state_ms:.1f} ms ({net.name})"
    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(record, indent=2) + "\n")


if __name__ == "__main__":
    main()
