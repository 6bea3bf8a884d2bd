"""Export the situation at one moment of an episode log as a scenario file.

:func:`export_scenario` writes the moment at time ``T`` in the format users author
(``docs/scenarios.md``) and validates it with :func:`~defix_sumo.sim.scenario_file.load_scenario`
before it is (atomically: temp file + rename) written, so the file can go straight into
``evaluate``: a failure seen in a log becomes a scenario that reproduces it.

The log is read by :mod:`defix_sumo.replay.load`; this module only turns a
:class:`~defix_sumo.replay.load.Replay` into route-file XML.
"""

from __future__ import annotations

import math
import re
import warnings
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any
from xml.sax.saxutils import quoteattr

from defix_sumo.record.reader import EpisodeLog
from defix_sumo.replay.load import (
    Replay,
    ReplayError,
    _dict,
    _network,
    _num,
    _str,
    input_file,
    load_replay,
)
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS, vtype_elements

NEAR_M = 50.0
"""Actors within this distance of the ego are considered by the scenario export [m]."""
STOPPED_MPS = 0.3
"""An actor slower than this (over the last second before ``T``) counts as stopped [m/s]."""
_STOPPED_WINDOW_S = 1.0


@dataclass(frozen=True, slots=True)
class ExportResult:
    """What :func:`export_scenario` wrote and decided."""

    path: Path
    route_id: str
    time_s: float
    edges: tuple[str, ...]
    depart_pos_m: float
    depart_lane: int
    kept: tuple[str, ...]
    """Scenario actors of the log kept (still ahead of the ego)."""
    stuck: tuple[str, ...]
    """Stopped actors near the ego turned into stuck vehicles (their new ids)."""
    dropped: tuple[str, ...]
    """``"id: why"`` for actors not exported."""


def _lane_of(
    net: Any, x: float, y: float, yaw: float | None, radius: float = 3.0
) -> tuple[Any, float] | None:
    """Find the passenger lane under ``(x, y)`` heading like ``yaw``: ``(lane, position)``."""
    best: tuple[float, Any, float] | None = None
    try:
        with warnings.catch_warnings():  # sumolib warns once that rtree is not installed
            warnings.simplefilter("ignore", UserWarning)
            candidates = net.getNeighboringLanes(x, y, radius, includeJunctions=False)
    except Exception:  # noqa: BLE001 - sumolib geometry on odd input
        return None
    for lane, dist in candidates:
        if lane.getID().startswith(":") or not lane.allows("passenger"):
            continue
        pos, _ = lane.getClosestLanePosAndDist((x, y))
        penalty = 0.0
        if yaw is not None:
            heading = _lane_heading(lane, pos)
            diff = abs((yaw - heading + math.pi) % (2 * math.pi) - math.pi)
            if diff > math.radians(60):
                continue
            penalty = diff
        score = float(dist) + penalty
        if best is None or score < best[0]:
            best = (score, lane, float(pos))
    return None if best is None else (best[1], best[2])


def _lane_heading(lane: Any, pos: float) -> float:
    shape = lane.getShape()
    acc = 0.0
    for (x0, y0), (x1, y1) in zip(shape, shape[1:], strict=False):
        seg = math.hypot(x1 - x0, y1 - y0)
        if acc + seg >= pos or (x1, y1) == shape[-1]:
            return math.atan2(y1 - y0, x1 - x0)
        acc += seg
    return 0.0


def _edge_runs(geo: Any, n_edges: int) -> list[tuple[float, float]]:
    """``(s_start, s_end)`` along the route polyline of each route edge, in route order."""
    runs: list[tuple[float, float]] = []
    prev: str | None = None
    for i, lane in enumerate(geo.lanes):
        s0, s1 = float(geo.s[i]), float(geo.s[i + 1])
        if lane.startswith(":"):
            prev = lane
            continue
        if prev is not None and prev == lane and runs:
            runs[-1] = (runs[-1][0], s1)
        else:
            runs.append((s0, s1))
        prev = lane
    return runs[:n_edges]


def _safe_id(raw: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.\-]", "_", raw) or "actor"


def _fmt(v: float) -> str:
    return f"{v:.2f}".rstrip("0").rstrip(".") if math.isfinite(v) else "0"


def _stopped_ids(rep: Replay, t: float) -> set[str]:
    """Actors whose position moved less than ``STOPPED_MPS`` over the second before ``t``."""
    window = [
        (ts, acts) for ts, acts in rep.scenes if t - _STOPPED_WINDOW_S - 1e-6 <= ts <= t + 1e-6
    ]
    if len(window) < 2:
        return set()
    (t0, first), (t1, last) = window[0], window[-1]
    dt = t1 - t0
    if dt <= 1e-6:
        return set()
    start = {a.actor_id: a for a in first}
    out = set()
    for a in last:
        b = start.get(a.actor_id)
        if b is not None and math.hypot(a.x - b.x, a.y - b.y) / dt < STOPPED_MPS:
            out.add(a.actor_id)
    return out


