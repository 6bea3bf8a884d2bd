"""Infraction detection for the ego, step by step.

Collisions are found with our own oriented-box overlap (separating axis test: one by one for the
few actors within touching distance, vectorised over many): SUMO misses contacts off its lane
model — an ego shifted into the opposite lane, a head-on, a walker on a crossing. Red lights are
judged at the moment the ego's front crosses a stop line of its route. Route-ending checks
follow the CARLA leaderboard (deviation > 30 m, blocked < 0.1 m/s for 180 s, timeout).
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from defix_sumo.metrics.leaderboard import (
    BLOCKED_SPEED_MPS,
    BLOCKED_TIME_S,
    ROUTE_DEVIATION_M,
    route_timeout_s,
)
from defix_sumo.sim.scenario_kinds import stuck_kinds
from defix_sumo.sim.state import ActorState, EgoState, Infraction, PrivilegedState

CONTACT_RELEASE_MARGIN_M = 0.5
"""A contact ends once the boxes are this much apart (length and width grown by it) [m]: the
ego that contact physics stopped a few millimetres short of a stuck car, pushing against it,
is one contact, not one per step it creeps back into touch."""

COLLISION_TYPE_BY_KIND = {
    "vehicle": "collision_vehicle",
    "pedestrian": "collision_pedestrian",
    "static": "collision_static",
}


def box_corners(
    x: np.ndarray, y: np.ndarray, yaw: np.ndarray, length: np.ndarray, width: np.ndarray
) -> np.ndarray:
    """Corners (N, 4, 2) of oriented boxes centred at (x, y)."""
    c, s = np.cos(yaw), np.sin(yaw)
    hl, hw = 0.5 * length, 0.5 * width
    local = np.array([[1, 1], [1, -1], [-1, -1], [-1, 1]], dtype=np.float64)
    dx = local[None, :, 0] * hl[:, None]
    dy = local[None, :, 1] * hw[:, None]
    cx = x[:, None] + dx * c[:, None] - dy * s[:, None]
    cy = y[:, None] + dx * s[:, None] + dy * c[:, None]
    return np.stack([cx, cy], axis=-1)


def overlapping(ego: EgoState, actors: tuple[ActorState, ...], margin_m: float = 0.0) -> np.ndarray:
    """Boolean mask: which actors' boxes overlap the ego's box (separating axis theorem)."""
    result = np.zeros(len(actors), dtype=bool)
    # cheap pre-filter in plain Python: usually nothing is within touching distance
    reach = 0.5 * math.hypot(ego.length, ego.width) + margin_m
    close = [
        i
        for i, a in enumerate(actors)
        if (a.x - ego.x) ** 2 + (a.y - ego.y) ** 2
        < (reach + 0.5 * math.hypot(max(a.length, 0.5), max(a.width, 0.5))) ** 2
    ]
    if not close:
        return result
    if len(close) <= SCALAR_SAT_MAX_ACTORS:
        for i in close:
            result[i] = _overlaps_one(ego, actors[i], margin_m)
        return result
    sub = [actors[i] for i in close]
    result[close] = _overlapping_exact(ego, tuple(sub), margin_m)
    return result


SCALAR_SAT_MAX_ACTORS = 8
"""Up to this many actors within touching distance are tested one by one in plain Python:
numpy's per-call overhead on arrays of a few corners is ~10× the arithmetic, and an ego
waiting behind a stuck car (up to 180 s, 3,600 steps) has one or two such actors every step."""


def _corners(
    x: float, y: float, yaw: float, length: float, width: float
) -> list[tuple[float, float]]:
    """The box's corners in :func:`box_corners`'s order and arithmetic."""
    c, s = math.cos(yaw), math.sin(yaw)
    hl, hw = 0.5 * length, 0.5 * width
    out = []
    for lx, ly in ((1.0, 1.0), (1.0, -1.0), (-1.0, -1.0), (-1.0, 1.0)):
        dx, dy = lx * hl, ly * hw
        out.append((x + dx * c - dy * s, y + dx * s + dy * c))
    return out


def _overlaps_one(ego: EgoState, actor: ActorState, margin_m: float) -> bool:
    """:func:`_overlapping_exact` for one actor, in plain Python (same boxes, same axes)."""
    alen = max(actor.length, 0.5) + margin_m
    awid = max(actor.width, 0.5) + margin_m
    reach = 0.5 * (ego.length + alen) + 0.5 * (ego.width + awid)
    if (actor.x - ego.x) ** 2 + (actor.y - ego.y) ** 2 >= reach**2:
        return False
    pa = _corners(actor.x, actor.y, actor.yaw, alen, awid)
    pe = _corners(ego.x, ego.y, ego.yaw, ego.length, ego.width)
    ce, se = math.cos(ego.yaw), math.sin(ego.yaw)
    ca, sa = math.cos(actor.yaw), math.sin(actor.yaw)
    for ux, uy in ((ce, se), (-se, ce), (ca, sa), (-sa, ca)):
        proj_a = [px * ux + py * uy for px, py in pa]
        proj_e = [px * ux + py * uy for px, py in pe]
        if max(proj_a) < min(proj_e) or min(proj_a) > max(proj_e):
            return False  # a separating axis
    return True


def _overlapping_exact(
    ego: EgoState, actors: tuple[ActorState, ...], margin_m: float
) -> np.ndarray:
    """Separating-axis test of the ego box against each actor box (vectorised)."""
    ax = np.array([a.x for a in actors])
    ay = np.array([a.y for a in actors])
    ayaw = np.array([a.yaw for a in actors])
    alen = np.array([max(a.length, 0.5) for a in actors]) + margin_m
    awid = np.array([max(a.width, 0.5) for a in actors]) + margin_m
    near = (ax - ego.x) ** 2 + (ay - ego.y) ** 2 < (
        0.5 * (ego.length + alen) + 0.5 * (ego.width + awid)
    ) ** 2
    result = np.zeros(len(actors), dtype=bool)
    if not near.any():
        return result
    idx = np.nonzero(near)[0]
    a_corners = box_corners(ax[idx], ay[idx], ayaw[idx], alen[idx], awid[idx])
    e_corners = box_corners(
        np.array([ego.x]),
        np.array([ego.y]),
        np.array([ego.yaw]),
        np.array([ego.length]),
        np.array([ego.width]),
    )[0]
    axes_e = np.array(
        [[math.cos(ego.yaw), math.sin(ego.yaw)], [-math.sin(ego.yaw), math.cos(ego.yaw)]]
    )
    sep = np.zeros(len(idx), dtype=bool)
    # ego axes
    for axis in axes_e:
        pa = a_corners @ axis
        pe = e_corners @ axis
        sep |= (pa.max(axis=1) < pe.min()) | (pa.min(axis=1) > pe.max())
    # actor axes
    c, s = np.cos(ayaw[idx]), np.sin(ayaw[idx])
    for axes in (np.stack([c, s], -1), np.stack([-s, c], -1)):
        pa = np.einsum("nkd,nd->nk", a_corners, axes)
        pe = np.einsum("kd,nd->nk", e_corners, axes)
        sep |= (pa.max(axis=1) < pe.min(axis=1)) | (pa.min(axis=1) > pe.max(axis=1))
    result[idx] = ~sep
    return result


@dataclass(slots=True)
class MonitorResult:
    """What one step produced."""

    events: list[Infraction] = field(default_factory=list)
    collided: bool = False
    terminated: str = ""
    """Reason the route ends now (an infraction type, or ``"completed"``), or ``""``."""


class InfractionMonitor:
    """Watches the ego over one route and emits :class:`Infraction` events."""

    def __init__(
        self,
        route_length_m: float,
        stop_lines_s: list[tuple[str, int, float]],
        step_length_s: float,
        scenario_actor_ids: frozenset[str] = frozenset(),
    ) -> None:
        self.route_length_m = route_length_m
        self.timeout_s = route_timeout_s(route_length_m)
        self._stop_lines = sorted(stop_lines_s, key=lambda t: t[2])
        self._next_stop = 0
        self._dt = step_length_s
        self._touching: set[str] = set()
        self._slow_since: float | None = None
        self._still_time_s = 0.0
        self.outside_m = 0.0
        """Distance driven outside the route lanes [m] (for the IS lane factor)."""
        self._scenario_ids = scenario_actor_ids
        self._last_xy: tuple[float, float] | None = None
        self._start_time: float | None = None
        self._was_inside = True

    @property
    def outside_lanes_pct(self) -> float:
        """Percentage of the route length driven outside route lanes."""
        if self.route_length_m <= 0:
            return 0.0
        return min(100.0, 100.0 * self.outside_m / self.route_length_m)

    @property
    def stopped_60s(self) -> bool:
        """The reward's τ: the ego has stood still (< 0.1 m/s) for 60 s."""
        return self._still_time_s >= 60.0

    def update(
        self,
        state: PrivilegedState,
        signal_of: Callable[[str, int], str],
        contacts: tuple[ActorState, ...] = (),
    ) -> MonitorResult:
        """Check one step.

        Args:
            state: The privileged state of this step.
            signal_of: ``signal_of(tls, link)`` gives a link's signal state at this step.
            contacts: Actors that stopped the ego's last move (contact physics,
                :mod:`defix_sumo.sim.contact`): touching, though the boxes do not overlap.
        """
        out = MonitorResult()
        ego = state.ego
        t = state.time_s
        if self._start_time is None:
            self._start_time = t
        # collisions (rising edge per actor; the leaderboard rules deduplicate further)
        mask = overlapping(ego, state.actors)
        touched = {
            state.actors[int(i)].actor_id: state.actors[int(i)] for i in np.flatnonzero(mask)
        }
        for actor in contacts:
            touched.setdefault(actor.actor_id, actor)
        if self._touching:
            # hysteresis: a contact lasts until the boxes are clearly apart
            held = tuple(a for a in state.actors if a.actor_id in self._touching)
            for a, near in zip(
                held, overlapping(ego, held, margin_m=CONTACT_RELEASE_MARGIN_M), strict=True
            ):
                if near:
                    touched.setdefault(a.actor_id, a)
        touching_now: set[str] = set()
        for actor in touched.values():
            touching_now.add(actor.actor_id)
            out.collided = True
            if actor.actor_id not in self._touching:
                out.events.append(
                    Infraction(
                        type=COLLISION_TYPE_BY_KIND.get(actor.kind, "collision_vehicle"),
                        time_s=t,
                        x=ego.x,
                        y=ego.y,
                        other=actor.actor_id,
                        details={"other_state": _actor_dict(actor), "scenario_kind": actor.role},
                    )
                )
        self._touching = touching_now
        # red lights: front bumper crossing a stop line of the route
        front_s = state.route_progress_m + 0.5 * ego.length
        while (
            self._next_stop < len(self._stop_lines)
            and front_s >= self._stop_lines[self._next_stop][2]
        ):
            tls, link, _s = self._stop_lines[self._next_stop]
            self._next_stop += 1
            if t == self._start_time:
                # behind an ego that starts mid-route (a mini-scenario): never crossed by it, so
                # one showing red at the start is not a red light run
                continue
            sig = signal_of(tls, link)
            if sig in ("r", "R") and state.distance_to_route_m < 5.0:
                out.events.append(
                    Infraction(
                        "red_light",
                        t,
                        ego.x,
                        ego.y,
                        other=tls,
                        details={"link_index": link, "signal": sig},
                    )
                )
        # outside route lanes
        if self._last_xy is not None:
            moved = math.hypot(ego.x - self._last_xy[0], ego.y - self._last_xy[1])
            if not state.on_route_lanes:
                self.outside_m += moved
        if self._was_inside and not state.on_route_lanes:
            out.events.append(Infraction("outside_lanes", t, ego.x, ego.y, other=ego.lane_id))
        self._was_inside = state.on_route_lanes
        self._last_xy = (ego.x, ego.y)
        # still-standing clocks
        if ego.speed < BLOCKED_SPEED_MPS:
            self._slow_since = t if self._slow_since is None else self._slow_since
            self._still_time_s = t - self._slow_since
        else:
            self._slow_since = None
            self._still_time_s = 0.0
        # route-ending conditions
        if state.distance_to_route_m > ROUTE_DEVIATION_M:
            out.events.append(Infraction("route_deviation", t, ego.x, ego.y))
            out.terminated = "route_deviation"
        elif self._still_time_s >= BLOCKED_TIME_S:
            out.events.append(_held_up("agent_blocked", t, ego, state.actors))
            out.terminated = "agent_blocked"
        elif t - self._start_time > self.timeout_s:
            # an agent that creeps behind a stuck car (restarting the blocked clock) times out:
            # the same attribution says which actor held it up
            out.events.append(_held_up("route_timeout", t, ego, state.actors))
            out.terminated = "route_timeout"
        return out


