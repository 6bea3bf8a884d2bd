"""Generate the ``train``, ``short``, ``long`` and ``val-long`` route sets of the bundled town.

Each route is one scenario file in the format of ``docs/scenarios.md``: an ego with its route and
a few adversarial actors placed along it. Routes are chained shortest paths through random
via-edges (so they turn and cross the town without U-turns), and scenarios are drawn from the
sites the route actually offers: a signalised junction it goes straight through for a red-light
runner, a junction where it turns left for an oncoming car, a crosswalk over one of its edges
for a jaywalker, and so on. Everything is drawn from one seeded ``random.Random``, so the
committed files are reproducible; tests regenerate them and compare.

Which kinds exist, how often each is drawn and where on a route each fits come from the kind
registry (:data:`~defix_sumo.sim.scenario_kinds.SCENARIO_KINDS`: ``authoring_weight`` and
``find_sites``, the finders in :mod:`defix_sumo.sim.kind_sites`); a written file is checked by
the scenario reader against the network, and against this generator's own lane conventions.
"""

from __future__ import annotations

import argparse
import logging
import random
from collections import Counter
from dataclasses import dataclass
from pathlib import Path

import sumolib

from defix_sumo.sim.kind_sites import (
    EGO_DEPART_POS,
    MIN_AFTER_DEPART,
    Route,
    Site,
    Town,
    driving_lanes,
    ego_lane,
    fmt,
    is_driving,
    load_town,
    make_route,
)
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS, vtype_elements
from defix_sumo.sim.scenario_xml import ScenarioError

logger = logging.getLogger(__name__)

REPO_ROOT = Path(__file__).resolve().parents[3]
SET_NAMES = ("short", "long", "train")
"""Evaluation sets first: the train set is then drawn away from their starts and placements."""
EVALUATION_SETS = ("short", "long")
"""Only ever scored; every other set is drawn on the training side, away from their starts,
edge sequences and scenario placements."""

VALIDATION_SETS: dict[str, tuple[str, int]] = {"val-long": ("long", 1)}
"""Validation sets in an evaluation set's shape, drawn after the others on the training side:
name → (the set whose :class:`SetSpec` it takes, the offset of its own seed). ``val-long`` has
``long``'s length and scenario density, so a policy that costs DS on long routes is seen before
``long`` is scored; its own seed leaves the other sets' draws as they were."""


@dataclass(frozen=True)
class SetSpec:
    """How many routes a set has, how long they are and how many scenarios they carry."""

    count: int
    length_m: tuple[float, float]
    """Range of the ego's driving distance [m] (junctions included)."""
    scenarios: tuple[int, int]
    """Range of scenarios per route; long routes get about one per ``m_per_scenario``."""
    m_per_scenario: float = 0.0  # [m] 0: draw uniformly from ``scenarios``


SET_SPECS: dict[str, SetSpec] = {
    "short": SetSpec(32, (300.0, 800.0), (1, 3)),
    "long": SetSpec(9, (1500.0, 4000.0), (4, 9), m_per_scenario=350.0),
    "train": SetSpec(48, (300.0, 1500.0), (1, 4)),
}

ROUTES_XSD = (
    'xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" '
    'xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/routes_file.xsd"'
)
"""SUMO's route-file schema, so an editor (and ``xmllint --schema``) checks the SUMO side of a
generated file; the ``defix.*`` params are ordinary ``<param>`` elements to it."""

MIN_SPACING = 30.0  # [m] between the conflict points of two scenarios
MIN_BEFORE_END = 20.0  # [m] leave the ego some route after the last scenario


def _chain_route(
    net: sumolib.net.Net, rng: random.Random, start: sumolib.net.edge.Edge, spec: SetSpec
) -> Route | None:
    """Chain shortest paths from ``start`` through random via-edges until long enough."""
    lo, hi = spec.length_m
    target = rng.uniform(lo + 20.0, hi - 30.0)
    candidates = sorted((e for e in net.getEdges() if is_driving(e)), key=lambda e: e.getID())
    edges = [start]
    for _ in range(60):
        if make_route(edges).length >= target:
            break
        via = rng.choice(candidates)
        path, _cost = net.getShortestPath(edges[-1], via, vClass="passenger")
        if not path or len(path) < 2 or set(path[1:]) & set(edges) or len(set(path)) < len(path):
            continue
        edges.extend(path[1:])
    # A long shortest path can overshoot: cut back towards the drawn length.
    while len(edges) > 1 and make_route(edges).length > target + 60.0:
        if make_route(edges[:-1]).length < lo + 10.0:
            break
        edges.pop()
    route = make_route(edges)
    if not lo + 10.0 <= route.length <= hi - 10.0:
        return None
    return route


