"""Where a `train-rl` run's time goes, variant against variant in one run of this script.

Each variant is `python -m defix_sumo train-rl` on the same minis, seed and frame budget, with
`configs/rl.yaml` changed by the variant's options (and `DEFIX_SUMO_IL_RUNTIME=eager` for the
eager frozen features). From each run's `metrics.json`: the wall time, the time the trainer
waited for its collector workers and the time of its gradient updates. The variants run one
after the other, so compare them as ratios within one run of the script (hosts of this class
differ up to 2x in speed, and one host drifts between hours).

`--collect N` times instead N frames of one collector worker's env on one core (random actions
held 10 decisions, the frozen features on ONNX Runtime and eager), and `--updates N` N of the
trainer's gradient steps alone on one core (a batch of 64
from a filled buffer, DQNLoss as `train-rl` builds it, the Adam step), with the grid encoder's
channels-last fast path and with plain NCHW planes.

Usage:
  python benchmarks/bench_train_rl.py --scenarios runs/w22/minis/train/stuck_vehicle \\
      --il-checkpoint models/il/best.pt --frames 6400 [--variants shipped,sync,eager,...]
  taskset -c 1 python benchmarks/bench_train_rl.py --updates 300 --il-checkpoint models/il/best.pt
  taskset -c 1 python benchmarks/bench_train_rl.py --collect 600 --scenarios DIR --il-checkpoint C

Writes benchmarks/results/train_rl.json (train_rl_collect.json, train_rl_updates.json; or --out).
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import yaml

from defix_sumo.config import to_dict
from defix_sumo.provenance import cpu_model
from defix_sumo.stage2.train_rl import TrainRLConfig

VARIANTS: dict[str, tuple[dict[str, object], dict[str, str]]] = {
    # name: (configs/rl.yaml overrides, environment)
    "shipped": ({}, {}),
    "sync": ({"pipelined": False}, {}),
    "eager": ({}, {"DEFIX_SUMO_IL_RUNTIME": "eager"}),
    "sync_eager": ({"pipelined": False}, {"DEFIX_SUMO_IL_RUNTIME": "eager"}),
}


def run_variant(
    name: str, scenarios: str, il: str, frames: int, seed: int, work: Path
) -> dict[str, object]:
    overrides, env = VARIANTS[name]
    cfg = to_dict(TrainRLConfig.default())
    # the checkpoint evaluations in proportion to the shipped 30k run's (4 of 60 episodes)
    evals = max(1, round(4 * frames / 30000))
    cfg.update(
        frames=frames,
        eps_anneal_frames=frames // 2,
        eval_from_frames=frames // 2,
        eval_every_frames=max(1, (frames - frames // 2) // evals),
    )
    cfg.update(overrides)
    config = work / f"{name}.yaml"
    config.write_text(yaml.safe_dump(cfg))
    out = work / name / "lib" / "policy"
    argv = [sys.executable, "-m", "defix_sumo", "train-rl", "--scenarios", scenarios]
    argv += ["--out", str(out), "--config", str(config), "--il-checkpoint", il]
    argv += ["--seed", str(seed)]
    t0 = time.perf_counter()
    subprocess.run(argv, check=True, env={**os.environ, **env}, stderr=subprocess.DEVNULL)
    wall = time.perf_counter() - t0
    metrics = json.loads((out / "metrics.json").read_text())
    return {
        "variant": name,
        "overrides": overrides,
        "env": env,
        "frames": metrics["frames"],
        "command_wall_s": wall,
        "train_wall_s": metrics["wall_s"],
        "frames_per_s": metrics["frames"] / metrics["wall_s"],
        "collect_wait_s": metrics.get("collect_wait_s"),
        "update_s": metrics.get("update_s"),
        "best_eval_success_rate": metrics["best_eval_success_rate"],
    }


def time_collection(scenarios: str, il: str, frames: int) -> list[dict[str, object]]:
    """Frames/s of one collector worker's env (``train_rl.make_env``) per feature runtime."""
    import numpy as np
    import torch

    from defix_sumo.agents import dqn
    from defix_sumo.agents.il_runtime import RUNTIME_ENV
    from defix_sumo.stage2.train_rl import make_env

    torch.set_num_threads(1)
    cfg = TrainRLConfig.default()
    minis = sorted(Path(scenarios).glob("*.rou.xml")) if Path(scenarios).is_dir() else [scenarios]
    net = dqn.policy_from_il(il, cfg.hidden, cfg.dueling, cfg.vehicle_grid, cfg.grid_encoder)
    il_state = {"kwargs": net.il_kwargs, "state_dict": net.features.net.state_dict()}
    rows = []
    for runtime in ("onnx", "eager"):
        os.environ[RUNTIME_ENV] = runtime
        env = make_env([Path(m) for m in minis], cfg, il_state)()
        env.set_seed(0)
        td = env.reset()
        rng = np.random.default_rng(0)
        resets, action = 0, 2
        t0 = time.perf_counter()
        for i in range(frames):
            if i % 10 == 0:
                action = int(rng.integers(dqn.N_ACTIONS))
            td["action"] = torch.nn.functional.one_hot(torch.tensor(action), dqn.N_ACTIONS).bool()
            td = env.step(td)
            if bool(td["next", "done"]):
                td, resets = env.reset(), resets + 1
            else:
                td = env.step_mdp(td)
        elapsed = time.perf_counter() - t0
        env.close()
        row = {
            "features": runtime,
            "frames": frames,
            "resets": resets,
            "frames_per_s": frames / elapsed,
        }
        rows.append(row)
        print(
            f"{runtime:>6} features: {frames / elapsed:.1f} frames/s ({resets} resets)", flush=True
        )
    os.environ.pop(RUNTIME_ENV, None)
    return rows


