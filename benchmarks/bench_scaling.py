"""How each stage's cost grows with its work.

1. World: steps/s of bench_world's ``control`` mode (world step + privileged state + planner,
   autopilot rules, PID, kinematic model, infraction monitor) against the number of background
   vehicles (default 25, 50, 100, 200, 400; 30 pedestrians).
2. Evaluate: wall time of ``defix_sumo evaluate`` (autopilot, route set ``short``, seed 0, MCAP
   logs on, as a user runs it) against the route-set size (``--limit`` 4, 8, 16) with 1 and 2
   workers; ``max_steps`` is capped so the sweep finishes in minutes.
3. ``--profile``: cProfile of the ``control`` mode at 100 vehicles / 30 pedestrians.

Usage:
  python benchmarks/bench_scaling.py [--vehicles 25,50,100,200,400] [--steps 2000]
      [--limits 4,8,16] [--workers 1,2] [--max-steps 400] [--pin CORE] [--profile]
      [--skip-world] [--skip-evaluate]

Writes benchmarks/results/scaling.json, docs/figures/scaling.png (the plot the docs show) and
(with --profile) profile_control.txt.
Run on a quiet machine; ``--pin 0`` keeps the world sweep (this process) on one core.
"""

from __future__ import annotations

import argparse
import cProfile
import io
import json
import os
import platform
import pstats
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
RESULTS = ROOT / "benchmarks" / "results"
sys.path.insert(0, str(Path(__file__).resolve().parent))


def ints(text: str) -> list[int]:
    return [int(t) for t in text.split(",") if t.strip()]


def machine() -> dict:
    return {
        "platform": platform.platform(),
        "processor": platform.processor() or platform.machine(),
        "cpus": os.cpu_count(),
        "affinity": sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else None,
        "python": platform.python_version(),
    }


def load() -> list[float]:
    return [round(x, 2) for x in os.getloadavg()]


def il_needs_raster_workaround() -> bool:
    """True where ILAgent does not declare ``needs_raster`` (the episode would not render for it).

    The benchmarks then set ``observer_raster_every_n: 1`` so a raster is rendered every step,
    which is what ``needs_raster = True`` does, at the same cost.
    """
    from defix_sumo.agents.il_agent import ILAgent

    return not getattr(ILAgent, "needs_raster", False)


def children_cpu_s() -> float:
    """CPU time of the finished child processes (and their waited-for workers) so far [s]."""
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def world_sweep(vehicles: list[int], pedestrians: int, steps: int) -> list[dict]:
    from bench_world import run

    rows = []
    for n in vehicles:
        before = load()
        row = run("control", n, pedestrians, steps)
        row["load_before"], row["load_after"] = before, load()
        rows.append(row)
        print(
            f"control  {n:>4} veh {pedestrians:>3} ped  {row['steps_per_s']:7.0f} steps/s  "
            f"{row['ms_per_step']:.3f} ms/step  alive {row['alive_at_end']}  "
            f"load {row['load_after']}",
            flush=True,
        )
    return rows


def evaluate_once(limit: int, workers: int, max_steps: int, tmp: Path, extra: list[str]) -> dict:
    cfg = tmp / f"episode_{max_steps}.yaml"
    cfg.write_text(f"max_steps: {max_steps}\n")
    out = tmp / f"eval_l{limit}_w{workers}"
    cmd = [
        sys.executable, "-m", "defix_sumo", "evaluate", "--routes", "short", "--limit", str(limit),
        "--seeds", "0", "--workers", str(workers), "--config", str(cfg), "--out", str(out), *extra,
    ]  # fmt: skip
    before = load()
    cpu0, t0 = children_cpu_s(), time.perf_counter()
    subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall, cpu = time.perf_counter() - t0, children_cpu_s() - cpu0
    summary = json.loads((out / "summary.json").read_text())
    routes = summary["routes"]
    steps = sum(int(e["steps"]) for e in routes)
    route_wall = sum(float(e["wall_s"]) for e in routes)
    return {
        "routes": limit,
        "workers": workers,
        "max_steps": max_steps,
        "wall_s": round(wall, 2),
        "cpu_s": round(cpu, 2),
        "sum_route_wall_s": round(route_wall, 2),
        "steps": steps,
        "steps_per_wall_s": round(steps / wall, 1),
        "command": " ".join(cmd[1:]),
        "load_before": before,
        "load_after": load(),
    }