def export_scenario(
    log_or_path: EpisodeLog | Replay | Path | str,
    out: Path | str,
    at_s: float,
    *,
    net: Path | str | None = None,
    near_m: float = NEAR_M,
) -> ExportResult:
    """Write the situation at time ``at_s`` as a scenario file that ``evaluate`` accepts.

    The ego's route is the rest of ``/route_info`` ``ego_edges`` from the edge it is on at
    ``at_s`` (a junction counts as the next edge), starting at its lane position there. Scenario
    actors of the log (``/route_info`` ``scenario_actors``) that are still ahead keep their
    elements (copied from the log's route file when it is here, else rebuilt from the log);
    other actors within ``near_m`` that are stopped at ``at_s`` become stuck vehicles when
    they are on the new route's edges, and every other actor is dropped. The ego starts from
    standstill (the format has no initial speed). The file is validated against the network
    before it is (atomically) written.

    Raises:
        ReplayError: ``at_s`` outside the log, the network or route edges missing, or the
            result does not validate.
    """
    from defix_sumo.sim.scenario_file import load_scenario
    from defix_sumo.sim.scenario_xml import ScenarioError, write_scenario_file

    rep = log_or_path if isinstance(log_or_path, Replay) else load_replay(log_or_path)
    network, all_edges, geo = _route_of(rep, at_s, net)
    ego = rep.ego_at(at_s)
    assert ego is not None
    start = _ego_start(network, all_edges, geo, ego)
    original, extra_types, ego_type = _route_file_elements(rep)
    actors = _ActorsOut()
    _keep_scenario_actors(rep.route_info, start, original, actors)
    _stopped_as_stuck(rep, at_s, ego, start, network, near_m, actors)
    rid = _str(rep.route_info.get("route_id"), "replay") or "replay"
    route_id = _safe_id(f"{rid}_t{at_s:.1f}s")
    desc = (
        f"exported by replay from {rep.log.path.name} at t={at_s:.2f} s (ego was at "
        f"{ego.speed:.1f} m/s); {len(actors.kept)} scenario actor(s) kept, "
        f"{len(actors.stuck)} stopped actor(s) as stuck_vehicle"
    )
    elements = [
        *vtype_elements(),
        *extra_types,
        f'<vehicle id="ego" type={quoteattr(ego_type)} depart="0" '
        f'departPos="{_fmt(start.depart_pos)}" departLane="{start.depart_lane}">'
        f"<route edges={quoteattr(' '.join(start.edges))}/>"
        '<param key="defix.role" value="ego"/>'
        f'<param key="defix.route_id" value={quoteattr(route_id)}/>'
        f'<param key="defix.description" value={quoteattr(desc)}/>'
        "</vehicle>",
        *actors.xml,
    ]
    root = ET.fromstring("<routes>" + "".join(elements) + "</routes>")
    out = Path(out)
    comment = f"exported by defix_sumo replay from {rep.log.path} at t={at_s:.2f} s"
    try:
        write_scenario_file(out, root, comment, check=lambda tmp: load_scenario(tmp, network))
    except ScenarioError as exc:
        raise ReplayError(
            f"the exported scenario does not validate ({exc}); nothing written"
        ) from exc
    return ExportResult(
        path=out,
        route_id=route_id,
        time_s=at_s,
        edges=start.edges,
        depart_pos_m=start.depart_pos,
        depart_lane=start.depart_lane,
        kept=tuple(actors.kept),
        stuck=tuple(actors.stuck),
        dropped=tuple(actors.dropped),
    )


@dataclass(frozen=True, slots=True)
class _Start:
    """Where the exported ego starts: the rest of its route from the edge it is on."""

    edges: tuple[str, ...]
    depart_pos: float
    depart_lane: int
    junctions: frozenset[str]
    """Junctions of the new route."""

    def ahead_on(self, edge_id: str, at_m: float) -> bool:
        """Whether the point ``at_m`` along ``edge_id`` lies ahead of the new start."""
        if edge_id not in self.edges:
            return False
        first = self.edges[0]
        return edge_id != first or self.edges.count(edge_id) > 1 or at_m > self.depart_pos + 0.5


@dataclass(slots=True)
class _ActorsOut:
    """The actors' elements written, and what was kept, made stuck or dropped."""

    xml: list[str] = field(default_factory=list)
    kept: list[str] = field(default_factory=list)
    stuck: list[str] = field(default_factory=list)
    dropped: list[str] = field(default_factory=list)
    used_ids: set[str] = field(default_factory=lambda: {"ego"})


