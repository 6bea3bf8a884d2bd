"""Wall time of ``defix_sumo evaluate`` on the ``short`` set, 1 seed: 1 worker vs 2 workers.

Times the whole command as a user runs it (process start, imports, MCAP logs on) for the
autopilot, and for the IL agent when a checkpoint is given. Targets: with 2 workers the autopilot
in <= 2 minutes and the IL agent in <= 5 minutes; 2 workers >= 1.7x the speed of 1.

Usage:
  python benchmarks/bench_evaluate.py [--checkpoint runs/stage1/il/best.pt] [--workers 1,2]
      [--limit N] [--max-steps N] [--random-il]

``--random-il`` times the IL path with an untrained network (same per-step cost; its braking,
hence the route times, differ from a trained agent: label such figures as such).
Writes benchmarks/results/evaluate.json.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_scaling import (  # noqa: E402
    RESULTS,
    ROOT,
    children_cpu_s,
    il_needs_raster_workaround,
    ints,
    load,
    machine,
)


def random_il_checkpoint(path: Path) -> Path:
    import torch

    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.il_net import KIND, BrakeNet
    from defix_sumo.sensors.raster_config import CHANNELS, RasterConfig

    torch.manual_seed(0)
    size = RasterConfig().size_px
    kwargs = {"in_channels": len(CHANNELS), "image_size": size, "speed_chunk": 10}
    return save_checkpoint(path, BrakeNet(**kwargs), KIND, kwargs, raster_channels=CHANNELS)


def evaluate(agent: list[str], workers: int, args: argparse.Namespace, tmp: Path, tag: str) -> dict:
    out = tmp / f"{tag}_w{workers}"
    cmd = [sys.executable, "-m", "defix_sumo", "evaluate", *agent, "--routes", args.routes]
    cmd += ["--seeds", "0", "--workers", str(workers), "--out", str(out)]
    if args.limit is not None:
        cmd += ["--limit", str(args.limit)]
    lines = [] if args.max_steps is None else [f"max_steps: {args.max_steps}"]
    if tag.startswith("il") and il_needs_raster_workaround():
        lines.append("observer_raster_every_n: 1")
    if lines:
        cfg = tmp / f"episode_{tag}.yaml"
        cfg.write_text("\n".join(lines) + "\n")
        cmd += ["--config", str(cfg)]
    before = load()
    cpu0, t0 = children_cpu_s(), time.perf_counter()
    subprocess.run(cmd, check=True, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    wall, cpu = time.perf_counter() - t0, children_cpu_s() - cpu0
    summary = json.loads((out / "summary.json").read_text())
    routes = summary["routes"]
    steps = sum(int(e["steps"]) for e in routes)
    row = {
        "agent": tag,
        "workers": workers,
        "routes": len(routes),
        "wall_s": round(wall, 2),
        "cpu_s": round(cpu, 2),
        "sum_route_wall_s": round(sum(float(e["wall_s"]) for e in routes), 2),
        "steps": steps,
        "steps_per_wall_s": round(steps / wall, 1),
        "mean_ds": summary["mean"]["ds"],
        "episode_config": lines,
        "command": " ".join(["python", *cmd[1:]]),
        "load_before": before,
        "load_after": load(),
    }
    print(
        f"{tag:<10} {workers} worker(s)  {len(routes)} routes  {wall:7.1f} s  "
        f"{row['steps_per_wall_s']:6.0f} steps/s  DS {row['mean_ds']:.1f}  "
        f"load {row['load_after']}",
        flush=True,
    )
    return row


def main() -> None:
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("--routes", default="short")
    p.add_argument("--limit", type=int, default=None, help="first N routes only (reduced run)")
    p.add_argument("--max-steps", type=int, default=None, help="episode step cap (reduced run)")
    p.add_argument("--workers", type=ints, default=[1, 2])
    p.add_argument(
        "--checkpoint", type=Path, default=None, help="IL checkpoint (adds the IL agent)"
    )
    p.add_argument("--random-il", action="store_true", help="IL agent with untrained weights")
    p.add_argument("--skip-autopilot", action="store_true")
    p.add_argument("--out", type=Path, default=RESULTS / "evaluate.json")
    args = p.parse_args()
    doc: dict = {
        "machine": machine(),
        "command": " ".join(["python", *sys.argv]),
        "load_at_start": load(),
        "started": time.strftime("%Y-%m-%d %H:%M:%S"),
        "targets": {"autopilot_2w_s": 120, "il_2w_s": 300, "speedup_2w": 1.7},
        # the IL agent's runtime (agents/il_runtime.py); set the variable to time another
        "il_runtime": os.environ.get("DEFIX_SUMO_IL_RUNTIME", "auto"),
        "runs": [],
    }
    with tempfile.TemporaryDirectory(prefix="bench_evaluate_") as tmp_name:
        tmp = Path(tmp_name)
        agents: list[tuple[str, list[str]]] = []
        if not args.skip_autopilot:
            agents.append(("autopilot", ["--agent", "autopilot"]))
        ckpt = args.checkpoint
        if ckpt is None and args.random_il:
            ckpt = random_il_checkpoint(tmp / "random_il.pt")
        if ckpt is not None:
            tag = "il-random" if args.checkpoint is None else "il"
            agents.append((tag, ["--agent", "il", "--checkpoint", str(Path(ckpt).resolve())]))
            doc["checkpoint"] = (
                str(args.checkpoint) if args.checkpoint else "untrained (--random-il)"
            )
        for tag, agent_args in agents:
            for w in args.workers:
                doc["runs"].append(evaluate(agent_args, w, args, tmp, tag))
    speedups = {}
    for tag, _ in agents:
        walls = {r["workers"]: r["wall_s"] for r in doc["runs"] if r["agent"] == tag}
        if 1 in walls and 2 in walls:
            speedups[tag] = round(walls[1] / walls[2], 2)
            print(f"{tag}: 2 workers are {speedups[tag]:.2f}x the speed of 1")
    doc["speedup_2_vs_1"] = speedups
    doc["load_at_end"] = load()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(doc, indent=2) + "\n")
    print(f"wrote {args.out}  (load {doc['load_at_end']})")


if __name__ == "__main__":
    main()
