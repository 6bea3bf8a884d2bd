"""Where on a route each scenario kind can happen: the sumolib view of the town that authoring uses.

A kind's entry in :data:`~defix_sumo.sim.scenario_kinds.SCENARIO_KINDS` names one of the site
finders here (or its own): given a route, it lists every spot the kind fits, each with the
actor's element ready to write. The route-set generator (``authoring/route_sets.py``) draws from
those lists; nothing here runs during simulation.

The ego's lane on an edge is the rightmost driving lane with a connection to the next route
edge (the rightmost driving lane on the last edge); stuck vehicles and leading cars are placed in
that lane, so they really block the ego.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections import Counter
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import sumolib

EGO_DEPART_POS = 10.0  # [m] front bumper of the ego on its first edge
MIN_AFTER_DEPART = 40.0  # [m] no scenario closer than this to the ego's start
EDGE_MARGIN_START = 20.0  # [m] a blocker keeps this far from the junction it left
EDGE_MARGIN_END = 25.0  # [m] and this far from the next one, so passing it is possible
RUNNER_LEAD = 60.0  # [m] how far before the stop line a crossing-traffic actor departs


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
    net_file: Path | None = None
    """The network file it was read from."""


def fmt(value: float) -> str:
    """A distance as route files write it (0.1 m)."""
    return f"{value:.1f}"


def load_town(net_file: Path) -> Town:
    """Read the network and its unprioritised crossings (where jaywalkers may step out)."""
    net = sumolib.net.readNet(str(net_file))
    root = ET.parse(net_file).getroot()
    minor = {c.get("to") for c in root.iter("connection") if c.get("state") == "m"}
    town = Town(net, net_file=Path(net_file))
    for edge in root.iter("edge"):
        cid = edge.get("id", "")
        if edge.get("function") == "crossing" and cid in minor:
            node = cid[1:].rsplit("_c", 1)[0]
            crossed = frozenset(edge.get("crossingEdges", "").split())
            town.crossings.setdefault(node, []).append((cid, crossed))
    return town


def driving_lanes(edge: sumolib.net.edge.Edge) -> list[sumolib.net.lane.Lane]:
    """The lanes of ``edge`` a passenger car may use."""
    return [lane for lane in edge.getLanes() if lane.allows("passenger")]


def is_driving(edge: sumolib.net.edge.Edge) -> bool:
    """Whether ``edge`` has a lane a passenger car may use."""
    return bool(driving_lanes(edge))


def reverse_edge(edge: sumolib.net.edge.Edge) -> sumolib.net.edge.Edge | None:
    """The edge running the other way between the same two junctions, if any."""
    for other in edge.getToNode().getOutgoing():
        if other.getToNode() == edge.getFromNode():
            return other
    return None


def connections(edge: sumolib.net.edge.Edge, to: sumolib.net.edge.Edge) -> list:
    """The passenger-car connections from ``edge`` to ``to``."""
    return [c for c in edge.getOutgoing().get(to, []) if c.getFromLane().allows("passenger")]


def straight_out(edge: sumolib.net.edge.Edge) -> sumolib.net.edge.Edge | None:
    """The driving edge ``edge`` continues straight into (the first by id), if any."""
    for target, conns in sorted(edge.getOutgoing().items(), key=lambda kv: kv[0].getID()):
        if is_driving(target) and any(c.getDirection() == "s" for c in conns):
            return target
    return None


def ego_lane(edge: sumolib.net.edge.Edge, next_edge: sumolib.net.edge.Edge | None) -> int:
    """Lane index the ego drives on ``edge``: the rightmost one that continues the route."""
    if next_edge is not None:
        lanes = sorted(c.getFromLane().getIndex() for c in connections(edge, next_edge))
        if lanes:
            return lanes[0]
    return driving_lanes(edge)[0].getIndex()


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


# --- site finders ------------------------------------------------------------------------------


def actor_vehicle(
    aid: str, vtype: str, edges: list[str], pos: float, lane: int, params: dict[str, str]
) -> str:
    """A scenario actor's ``<vehicle>`` element (``{id}`` is filled in when the file is written)."""
    lines = [
        f'    <vehicle id="{aid}" type="{vtype}" depart="0" departPos="{fmt(pos)}"'
        f' departLane="{lane}">',
        f'        <route edges="{" ".join(edges)}"/>',
        *(f'        <param key="{k}" value="{v}"/>' for k, v in params.items()),
        "    </vehicle>",
    ]
    return "\n".join(lines)


