"""Which minis start the ego in front of a logged car that cannot stop behind it?

A mini starts the ego at its start speed (often at rest) somewhere between ``start_max_m`` and
``start_min_m`` before its failure spot (a seeded offset), while the cars of the failure's log
keep the speeds they had. A logged car that comes up behind the start in one of the route's
lanes needs, to stay behind an ego that brakes as hard as it can, about what SUMO's Krauss
driver keeps: a reaction time's travel plus the difference of the two braking distances plus
the minimum gap. Where the start furthest back leaves it less, some seeds start
the ego in front of a car that runs into it (``short``'s stuck-vehicle ``f022``: 3 of IL's 10
starts end so, and 4 of 10 no plan passes).

    python benchmarks/follower_gaps.py MINIS_DIR [MINIS_DIR ...]

Prints each such mini with the car, its gap and what it needs; the count per directory.
"""

from __future__ import annotations

import argparse
from pathlib import Path

from defix_sumo.resources import resolve_network
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario

DECEL_MPS2 = 4.5
"""SUMO's default passenger-car deceleration [m/s²]."""
REACTION_S = 1.0
"""SUMO's default driver reaction time ``tau`` [s]."""
MIN_GAP_M = 2.5
"""SUMO's default minimum gap to the car ahead [m]."""
LOOK_BEHIND_M = 60.0
"""Cars further behind the start than this are not counted [m]."""
MOVING_MPS = 0.5
"""A car slower than this is standing [m/s]."""


def stopping_gap_m(speed_mps: float, leader_mps: float = 0.0) -> float:
    """What a follower at ``speed_mps`` needs behind a car at ``leader_mps`` that brakes [m]."""
    braking = max(0.0, speed_mps**2 - leader_mps**2) / (2.0 * DECEL_MPS2)
    return speed_mps * REACTION_S + braking + MIN_GAP_M


def short_gaps(path: Path, network: NetworkMap) -> list[tuple[str, float, float, float]]:
    """(car, gap [m], speed [m/s], needed gap [m]) of each car too close behind the start."""
    scenario = load_scenario(path, network)
    spec = mini_spec(scenario)
    if spec is None or scenario.surroundings is None:
        return []
    route = network.route_geometry(scenario.ego.edges)
    lanes = set(route.lanes)
    ego_back_s = spec.spot_progress_m - spec.start_max_m - 0.5 * scenario.ego.length_m
    found = []
    for car in scenario.surroundings.vehicles:
        if car.lane not in lanes or car.edge not in route.edge_start_s:
            continue
        gap = ego_back_s - (route.edge_start_s[car.edge] + car.lane_pos_m)
        need = stopping_gap_m(car.speed_mps, spec.start_speed_mps)
        if 0.0 <= gap <= LOOK_BEHIND_M and car.speed_mps > MOVING_MPS and gap < need:
            found.append((car.id, gap, car.speed_mps, need))
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="+", type=Path, help="folders of mini-scenario files")
    args = parser.parse_args()
    network = NetworkMap(resolve_network(None))
    for folder in args.dirs:
        files = sorted(folder.rglob("*.rou.xml"))
        hits = 0
        for path in files:
            cars = short_gaps(path, network)
            hits += bool(cars)
            for car, gap, speed, need in cars:
                print(f"{path}: {car} {gap:.1f} m behind at {speed:.1f} m/s, needs {need:.1f} m")
        print(f"{folder}: {hits} of {len(files)} minis")


if __name__ == "__main__":
    main()
