"""CLI verb ``mine``: failures of evaluation logs → ``failures.json`` and mini-scenarios."""

from __future__ import annotations

from pathlib import Path

from defix_sumo.cli.common import VerbParser


def cmd_mine(argv: list[str]) -> int:
    """Extract, group and rebuild the failures of evaluation logs as mini-scenarios."""
    p = VerbParser(prog="defix_sumo mine", description=cmd_mine.__doc__)
    p.add_argument(
        "--runs",
        nargs="+",
        type=Path,
        required=True,
        help="evaluation directories (their logs/*.mcap), directories of logs, or .mcap files",
    )
    p.add_argument("--out", type=Path, required=True, help="where failures.json and *.rou.xml go")
    p.add_argument(
        "--scenario-kind",
        action="append",
        default=None,
        help="keep only failures caused by this scenario kind (stuck_vehicle, red_light_runner, "
        "..., or background); repeatable",
    )
    args = p.parse_args(argv)
    from defix_sumo.stage2.mine import mine

    result = mine(args.runs, args.out, scenario_kinds=args.scenario_kind)
    for note in result.skipped:
        print(f"skipped: {note}")
    print(f"{'group':<58} {'kind':<20} {'scenario':<18} count")
    for g in result.groups:
        print(f"{g.group:<58} {g.type:<20} {g.scenario_kind:<18} {len(g.occurrences):>5}")
    print(
        f"{len(result.groups)} failure groups from {result.logs_read} logs; "
        f"wrote {result.out_dir / 'failures.json'} and "
        f"{len({g.mini_scenario for g in result.groups if g.mini_scenario})} mini-scenarios "
        "beside it"
    )
    return 0
