"""Which lever makes the policy classifier hand over where a policy belongs, out of sample.

Issue 38's switch targets, held out: precision ≥ 0.5 for every policy class and IL recall
≥ 0.98. Each lever trains a classifier from scratch on the same labelled drives (``DATA`` as
``train-classifier --data`` leaves it: the IL agent's ``train-fit`` drives and library minis,
each policy's own minis; ``DATA/held_out``: the ``val`` drives, which pick the checkpoint and
every operating point) and is scored on the IL agent's states of ``--routes`` (``short``:
scored, never chosen on; ``classifier_operating_point.il_states``). Each classifier is scored
at three operating points chosen on ``val`` (with ``--choose-also val-long``, on the IL agent's
states of both validation shapes): the plain argmax, one margin for the target IL
recall (``choose_il_margin``), and a margin per class for both targets
(``choose_class_margins``).

Levers (``configs/classifier.yaml`` otherwise):

* ``shipped``: class-weighted loss, every state once an epoch (the recipe as shipped);
* ``balanced``: no loss weights, each class drawn equally often (``sampling: balanced``);
* ``plain``: no loss weights, every state once an epoch;
* ``two_stage``: "IL or not" (class-weighted), then "which policy" on the policy states; its
  logits are the joint log-probabilities ``log p(IL)``, ``log p(not IL) + log p(c | not IL)``;
* ``more_states``: the shipped recipe on more states of the rare kinds: the IL agent also drives
  ``--extra-minis`` (training variations of the library's minis, ``benchmarks/vary_minis.py``;
  seeds 0 and 1, every 2nd step, as the library's minis), which stay on the training network.

``python benchmarks/classifier_levers.py --library models/defix --data DATA --score-data
SCORE --routes short --seeds 0 [--levers shipped,balanced] [--out FILE.json]``
"""

from __future__ import annotations

import argparse
import json
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import torch

sys.path.insert(0, str(Path(__file__).resolve().parent))
from classifier_operating_point import il_states  # noqa: E402

LEVERS: dict[str, dict[str, Any]] = {
    "shipped": {},
    "balanced": {"class_weighting": False, "sampling": "balanced"},
    "plain": {"class_weighting": False},
    "two_stage": {},
    "more_states": {},
}
"""Lever → its overrides of ``configs/classifier.yaml`` (``two_stage`` trains two nets)."""
IL_RECALL_TARGET = 0.98
PRECISION_TARGET = 0.5


def log_softmax(logits: np.ndarray) -> np.ndarray:
    """Per-row log-probabilities of logits ``[n, K]``."""
    return torch.log_softmax(torch.from_numpy(logits), dim=1).numpy()


