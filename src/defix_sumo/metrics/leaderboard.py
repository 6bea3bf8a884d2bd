"""Per-route CARLA leaderboard-1.0 scores, as pure functions over logged events.

The simulator loop (``sim/``) detects raw events; this module turns them into the three numbers
the paper reports (route completion RC, infraction score IS, driving score DS) so the scoring
rules live in one place, can be unit-tested without SUMO, and can be re-run offline on a log.

Decisions (see ``/work/shared/REFERENCE.md``, "CARLA leaderboard 1.0 scoring"):

* Only collisions, red lights and stop signs carry an IS coefficient. ``route_deviation``,
  ``agent_blocked`` and ``route_timeout`` end the route (RC keeps what was reached) but carry no
  IS penalty in leaderboard 1.0, so their coefficient is 1.0. ``outside_lanes`` events are
  also 1.0 here because leaving the lanes is charged once, as the fraction
  ``(1 - outside_lanes_pct / 100)``, not per event.
* Collision de-duplication is per other actor (see :func:`deduplicate_collisions`).
* RC follows CARLA's ``RouteCompletionTest``: the cumulative route distance at the furthest
  passed waypoint over the total length (see :func:`route_completion`).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from defix_sumo.metrics.events import INFRACTION_TYPES, Infraction

PENALTIES: dict[str, float] = {
    "collision_pedestrian": 0.50,
    "collision_vehicle": 0.60,
    "collision_static": 0.65,
    "red_light": 0.70,
    "stop_sign": 0.80,
    "outside_lanes": 1.0,
    "route_deviation": 1.0,
    "agent_blocked": 1.0,
    "route_timeout": 1.0,
}
"""IS coefficient per infraction type; types not listed count as 1.0 (no penalty)."""

COLLISION_TYPES: frozenset[str] = frozenset(
    ("collision_pedestrian", "collision_vehicle", "collision_static")
)
TERMINATION_TYPES: frozenset[str] = frozenset(("route_deviation", "agent_blocked", "route_timeout"))
"""Types that end a route early without an IS penalty."""

COLLISION_DEDUP_TIME_S = 5.0
COLLISION_DEDUP_DISTANCE_M = 3.0

BLOCKED_SPEED_MPS = 0.1
BLOCKED_TIME_S = 180.0
ROUTE_DEVIATION_M = 30.0
RED_LIGHT_DISTANCE_M = 15.0
TIMEOUT_S_PER_M = 0.8
TIMEOUT_INITIAL_S = 5.0

RC_COMPLETE_PCT = 99.0
RC_GOAL_DISTANCE_M = 10.0

WAYPOINT_LATERAL_TOL_M = 10.0
WAYPOINT_WINDOW = 3

MIN_KM_DRIVEN = 1e-3
"""Floor on driven distance [km] for per-km rates, so a route with RC = 0 stays finite."""


def route_timeout_s(route_length_m: float) -> float:
    """Time budget of a route: 0.8 s per metre of route plus 5 s.

    Why: a fixed budget per metre lets a slow-but-safe agent finish while bounding the episode
    of an agent that dawdles; the 5 s covers the start-up.

    Args:
        route_length_m: Length of the planned route [m].

    Returns:
        Seconds after which the route ends with a ``route_timeout``.
    """
    return TIMEOUT_INITIAL_S + TIMEOUT_S_PER_M * float(route_length_m)


def _field(event: Infraction | Mapping[str, Any], name: str, default: Any = None) -> Any:
    """Read a field from an :class:`Infraction` or its dict form (as stored in JSON)."""
    if isinstance(event, Mapping):
        return event.get(name, default)
    return getattr(event, name, default)


def deduplicate_collisions(events: Sequence[Infraction]) -> list[Infraction]:
    """Drop repeated reports of one physical collision.

    Reading of the rule ("collisions with the same actor are counted once per 5 s, and not again
    within 3 m of the last"): a collision with actor A is dropped when, relative to the last
    *counted* collision with A, it is less than 5 s later OR less than 3 m away. The memory is
    per actor (not only the most recent actor), so alternating contacts with two actors do not
    re-count either of them. Collisions with an empty ``other`` id are each treated as a distinct
    actor (nothing links them). Non-collision events pass through unchanged. Events are
    processed in time order; the output keeps that order.

    Why: the simulator reports contact on every step while footprints overlap; without this a
    single crash would multiply IS by 0.6 dozens of times.

    Args:
        events: Infractions of one route, any order.

    Returns:
        The events that count, sorted by time.
    """
    last: dict[str, tuple[float, float, float]] = {}
    kept: list[Infraction] = []
    for ev in sorted(events, key=lambda e: float(_field(e, "time_s", 0.0))):
        kind = _field(ev, "type", "")
        if kind not in COLLISION_TYPES:
            kept.append(ev)
            continue
        other = str(_field(ev, "other", "") or "")
        t = float(_field(ev, "time_s", 0.0))
        x = float(_field(ev, "x", 0.0))
        y = float(_field(ev, "y", 0.0))
        if other:
            prev = last.get(other)
            if prev is not None:
                pt, px, py = prev
                if t - pt < COLLISION_DEDUP_TIME_S or math.hypot(x - px, y - py) < (
                    COLLISION_DEDUP_DISTANCE_M
                ):
                    continue
            last[other] = (t, x, y)
        kept.append(ev)
    return kept


def infraction_score(
    events: Sequence[Infraction],
    outside_lanes_pct: float = 0.0,
    *,
    deduplicate: bool = True,
) -> float:
    """Infraction score IS in [0, 1]: product of per-event coefficients times lane keeping.

    Args:
        events: Infractions of one route.
        outside_lanes_pct: Percent of driven distance outside the route's lanes, 0-100.
        deduplicate: Apply :func:`deduplicate_collisions` first (idempotent, so safe on an
            already de-duplicated list).

    Returns:
        ``prod(PENALTIES[type]) * (1 - outside_lanes_pct / 100)``, clipped to [0, 1].
    """
    evs = deduplicate_collisions(events) if deduplicate else list(events)
    score = 1.0
    for ev in evs:
        score *= PENALTIES.get(_field(ev, "type", ""), 1.0)
    pct = min(max(float(outside_lanes_pct), 0.0), 100.0)
    score *= 1.0 - pct / 100.0
    return min(max(score, 0.0), 1.0)


def driving_score(rc_pct: float, is_: float) -> float:
    """Driving score DS = RC x IS in percent, floored at 0.

    Args:
        rc_pct: Route completion, 0-100.
        is_: Infraction score, 0-1.

    Returns:
        DS in percent, 0-100.
    """
    return max(0.0, float(rc_pct) * float(is_))


def _cumulative(
    n: int, cumulative_m: ArrayLike | None, segment_lengths_m: ArrayLike | None
) -> NDArray[np.float64]:
    """Cumulative distance [m] at each of ``n`` waypoints, from either representation."""
    if (cumulative_m is None) == (segment_lengths_m is None):
        raise ValueError("give exactly one of cumulative_m or segment_lengths_m")
    if cumulative_m is not None:
        cum = np.asarray(cumulative_m, dtype=float)
        if cum.shape != (n,):
            raise ValueError(f"cumulative_m must have shape ({n},), got {cum.shape}")
        return cum
    seg = np.asarray(segment_lengths_m, dtype=float)
    if seg.shape != (max(n - 1, 0),):
        raise ValueError(f"segment_lengths_m must have shape ({n - 1},), got {seg.shape}")
    return np.concatenate(([0.0], np.cumsum(seg)))


def route_completion(
    passed: ArrayLike,
    *,
    cumulative_m: ArrayLike | None = None,
    segment_lengths_m: ArrayLike | None = None,
    ego_distance_to_goal_m: float = math.inf,
) -> float:
    """Route completion RC in percent, distance-weighted.

    As in CARLA's ``RouteCompletionTest``, RC is the cumulative route distance at the furthest
    passed waypoint divided by the route length (so a skipped waypoint behind the furthest one
    does not lower RC; :func:`waypoints_passed` keeps the mask contiguous anyway). RC counts as
    100 when it exceeds 99 % and the ego is within 10 m of the goal, because the last waypoint
    sits on the goal and is rarely crossed exactly before the episode ends.

    Args:
        passed: Boolean mask, one entry per route waypoint.
        cumulative_m: Route distance [m] from the start to each waypoint, shape (N,).
        segment_lengths_m: Alternatively, distance between consecutive waypoints, shape (N-1,).
        ego_distance_to_goal_m: Straight-line distance from the ego to the goal [m].

    Returns:
        RC in [0, 100].
    """
    mask = np.asarray(passed, dtype=bool)
    cum = _cumulative(mask.shape[0], cumulative_m, segment_lengths_m)
    total = float(cum[-1] - cum[0]) if cum.size else 0.0
    if total <= 0.0 or not mask.any():
        return 0.0
    furthest = int(np.flatnonzero(mask)[-1])
    rc = 100.0 * float(cum[furthest] - cum[0]) / total
    if rc > RC_COMPLETE_PCT and ego_distance_to_goal_m < RC_GOAL_DISTANCE_M:
        return 100.0
    return min(max(rc, 0.0), 100.0)


def waypoints_passed(
    waypoints_xy: ArrayLike,
    headings: ArrayLike,
    ego_xy: ArrayLike,
    already_passed: ArrayLike | None = None,
    *,
    window: int = WAYPOINT_WINDOW,
    lateral_tol_m: float = WAYPOINT_LATERAL_TOL_M,
) -> NDArray[np.bool_]:
    """Update the passed-waypoint mask with the ego's current position.

    A waypoint is passed when the ego is past it along the waypoint's heading (positive
    projection of ``ego - waypoint`` on the heading) and within ``lateral_tol_m`` of the line
    through it along that heading, so a waypoint on a parallel road or the opposite carriageway
    is not passed by accident. Only the ``window`` waypoints after the last passed one are
    tested (like CARLA's window of 2) so progress is monotonic and a loop in the route cannot
    jump ahead. When a waypoint in the window is passed, it and every earlier one are marked.

    Args:
        waypoints_xy: Route waypoints, shape (N, 2) [m].
        headings: Yaw of the route at each waypoint, shape (N,) [rad, CCW from +x].
        ego_xy: Ego centre, shape (2,) [m].
        already_passed: Mask from the previous step, shape (N,); ``None`` means none passed.
        window: How many waypoints after the last passed one may be passed this step.
        lateral_tol_m: Largest lateral offset from a waypoint's line that still passes it [m].

    Returns:
        A new boolean mask, shape (N,).
    """
    wps = np.asarray(waypoints_xy, dtype=float).reshape(-1, 2)
    hdg = np.asarray(headings, dtype=float).reshape(-1)
    n = wps.shape[0]
    mask = np.zeros(n, dtype=bool) if already_passed is None else np.array(already_passed, bool)
    if n == 0:
        return mask
    start = int(np.flatnonzero(mask)[-1]) + 1 if mask.any() else 0
    stop = min(start + max(int(window), 1), n)
    if start >= stop:
        return mask
    rel = np.asarray(ego_xy, dtype=float).reshape(2) - wps[start:stop]
    c, s = np.cos(hdg[start:stop]), np.sin(hdg[start:stop])
    along = rel[:, 0] * c + rel[:, 1] * s
    lateral = np.abs(-rel[:, 0] * s + rel[:, 1] * c)
    hit = np.flatnonzero((along > 0.0) & (lateral <= lateral_tol_m))
    if hit.size:
        mask[: start + int(hit[-1]) + 1] = True
    return mask


def infractions_per_km(
    events: Iterable[Infraction | Mapping[str, Any]],
    route_length_m: float,
    rc_pct: float,
    *,
    types: Sequence[str] | None = None,
) -> dict[str, float]:
    """Infractions per km driven: count / (route length [km] x RC / 100).

    Driven distance is floored at :data:`MIN_KM_DRIVEN` (1 m) so a route that ends at RC = 0
    still gives a finite rate; with no events the rate is 0. Events are counted as given (pass
    them through :func:`deduplicate_collisions` first if they are raw).

    Args:
        events: Infractions of one route (dataclasses or their dict form).
        route_length_m: Planned route length [m].
        rc_pct: Route completion, 0-100.
        types: Keys to report; defaults to ``INFRACTION_TYPES`` plus ``stop_sign``. Types seen in
            ``events`` but not listed are added.

    Returns:
        Type -> rate per km.
    """
    keys = list(types) if types is not None else [*INFRACTION_TYPES, "stop_sign"]
    counts = dict.fromkeys(keys, 0)
    for ev in events:
        kind = str(_field(ev, "type", ""))
        counts[kind] = counts.get(kind, 0) + 1
    km = max(float(route_length_m) / 1000.0 * max(float(rc_pct), 0.0) / 100.0, MIN_KM_DRIVEN)
    return {k: v / km for k, v in counts.items()}