def evaluate_sweep(
    limits: list[int], workers: list[int], max_steps: int, extra: list[str]
) -> list[dict]:
    rows = []
    with tempfile.TemporaryDirectory(prefix="bench_scaling_") as tmp:
        for limit in limits:
            for w in workers:
                row = evaluate_once(limit, w, max_steps, Path(tmp), extra)
                rows.append(row)
                print(
                    f"evaluate {limit:>3} routes  {w} worker(s)  {row['wall_s']:7.1f} s wall  "
                    f"{row['steps_per_wall_s']:7.0f} steps/s  load {row['load_after']}",
                    flush=True,
                )
    return rows


STAGES = {
    "SUMO simulationStep (World.step)": ("world.py", "step"),
    "privileged state (World.state)": ("world.py", "state"),
    "ego placement (World.place_ego)": ("world.py", "place_ego"),
    "infraction monitor": ("infractions.py", "update"),
    "autopilot hazard rules": ("autopilot.py", "hazard_flags"),
    "autopilot decide": ("autopilot.py", "decide"),
    "PID control": ("low_level.py", "control"),
    "route planner": ("planner.py", "update"),
    "ego-frame target": ("planner.py", "point_to_ego_frame"),
    "kinematic model": ("vehicle_model.py", "step"),
    "background traffic top-up": ("traffic.py", "top_up"),
    "scenario director": ("director.py", "update"),
}
"""Stage of one control-mode step → (file, function) whose cumulative time is that stage."""


def profile_control(vehicles: int, pedestrians: int, steps: int, top: int = 30) -> dict:
    from bench_world import run

    prof = cProfile.Profile()
    prof.enable()
    row = run("control", vehicles, pedestrians, steps)
    prof.disable()
    stats = pstats.Stats(prof)
    total = stats.total_tt  # type: ignore[attr-defined]
    entries = []
    for (file, line, name), (_cc, ncalls, tt, ct, _callers) in stats.stats.items():  # type: ignore[attr-defined]
        short = f"{Path(file).name}:{line}({name})" if file != "~" else name
        entries.append({"function": short, "ncalls": ncalls, "tottime_s": tt, "cumtime_s": ct})
    by_tot = sorted(entries, key=lambda e: -e["tottime_s"])[:top]
    run_ct = max(ct for (f, _l, n), (_c, _n, _t, ct, _x) in stats.stats.items() if n == "run")  # type: ignore[attr-defined]
    stages = {}
    for label, (fname, func) in STAGES.items():
        hits = [
            (nc, ct)
            for (f, _l, n), (_c, nc, _t, ct, _x) in stats.stats.items()  # type: ignore[attr-defined]
            if Path(f).name == fname and n == func
        ]
        if hits:
            nc, ct = max(hits, key=lambda h: h[1])
            stages[label] = {
                "calls": nc,
                "ms_per_call": round(1000 * ct / nc, 4),
                "pct_of_run": round(100 * ct / run_ct, 1),
            }
    text = io.StringIO()
    pstats.Stats(prof, stream=text).sort_stats("tottime").print_stats(top)
    pstats.Stats(prof, stream=text).sort_stats("cumulative").print_stats(top)
    (RESULTS / "profile_control.txt").write_text(text.getvalue())
    for e in by_tot:
        e["tottime_pct"] = round(100 * e["tottime_s"] / total, 1)
        e["tottime_s"] = round(e["tottime_s"], 3)
        e["cumtime_s"] = round(e["cumtime_s"], 3)
    print("\nprofile (control): cumulative time per stage, % of bench_world.run")
    for label, st in stages.items():
        print(f"  {st['pct_of_run']:5.1f}%  {st['ms_per_call']:7.4f} ms/call  {label}")
    print("profile (control, by own time):")
    for e in by_tot[:15]:
        print(
            f"  {e['tottime_pct']:5.1f}%  {e['tottime_s']:7.3f} s  {e['ncalls']:>8}  "
            f"{e['function']}"
        )
    return {
        "vehicles": vehicles,
        "pedestrians": pedestrians,
        "steps": steps,
        "profiled_steps_per_s": round(row["steps_per_s"], 1),
        "total_s": round(total, 3),
        "run_cumtime_s": round(run_ct, 3),
        "stages": stages,
        "top_by_tottime": by_tot,
    }


