"""Accept or reject an iteration's new policy on the validation routes.

The loop keeps a new policy only if the DeFIX agent that switches it in does not drive worse on
the validation routes than the agent before it. "Worse" is judged paired: both agents drive the
same route × seed starts, so each pair's DS difference removes what the route and the seed
contribute, and the mean difference is compared with its own standard error:

    accepted  ⇔  mean ΔDS ≥ min_gain − margin_se × SE(ΔDS)

With the defaults (``margin_se`` 1, ``min_gain`` 0) a policy is rejected when the agent falls by
more than one standard error — a fall the seeds alone would rarely produce — and kept when it
is level or better. Why validation routes: the evaluation sets (``short``, ``long``) are only
ever scored, never used to choose (``config.refuse_reported_set``).
"""

from __future__ import annotations

import math
from typing import Any


def _by_start(summary: dict[str, Any], label: str, metric: str) -> dict[tuple[str, int], float]:
    try:
        return {(str(r["route_id"]), int(r["seed"])): float(r[metric]) for r in summary["routes"]}
    except (KeyError, TypeError, ValueError) as exc:
        raise ValueError(
            f"{label}: not an evaluation summary with per-route {metric.upper()} ({exc})"
        ) from exc


def paired_change(before: dict[str, Any], after: dict[str, Any], metric: str) -> dict[str, Any]:
    """The change of a per-route score (``rc``, ``is``, ``ds``) from ``before`` to ``after``.

    Over the route × seed starts both drove: ``pairs``, ``before``, ``after`` (their means),
    ``mean_delta`` ± ``se_delta`` and the starts that got ``better`` / ``worse``.
    """
    a, b = _by_start(before, "before", metric), _by_start(after, "after", metric)
    starts = sorted(set(a) & set(b))
    if not starts:
        raise ValueError("before/after: no route × seed start in common to compare on")
    deltas = [b[s] - a[s] for s in starts]
    n = len(deltas)
    mean = sum(deltas) / n
    var = sum((d - mean) ** 2 for d in deltas) / (n - 1) if n > 1 else 0.0
    return {
        "pairs": n,
        "before": sum(a[s] for s in starts) / n,
        "after": sum(b[s] for s in starts) / n,
        "mean_delta": mean,
        "se_delta": math.sqrt(var / n),
        "worse": sum(d < 0 for d in deltas),
        "better": sum(d > 0 for d in deltas),
    }


def paired_ds_change(before: dict[str, Any], after: dict[str, Any]) -> dict[str, Any]:
    """:func:`paired_change` of DS, under the keys ``accept.json`` stores."""
    c = paired_change(before, after, "ds")
    return {
        "pairs": c["pairs"],
        "before_ds": c["before"],
        "after_ds": c["after"],
        "mean_delta_ds": c["mean_delta"],
        "se_delta_ds": c["se_delta"],
        "worse_starts": c["worse"],
        "better_starts": c["better"],
    }


def accept_policy(
    before: dict[str, Any],
    after: dict[str, Any],
    margin_se: float = 1.0,
    min_gain: float = 0.0,
) -> dict[str, Any]:
    """The decision (module docs) and the figures it rests on, as ``accept.json`` stores them."""
    change = paired_ds_change(before, after)
    threshold = min_gain - margin_se * change["se_delta_ds"]
    accepted = change["mean_delta_ds"] >= threshold
    verdict = "kept" if accepted else "rejected"
    why = (
        f"{verdict}: validation DS {change['before_ds']:.2f} → {change['after_ds']:.2f}, paired "
        f"ΔDS {change['mean_delta_ds']:+.2f} ± {change['se_delta_ds']:.2f} (SE, "
        f"{change['pairs']} starts) {'≥' if accepted else '<'} threshold {threshold:+.2f}"
    )
    return {
        "accepted": accepted,
        "why": why,
        "threshold": threshold,
        "margin_se": margin_se,
        "min_gain": min_gain,
        **change,
    }
