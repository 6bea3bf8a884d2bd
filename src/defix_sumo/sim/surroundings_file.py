"""A mini-scenario's surroundings as route XML a person can read and edit, and checked on reading.

Each re-inserted vehicle is an ordinary SUMO ``<vehicle>`` (``depart="0"``, ``departLane``,
``departPos``, ``departSpeed``, its ``<route>``) with ``<param key="defix.role"
value="surrounding"/>``; each walker a ``<person>`` with its ``<walk>``. The exact SUMO lane
(which may lie inside a junction, where a route file cannot depart a vehicle) and the footprint
pose are params beside them; the signals are top-level params ``defix.signal.<tls id>``. The
scenario reader hands none of these to SUMO at its start: the episode inserts them when the mini
begins (:func:`defix_sumo.sim.surroundings.rebuild`), after the town's warm-up.

An actor that no longer fits the network (an edge gone, a lane too short, a walker off any
sidewalk) is dropped with a warning naming the file, the actor and why; a value that is not a
number is a :class:`~defix_sumo.sim.scenario_file.ScenarioError`.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import TYPE_CHECKING

from defix_sumo.sim.scenario_xml import ScenarioError, XmlNode
from defix_sumo.sim.surroundings import (
    SignalSnapshot,
    Surroundings,
    VehicleSnapshot,
    WalkerSnapshot,
)

if TYPE_CHECKING:
    from defix_sumo.sim.network import NetworkMap

SURROUNDING_ROLE = "surrounding"
SIGNAL_PARAM_PREFIX = "defix.signal."
META_PREFIX = "defix.surroundings."
POSE_PARAM = "defix.pose"
LANE_PARAM = "defix.lane"
LANE_POS_PARAM = "defix.lane_pos_m"
SPEED_PARAM = "defix.speed_mps"
LANE_SLACK_M = 0.5
"""A position this far past its lane's end still fits (rounding of the logged value) [m]."""


def _f(value: float, digits: int = 3) -> str:
    return f"{value:.{digits}f}"


def _param(parent: ET.Element, key: str, value: str) -> None:
    ET.SubElement(parent, "param", {"key": key, "value": value})


def vehicle_element(v: VehicleSnapshot) -> ET.Element:
    """The ``<vehicle>`` that re-inserts ``v`` (also a car a derived mini adds, as if logged)."""
    inside = v.lane.startswith(":")
    el = ET.Element(
        "vehicle",
        {
            "id": v.id,
            "type": v.type,
            "depart": "0",
            "departLane": "best" if inside else str(v.lane_index),
            "departPos": "0" if inside else _f(v.lane_pos_m),
            "departSpeed": _f(v.speed_mps),
        },
    )
    ET.SubElement(el, "route", {"edges": " ".join(v.route)})
    _param(el, "defix.role", SURROUNDING_ROLE)
    _param(el, LANE_PARAM, v.lane)
    if inside:
        _param(el, LANE_POS_PARAM, _f(v.lane_pos_m))
    _param(el, POSE_PARAM, f"{_f(v.x)} {_f(v.y)} {_f(v.yaw, 4)}")
    return el


def to_elements(s: Surroundings) -> list[ET.Element]:
    """The top-level elements (params, vehicles, persons) that write ``s`` into a route file."""
    out: list[ET.Element] = []
    meta = {
        "time_s": s.time_s,
        "ego_x": s.ego_x,
        "ego_y": s.ego_y,
        "ego_progress_m": s.ego_progress_m,
    }
    for key, value in meta.items():
        out.append(ET.Element("param", {"key": META_PREFIX + key, "value": _f(value)}))
    for sig in s.signals:
        text = f"{sig.program} {sig.phase} {_f(sig.remaining_s)} {sig.state}"
        out.append(ET.Element("param", {"key": SIGNAL_PARAM_PREFIX + sig.id, "value": text}))
    out += [vehicle_element(v) for v in s.vehicles]
    for w in s.walkers:
        el = ET.Element(
            "person", {"id": w.id, "type": w.type, "depart": "0", "departPos": _f(w.pos_m)}
        )
        ET.SubElement(el, "walk", {"edges": " ".join(w.walk), "arrivalPos": _f(w.arrival_pos_m)})
        _param(el, "defix.role", SURROUNDING_ROLE)
        _param(el, SPEED_PARAM, _f(w.speed_mps))
        _param(el, POSE_PARAM, f"{_f(w.x)} {_f(w.y)} {_f(w.yaw, 4)}")
        out.append(el)
    return out


