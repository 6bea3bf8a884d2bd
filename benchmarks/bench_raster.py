"""Time BevRasterizer.render on the town (or a generated grid) with ~50 actors.

Usage: python benchmarks/bench_raster.py [--net PATH] [--frames 2000] [--actors 50]

Writes benchmarks/results/raster.json.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import platform
import tempfile
import time
from pathlib import Path

import numpy as np
import sumolib

from defix_sumo.authoring.town import build_grid_network
from defix_sumo.sensors import BevRasterizer, RasterConfig, SensorDegradation
from defix_sumo.sim.state import ActorState, EgoState, PrivilegedState

ROOT = Path(__file__).resolve().parents[1]
TOWN = ROOT / "networks" / "town05.net.xml"


def grid_net(tmp: Path) -> Path:
    return build_grid_network(tmp / "grid.net.xml", 4, 150.0)


def drivable_lanes(net) -> list:
    return [
        lane
        for e in net.getEdges(withInternal=False)
        for lane in e.getLanes()
        if lane.allows("passenger")
    ]


def build_route(net, rng: np.random.Generator) -> np.ndarray:
    edges = [e for e in net.getEdges(withInternal=False) if e.allows("passenger")]
    best: list = []
    for _ in range(30):
        a, b = rng.choice(len(edges), size=2, replace=False)
        path, _cost = net.getShortestPath(edges[a], edges[b], vClass="passenger")
        if path and len(path) > len(best):
            best = list(path)
    pts: list[tuple[float, float]] = []
    for e in best:
        lane = [ln for ln in e.getLanes() if ln.allows("passenger")][0]
        pts.extend((p[0], p[1]) for p in lane.getShape())
    xy = np.array(pts, dtype=np.float64)
    keep = np.concatenate([[True], np.hypot(*np.diff(xy, axis=0).T) > 1e-6])
    return xy[keep]


def lane_samples(lanes, rng: np.random.Generator, n: int = 20000) -> np.ndarray:
    """Random points on drivable lanes as (x, y, yaw)."""
    out = []
    for lane in rng.choice(lanes, size=n):
        shape = np.array([(p[0], p[1]) for p in lane.getShape()])
        k = rng.integers(len(shape) - 1)
        t = rng.uniform()
        p = shape[k] + t * (shape[k + 1] - shape[k])
        d = shape[k + 1] - shape[k]
        out.append((p[0], p[1], math.atan2(d[1], d[0])))
    return np.array(out)


def make_states(net_file: Path, frames: int, n_actors: int, seed: int = 0):
    net = sumolib.net.readNet(str(net_file))
    rng = np.random.default_rng(seed)
    route = build_route(net, rng)
    cum = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(route, axis=0).T))])
    samples = lane_samples(drivable_lanes(net), rng)
    smap_lanes = [ln.getID() for ln in drivable_lanes(net)]
    states = []
    speed = cum[-1] / frames
    for f in range(frames):
        s = f * speed
        i = min(int(np.searchsorted(cum, s, side="right") - 1), len(route) - 2)
        t = (s - cum[i]) / max(cum[i + 1] - cum[i], 1e-9)
        p = route[i] + t * (route[i + 1] - route[i])
        d = route[i + 1] - route[i]
        ego = EgoState(
            x=float(p[0]),
            y=float(p[1]),
            yaw=math.atan2(d[1], d[0]),
            speed=8.0,
            length=4.5,
            width=1.8,
            lane_id="",
            edge_id="",
        )
        near = np.flatnonzero(np.hypot(samples[:, 0] - p[0], samples[:, 1] - p[1]) < 50.0)
        pick = rng.choice(near, size=min(n_actors, len(near)), replace=False)
        actors = []
        for j, k in enumerate(pick):
            ped = j >= int(0.8 * n_actors)
            x, y, yaw = samples[k]
            actors.append(
                ActorState(
                    actor_id=f"a{j}",
                    kind="pedestrian" if ped else "vehicle",
                    x=float(x + (2.5 if ped else 0.0)),
                    y=float(y),
                    yaw=float(yaw),
                    speed=5.0,
                    length=0.5 if ped else 4.5,
                    width=0.5 if ped else 1.8,
                )
            )
        signals = {lane: "rGy"[int(rng.integers(3))] for lane in rng.choice(smap_lanes, size=30)}
        states.append(
            PrivilegedState(
                time_s=0.05 * f,
                step=f,
                ego=ego,
                actors=tuple(actors),
                next_tls=None,
                signal_states=signals,
                route_progress_m=float(s),
                route_length_m=float(cum[-1]),
            )
        )
    return states, route


def time_frames(fn, states) -> float:
    """Mean CPU time per frame [ms] of this process (less sensitive to a busy machine)."""
    fn(states[0])  # warm-up
    t0 = time.process_time()
    for st in states:
        fn(st)
    return (time.process_time() - t0) / len(states) * 1e3


def wall_frames(fn, states) -> float:
    fn(states[0])
    t0 = time.perf_counter()
    for st in states:
        fn(st)
    return (time.perf_counter() - t0) / len(states) * 1e3


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--net", type=Path, default=None)
    ap.add_argument("--frames", type=int, default=2000)
    ap.add_argument("--actors", type=int, default=50)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results" / "raster.json")
    args = ap.parse_args()

    with tempfile.TemporaryDirectory() as tmp:
        net_file = args.net or (TOWN if TOWN.exists() else grid_net(Path(tmp)))
        t0 = time.perf_counter()
        cfg = RasterConfig()
        raster = BevRasterizer(net_file, cfg)
        static_s = time.perf_counter() - t0
        states, route = make_states(net_file, args.frames, args.actors)

        runs = [time_frames(lambda s: raster.render(s, route), states) for _ in range(args.repeats)]
        wall = [wall_frames(lambda s: raster.render(s, route), states) for _ in range(args.repeats)]
        # worst case: every actor inside the view (a jam right ahead)
        dense = [
            PrivilegedState(
                time_s=st.time_s,
                step=st.step,
                ego=st.ego,
                actors=tuple(
                    ActorState(
                        a.actor_id,
                        a.kind,
                        st.ego.x + (a.x - st.ego.x) * 0.4,
                        st.ego.y + (a.y - st.ego.y) * 0.4,
                        a.yaw,
                        a.speed,
                        a.length,
                        a.width,
                    )
                    for a in st.actors
                ),
                next_tls=None,
                signal_states=st.signal_states,
                route_progress_m=st.route_progress_m,
                route_length_m=st.route_length_m,
            )
            for st in states
        ]
        dense_runs = [
            time_frames(lambda s: raster.render(s, route), dense) for _ in range(args.repeats)
        ]
        # an ego standing (behind a stuck car) while the others move: its layers are reused
        first = states[0]
        standing = [
            dataclasses.replace(
                st,
                ego=first.ego,
                route_progress_m=first.route_progress_m,
                actors=tuple(
                    dataclasses.replace(
                        a, x=a.x - st.ego.x + first.ego.x, y=a.y - st.ego.y + first.ego.y
                    )
                    for a in st.actors
                ),
            )
            for st in states
        ]
        standing_runs = [
            time_frames(lambda s: raster.render(s, route), standing) for _ in range(args.repeats)
        ]
        deg = SensorDegradation(["mixed"], seed=0)
        deg_runs = [
            time_frames(
                lambda s: deg.apply_to_raster(raster.render(deg.apply_to_state(s), route)), states
            )
            for _ in range(args.repeats)
        ]
        visible = float(
            np.mean(
                [
                    np.sum(
                        np.all(
                            (
                                raster.world_to_pixel(
                                    st.ego, np.array([[a.x, a.y] for a in st.actors])
                                )
                                >= 0
                            )
                            & (
                                raster.world_to_pixel(
                                    st.ego, np.array([[a.x, a.y] for a in st.actors])
                                )
                                < cfg.size_px
                            ),
                            axis=1,
                        )
                    )
                    for st in states[:: max(1, len(states) // 200)]
                ]
            )
        )
        result = {
            "net": str(Path(net_file).name),
            "map_px": list(raster.static_map.layers.shape),
            "static_map_build_s": round(static_s, 3),
            "size_px": cfg.size_px,
            "m_per_px": cfg.m_per_px,
            "channels": len(cfg.channels),
            "frames": len(states),
            "actors_per_frame": args.actors,
            "mean_actors_in_view": round(visible, 1),
            "timing": "CPU time of this process (time.process_time), best of repeats",
            "ms_per_frame_best": round(min(runs), 4),
            "ms_per_frame_wall_best": round(min(wall), 4),
            "load_average_at_end": [round(x, 2) for x in os.getloadavg()],
            "ms_per_frame_median": round(float(np.median(runs)), 4),
            "ms_per_frame_all_in_view_best": round(min(dense_runs), 4),
            "ms_per_frame_ego_standing_best": round(min(standing_runs), 4),
            "ms_per_frame_with_mixed_degradation_best": round(min(deg_runs), 4),
            "repeats": args.repeats,
            "python": platform.python_version(),
            "machine": platform.processor() or platform.machine(),
        }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))
    print(f"render: {result['ms_per_frame_best']:.3f} ms/frame (best of {args.repeats})")
    print(f"ego standing: {result['ms_per_frame_ego_standing_best']:.3f} ms/frame")


if __name__ == "__main__":
    main()
