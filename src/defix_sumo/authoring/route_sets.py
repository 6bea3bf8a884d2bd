"""Generate the ``train``, ``short`` and ``long`` route sets of the bundled town.

Each route is one scenario file in the format of ``docs/scenarios.md``: an ego with its route and
a few adversarial actors placed along it. Routes are chained shortest paths through random
via-edges (so they turn and cross the town without U-turns), and scenarios are drawn from the
sites the route actually offers: a signalised junction it goes straight through for a red-light
runner, a junction where it turns left for an oncoming car, a crosswalk over one of its edges
for a jaywalker, and so on. Everything is drawn from one seeded ``random.Random``, so the
committed files are reproducible; tests regenerate them and compare.

The ego's lane on an edge is the rightmost driving lane with a connection to the next route
edge (the rightmost driving lane on the last edge); stuck vehicles and leading cars are placed in
that lane, so they really block the ego.
"""

from __future__ import annotations

import argparse
import logging
import math
import random
import xml.etree.ElementTree as ET
from collections import Counter
from dataclasses import dataclass, field
from pathlib import Path

import sumolib

logger = logging.getLogger(__name__)

REPO_ROOT = Path(__file__).resolve().parents[3]
SET_NAMES = ("short", "long", "train")
"""Evaluation sets first: the train set is then drawn away from their starts and placements."""

EGO_DEPART_POS = 10.0  # [m] front bumper of the ego on its first edge
MIN_AFTER_DEPART = 40.0  # [m] no scenario closer than this to the ego's start
MIN_SPACING = 30.0  # [m] between the conflict points of two scenarios
MIN_BEFORE_END = 20.0  # [m] leave the ego some route after the last scenario
EDGE_MARGIN_START = 20.0  # [m] a blocker keeps this far from the junction it left
EDGE_MARGIN_END = 25.0  # [m] and this far from the next one, so passing it is possible
ARTERIAL_STUCK_SHARE = 0.35  # of stuck vehicles, where the route offers both kinds of road
RUNNER_LEAD = 60.0  # [m] how far before the stop line a crossing-traffic actor departs

OBSTACLE_PARAMS = {"defix.length_m": "2.0", "defix.width_m": "1.5"}  # [m], as obstacle_box

VTYPES = (
    '<vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0"/>',
    '<vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0"/>',
    '<vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0"'
    ' jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89"/>',
    '<vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0"/>',
    '<vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50"/>',
)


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

KIND_WEIGHTS = {
    "stuck_vehicle": 3.0,
    "static_obstacle": 1.0,
    "red_light_runner": 2.0,
    "jaywalker": 1.5,
    "leading_brake": 1.0,
    "oncoming_left_turn": 1.0,
}
"""Stuck vehicles dominate: they are the failures DeFIX's RL agents are trained to fix."""


@dataclass(frozen=True)
class Site:
    """One place on a route where a scenario of ``kind`` can happen."""

    kind: str
    s: float
    """Route distance of the conflict point [m]."""
    key: str
    """Edge or junction id, used to keep train placements away from evaluation ones."""
    xml: str


@dataclass
class Route:
    """An ego route with the lane it drives on each edge and where each edge starts."""

    edges: list[sumolib.net.edge.Edge]
    lanes: list[int]
    starts: list[float]
    """Route distance [m] at which each edge's ego lane begins (junction gaps included)."""
    length: float
    """Driving distance [m] from the ego's start to the end of the last edge."""

    @property
    def ids(self) -> tuple[str, ...]:
        """Edge ids in order."""
        return tuple(e.getID() for e in self.edges)


@dataclass
class Town:
    """The network plus the pedestrian crossings sumolib does not expose."""

    net: sumolib.net.Net
    crossings: dict[str, list[tuple[str, frozenset[str]]]] = field(default_factory=dict)
    """Node id → (crossing id, the edges it crosses) for every unprioritised crossing."""


def _fmt(value: float) -> str:
    return f"{value:.1f}"


def load_town(net_file: Path) -> Town:
    """Read the network and its unprioritised crossings (where jaywalkers may step out)."""
    net = sumolib.net.readNet(str(net_file))
    root = ET.parse(net_file).getroot()
    minor = {c.get("to") for c in root.iter("connection") if c.get("state") == "m"}
    town = Town(net)
    for edge in root.iter("edge"):
        cid = edge.get("id", "")
        if edge.get("function") == "crossing" and cid in minor:
            node = cid[1:].rsplit("_c", 1)[0]
            crossed = frozenset(edge.get("crossingEdges", "").split())
            town.crossings.setdefault(node, []).append((cid, crossed))
    return town


