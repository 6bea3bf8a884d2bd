"""CLI verb ``validate``: check scenario files against the network, without simulating."""

from __future__ import annotations

import re
import sys
import time
from pathlib import Path

from defix_sumo.cli.common import VerbParser

_LINE = re.compile(r"\(line (\d+)")


def _located(path: Path, message: str) -> str:
    """``FILE:LINE: what`` from a reader message (``FILE: <tag id> (line N): what``)."""
    rest = message[len(f"{path}: ") :] if message.startswith(f"{path}: ") else message
    found = _LINE.search(rest)
    return f"{path}:{found.group(1) if found else 1}: {rest}"


def cmd_validate(argv: list[str]) -> int:
    """Check scenario files against the network and every defix.* rule, without simulating."""
    p = VerbParser(prog="defix_sumo validate", description=cmd_validate.__doc__)
    p.add_argument(
        "paths",
        nargs="+",
        help="scenario files, folders of them or bundled route-set names (short, long, ...)",
    )
    p.add_argument("--net", default=None, help="SUMO network (default: the bundled town)")
    args = p.parse_args(argv)
    from defix_sumo.resources import resolve_network, resolve_routes
    from defix_sumo.sim.network import NetworkMap
    from defix_sumo.sim.scenario_file import ScenarioError, load_scenario

    files = [f for name in args.paths for f in resolve_routes(name)[1]]
    network = NetworkMap(resolve_network(args.net))
    bad = warned = 0
    slowest = 0.0
    for path in files:
        t0 = time.perf_counter()
        try:
            scenario = load_scenario(path, network)
        except ScenarioError as exc:
            bad += 1
            print(_located(path, str(exc)), file=sys.stderr)
            continue
        finally:
            slowest = max(slowest, time.perf_counter() - t0)
        for note in scenario.warnings:
            warned += 1
            print("warning: " + _located(path, note), file=sys.stderr)
    print(
        f"{len(files) - bad} of {len(files)} scenario files valid, {warned} warning(s) "
        f"(slowest file {slowest * 1000:.0f} ms)"
    )
    return 2 if bad else 0
