"""CLI verbs ``loop`` (the DeFIX loop, resumable), ``report`` (Table II of a run) and ``ship``."""

from __future__ import annotations

from pathlib import Path

from defix_sumo.cli.common import VerbParser


def cmd_loop(argv: list[str]) -> int:
    """Run the DeFIX loop: evaluate, mine, fix with RL, retrain the classifier, evaluate."""
    from defix_sumo.runtime.workers import BACKENDS

    p = VerbParser(prog="defix_sumo loop", description=cmd_loop.__doc__)
    p.add_argument("--config", required=True, help="loop YAML (configs/tiny|quick|full.yaml)")
    p.add_argument("--run", required=True, type=Path, help="run directory (resumed when it exists)")
    p.add_argument("--iterations", type=int, default=None, help="override the config's")
    p.add_argument(
        "--from",
        dest="start_from",
        type=Path,
        default=None,
        help="a shipped DeFIX agent (ship --out DIR) whose iterations this run goes on from",
    )
    p.add_argument("--workers", type=int, default=None, help="parallel SUMO processes")
    p.add_argument(
        "--backend",
        choices=sorted(BACKENDS),
        default=None,
        help="where route drives run (default: the config's, process); RL trains locally",
    )
    p.add_argument("--address", default=None, help="Ray cluster address (with --backend ray)")
    args = p.parse_args(argv)
    from dataclasses import replace

    from defix_sumo.resources import configs_dir
    from defix_sumo.stage2.loop import LoopConfig, run_loop
    from defix_sumo.stage2.report import render_report

    path = Path(args.config)
    bundled = configs_dir() / path.name
    if not path.is_file() and path.parent == Path(".") and bundled.is_file():  # a bare name
        path = bundled
    cfg = LoopConfig.load(path)
    if args.workers is not None:
        cfg = replace(cfg, workers=args.workers)
    if args.backend is not None:
        cfg = replace(cfg, backend=args.backend)
    if args.address is not None:
        cfg = replace(cfg, ray_address=args.address)
    out = run_loop(
        cfg,
        args.run,
        iterations=args.iterations,
        say=lambda m: print(f"[loop] {m}"),
        start_from=args.start_from,
    )
    print(f"[loop] stopped: {out['stopped']}")
    if not out["iterations"]:
        print("[loop] no iteration finished: nothing to report")
        return 0
    print(render_report(args.run))
    return 0


def cmd_report(argv: list[str]) -> int:
    """Render a loop run's Table II (markdown) and infractions chart."""
    p = VerbParser(prog="defix_sumo report", description=cmd_report.__doc__)
    p.add_argument("run", type=Path, nargs="?", default=None, help="a loop run directory")
    p.add_argument(
        "--run", dest="run_option", type=Path, default=None, help="the same, as loop names it"
    )
    args = p.parse_args(argv)
    args.run = args.run or args.run_option
    if args.run is None:
        p.error("give the loop run directory: report RUN (or --run RUN)")
    from defix_sumo.stage2.report import render_report

    print(render_report(args.run))
    print(f"wrote {args.run / 'report.md'} and {args.run / 'infractions.png'}")
    return 0


def cmd_ship(argv: list[str]) -> int:
    """Ship a loop iteration's DeFIX agent (library, minis, classifier) with its model card."""
    p = VerbParser(prog="defix_sumo ship", description=cmd_ship.__doc__)
    p.add_argument("run", type=Path, help="a loop run directory")
    p.add_argument("--iteration", type=int, required=True, help="whose agent to ship (K)")
    p.add_argument("--out", type=Path, required=True, help="destination, e.g. models/defix")
    p.add_argument("--commit", default=None, help="the commit the run ran (default: git HEAD)")
    p.add_argument("--config", default="CONFIG.yaml", help="the loop config it ran, for the card")
    args = p.parse_args(argv)
    from defix_sumo.stage2.ship import ship

    card = ship(args.run, args.iteration, args.out, commit=args.commit, config_name=args.config)
    print(f"shipped {card['what']} to {args.out} ({len(card['policies'])} policies)")
    print(f"wrote {args.out / 'model.json'} and {args.out / 'README.md'}")
    return 0
