"""Assemble the shipped DeFIX agent ``models/defix/``: library policies + their training minis.

Either from a ``loop`` run — its library and the classifier of iteration K, which is exactly
the agent that iteration evaluated:

    python benchmarks/ship_defix_agent.py --from-loop runs/full --iteration 1 --out models/defix

or from separate training runs (``benchmarks/stage2_targets.sh`` and the vehicle-grid runs of
docs/results.md), the classifier then trained by ``train-classifier`` (the command is recorded
in ``models/defix/README.md``):

    python benchmarks/ship_defix_agent.py --policy stuck_vehicle=runs/x/lib/g16_s0 \\
        --policy static_obstacle=runs/t11/lib/static_obstacle_s0 --out models/defix

Mini-scenarios are copied beside the policies so the library is self-contained.
"""

from __future__ import annotations

import argparse
import json
import shutil
from pathlib import Path

from defix_sumo.pipeline.library import PolicyEntry, PolicyLibrary


def main() -> None:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--policy", action="append", default=[], help="NAME=TRAIN_RUN_DIR")
    p.add_argument("--from-loop", type=Path, help="a loop RUN_DIR: ship its library")
    p.add_argument("--iteration", type=int, help="with --from-loop: whose classifier to ship")
    p.add_argument("--out", type=Path, default=Path("models/defix"))
    p.add_argument("--commit", help="with --from-loop: the commit the run ran (default: HEAD)")
    args = p.parse_args()
    policies = [tuple(item.split("=", 1)) for item in args.policy]
    if args.from_loop is not None:
        if args.iteration is None:
            p.error("--from-loop needs --iteration K")
        loop_lib = PolicyLibrary(args.from_loop / "lib")
        policies += [(e.name, str(args.from_loop / "lib" / e.name)) for e in loop_lib.entries()]
        clf = args.from_loop / f"iter_{args.iteration}" / "classifier"
        (args.out / "classifier").mkdir(parents=True, exist_ok=True)
        for f in ("best.pt", "metrics.json", "confusion.png"):
            shutil.copy2(clf / f, args.out / "classifier" / f)
    if not policies:
        p.error("nothing to ship: give --policy NAME=DIR or --from-loop RUN")
    lib = PolicyLibrary(args.out)
    for name, run in policies:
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
    if args.from_loop is not None:
        card = loop_card(args.from_loop, args.iteration, args.out, args.commit)
        (args.out / "model.json").write_text(json.dumps(card, indent=2) + "\n")
        print(f"wrote {args.out / 'model.json'}")


def _sha256(path: Path) -> str:
    import hashlib

    return hashlib.sha256(path.read_bytes()).hexdigest()


def loop_card(run: Path, iteration: int, out: Path, commit: str | None = None) -> dict:
    """``model.json`` for an agent shipped from a loop run: what made it and how it scored.

    Everything comes from the run's own files (``config.yaml``, ``lib/*/metrics.json``,
    ``iter_K/classifier/metrics.json``, ``iter_K/eval_SET/summary.json``, ``iter_K/pick.json``).
    """
    import subprocess

    import yaml

    cfg = yaml.safe_load((run / "config.yaml").read_text())
    it = run / f"iter_{iteration}"
    commit = (
        commit
        or subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=False
        ).stdout.strip()
    )
    policies = {}
    for entry in PolicyLibrary(out).entries():
        m = json.loads((out / entry.name / "metrics.json").read_text())
        policies[entry.name] = {
            "scenario_kind": m.get("scenario_kind"),
            "frames": m.get("frames"),
            "wall_s": round(float(m.get("wall_s", 0.0)), 1),
            "train_minis": len(m.get("scenarios", [])),
            "training_success": m.get("best_eval_success_rate"),
        }
    clf = json.loads((it / "classifier" / "metrics.json").read_text())
    best = clf["best"]
    names = clf["class_names"]
    evaluation = {}
    for set_name in cfg.get("eval_sets", []):
        summ = json.loads((it / f"eval_{set_name}" / "summary.json").read_text())
        evaluation[set_name] = {
            "command": (
                f"python -m defix_sumo evaluate --agent defix --library {out} --routes {set_name}"
                f" --seeds {','.join(map(str, cfg['eval_seeds']))} --workers 2"
            ),
            "runs": len(summ.get("routes", [])),
            "mean": summ["mean"],
            "std": summ["std"],
            "per_seed_mean": summ["per_seed_mean"],
            "source": str(it / f"eval_{set_name}" / "summary.json"),
        }
    picks = {}
    for k in range(iteration + 1):
        pick = json.loads((run / f"iter_{k}" / "pick.json").read_text())
        picks[f"iter_{k}"] = {key: pick.get(key) for key in ("kind", "occurrences", "candidates")}
    return {
        "what": (
            f"the DeFIX agent of `loop` iteration {iteration}: IL ({cfg['il_checkpoint']}) + "
            f"{len(policies)} RL policies + the policy classifier"
        ),
        "commit": commit,
        "machine": "2-core VM (Intel Xeon, 24 GiB, no GPU), torch 2.13 CPU, SUMO 1.28",
        "command": [
            f"python -m defix_sumo loop --config full.yaml --run {run}",
            f"python benchmarks/ship_defix_agent.py --from-loop {run} --iteration {iteration}"
            f" --out {out}",
        ],
        "loop": {"config": cfg, "picks": picks},
        "policies": policies,
        "classifier": {
            "classes": names,
            "label_rule": clf["config"]["label_rule"],
            "epochs": clf["config"]["epochs"],
            "train_counts": clf["train_counts"],
            "held_out_counts": clf["held_out_counts"],
            "best_epoch": best["epoch"],
            "held_out_macro_recall": round(best["macro_recall"], 4),
            "held_out_recall": {n: round(best[n]["recall"], 4) for n in names},
            "held_out_precision": {n: round(best[n]["precision"], 4) for n in names},
            "wall_s": round(float(clf["wall_s"]), 1),
            "held_out": f"IL drives of the {cfg['classifier_held_out']} routes",
        },
        "sha256": {str(f.relative_to(out)): _sha256(f) for f in sorted(out.glob("*/best.pt"))},
        "evaluation": evaluation,
    }


if __name__ == "__main__":
    main()
