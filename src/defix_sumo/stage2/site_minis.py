"""Training minis of a mined failure's kind at other sites of the training routes.

A mined mini is one site: the policies of a kind mined at two junction crossings learn those
two. A site mini keeps the mined mini's failure, start offsets, success line, limit and actor
timing, and moves the actor to another spot where the authoring code's site finder
(:mod:`defix_sumo.sim.kind_sites`, the kind's ``find_sites``) says the kind fits, on a training
route (``train-fit``): that route's file with its own scenario actors replaced by the one
actor. Placements that an evaluation or validation set uses (``short``, ``long``, ``val``,
``val-long``) are never drawn, nor the source's own. A placement is the kind, its site's key
(junction or edge) and the actor's own edges: which crosswalk a walker takes, which arm a
runner comes from, which edge a car stands on. The key alone is too coarse on the bundled town:
the evaluation and validation sets hold 19 of its 21 unsignalised crosswalk junctions, and the
mined training minis themselves stand at such junctions.

Each site mini records what it was derived from (``defix.mini.variation_of``: the source file
and failure group) and where it was put (``defix.mini.variation``: route, site key and arc
length), and is read back by the scenario reader before it counts. Like the timing variations
(:mod:`defix_sumo.stage2.mini_variations`) they are for training only: held-out evaluation
stays on mined minis.
"""

from __future__ import annotations

import bisect
import math
import random
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field, replace
from pathlib import Path

from defix_sumo.sim.kind_sites import Route, Site, Town, make_route
from defix_sumo.sim.mini_scenario import MINI_PREFIX, MiniSpec, mini_spec
from defix_sumo.sim.network import NetworkMap, RouteGeometry
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
from defix_sumo.sim.scenario_xml import ScenarioError, write_scenario_file
from defix_sumo.stage2.mine import spec_through_stop_line
from defix_sumo.stage2.mini_variations import actor_of, derived_set, ego_of

HELD_OUT_SETS = ("short", "long", "val", "val-long")
"""Sets whose placements a site mini never takes: the reported sets and the loop's judges."""
SAME_POS_M = 0.5
"""Two actors depart at the same place when their ``departPos`` differ by less [m]."""
START_CLEARANCE_M = 10.0
"""A site must leave the farthest start at least this far from the route's beginning [m]."""
END_CLEARANCE_M = 20.0
"""The success line must lie this far before the route's end [m] (the route-set generator's
``MIN_BEFORE_END``)."""
SITE_ACTOR_ID = "{kind}_site"
"""Id of the moved actor in a site mini."""


Placement = tuple[str, str, str]
"""(kind, site key, the actor's edges): one place a scenario actor can be put."""


def placement_of(site: Site) -> Placement:
    """The placement a site's actor takes."""
    return site.kind, site.key, _edges(ET.fromstring(site.xml.replace("{id}", "x")))


def _params(elem: ET.Element) -> dict[str, str]:
    return {str(p.get("key")): str(p.get("value")) for p in elem.findall("param")}


def _edges(elem: ET.Element) -> str:
    child = elem.find("route") if elem.tag == "vehicle" else elem.find("walk")
    return "" if child is None else " ".join(str(child.get("edges", "")).split())


def same_placement(site_xml: str, actor: ET.Element) -> bool:
    """Whether ``actor`` stands where the site's element puts it (edges, depart, anchors).

    Timing params (trigger, speed, lead time) are not compared: a variation changes them.
    """
    elem = ET.fromstring(site_xml.replace("{id}", "x"))
    if elem.tag != actor.tag or _edges(elem) != _edges(actor):
        return False
    if abs(float(elem.get("departPos", 0)) - float(actor.get("departPos", 0))) >= SAME_POS_M:
        return False
    kind = SCENARIO_KINDS.get(_params(elem).get("defix.kind", ""))
    if kind is None or _params(actor).get("defix.kind") != kind.name:
        return False
    site_params, actor_params = _params(elem), _params(actor)
    return all(
        actor_params.get(f"defix.{name}") == site_params.get(f"defix.{name}") for name in kind.text
    )


def _ego(root: ET.Element, path: Path) -> ET.Element:
    ego = ego_of(root)
    if ego is None:
        raise ScenarioError(path, "<vehicle>", 'a <vehicle> with defix.role "ego"')
    return ego


def _site_of(actor: ET.Element, town: Town, route: Route) -> Site | None:
    """The finder's site ``actor`` stands at on ``route`` (``None``: no finder lists it)."""
    kind = SCENARIO_KINDS.get(_params(actor).get("defix.kind", ""))
    if kind is None:
        return None
    return next((s for s in kind.sites(town, route) if same_placement(s.xml, actor)), None)


