"""``report RUN_DIR``: the paper's Table II on our town, and infractions by kind per agent.

Reads what ``loop`` wrote (``baselines/AGENT/SET/summary.json`` and each iteration's
``eval_SET/summary.json``) and renders docs-ready markdown: RC, IS and DS per set as the mean ±
std over seeds (the std of the per-seed means), one row per baseline and one per DeFIX
iteration; and a PNG bar chart of infractions per km by kind and agent (the paper's Fig. 4).
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np

from defix_sumo.errors import RunDirError
from defix_sumo.io_utils import read_json
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
from defix_sumo.stage2.loop import set_label

LABELS = {
    "autopilot": "Autopilot (privileged)",
    "cruise": "Cruise (never brakes)",
    "sumo": "SUMO's own driver",
    "overtaker": "Overtaker (privileged oracle)",
    "il": "IL",
    "rl": "RL agent alone",
}


def _iterations(run: Path) -> list[Path]:
    """The run's ``iter_K`` folders, in iteration order."""
    return sorted(run.glob("iter_*"), key=lambda p: int(p.name.split("_")[1]))


def table_rows(run: Path) -> list[tuple[str, dict[str, dict[str, Any]]]]:
    """Table II's rows: (label, evaluation summary per set).

    The baselines, then each kept iteration, in the order the report shows them.
    """
    cfg = read_json(run / "loop.json") or {}
    sets = [set_label(s) for s in (cfg.get("config") or {}).get("eval_sets") or ["short", "long"]]
    order = (cfg.get("config") or {}).get("baselines") or list(LABELS)
    rows: list[tuple[str, dict[str, dict[str, Any]]]] = []
    for name in order:
        found = {s: read_json(run / "baselines" / name / s / "summary.json") for s in sets}
        if any(isinstance(v, dict) for v in found.values()):
            rows.append((LABELS.get(name, name), {k: v for k, v in found.items() if v}))
    for it in _iterations(run):
        scores = read_json(it / "scores.json")
        if not isinstance(scores, dict) or not scores.get("accepted", True):
            continue
        found = {s: read_json(it / f"eval_{s}" / "summary.json") for s in sets}
        if "from_shipped" in scores and not any(found.values()):
            continue  # a shipped agent's earlier iteration: its card has its figures
        label = f"DeFIX, iteration {scores['iteration']} (+ {scores['fixed']})"
        rows.append((label, {k: v for k, v in found.items() if v}))
    return rows


def _cell(summary: dict[str, Any] | None, key: str) -> str:
    if not summary:
        return "—"
    per_seed = [float(v[key]) for v in summary.get("per_seed_mean", {}).values()]
    mean = float(np.mean(per_seed)) if per_seed else float(summary["mean"][key])
    std = float(np.std(per_seed)) if len(per_seed) > 1 else 0.0
    fmt = "{:.3f} ± {:.3f}" if key == "is" else "{:.2f} ± {:.2f}"
    return fmt.format(mean, std)


def render_report(run: Path) -> str:
    """Table II as markdown; also writes ``report.md`` and ``infractions.png`` into ``run``."""
    rows = table_rows(run)
    if not rows:
        raise RunDirError(f"{run}: no evaluation summaries (run `loop` first)")
    sets = sorted(
        {s for _, r in rows for s in r},
        key=lambda s: ["short", "long"].index(s) if s in ("short", "long") else 9,
    )
    head = "| agent | " + " | ".join(f"{s} RC | {s} IS | {s} DS" for s in sets) + " |"
    lines = [
        f"# DeFIX on the SUMO town — Table II ({run})",
        "",
        "Mean ± std over seeds (the std of the per-seed means); RC and DS in percent.",
        "",
        head,
        "|---|" + "---|" * (3 * len(sets)),
    ]
    for label, by_set in rows:
        cells = [_cell(by_set.get(s), k) for s in sets for k in ("rc", "is", "ds")]
        lines.append(f"| {label} | " + " | ".join(cells) + " |")
    seeds = sorted({int(x) for _, r in rows for v in r.values() for x in v.get("seeds", [])})
    lines += [
        "",
        f"Seeds {seeds}; routes per set: "
        + ", ".join(
            f"{s} {len(next(iter(r[s] for _, r in rows if s in r))['routes'])} runs" for s in sets
        ),
        "",
    ]
    lines += _started_from(run)
    lines += _picks(run)
    lines += _verdicts(run)
    lines += _who_drove(run, sets)
    lines += _against(run, sets)
    lines += _each_against_the_one_before(run, sets)
    png = run / "infractions.png"
    plot_infractions(rows, png)
    lines += [f"![infractions per km by kind]({png.name})", ""]
    lines += _timings(run)
    text = "\n".join(lines)
    (run / "report.md").write_text(text)
    return text