def main() -> None:
    from defix_sumo.agents.checkpoint import build_model, load_checkpoint
    from defix_sumo.agents.policy_classifier import votes_of
    from defix_sumo.resources import project_root
    from defix_sumo.stage2.classifier_data import load_data_dir, load_labelled
    from defix_sumo.stage2.train_classifier import (
        TrainClassifierConfig,
        choose_class_margins,
        choose_il_margin,
        confusion,
        library_classes,
        logits_of,
        per_class_metrics,
        train_classifier,
    )

    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--library", type=Path, required=True)
    ap.add_argument("--data", type=Path, required=True, help="train-classifier --data folder")
    ap.add_argument("--score-data", type=Path, required=True, help="where --routes' states go")
    ap.add_argument("--routes", default="short")
    ap.add_argument("--seeds", default="0", help="of the --routes drives")
    ap.add_argument("--train-seeds", default="0", help="classifier training seeds")
    ap.add_argument("--levers", default=",".join(LEVERS))
    ap.add_argument("--il", type=Path, default=project_root() / "models" / "il" / "best.pt")
    ap.add_argument("--work", type=Path, required=True, help="where the classifiers go")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument(
        "--choose-also",
        default=None,
        help="another validation set whose IL states join val's in choosing the operating "
        "points (e.g. val-long; never an evaluation set)",
    )
    ap.add_argument("--extra-minis", type=Path, nargs="*", default=[], help="for more_states")
    ap.add_argument("--out", type=Path, default=None)
    args = ap.parse_args()

    names, class_of_kind = library_classes(args.library)
    base = TrainClassifierConfig.default()
    data = load_data_dir(args.data, class_of_kind, base.label_rule)
    train, val = data["train"], data["held_out"]
    seeds = [int(s) for s in args.seeds.split(",")]
    levers = args.levers.split(",")
    extra = None
    if "more_states" in levers:
        from defix_sumo.agents.registry import AgentSpec
        from defix_sumo.stage2.classifier_data import MINI_EVERY_N, collect_classifier_data

        minis = sorted(m for folder in args.extra_minis for m in folder.glob("*.rou.xml"))
        if not minis:
            ap.error("lever more_states needs --extra-minis")
        files = collect_classifier_data(
            minis,
            [0, 1],
            AgentSpec("il", str(args.il)),
            args.work / "extra_minis_data",
            net_file=project_root() / "networks" / "town05.net.xml",
            workers=args.workers,
            every_n=MINI_EVERY_N,
        )
        more = load_labelled(files, class_of_kind, base.label_rule)
        extra = {k: np.concatenate([train[k], more[k]]) for k in train}
    score = il_states(
        args.routes, args.score_data / args.routes, args.il, seeds, class_of_kind, args.workers
    )
    also = (
        il_states(
            args.choose_also,
            args.score_data / args.choose_also,
            args.il,
            [0],
            class_of_kind,
            args.workers,
        )
        if args.choose_also
        else None
    )
    choose_name = f"val+{args.choose_also}" if also is not None else "val"
    choose_labels = val["label"] if also is None else np.concatenate([val["label"], also["label"]])
    counts = {
        "train": np.bincount(train["label"], minlength=len(names)).tolist(),
        **(
            {"train more_states": np.bincount(extra["label"], minlength=len(names)).tolist()}
            if extra is not None
            else {}
        ),
        "val": np.bincount(val["label"], minlength=len(names)).tolist(),
        choose_name: np.bincount(choose_labels, minlength=len(names)).tolist(),
        args.routes: np.bincount(score["label"], minlength=len(names)).tolist(),
    }
    print(f"states per class {names}: {counts}\n", flush=True)

    def fit(cfg: TrainClassifierConfig, tr: dict, ho: dict, cls: list[str], out: Path) -> Any:
        if not (out / "best.pt").is_file():
            train_classifier(tr, ho, cls, out, cfg, il_checkpoint=args.il)
        return build_model(load_checkpoint(out / "best.pt"))

    def subset(data: dict[str, np.ndarray], keep: np.ndarray) -> dict:
        return {k: v[keep] for k, v in data.items()}

    def policy_or_not(data: dict[str, np.ndarray]) -> dict:
        return {**data, "label": (data["label"] > 0).astype(np.int64)}

    rows = []
    print("| lever | seed | operating point | " + " | ".join(names) + " | targets met |")
    print("|---|---|---|" + "---|" * (len(names) + 1))
    for lever in levers:
        for seed in (int(s) for s in args.train_seeds.split(",")):
            cfg = replace(base, **LEVERS[lever], seed=seed)
            out = args.work / f"{lever}_s{seed}"
            t0 = time.perf_counter()
            if lever == "two_stage":
                gate = fit(
                    cfg, policy_or_not(train), policy_or_not(val), ["il", "policy"], out / "gate"
                )
                which = fit(  # on the policy states: the IL class is empty and weighs 0
                    cfg,
                    subset(train, train["label"] > 0),
                    subset(val, val["label"] > 0),
                    names,
                    out / "which",
                )

                def joint(data: dict[str, np.ndarray], gate: Any = gate, which: Any = which) -> Any:
                    g, w = (
                        log_softmax(logits_of(gate, data)),
                        log_softmax(logits_of(which, data)[:, 1:]),
                    )
                    return np.concatenate([g[:, :1], g[:, 1:2] + w], axis=1)

                logits = {"val": joint(val), args.routes: joint(score)}
                if also is not None:
                    logits["also"] = joint(also)
            else:
                states = extra if lever == "more_states" and extra is not None else train
                net = fit(cfg, states, val, names, out)
                logits = {"val": logits_of(net, val), args.routes: logits_of(net, score)}
                if also is not None:
                    logits["also"] = logits_of(net, also)
            logits[choose_name] = (
                logits["val"] if also is None else np.concatenate([logits["val"], logits["also"]])
            )
            wall = time.perf_counter() - t0
            points: dict[str, Any] = {
                "argmax": 0.0,
                "one margin": choose_il_margin(
                    logits[choose_name], choose_labels, IL_RECALL_TARGET
                ),
                "per class": choose_class_margins(
                    logits[choose_name], choose_labels, IL_RECALL_TARGET, PRECISION_TARGET
                ),
            }
            for point, margins in points.items():
                row: dict[str, Any] = {
                    "lever": lever,
                    "seed": seed,
                    "point": point,
                    "margins": margins,
                    "train_wall_s": wall,
                }
                splits = {choose_name: choose_labels, args.routes: score["label"]}
                for split, labels in splits.items():
                    matrix = confusion(labels, votes_of(logits[split], margins), len(names))
                    row[split] = {**per_class_metrics(matrix, names), "confusion": matrix.tolist()}
                scored = row[args.routes]
                met = scored["il"]["recall"] >= IL_RECALL_TARGET and all(
                    scored[n]["precision"] >= PRECISION_TARGET for n in names[1:]
                )
                row["targets_met"] = bool(met)
                rows.append(row)
                cells = [f"{scored[n]['precision']:.2f} / {scored[n]['recall']:.2f}" for n in names]
                print(
                    f"| {lever} | {seed} | {point} | "
                    + " | ".join(cells)
                    + f" | {'yes' if met else 'no'} |",
                    flush=True,
                )
    if args.out is not None:
        args.out.write_text(
            json.dumps(
                {
                    "library": str(args.library),
                    "routes": args.routes,
                    "seeds": seeds,
                    "class_names": names,
                    "counts": counts,
                    "il_recall_target": IL_RECALL_TARGET,
                    "precision_target": PRECISION_TARGET,
                    "cells": "precision / recall on the scored set",
                    "chosen_on": choose_name,
                    "rows": rows,
                },
                indent=1,
            )
            + "\n"
        )


if __name__ == "__main__":
    main()