def _route_of(town: Town, ego: ET.Element):  # noqa: ANN202 - a kind_sites.Route
    route = ego.find("route")
    ids = str(route.get("edges", "")).split() if route is not None else []
    return make_route([town.net.getEdge(e) for e in ids])


def episode_s(route: Route, site_s: float, geometry: RouteGeometry) -> float:
    """A finder's route distance [m] as the episode's arc length along the same route.

    The finders measure junctions as straight lines between lane ends; the episode (and so a
    mini's ``spot_progress_m``) follows the internal lanes. Both agree on where an edge's
    stretch begins: a site is the same metres past the start of the same edge in either.
    """
    i = max(0, bisect.bisect_right(route.starts, site_s) - 1)
    return geometry.edge_start_s[route.ids[i]] + (site_s - route.starts[i])


def placements(route_file: Path, town: Town) -> list[Placement]:
    """The placement of every scenario actor of ``route_file`` (one no finder lists: left out)."""
    root = ET.parse(route_file).getroot()
    route = _route_of(town, _ego(root, route_file))
    sites = [_site_of(a, town, route) for a in [*root.iter("vehicle"), *root.iter("person")]]
    return [placement_of(site) for site in sites if site is not None]


def held_out_placements(town: Town, sets: tuple[str, ...] = HELD_OUT_SETS) -> set[Placement]:
    """The placements of every actor of the given route sets."""
    from defix_sumo.resources import resolve_routes

    return {p for name in sets for path in resolve_routes(name)[1] for p in placements(path, town)}


@dataclass
class TrainingRoute:
    """A route site minis are drawn on, with what every draw on it needs, computed once."""

    path: Path
    route: Route
    geometry: RouteGeometry
    end_m: float
    """The farthest a success line may lie [m]: the scenario reader bounds it by the sum of
    the route's edges, the episode's arc length by the polyline; the shorter, less
    :data:`END_CLEARANCE_M`."""
    sites: dict[str, list[tuple[Site, Placement, float]]] = field(default_factory=dict)
    """Per kind: each site, its placement and its episode arc length [m] (filled on demand)."""

    @classmethod
    def read(cls, path: Path, town: Town, network: NetworkMap) -> TrainingRoute:
        """The route of a scenario file."""
        route = _route_of(town, _ego(ET.parse(path).getroot(), path))
        geometry = network.route_geometry(route.ids)
        end = min(geometry.length_m, network.route_length(route.ids)) - END_CLEARANCE_M
        return cls(path, route, geometry, end)

    def sites_of(self, kind: str, town: Town) -> list[tuple[Site, Placement, float]]:
        """The kind's sites here (computed at the first call for the kind)."""
        if kind not in self.sites:
            self.sites[kind] = [
                (site, placement_of(site), episode_s(self.route, site.s, self.geometry))
                for site in SCENARIO_KINDS[kind].sites(town, self.route)
            ]
        return self.sites[kind]


def candidate_sites(
    spec: MiniSpec,
    routes: list[TrainingRoute],
    town: Town,
    avoid: set[Placement],
    offset_m: float,
) -> list[tuple[Path, Site, float]]:
    """Sites of the mini's kind on ``routes`` where its start and success line both fit.

    Each with the episode arc length [m] of its spot (the site's plus ``offset_m``).
    """
    past = spec.pass_progress_m - spec.spot_progress_m
    out: dict[tuple[str, str, float], tuple[Path, Site, float]] = {}
    for view in routes:
        for site, placement, site_s in view.sites_of(spec.scenario_kind, town):
            spot = site_s + offset_m
            if placement in avoid:
                continue
            if spot - spec.start_max_m < START_CLEARANCE_M:
                continue
            if spot + past > view.end_m:
                continue
            out.setdefault((view.path.name, site.key, round(site.s, 1)), (view.path, site, spot))
    return [out[k] for k in sorted(out)]


