"""Mini starts that leave a logged car behind the ego room to stop.

A mini starts the ego at its start speed (at rest before a stuck car or box) somewhere between
``start_max_m`` and ``start_min_m`` before its failure spot, while the cars of the failure's log
keep the speeds they had, and the logged drive had the ego moving there. A logged car coming up
behind a standing ego needs, to stay behind it, what SUMO's Krauss driver keeps: a reaction
time's travel plus the difference of the two braking distances plus the minimum gap. Where the
start furthest back leaves it less, some seeds start the ego in front of a car that runs into it
(`short`'s stuck-vehicle `f022`: 3 of the IL agent's 10 starts ended so, and in 4 of 10 no plan
passed; 9 of 75 minis of the current `models/il` started so, `benchmarks/follower_gaps.py`).
``mine`` therefore moves the far end of the start range forward until every such car has its
gap, never past the near end.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

from defix_sumo.sim.mini_scenario import MiniSpec
from defix_sumo.sim.network import RouteGeometry
from defix_sumo.sim.surroundings import Surroundings

DECEL_MPS2 = 4.5
"""SUMO's default passenger-car deceleration [m/s²]."""
REACTION_S = 1.0
"""SUMO's default driver reaction time ``tau`` [s]."""
MIN_GAP_M = 2.5
"""SUMO's default minimum gap to the car ahead [m]."""
MOVING_MPS = 0.5
"""A logged car slower than this is standing: it needs no room [m/s]."""
ROUND_M = 0.05
"""Shortfalls below this are the 2-decimal rounding of the params, not a crowded start [m]."""


def stopping_gap_m(speed_mps: float, leader_mps: float = 0.0) -> float:
    """What a follower at ``speed_mps`` needs behind a car at ``leader_mps`` that brakes [m]."""
    braking = max(0.0, speed_mps**2 - leader_mps**2) / (2.0 * DECEL_MPS2)
    return speed_mps * REACTION_S + braking + MIN_GAP_M


@dataclass(frozen=True, slots=True)
class Follower:
    """A moving logged car behind the start range, and the room it needs."""

    car: str
    front_s_m: float
    """Its front bumper's route arc length [m]."""
    speed_mps: float
    needed_m: float
    """Its stopping gap to a standing (or start-speed) ego [m]."""

    def earliest_start_m(self, ego_length_m: float) -> float:
        """The ego centre's smallest arc length that leaves this car its gap [m]."""
        return self.front_s_m + self.needed_m + 0.5 * ego_length_m


def followers(
    spec: MiniSpec, around: Surroundings, route: RouteGeometry, ego_length_m: float
) -> list[Follower]:
    """The moving logged cars in the route's lanes behind the furthest-back start of ``spec``.

    A car further forward is beside or ahead of some starts; the world makes room for the ego
    at insertion as for any car (``World.start``).
    """
    far_back_m = spec.start_range_m()[0] - 0.5 * ego_length_m
    lanes = set(route.lanes)
    out = []
    for car in around.vehicles:
        if car.lane not in lanes or car.edge not in route.edge_start_s:
            continue
        front = route.edge_start_s[car.edge] + car.lane_pos_m
        if car.speed_mps <= MOVING_MPS or front > far_back_m:
            continue
        needed = stopping_gap_m(car.speed_mps, spec.start_speed_mps)
        out.append(Follower(car.id, front, car.speed_mps, needed))
    return out


def start_with_follower_room(
    spec: MiniSpec, around: Surroundings, route: RouteGeometry, ego_length_m: float
) -> tuple[MiniSpec, list[str]]:
    """``spec`` with its far start moved forward so every logged follower has its gap.

    Returns the spec and a note per follower that the near end of the range still leaves too
    little room (the range cannot move past ``start_min_m``; those starts keep the risk).
    """
    lo, hi = spec.start_range_m()
    notes = []
    for f in followers(spec, around, route, ego_length_m):
        earliest = f.earliest_start_m(ego_length_m)
        if earliest > hi + ROUND_M:
            notes.append(
                f"{f.car} {hi - 0.5 * ego_length_m - f.front_s_m:.2f} m behind the nearest "
                f"start at {f.speed_mps:.1f} m/s needs {f.needed_m:.2f} m"
            )
        lo = max(lo, min(earliest, hi))
    if lo <= spec.start_range_m()[0]:
        return spec, notes
    start_max = round(spec.spot_progress_m - lo, 2)
    return replace(spec, start_max_m=max(spec.start_min_m, start_max)), notes
