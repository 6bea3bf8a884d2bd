"""metrics layer of defix_sumo: CARLA leaderboard-1.0 scores as pure functions.

Owns: :mod:`.events` (the infraction types and the ``Infraction`` record), :mod:`.leaderboard`
(RC, IS, DS and the route-ending rules), :mod:`.aggregate` (over routes and seeds) and
:mod:`.brake_agreement` (the agent's brakes against the autopilot's rules).

May import: the foundation modules. Never ``sim`` or anything above it: the scores must be
testable and re-runnable on a log without a simulator (``tests/test_layers.py``).
"""

from defix_sumo.metrics.aggregate import (
    count_infractions,
    pooled_infractions_per_km,
    summarize,
    summarize_seeds,
)
from defix_sumo.metrics.leaderboard import (
    BLOCKED_SPEED_MPS,
    BLOCKED_TIME_S,
    PENALTIES,
    RED_LIGHT_DISTANCE_M,
    ROUTE_DEVIATION_M,
    deduplicate_collisions,
    driving_score,
    infraction_score,
    infractions_per_km,
    route_completion,
    route_timeout_s,
    waypoints_passed,
)

__all__ = [
    "BLOCKED_SPEED_MPS",
    "BLOCKED_TIME_S",
    "PENALTIES",
    "RED_LIGHT_DISTANCE_M",
    "ROUTE_DEVIATION_M",
    "count_infractions",
    "deduplicate_collisions",
    "driving_score",
    "infraction_score",
    "infractions_per_km",
    "pooled_infractions_per_km",
    "route_completion",
    "route_timeout_s",
    "summarize",
    "summarize_seeds",
    "waypoints_passed",
]
