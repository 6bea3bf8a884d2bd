"""Where a `train-rl` run's time goes, variant against variant in one run of this script.

Each variant is `python -m defix_sumo train-rl` on the same minis, seed and frame budget, with
`configs/rl.yaml` changed by the variant's options (and `DEFIX_SUMO_IL_RUNTIME=eager` for the
eager frozen features). From each run's `metrics.json`: the wall time, the time the trainer
waited for its collector workers and the time of its gradient updates. The variants run one
after the other, so compare them as ratios within one run of the script (hosts of this class
differ up to 2x in speed, and one host drifts between hours).

`--collect N` times instead N frames of one collector worker's env on one core (random actions
held 10 decisions, the frozen features on ONNX Runtime and eager), with the budget of a frame:
milliseconds in the episode's resets (SUMO's start, the background traffic's insertion, the
20 s warm-up), its SUMO steps, the raster, the rest of the world's step, the frozen features and
TorchRL's env wrapper; `--warm-pool K` sets the env's `warm_pool` (warm resets; run K = 0 and
K = 8 at once, one per core, to compare them). `--updates N` times N of the trainer's gradient
steps alone on one core (a batch of 64 from a filled buffer, DQNLoss as `train-rl` builds it,
the Adam step), split into the replay sample, the loss's forward, the backward and the clip +
Adam step, with the grid encoder's channels-last fast path and with plain NCHW planes.

Usage:
  python benchmarks/bench_train_rl.py --scenarios runs/w22/minis/train/stuck_vehicle \\
      --il-checkpoint models/il/best.pt --frames 6400 [--variants shipped,sync,eager,...]
  taskset -c 1 python benchmarks/bench_train_rl.py --updates 300 --il-checkpoint models/il/best.pt
  taskset -c 1 python benchmarks/bench_train_rl.py --collect 1200 --runtimes onnx \\
      --scenarios DIR --il-checkpoint C [--warm-pool 8]

Writes benchmarks/results/train_rl.json (train_rl_collect.json, train_rl_updates.json; or --out).
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from pathlib import Path

import yaml

from defix_sumo.config import to_dict
from defix_sumo.provenance import cpu_model
from defix_sumo.stage2.rl_config import TrainRLConfig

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


class _PartTimers:
    """Wall time spent inside named functions, patched in place for one collection run.

    Each part is timed inclusively; SUMO steps are split into those of the traffic warm-up and
    those of the ego's episode by whether a warm-up is running.
    """

    def __init__(self) -> None:
        self.seconds: dict[str, float] = {}
        self.calls: dict[str, int] = {}
        self._undo: list[tuple[object, str, object]] = []
        self._in_warm_up = False

    def wrap(self, owner: object, attr: str, part: str | Callable[[_PartTimers], str]) -> None:
        original = getattr(owner, attr)

        def timed(*args: object, **kwargs: object) -> object:
            name = part(self) if callable(part) else part
            t = time.perf_counter()
            try:
                return original(*args, **kwargs)
            finally:
                self.seconds[name] = self.seconds.get(name, 0.0) + time.perf_counter() - t
                self.calls[name] = self.calls.get(name, 0) + 1

        setattr(owner, attr, timed)
        self._undo.append((owner, attr, original))

    def install(self) -> None:
        import libsumo

        from defix_sumo.runtime.episode import Episode
        from defix_sumo.runtime.warm_start import WarmStarts
        from defix_sumo.sensors.bev import BevRasterizer
        from defix_sumo.sim.traffic import BackgroundTraffic
        from defix_sumo.stage2.rl_env import FrozenILFeatures

        warm_up = BackgroundTraffic.warm_up

        def warm(traffic: object, *args: object) -> None:
            self._in_warm_up = True
            try:
                warm_up(traffic, *args)  # type: ignore[arg-type]
            finally:
                self._in_warm_up = False

        BackgroundTraffic.warm_up = warm  # type: ignore[method-assign]
        self._undo.append((BackgroundTraffic, "warm_up", warm_up))
        self.wrap(Episode, "reset", "reset")
        self.wrap(libsumo, "start", "reset: SUMO start (network + routes)")
        self.wrap(BackgroundTraffic, "populate", "reset: background traffic inserted")
        self.wrap(BackgroundTraffic, "warm_up", "reset: 20 s traffic warm-up")
        self.wrap(WarmStarts, "save", "reset: warm-up saved (--warm-pool)")
        self.wrap(
            libsumo,
            "simulationStep",
            lambda t: "SUMO step (warm-up)" if t._in_warm_up else "step: SUMO step",
        )
        self.wrap(Episode, "step", "step")
        self.wrap(BevRasterizer, "render", "step: raster")
        self.wrap(FrozenILFeatures, "_call", "frozen IL features")

    def uninstall(self) -> None:
        for owner, attr, original in reversed(self._undo):
            setattr(owner, attr, original)
        self._undo.clear()

    def budget(self, elapsed: float, frames: int) -> dict[str, float]:
        """Milliseconds a frame by part; ``reset: other`` and ``step: other`` are the rest."""
        s = self.seconds
        reset_parts = [k for k in s if k.startswith("reset: ")]
        # SUMO's own steps inside Episode.step (the warm-up's are inside the reset)
        step_parts = ["step: SUMO step", "step: raster"]
        per = {k: s[k] for k in reset_parts}
        per["reset: other"] = s.get("reset", 0.0) - sum(per.values())
        for k in step_parts:
            per[k] = s.get(k, 0.0)
        per["step: other (world, control, monitor, reward)"] = s.get("step", 0.0) - sum(
            s.get(k, 0.0) for k in step_parts
        )
        per["frozen IL features"] = s.get("frozen IL features", 0.0)
        per["TorchRL env wrapper and this loop"] = (
            elapsed - s.get("reset", 0.0) - s.get("step", 0.0) - s.get("frozen IL features", 0.0)
        )
        return {k: v / frames * 1e3 for k, v in per.items()}


def time_collection(
    scenarios: str,
    il: str,
    frames: int,
    runtimes: Sequence[str] = ("onnx", "eager"),
    warm_pool: int | None = None,
) -> list[dict[str, object]]:
    """Frames/s of one collector worker's env (``train_rl.make_env``) per feature runtime.

    Each row also holds the budget of a frame: milliseconds by part (the episode's resets,
    its SUMO steps, the raster, the frozen features, ...), the resets spread over the frames.
    ``warm_pool``: the env's ``warm_pool`` (``None`` = ``configs/rl.yaml``'s).
    """
    import numpy as np
    import torch

    from defix_sumo.agents import dqn
    from defix_sumo.agents.il_runtime import RUNTIME_ENV
    from defix_sumo.stage2.rl_env import make_env

    torch.set_num_threads(1)
    cfg = TrainRLConfig.default()
    if warm_pool is not None:
        cfg = dataclasses.replace(cfg, warm_pool=warm_pool)
    minis = sorted(Path(scenarios).glob("*.rou.xml")) if Path(scenarios).is_dir() else [scenarios]
    net = dqn.policy_from_il(il, cfg.hidden, cfg.dueling, cfg.vehicle_grid, cfg.grid_encoder)
    il_state = {"kwargs": net.il_kwargs, "state_dict": net.features.net.state_dict()}
    rows = []
    for runtime in runtimes:
        os.environ[RUNTIME_ENV] = runtime
        env = make_env([Path(m) for m in minis], cfg, il_state)()
        env.set_seed(0)
        td = env.reset()
        rng = np.random.default_rng(0)
        resets, action = 0, 2
        timers = _PartTimers()
        timers.install()
        t0 = time.perf_counter()
        try:
            for i in range(frames):
                if i % 10 == 0:
                    action = int(rng.integers(dqn.N_ACTIONS))
                one_hot = torch.nn.functional.one_hot(torch.tensor(action), dqn.N_ACTIONS)
                td["action"] = one_hot.bool()
                td = env.step(td)
                if bool(td["next", "done"]):
                    td, resets = env.reset(), resets + 1
                else:
                    td = env.step_mdp(td)
            elapsed = time.perf_counter() - t0
        finally:
            timers.uninstall()
        env.close()
        budget = timers.budget(elapsed, frames)
        row = {
            "features": runtime,
            "warm_pool": cfg.warm_pool,
            "frames": frames,
            "resets": resets,
            "frames_per_s": frames / elapsed,
            "ms_per_frame": elapsed / frames * 1e3,
            "budget_ms_per_frame": budget,
        }
        rows.append(row)
        print(
            f"{runtime:>6} features: {frames / elapsed:.1f} frames/s ({resets} resets, "
            f"{frames / max(resets, 1):.1f} frames an episode); ms a frame:",
            flush=True,
        )
        for part, ms in budget.items():
            print(f"{'':>8}{part:<48} {ms:6.2f}", flush=True)
    os.environ.pop(RUNTIME_ENV, None)
    return rows


UPDATE_PARTS = ("replay sample", "DQNLoss forward", "backward", "clip + Adam step")
"""The parts of a gradient step ``--updates`` times, in order."""


def _ms_per_update(il: str, cfg: TrainRLConfig, updates: int) -> tuple[float, dict[str, float]]:
    import torch
    from tensordict import TensorDict
    from torchrl.data import OneHot
    from torchrl.modules import QValueActor
    from torchrl.objectives import DQNLoss

    from defix_sumo.agents import dqn
    from defix_sumo.stage2.rl_model import make_replay_buffer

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
    parts = dict.fromkeys(UPDATE_PARTS, 0.0)
    t0 = 0.0
    for i in range(20 + updates):  # 20 to warm up
        if i == 20:
            t0 = time.perf_counter()
            parts = dict.fromkeys(UPDATE_PARTS, 0.0)
        ts = [time.perf_counter()]
        sample = buffer.sample()
        ts.append(time.perf_counter())
        value = loss(sample)["loss"]
        ts.append(time.perf_counter())
        optim.zero_grad()
        value.backward()
        ts.append(time.perf_counter())
        torch.nn.utils.clip_grad_norm_(loss.parameters(), 10.0)
        optim.step()
        ts.append(time.perf_counter())
        for part, start, end in zip(UPDATE_PARTS, ts[:-1], ts[1:], strict=True):
            parts[part] += end - start
    total = (time.perf_counter() - t0) / updates * 1e3
    return total, {k: v / updates * 1e3 for k, v in parts.items()}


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
            ms, parts = _ms_per_update(il, cfg, updates)
            rows.append(
                {
                    "encoder": name,
                    "ms_per_update": ms,
                    "parts_ms": parts,
                    "batch_size": cfg.batch_size,
                }
            )
            split = ", ".join(f"{k} {v:.2f}" for k, v in parts.items())
            print(f"{name:>32}: {ms:.2f} ms an update ({split})", flush=True)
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
    ap.add_argument("--runtimes", default="onnx,eager", help="--collect: feature runtimes")
    ap.add_argument(
        "--warm-pool", type=int, default=None, help="--collect: the env's warm_pool (rl.yaml's)"
    )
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
        runtimes = [r for r in args.runtimes.split(",") if r]
        rows = time_collection(
            args.scenarios, args.il_checkpoint, args.collect, runtimes, args.warm_pool
        )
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
