"""Read and validate scenario files: ordinary SUMO route XML with ``defix.*`` params.

The reader is strict on purpose: a scenario is a test case, and a silently ignored typo would make
a failed evaluation look like a fixed one. Every error names the file, the element (tag, id and
line) and what was expected. The format is documented in ``docs/scenarios.md``.
"""

from __future__ import annotations

import logging
import math
from dataclasses import replace
from pathlib import Path
from typing import TYPE_CHECKING

from defix_sumo.sim import surroundings_file
from defix_sumo.sim.mini_scenario import MiniSpec, check_against_route
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS, ScenarioKind
from defix_sumo.sim.scenario_model import ActorSpec, EgoSpec, Scenario
from defix_sumo.sim.scenario_xml import ScenarioError, XmlNode, parse_xml
from defix_sumo.sim.surroundings_file import SURROUNDING_ROLE

if TYPE_CHECKING:
    from defix_sumo.sim.network import NetworkMap


logger = logging.getLogger(__name__)


SUMO_DEFAULT_TYPES = frozenset(
    (
        "DEFAULT_VEHTYPE",
        "DEFAULT_PEDTYPE",
        "DEFAULT_BIKETYPE",
        "DEFAULT_CONTAINERTYPE",
        "DEFAULT_TAXITYPE",
        "DEFAULT_RAILTYPE",
    )
)
"""vType ids SUMO defines itself; ``type=`` may name them without a <vType> in the file."""


def _float_attr(path: Path, node: XmlNode, name: str, default: float) -> float:
    raw = node.attrib.get(name)
    if raw is None or raw in ("", "base", "free", "random", "last", "first"):
        return default
    try:
        value = float(raw)
    except ValueError as exc:
        raise ScenarioError(
            path, node.describe(), f"attribute {name}: a number, got {raw!r}"
        ) from exc
    if not math.isfinite(value):
        raise ScenarioError(
            path, node.describe(), f"attribute {name}: a finite number, got {raw!r}"
        )
    return value


EGO_LENGTH_RANGE_M = (2.5, 7.5)
"""Accepted ego lengths [m]: a city car to a large van. The world places the ego by its centre
from SUMO's front-bumper position, the raster and the box tests scale with it, and an ego as long
as a block reaches the goal of a looping route at step 0: outside this range a scenario is
refused rather than scored."""
EGO_WIDTH_RANGE_M = (1.4, 2.6)
"""Accepted ego widths [m] (one lane is 3.2-3.5 m wide in the town)."""


def _ego_size(
    path: Path,
    vtype: str,
    attrs: dict[str, str],
    name: str,
    default: float,
    bounds: tuple[float, float],
) -> float:
    """The ego vType's length or width, within the accepted range [m]."""
    value = _size_attr(path, vtype, attrs, name, default)
    lo, hi = bounds
    if not lo <= value <= hi:
        raise ScenarioError(
            path,
            f'<vType id="{vtype}"> (the ego\'s type)',
            f"attribute {name}: an ego {name} within [{lo}, {hi}] m, got {value:g}",
        )
    return value


def _size_attr(path: Path, vtype: str, attrs: dict[str, str], name: str, default: float) -> float:
    """A vType's length or width: a finite positive number [m]."""
    raw = attrs.get(name)
    if raw is None:
        return default
    try:
        value = float(raw)
    except ValueError:
        value = math.nan
    if not math.isfinite(value) or value <= 0:
        raise ScenarioError(
            path, f'<vType id="{vtype}">', f"attribute {name}: a positive length in m, got {raw!r}"
        )
    return value


def _lane_attr(path: Path, node: XmlNode) -> int | None:
    raw = node.attrib.get("departLane")
    if raw is None or not raw.lstrip("-").isdigit():
        return None
    return int(raw)


def _route_edges(
    path: Path, node: XmlNode, named_routes: dict[str, tuple[str, ...]]
) -> tuple[str, ...]:
    if "route" in node.attrib:
        rid = node.attrib["route"]
        if rid not in named_routes:
            raise ScenarioError(
                path, node.describe(), f'route="{rid}" to name a <route> defined earlier'
            )
        return named_routes[rid]
    for child in node.children:
        if child.tag == "route":
            edges = tuple(child.attrib.get("edges", "").split())
            if edges:
                return edges
    for child in node.children:
        if child.tag == "walk":
            edges = tuple(child.attrib.get("edges", "").split())
            if edges:
                return edges
    what = (
        "a <walk edges=...>" if node.tag == "person" else 'a <route edges="..."/> child or route='
    )
    raise ScenarioError(path, node.describe(), f"{what} with at least one edge")


