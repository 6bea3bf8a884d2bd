"""The road network as the rest of the package sees it: a thin adapter over sumolib.

sumolib's camelCase stops here. The adapter answers the few questions the pipeline asks of a
network: does an edge exist and connect to the next, which lane does a route drive, what is the
route's centre line, and where along it are the signalised stop lines.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from functools import cached_property
from pathlib import Path

import numpy as np
import sumolib
from sumolib import geomhelper

from defix_sumo.errors import UserError

logger = logging.getLogger(__name__)


class NetworkError(UserError, ValueError):
    """A network file cannot be used; the message names the file."""


@dataclass(frozen=True, slots=True)
class StopLine:
    """A signalised link on the ego route."""

    tls_id: str
    link_index: int
    s_m: float
    """Arc length along the route polyline of the stop line [m]."""
    lane_id: str
    junction_id: str


@dataclass(frozen=True, slots=True)
class RouteGeometry:
    """The centre line of the lanes a route drives, and what lies along it."""

    xy: np.ndarray
    """(N, 2) polyline [m]."""
    s: np.ndarray
    """(N,) arc length of each vertex [m]."""
    lanes: tuple[str, ...]
    """Lane (normal or internal) each polyline segment ``i → i+1`` belongs to."""
    stop_lines: tuple[StopLine, ...]
    junction_s: dict[str, float]
    """Junction id → arc length of the junction's centre projection on the route [m]."""
    edge_start_s: dict[str, float]
    """Normal edge id → arc length where the route enters it (first occurrence) [m]."""

    @property
    def length_m(self) -> float:
        """Route length along the polyline [m]."""
        return float(self.s[-1])


@dataclass(frozen=True, slots=True)
class LaneLine:
    """One lane's centre line and width, for the world's per-step point lookups.

    The geometry is sumolib's (``sumolib.geomhelper``, plain floats: ~2 µs a lookup).
    """

    lane_id: str
    points: tuple[tuple[float, float], ...]
    """Vertices of the centre line, in the lane's direction [m]."""
    length_m: float
    """Length of the centre line [m]."""
    width_m: float

    def project(self, x: float, y: float) -> tuple[float, float, float]:
        """Nearest point of the centre line to (x, y).

        Returns:
            Its arc length [m], the distance from (x, y) to it [m] and the lane's heading there
            (CCW from +x) [rad].
        """
        s_m, dist_m = geomhelper.polygonOffsetAndDistanceToPoint((x, y), self.points)
        return s_m, dist_m, self._heading_at(s_m)

    def point_at(self, s_m: float) -> tuple[float, float, float]:
        """Point and heading [rad] of the centre line at arc length ``s_m`` (clamped to it)."""
        s_m = min(max(s_m, 0.0), self.length_m)  # sumolib extrapolates before the start
        x, y = geomhelper.positionAtShapeOffset(self.points, s_m)
        return x, y, self._heading_at(s_m)

    def _heading_at(self, s_m: float) -> float:
        yaw = geomhelper.rotationAtShapeOffset(self.points, s_m)
        if yaw is None:  # sumolib finds no segment at (or past) the very end: the last one's
            (ax, ay), (bx, by) = self.points[-2], self.points[-1]
            yaw = math.atan2(by - ay, bx - ax)
        return float(yaw)