def site_mini(
    source: Path,
    route_file: Path,
    site: Site,
    spot_m: float,
    out: Path,
    index: int,
    network: NetworkMap,
) -> Path:
    """Write the source mini's failure at ``site`` of ``route_file``; returns the path.

    ``spot_m``: the episode arc length of the failure spot there (:func:`candidate_sites`).
    The red light just past the success line, if any, is that route's
    (:func:`defix_sumo.stage2.mine.through_stop_line`).
    """
    src_root = ET.parse(source).getroot()
    src_ego = _ego(src_root, source)
    src_params = _params(src_ego)
    spec = MiniSpec.from_params(source, src_params)
    actor_src = actor_of(src_root, spec.actor)
    if actor_src is None:
        raise ScenarioError(source, f"{MINI_PREFIX}actor {spec.actor!r}", "an actor of this file")
    kind = SCENARIO_KINDS[spec.scenario_kind]
    actor_id = SITE_ACTOR_ID.format(kind=kind.name)
    actor = ET.fromstring(site.xml.replace("{id}", actor_id))
    timing = {f"defix.{n}" for n, p in kind.numeric.items() if p.timing}
    for key, value in _params(actor_src).items():
        if key in timing:
            found = next((p for p in actor.findall("param") if p.get("key") == key), None)
            if found is None:
                found = ET.SubElement(actor, "param", {"key": key})
            found.set("value", value)

    root = ET.parse(route_file).getroot()
    for el in list(root):
        if "defix.kind" in _params(el):
            root.remove(el)
    root.append(actor)
    ego = _ego(root, route_file)
    for p in list(ego.findall("param")):
        if p.get("key", "").startswith(MINI_PREFIX) or p.get("key") == "defix.route_id":
            ego.remove(p)
    spot = round(spot_m, 2)
    group = src_params.get(MINI_PREFIX + "group", "")
    moved = replace(
        spec,
        spot_progress_m=spot,
        pass_progress_m=round(spot + spec.pass_progress_m - spec.spot_progress_m, 2),
        actor=actor_id,
        spot_x=math.nan,
        spot_y=math.nan,
        source_log="",
        source_time_s=math.nan,
        group="",
        extra={
            **spec.extra,
            "variation_of": f"{source.name} ({group})" if group else source.name,
            "variation": f"site={route_file.name.split('.')[0]}:{site.key} s={site.s:.1f}m",
        },
    )
    moved = spec_through_stop_line(moved, load_scenario(route_file, network).ego, network)
    route_id = f"{source.stem.removesuffix('.rou')}_site{index}"
    ET.SubElement(ego, "param", {"key": "defix.route_id", "value": route_id})
    for key, value in moved.to_params().items():
        ET.SubElement(ego, "param", {"key": key, "value": value})
    path = out / f"{route_id}.rou.xml"
    comment = (
        f"site mini of {source.name} ({spec.failure} at {spec.actor}) moved to {site.key} of "
        f"{route_file.name} by defix_sumo.stage2.site_minis; edit freely (docs/scenarios.md)"
    )
    return write_scenario_file(path, root, comment)


def failure_site(
    source: Path, town: Town, network: NetworkMap
) -> tuple[MiniSpec, Site | None, float]:
    """A mined mini's spec, its failure actor's site, and the spot's offset from it [m].

    The offset is the spot's episode arc length less the site's (the spot is where the ego
    was at the failure, a few metres from the conflict point the finder gives); with no
    finder listing the actor, the site is ``None`` and the offset 0.

    Raises:
        ScenarioError: ``source`` is not a mini-scenario with a failure actor.
    """
    spec = mini_spec(load_scenario(source, network))
    if spec is None or not spec.actor:
        raise ScenarioError(source, f"{MINI_PREFIX}actor", "the failure actor of a mined mini")
    root = ET.parse(source).getroot()
    actor = actor_of(root, spec.actor)
    if actor is None:
        return spec, None, 0.0
    route = _route_of(town, _ego(root, source))
    site = _site_of(actor, town, route)
    if site is None:
        return spec, None, 0.0
    geometry = network.route_geometry(route.ids)
    return spec, site, spec.spot_progress_m - episode_s(route, site.s, geometry)


def site_minis(
    sources: list[Path],
    routes: list[Path],
    out: Path,
    per_mini: int,
    seed: int,
    network: NetworkMap,
    town: Town,
    avoid: set[Placement] | None = None,
) -> list[Path]:
    """``per_mini`` site minis of every mini in ``sources``, on ``routes``, written to ``out``.

    ``avoid``: placements never drawn (default: every actor of :data:`HELD_OUT_SETS`). The
    sources are copied beside them, so ``out`` is a training set of its own. One seeded
    ``random.Random`` draws every site: the same call writes the same files.

    Raises:
        ScenarioError: a source is not a mini with a failure actor, or a written file does not
            read back.
    """
    held = held_out_placements(town) if avoid is None else avoid
    views = [TrainingRoute.read(path, town, network) for path in routes]

    def at_other_sites(source: Path, rng: random.Random) -> list[Path]:
        spec, own, offset = failure_site(source, town, network)
        mine = set() if own is None else {placement_of(own)}
        sites = candidate_sites(spec, views, town, held | mine, offset)
        drawn = rng.sample(sites, min(per_mini, len(sites)))
        return [
            site_mini(source, f, site, spot, out, k, network)
            for k, (f, site, spot) in enumerate(drawn)
        ]

    return derived_set(sources, out, seed, network, at_other_sites)
