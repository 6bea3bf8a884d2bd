"""Command line: ``python -m defix_sumo VERB`` (or ``defix-sumo VERB``).

Verbs are small functions registered in :data:`VERBS`; each parses its own arguments and calls a
pipeline function, so everything the CLI does is also callable from Python.
"""

from __future__ import annotations

import argparse
import logging
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any

logger = logging.getLogger("defix_sumo")


def _seeds(text: str) -> tuple[int, ...]:
    try:
        return tuple(int(s) for s in text.split(",") if s.strip())
    except ValueError as exc:
        raise argparse.ArgumentTypeError(
            f"--seeds: comma-separated integers, got {text!r}"
        ) from exc


def _add_run_args(p: argparse.ArgumentParser) -> None:
    # the registry imports only the backends' own modules (stdlib; Ray is imported when used)
    from defix_sumo.pipeline.workers import BACKENDS

    p.add_argument(
        "--routes", default="short", help="route set (train/short/long), a directory or a .rou.xml"
    )
    p.add_argument("--net", default=None, help="SUMO network (default: the bundled town)")
    p.add_argument("--limit", type=int, default=None, help="use only the first N routes")
    p.add_argument("--seeds", type=_seeds, default=(0,), help="comma-separated seeds, e.g. 0,1,2")
    p.add_argument("--workers", type=int, default=1, help="parallel SUMO processes")
    p.add_argument("--backend", choices=tuple(BACKENDS), default="process")
    p.add_argument("--address", default=None, help="Ray cluster address (with --backend ray)")
    p.add_argument("--config", default=None, help="YAML episode config (see docs/configuration.md)")
    p.add_argument("--vehicles", type=int, default=None, help="background vehicles [count]")
    p.add_argument("--pedestrians", type=int, default=None, help="background pedestrians [count]")


def _episode_config(args: argparse.Namespace) -> Any:
    from defix_sumo.config import load_yaml
    from defix_sumo.pipeline.episode import EpisodeConfig

    cfg = load_yaml(EpisodeConfig, args.config)
    if args.vehicles is not None:
        cfg.traffic.vehicles = args.vehicles
    if args.pedestrians is not None:
        cfg.traffic.pedestrians = args.pedestrians
    return cfg


def _progress(total: int, desc: str) -> Any:
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="route", dynamic_ncols=True, file=sys.stderr)


def format_table(summary: dict[str, Any]) -> str:
    """A plain-text score table: one row per route × seed, then mean ± std."""
    rows = [
        f"{'route':<14} {'seed':>4} {'len[m]':>7} {'RC%':>7} {'IS':>6} {'DS%':>7}  "
        "end / infractions"
    ]
    for e in summary["routes"]:
        kinds = ",".join(sorted({i["type"] for i in e["infractions"]})) or "-"
        rows.append(
            f"{e['route_id']:<14} {e['seed']:>4} {e['length_m']:>7.0f} {e['rc']:>7.2f} "
            f"{e['is']:>6.3f} "
            f"{e['ds']:>7.2f}  {e['termination']} / {kinds}"
        )
    m, s = summary["mean"], summary["std"]
    rows.append("-" * 72)
    rows.append(
        f"{summary['agent']} on {summary['route_set']} ({len(summary['routes'])} runs): "
        f"RC {m['rc']:.2f} ± {s['rc']:.2f}   IS {m['is']:.3f} ± {s['is']:.3f}   "
        f"DS {m['ds']:.2f} ± {s['ds']:.2f}"
    )
    return "\n".join(rows)