PLACED_ATTRIBUTES = frozenset(("id", "type", "depart", "departPos", "departLane", "route"))
"""What the format reads of the ego's and a scenario actor's element; SUMO never sees the rest
(the ego is placed by the episode, an actor by its director), so any other attribute is
reported as not honoured rather than silently dropped."""

ACTOR_LENGTH_RANGE_M = (0.5, 20.0)
ACTOR_WIDTH_RANGE_M = (0.5, 3.5)
"""Plausible footprints of a scenario vehicle [m]: a 9 m wide "car" spans three lanes and would
block any road, which no scenario kind means."""


def _unhonoured(path: Path, node: XmlNode, who: str) -> list[str]:
    """Warnings for the attributes of the ego's or an actor's element the format ignores."""
    notes = [
        f"{path}: {node.describe()}: attribute {name}={value!r} is not honoured ({who} is "
        "placed by the format, docs/scenarios.md)"
        for name, value in node.attrib.items()
        if name not in PLACED_ATTRIBUTES
    ]
    depart = node.attrib.get("depart", "0")
    try:
        at_start = float(depart) == 0.0
    except ValueError:
        at_start = False
    if not at_start:
        when = "at t = 0" if who == "the ego" else "by its trigger (defix.trigger_m)"
        notes.append(
            f"{path}: {node.describe()}: depart={depart!r} is not honoured ({who} starts {when})"
        )
    return notes


def _check_actor_size(path: Path, actor: ActorSpec, vtypes: dict[str, dict[str, str]]) -> None:
    attrs = vtypes.get(actor.vtype, {})
    for name, (lo, hi) in (("length", ACTOR_LENGTH_RANGE_M), ("width", ACTOR_WIDTH_RANGE_M)):
        if name not in attrs:
            continue
        value = _size_attr(path, actor.vtype, attrs, name, 0.0)
        if not lo <= value <= hi:
            raise ScenarioError(
                path,
                f'<vType id="{actor.vtype}"> (used by actor {actor.actor_id!r})',
                f"attribute {name} within [{lo}, {hi}] m for a scenario vehicle, got {value:g}",
            )


def _parse_actor(
    path: Path, node: XmlNode, kind: str, named_routes: dict[str, tuple[str, ...]]
) -> ActorSpec:
    spec = SCENARIO_KINDS.get(kind)
    if spec is None:
        raise ScenarioError(
            path,
            node.describe(),
            f"defix.kind one of {sorted(SCENARIO_KINDS)}, got {kind!r}",
        )
    if node.tag != spec.tag:
        raise ScenarioError(path, node.describe(), f"a <{spec.tag}> element for kind {kind!r}")
    params = node.params()
    numeric: dict[str, float] = {}
    for name, pspec in spec.numeric.items():
        raw = params.get(f"defix.{name}")
        if raw is None:
            if pspec.default is None:
                raise ScenarioError(path, node.describe(), f'a <param key="defix.{name}"> (number)')
            numeric[name] = pspec.default
            continue
        try:
            value = float(raw)
        except ValueError as exc:
            raise ScenarioError(
                path, node.describe(), f"param defix.{name}: a number, got {raw!r}"
            ) from exc
        if not math.isfinite(value) or value < pspec.minimum:
            raise ScenarioError(
                path,
                node.describe(),
                f"param defix.{name}: a finite number >= {pspec.minimum}, got {raw!r}",
            )
        numeric[name] = value
    text: dict[str, str] = {}
    for name in spec.text:
        raw = params.get(f"defix.{name}", "").strip()
        if not raw:
            raise ScenarioError(path, node.describe(), f'a <param key="defix.{name}"> (an id)')
        text[name] = raw
    known = {f"defix.{n}" for n in (*spec.numeric, *spec.text)} | {"defix.kind"}
    unknown = sorted(k for k in params if k.startswith("defix.") and k not in known)
    if unknown:
        raise ScenarioError(
            path, node.describe(), f"params of kind {kind!r} among {sorted(known)}, got {unknown}"
        )
    actor_id = node.attrib.get("id", "")
    if not actor_id:
        raise ScenarioError(path, node.describe(), "an id attribute")
    return ActorSpec(
        actor_id=actor_id,
        kind=kind,
        tag=node.tag,
        edges=_route_edges(path, node, named_routes),
        depart_pos_m=_float_attr(path, node, "departPos", 0.0),
        depart_lane=_lane_attr(path, node),
        vtype=node.attrib.get("type", ""),
        numeric=numeric,
        text=text,
        line=node.line,
    )


