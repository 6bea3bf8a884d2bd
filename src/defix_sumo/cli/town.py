"""CLI verbs of the bundled inputs: ``build-town``, ``make-routes`` and ``town-map``.

They (re)write the project's own inputs (by default the network and the route sets under the
project root) rather than results, so they take none of the run options of
:func:`~defix_sumo.cli.common._add_run_args`.
"""

from __future__ import annotations

from pathlib import Path

from defix_sumo.cli.common import VerbParser


def cmd_build_town(argv: list[str]) -> int:
    """Rebuild networks/town05.net.xml from the plain sources in networks/town05/."""
    p = VerbParser(prog="defix_sumo build-town", description=cmd_build_town.__doc__)
    p.add_argument(
        "--source", type=Path, default=None, help="town source folder (default: networks/town05)"
    )
    p.add_argument(
        "--out", type=Path, default=None, help="network file to write (default: the bundled one)"
    )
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
    p = VerbParser(prog="defix_sumo make-routes", description=cmd_make_routes.__doc__)
    p.add_argument("--net", default=None, help="SUMO network (default: the bundled town)")
    p.add_argument(
        "--out", type=Path, default=None, help="folder of the sets (default: the bundled routes/)"
    )
    p.add_argument("--seed", type=int, default=0, help="seed of the route and scenario draws")
    args = p.parse_args(argv)
    from defix_sumo.authoring.route_sets import generate_route_sets
    from defix_sumo.resources import project_root, resolve_network

    sets = generate_route_sets(
        resolve_network(args.net), args.out or project_root() / "routes", seed=args.seed
    )
    for name, files in sets.items():
        print(f"{name}: {len(files)} routes")
    return 0


def cmd_town_map(argv: list[str]) -> int:
    """Draw a network with its edge and junction ids (a PNG to write route files against)."""
    p = VerbParser(prog="defix_sumo town-map", description=cmd_town_map.__doc__)
    p.add_argument("--net", default=None, help="SUMO network (default: the bundled town)")
    p.add_argument("--out", type=Path, required=True, help="PNG to write")
    p.add_argument("--scale", type=float, default=1.6, help="pixels per metre")
    args = p.parse_args(argv)
    from defix_sumo.authoring.town_map import render_town_map
    from defix_sumo.resources import resolve_network

    out = render_town_map(resolve_network(args.net), args.out, args.scale)
    print(f"wrote {out}")
    return 0