def _num(path: Path, node: XmlNode, what: str, raw: str | None) -> float:

    try:
        value = float(raw if raw is not None else "")
    except ValueError:
        raise ScenarioError(path, node.describe(), f"{what}: a number, got {raw!r}") from None
    if not math.isfinite(value):
        raise ScenarioError(path, node.describe(), f"{what}: a finite number, got {raw!r}")
    return value


def _pose(path: Path, node: XmlNode, params: dict[str, str]) -> tuple[float, float, float]:

    parts = params.get(POSE_PARAM, "nan nan nan").split()
    if len(parts) != 3:
        raise ScenarioError(path, node.describe(), f'{POSE_PARAM}: "x y yaw", got {parts!r}')
    x, y, yaw = (float(p) for p in parts)
    return x, y, yaw


def _child(node: XmlNode, tag: str) -> XmlNode | None:
    return next((c for c in node.children if c.tag == tag), None)


def from_nodes(path: Path, nodes: list[XmlNode], top_params: dict[str, str]) -> Surroundings | None:
    """Read the surrounding actors and signals of a route file (``None``: it has none)."""
    has_meta = any(k.startswith((META_PREFIX, SIGNAL_PARAM_PREFIX)) for k in top_params)
    if not nodes and not has_meta:
        return None
    vehicles: list[VehicleSnapshot] = []
    walkers: list[WalkerSnapshot] = []
    for node in nodes:
        params = node.params()
        ident = node.attrib.get("id", "")
        x, y, yaw = _pose(path, node, params)
        if node.tag == "vehicle":
            route = _child(node, "route")
            edges = tuple((route.attrib.get("edges", "") if route else "").split())
            if not edges:
                raise ScenarioError(path, node.describe(), "a <route> child with its edges")
            lane = params.get(LANE_PARAM) or f"{edges[0]}_{node.attrib.get('departLane', '0')}"
            raw_pos = params.get(LANE_POS_PARAM, node.attrib.get("departPos"))
            vehicles.append(
                VehicleSnapshot(
                    id=ident,
                    type=node.attrib.get("type", "DEFAULT_VEHTYPE"),
                    lane=lane,
                    lane_pos_m=_num(path, node, "departPos", raw_pos),
                    speed_mps=_num(path, node, "departSpeed", node.attrib.get("departSpeed")),
                    route=edges,
                    x=x,
                    y=y,
                    yaw=yaw,
                )
            )
        elif node.tag == "person":
            walk = _child(node, "walk")
            edges = tuple((walk.attrib.get("edges", "") if walk else "").split())
            if not edges:
                raise ScenarioError(path, node.describe(), "a <walk> child with its edges")
            arrival = walk.attrib.get("arrivalPos", "-1") if walk else "-1"
            walkers.append(
                WalkerSnapshot(
                    id=ident,
                    type=node.attrib.get("type", "DEFAULT_PEDTYPE"),
                    edge=edges[0],
                    pos_m=_num(path, node, "departPos", node.attrib.get("departPos")),
                    speed_mps=_num(path, node, SPEED_PARAM, params.get(SPEED_PARAM, "0")),
                    walk=edges,
                    arrival_pos_m=_num(path, node, "arrivalPos", arrival),
                    x=x,
                    y=y,
                    yaw=yaw,
                )
            )
        else:
            raise ScenarioError(
                path, node.describe(), f'a <vehicle> or <person> for role "{SURROUNDING_ROLE}"'
            )
    signals: list[SignalSnapshot] = []
    for key, value in top_params.items():
        if not key.startswith(SIGNAL_PARAM_PREFIX):
            continue
        parts = value.split()
        where = f'<param key="{key}">'
        if len(parts) != 4:
            raise ScenarioError(path, where, f'"program phase remaining_s state", got {value!r}')
        try:
            phase, remaining = int(parts[1]), float(parts[2])
        except ValueError:
            raise ScenarioError(
                path, where, f"an integer phase and a number of seconds, got {value!r}"
            ) from None
        signals.append(
            SignalSnapshot(
                id=key[len(SIGNAL_PARAM_PREFIX) :],
                program=parts[0],
                phase=phase,
                remaining_s=remaining,
                state=parts[3],
            )
        )

    def meta(name: str) -> float:
        raw = top_params.get(META_PREFIX + name, "nan")
        try:
            return float(raw)
        except ValueError:
            raise ScenarioError(
                path, f'<param key="{META_PREFIX}{name}">', f"a number, got {raw!r}"
            ) from None

    return Surroundings(
        time_s=meta("time_s"),
        ego_x=meta("ego_x"),
        ego_y=meta("ego_y"),
        ego_progress_m=meta("ego_progress_m"),
        vehicles=tuple(vehicles),
        walkers=tuple(walkers),
        signals=tuple(signals),
    )