def load_scenario(path: Path | str, network: NetworkMap | None = None) -> Scenario:
    """Read a scenario file; with ``network``, also check edges, connectivity and ids.

    Raises:
        ScenarioError: on any malformed or inconsistent element.
    """
    path = Path(path)
    root = parse_xml(path)
    if root.tag != "routes":
        raise ScenarioError(path, root.describe(), "a <routes> root element")
    named_routes: dict[str, tuple[str, ...]] = {}
    vtypes: dict[str, dict[str, str]] = {}
    vtype_xml: list[str] = []
    traffic_xml: list[str] = []
    ego_nodes: list[XmlNode] = []
    actors: list[ActorSpec] = []
    actor_nodes: list[XmlNode] = []
    seen_ids: set[str] = set()
    typed_nodes: list[XmlNode] = []
    surrounding_nodes: list[XmlNode] = []
    top_params: dict[str, str] = {}
    for node in root.children:
        if node.tag == "vType":
            vtypes[node.attrib.get("id", "")] = dict(node.attrib)
            vtype_xml.append(node.to_xml())
            continue
        if node.tag == "route":
            rid = node.attrib.get("id", "")
            edges = tuple(node.attrib.get("edges", "").split())
            if not rid or not edges:
                raise ScenarioError(
                    path, node.describe(), 'a <route> with id and non-empty edges=""'
                )
            named_routes[rid] = edges
            traffic_xml.append(node.to_xml())
            continue
        if node.tag not in ("vehicle", "person", "flow", "trip", "personFlow"):
            if node.tag == "param":
                top_params[node.attrib.get("key", "")] = node.attrib.get("value", "")
                continue
            raise ScenarioError(
                path,
                node.describe(),
                "one of <vType>, <route>, <vehicle>, <person>, <flow>, <trip>",
            )
        ident = node.attrib.get("id", "")
        if ident in seen_ids:
            raise ScenarioError(path, node.describe(), f"a unique id, {ident!r} is used twice")
        seen_ids.add(ident)
        params = node.params()
        if params.get("defix.role") == "ego":
            ego_nodes.append(node)
        elif params.get("defix.role") == SURROUNDING_ROLE:
            surrounding_nodes.append(node)
            typed_nodes.append(node)
            continue
        elif "defix.kind" in params:
            actors.append(_parse_actor(path, node, params["defix.kind"], named_routes))
            actor_nodes.append(node)
        else:
            traffic_xml.append(node.to_xml())
        if "defix.kind" not in params:
            typed_nodes.append(node)  # the ego and plain traffic; actors are checked below
    if len(ego_nodes) != 1:
        where = ", ".join(n.describe() for n in ego_nodes) or "none found"
        raise ScenarioError(
            path,
            root.describe(),
            f'exactly one <vehicle> with <param key="defix.role" value="ego"/> ({where})',
        )
    for node in typed_nodes:
        vtype = node.attrib.get("type", "")
        if vtype and vtype not in vtypes and vtype not in SUMO_DEFAULT_TYPES:
            expected = f'type="{vtype}" to name a <vType> of this file'
            raise ScenarioError(path, node.describe(), expected)
    ego_node = ego_nodes[0]
    if ego_node.tag != "vehicle":
        raise ScenarioError(path, ego_node.describe(), "the ego to be a <vehicle>")
    ego_type = ego_node.attrib.get("type", "")
    type_attrs = vtypes.get(ego_type, {})
    ego = EgoSpec(
        edges=_route_edges(path, ego_node, named_routes),
        depart_pos_m=_float_attr(path, ego_node, "departPos", 0.0),
        depart_lane=_lane_attr(path, ego_node),
        vtype=ego_type,
        length_m=_ego_size(path, ego_type, type_attrs, "length", 4.6, EGO_LENGTH_RANGE_M),
        width_m=_ego_size(path, ego_type, type_attrs, "width", 1.9, EGO_WIDTH_RANGE_M),
    )
    for actor in actors:
        if actor.vtype and actor.vtype not in vtypes and actor.vtype not in SUMO_DEFAULT_TYPES:
            raise ScenarioError(
                path,
                f'<{actor.tag} id="{actor.actor_id}"> (line {actor.line})',
                f'type="{actor.vtype}" to name a <vType> of this file',
            )
        if actor.tag == "vehicle":
            _check_actor_size(path, actor, vtypes)
    notes = _unhonoured(path, ego_node, "the ego")
    for node in actor_nodes:
        notes.extend(_unhonoured(path, node, "a scenario actor"))
    for message in notes:
        logger.warning("%s", message)
    ego_params = ego_node.params()
    scenario = Scenario(
        path=path,
        route_id=ego_params.get("defix.route_id", path.name.split(".")[0]),
        description=ego_params.get("defix.description", ""),
        ego=ego,
        actors=tuple(actors),
        vtypes=vtypes,
        vtype_xml=tuple(vtype_xml),
        traffic_xml=tuple(traffic_xml),
        ego_params=dict(ego_params),
        surroundings=surroundings_file.from_nodes(path, surrounding_nodes, top_params),
        warnings=tuple(notes),
    )
    if network is not None:
        validate_against_network(scenario, network, ego_node)
        if any(k.startswith("defix.mini.") for k in ego_params):
            spec = MiniSpec.from_params(path, ego_params)
            check_against_route(spec, scenario, network.route_length(scenario.ego.edges))
        if scenario.surroundings is not None:
            kept, warnings = surroundings_file.fit_to_network(
                scenario.surroundings, network, str(path)
            )
            for message in warnings:
                logger.warning("%s", message)
            scenario = replace(
                scenario, surroundings=kept, warnings=(*scenario.warnings, *warnings)
            )
    return scenario


