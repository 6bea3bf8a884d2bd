"""CLI verb ``train-classifier``: drive, label and train the DeFIX policy classifier."""

from __future__ import annotations

from pathlib import Path

from defix_sumo.cli.common import VerbParser, _progress, _seeds


def cmd_train_classifier(argv: list[str]) -> int:
    """Collect labelled drives (IL's, each policy's on its own minis); train the classifier."""
    p = VerbParser(prog="defix_sumo train-classifier", description=cmd_train_classifier.__doc__)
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
        "--checkpoint", default=None, help="IL agent that drives (default: models/il/best.pt)"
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
    from defix_sumo.resources import configs_dir, project_root, resolve_network, resolve_routes
    from defix_sumo.stage2.classifier_data import (
        ClassifierDrives,
        collect_labelled,
        labels_report,
    )
    from defix_sumo.stage2.train_classifier import (
        TrainClassifierConfig,
        library_classes,
        train_classifier,
    )

    cfg = load_yaml(
        TrainClassifierConfig,
        args.config or configs_dir() / "classifier.yaml",
    )
    names, class_of_kind = library_classes(args.library, args.policies)
    il = args.checkpoint or str(project_root() / "models" / "il" / "best.pt")

    def files(routes: str) -> list[Path]:
        found = resolve_routes(routes)[1]
        return found[: args.limit] if args.limit else found

    drives = ClassifierDrives(
        train_routes=files(args.routes),
        held_out_routes=files(args.held_out_routes),
        seeds=args.seeds,
        mini_seeds=args.mini_seeds,
        library_minis=not args.no_minis,
        policy_drives=not args.no_policy_drives,
    )
    data = collect_labelled(
        drives,
        AgentSpec("il", il),
        args.library,
        args.data,
        class_of_kind,
        cfg.label_rule,
        net_file=resolve_network(None),
        workers=args.workers,
        progress=_progress,
    )
    for split in ("train", "held_out"):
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
