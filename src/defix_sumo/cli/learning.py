"""CLI verbs of Stage 1 learning: ``collect``, ``train-il``, ``dagger`` and ``stage1``.

They form one chain and sit together: ``collect`` writes the dataset the others train on, and
``train-il``, ``dagger`` (retraining each round) and ``stage1`` (the whole chain) read the same
IL training config through :func:`_train_config`.
"""

from __future__ import annotations

import argparse
import json
from pathlib import Path
from typing import Any

from defix_sumo.cli.common import (
    VerbParser,
    _add_run_args,
    _episode_config,
    _progress,
    _route_files,
)


def _train_config(args: argparse.Namespace) -> Any:
    """``TrainILConfig`` from ``args.config`` (default ``configs/il.yaml``), ``--epochs`` on top.

    ``dagger`` and ``stage1`` call it with a hand-made namespace, hence the tolerant ``getattr``.
    """
    from dataclasses import replace

    from defix_sumo.stage1.train_il import TrainILConfig, default_config_path

    cfg = TrainILConfig.from_yaml(args.config or default_config_path())
    if getattr(args, "epochs", None) is not None:
        cfg = replace(cfg, epochs=args.epochs)
    return cfg


def cmd_collect(argv: list[str]) -> int:
    """Drive routes with the autopilot and store a dataset sample every 10 steps (D0)."""
    p = VerbParser(prog="defix_sumo collect", description=cmd_collect.__doc__)
    p.add_argument("--agent", default="autopilot", help="the expert that drives and labels")
    p.add_argument("--checkpoint", default=None, help="checkpoint of a learned --agent")
    p.add_argument("--out", required=True, type=Path, help="dataset root")
    p.add_argument("--part", default="d0", help="dataset part name")
    p.add_argument("--samples", type=int, default=None, help="stop once the part has N samples")
    p.add_argument("--no-degradation", action="store_true", help="collect from a perfect raster")
    p.add_argument(
        "--standstill-keep",
        type=int,
        default=None,
        metavar="N",
        help="keep one in N 'brake' frames where the ego has stood still for the whole speed "
        "history (default 20; 1 keeps all)",
    )
    p.add_argument(
        "--moving-brake-every",
        type=int,
        default=0,
        metavar="N",
        help="while the expert brakes at more than 1 m/s, add a sample every N steps "
        "(default 0: the 10-step grid only; 2 oversamples the onsets of braking)",
    )
    _add_run_args(p)
    p.set_defaults(routes="train-fit")  # train less val: val stays unseen
    args = p.parse_args(argv)
    from dataclasses import replace

    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.resources import resolve_network
    from defix_sumo.stage1.collect import (
        COLLECT_DEGRADATION,
        STANDSTILL_KEEP_ONE_IN,
        CollectRequest,
        collect,
    )

    _name, files = _route_files(args)
    episode = _episode_config(args)
    if not args.no_degradation and not episode.degradation:
        episode = replace(episode, degradation=COLLECT_DEGRADATION)
    req = CollectRequest(
        agent=AgentSpec(args.agent, args.checkpoint),
        net_file=resolve_network(args.net),
        route_files=files,
        data_root=args.out,
        part_name=args.part,
        seeds=args.seeds,
        workers=args.workers,
        episode=episode,
        max_samples=args.samples,
        standstill_keep_one_in=args.standstill_keep or STANDSTILL_KEEP_ONE_IN,
        moving_brake_every_n=args.moving_brake_every,
        backend=args.backend,
        ray_address=args.address,
    )
    from defix_sumo.runtime.evaluate import check_inputs

    check_inputs(req.agent, files, req.net_file)  # before the bar and the dataset
    bar = _progress(len(files) * len(args.seeds), f"collect {args.part}")
    try:
        stats = collect(req, on_result=lambda _i, _o: bar.update(1))
    finally:
        bar.close()
    print(
        f"part {args.part}: {stats['part_count']} samples ({stats['samples_added']} new, "
        f"{stats['start_samples']} of them drive-offs after a stop, "
        f"{stats['moving_brake_samples']} brakes at speed off the 10-step grid) in {args.out}"
    )
    return 0


def cmd_train_il(argv: list[str]) -> int:
    """Train the IL brake classifier on a dataset (all parts) with validation on held-out routes."""
    p = VerbParser(prog="defix_sumo train-il", description=cmd_train_il.__doc__)
    p.add_argument("--data", required=True, type=Path, help="dataset root (collect --out)")
    p.add_argument("--out", required=True, type=Path, help="checkpoint directory")
    p.add_argument("--config", default=None, help="YAML (default: configs/il.yaml)")
    p.add_argument("--epochs", type=int, default=None, help="override the config's epochs")
    args = p.parse_args(argv)
    from defix_sumo.stage1.train_il import train_il

    metrics = train_il(args.data, args.out, _train_config(args))
    print(json.dumps({k: v for k, v in metrics.items() if not isinstance(v, list)}, indent=2))
    print(f"best checkpoint: {args.out / 'best.pt'}")
    return 0