def validate_against_network(
    scenario: Scenario, network: NetworkMap, ego_node: XmlNode | None = None
) -> None:
    """Check that every edge exists, the ego route is connected and ids resolve."""
    path = scenario.path
    ego_desc = ego_node.describe() if ego_node is not None else '<vehicle id="ego">'
    for edge in scenario.ego.edges:
        if not network.has_edge(edge):
            raise ScenarioError(
                path, ego_desc, f"route edges that exist in the network, {edge!r} does not"
            )
    for a, b in zip(scenario.ego.edges, scenario.ego.edges[1:], strict=False):
        if not network.connected(a, b):
            raise ScenarioError(
                path, ego_desc, f"a connected route: no connection from edge {a!r} to {b!r}"
            )
    _check_lane(path, ego_desc, network, scenario.ego.edges[0], scenario.ego.depart_lane)
    first_len = network.edge_length(scenario.ego.edges[0])
    if not 0.0 <= scenario.ego.depart_pos_m <= first_len:
        raise ScenarioError(
            path,
            ego_desc,
            f"departPos within [0, {first_len:.1f}] m of edge {scenario.ego.edges[0]!r}",
        )
    for actor in scenario.actors:
        desc = f'<{actor.tag} id="{actor.actor_id}"> (line {actor.line})'
        for edge in actor.edges:
            if not network.has_edge(edge):
                raise ScenarioError(
                    path, desc, f"edges that exist in the network, {edge!r} does not"
                )
        if actor.tag == "vehicle":
            _check_lane(path, desc, network, actor.edges[0], actor.depart_lane)
            for a, b in zip(actor.edges, actor.edges[1:], strict=False):
                if not network.connected(a, b):
                    raise ScenarioError(
                        path, desc, f"a connected route: no connection {a!r} → {b!r}"
                    )
        problem = anchor_problem(SCENARIO_KINDS[actor.kind], actor, scenario, network)
        if problem:
            raise ScenarioError(path, desc, problem)


def anchor_problem(
    kind: ScenarioKind, actor: ActorSpec, scenario: Scenario, network: NetworkMap
) -> str:
    """What the actor's place breaks of its kind's anchor (``""``: nothing), as an expectation.

    ``lane``: it stands on an edge of the ego's route, within the edge; ``junction``: its route
    enters ``defix.junction``, a junction the ego passes (signalised where the kind says so);
    ``crosswalk``: it walks ``defix.cross_edge``, an edge of the ego's route.
    """
    ego_edges = scenario.ego.edges
    if kind.anchor == "lane":
        if actor.edges[0] not in ego_edges:
            return f"an edge of the ego route, {actor.edges[0]!r} is not"
        length = network.edge_length(actor.edges[0])
        if not 0.0 <= actor.depart_pos_m <= length:
            return f"departPos within [0, {length:.1f}] m of its edge"
    elif kind.anchor == "junction":
        junction = actor.text["junction"]
        if not network.has_junction(junction):
            return f"defix.junction naming a network junction, {junction!r} is not one"
        passed = {network.edge_to_node(e) for e in ego_edges[:-1]}
        if junction not in passed or network.edge_to_node(actor.edges[0]) != junction:
            return (
                f"defix.junction naming a junction the ego passes and this actor's route "
                f"enters from its first edge, {junction!r} is not"
            )
        if kind.signalised and not network.is_signalised(junction):
            return f"defix.junction naming a signalised junction, {junction!r} has no signal"
    elif kind.anchor == "crosswalk":
        cross = actor.text["cross_edge"]
        if cross not in ego_edges or cross not in actor.edges:
            return f"defix.cross_edge naming an edge of the ego route it walks, {cross!r} is not"
    return ""


def _check_lane(path: Path, desc: str, network: NetworkMap, edge: str, lane: int | None) -> None:
    if lane is None:
        return
    lanes = network.driving_lane_indices(edge)
    if lane not in lanes:
        raise ScenarioError(
            path, desc, f"departLane one of the driving lanes {lanes} of edge {edge!r}, got {lane}"
        )
