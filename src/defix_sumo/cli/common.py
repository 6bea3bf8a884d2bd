"""Argument helpers shared by the verb modules of :mod:`defix_sumo.cli`.

Every verb module imports from here and from no other verb module, so verbs can be added or
removed one module at a time without an import cycle. Anything two verb groups need (the
route/seed/worker options, the episode config they build, the progress bar) lives here, so that
the same option means the same thing in every verb.

Heavy imports (pipeline, SUMO, tqdm) stay inside the functions: ``python -m defix_sumo --help``
then loads nothing but argparse.
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path
from typing import Any, NoReturn


def _seeds(text: str) -> tuple[int, ...]:
    """Parse ``--seeds 0,1,2`` or ``--seeds 0..19`` (inclusive), or both (``0..4,10``).

    An argparse type, so a bad value is a usage error, not a crash.
    """
    seeds: list[int] = []
    try:
        for part in (s.strip() for s in text.split(",")):
            if not part:
                continue
            first, dots, last = part.partition("..")
            if not dots:
                seeds.append(int(part))
            elif int(last) < int(first):
                raise ValueError(part)
            else:
                seeds.extend(range(int(first), int(last) + 1))
    except ValueError as exc:
        raise argparse.ArgumentTypeError(
            f"comma-separated integers or inclusive ranges A..B, got {text!r}"
        ) from exc
    return tuple(seeds)


def _add_run_args(p: argparse.ArgumentParser) -> None:
    """Add the options of every verb that drives routes, so they read the same everywhere."""
    # the registry imports only the backends' own modules (stdlib; Ray is imported when used)
    from defix_sumo.runtime.workers import BACKENDS

    p.add_argument(
        "--routes",
        default="short",
        help="route set (train, train-fit, val, short, long), a directory or a .rou.xml",
    )
    p.add_argument("--net", default=None, help="SUMO network (default: the bundled town)")
    p.add_argument("--limit", type=int, default=None, help="use only the first N routes")
    p.add_argument("--seeds", type=_seeds, default=(0,), help="seeds, e.g. 0,1,2 or 0..19")
    p.add_argument("--workers", type=int, default=1, help="parallel SUMO processes")
    p.add_argument(
        "--backend",
        choices=tuple(BACKENDS),
        default="process",
        help="where route jobs run: local processes, or a Ray cluster (--address)",
    )
    p.add_argument("--address", default=None, help="Ray cluster address (with --backend ray)")
    p.add_argument("--config", default=None, help="YAML episode config (see docs/configuration.md)")
    p.add_argument("--vehicles", type=int, default=None, help="background vehicles [count]")
    p.add_argument("--pedestrians", type=int, default=None, help="background pedestrians [count]")


def _route_files(args: argparse.Namespace) -> tuple[str, list[Path]]:
    """Resolve ``--routes`` / ``--limit`` (from :func:`_add_run_args`) to ``(set name, files)``.

    ``--limit`` keeps the first N files of the resolved (sorted) set, so a limited run is a
    prefix of the full one and its results can be compared route by route.
    """
    from defix_sumo.resources import resolve_routes

    name, files = resolve_routes(args.routes)
    if args.limit is not None:
        files = files[: args.limit]
    return name, files


def _episode_config(args: argparse.Namespace) -> Any:
    """Build the ``EpisodeConfig`` from ``--config``, then let the traffic flags override it.

    The flags win over the YAML so a config file can be reused with a different traffic density
    without editing it.
    """
    from defix_sumo.config import load_yaml
    from defix_sumo.runtime.episode import EpisodeConfig

    cfg = load_yaml(EpisodeConfig, args.config)
    if args.vehicles is not None:
        cfg.traffic.vehicles = args.vehicles
    if args.pedestrians is not None:
        cfg.traffic.pedestrians = args.pedestrians
    return cfg


def _progress(total: int, desc: str) -> Any:
    """A per-route progress bar on stderr, so stdout keeps only the verb's result for pipes."""
    from tqdm import tqdm

    return tqdm(total=total, desc=desc, unit="route", dynamic_ncols=True, file=sys.stderr)


class VerbParser(argparse.ArgumentParser):
    """A verb's argument parser whose bad-argument message is one ``error:`` line, exit 2.

    argparse prints the whole usage before its message; every other bad input of a verb ends
    in one ``error:`` line (``cli.main``), so this one does too, and says where the usage is.
    """

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        kwargs.setdefault("formatter_class", argparse.ArgumentDefaultsHelpFormatter)
        super().__init__(*args, **kwargs)

    def error(self, message: str) -> NoReturn:
        """Print ``error: MESSAGE (see: PROG --help)`` on stderr and exit with status 2."""
        self.exit(2, f"error: {message} (see: python -m {self.prog} --help)\n")
