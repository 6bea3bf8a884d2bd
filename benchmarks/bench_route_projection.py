"""The raster's route projection: the grid search against the full search, per route set.

Where the sim's progress cannot place the ego on its waypoints (their length is not the
route's), the raster projects the ego onto its nearest route segment every step
(`sensors/route_projection.py`). For each route of the sets, this reports whether it takes
that branch (its planner waypoints 1 m or more shorter or longer than the route) and, for
those that do, microseconds a projection of an ego on its route (the waypoints, 1 m of lateral
noise) by `NearestSegment.project` and by the full search over every segment, each checked
to give the same answer.

Usage:
  taskset -c 1 python benchmarks/bench_route_projection.py [--sets short,long] [--queries 500]

Writes benchmarks/results/route_projection.json (or --out).
"""

from __future__ import annotations

import argparse
import functools
import json
import time
from pathlib import Path

import numpy as np

from defix_sumo.control.planner import RoutePlanner
from defix_sumo.provenance import cpu_model
from defix_sumo.resources import project_root, resolve_network
from defix_sumo.sensors.route_projection import NearestSegment, nearest_full
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario


def _us_per_call(fn, queries: np.ndarray) -> float:  # type: ignore[no-untyped-def]
    t = time.perf_counter()
    for x, y in queries.tolist():
        fn(x, y)
    return (time.perf_counter() - t) / len(queries) * 1e6


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--sets", default="short,long")
    ap.add_argument("--queries", type=int, default=500)
    ap.add_argument("--out", type=Path, default=Path("benchmarks/results/route_projection.json"))
    args = ap.parse_args()
    town = NetworkMap(resolve_network(None))
    rng = np.random.default_rng(0)
    rows = []
    for name in [s for s in args.sets.split(",") if s]:
        for route in sorted((project_root() / "routes" / name).glob("*.rou.xml")):
            scenario = load_scenario(route)
            geometry = town.route_geometry(scenario.ego.edges, scenario.ego.depart_lane)
            xy = RoutePlanner(geometry.xy).waypoints[:, :2]
            length = float(np.hypot(*np.diff(xy, axis=0).T).sum())
            row: dict[str, object] = {
                "set": name,
                "route": route.name.removesuffix(".rou.xml"),
                "waypoints": len(xy),
                "waypoints_m": length,
                "route_m": geometry.length_m,
                "projects": abs(length - geometry.length_m) >= 1.0,
            }
            if row["projects"]:
                on = xy[rng.integers(len(xy), size=args.queries)]
                queries = on + rng.normal(scale=1.0, size=on.shape)
                index = NearestSegment(xy)
                for x, y in queries.tolist():
                    if index.project(x, y) != nearest_full(xy, x, y):
                        raise SystemExit(f"{route}: the grid search differs at ({x}, {y})")
                row["grid_us"] = _us_per_call(index.project, queries)
                row["full_us"] = _us_per_call(functools.partial(nearest_full, xy), queries)
                print(
                    f"{row['route']}: {len(xy)} waypoints, grid {row['grid_us']:.1f} us, "
                    f"full {row['full_us']:.1f} us",
                    flush=True,
                )
            rows.append(row)
    projecting = [r for r in rows if r["projects"]]
    print(f"{len(projecting)} of {len(rows)} routes project the ego onto their waypoints")
    record = {"date": time.strftime("%Y-%m-%d %H:%M"), "cpu": cpu_model(), "rows": rows}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(record, indent=2) + "\n")


if __name__ == "__main__":
    main()
