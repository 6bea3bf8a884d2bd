"""IL brake-net speed on this CPU: training samples/s and single-sample inference latency.

Training is timed in both memory layouts (PyTorch's default and the channels-last one
``train-il`` uses, ``agents/conv_layout.py``) on uint8 rasters as the dataset delivers them.

Usage: python benchmarks/bench_il_train.py [--quick]
Writes benchmarks/results/il.json.

glibc returns large freed blocks to the OS, so every training step page-faults its activations
back in; on small VMs that can cost several times the compute. The script re-executes itself
with MALLOC_MMAP_THRESHOLD_/MALLOC_TRIM_THRESHOLD_ raised (recorded in the JSON, also measured
without them with --no-malloc-tuning) — export the same for real training runs.
"""

# ruff: noqa: B023  (closures are timed inside the loop iteration that defines them)
from __future__ import annotations

import argparse
import json
import os
import platform
import sys
import tempfile
import time
from pathlib import Path

MALLOC_ENV = {"MALLOC_MMAP_THRESHOLD_": "4294967296", "MALLOC_TRIM_THRESHOLD_": "68719476736"}


def _best_ms(fn, n: int, repeats: int = 5, warmup: int = 10) -> float:
    for _ in range(warmup):
        fn()
    best = float("inf")
    for _ in range(repeats):
        t0 = time.perf_counter()
        for _ in range(n):
            fn()
        best = min(best, (time.perf_counter() - t0) / n * 1e3)
    return best


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--no-malloc-tuning", action="store_true")
    ap.add_argument("--out", default=str(Path(__file__).parent / "results" / "il.json"))
    args = ap.parse_args()
    if not args.no_malloc_tuning and any(os.environ.get(k) != v for k, v in MALLOC_ENV.items()):
        os.execve(sys.executable, [sys.executable, *sys.argv], {**os.environ, **MALLOC_ENV})

    import numpy as np
    import torch
    from torch.utils.data import DataLoader

    from defix_sumo.agents.conv_layout import channels_last
    from defix_sumo.agents.il_net import BrakeNet
    from defix_sumo.data import BrakeDataset
    from defix_sumo.data.synthetic import make_synthetic_dataset

    c, size, speed_len = 10, 128, 120
    res: dict = {
        "machine": {
            "cpu": platform.processor() or platform.machine(),
            "cores": os.cpu_count(),
            "torch": torch.__version__,
            "malloc_tuning": not args.no_malloc_tuning,
        },
        "input": {"channels": c, "size": size, "speed_len": speed_len},
        "inference_ms_threads1": {},
        "train_samples_per_s_threads2": {},
        "train_from_disk_samples_per_s_threads2": {},
    }

    torch.set_num_threads(1)
    for chunk in (1, 10):
        torch.manual_seed(0)
        net = BrakeNet(c, size, speed_len, speed_chunk=chunk).eval()
        fast = net.for_inference()
        x = torch.randint(0, 256, (1, c, size, size), dtype=torch.uint8)
        t, s = torch.randn(1, 2), torch.rand(1, speed_len) * 10
        with torch.inference_mode():
            total = _best_ms(lambda: net(x, t, s), 50 if args.quick else 200)
            folded = _best_ms(lambda: fast(x, t, s), 50 if args.quick else 200)
            backbone = _best_ms(lambda: net.backbone(x.float()), 50 if args.quick else 200)
            seq = s.reshape(1, speed_len // chunk, chunk)
            lstm = _best_ms(lambda: net.speed_lstm(seq), 50 if args.quick else 200)
        res["inference_ms_threads1"][f"speed_chunk={chunk}"] = {
            "forward_b1": round(total, 3),
            "forward_b1_bn_folded": round(folded, 3),
            "backbone_b1": round(backbone, 3),
            "lstm_b1": round(lstm, 3),
        }
        res["params"] = sum(p.numel() for p in net.parameters())

    torch.set_num_threads(2)
    res["train_samples_per_s_threads2_channels_last"] = {}
    for layout in ("contiguous", "channels_last"):
        key = "train_samples_per_s_threads2" + ("_channels_last" if layout != "contiguous" else "")
        for bs in (32, 64):
            torch.manual_seed(0)
            net = BrakeNet(c, size, speed_len, speed_chunk=10).train()
            if layout == "channels_last":
                net = channels_last(net)  # what train-il trains in
            opt = torch.optim.Adam(net.parameters(), lr=1e-3)
            x = torch.randint(0, 256, (bs, c, size, size), dtype=torch.uint8)
            t, s = torch.randn(bs, 2), torch.rand(bs, speed_len) * 10
            y = (torch.rand(bs) < 0.3).float()

            def step() -> None:
                loss = torch.nn.functional.binary_cross_entropy_with_logits(net(x, t, s), y)
                opt.zero_grad()
                loss.backward()
                opt.step()

            ms = _best_ms(step, 3 if args.quick else 8, repeats=3, warmup=3)
            res[key][f"batch={bs}"] = round(bs / ms * 1e3, 1)

    with tempfile.TemporaryDirectory() as root:
        n = 256 if args.quick else 1024
        make_synthetic_dataset(
            root, n_routes=4, samples_per_route=n // 4, size=size, shard_size=512
        )
        ds = BrakeDataset(root)
        for bs in (32, 64):
            torch.manual_seed(0)
            net = channels_last(BrakeNet(c, size, speed_len, speed_chunk=10).train())
            opt = torch.optim.Adam(net.parameters(), lr=1e-3)
            loader = DataLoader(ds, batch_size=bs, shuffle=True, num_workers=0, drop_last=True)
            seen, t0 = 0, time.perf_counter()
            for raster, target, speed, brake in loader:
                loss = torch.nn.functional.binary_cross_entropy_with_logits(
                    net(raster, target, speed), brake
                )
                opt.zero_grad()
                loss.backward()
                opt.step()
                seen += len(brake)
            rate = seen / (time.perf_counter() - t0)
            res["train_from_disk_samples_per_s_threads2"][f"batch={bs}"] = round(rate, 1)
        t0 = time.perf_counter()
        for i in np.random.default_rng(0).permutation(len(ds))[:256]:
            ds[int(i)]
        res["dataset_getitem_us"] = round((time.perf_counter() - t0) / 256 * 1e6, 1)

    out = Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(json.dumps(res, indent=1) + "\n")
    print(json.dumps(res, indent=1))


if __name__ == "__main__":
    main()