def cmd_evaluate(argv: list[str]) -> int:
    """Evaluate an agent on a route set and print the score table."""
    p = argparse.ArgumentParser(prog="defix_sumo evaluate", description=cmd_evaluate.__doc__)
    p.add_argument("--agent", default="autopilot", help="autopilot | cruise | sumo | il")
    p.add_argument("--checkpoint", default=None, help="checkpoint of a learned agent")
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.add_argument("--no-log", action="store_true", help="do not write MCAP logs")
    _add_run_args(p)
    args = p.parse_args(argv)
    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.pipeline.evaluate import EvalRequest, evaluate
    from defix_sumo.resources import resolve_network, resolve_routes

    name, files = resolve_routes(args.routes)
    if args.limit is not None:
        files = files[: args.limit]
    req = EvalRequest(
        agent=AgentSpec(args.agent, args.checkpoint),
        net_file=resolve_network(args.net),
        route_set=name,
        route_files=files,
        out_dir=args.out,
        seeds=args.seeds,
        workers=args.workers,
        episode=_episode_config(args),
        record=not args.no_log,
        backend=args.backend,
        ray_address=args.address,
    )
    bar = _progress(len(files) * len(args.seeds), f"evaluate {args.agent} on {name}")
    try:
        summary = evaluate(req, on_result=lambda _i, _r: bar.update(1))
    finally:
        bar.close()
    print(format_table(summary))
    print(f"wrote {args.out / 'summary.json'}")
    return 0


def cmd_build_town(argv: list[str]) -> int:
    """Rebuild networks/town05.net.xml from the plain sources in networks/town05/."""
    p = argparse.ArgumentParser(prog="defix_sumo build-town", description=cmd_build_town.__doc__)
    p.add_argument("--source", type=Path, default=None)
    p.add_argument("--out", type=Path, default=None)
    args = p.parse_args(argv)
    from defix_sumo.authoring.town import build_town
    from defix_sumo.resources import project_root

    root = project_root()
    out = build_town(
        args.source or root / "networks" / "town05",
        args.out or root / "networks" / "town05.net.xml",
    )
    print(f"wrote {out}")
    return 0


def cmd_make_routes(argv: list[str]) -> int:
    """Regenerate the bundled route sets (train/short/long) from the town."""
    p = argparse.ArgumentParser(prog="defix_sumo make-routes", description=cmd_make_routes.__doc__)
    p.add_argument("--net", default=None)
    p.add_argument("--out", type=Path, default=None)
    p.add_argument("--seed", type=int, default=0)
    args = p.parse_args(argv)
    from defix_sumo.authoring.route_sets import generate_route_sets
    from defix_sumo.resources import project_root, resolve_network

    sets = generate_route_sets(
        resolve_network(args.net), args.out or project_root() / "routes", seed=args.seed
    )
    for name, files in sets.items():
        print(f"{name}: {len(files)} routes")
    return 0


VERBS: dict[str, Callable[[list[str]], int]] = {
    "evaluate": cmd_evaluate,
    "build-town": cmd_build_town,
    "make-routes": cmd_make_routes,
}
"""Verb → handler; later stages register theirs here."""


def _register_optional() -> None:
    """Verbs whose modules may be missing in a partial install are added when importable."""
    from defix_sumo import cli_replay

    VERBS.update(cli_replay.VERBS)  # noqa: E702, I001
    from defix_sumo import cli_learning

    VERBS.update(cli_learning.VERBS)


def main(argv: list[str] | None = None) -> int:
    """Entry point."""
    argv = list(sys.argv[1:] if argv is None else argv)
    try:
        _register_optional()
    except ImportError:
        pass
    if not argv or argv[0] in ("-h", "--help"):
        print("usage: python -m defix_sumo VERB [options]\n\nverbs:")
        for name, fn in VERBS.items():
            print(f"  {name:<12} {(fn.__doc__ or '').strip().splitlines()[0]}")
        return 0
    verb, rest = argv[0], argv[1:]
    if verb not in VERBS:
        print(f"unknown verb {verb!r}; expected one of {', '.join(VERBS)}", file=sys.stderr)
        return 2
    logging.basicConfig(level=logging.INFO, format="%(levelname)s %(name)s: %(message)s")
    from defix_sumo.errors import USER_ERRORS

    try:
        return VERBS[verb](rest)
    except USER_ERRORS as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(
            "interrupted: finished routes are kept; rerun the same command to continue",
            file=sys.stderr,
        )
        return 130