def _started_from(run: Path) -> list[str]:
    """Where a run that went on from a shipped agent started, and whether it reproduced it."""
    from defix_sumo.stage2.loop_start import START_RECORD, agent_iteration

    record = read_json(run / START_RECORD)
    if not isinstance(record, dict) or record.get("state") != "done":
        return []
    k = int(record["iterations"]) - 1
    k_agent = agent_iteration(record)
    after = (
        f" (its agent is iteration {k_agent}'s; those after it were rejected)"
        if k_agent < k
        else ""
    )
    line = (
        f"Started from the shipped agent `{record['from']}` (commit {record.get('commit')}): "
        f"its iterations 0–{k} are this run's first ones{after}. Its evaluation in this run "
        "(driven, or reused from the evaluation cache under the same inputs):"
    )
    for label, seen in (record.get("reproduced") or {}).items():
        if seen.get("card_ds") is None:
            continue
        verdict = "as on its card" if seen["same"] else f"against {seen['card_ds']:.2f} on its card"
        line += f" {label} DS {seen['driven_ds']:.2f}, {verdict}."
    changed = ", ".join(record.get("config_differences") or {})
    if changed:
        line += f" Config keys changed since: {changed}."
    if record.get("retried"):
        line += (
            " The kinds its card rejected after its agent are tried again under the changed "
            f"config: {', '.join(map(str, record['retried']))}."
        )
    return ["## Where the run started", "", line, ""]


def _picks(run: Path) -> list[str]:
    """What each iteration picked, from which candidates, and what it left (``pick.json``)."""
    lines = []
    for it in _iterations(run):
        pick = read_json(it / "pick.json")
        if not isinstance(pick, dict):
            continue
        tried = ", ".join(pick.get("tried") or []) or "none"
        covered = ", ".join(pick.get("covered") or []) or "none"
        if pick.get("kind"):
            left = ", ".join(f"{k} {n}" for k, n in (pick.get("left") or {}).items()) or "none"
            lines.append(
                f"- {it.name}: **{pick['kind']}** ({pick.get('occurrences')} occurrences); "
                f"left: {left}; covered: {covered}; tried: {tried}"
            )
        else:
            lines.append(f"- {it.name}: nothing picked: {pick.get('why')}")
    return ["## What each iteration fixed", "", *lines, ""] if lines else []


WHO_DROVE_TYPES = (
    "red_light",
    "collision_vehicle",
    "collision_pedestrian",
    "collision_static",
    "agent_blocked",
)
"""Infraction types of the who-drove table, in its column order."""


