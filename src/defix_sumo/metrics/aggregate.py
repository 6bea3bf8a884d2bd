"""Aggregate per-route leaderboard scores over routes and seeds.

Decisions:

* Global RC, IS and DS are each the plain mean over routes; global DS is the mean of per-route
  DS (not mean RC x mean IS), as in CARLA's statistics manager.
* Standard deviations are population (``ddof=0``) by default: the routes of a benchmark are
  the whole population being described, not a sample; pass ``ddof=1`` for a sample estimate
  (e.g. when reporting spread over a handful of seeds).
* Over routes x seeds the headline is mean +- std *across seeds* of each seed's global mean
  (how the paper's tables report spread); the pooled route-level summary is also returned.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np

from defix_sumo.metrics.leaderboard import MIN_KM_DRIVEN, _field

SCORE_KEYS: tuple[str, ...] = ("rc", "is", "ds")
NO_SCENARIO_KIND = "background"
"""Scenario kind given to infractions that carry no ``details["scenario_kind"]``."""


def summarize(
    route_results: Sequence[Mapping[str, Any]],
    *,
    keys: Sequence[str] = SCORE_KEYS,
    ddof: int = 0,
) -> dict[str, Any]:
    """Mean and standard deviation of each score over routes.

    Args:
        route_results: One dict per route with at least ``keys`` (``rc``/``ds`` in percent,
            ``is`` in 0-1).
        keys: Score names to aggregate.
        ddof: Delta degrees of freedom of the std (0 = population).

    Returns:
        ``{"mean": {key: float}, "std": {key: float}, "n": int}``; NaN means/stds for no
        routes, and std 0 when ``n <= ddof``.
    """
    n = len(route_results)
    mean: dict[str, float] = {}
    std: dict[str, float] = {}
    for key in keys:
        vals = np.asarray([float(r[key]) for r in route_results], dtype=float)
        mean[key] = float(vals.mean()) if n else float("nan")
        if n == 0:
            std[key] = float("nan")
        elif n <= ddof:
            std[key] = 0.0
        else:
            std[key] = float(vals.std(ddof=ddof))
    return {"mean": mean, "std": std, "n": n}


def summarize_seeds(
    results_by_seed: Mapping[Any, Sequence[Mapping[str, Any]]],
    *,
    keys: Sequence[str] = SCORE_KEYS,
    ddof: int = 0,
) -> dict[str, Any]:
    """Aggregate routes x seeds.

    Args:
        results_by_seed: Seed -> per-route results for that seed.
        keys: Score names to aggregate.
        ddof: Delta degrees of freedom for every std reported.

    Returns:
        ``{"per_seed": {seed: summarize(...)}, "mean": {...}, "std": {...}, "n_seeds": int,
        "pooled": summarize(all routes of all seeds)}`` where ``mean``/``std`` are taken
        across the per-seed global means.
    """
    per_seed = {seed: summarize(rs, keys=keys, ddof=ddof) for seed, rs in results_by_seed.items()}
    seed_means = [{k: s["mean"][k] for k in keys} for s in per_seed.values()]
    across = summarize(seed_means, keys=keys, ddof=ddof)
    pooled = summarize([r for rs in results_by_seed.values() for r in rs], keys=keys, ddof=ddof)
    return {
        "per_seed": per_seed,
        "mean": across["mean"],
        "std": across["std"],
        "n_seeds": len(per_seed),
        "pooled": pooled,
    }


def _scenario_kind(event: Any) -> str:
    """Scenario kind of an infraction, or :data:`NO_SCENARIO_KIND`."""
    details = _field(event, "details", None) or {}
    return str(details.get("scenario_kind") or NO_SCENARIO_KIND)


def count_infractions(route_results: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """Count infractions per type and per (scenario kind, type).

    Why: the DeFIX analysis asks which scenario kinds an agent fails in, not just how often.

    Args:
        route_results: One dict per route, each with an ``infractions`` list of dicts (or
            :class:`~defix_sumo.sim.state.Infraction`) having a ``type`` and optionally
            ``details["scenario_kind"]``.

    Returns:
        ``{"by_type": {type: n}, "by_kind": {kind: {type: n}}, "total": n}``.
    """
    by_type: dict[str, int] = {}
    by_kind: dict[str, dict[str, int]] = {}
    total = 0
    for route in route_results:
        for ev in route.get("infractions", ()) or ():
            kind = str(_field(ev, "type", ""))
            scen = _scenario_kind(ev)
            by_type[kind] = by_type.get(kind, 0) + 1
            per = by_kind.setdefault(scen, {})
            per[kind] = per.get(kind, 0) + 1
            total += 1
    return {"by_type": by_type, "by_kind": by_kind, "total": total}


def pooled_infractions_per_km(route_results: Sequence[Mapping[str, Any]]) -> dict[str, float]:
    """Infractions per km over many routes: total count / total km driven.

    Pooling (rather than averaging per-route rates) keeps short routes from dominating, as in
    CARLA's global statistics.

    Args:
        route_results: Dicts with ``infractions``, ``route_length_m`` and ``rc`` (percent).

    Returns:
        Type -> rate per km; driven distance floored at 1 m.
    """
    counts = count_infractions(route_results)["by_type"]
    km = sum(
        float(r["route_length_m"]) / 1000.0 * max(float(r["rc"]), 0.0) / 100.0
        for r in route_results
    )
    km = max(km, MIN_KM_DRIVEN)
    return {k: v / km for k, v in counts.items()}


def infractions_per_km_by_policy(
    route_results: Sequence[Mapping[str, Any]],
) -> dict[str, dict[str, Any]]:
    """Per policy that drove (a switching agent's IL and RL parts): km, steps, infractions/km.

    Why: a DeFIX agent is only as good as what each part does while it has the wheel — a
    policy that passes stuck cars but runs red lights on the way shows up here, not in the
    route's total. Each route entry's ``driven_by_policy`` gives the distance and steps, each
    infraction's ``policy`` who made the decision of the step it happened on.

    Returns:
        ``{policy: {"km": km, "steps": n, "per_km": {type: rate}}}``; the distance is floored
        at :data:`MIN_KM_DRIVEN` for the rates. A policy whose kind the agent named also gets
        ``misplaced_km`` and ``misplaced_steps``: what it drove with no actor of its kind within
        reach (each entry's ``misplaced_by_policy``). Empty when no entry names its policies.
    """
    km: dict[str, float] = {}
    steps: dict[str, int] = {}
    counts: dict[str, dict[str, int]] = {}
    misplaced: dict[str, list[float]] = {}
    for route in route_results:
        for name, tally in (route.get("driven_by_policy") or {}).items():
            km[name] = km.get(name, 0.0) + float(tally.get("m", 0.0)) / 1000.0
            steps[name] = steps.get(name, 0) + int(tally.get("steps", 0))
        for name, tally in (route.get("misplaced_by_policy") or {}).items():
            entry = misplaced.setdefault(name, [0.0, 0])
            entry[0] += float(tally.get("m", 0.0)) / 1000.0
            entry[1] += int(tally.get("steps", 0))
        for ev in route.get("infractions", ()) or ():
            name = str(_field(ev, "policy", "") or "")
            if name:
                kind = str(_field(ev, "type", ""))
                per = counts.setdefault(name, {})
                per[kind] = per.get(kind, 0) + 1
    return {
        name: {
            "km": round(km.get(name, 0.0), 3),
            "steps": steps.get(name, 0),
            "per_km": {
                t: n / max(km.get(name, 0.0), MIN_KM_DRIVEN)
                for t, n in sorted(counts.get(name, {}).items())
            },
            **(
                {
                    "misplaced_km": round(misplaced[name][0], 3),
                    "misplaced_steps": int(misplaced[name][1]),
                }
                if name in misplaced
                else {}
            ),
        }
        for name in sorted(set(km) | set(counts))
    }


def misplaced_driving(by_policy: Mapping[str, Mapping[str, Any]]) -> dict[str, float] | None:
    """The km the policies drove where none belonged, and their share of all km driven.

    From :func:`infractions_per_km_by_policy`'s result; ``None`` when no policy's kind is known
    (an agent without policies, or one that does not name their kinds).
    """
    named = [v for v in by_policy.values() if "misplaced_km" in v]
    if not named:
        return None
    total_km = sum(float(v.get("km", 0.0)) for v in by_policy.values())
    policy_km = sum(float(v.get("km", 0.0)) for v in named)
    km = sum(float(v["misplaced_km"]) for v in named)
    return {
        "km": round(km, 3),
        "steps": int(sum(int(v["misplaced_steps"]) for v in named)),
        "share_of_km": km / total_km if total_km > 0 else 0.0,
        "share_of_policy_km": km / policy_km if policy_km > 0 else 0.0,
    }