def plot(world: list[dict], evaluate: list[dict], path: Path, note: str = "") -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    panels = int(bool(world)) + int(bool(evaluate))
    if not panels:
        return
    fig, axes = plt.subplots(1, panels, figsize=(5.5 * panels, 4), squeeze=False)
    ax_iter = iter(axes[0])
    if world:
        ax = next(ax_iter)
        xs = [r["vehicles"] for r in world]
        ax.plot(xs, [r["steps_per_s"] for r in world], "o-", label="control mode")
        ax.axhline(1200, color="grey", ls="--", lw=1, label="target 1,200 steps/s")
        ax.set_xscale("log", base=2)
        ax.set_xticks(xs, [str(x) for x in xs])
        ax.set_xlabel("background vehicles (30 pedestrians)")
        ax.set_ylabel("world steps / s (one process)")
        ax.set_title("World step + state + control")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend()
    if evaluate:
        ax = next(ax_iter)
        for w in sorted({r["workers"] for r in evaluate}):
            rows = [r for r in evaluate if r["workers"] == w]
            ax.plot(
                [r["routes"] for r in rows],
                [r["wall_s"] for r in rows],
                "o-",
                label=f"{w} worker(s)",
            )
        ax.set_xlabel(f"routes (short, max_steps {evaluate[0]['max_steps']})")
        ax.set_ylabel("evaluate wall time [s]")
        ax.set_title("evaluate (autopilot) vs route-set size")
        ax.set_ylim(bottom=0)
        ax.grid(alpha=0.3)
        ax.legend()
    if note:
        fig.suptitle(note, fontsize=9, color="dimgrey")
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def table(world: list[dict], evaluate: list[dict]) -> str:
    lines = []
    if world:
        lines += [
            "| vehicles | pedestrians | steps/s | ms/step | actors in context |",
            "|---:|---:|---:|---:|---:|",
        ]
        lines += [
            f"| {r['vehicles']} | {r['pedestrians']} | {r['steps_per_s']:.0f} | "
            f"{r['ms_per_step']:.3f} | "
            f"{(r['mean_actors_in_context'] or 0):.1f} |"
            for r in world
        ]
    if evaluate:
        lines += [
            "",
            "| routes | workers | wall [s] | steps | steps/s (wall) |",
            "|---:|---:|---:|---:|---:|",
        ]
        lines += [
            f"| {r['routes']} | {r['workers']} | {r['wall_s']:.1f} | {r['steps']} | "
            f"{r['steps_per_wall_s']:.0f} |"
            for r in evaluate
        ]
    return "\n".join(lines)


def main() -> None:
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("--vehicles", type=ints, default=[25, 50, 100, 200, 400])
    p.add_argument("--pedestrians", type=int, default=30)
    p.add_argument("--steps", type=int, default=2000, help="timed steps per world run")
    p.add_argument("--limits", type=ints, default=[4, 8, 16], help="route-set sizes")
    p.add_argument("--workers", type=ints, default=[1, 2])
    p.add_argument(
        "--max-steps", type=int, default=400, help="episode step cap in the evaluate sweep"
    )
    p.add_argument("--no-log", action="store_true", help="evaluate without MCAP logs")
    p.add_argument("--pin", type=int, default=None, help="pin this process to one core")
    p.add_argument("--profile", action="store_true", help="cProfile the control mode")
    p.add_argument("--profile-steps", type=int, default=3000)
    p.add_argument("--skip-world", action="store_true")
    p.add_argument("--skip-evaluate", action="store_true")
    p.add_argument("--out", type=Path, default=RESULTS / "scaling.json")
    args = p.parse_args()
    all_cores = os.sched_getaffinity(0)
    RESULTS.mkdir(parents=True, exist_ok=True)
    doc: dict = {
        "machine": machine(),
        "pinned_core": args.pin,
        "command": " ".join([Path(sys.executable).name, *sys.argv]),
        "load_at_start": load(),
        "started": time.strftime("%Y-%m-%d %H:%M:%S"),
    }
    if args.pin is not None:
        os.sched_setaffinity(0, {args.pin})  # the world sweep and the profile run on one core
    world = [] if args.skip_world else world_sweep(args.vehicles, args.pedestrians, args.steps)
    if args.profile:
        doc["profile_control"] = profile_control(100, args.pedestrians, args.profile_steps)
    os.sched_setaffinity(0, all_cores)  # evaluate's workers need the other cores
    evaluate = (
        []
        if args.skip_evaluate
        else evaluate_sweep(
            args.limits, args.workers, args.max_steps, ["--no-log"] if args.no_log else []
        )
    )
    doc["world_control"] = world
    doc["evaluate"] = evaluate
    doc["load_at_end"] = load()
    args.out.write_text(json.dumps(doc, indent=2) + "\n")
    note = (
        f"{doc['machine']['cpus']} CPUs, load average {doc['load_at_start'][0]} -> "
        f"{doc['load_at_end'][0]}, {doc['started']}"
    )
    # the plot goes where the docs show it: binaries live under docs/figures/ and models/ only
    figure = Path(__file__).resolve().parents[1] / "docs" / "figures" / "scaling.png"
    plot(world, evaluate, figure, note)
    print("\n" + table(world, evaluate))
    print(f"\nwrote {args.out} and {figure}  (load {doc['load_at_end']})")


if __name__ == "__main__":
    main()