def _who_drove(run: Path, sets: list[str]) -> list[str]:
    """Infractions per km of each kind while IL and while each policy drove the last DeFIX agent.

    From ``summary.json`` → ``by_policy``: what each part of the agent costs, and where each
    policy drove with none of its kind near (``misplaced``).
    """
    from defix_sumo.runtime.episode import POLICY_REACH_AHEAD_M, POLICY_REACH_BEHIND_M

    last = last_kept(run)
    if last is None:
        return []
    head = (
        "| set | driven by | km | km misplaced | share of steps | "
        + " | ".join(WHO_DROVE_TYPES)
        + " |"
    )
    lines = [
        f"## Who drove the last DeFIX agent ({last.name}): infractions per km",
        "",
        "km misplaced: what a policy drove with no actor of its kind within reach "
        f"({POLICY_REACH_AHEAD_M:g} m ahead to {POLICY_REACH_BEHIND_M:g} m behind; ground truth, "
        "for measurement only).",
        "",
        head,
        "|---|---|---|---|---|" + "---|" * len(WHO_DROVE_TYPES),
    ]
    notes: list[str] = []
    for s in sets:
        summary = read_json(last / f"eval_{s}" / "summary.json")
        by_policy = summary.get("by_policy") if isinstance(summary, dict) else None
        if not by_policy:
            continue
        steps = sum(int(v.get("steps", 0)) for v in by_policy.values()) or 1
        for name, v in by_policy.items():
            rates = v.get("per_km") or {}
            cells = [f"{float(rates.get(t, 0.0)):.2f}" for t in WHO_DROVE_TYPES]
            away = f"{float(v['misplaced_km']):.2f}" if "misplaced_km" in v else "–"
            lines.append(
                f"| {s} | {name} | {float(v.get('km', 0.0)):.2f} | {away} | "
                f"{int(v.get('steps', 0)) / steps:.2f} | " + " | ".join(cells) + " |"
            )
        misplaced = summary.get("misplaced") if isinstance(summary, dict) else None
        if misplaced:
            notes.append(
                f"- {s}: policies drove {misplaced['km']:.2f} km where none belonged, "
                f"{100.0 * misplaced['share_of_km']:.1f} % of all km driven."
            )
    return [*lines, "", *notes, *([""] if notes else [])] if len(lines) > 6 else []


def kept_iterations(run: Path) -> list[Path]:
    """The iterations whose policy was kept, in order."""
    kept = []
    for it in _iterations(run):
        scores = read_json(it / "scores.json")
        if isinstance(scores, dict) and scores.get("accepted", True):
            kept.append(it)
    return kept


def last_kept(run: Path) -> Path | None:
    """The last iteration whose policy was kept (its agent is the loop's result)."""
    kept = kept_iterations(run)
    return kept[-1] if kept else None


AGAINST = ("il", "autopilot")
"""Baselines the last DeFIX agent is paired against: the agent it fixes, the one it must beat."""
FAILURE_COLUMNS: tuple[tuple[str, str | None, str | None], ...] = (
    *((k.column, k.name, None) for k in SCENARIO_KINDS.values()),
    ("own red light", None, "red_light"),
)
"""(column, scenario kind, infraction type): failures per run by scenario kind in registry
order (any infraction with that actor), and the ego's own red lights (``red_light``
infractions, which have no actor)."""


def failures_per_run(summary: dict[str, Any]) -> dict[str, float]:
    """Infractions per run of each :data:`FAILURE_COLUMNS` column (route blocks included)."""
    from defix_sumo.metrics.aggregate import count_infractions

    routes = summary.get("routes") or []
    counts = count_infractions(routes)
    n = max(len(routes), 1)
    return {
        column: (
            counts["by_type"].get(infraction_type, 0)
            if infraction_type is not None
            else sum(counts["by_kind"].get(kind, {}).values())
        )
        / n
        for column, kind, infraction_type in FAILURE_COLUMNS
    }