def _kind_weights(so_far: Counter[str]) -> dict[str, float]:
    """Kind weights nudged towards the registry's ``authoring_weight`` mix, given the counts.

    Junction kinds need sites that short routes often lack; without the nudge a set of short
    routes would hold almost no red-light runners.
    """
    weights = {k.name: k.authoring_weight for k in SCENARIO_KINDS.values()}
    total = sum(so_far.values()) + 1
    norm = sum(weights.values())
    return {
        kind: base * (3.0 if so_far[kind] < base / norm * total else 0.5)
        for kind, base in weights.items()
    }


def _lane_mix(rng: random.Random, town: Town, sites: list[Site], share: float) -> list[Site]:
    """Narrow a kind's sites to arterials (2 lanes) or streets (1 lane each way).

    Streets are preferred, since passing there needs the opposite lane, but a ``share`` of the
    kind's placements go on arterials where a plain lane change fixes the failure.
    """
    wide = [s for s in sites if len(driving_lanes(town.net.getEdge(s.key))) > 1]
    narrow = [s for s in sites if s not in wide]
    if wide and (not narrow or rng.random() < share):
        return wide
    return narrow or sites


def _pick_scenarios(
    rng: random.Random,
    town: Town,
    route: Route,
    count: int,
    avoid: set[tuple[str, str]],
    so_far: Counter[str],
) -> list[Site]:
    """Draw ``count`` scenarios by kind weight, spaced along the route.

    Placements in ``avoid`` (evaluation ones, when drawing train routes) are used only when the
    route offers nothing else for the drawn kind.
    """
    sites = [
        site
        for kind in SCENARIO_KINDS.values()
        for site in kind.sites(town, route)
        if MIN_AFTER_DEPART <= site.s <= route.length - MIN_BEFORE_END
    ]
    chosen: list[Site] = []
    kinds = _kind_weights(so_far)
    while len(chosen) < count and kinds:
        names = sorted(kinds)
        kind = rng.choices(names, weights=[kinds[k] for k in names])[0]
        free = [
            s
            for s in sites
            if s.kind == kind and all(abs(s.s - c.s) >= MIN_SPACING for c in chosen)
        ]
        if not free:
            del kinds[kind]
            continue
        share = SCENARIO_KINDS[kind].arterial_share
        if share is not None:
            free = _lane_mix(rng, town, free, share)
        fresh = [s for s in free if (s.kind, s.key) not in avoid]
        chosen.append(rng.choice(fresh or free))
        so_far[kind] += 1
    return sorted(chosen, key=lambda s: s.s)


def render_route_file(route_id: str, route: Route, scenarios: list[Site], seed: int) -> str:
    """Write the scenario file text: vTypes, the ego, then the actors in route order."""
    kinds = ", ".join(s.kind for s in scenarios)
    description = f"{route.length:.0f} m, {len(scenarios)} scenarios: {kinds}"
    lines = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f"<!-- generated by defix_sumo.authoring.route_sets (seed {seed}); do not edit -->",
        f"<routes {ROUTES_XSD}>",
        *(f"    {v}" for v in vtype_elements()),
        f'    <vehicle id="ego" type="ego_car" depart="0" departPos="{fmt(EGO_DEPART_POS)}"'
        f' departLane="{route.lanes[0]}">',
        f'        <route edges="{" ".join(route.ids)}"/>',
        '        <param key="defix.role" value="ego"/>',
        f'        <param key="defix.route_id" value="{route_id}"/>',
        f'        <param key="defix.description" value="{description}"/>',
        "    </vehicle>",
    ]
    for n, site in enumerate(scenarios):
        lines.append(site.xml.replace("{id}", f"{site.kind}_{n}"))
    lines.append("</routes>")
    return "\n".join(lines) + "\n"


# --- validation --------------------------------------------------------------------------------


def validate_route_file(path: Path, town: Town, network: NetworkMap | None = None) -> list[str]:
    """Check a generated file; return the problems found (empty: fine).

    The scenario reader checks it against the network and every kind's anchor
    (:func:`~defix_sumo.sim.scenario_file.load_scenario`); on top of that come this generator's
    own conventions: the ego departs in the lane that continues its route, and each
    lane-anchored actor stands in the ego's lane, so it really is in the ego's way.
    """
    if network is None:
        assert town.net_file is not None, "a Town from load_town knows its file"
        network = NetworkMap(town.net_file)
    try:
        scenario = load_scenario(path, network)
    except ScenarioError as exc:
        return [str(exc)]
    net = town.net
    ego_ids = list(scenario.ego.edges)
    ego_edges = [net.getEdge(e) for e in ego_ids]
    errors: list[str] = []
    if scenario.ego.depart_lane != ego_lane(ego_edges[0], _next(ego_edges, 0)):
        errors.append(f"{path.name}: ego departLane is not the lane that continues its route")
    for actor in scenario.actors:
        if SCENARIO_KINDS[actor.kind].anchor != "lane":
            continue
        at = ego_ids.index(actor.edges[0])
        if actor.depart_lane != ego_lane(ego_edges[at], _next(ego_edges, at)):
            errors.append(f"{path.name}: {actor.actor_id} is not in the ego's lane")
    return errors