def _ms_per_update(il: str, cfg: TrainRLConfig, updates: int) -> float:
    import torch
    from tensordict import TensorDict
    from torchrl.data import OneHot
    from torchrl.modules import QValueActor
    from torchrl.objectives import DQNLoss

    from defix_sumo.agents import dqn
    from defix_sumo.stage2.train_rl import make_replay_buffer

    torch.manual_seed(0)
    net = dqn.policy_from_il(il, cfg.hidden, cfg.dueling, cfg.vehicle_grid, cfg.grid_encoder)
    actor = QValueActor(net.head, in_keys=["features"], spec=OneHot(dqn.N_ACTIONS))
    loss = DQNLoss(actor, delay_value=True, double_dqn=cfg.double_dqn, loss_function="l2")
    loss.make_value_estimator(gamma=cfg.gamma)
    optim = torch.optim.Adam(loss.parameters(), lr=cfg.lr)
    n, dim = 5000, net.features.dim
    flags = torch.zeros(n, 1, dtype=torch.bool)
    following = {"features": torch.rand(n, dim), "reward": torch.randn(n, 1)}
    following.update(done=flags, terminated=flags, truncated=flags)
    actions = torch.nn.functional.one_hot(torch.randint(dqn.N_ACTIONS, (n,)), dqn.N_ACTIONS)
    data = {"features": torch.rand(n, dim), "action": actions.bool()}
    data["next"] = TensorDict(following, [n])
    buffer = make_replay_buffer(cfg)
    buffer.extend(TensorDict(data, [n]))
    t0 = 0.0
    for i in range(20 + updates):  # 20 to warm up
        if i == 20:
            t0 = time.perf_counter()
        value = loss(buffer.sample())["loss"]
        optim.zero_grad()
        value.backward()
        torch.nn.utils.clip_grad_norm_(loss.parameters(), 10.0)
        optim.step()
    return (time.perf_counter() - t0) / updates * 1e3


def time_updates(il: str, updates: int) -> list[dict[str, object]]:
    """Milliseconds a gradient step, with the grid encoder's fast path and without it."""
    import torch

    from defix_sumo.agents import dqn

    torch.set_num_threads(1)
    cfg = TrainRLConfig.default()
    fast_forward = dqn.GridEncoder.forward

    def plain_forward(self: dqn.GridEncoder, cells: torch.Tensor) -> torch.Tensor:
        return self.net(cells.reshape(-1, 1, self.grid, self.grid))

    rows = []
    encoders = (("channels-last planes (shipped)", fast_forward), ("NCHW planes", plain_forward))
    try:
        for name, forward in encoders:
            dqn.GridEncoder.forward = forward  # type: ignore[method-assign]
            ms = _ms_per_update(il, cfg, updates)
            rows.append({"encoder": name, "ms_per_update": ms, "batch_size": cfg.batch_size})
            print(f"{name:>32}: {ms:.2f} ms an update", flush=True)
    finally:
        dqn.GridEncoder.forward = fast_forward  # type: ignore[method-assign]
    return rows


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--scenarios")
    ap.add_argument("--il-checkpoint", default="models/il/best.pt")
    ap.add_argument("--frames", type=int, default=6400)
    ap.add_argument("--seed", type=int, default=0)
    ap.add_argument("--variants", default="shipped,sync,eager")
    ap.add_argument("--updates", type=int, default=0, help="time N gradient steps instead")
    ap.add_argument("--collect", type=int, default=0, help="time N frames of one worker instead")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    if args.updates:
        rows = time_updates(args.il_checkpoint, args.updates)
        out = args.out or Path("benchmarks/results/train_rl_updates.json")
        record = {"date": time.strftime("%Y-%m-%d %H:%M"), "cpu": cpu_model(), "rows": rows}
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(record, indent=2) + "\n")
        return
    if not args.scenarios:
        ap.error("--scenarios is needed (or --updates N)")
    if args.collect:
        rows = time_collection(args.scenarios, args.il_checkpoint, args.collect)
        out = args.out or Path("benchmarks/results/train_rl_collect.json")
        record = {"date": time.strftime("%Y-%m-%d %H:%M"), "cpu": cpu_model(), "rows": rows}
        out.parent.mkdir(parents=True, exist_ok=True)
        out.write_text(json.dumps(record, indent=2) + "\n")
        return
    names = [v for v in args.variants.split(",") if v]
    unknown = [v for v in names if v not in VARIANTS]
    if unknown:
        ap.error(f"unknown variants {unknown}; expected some of {', '.join(VARIANTS)}")
    rows = []
    load_before = os.getloadavg()[0]
    with tempfile.TemporaryDirectory(prefix="bench_train_rl_") as tmp:
        for name in names:
            row = run_variant(
                name, args.scenarios, args.il_checkpoint, args.frames, args.seed, Path(tmp)
            )
            rows.append(row)
            print(
                f"{name:>12}: {row['train_wall_s']:6.1f} s, {row['frames_per_s']:5.1f} frames/s, "
                f"waited for the collector {row['collect_wait_s']:.1f} s, "
                f"updates {row['update_s']:.1f} s",
                flush=True,
            )
    record = {
        "date": time.strftime("%Y-%m-%d %H:%M"),
        "cpu": cpu_model(),
        "python": platform.python_version(),
        "load_before": load_before,
        "scenarios": args.scenarios,
        "frames": args.frames,
        "seed": args.seed,
        "rows": rows,
    }
    out = args.out or Path("benchmarks/results/train_rl.json")
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(record, indent=2) + "\n")


if __name__ == "__main__":
    main()