def _driving_lanes(edge: sumolib.net.edge.Edge) -> list[sumolib.net.lane.Lane]:
    return [lane for lane in edge.getLanes() if lane.allows("passenger")]


def _is_driving(edge: sumolib.net.edge.Edge) -> bool:
    return bool(_driving_lanes(edge))


def _reverse(edge: sumolib.net.edge.Edge) -> sumolib.net.edge.Edge | None:
    for other in edge.getToNode().getOutgoing():
        if other.getToNode() == edge.getFromNode():
            return other
    return None


def _connections(edge: sumolib.net.edge.Edge, to: sumolib.net.edge.Edge) -> list:
    return [c for c in edge.getOutgoing().get(to, []) if c.getFromLane().allows("passenger")]


def _straight_out(edge: sumolib.net.edge.Edge) -> sumolib.net.edge.Edge | None:
    for target, conns in sorted(edge.getOutgoing().items(), key=lambda kv: kv[0].getID()):
        if _is_driving(target) and any(c.getDirection() == "s" for c in conns):
            return target
    return None


def ego_lane(edge: sumolib.net.edge.Edge, next_edge: sumolib.net.edge.Edge | None) -> int:
    """Lane index the ego drives on ``edge``: the rightmost one that continues the route."""
    if next_edge is not None:
        lanes = sorted(c.getFromLane().getIndex() for c in _connections(edge, next_edge))
        if lanes:
            return lanes[0]
    return _driving_lanes(edge)[0].getIndex()


def make_route(edges: list[sumolib.net.edge.Edge]) -> Route:
    """Attach ego lanes and route distances to a connected edge sequence."""
    lanes = [ego_lane(e, n) for e, n in zip(edges, [*edges[1:], None], strict=True)]
    starts, s = [], -EGO_DEPART_POS
    for i, edge in enumerate(edges):
        starts.append(s)
        lane = edge.getLane(lanes[i])
        s += lane.getLength()
        if i + 1 < len(edges):
            nxt = edges[i + 1].getLane(lanes[i + 1]).getShape()[0]
            s += math.dist(lane.getShape()[-1], nxt)  # junction, straight-line
    return Route(list(edges), lanes, starts, s)


def _chain_route(
    net: sumolib.net.Net, rng: random.Random, start: sumolib.net.edge.Edge, spec: SetSpec
) -> Route | None:
    """Chain shortest paths from ``start`` through random via-edges until long enough."""
    lo, hi = spec.length_m
    target = rng.uniform(lo + 20.0, hi - 30.0)
    candidates = sorted((e for e in net.getEdges() if _is_driving(e)), key=lambda e: e.getID())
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


# --- scenario sites ----------------------------------------------------------------------------


def _actor_vehicle(
    aid: str, vtype: str, edges: list[str], pos: float, lane: int, params: dict[str, str]
) -> str:
    lines = [
        f'    <vehicle id="{aid}" type="{vtype}" depart="0" departPos="{_fmt(pos)}"'
        f' departLane="{lane}">',
        f'        <route edges="{" ".join(edges)}"/>',
        *(f'        <param key="{k}" value="{v}"/>' for k, v in params.items()),
        "    </vehicle>",
    ]
    return "\n".join(lines)


def _blocker_sites(route: Route) -> list[Site]:
    """List mid-edge spots (every 15 m) for stuck vehicles, static obstacles and leading cars."""
    sites = []
    for i, edge in enumerate(route.edges):
        lane = route.lanes[i]
        length = edge.getLane(lane).getLength()
        lo = max(EDGE_MARGIN_START, (EGO_DEPART_POS + MIN_AFTER_DEPART) if i == 0 else 0.0)
        hi = length - EDGE_MARGIN_END
        pos = lo
        while pos <= hi:
            s = route.starts[i] + pos
            eid = edge.getID()
            later = list(route.ids[i : i + 4])
            for kind, vtype, edges, extra in (
                ("stuck_vehicle", "adversary_car", [eid], {}),
                ("static_obstacle", "obstacle_box", [eid], OBSTACLE_PARAMS),
                ("leading_brake", "adversary_car", later, {}),
            ):
                params = {"defix.kind": kind, **extra}
                xml = _actor_vehicle("{id}", vtype, edges, pos, lane, params)
                sites.append(Site(kind, s, eid, xml))
            pos += 15.0
    return sites