def fit_to_network(
    s: Surroundings, network: NetworkMap, where: str
) -> tuple[Surroundings, list[str]]:
    """Drop what cannot be re-inserted on ``network``; the warnings name ``where`` and each actor.

    A vehicle needs every route edge to exist and connect, its lane to exist (on its first edge,
    or inside a junction) and its position to lie on that lane; a walker needs its walk's edges
    to exist and its first edge to be a sidewalk it can stand on at its position; a signal needs
    its traffic light.
    """
    warnings: list[str] = []
    net = network.sumolib_net
    vehicles: list[VehicleSnapshot] = []
    for v in s.vehicles:
        why = _vehicle_misfit(v, network)
        if why:
            warnings.append(f"{where}: vehicle {v.id} skipped ({why})")
        else:
            vehicles.append(v)
    walkable = set(network.walking_edges)
    walkers: list[WalkerSnapshot] = []
    for w in s.walkers:
        missing = [e for e in w.walk if not network.has_edge(e)]
        if missing:
            why = f"edge {missing[0]!r} is not in the network"
        elif w.edge not in walkable:
            why = f"edge {w.edge!r} is no sidewalk"
        elif not 0.0 <= w.pos_m <= network.edge_length(w.edge) + LANE_SLACK_M:
            why = f"position {w.pos_m:.1f} m beyond edge {w.edge!r}"
        else:
            walkers.append(w)
            continue
        warnings.append(f"{where}: walker {w.id} skipped ({why})")
    tls_ids = {t.getID() for t in net.getTrafficLights()}
    signals = []
    for sig in s.signals:
        if sig.id in tls_ids:
            signals.append(sig)
        else:
            warnings.append(f"{where}: signal {sig.id} skipped (no such traffic light)")
    kept = Surroundings(
        time_s=s.time_s,
        ego_x=s.ego_x,
        ego_y=s.ego_y,
        ego_progress_m=s.ego_progress_m,
        vehicles=tuple(vehicles),
        walkers=tuple(walkers),
        signals=tuple(signals),
        skipped=s.skipped,
    )
    return kept, warnings


def _vehicle_misfit(v: VehicleSnapshot, network: NetworkMap) -> str:
    """Why ``v`` cannot be re-inserted on ``network`` (``""``: it can)."""
    missing = [e for e in v.route if not network.has_edge(e)]
    if missing:
        return f"edge {missing[0]!r} is not in the network"
    for a, b in zip(v.route, v.route[1:], strict=False):
        if not network.connected(a, b):
            return f"no connection from {a!r} to {b!r}"
    net = network.sumolib_net
    if v.lane.startswith(":"):
        try:
            length = net.getLane(v.lane).getLength()
        except (KeyError, AttributeError):
            return f"junction lane {v.lane!r} is not in the network"
    else:
        if v.edge != v.route[0]:
            return f"lane {v.lane!r} is not on its route's first edge {v.route[0]!r}"
        if v.lane_index not in network.driving_lane_indices(v.edge):
            return f"lane {v.lane!r} is no driving lane of {v.edge!r}"
        length = network.edge_length(v.edge)
    if not 0.0 <= v.lane_pos_m <= length + LANE_SLACK_M:
        return f"position {v.lane_pos_m:.1f} m beyond lane {v.lane!r} ({length:.1f} m long)"
    return ""
