"""Replay-buffer memory of ``train-rl`` at its configured capacity, measured, not estimated.

Collects one batch through the same env factory, transform and n-step post-processing as
``train_rl`` (one collector, in this process), extends a ``LazyTensorStorage`` of
``buffer_size`` frames (it allocates the whole capacity on the first write) and reports the bytes
it holds and the keys of a stored frame.

    python benchmarks/bench_rl_buffer.py [--capacity 200000]
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import torch


def main() -> None:
    from torchrl.collectors import Collector
    from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer
    from torchrl.data.postprocs import MultiStep

    from defix_sumo.agents.dqn import policy_from_il
    from defix_sumo.resources import project_root
    from defix_sumo.stage2.rl_config import TrainRLConfig
    from defix_sumo.stage2.rl_env import make_env

    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--capacity", type=int, default=TrainRLConfig.default().buffer_size)
    args = p.parse_args()
    cfg = TrainRLConfig.default()
    root = project_root()
    net = policy_from_il(root / "models" / "il_d2" / "best.pt", cfg.hidden, cfg.dueling)
    il_state = {"kwargs": net.il_kwargs, "state_dict": net.features.net.state_dict()}
    env_fn = make_env([root / "routes" / "mini" / "stuck_arterial.rou.xml"], cfg, il_state)
    collector = Collector(
        env_fn,
        None,
        frames_per_batch=cfg.frames_per_batch,
        total_frames=cfg.frames_per_batch,
        postproc=MultiStep(gamma=cfg.gamma, n_steps=cfg.n_steps),
    )
    batch = next(iter(collector)).reshape(-1)
    collector.shutdown()
    buffer = TensorDictReplayBuffer(storage=LazyTensorStorage(args.capacity))
    buffer.extend(batch)
    stored = buffer.storage._storage  # the preallocated TensorDict
    total = sum(t.numel() * t.element_size() for t in stored.values(True, True))
    report = {
        "capacity_frames": args.capacity,
        "bytes": total,
        "gib": total / 2**30,
        "bytes_per_frame": total / args.capacity,
        "keys": sorted("/".join(k) if isinstance(k, tuple) else k for k in stored.keys(True, True)),
        "torch": torch.__version__,
    }
    out = Path(__file__).parent / "results" / "rl_buffer.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(report, indent=1))
    print(json.dumps({k: v for k, v in report.items() if k != "keys"}))


if __name__ == "__main__":
    main()