def _junction_sites(town: Town, route: Route) -> list[Site]:
    """Find red-light-runner and oncoming-car sites at junctions the ego passes once.

    A runner needs a signal the ego goes straight through, crossing traffic coming straight
    from one side; an oncoming car needs a junction where the ego turns left across it.
    """
    sites = []
    passes = Counter(e.getToNode().getID() for e in route.edges[:-1])
    for i in range(len(route.edges) - 1):
        inc, out = route.edges[i], route.edges[i + 1]
        node = inc.getToNode()
        if passes[node.getID()] > 1:
            continue  # ``defix.junction`` would not say which pass is meant
        dirs = {c.getDirection() for c in _connections(inc, out)}
        s = route.starts[i] + inc.getLane(route.lanes[i]).getLength()
        ahead = _straight_out(inc)
        oncoming_in = _reverse(ahead) if ahead is not None else None
        if "s" in dirs and node.getType() == "traffic_light":
            back_of_out = _reverse(out)
            for cross in sorted(node.getIncoming(), key=lambda e: e.getID()):
                if cross in (inc, back_of_out) or not _is_driving(cross):
                    continue
                cross_out = _straight_out(cross)
                if cross_out is None or cross_out in (out, _reverse(inc)):
                    continue
                lane = ego_lane(cross, cross_out)
                pos = max(0.0, cross.getLane(lane).getLength() - RUNNER_LEAD)
                params = {
                    "defix.kind": "red_light_runner",
                    "defix.junction": node.getID(),
                    "defix.speed_mps": "12",
                }
                edges = [cross.getID(), cross_out.getID()]
                xml = _actor_vehicle("{id}", "runner_car", edges, pos, lane, params)
                sites.append(Site("red_light_runner", s, node.getID(), xml))
        if "l" in dirs and oncoming_in is not None:
            onc_out = _straight_out(oncoming_in)
            if onc_out is not None and onc_out == _reverse(inc):
                lane = ego_lane(oncoming_in, onc_out)
                pos = max(0.0, oncoming_in.getLane(lane).getLength() - RUNNER_LEAD)
                params = {
                    "defix.kind": "oncoming_left_turn",
                    "defix.junction": node.getID(),
                    "defix.speed_mps": "11",
                }
                edges = [oncoming_in.getID(), onc_out.getID()]
                xml = _actor_vehicle("{id}", "adversary_car", edges, pos, lane, params)
                sites.append(Site("oncoming_left_turn", s, node.getID(), xml))
    return sites


def _jaywalker_sites(town: Town, route: Route) -> list[Site]:
    """Find unprioritised crosswalks over an ego edge, at either end; mid-block ones weigh more.

    Signalised crosswalks are skipped: a pedestrian ignoring vehicles still waits for green.
    """
    sites = []
    for i, edge in enumerate(route.edges):
        length = edge.getLane(route.lanes[i]).getLength()
        for at_end, node in ((True, edge.getToNode()), (False, edge.getFromNode())):
            if node.getType() == "traffic_light":
                continue  # a signalised crosswalk holds even a reckless walker at red
            for _cid, crossed in town.crossings.get(node.getID(), []):
                other = _reverse(edge)
                if edge.getID() not in crossed or other is None or other.getID() not in crossed:
                    continue
                cross_pos = length if at_end else 0.0
                s = route.starts[i] + cross_pos
                # Sidewalk of the ego edge (right-hand side) → sidewalk of its reverse.
                from_pos = edge.getLane(0).getLength() - 2.0 if at_end else 2.0
                to_pos = 2.0 if at_end else other.getLane(0).getLength() - 2.0
                params = {
                    "defix.kind": "jaywalker",
                    "defix.cross_edge": edge.getID(),
                    "defix.cross_pos_m": _fmt(cross_pos),
                }
                walk = f"{edge.getID()} {other.getID()}"
                xml = "\n".join(
                    [
                        f'    <person id="{{id}}" type="jaywalker_ped" depart="0"'
                        f' departPos="{_fmt(from_pos)}">',
                        f'        <walk edges="{walk}" arrivalPos="{_fmt(to_pos)}"/>',
                        *(f'        <param key="{k}" value="{v}"/>' for k, v in params.items()),
                        "    </person>",
                    ]
                )
                weight = 3 if node.getID().startswith("mid_") else 1
                sites.extend([Site("jaywalker", s, node.getID(), xml)] * weight)
    return sites


