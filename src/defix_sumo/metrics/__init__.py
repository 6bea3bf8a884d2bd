"""metrics layer of defix_sumo: CARLA leaderboard-1.0 scores as pure functions."""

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
