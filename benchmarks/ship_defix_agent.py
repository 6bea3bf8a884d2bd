"""Assemble the shipped DeFIX agent ``models/defix/``: library policies + their training minis.

The policies are copied from training runs (``benchmarks/stage2_targets.sh`` and the
vehicle-grid runs of docs/results.md), their mini-scenarios copied beside them so the library
is self-contained; the classifier is then trained by ``train-classifier`` (the command is
printed and recorded in ``models/defix/README.md``).

    python benchmarks/ship_defix_agent.py --policy stuck_vehicle=runs/x/lib/g16_s0 \\
        --policy static_obstacle=runs/t11/lib/static_obstacle_s0 --out models/defix
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

from defix_sumo.pipeline.library import PolicyEntry, PolicyLibrary


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--policy", action="append", required=True, help="NAME=TRAIN_RUN_DIR")
    p.add_argument("--out", type=Path, default=Path("models/defix"))
    args = p.parse_args()
    lib = PolicyLibrary(args.out)
    for item in args.policy:
        name, run = item.split("=", 1)
        run_dir = Path(run)
        metrics = json.loads((run_dir / "metrics.json").read_text())
        kind = str(metrics.get("scenario_kind") or name)
        (args.out / name).mkdir(parents=True, exist_ok=True)
        shutil.copy2(run_dir / "best.pt", args.out / name / "best.pt")
        for extra in ("config.yaml", "metrics.json", "learning_curve.png"):
            if (run_dir / extra).is_file():
                shutil.copy2(run_dir / extra, args.out / name / extra)
        minis = []
        for s in metrics["scenarios"]:
            dst = Path("minis") / kind / Path(s).name
            (args.out / dst).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(s, args.out / dst)
            minis.append(str(dst))
        entry = PolicyEntry.from_training(
            name, str(metrics.get("failure_kind", "")), kind, minis, metrics
        )
        lib.add(entry)
        print(f"{name}: {len(minis)} minis, success {entry.success_rate}")


if __name__ == "__main__":
    main()
