"""CLI verb ``evaluate``: score an agent on a route set and print the table.

The table formatting sits beside the verb because only ``evaluate`` prints it; the scores
themselves come from :func:`defix_sumo.runtime.evaluate.evaluate`, so Python callers get the
same numbers without the CLI.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from defix_sumo.cli.common import (
    VerbParser,
    _add_run_args,
    _episode_config,
    _progress,
    _route_files,
)


def format_brake_agreement(brakes: dict[str, Any]) -> str:
    """``recall R precision P (red_light R, vehicle R, ...)``, ``-`` where nothing was counted."""

    def pct(v: float | None) -> str:
        return "-" if v is None else f"{v:.2f}"

    kinds = ", ".join(f"{k} {pct(v)}" for k, v in brakes["recall_by_kind"].items())
    onsets = ""
    if "onset_recall" in brakes:
        onsets = (
            f"; onsets within 1 s: recall {pct(brakes['onset_recall'])} "
            f"precision {pct(brakes['onset_precision'])}"
        )
    return (
        f"recall {pct(brakes['recall'])} precision {pct(brakes['precision'])}"
        + (f" (recall by hazard: {kinds})" if kinds else "")
        + onsets
    )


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
    brakes = summary.get("brake_agreement")
    if brakes:
        rows.append(
            "brake vs the autopilot's rules, while moving: " + format_brake_agreement(brakes)
        )
    parts = summary.get("by_policy") or {}
    if len(parts) > 1:  # a switching agent: what each part did while it drove
        for name, part in parts.items():
            rates = ", ".join(
                f"{t} {r:.2f}" for t, r in part["per_km"].items() if t != "outside_lanes"
            )
            away = (
                f" ({part['misplaced_km']:.2f} km with no actor of its kind in reach)"
                if "misplaced_km" in part
                else ""
            )
            rows.append(
                f"while {name} drove: {part['km']:.2f} km{away}, {part['steps']} steps; "
                f"per km: {rates or 'no infraction'}"
            )
    misplaced = summary.get("misplaced")
    if misplaced:
        rows.append(
            f"policies drove {misplaced['km']:.2f} km where none belonged: "
            f"{100.0 * misplaced['share_of_km']:.1f} % of all km, "
            f"{100.0 * misplaced['share_of_policy_km']:.1f} % of the policies' km"
        )
    mini = summary.get("mini_success")
    if mini:
        rows.append(
            f"mini-scenario success: {mini['successes']} of {mini['episodes']} episodes "
            f"({100.0 * mini['rate']:.1f} %) over {len(mini['per_scenario'])} mini-scenarios"
        )
    return "\n".join(rows)


def cmd_evaluate(argv: list[str]) -> int:
    """Evaluate an agent on a route set and print the score table."""
    p = VerbParser(prog="defix_sumo evaluate", description=cmd_evaluate.__doc__)
    p.add_argument(
        "--agent",
        default="autopilot",
        help="autopilot | cruise | sumo | overtaker | il | rl | defix",
    )
    p.add_argument("--checkpoint", default=None, help="checkpoint of a learned agent")
    p.add_argument(
        "--library", default=None, help="policy library directory (--agent rl, --agent defix)"
    )
    p.add_argument(
        "--classifier",
        default=None,
        help="policy classifier checkpoint (--agent defix; default LIB/classifier/best.pt)",
    )
    p.add_argument(
        "--vote-every",
        type=int,
        default=None,
        help="--agent defix: the classifier votes every N steps (default 5, the RL policies' "
        "decision period; 1: every step)",
    )
    p.add_argument(
        "--standstill-limit",
        type=int,
        default=None,
        help="--agent defix: a policy that has held the ego still this many steps hands back to "
        "IL (default 600, 30 s; 0: no limit)",
    )
    p.add_argument("--policy", default=None, help="policy name in the library (--agent rl)")
    p.add_argument("--out", required=True, type=Path, help="output directory")
    p.add_argument("--no-log", action="store_true", help="do not write MCAP logs")
    p.add_argument(
        "--cache",
        type=Path,
        default=None,
        metavar="DIR",
        help="reuse the runs stored in DIR whose inputs (agent files, config, route, network, "
        "seed, code) are the same, and store the new ones there (docs/defix.md: Runs driven once)",
    )
    _add_run_args(p)
    args = p.parse_args(argv)
    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.resources import resolve_network
    from defix_sumo.runtime.evaluate import EvalRequest, check_inputs, evaluate

    name, files = _route_files(args)
    options = tuple(
        (k, v)
        for k, v in (
            ("library", args.library),
            ("policy", args.policy),
            ("classifier", args.classifier),
            ("vote_every", args.vote_every),
            ("standstill_limit_steps", args.standstill_limit),
        )
        if v is not None
    )
    req = EvalRequest(
        agent=AgentSpec(args.agent, args.checkpoint, options),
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
        cache_dir=args.cache,
    )
    check_inputs(req.agent, files, req.net_file)  # before the bar and the out directory
    bar = _progress(len(files) * len(args.seeds), f"evaluate {args.agent} on {name}")
    try:
        summary = evaluate(req, on_result=lambda _i, _r: bar.update(1))
    finally:
        bar.close()
    print(format_table(summary))
    if reused := summary["runs"]["reused"]:
        print(f"reused {reused} of {len(summary['routes'])} runs stored in {args.cache}")
    print(f"wrote {args.out / 'summary.json'}")
    return 0