def lane_sites(
    town: Town,
    route: Route,
    kind: str,
    vtype: str,
    *,
    span_edges: int = 1,
    params: dict[str, str] | None = None,
) -> list[Site]:
    """Mid-edge spots (every 15 m) in the ego's lane, for a kind that stands or drives in it.

    The actor's route covers ``span_edges`` edges of the ego's from its spot on (1: it stays on
    its edge, like a stuck car; more: a leading car that drives on ahead of the ego).
    """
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
            edges = list(route.ids[i : i + span_edges])
            xml = actor_vehicle(
                "{id}", vtype, edges, pos, lane, {"defix.kind": kind, **(params or {})}
            )
            sites.append(Site(kind, s, eid, xml))
            pos += 15.0
    return sites


def _passes(route: Route) -> Iterator[tuple[Any, Any, Any, set[str], float]]:
    """(incoming, outgoing, junction, directions, route distance) of each junction passed once."""
    passes = Counter(e.getToNode().getID() for e in route.edges[:-1])
    for i in range(len(route.edges) - 1):
        inc, out = route.edges[i], route.edges[i + 1]
        node = inc.getToNode()
        if passes[node.getID()] > 1:
            continue  # ``defix.junction`` would not say which pass is meant
        dirs = {c.getDirection() for c in connections(inc, out)}
        s = route.starts[i] + inc.getLane(route.lanes[i]).getLength()
        yield inc, out, node, dirs, s


def _through_junction(
    kind: str, vtype: str, node: Any, s: float, into: Any, out: Any, speed_mps: str
) -> Site:
    """An actor driving straight ``into`` → ``out`` through a junction the ego passes.

    The ego reaches ``node`` at route distance ``s``; the actor departs ``RUNNER_LEAD`` before
    its stop line.
    """
    lane = ego_lane(into, out)
    pos = max(0.0, into.getLane(lane).getLength() - RUNNER_LEAD)
    params = {"defix.kind": kind, "defix.junction": node.getID(), "defix.speed_mps": speed_mps}
    xml = actor_vehicle("{id}", vtype, [into.getID(), out.getID()], pos, lane, params)
    return Site(kind, s, node.getID(), xml)


def crossing_traffic_sites(
    town: Town, route: Route, kind: str, vtype: str, *, speed_mps: str = "12"
) -> list[Site]:
    """Signalised junctions the ego goes straight through, with traffic crossing from a side.

    The actor comes straight from one side and departs ``RUNNER_LEAD`` before its stop line.
    """
    sites = []
    for inc, out, node, dirs, s in _passes(route):
        if "s" not in dirs or node.getType() != "traffic_light":
            continue
        back_of_out = reverse_edge(out)
        for cross in sorted(node.getIncoming(), key=lambda e: e.getID()):
            if cross in (inc, back_of_out) or not is_driving(cross):
                continue
            cross_out = straight_out(cross)
            if cross_out is None or cross_out in (out, reverse_edge(inc)):
                continue
            sites.append(_through_junction(kind, vtype, node, s, cross, cross_out, speed_mps))
    return sites


def oncoming_sites(
    town: Town, route: Route, kind: str, vtype: str, *, speed_mps: str = "11"
) -> list[Site]:
    """Junctions where the ego turns left across a car coming straight the other way."""
    sites = []
    for inc, _out, node, dirs, s in _passes(route):
        ahead = straight_out(inc)
        oncoming_in = reverse_edge(ahead) if ahead is not None else None
        if "l" not in dirs or oncoming_in is None:
            continue
        onc_out = straight_out(oncoming_in)
        if onc_out is not None and onc_out == reverse_edge(inc):
            sites.append(_through_junction(kind, vtype, node, s, oncoming_in, onc_out, speed_mps))
    return sites


def crosswalk_sites(town: Town, route: Route, kind: str, vtype: str) -> list[Site]:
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
                other = reverse_edge(edge)
                if edge.getID() not in crossed or other is None or other.getID() not in crossed:
                    continue
                cross_pos = length if at_end else 0.0
                s = route.starts[i] + cross_pos
                # Sidewalk of the ego edge (right-hand side) → sidewalk of its reverse.
                from_pos = edge.getLane(0).getLength() - 2.0 if at_end else 2.0
                to_pos = 2.0 if at_end else other.getLane(0).getLength() - 2.0
                params = {
                    "defix.kind": kind,
                    "defix.cross_edge": edge.getID(),
                    "defix.cross_pos_m": fmt(cross_pos),
                }
                walk = f"{edge.getID()} {other.getID()}"
                xml = "\n".join(
                    [
                        f'    <person id="{{id}}" type="{vtype}" depart="0"'
                        f' departPos="{fmt(from_pos)}">',
                        f'        <walk edges="{walk}" arrivalPos="{fmt(to_pos)}"/>',
                        *(f'        <param key="{k}" value="{v}"/>' for k, v in params.items()),
                        "    </person>",
                    ]
                )
                weight = 3 if node.getID().startswith("mid_") else 1
                sites.extend([Site(kind, s, node.getID(), xml)] * weight)
    return sites