def _kind_weights(so_far: Counter[str]) -> dict[str, float]:
    """Kind weights nudged towards the ``KIND_WEIGHTS`` mix, given the set's counts so far.

    Junction kinds need sites that short routes often lack; without the nudge a set of short
    routes would hold almost no red-light runners.
    """
    total = sum(so_far.values()) + 1
    norm = sum(KIND_WEIGHTS.values())
    return {
        kind: base * (3.0 if so_far[kind] < base / norm * total else 0.5)
        for kind, base in KIND_WEIGHTS.items()
    }


def _lane_mix(rng: random.Random, town: Town, sites: list[Site]) -> list[Site]:
    """Narrow stuck-vehicle sites to arterials (2 lanes) or streets (1 lane each way).

    Streets are preferred, since passing there needs the opposite lane, but a share of the
    blockers go on arterials where a plain lane change fixes the failure.
    """
    wide = [s for s in sites if len(_driving_lanes(town.net.getEdge(s.key))) > 1]
    narrow = [s for s in sites if s not in wide]
    if wide and (not narrow or rng.random() < ARTERIAL_STUCK_SHARE):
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
        for site in (
            _blocker_sites(route) + _junction_sites(town, route) + _jaywalker_sites(town, route)
        )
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
        if kind == "stuck_vehicle":
            free = _lane_mix(rng, town, free)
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
        "<routes>",
        *(f"    {v}" for v in VTYPES),
        f'    <vehicle id="ego" type="ego_car" depart="0" departPos="{_fmt(EGO_DEPART_POS)}"'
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


def validate_route_file(path: Path, town: Town) -> list[str]:
    """Check a scenario file against the network; return the problems found (empty: fine).

    Checks what the scenario loader cannot know without the geometry: every edge exists, the
    ego's route is connected, lanes and positions fit their edges, and each actor sits where its
    kind needs it (on the ego's route, or crossing it at a junction the ego passes).
    """
    net = town.net
    errors: list[str] = []
    root = ET.parse(path).getroot()
    egos = [v for v in root.iter("vehicle") if _param(v, "defix.role") == "ego"]
    if len(egos) != 1:
        return [f"{path.name}: expected one ego, found {len(egos)}"]
    ego_ids = _edges_of(egos[0], "route")
    if not ego_ids:
        return [f"{path.name}: the ego has no <route edges=...>"]
    for eid in ego_ids:
        if not net.hasEdge(eid):
            errors.append(f"{path.name}: unknown ego edge {eid}")
    if errors:
        return errors
    ego_edges = [net.getEdge(e) for e in ego_ids]
    for a, b in zip(ego_edges, ego_edges[1:], strict=False):
        if not _connections(a, b):
            errors.append(f"{path.name}: ego route not connected at {a.getID()} -> {b.getID()}")
    if int(egos[0].get("departLane", "-1")) != ego_lane(ego_edges[0], _next(ego_edges, 0)):
        errors.append(f"{path.name}: ego departLane is not the lane that continues its route")
    ego_nodes = {e.getToNode().getID() for e in ego_edges[:-1]}
    for actor in [*root.iter("vehicle"), *root.iter("person")]:
        kind = _param(actor, "defix.kind")
        if kind is None:
            continue
        aid = actor.get("id")
        ids = _edges_of(actor, "route" if actor.tag == "vehicle" else "walk")
        if not all(net.hasEdge(e) for e in ids):
            errors.append(f"{path.name}: {aid} uses an unknown edge")
            continue
        edges = [net.getEdge(e) for e in ids]
        if actor.tag == "vehicle":
            for a, b in zip(edges, edges[1:], strict=False):
                if not _connections(a, b):
                    errors.append(f"{path.name}: {aid} route not connected at {a.getID()}")
            lane = int(actor.get("departLane", "1"))
            if lane not in [la.getIndex() for la in _driving_lanes(edges[0])]:
                errors.append(f"{path.name}: {aid} departLane {lane} is not a driving lane")
            if not 0.0 <= float(actor.get("departPos", "0")) <= edges[0].getLength():
                errors.append(f"{path.name}: {aid} departPos off its edge")
        if kind in ("stuck_vehicle", "static_obstacle", "leading_brake"):
            if ids[0] not in ego_ids:
                errors.append(f"{path.name}: {aid} is not on the ego route")
            elif int(actor.get("departLane", "-1")) != ego_lane(
                edges[0], _next(ego_edges, ego_ids.index(ids[0]))
            ):
                errors.append(f"{path.name}: {aid} is not in the ego's lane")
        elif kind in ("red_light_runner", "oncoming_left_turn"):
            junction = _param(actor, "defix.junction")
            if junction not in ego_nodes or edges[0].getToNode().getID() != junction:
                errors.append(f"{path.name}: {aid} does not pass junction {junction} of the ego")
            elif kind == "red_light_runner" and net.getNode(junction).getType() != "traffic_light":
                errors.append(f"{path.name}: {aid} junction {junction} is not signalised")
        elif kind == "jaywalker":
            cross = _param(actor, "defix.cross_edge")
            if cross not in ego_ids or cross not in ids:
                errors.append(f"{path.name}: {aid} does not cross an ego edge")
    return errors


