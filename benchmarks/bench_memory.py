"""Peak memory (RSS) of ``collect``, ``train-il`` and ``evaluate`` as subprocesses.

Each stage runs as ``python -m defix_sumo VERB ...`` under a fresh intermediate process that
reports ``resource.getrusage(RUSAGE_CHILDREN).ru_maxrss`` once the stage has exited: the peak
RSS of the largest single process of that stage (the CLI process, or one of its ``--workers``
processes; with N workers the total is at most N + 1 times that figure).

Stages, in order (each feeds the next): collect D0 from the autopilot on the train set ->
train-il on it -> evaluate the autopilot and the trained IL agent on the short set.

Usage:
  python benchmarks/bench_memory.py [--limit 2] [--samples 400] [--epochs 1] [--eval-limit 2]
      [--workers 1]

The defaults are a small scale (minutes); the default traffic (60 vehicles, 30 pedestrians) and
raster are used throughout. ``--limit 0 --samples 20000 --epochs 12 --eval-limit 0`` is the full
Stage 1 scale. Writes benchmarks/results/memory.json.
"""

from __future__ import annotations

import argparse
import json
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from bench_scaling import RESULTS, ROOT, il_needs_raster_workaround, load, machine  # noqa: E402


def measure_child(cmd: list[str]) -> None:
    """Intermediate process: run ``cmd``, then print its peak RSS and wall time as JSON."""
    t0 = time.perf_counter()
    proc = subprocess.run(
        cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True
    )
    wall = time.perf_counter() - t0
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    print(
        json.dumps(
            {
                "rc": proc.returncode,
                "peak_rss_mib": round(usage.ru_maxrss / 1024, 1),  # Linux: KiB
                "wall_s": round(wall, 2),
                "cpu_s": round(usage.ru_utime + usage.ru_stime, 2),
                "stderr_tail": proc.stderr[-2000:] if proc.returncode else "",
            }
        )
    )


TRAIN_VIA_API = (
    "import sys; from dataclasses import replace; from pathlib import Path; "
    "from defix_sumo.stage1.train_il import TrainILConfig, train_il; "
    "train_il(Path(sys.argv[1]), Path(sys.argv[2]), "
    "replace(TrainILConfig.default(), epochs=int(sys.argv[3])))"
)
"""``train-il`` through the Python API, for a checkout whose ``train-il`` verb does not start."""


class StageFailed(RuntimeError):
    pass


def run_stage(name: str, verb_args: list[str], cmd: list[str] | None = None) -> dict:
    cmd = cmd or [sys.executable, "-m", "defix_sumo", *verb_args]
    before = load()
    out = subprocess.run(
        [sys.executable, __file__, "--measure", "--", *cmd],
        check=True,
        capture_output=True,
        text=True,
        cwd=ROOT,
    )
    row = json.loads(out.stdout.strip().splitlines()[-1])
    if row["rc"] != 0:
        raise StageFailed(f"{name} failed ({row['rc']}):\n{row['stderr_tail']}")
    row.pop("stderr_tail")
    row.update({"stage": name, "command": " ".join(["python", *cmd[1:]]), "load_before": before})
    row["load_after"] = load()
    print(
        f"{name:<16} peak RSS {row['peak_rss_mib']:7.1f} MiB  wall {row['wall_s']:6.1f} s  "
        f"load {row['load_after']}",
        flush=True,
    )
    return row


def main() -> None:
    if len(sys.argv) > 2 and sys.argv[1] == "--measure":
        measure_child(sys.argv[sys.argv.index("--") + 1 :])
        return
    p = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    p.add_argument("--limit", type=int, default=2, help="train routes for collect (0 = all)")
    p.add_argument("--samples", type=int, default=400, help="collect sample budget")
    p.add_argument("--epochs", type=int, default=1, help="train-il epochs")
    p.add_argument("--eval-limit", type=int, default=2, help="short routes to evaluate (0 = all)")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--no-fallback", action="store_true", help="no train_il() API fallback")
    p.add_argument("--keep", type=Path, default=None, help="keep the stage outputs here")
    p.add_argument("--out", type=Path, default=RESULTS / "memory.json")
    args = p.parse_args()
    doc: dict = {
        "machine": machine(),
        "command": " ".join(["python", *sys.argv]),
        "load_at_start": load(),
        "started": time.strftime("%Y-%m-%d %H:%M:%S"),
        "measure": "ru_maxrss of RUSAGE_CHILDREN: peak RSS of a stage's largest single process",
        "stages": [],
    }
    tmp_ctx = tempfile.TemporaryDirectory(prefix="bench_memory_")
    work = args.keep or Path(tmp_ctx.name)
    work.mkdir(parents=True, exist_ok=True)
    lim = ["--limit", str(args.limit)] if args.limit else []
    elim = ["--limit", str(args.eval_limit)] if args.eval_limit else []
    w = ["--workers", str(args.workers)]
    data, ckpt = work / "data", work / "il"
    ep = ["--epochs", str(args.epochs)]
    il_cfg: list[str] = []
    if il_needs_raster_workaround():
        (work / "il_episode.yaml").write_text("observer_raster_every_n: 1\n")
        il_cfg = ["--config", str(work / "il_episode.yaml")]
        doc["il_episode_config"] = "observer_raster_every_n: 1 (ILAgent lacks needs_raster)"
    try:
        stages = [
            ("collect", ["collect", "--routes", "train", *lim, "--samples", str(args.samples),
                         "--out", str(data), *w]),
            ("train-il", ["train-il", "--data", str(data), "--out", str(ckpt), *ep]),
            ("evaluate autopilot", ["evaluate", "--routes", "short", *elim,
                                    "--out", str(work / "eval_ap"), *w]),
            ("evaluate il", ["evaluate", "--agent", "il", "--checkpoint", str(ckpt / "best.pt"),
                             "--routes", "short", *elim, "--out", str(work / "eval_il"), *w,
                             *il_cfg]),
        ]  # fmt: skip
        for name, verb_args in stages:
            try:
                doc["stages"].append(run_stage(name, verb_args))
            except StageFailed as exc:
                if name != "train-il" or args.no_fallback:
                    raise SystemExit(str(exc)) from None
                print(f"train-il verb failed, timing train_il() instead:\n{exc}", flush=True)
                api = [sys.executable, "-c", TRAIN_VIA_API, str(data), str(ckpt), str(args.epochs)]
                row = run_stage("train-il (API)", [], api)
                row["note"] = "the train-il verb failed: " + str(exc).strip().splitlines()[-1]
                doc["stages"].append(row)
    finally:
        tmp_ctx.cleanup()
    doc["load_at_end"] = load()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(doc, indent=2) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
