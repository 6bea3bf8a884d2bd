"""Policy classifiers on states of a route set they were not trained or chosen on.

The loop picks a classifier's checkpoint, and its operating point (``il_recall_target``), on
the IL agent's ``val`` drives; its ``metrics.json`` reports those same states. This drives the
IL agent over another set (``short``: scored, never chosen on), keeps every 10th state with its
ground-truth label (``stage2/classifier_data``, the loop's own labelling) and prints each
classifier's precision and recall per class there, at the margin its checkpoint stores and at
the plain argmax. With ``--choose-on val --il-recall 0.98`` it also picks a margin for each
classifier on the IL agent's drives of that validation set (``choose_il_margin``, as
``il_recall_target`` does in training) and scores it on ``--routes``: the lever tried on a
classifier trained without it, e.g. ``models/defix/classifier/best.pt``; ``--write OUT.pt``
saves that classifier at its chosen margin, for ``evaluate --agent defix --classifier OUT.pt``.

``python benchmarks/classifier_operating_point.py --library RUN/lib --routes short
--data runs/op CLASSIFIER.pt [CLASSIFIER.pt ...] [--choose-on val] [--out FILE.json]``
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np


def il_states(
    route_set: str,
    folder: Path,
    il: Path,
    seeds: list[int],
    class_of_kind: dict[str, int],
    workers: int,
) -> dict[str, np.ndarray]:
    """The IL agent's states of ``route_set`` (every 10th step), labelled as the loop does;
    drives only what ``folder`` does not hold yet."""
    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.resources import project_root, resolve_routes
    from defix_sumo.stage2.classifier_data import collect_classifier_data, load_labelled

    _, routes = resolve_routes(route_set)
    files = collect_classifier_data(
        routes,
        seeds,
        AgentSpec("il", str(il)),
        folder,
        net_file=project_root() / "networks" / "town05.net.xml",
        workers=workers,
    )
    return load_labelled(files, class_of_kind)


def main() -> None:
    from defix_sumo.agents.checkpoint import build_model, load_checkpoint, save_checkpoint
    from defix_sumo.agents.policy_classifier import votes_of
    from defix_sumo.resources import project_root
    from defix_sumo.stage2.train_classifier import (
        choose_il_margin,
        confusion,
        library_classes,
        logits_of,
        per_class_metrics,
    )

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("classifiers", nargs="+", type=Path, help="policy classifier checkpoints")
    ap.add_argument("--library", type=Path, required=True, help="their policy library")
    ap.add_argument("--routes", default="short")
    ap.add_argument("--seeds", default="0")
    ap.add_argument("--il", type=Path, default=project_root() / "models" / "il" / "best.pt")
    ap.add_argument("--data", type=Path, required=True, help="where the IL drives' states go")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--choose-on", default=None, help="validation set to pick a margin on")
    ap.add_argument("--il-recall", type=float, default=0.98, help="with --choose-on")
    ap.add_argument(
        "--write",
        type=Path,
        default=None,
        help="with --choose-on: the (one) classifier at its "
        "chosen margin, as a checkpoint `evaluate --agent defix --classifier` drives with",
    )
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()
    if args.write is not None and (args.choose_on is None or len(args.classifiers) != 1):
        ap.error("--write needs --choose-on and exactly one classifier")
    seeds = [int(s) for s in args.seeds.split(",")]
    names, class_of_kind = library_classes(args.library)

    def states(route_set: str) -> dict[str, np.ndarray]:
        return il_states(
            route_set, args.data / route_set, args.il, seeds, class_of_kind, args.workers
        )

    choose = states(args.choose_on) if args.choose_on else None
    data = states(args.routes)
    counts = np.bincount(data["label"], minlength=len(names)).tolist()
    per_class = dict(zip(names, counts, strict=True))
    print(f"{args.routes}: {len(data['label'])} states, per class {per_class}\n")
    print("| classifier | margin | " + " | ".join(f"{n} precision / recall" for n in names) + " |")
    print("|---|---|" + "---|" * len(names))
    results = {}
    for path in args.classifiers:
        ckpt = load_checkpoint(path)
        net = build_model(ckpt)
        margins = {0.0, float(ckpt.extra.get("il_margin", 0.0))}
        if choose is not None:
            chosen = choose_il_margin(logits_of(net, choose), choose["label"], args.il_recall)
            margins.add(chosen)
            print(f"{path}: margin {chosen:.3f} for IL recall {args.il_recall} on {args.choose_on}")
            if args.write is not None:
                save_checkpoint(
                    args.write,
                    net,
                    ckpt.kind,
                    ckpt.model_kwargs,
                    config=ckpt.config,
                    metrics=ckpt.metrics,
                    raster_channels=ckpt.raster_channels,
                    extra={**ckpt.extra, "il_margin": chosen},
                )
        label = "/".join(path.resolve().parts[-4:-1])  # e.g. RUN/iter_0/classifier
        logits = logits_of(net, data)
        for margin in sorted(margins):
            matrix = confusion(data["label"], votes_of(logits, margin), len(names))
            metrics = per_class_metrics(matrix, names)
            results[f"{label}@{margin:.3f}"] = {**metrics, "confusion": matrix.tolist()}
            cells = [f"{metrics[n]['precision']:.2f} / {metrics[n]['recall']:.2f}" for n in names]
            print(f"| {label} | {margin:.2f} | " + " | ".join(cells) + " |")
    if args.out is not None:
        args.out.write_text(
            json.dumps({"routes": args.routes, "counts": counts, "results": results}, indent=1)
            + "\n"
        )


if __name__ == "__main__":
    main()
