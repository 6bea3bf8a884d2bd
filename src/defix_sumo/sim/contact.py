"""Contact physics for the ego: it cannot drive into a vehicle or a static obstacle.

SUMO does not drive the ego (our kinematic model does, see :mod:`defix_sumo.sim.world`), so
nothing in SUMO stops it when it meets another car's box: without this module it passes through
stuck cars and boxes, scoring a collision but keeping its route completion. CARLA's physics stops
a car that hits something, and DeFIX's claim (an RL policy passes stuck cars that the IL agent
cannot) would otherwise be fakeable by driving through them.

The rule, applied to every proposed move of the ego (one simulation step): if the ego's box at
the new pose would overlap the box of a vehicle or a static obstacle, the ego stops at the last
non-overlapping pose along that move (speed 0). Walkers do not block (a car is not stopped by a
pedestrian it hits; the collision is scored all the same). An actor the ego already overlaps (it
drove into the ego) blocks only moves towards it, so the ego can always back off or drive out.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from defix_sumo.sim.infractions import overlapping
from defix_sumo.sim.state import ActorState, EgoState

BLOCKING_KINDS = frozenset({"vehicle", "static"})
"""Actor kinds the ego cannot move into."""

BISECTION_STEPS = 6
"""Halvings of a blocked move when looking for the last free pose along it (1/64 of a step's
travel: ≤ 6 mm at 7 m/s and 20 Hz)."""


@dataclass(frozen=True, slots=True)
class ContactResult:
    """Where the ego ends up after one proposed move."""

    x: float
    y: float
    yaw: float
    speed: float
    contacts: tuple[ActorState, ...]
    """Actors that stopped the move (empty: the move was free)."""


def _blocking(ego: EgoState, actors: tuple[ActorState, ...]) -> list[ActorState]:
    mask = overlapping(ego, actors)
    return [a for a, hit in zip(actors, mask, strict=True) if hit]


def resolve_move(
    ego: EgoState, x: float, y: float, yaw: float, speed: float, actors: tuple[ActorState, ...]
) -> ContactResult:
    """Apply the contact rule to the ego's move from ``ego``'s pose to ``(x, y, yaw)``.

    Args:
        ego: The ego now (pose before the move, its box size).
        x: Proposed centre x [m].
        y: Proposed centre y [m].
        yaw: Proposed heading [rad].
        speed: Proposed speed [m/s].
        actors: Everything around the ego (only :data:`BLOCKING_KINDS` matter).

    Returns:
        The pose the ego may take and the actors that blocked the move.
    """
    solid = tuple(a for a in actors if a.kind in BLOCKING_KINDS)
    if not solid:
        return ContactResult(x, y, yaw, speed, ())
    moved = replace(ego, x=x, y=y, yaw=yaw)
    hits = _blocking(moved, solid)
    if not hits:
        return ContactResult(x, y, yaw, speed, ())
    already = {a.actor_id for a in _blocking(ego, tuple(hits))}
    blockers = tuple(
        a
        for a in hits
        if a.actor_id not in already
        # an overlap that came to the ego: only moves towards the other's centre are refused
        or math.hypot(a.x - x, a.y - y) < math.hypot(a.x - ego.x, a.y - ego.y)
    )
    if not blockers:
        return ContactResult(x, y, yaw, speed, ())
    # the last free pose along the move: bisect the fraction of the step's travel (a move
    # refused only for pushing deeper into an overlap stays where it is)
    free, stuck = 0.0, 1.0
    fresh = any(a.actor_id not in already for a in blockers)
    for _ in range(BISECTION_STEPS if fresh else 0):
        mid = 0.5 * (free + stuck)
        probe = replace(
            ego,
            x=ego.x + mid * (x - ego.x),
            y=ego.y + mid * (y - ego.y),
            yaw=ego.yaw + mid * _wrap(yaw - ego.yaw),
        )
        if any(a.actor_id not in already for a in _blocking(probe, blockers)):
            stuck = mid
        else:
            free = mid
    return ContactResult(
        ego.x + free * (x - ego.x),
        ego.y + free * (y - ego.y),
        ego.yaw + free * _wrap(yaw - ego.yaw),
        0.0,
        blockers,
    )


def _wrap(angle: float) -> float:
    """Angle difference in (-π, π] [rad]."""
    return (angle + math.pi) % (2.0 * math.pi) - math.pi
