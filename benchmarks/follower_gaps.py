"""Which minis start the ego in front of a logged car that cannot stop behind it?

A mini starts the ego at its start speed (often at rest) somewhere between ``start_max_m`` and
``start_min_m`` before its failure spot (a seeded offset), while the cars of the failure's log
keep the speeds they had. A logged car that comes up behind the start in one of the route's
lanes needs, to stay behind an ego that brakes as hard as it can, about what SUMO's Krauss
driver keeps: a reaction time's travel plus the difference of the two braking distances plus
the minimum gap. Where the start furthest back leaves it less, some seeds start
the ego in front of a car that runs into it (``short``'s stuck-vehicle ``f022``: 3 of IL's 10
starts end so, and 4 of 10 no plan passes). ``mine`` now moves such a mini's far start forward
(``stage2/follower_room.py``); this script finds the minis mined before it that start so.

    python benchmarks/follower_gaps.py MINIS_DIR [MINIS_DIR ...]

Prints each such mini with the car, its gap and what it needs; the count per directory.
"""

from __future__ import annotations

import argparse
import glob
from pathlib import Path

from defix_sumo.resources import resolve_network
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.stage2.follower_room import followers


def short_gaps(path: Path, network: NetworkMap) -> list[tuple[str, float, float, float]]:
    """(car, gap [m], speed [m/s], needed gap [m]) of each car too close behind the start."""
    scenario = load_scenario(path, network)
    spec = mini_spec(scenario)
    if spec is None or scenario.surroundings is None:
        return []
    route = network.route_geometry(scenario.ego.edges, scenario.ego.depart_lane)
    length = scenario.ego.length_m
    far_back_m = spec.start_range_m()[0] - 0.5 * length
    found = []
    for f in followers(spec, scenario.surroundings, route, length):
        gap = far_back_m - f.front_s_m
        if gap < f.needed_m:
            found.append((f.car, gap, f.speed_mps, f.needed_m))
    return found


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("dirs", nargs="+", type=Path, help="folders of mini-scenario files")
    args = parser.parse_args()
    network = NetworkMap(resolve_network(None))
    for folder in args.dirs:
        files = sorted(Path(f) for f in glob.glob(f"{folder}/**/*.rou.xml", recursive=True))
        hits = 0
        for path in files:
            cars = short_gaps(path, network)
            hits += bool(cars)
            for car, gap, speed, need in cars:
                print(f"{path}: {car} {gap:.1f} m behind at {speed:.1f} m/s, needs {need:.1f} m")
        print(f"{folder}: {hits} of {len(files)} minis")


if __name__ == "__main__":
    main()
