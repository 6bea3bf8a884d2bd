"""CLI verb ``replay``: inspect an episode log.

    python -m defix_sumo replay LOG.mcap                      # summary
    python -m defix_sumo replay LOG.mcap --json               # summary as JSON
    python -m defix_sumo replay LOG.mcap --render OUT.mp4     # video (OUT.png: strip; DIR: PNGs)
        [--from T0] [--to T1] [--around-infraction K [--window S]] [--fps F] [--scale N]
    python -m defix_sumo replay LOG.mcap --scenario OUT.rou.xml --at T   # moment -> scenario

See ``docs/replay.md``.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
from pathlib import Path

from defix_sumo.cli.common import VerbParser


def _time(text: str) -> float:
    """An argparse type for times [s]: NaN or inf would silently select nothing, so refuse them."""
    try:
        value = float(text)
    except ValueError as exc:
        raise argparse.ArgumentTypeError(f"a time in seconds, got {text!r}") from exc
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"a finite time in seconds, got {text!r}")
    return value


def cmd_replay(argv: list[str]) -> int:
    """Summarise an episode log; render its bird's-eye video; export a moment as a scenario."""
    p = VerbParser(prog="defix_sumo replay", description=cmd_replay.__doc__)
    p.add_argument("log", type=Path, help="an episode log written by evaluate (logs/*.mcap)")
    p.add_argument("--json", action="store_true", help="print the summary as JSON")
    p.add_argument("--net", default=None, help="network file (default: the log's net_file)")
    g = p.add_argument_group("rendering")
    g.add_argument(
        "--render",
        type=Path,
        default=None,
        metavar="OUT",
        help="write the frames: OUT.mp4 (mp4v video), OUT.png (a strip of --strip frames) or "
        "a folder of PNGs",
    )
    g.add_argument(
        "--from",
        dest="t_from",
        type=_time,
        default=None,
        metavar="T0",
        help="first time to render [s]",
    )
    g.add_argument(
        "--to", dest="t_to", type=_time, default=None, metavar="T1", help="last time to render [s]"
    )
    g.add_argument(
        "--around-infraction",
        type=int,
        default=None,
        metavar="K",
        help="render --window seconds around infraction #K of the summary",
    )
    g.add_argument(
        "--window",
        type=_time,
        default=None,
        metavar="S",
        help="seconds before/after the infraction (default 5)",
    )
    g.add_argument("--fps", type=_time, default=None, help="video frame rate (default: real time)")
    g.add_argument(
        "--scale", type=int, default=4, help="upscaling of the 128 px raster (default 4)"
    )
    g.add_argument(
        "--strip",
        type=int,
        default=4,
        help="frames of an OUT.png: start, each infraction, policy switches, end (then evenly)",
    )
    e = p.add_argument_group("scenario export")
    e.add_argument(
        "--scenario",
        type=Path,
        default=None,
        metavar="OUT.rou.xml",
        help="export the situation at --at as a scenario file evaluate accepts",
    )
    e.add_argument(
        "--at",
        type=_time,
        default=None,
        metavar="T",
        help="time to export [s] (default with --around-infraction: --window seconds before it)",
    )
    args = p.parse_args(argv)

    from defix_sumo.record.reader import LogReadError
    from defix_sumo.replay.export import export_scenario
    from defix_sumo.replay.load import ReplayError, format_summary, load_replay, summarize
    from defix_sumo.replay.render import DEFAULT_WINDOW_S, render, time_window

    window = DEFAULT_WINDOW_S if args.window is None else args.window
    if args.render is None and (args.t_from is not None or args.t_to is not None):
        p.error("--from/--to need --render")
    if args.at is not None and args.scenario is None:
        p.error("--at needs --scenario OUT.rou.xml")
    try:
        rep = load_replay(args.log)
        summary = summarize(rep)
        if args.json:
            print(json.dumps(summary, indent=2, default=str))
        else:
            print(format_summary(summary))
        if args.render is not None:
            res = render(
                rep,
                args.render,
                t_from=args.t_from,
                t_to=args.t_to,
                around_infraction=args.around_infraction,
                window_s=window,
                fps=args.fps,
                scale=args.scale,
                net=args.net,
                strip=args.strip,
            )
            for note in res.notes:
                print(f"note: {note}", file=sys.stderr)
            print(
                f"wrote {res.path}: {res.frames} frames ({res.start_s:.2f} -> {res.end_s:.2f} s, "
                f"{res.fps:.1f} fps, from {res.source})"
            )
        if args.scenario is not None:
            at = args.at
            if at is None:
                if args.around_infraction is None:
                    p.error("--scenario needs --at T (or --around-infraction K)")
                at_lo, _ = time_window(
                    rep, around_infraction=args.around_infraction, window_s=window
                )
                at = max(at_lo, rep.ego[0].time_s) if rep.ego else at_lo
            exp = export_scenario(rep, args.scenario, at, net=args.net)
            print(
                f"wrote {exp.path}: route {exp.route_id} at t={exp.time_s:.2f} s, "
                f"{len(exp.edges)} edges from departPos {exp.depart_pos_m:.1f} m "
                f"(lane {exp.depart_lane}); kept {list(exp.kept)}, stuck {list(exp.stuck)}"
            )
            for why in exp.dropped:
                print(f"  dropped {why}")
            print(f"run it: python -m defix_sumo evaluate --routes {exp.path} --out DIR")
    except (ReplayError, LogReadError) as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    return 0