def _against(run: Path, sets: list[str]) -> list[str]:
    """The last DeFIX agent against IL and the autopilot, paired over route × seed.

    With its failures per run by kind beside theirs: the figures the loop's targets are stated
    in (DeFIX above the autopilot; each kind's failures against IL's).
    """
    from defix_sumo.stage2.acceptance import paired_change

    last = last_kept(run)
    if last is None:
        return []
    lines = [
        f"## The last DeFIX agent ({last.name}) against IL and the autopilot",
        "",
        "ΔRC and ΔDS = DeFIX − the baseline over the route × seed runs both drove, ± the "
        "standard error; better / worse: the runs whose DS rose / fell. Failures per run by the "
        "scenario kind of the actor involved (route blocks included), and the ego's own red "
        "lights.",
        "",
        "| set | against | runs | their RC | DeFIX RC | ΔRC ± SE | their DS | DeFIX DS "
        "| ΔDS ± SE | DeFIX better / worse |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    failures = [
        "| set | agent | " + " | ".join(c for c, _, _ in FAILURE_COLUMNS) + " |",
        "|---|---|" + "---|" * len(FAILURE_COLUMNS),
    ]
    header = len(lines)
    for s in sets:
        mine = read_json(last / f"eval_{s}" / "summary.json")
        if not isinstance(mine, dict):
            continue
        for name in AGAINST:
            theirs = read_json(run / "baselines" / name / s / "summary.json")
            if not isinstance(theirs, dict):
                continue
            rc, d = paired_change(theirs, mine, "rc"), paired_change(theirs, mine, "ds")
            lines.append(
                f"| {s} | {LABELS.get(name, name)} | {d['pairs']} | {rc['before']:.2f} | "
                f"{rc['after']:.2f} | {rc['mean_delta']:+.2f} ± {rc['se_delta']:.2f} | "
                f"{d['before']:.2f} | {d['after']:.2f} | "
                f"{d['mean_delta']:+.2f} ± {d['se_delta']:.2f} | {d['better']} / {d['worse']} |"
            )
            per_run = failures_per_run(theirs)
            failures.append(
                f"| {s} | {LABELS.get(name, name)} | "
                + " | ".join(f"{per_run[c]:.2f}" for c, _, _ in FAILURE_COLUMNS)
                + " |"
            )
        per_run = failures_per_run(mine)
        failures.append(
            f"| {s} | DeFIX ({last.name}) | "
            + " | ".join(f"{per_run[c]:.2f}" for c, _, _ in FAILURE_COLUMNS)
            + " |"
        )
    if len(lines) == header:  # no baseline to pair against
        return []
    return [*lines, "", "Failures per run:", "", *failures, ""]


def _each_against_the_one_before(run: Path, sets: list[str]) -> list[str]:
    """Every kept iteration's agent against the agent it replaced, paired on the reported sets.

    The loop's promise is that a kept policy makes the agent no worse: this is that check on
    the sets the judge never saw (the first kept iteration against the IL baseline). Iterations
    without drives of a set (a shipped agent's earlier ones) are left out of its pairs.
    """
    from defix_sumo.stage2.acceptance import paired_change

    kept = kept_iterations(run)
    lines = []
    for s in sets:
        before: tuple[str, Any] = ("IL", read_json(run / "baselines" / "il" / s / "summary.json"))
        for it in kept:
            after = read_json(it / f"eval_{s}" / "summary.json")
            if not isinstance(after, dict):
                continue
            if isinstance(before[1], dict):
                d = paired_change(before[1], after, "ds")
                level = "yes" if d["mean_delta"] >= -d["se_delta"] else "**no**"
                lines.append(
                    f"| {s} | {it.name} | {before[0]} | {d['pairs']} | {d['before']:.2f} | "
                    f"{d['after']:.2f} | {d['mean_delta']:+.2f} ± {d['se_delta']:.2f} | {level} |"
                )
            before = (it.name, after)
    if not lines:
        return []
    return [
        "## Each kept iteration against the agent before it",
        "",
        "Paired over the route × seed runs both drove; level = ΔDS ≥ −1 SE.",
        "",
        "| set | iteration | against | runs | DS before | DS after | ΔDS ± SE | level |",
        "|---|---|---|---|---|---|---|---|",
        *lines,
        "",
    ]