def _held_up(kind: str, t: float, ego: EgoState, actors: tuple[ActorState, ...]) -> Infraction:
    """A route-ending infraction saying who held the ego up.

    The nearest actor ahead, and the root cause: a queue behind a stuck car is the stuck car's
    doing.
    """
    blocker = _closest_ahead(ego, actors)
    root = _closest_ahead(ego, actors, max_ahead_m=60.0, roles=stuck_kinds())
    cause = root or blocker
    return Infraction(
        kind,
        t,
        ego.x,
        ego.y,
        other=blocker.actor_id if blocker else "",
        details={
            "root_cause": _actor_dict(root) if root else None,
            "scenario_kind": cause.role if cause else "background",
            "other_state": _actor_dict(blocker) if blocker else None,
        },
    )


def _actor_dict(actor: ActorState | None) -> dict | None:
    if actor is None:
        return None
    return {
        "id": actor.actor_id,
        "kind": actor.kind,
        "role": actor.role,
        "x": round(actor.x, 3),
        "y": round(actor.y, 3),
        "yaw": round(actor.yaw, 4),
        "speed": round(actor.speed, 3),
        "length": actor.length,
        "width": actor.width,
        "lane_id": actor.lane_id,
    }


def _closest_ahead(
    ego: EgoState,
    actors: tuple[ActorState, ...],
    max_ahead_m: float = 25.0,
    roles: frozenset[str] | None = None,
) -> ActorState | None:
    """The nearest actor in a 3 m corridor ahead of the ego (optionally of given roles)."""
    best, best_d = None, math.inf
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    for a in actors:
        if roles is not None and a.role not in roles:
            continue
        dx, dy = a.x - ego.x, a.y - ego.y
        fwd = dx * c + dy * s
        lat = -dx * s + dy * c
        if 0 < fwd < max_ahead_m and abs(lat) < 3.0 and fwd < best_d:
            best, best_d = a, fwd
    return best
