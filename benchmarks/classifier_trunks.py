"""The policy classifier's two forms on one loop run's classifier data: held-out recall and time.

``trunk: own`` (a CNN of its own, the default) against ``trunk: il_features`` (a head on the IL
net's frozen features: one image network a DeFIX step), both trained by
``stage2.train_classifier`` on the same labelled drives of ``RUN/classifier_data`` (the IL
agent's route drives and library minis, the policies' own drives; held out: the ``held_out``
drives, the validation routes) and ``configs/classifier.yaml`` otherwise.

Usage: python benchmarks/classifier_trunks.py RUN [--il models/il_d2/best.pt] [--head-epochs 4,20]
Writes benchmarks/results/classifier_trunks.json.
"""

from __future__ import annotations

import argparse
import json
import time
from dataclasses import replace
from pathlib import Path

from defix_sumo.resources import project_root
from defix_sumo.stage2.classifier_data import load_data_dir
from defix_sumo.stage2.train_classifier import (
    TrainClassifierConfig,
    library_classes,
    train_classifier,
)

ROOT = project_root()


def main() -> None:
    p = argparse.ArgumentParser()
    p.add_argument("run", type=Path, help="a loop run with lib/ and classifier_data/")
    p.add_argument("--il", type=Path, default=None, help="IL checkpoint (default: the run's)")
    p.add_argument("--head-epochs", default="4,20", help="epochs of the il_features head")
    p.add_argument(
        "--out", type=Path, default=ROOT / "benchmarks" / "results" / "classifier_trunks.json"
    )
    args = p.parse_args()
    import yaml

    run_cfg = yaml.safe_load((args.run / "config.yaml").read_text())
    il = args.il or ROOT / run_cfg["il_checkpoint"]
    base = replace(TrainClassifierConfig.default(), **run_cfg.get("classifier", {}))
    names, kinds = library_classes(args.run / "lib")
    data = load_data_dir(args.run / "classifier_data", kinds, base.label_rule)
    train, held = data["train"], data["held_out"]
    variants = [("own", base.epochs)] + [
        ("il_features", int(e)) for e in args.head_epochs.split(",")
    ]
    rows = []
    for trunk, epochs in variants:
        cfg = replace(base, trunk=trunk, epochs=epochs)
        out = args.run / "classifier_trunks" / f"{trunk}_{epochs}"
        t0 = time.perf_counter()
        summary = train_classifier(train, held, names, out, cfg, il_checkpoint=il)
        best = summary["best"]
        row = {
            "trunk": trunk,
            "epochs": epochs,
            "best_epoch": best["epoch"],
            "macro_recall": best["macro_recall"],
            "per_class": {
                n: {k: best[n][k] for k in ("recall", "precision", "support")} for n in names
            },
            "wall_s": time.perf_counter() - t0,
        }
        rows.append(row)
        cells = "  ".join(
            f"{n} R {best[n]['recall']:.3f} P {best[n]['precision']:.3f}" for n in names
        )
        print(
            f"{trunk:<12} {epochs:>3} epochs  macro recall {best['macro_recall']:.3f}  {cells}  "
            f"({row['wall_s']:.0f} s)",
            flush=True,
        )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(
        json.dumps(
            {
                "run": str(args.run),
                "il_checkpoint": str(il),
                "train_states": int(len(train["label"])),
                "held_out_states": int(len(held["label"])),
                "class_names": names,
                "results": rows,
            },
            indent=2,
        )
    )


if __name__ == "__main__":
    main()