def _next(edges: list, i: int) -> sumolib.net.edge.Edge | None:
    return edges[i + 1] if i + 1 < len(edges) else None


# --- the sets ----------------------------------------------------------------------------------


def generate_route_sets(net_file: Path, out_dir: Path, seed: int = 0) -> dict[str, list[Path]]:
    """Write ``out_dir/{short,long,train,val-long}/*.rou.xml`` and return the files per set.

    Evaluation sets come first; train routes then start elsewhere where possible, never repeat
    an evaluation edge sequence, and prefer scenario placements (kind at edge or junction) that
    evaluation does not use. The validation sets (:data:`VALIDATION_SETS`) follow, drawn the
    same way with their own seeds. No edge sequence is in two sets. Stale ``*.rou.xml`` files
    in the set folders are removed.

    Raises:
        RuntimeError: a set could not be filled, or a written file fails validation.
    """
    town = load_town(Path(net_file))
    network = NetworkMap(net_file)
    net = town.net
    rng = random.Random(seed)
    starts = sorted(
        (e for e in net.getEdges() if is_driving(e) and e.getLength() > EGO_DEPART_POS + 60.0),
        key=lambda e: e.getID(),
    )
    seen: set[tuple[str, ...]] = set()
    eval_starts: set[str] = set()
    eval_placements: set[tuple[str, str]] = set()
    written: dict[str, list[Path]] = {}
    draws = [(name, SET_SPECS[name], rng) for name in SET_NAMES] + [
        (name, SET_SPECS[shape], random.Random(seed + offset))
        for name, (shape, offset) in VALIDATION_SETS.items()
    ]
    for name, spec, set_rng in draws:
        folder = Path(out_dir) / name
        folder.mkdir(parents=True, exist_ok=True)
        for stale in folder.glob("*.rou.xml"):
            stale.unlink()
        is_train = name not in EVALUATION_SETS
        pool = [e for e in starts if not (is_train and e.getID() in eval_starts)] or starts
        files: list[Path] = []
        set_starts: set[str] = set()
        kind_counts: Counter[str] = Counter()
        for _attempt in range(spec.count * 200):
            if len(files) == spec.count:
                break
            start = set_rng.choice([e for e in pool if e.getID() not in set_starts] or pool)
            route = _chain_route(net, set_rng, start, spec)
            if route is None or route.ids in seen:
                continue
            if spec.m_per_scenario:
                want = round(route.length / spec.m_per_scenario)
                count = min(max(want, spec.scenarios[0]), spec.scenarios[1])
            else:
                count = set_rng.randint(*spec.scenarios)
            avoid = eval_placements if is_train else set()
            trial = Counter(kind_counts)
            scenarios = _pick_scenarios(set_rng, town, route, count, avoid, trial)
            if len(scenarios) < spec.scenarios[0]:
                continue
            kind_counts = trial
            seen.add(route.ids)
            set_starts.add(route.ids[0])
            if not is_train:
                eval_starts.add(route.ids[0])
                eval_placements.update((s.kind, s.key) for s in scenarios)
            route_id = f"{name.replace('-', '_')}_{len(files):02d}"
            path = folder / f"{route_id}.rou.xml"
            path.write_text(render_route_file(route_id, route, scenarios, seed))
            problems = validate_route_file(path, town, network)
            if problems:
                raise RuntimeError("; ".join(problems))
            files.append(path)
        if len(files) < spec.count and name in VALIDATION_SETS:  # a small network: fewer
            logger.warning("only %d of %d %s routes could be made", len(files), spec.count, name)
        elif len(files) < spec.count:
            raise RuntimeError(f"only {len(files)} of {spec.count} {name} routes could be made")
        logger.info("%s: %d routes in %s", name, len(files), folder)
        written[name] = files
    return written


def main(argv: list[str] | None = None) -> None:
    """Command line: ``python -m defix_sumo.authoring.route_sets --net NET --out DIR``."""
    parser = argparse.ArgumentParser(description=main.__doc__)
    parser.add_argument("--net", type=Path, default=REPO_ROOT / "networks" / "town05.net.xml")
    parser.add_argument("--out", type=Path, default=REPO_ROOT / "routes")
    parser.add_argument("--seed", type=int, default=0)
    args = parser.parse_args(argv)
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    generate_route_sets(args.net, args.out, args.seed)


if __name__ == "__main__":
    main()