def _edges_of(elem: ET.Element, child: str) -> list[str]:
    found = elem.find(child)
    return [] if found is None else found.get("edges", "").split()


def _param(elem: ET.Element, key: str) -> str | None:
    for p in elem.iter("param"):
        if p.get("key") == key:
            return p.get("value")
    return None


def _next(edges: list, i: int) -> sumolib.net.edge.Edge | None:
    return edges[i + 1] if i + 1 < len(edges) else None


# --- the sets ----------------------------------------------------------------------------------


def generate_route_sets(net_file: Path, out_dir: Path, seed: int = 0) -> dict[str, list[Path]]:
    """Write ``out_dir/{short,long,train}/*.rou.xml`` and return the files per set.

    Evaluation sets come first; train routes then start elsewhere where possible, never repeat
    an evaluation edge sequence, and prefer scenario placements (kind at edge or junction) that
    evaluation does not use. Stale ``*.rou.xml`` files in the set folders are removed.

    Raises:
        RuntimeError: a set could not be filled, or a written file fails validation.
    """
    town = load_town(Path(net_file))
    net = town.net
    rng = random.Random(seed)
    starts = sorted(
        (e for e in net.getEdges() if _is_driving(e) and e.getLength() > EGO_DEPART_POS + 60.0),
        key=lambda e: e.getID(),
    )
    seen: set[tuple[str, ...]] = set()
    eval_starts: set[str] = set()
    eval_placements: set[tuple[str, str]] = set()
    written: dict[str, list[Path]] = {}
    for name in SET_NAMES:
        spec = SET_SPECS[name]
        folder = Path(out_dir) / name
        folder.mkdir(parents=True, exist_ok=True)
        for stale in folder.glob("*.rou.xml"):
            stale.unlink()
        is_train = name == "train"
        pool = [e for e in starts if not (is_train and e.getID() in eval_starts)] or starts
        files: list[Path] = []
        set_starts: set[str] = set()
        kind_counts: Counter[str] = Counter()
        for _attempt in range(spec.count * 200):
            if len(files) == spec.count:
                break
            start = rng.choice([e for e in pool if e.getID() not in set_starts] or pool)
            route = _chain_route(net, rng, start, spec)
            if route is None or route.ids in seen:
                continue
            if spec.m_per_scenario:
                want = round(route.length / spec.m_per_scenario)
                count = min(max(want, spec.scenarios[0]), spec.scenarios[1])
            else:
                count = rng.randint(*spec.scenarios)
            avoid = eval_placements if is_train else set()
            trial = Counter(kind_counts)
            scenarios = _pick_scenarios(rng, town, route, count, avoid, trial)
            if len(scenarios) < spec.scenarios[0]:
                continue
            kind_counts = trial
            seen.add(route.ids)
            set_starts.add(route.ids[0])
            if not is_train:
                eval_starts.add(route.ids[0])
                eval_placements.update((s.kind, s.key) for s in scenarios)
            route_id = f"{name}_{len(files):02d}"
            path = folder / f"{route_id}.rou.xml"
            path.write_text(render_route_file(route_id, route, scenarios, seed))
            problems = validate_route_file(path, town)
            if problems:
                raise RuntimeError("; ".join(problems))
            files.append(path)
        if len(files) < spec.count:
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