def _route_of(rep: Replay, at_s: float, net: Path | str | None) -> tuple[Any, tuple[str, ...], Any]:
    """The network, the logged ego route and its geometry; :class:`ReplayError` if unusable."""
    ri = rep.route_info
    if not rep.ego:
        raise ReplayError(f"{rep.log.path}: no /ego messages, nothing to export")
    t_first, t_last = rep.ego[0].time_s, rep.ego[-1].time_s
    if not (math.isfinite(at_s) and t_first - 1e-6 <= at_s <= t_last + 1e-6):
        raise ReplayError(f"--at {at_s}: the log covers {t_first:.2f} .. {t_last:.2f} s")
    net_path = input_file(rep, "net_file", net)
    if net_path is None:
        raise ReplayError(
            f"network {net or ri.get('net_file') or '?'} not found: "
            "pass --net NET to export a scenario"
        )
    edges_raw = ri.get("ego_edges")
    if not (
        isinstance(edges_raw, list) and edges_raw and all(isinstance(e, str) for e in edges_raw)
    ):
        raise ReplayError(f"{rep.log.path}: /route_info has no ego_edges (log too old or damaged)")
    all_edges = tuple(edges_raw)
    try:
        network = _network(net_path)
        geo = network.route_geometry(all_edges)
    except Exception as exc:  # noqa: BLE001 - log data that does not fit this network
        raise ReplayError(f"the log's route does not fit the network {net_path}: {exc}") from exc
    return network, all_edges, geo


def _ego_start(network: Any, all_edges: tuple[str, ...], geo: Any, ego: Any) -> _Start:
    """Where the ego starts: the edge it is on at the export time, and its lane position there.

    A junction counts as the next edge.
    """
    runs = _edge_runs(geo, len(all_edges))
    s = min(max(ego.progress_m, 0.0), float(geo.s[-1]))
    k = len(runs) - 1
    pos: float | None = None
    for i, (s0, s1) in enumerate(runs):
        if s < s0 - 1e-6:  # in the junction before edge i
            k, pos = i, 0.0
            break
        if s <= s1 + 1e-6:
            k, pos = i, s - s0
            break
    edge = all_edges[k]
    lane_index: int | None = None
    if ego.lane_id and not ego.lane_id.startswith(":") and ego.lane_id.rsplit("_", 1)[0] == edge:
        try:
            lane = network.sumolib_net.getLane(ego.lane_id)
            pos = float(lane.getClosestLanePosAndDist((ego.x, ego.y))[0])
            lane_index = int(lane.getIndex())
        except Exception:  # noqa: BLE001 - keep the progress-based position
            pass
    edge_len = network.edge_length(edge)
    depart_pos = 0.0 if pos is None else min(max(pos + 0.5 * ego.length, 0.0), edge_len)
    new_edges = all_edges[k:]
    new_geo = network.route_geometry(new_edges, lane_index)
    depart_lane = int(new_geo.lanes[0].rsplit("_", 1)[1])
    return _Start(new_edges, depart_pos, depart_lane, frozenset(new_geo.junction_s))


def _route_file_elements(rep: Replay) -> tuple[dict[str, str], list[str], str]:
    """What the log's route file, when it is here, gives the export.

    Each actor's element by id, the user's own vTypes (for the copied actors) and the ego's
    vType (``ego_car`` otherwise).
    """
    from defix_sumo.sim.scenario_file import ScenarioError, parse_xml

    original: dict[str, str] = {}
    bundled_types = {v.split('"')[1] for v in vtype_elements()}  # each starts <vType id="...
    extra_types: list[str] = []
    ego_type = "ego_car"
    route_file = input_file(rep, "route_file")
    if route_file is None:
        return original, extra_types, ego_type
    try:
        root = parse_xml(route_file)
    except ScenarioError:
        root = None
    for n in root.children if root is not None else []:
        if n.tag in ("vehicle", "person"):
            original[n.attrib.get("id", "")] = n.to_xml()
            if n.params().get("defix.role") == "ego" and n.attrib.get("type"):
                ego_type = n.attrib["type"]
        elif n.tag == "vType" and n.attrib.get("id", "") not in bundled_types:
            extra_types.append(n.to_xml())
    if ego_type not in bundled_types and not any(f'id="{ego_type}"' in v for v in extra_types):
        ego_type = "ego_car"
    return original, extra_types, ego_type