class NetworkMap:
    """A loaded SUMO network."""

    def __init__(self, net_file: Path | str) -> None:
        self.path = Path(net_file)
        if not self.path.is_file():
            raise NetworkError(f"{self.path}: network file not found")
        try:
            self._net = sumolib.net.readNet(
                str(self.path), withInternal=True, withPedestrianConnections=True
            )
        except Exception as exc:  # sumolib raises bare SAX/Value errors
            raise NetworkError(f"{self.path}: not a readable SUMO network ({exc})") from exc
        self._lane_lines: dict[str, LaneLine] = {}

    @property
    def sumolib_net(self) -> sumolib.net.Net:
        """The underlying sumolib object, for sensors that pre-render geometry."""
        return self._net

    def has_edge(self, edge_id: str) -> bool:
        """Whether a normal (non-internal) edge exists."""
        return self._net.hasEdge(edge_id) and not edge_id.startswith(":")

    def has_junction(self, node_id: str) -> bool:
        """Whether a junction (node) exists."""
        return self._net.hasNode(node_id)

    def edge_length(self, edge_id: str) -> float:
        """Length of an edge [m]."""
        return float(self._net.getEdge(edge_id).getLength())

    def connected(self, from_edge: str, to_edge: str) -> bool:
        """Whether vehicles can drive from one edge straight onto the next."""
        edge = self._net.getEdge(from_edge)
        return any(e.getID() == to_edge for e in edge.getOutgoing())

    def successors(self, edge_id: str) -> tuple[str, ...]:
        """Driving edges that follow ``edge_id``, the straightest continuation first."""
        edge = self._net.getEdge(edge_id)
        shape = np.asarray(edge.getShape(), dtype=np.float64)
        heading = math.atan2(*(shape[-1] - shape[-2])[::-1])

        def turn(e: sumolib.net.edge.Edge) -> tuple[float, str]:
            s = np.asarray(e.getShape(), dtype=np.float64)
            h = math.atan2(*(s[1] - s[0])[::-1])
            return abs((h - heading + math.pi) % (2 * math.pi) - math.pi), e.getID()

        nexts = [e for e in edge.getOutgoing() if e.allows("passenger")]
        return tuple(e.getID() for e in sorted(nexts, key=turn))

    def junction_xy(self, node_id: str) -> tuple[float, float]:
        """Centre of a junction [m]."""
        x, y = self._net.getNode(node_id).getCoord()
        return float(x), float(y)

    def edge_to_node(self, edge_id: str) -> str:
        """The junction an edge ends at."""
        return str(self._net.getEdge(edge_id).getToNode().getID())

    def is_signalised(self, node_id: str) -> bool:
        """Whether a junction has a traffic light."""
        return bool(self._net.getNode(node_id).getType() == "traffic_light")

    def lane_shape(self, lane_id: str) -> np.ndarray:
        """(N, 2) centre line of a lane [m]."""
        return np.asarray(self._net.getLane(lane_id).getShape(), dtype=np.float64)

    def lane_ids_near(self, points: np.ndarray, radius_m: float) -> list[tuple[str, str]]:
        """The lanes and pedestrian crossings a drive along ``points`` ((N, 2) [m]) passes.

        (lane id, ``"lane"`` or ``"crossing"``) of every normal lane and crossing with a shape
        point within ``radius_m`` of one of ``points``, in network order.
        """
        pts = np.asarray(points, dtype=np.float64).reshape(-1, 2)
        if not len(pts):
            return []
        found = []
        for edge in self._net.getEdges(withInternal=True):
            function = edge.getFunction()
            if function not in ("", "normal", "crossing"):
                continue
            kind = "crossing" if function == "crossing" else "lane"
            for lane in edge.getLanes():
                shape = np.asarray(lane.getShape(), dtype=np.float64)
                gap = np.min(np.linalg.norm(shape[:, None, :] - pts[None, :, :], axis=-1))
                if gap <= radius_m:
                    found.append((lane.getID(), kind))
        return found

    def lane_line(self, lane_id: str) -> LaneLine:
        """A lane's centre line and width, built once per lane and kept."""
        line = self._lane_lines.get(lane_id)
        if line is None:
            lane = self._net.getLane(lane_id)
            pts = tuple((float(x), float(y)) for x, y in lane.getShape())
            length = float(geomhelper.polyLength(pts))
            line = LaneLine(lane_id, pts, length, float(lane.getWidth()))
            self._lane_lines[lane_id] = line
        return line

    @cached_property
    def driving_edges(self) -> tuple[str, ...]:
        """Normal edges that passenger cars may use, sorted by id (deterministic sampling)."""
        return tuple(
            sorted(
                e.getID()
                for e in self._net.getEdges(withInternal=False)
                if e.allows("passenger") and e.getFunction() == ""
            )
        )

    @cached_property
    def walking_edges(self) -> tuple[str, ...]:
        """Normal edges with a sidewalk, sorted by id."""
        return tuple(
            sorted(
                e.getID()
                for e in self._net.getEdges(withInternal=False)
                if e.getFunction() == ""
                and any(
                    ln.allows("pedestrian") and not ln.allows("passenger") for ln in e.getLanes()
                )
            )
        )

    def driving_lane_indices(self, edge_id: str) -> list[int]:
        """Indices of the lanes of an edge that passenger cars may use."""
        return [
            ln.getIndex() for ln in self._net.getEdge(edge_id).getLanes() if ln.allows("passenger")
        ]

    def _lanes_to(
        self, from_edge: str, to_edge: str
    ) -> dict[int, sumolib.net.connection.Connection]:
        edge = self._net.getEdge(from_edge)
        target = self._net.getEdge(to_edge)
        conns = edge.getConnections(target) if target in edge.getOutgoing() else []
        return {c.getFromLane().getIndex(): c for c in conns if c.getFromLane().allows("passenger")}

    def route_geometry(
        self, edges: tuple[str, ...], depart_lane: int | None = None
    ) -> RouteGeometry:
        """Centre line and signal stop lines of the lanes a route drives.

        On each edge the route drives the rightmost lane with a connection to the next edge (where
        the route sets put stuck vehicles); before a turn from the other lane the polyline shifts
        across within the edge and the controller follows it.
        """
        points: list[np.ndarray] = []
        seg_lanes: list[str] = []
        stop_lines: list[StopLine] = []
        edge_start: dict[str, float] = {}
        junction_s: dict[str, float] = {}
        s_total = 0.0

        def append(shape: np.ndarray, lane_id: str) -> None:
            nonlocal s_total
            if points:
                last = points[-1][-1]
                if np.hypot(*(shape[0] - last)) < 1e-6:
                    shape = shape[1:]
                if len(shape) == 0:
                    return
                s_total += float(np.hypot(*(shape[0] - last)))
                seg_lanes.append(lane_id)
            for a, b in zip(shape[:-1], shape[1:], strict=False):
                s_total += float(np.hypot(*(b - a)))
                seg_lanes.append(lane_id)
            points.append(shape)

        for i, edge_id in enumerate(edges):
            lanes = self.driving_lane_indices(edge_id)
            if not lanes:
                raise NetworkError(f"{self.path}: edge {edge_id!r} has no lane for passenger cars")
            conns = self._lanes_to(edge_id, edges[i + 1]) if i + 1 < len(edges) else {}
            candidates = sorted(conns) if conns else lanes
            # the rightmost lane that continues the route (the route sets place scenario actors
            # there); on the first edge the ego's departLane when it continues the route
            index = candidates[0]
            if i == 0 and depart_lane in candidates:
                index = depart_lane
            lane = self._net.getEdge(edge_id).getLane(index)
            edge_start.setdefault(edge_id, s_total if points else 0.0)
            append(np.asarray(lane.getShape(), dtype=np.float64), lane.getID())
            s_lane_end = s_total
            if i + 1 < len(edges):
                conn = conns.get(index)
                if conn is None:
                    raise NetworkError(
                        f"{self.path}: no connection from edge {edge_id!r} to {edges[i + 1]!r}"
                    )
                node = self._net.getEdge(edge_id).getToNode()
                if conn.getTLSID():
                    stop_lines.append(
                        StopLine(
                            conn.getTLSID(),
                            int(conn.getTLLinkIndex()),
                            s_lane_end,
                            lane.getID(),
                            node.getID(),
                        )
                    )
                via = conn.getViaLaneID()
                if via:
                    # internal lanes may be split in several pieces; follow them through
                    lane_obj = self._net.getLane(via)
                    while lane_obj is not None:
                        append(np.asarray(lane_obj.getShape(), dtype=np.float64), lane_obj.getID())
                        outs = lane_obj.getOutgoing()
                        nxt = outs[0].getViaLaneID() if outs else ""
                        lane_obj = self._net.getLane(nxt) if nxt else None
                junction_s.setdefault(node.getID(), s_lane_end)
        xy = np.concatenate(points, axis=0)
        seg = np.hypot(*np.diff(xy, axis=0).T)
        s = np.concatenate([[0.0], np.cumsum(seg)])
        return RouteGeometry(
            xy=xy,
            s=s,
            lanes=tuple(seg_lanes),
            stop_lines=tuple(stop_lines),
            junction_s=junction_s,
            edge_start_s=edge_start,
        )

    def tls_link(self, from_edge: str, to_edge: str) -> tuple[str, int] | None:
        """(tls id, link index) of the rightmost signalised connection between two edges."""
        conns = self._lanes_to(from_edge, to_edge)
        for index in sorted(conns):
            conn = conns[index]
            if conn.getTLSID():
                return str(conn.getTLSID()), int(conn.getTLLinkIndex())
        return None

    def lane_into(self, junction_lane: str, from_edge: str) -> int | None:
        """Index of the lane of ``from_edge`` whose connection runs through ``junction_lane``.

        A junction lane (``:J_4_0``) is the via lane of one connection, or a later piece of
        one (an internal junction splits a turn in two); ``None`` when ``from_edge`` has none.
        """
        if not self._net.hasEdge(from_edge):
            return None
        for lane in self._net.getEdge(from_edge).getLanes():
            for conn in lane.getOutgoing():
                via = conn.getViaLaneID()
                for _ in range(3):  # a turn is at most a few internal pieces
                    if not via:
                        break
                    if via == junction_lane:
                        return int(lane.getIndex())
                    nexts = [
                        c.getViaLaneID() or c.getToLane().getID()
                        for c in self._net.getLane(via).getOutgoing()
                    ]
                    via = next((n for n in nexts if n.startswith(":")), "")
        return None

    def route_length(self, edges: tuple[str, ...]) -> float:
        """Sum of edge lengths [m] (cheap; the polyline length is in :meth:`route_geometry`)."""
        return float(sum(self._net.getEdge(e).getLength() for e in edges))