def cmd_dagger(argv: list[str]) -> int:
    """DAgger: the IL agent drives, the autopilot corrects; append D1, D2 and retrain each round."""
    p = VerbParser(prog="defix_sumo dagger", description=cmd_dagger.__doc__)
    p.add_argument("--checkpoint", required=True, type=Path, help="IL checkpoint trained on D0")
    p.add_argument(
        "--data", required=True, type=Path, help="dataset root with D0; rounds add D1, D2, ..."
    )
    p.add_argument("--out", required=True, type=Path, help="one folder per round")
    p.add_argument("--rounds", type=int, default=2, help="DAgger rounds")
    p.add_argument("--samples", type=int, default=None, help="samples budget per round")
    p.add_argument("--train-config", dest="train_config", default=None, help="train-il YAML")
    p.add_argument("--epochs", type=int, default=None, help="override the config's epochs")
    p.add_argument(
        "--mode",
        choices=("takeover", "label"),
        default="takeover",
        help="takeover: the expert acts where the two disagree and only disagreements are "
        "recorded (the paper); label: the IL agent keeps the wheel and the expert labels every "
        "10th step (Ross et al.)",
    )
    _add_run_args(p)
    p.set_defaults(routes="train-fit")  # train less val: val stays unseen
    args = p.parse_args(argv)
    from defix_sumo.resources import resolve_network
    from defix_sumo.stage1.dagger import DaggerRequest, dagger

    _name, files = _route_files(args)
    ns = argparse.Namespace(config=args.train_config, epochs=args.epochs)
    req = DaggerRequest(
        checkpoint=args.checkpoint,
        data_root=args.data,
        net_file=resolve_network(args.net),
        route_files=files,
        out_dir=args.out,
        rounds=args.rounds,
        seeds=args.seeds,
        workers=args.workers,
        train_config=_train_config(ns),
        episode=_episode_config(args),
        samples_per_round=args.samples,
        mode=args.mode,
        backend=args.backend,
        ray_address=args.address,
    )
    summary = dagger(req)
    for r in summary["rounds"]:
        print(f"round {r['round']}: +{r['samples_added']} samples → {r['checkpoint']}")
    return 0


def cmd_stage1(argv: list[str]) -> int:
    """Stage 1 end to end: collect D0, train IL, DAgger ×2, evaluate all agents → Table I."""
    p = VerbParser(prog="defix_sumo stage1", description=cmd_stage1.__doc__)
    p.add_argument("--out", required=True, type=Path, help="the run folder (resumed)")
    p.add_argument("--report", type=Path, default=None, help="write the markdown table here")
    p.add_argument("--config", default=None, help="YAML Stage1Config (d0_samples, eval_seeds, ...)")
    p.add_argument("--train-config", default=None, help="train-il YAML")
    p.add_argument("--workers", type=int, default=None, help="parallel SUMO processes")
    args = p.parse_args(argv)
    from dataclasses import replace

    from defix_sumo.config import load_yaml
    from defix_sumo.stage1.run import Stage1Config, render_markdown, run_stage1

    cfg = load_yaml(Stage1Config, args.config)
    if args.workers is not None:
        cfg = replace(cfg, workers=args.workers)
    ns = argparse.Namespace(config=args.train_config, epochs=None)
    import shlex

    command = "python -m defix_sumo stage1 " + " ".join(shlex.quote(a) for a in argv)
    table = run_stage1(
        args.out, cfg, _train_config(ns), report=args.report, progress=print, command=command
    )
    print(render_markdown(table, args.out))
    return 0


def cmd_ship_il(argv: list[str]) -> int:
    """Ship a stage1 run's chosen IL round (weights, config, metrics) with its model card."""
    p = VerbParser(prog="defix_sumo ship-il", description=cmd_ship_il.__doc__)
    p.add_argument("run", type=Path, help="a stage1 run directory (with selection.json)")
    p.add_argument("--out", type=Path, required=True, help="destination, e.g. models/il")
    p.add_argument("--commit", default=None, help="the commit the run ran (default: git HEAD)")
    p.add_argument("--config", default="STAGE1.yaml", help="the stage1 config it ran, for the card")
    p.add_argument(
        "--train-config", dest="train_config", default="il.yaml", help="its train-il YAML"
    )
    args = p.parse_args(argv)
    from defix_sumo.stage1.ship import ship_il

    card = ship_il(
        args.run,
        args.out,
        commit=args.commit,
        config_name=args.config,
        train_config_name=args.train_config,
    )
    print(f"shipped {card['what']} to {args.out}")
    print(f"wrote {args.out / 'model.json'} and {args.out / 'README.md'}")
    return 0
