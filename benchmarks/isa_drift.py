"""Do the project's nets train to the same bits under other CPU instruction sets?

Two x86 hosts of one class run the same code and seeds, yet their trained policies differ: torch
picks its kernels (ATen's vectorised ops, oneDNN's convolutions, MKL's GEMM) by the CPU features
it finds, and a different summation order moves the last bit of a float. Closed-loop collection
then grows a 1e-7 difference into other trajectories.

This script trains the three nets the loop trains — the IL brake net (:class:`BrakeNet`, the
shipped IL's kwargs), the DQN head on its frozen features (:class:`DQNPolicyNet` as
``configs/rl.yaml`` builds it) and the policy classifier's own CNN — for ``--steps`` Adam steps
on fixed random batches, once per environment variant, each in a fresh process (the caps are
read when the kernels are first dispatched). It prints, per variant, the weight fingerprint of
each net and the largest absolute weight difference to the first variant.

A variant that caps the instruction set makes this host run the code paths of a host that has
no more than that set: ``avx2`` here is what an AVX2-only host runs (up to its cache sizes,
which oneDNN's blocking may read; see docs/benchmarks.md, "Across CPU types").

``python benchmarks/isa_drift.py [--steps 20] [--out benchmarks/results/isa_drift.json]``
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import time
from pathlib import Path

VARIANTS: dict[str, dict[str, str]] = {
    "default": {},
    "aten_avx2": {"ATEN_CPU_CAPABILITY": "avx2"},
    "onednn_avx2": {"ONEDNN_MAX_CPU_ISA": "AVX2"},
    "mkl_avx2": {"MKL_ENABLE_INSTRUCTIONS": "AVX2", "MKL_CBWR": "AVX2"},
    "onednn_mkl_avx2": {"ONEDNN_MAX_CPU_ISA": "AVX2", "MKL_ENABLE_INSTRUCTIONS": "AVX2"},
    "avx2": {
        "ATEN_CPU_CAPABILITY": "avx2",
        "ONEDNN_MAX_CPU_ISA": "AVX2",
        "MKL_ENABLE_INSTRUCTIONS": "AVX2",
        "MKL_CBWR": "AVX2",
    },
}
"""Environment settings per variant (``default``: the host's own best kernels)."""

ISA_VARIABLES = ("ATEN_CPU_CAPABILITY", "ONEDNN_MAX_CPU_ISA", "MKL_ENABLE_INSTRUCTIONS", "MKL_CBWR")


def _train_once(steps: int, out: Path) -> None:
    """Train the three nets in this process and write their weights to ``out`` (torch.save)."""
    import torch
    from torch import nn

    from defix_sumo.agents.checkpoint import load_model, weights_fingerprint
    from defix_sumo.agents.il_net import KIND as IL_KIND
    from defix_sumo.agents.il_net import BrakeNet
    from defix_sumo.agents.policy_classifier import PolicyClassifierNet
    from defix_sumo.resources import project_root
    from defix_sumo.stage2.rl_config import TrainRLConfig
    from defix_sumo.stage2.rl_model import make_policy_net

    torch.set_num_threads(1)
    il_path = project_root() / "models" / "il" / "best.pt"
    il, _ = load_model(il_path, IL_KIND)
    kwargs = dict(il.init_kwargs)
    gen = torch.Generator().manual_seed(0)
    c, (h, w) = kwargs["in_channels"], kwargs["image_size"]
    batch = 16

    def inputs() -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        raster = (torch.rand(batch, c, h, w, generator=gen) > 0.9).float()
        target = torch.randn(batch, 2, generator=gen)
        speeds = torch.rand(batch, kwargs["speed_len"], generator=gen) * 10
        return raster, target, speeds

    seconds: dict[str, float] = {}

    def fit(net: nn.Module, loss_of, params) -> None:  # type: ignore[no-untyped-def]
        optim = torch.optim.Adam(params, lr=1e-3)
        batches = [inputs() for _ in range(steps)]
        start = time.perf_counter()
        for batch_inputs in batches:
            optim.zero_grad()
            loss_of(net, *batch_inputs).backward()
            optim.step()
        seconds[type(net).__name__] = time.perf_counter() - start

    nets: dict[str, nn.Module] = {}
    torch.manual_seed(0)
    brake = BrakeNet(**kwargs).train()
    fit(
        brake,
        lambda n, r, t, s: nn.functional.binary_cross_entropy_with_logits(
            n(r, t, s).squeeze(-1), (t[:, 0] > 0).float()
        ),
        brake.parameters(),
    )
    nets["il_brake_net"] = brake

    torch.manual_seed(0)
    policy = make_policy_net(il_path, TrainRLConfig())
    fit(
        policy,
        lambda n, r, t, s: (n(r, t, s) - t[:, :1]).pow(2).mean(),
        policy.head.parameters(),
    )
    nets["dqn_policy"] = policy

    torch.manual_seed(0)
    classifier = PolicyClassifierNet(["il", "a", "b"], **kwargs).train()
    fit(
        classifier,
        lambda n, r, t, s: nn.functional.cross_entropy(n(r, t, s), (t[:, 0] > 0).long()),
        classifier.parameters(),
    )
    nets["policy_classifier"] = classifier

    torch.save(
        {
            "capability": torch.backends.cpu.get_cpu_capability(),
            "fingerprints": {k: weights_fingerprint(v) for k, v in nets.items()},
            "seconds": dict(zip(nets, seconds.values(), strict=True)),
            "weights": {k: v.state_dict() for k, v in nets.items()},
        },
        out,
    )


def _compare(runs: dict[str, dict]) -> dict[str, dict]:
    import torch

    first = next(iter(runs.values()))
    table = {}
    for name, run in runs.items():
        row = {"capability": run["capability"], "nets": {}}
        for net, fp in run["fingerprints"].items():
            ref, now = first["weights"][net], run["weights"][net]
            diff = max(float((ref[k].float() - now[k].float()).abs().max()) for k in ref)
            changed = sum(1 for k in ref if not torch.equal(ref[k], now[k]))
            row["nets"][net] = {
                "fingerprint": fp[:12],
                "train_s": round(run["seconds"][net], 3),
                "max_abs_diff": diff,
                "tensors_changed": changed,
                "tensors": len(ref),
            }
        table[name] = row
    return table


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--steps", type=int, default=20, help="Adam steps per net")
    ap.add_argument("--variants", default=",".join(VARIANTS), help="comma-separated")
    ap.add_argument("--out", type=Path, default=None, help="write the table as JSON")
    ap.add_argument("--_worker", type=Path, default=None, help=argparse.SUPPRESS)
    args = ap.parse_args()
    if args._worker is not None:
        _train_once(args.steps, args._worker)
        return

    import tempfile

    import torch

    runs = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.variants.split(","):
            env = {k: v for k, v in os.environ.items() if k not in ISA_VARIABLES}
            env.update(VARIANTS[name])
            out = Path(tmp) / f"{name}.pt"
            cmd = [sys.executable, __file__, "--steps", str(args.steps), "--_worker", str(out)]
            subprocess.run(cmd, env=env, check=True)
            runs[name] = torch.load(out, weights_only=False)
    table = _compare(runs)
    for name, row in table.items():
        cells = ", ".join(
            f"{net} {r['fingerprint']} (Δ {r['max_abs_diff']:.1e}, {r['train_s']:.2f} s, "
            f"{r['tensors_changed']}/{r['tensors']} tensors)"
            for net, r in row["nets"].items()
        )
        print(f"{name:16s} [{row['capability']}] {cells}")
    if args.out is not None:
        args.out.write_text(json.dumps({"steps": args.steps, "variants": table}, indent=1) + "\n")


if __name__ == "__main__":
    main()