def _verdicts(run: Path) -> list[str]:
    """Each iteration's accept/reject decision on the validation routes (``accept.json``)."""
    lines = []
    for it in _iterations(run):
        decision = read_json(it / "accept.json")
        if isinstance(decision, dict):
            lines.append(f"- {it.name}: `{decision.get('policy')}` {decision.get('why')}")
    return ["## Kept or rejected on the validation routes", "", *lines, ""] if lines else []


def _timings(run: Path) -> list[str]:
    """Where the run's wall time went: minutes per step and iteration (``timings.json``)."""
    columns: list[tuple[str, dict[str, float]]] = []
    for it in _iterations(run):
        found = read_json(it / "timings.json")
        if isinstance(found, dict):
            columns.append((it.name, {k: float(v) for k, v in found.items()}))
    baselines = read_json(run / "timings.json")
    if not columns and not isinstance(baselines, dict):
        return []
    steps = list(dict.fromkeys(k for _, c in columns for k in c))
    lines = ["## Wall time per step [min]", ""]
    if columns:
        lines += [
            "| step | " + " | ".join(name for name, _ in columns) + " |",
            "|---|" + "---|" * len(columns),
        ]
        for step in [*steps, "total"]:
            cells = [
                f"{(sum(c.values()) if step == 'total' else c.get(step, 0.0)) / 60:.1f}"
                for _, c in columns
            ]
            lines.append(f"| {step} | " + " | ".join(cells) + " |")
        lines.append("")
    if isinstance(baselines, dict):
        spent = sum(float(v) for v in baselines.values()) / 60
        lines += [f"Baselines' evaluations: {spent:.1f} min in all.", ""]
    return lines + _route_runs(run)


def _route_runs(run: Path) -> list[str]:
    """How many route runs were driven, resumed, or reused from the evaluation cache.

    Summed over every ``summary.json`` of the run (its ``runs`` counts).
    """
    total = {"driven": 0, "resumed": 0, "reused": 0}
    for summary_path in sorted(run.rglob("summary.json")):
        runs = (read_json(summary_path) or {}).get("runs")
        if isinstance(runs, dict):
            for key in total:
                total[key] += int(runs.get(key, 0))
    if not any(total.values()):
        return []
    return [
        f"Route runs: {total['driven']} driven, {total['reused']} reused from the evaluation "
        f"cache, {total['resumed']} resumed from this run folder.",
        "",
    ]


def plot_infractions(rows: list[tuple[str, dict[str, dict[str, Any]]]], path: Path) -> None:
    """Infractions per km driven, by kind, one bar per agent (all sets pooled)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    per_agent: dict[str, dict[str, float]] = {}
    kinds: set[str] = set()
    for label, by_set in rows:
        km = (
            sum(e["length_m"] * e["rc"] / 100.0 for s in by_set.values() for e in s["routes"]) / 1e3
        )
        counts: dict[str, float] = {}
        for s in by_set.values():
            for t, n in s.get("infraction_counts", {}).get("by_type", {}).items():
                if t != "outside_lanes":
                    counts[t] = counts.get(t, 0.0) + n
        per_agent[label] = {t: n / km if km > 0 else 0.0 for t, n in counts.items()}
        kinds |= set(counts)
    kinds_sorted = sorted(kinds)
    fig, ax = plt.subplots(figsize=(max(6, 1.6 * len(kinds_sorted)), 4))
    width = 0.8 / max(1, len(per_agent))
    for i, (label, counts) in enumerate(per_agent.items()):
        xs = np.arange(len(kinds_sorted)) + i * width
        ax.bar(xs, [counts.get(t, 0.0) for t in kinds_sorted], width, label=label)
    ax.set_xticks(np.arange(len(kinds_sorted)) + 0.4 - width / 2, kinds_sorted, rotation=20)
    ax.set_ylabel("infractions per km driven")
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