def _keep_scenario_actors(
    ri: dict[str, Any], start: _Start, original: dict[str, str], out: _ActorsOut
) -> None:
    """The log's scenario actors whose conflict point (their kind's anchor) is still ahead."""
    raw_specs = ri.get("scenario_actors")
    specs: list[Any] = raw_specs if isinstance(raw_specs, list) else []
    for spec in specs:
        if not isinstance(spec, dict):
            continue
        aid, kind = _str(spec.get("id")), _str(spec.get("kind"))
        a_edges = (
            [e for e in spec.get("edges", []) if isinstance(e, str)]
            if isinstance(spec.get("edges"), list)
            else []
        )
        params = _dict(spec.get("params"))
        dpos = _num(spec.get("depart_pos_m"), 0.0)
        if not aid or kind not in SCENARIO_KINDS or not a_edges:
            out.dropped.append(f"{aid or '?'}: incomplete scenario actor in /route_info")
            continue
        anchor = SCENARIO_KINDS[kind].anchor
        if anchor == "junction":
            ok = _str(params.get("junction")) in start.junctions
        elif anchor == "crosswalk":
            cpos = _num(params.get("cross_pos_m"), -1.0)
            ok = start.ahead_on(_str(params.get("cross_edge")), dpos if cpos < 0 else cpos)
        else:
            ok = start.ahead_on(a_edges[0], dpos)
        if not ok:
            out.dropped.append(f"{aid}: {kind} already passed")
            continue
        out.xml.append(original.get(aid) or _actor_xml(aid, kind, a_edges, dpos, params))
        out.kept.append(aid)
        out.used_ids.add(aid)


def _stopped_as_stuck(
    rep: Replay, at_s: float, ego: Any, start: _Start, network: Any, near_m: float, out: _ActorsOut
) -> None:
    """Other stopped actors near the ego, as stuck vehicles.

    Those within ``near_m`` that stand still at ``at_s`` on the new route's edges; every other
    one is dropped, with why.
    """
    stopped = _stopped_ids(rep, at_s)
    scene = min(rep.scenes, key=lambda sc: abs(sc[0] - at_s))[1] if rep.scenes else []
    for a in scene:
        if a.actor_id in out.used_ids or a.actor_id in out.kept:
            continue
        if math.hypot(a.x - ego.x, a.y - ego.y) > near_m:
            continue
        if a.kind == "pedestrian":
            out.dropped.append(f"{a.actor_id}: pedestrian")
            continue
        if a.actor_id not in stopped:
            out.dropped.append(f"{a.actor_id}: moving")
            continue
        hit = _lane_of(network.sumolib_net, a.x, a.y, a.yaw)
        if hit is None:
            out.dropped.append(f"{a.actor_id}: not on a driving lane")
            continue
        lane, lpos = hit
        a_edge = lane.getEdge().getID()
        front = min(max(lpos + 0.5 * a.length, 0.0), network.edge_length(a_edge))
        if a_edge not in start.edges:
            out.dropped.append(f"{a.actor_id}: stopped off the ego's route")
            continue
        if a_edge == start.edges[0] and start.edges.count(a_edge) == 1:
            if (
                front - a.length <= start.depart_pos + 1.0
                and front + 1.0 >= start.depart_pos - ego.length
            ):
                out.dropped.append(f"{a.actor_id}: overlaps the ego's start")
                continue
            if front < start.depart_pos:
                out.dropped.append(f"{a.actor_id}: behind the ego")
                continue
        new_id = _safe_id(f"stuck_{a.actor_id}")
        while new_id in out.used_ids:
            new_id += "_"
        out.used_ids.add(new_id)
        out.xml.append(
            "\n".join(
                [
                    f'    <vehicle id={quoteattr(new_id)} type="adversary_car" depart="0" '
                    f'departPos="{_fmt(front)}" departLane="{lane.getIndex()}">',
                    f"        <route edges={quoteattr(a_edge)}/>",
                    '        <param key="defix.kind" value="stuck_vehicle"/>',
                    "    </vehicle>",
                ]
            )
        )
        out.stuck.append(new_id)


def _actor_xml(
    aid: str, kind: str, edges: list[str], depart_pos: float, params: dict[str, Any]
) -> str:
    """Rebuild a scenario actor's element from the log (when its route file is not here)."""
    entry = SCENARIO_KINDS[kind]
    tag, child = ("person", "walk") if entry.tag == "person" else ("vehicle", "route")
    vtype = entry.vtype
    lines = [
        f'    <{tag} id={quoteattr(aid)} type={quoteattr(vtype)} depart="0" '
        f'departPos="{_fmt(depart_pos)}">',
        f"        <{child} edges={quoteattr(' '.join(edges))}/>",
        f'        <param key="defix.kind" value={quoteattr(kind)}/>',
    ]
    for key, value in params.items():
        if isinstance(value, bool) or not isinstance(value, (int, float, str)):
            continue
        text = _fmt(float(value)) if isinstance(value, (int, float)) else value
        lines.append(
            f"        <param key={quoteattr('defix.' + str(key))} value={quoteattr(text)}/>"
        )
    lines.append(f"    </{tag}>")
    return "\n".join(lines)
