"""The leaderboard's event vocabulary: which infractions exist and what one records.

Owned by ``metrics`` (the lowest layer) rather than ``sim``: the scoring rules are defined over
these events and must be testable without a simulator, while ``sim`` detects them and
re-exports both names from :mod:`defix_sumo.sim.state` for the layers that see the world.
"""

from __future__ import annotations

from dataclasses import dataclass, field

INFRACTION_TYPES = (
    "collision_vehicle",
    "collision_pedestrian",
    "collision_static",
    "red_light",
    "outside_lanes",
    "route_deviation",
    "agent_blocked",
    "route_timeout",
)
"""Infraction types, as written in ``summary.json`` and the ``/infractions`` MCAP channel."""


@dataclass(frozen=True, slots=True)
class Infraction:
    """One infraction event of the ego.

    ``details`` carries whatever is needed to rebuild the situation later (the other actor's
    state, the scenario actors involved, the ego's state, SUMO time): it is logged to MCAP and
    seeds Stage 2's mini-scenarios.
    """

    type: str
    time_s: float
    x: float
    y: float
    other: str = ""
    """Id of the other actor (collisions), the traffic light (red_light), or ``""``."""
    details: dict = field(default_factory=dict)
