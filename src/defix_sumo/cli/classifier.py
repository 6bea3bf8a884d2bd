"""CLI verb ``train-classifier``: drive, label and train the DeFIX policy classifier."""

from __future__ import annotations

import argparse
from collections.abc import Callable
from pathlib import Path
from typing import Any

from defix_sumo.cli.common import _progress, _seeds


def _tick(bar: Any) -> Callable[[int, Any], None]:
    """A job callback that advances ``bar`` by one."""

    def tick(_index: int, _result: Any) -> None:
        bar.update(1)

    return tick


def cmd_train_classifier(argv: list[str]) -> int:
    """Collect labelled drives (IL's, each policy's on its own minis); train the classifier."""
    p = argparse.ArgumentParser(
        prog="defix_sumo train-classifier", description=cmd_train_classifier.__doc__
    )
    p.add_argument("--library", required=True, type=Path, help="policy library directory")
    p.add_argument(
        "--data",
        required=True,
        type=Path,
        help="drive samples go to DATA/train and DATA/held_out (reused when there)",
    )
    p.add_argument(
        "--out", default=None, type=Path, help="classifier folder (default LIB/classifier)"
    )
    p.add_argument("--config", default=None, help="YAML (default: configs/classifier.yaml)")
    p.add_argument("--policies", nargs="*", default=None, help="library policies to switch to")
    p.add_argument("--routes", default="train-fit", help="routes of the training drives")
    p.add_argument(
        "--held-out-routes",
        default="val",
        help="routes of the held-out drives, which pick the checkpoint (never short or long)",
    )
    p.add_argument("--limit", type=int, default=None, help="first N routes of each set")
    p.add_argument("--seeds", type=_seeds, default=(0,), help="comma-separated seeds")
    p.add_argument("--workers", type=int, default=1, help="parallel SUMO processes")
    p.add_argument(
        "--mini-seeds",
        type=_seeds,
        default=(0, 1),
        help="seeds of the drives through the library's training minis (DATA/minis)",
    )
    p.add_argument(
        "--no-minis", action="store_true", help="train on the route drives only (no DATA/minis)"
    )
    p.add_argument(
        "--no-policy-drives",
        action="store_true",
        help="leave out each library policy's own drives through its training minis "
        "(DATA/policies, --mini-seeds)",
    )
    p.add_argument(
        "--checkpoint", default=None, help="IL agent that drives (default: models/il_d2/best.pt)"
    )
    args = p.parse_args(argv)
    from defix_sumo.config import ConfigError, refuse_reported_set

    try:
        refuse_reported_set("train-classifier", "--routes", args.routes)
        refuse_reported_set("train-classifier", "--held-out-routes", args.held_out_routes)
    except ConfigError as exc:
        p.error(str(exc))
    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.config import load_yaml
    from defix_sumo.resources import project_root, resolve_network, resolve_routes
    from defix_sumo.stage2.classifier_data import (
        collect_classifier_data,
        collect_library_mini_data,
        collect_policy_mini_data,
        labels_report,
        library_minis,
        load_labelled,
        policy_drive_count,
    )
    from defix_sumo.stage2.train_classifier import (
        TrainClassifierConfig,
        library_classes,
        train_classifier,
    )

    cfg = load_yaml(
        TrainClassifierConfig,
        args.config or project_root() / "src" / "defix_sumo" / "configs" / "classifier.yaml",
    )
    names, class_of_kind = library_classes(args.library, args.policies)
    il = args.checkpoint or str(project_root() / "models" / "il_d2" / "best.pt")
    agent = AgentSpec("il", il)
    net = resolve_network(None)
    data = {}
    for split, routes in (("train", args.routes), ("held_out", args.held_out_routes)):
        _, files = resolve_routes(routes)
        files = files[: args.limit] if args.limit else files
        bar = _progress(len(files) * len(args.seeds), f"classifier data ({split})")
        try:
            npz = collect_classifier_data(
                files,
                args.seeds,
                agent,
                args.data / split,
                net_file=net,
                workers=args.workers,
                on_result=_tick(bar),
            )
        finally:
            bar.close()
        if split == "train" and not args.no_minis:
            n_minis = len(library_minis(args.library))
            bar = _progress(n_minis * len(args.mini_seeds), "classifier data (minis)")
            try:
                npz += collect_library_mini_data(
                    args.library,
                    args.mini_seeds,
                    agent,
                    args.data / "minis",
                    net_file=net,
                    workers=args.workers,
                    on_result=_tick(bar),
                )
            finally:
                bar.close()
        if split == "train" and not args.no_policy_drives:
            n_drives = policy_drive_count(args.library)
            bar = _progress(n_drives * len(args.mini_seeds), "classifier data (policy drives)")
            try:
                npz += collect_policy_mini_data(
                    args.library,
                    args.mini_seeds,
                    args.data / "policies",
                    net_file=net,
                    workers=args.workers,
                    on_result=_tick(bar),
                )
            finally:
                bar.close()
        data[split] = load_labelled(npz, class_of_kind, cfg.label_rule)
        print(f"{split}: {labels_report(data[split], names)}")
    out = args.out or args.library / "classifier"
    summary = train_classifier(
        data["train"],
        data["held_out"],
        names,
        out,
        cfg,
        il_checkpoint=il,
        meta={
            "library": str(args.library),
            "il_checkpoint": il,
            "routes": args.routes,
            "held_out_routes": args.held_out_routes,
            "seeds": list(args.seeds),
        },
    )
    best = summary["best"]
    for name in names:
        m = best[name]
        print(
            f"{name:<24} precision {m['precision']:.3f}  recall {m['recall']:.3f}  "
            f"(held-out support {m['support']})"
        )
    print(
        f"macro recall {best['macro_recall']:.3f}; wrote {out / 'best.pt'}, {out / 'confusion.png'}"
    )
    return 0
