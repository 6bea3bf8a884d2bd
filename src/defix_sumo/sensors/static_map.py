"""Static layers of a SUMO network, rendered once into a world-aligned raster.

Drawing every lane of a town for every frame would cost milliseconds; cropping a pre-rendered
map with one ``cv2.warpAffine`` costs microseconds. This module reads the network with sumolib,
draws the three static channels (``road``, ``lane_boundaries``, ``sidewalks_crosswalks``) into
one ``(H, W, 3)`` image at the configured resolution, and collects the stop line of every
signalised incoming vehicle lane so :class:`~defix_sumo.sensors.bev.BevRasterizer` can colour
them by the current signal state.

Map pixel ``(col, row)`` is the world point ``(x0 + col * m, y1 - row * m)``: rows grow towards
−y so the map reads like a north-up picture. Pixel indices denote pixel centres (OpenCV's
convention for both drawing and ``warpAffine``).
"""

from __future__ import annotations

import hashlib
import os
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

_FORMAT_VERSION = 1
_SHIFT = 4
"""Sub-pixel bits for OpenCV drawing: vertices are fixed-point with 1/16 px precision."""
_SCALE = float(1 << _SHIFT)
_PAD_M = 10.0
"""Empty margin around the network's drawn extent [m]."""

_MEMORY_CACHE: dict[tuple[str, int, int, float], StaticMap] = {}


@dataclass(frozen=True)
class StaticMap:
    """Pre-rendered static layers of one network at one resolution.

    Attributes:
        layers: ``(H, W, 3)`` uint8, values 0/255; channel order ``road``, ``lane_boundaries``,
            ``sidewalks_crosswalks``. Packed in one image so one ``warpAffine`` crops all three.
        origin_xy: World coordinates ``(x0, y1)`` of the centre of map pixel ``(0, 0)``
            (the top-left pixel; ``y1`` is the map's largest y).
        m_per_px: Resolution [m/px].
        stop_lines: Incoming lane id → ``(2, 2)`` float array, the two world endpoints of the
            segment across the lane at its end (where SUMO vehicles wait for the signal).
    """

    layers: np.ndarray
    origin_xy: tuple[float, float]
    m_per_px: float
    stop_lines: dict[str, np.ndarray]

    def is_road(self, x: float, y: float) -> bool:
        """Whether the world point lies on the ``road`` layer (a vehicle lane or a junction).

        Sidewalks, verges and everything off the map are not road. Used to tell driving around
        an obstacle through another lane (on the road) from driving over the sidewalk (off it).
        """
        col = int(round((x - self.origin_xy[0]) / self.m_per_px))
        row = int(round((self.origin_xy[1] - y) / self.m_per_px))
        h, w = self.layers.shape[:2]
        return 0 <= row < h and 0 <= col < w and bool(self.layers[row, col, 0])

    def world_to_map_px(self, xy: np.ndarray) -> np.ndarray:
        """Map pixel coordinates ``(col, row)`` of world points ``(..., 2)``."""
        xy = np.asarray(xy, dtype=np.float64)
        out = np.empty_like(xy)
        out[..., 0] = (xy[..., 0] - self.origin_xy[0]) / self.m_per_px
        out[..., 1] = (self.origin_xy[1] - xy[..., 1]) / self.m_per_px
        return out


def _shape(points: Iterable[Sequence[float]]) -> np.ndarray:
    """Sumolib shape (possibly 3-D tuples) as an ``(N, 2)`` float array."""
    return np.array([(p[0], p[1]) for p in points], dtype=np.float64).reshape(-1, 2)


def _offset_polyline(pts: np.ndarray, offset: float) -> np.ndarray:
    """Polyline shifted sideways by ``offset`` metres (left positive), with mitred joints.

    Used for the lane edge lines; the miter is clamped so a sharp kink does not shoot a spike.
    """
    if len(pts) < 2:
        return pts.copy()
    seg = np.diff(pts, axis=0)
    seg_len = np.linalg.norm(seg, axis=1, keepdims=True)
    seg_dir = seg / np.maximum(seg_len, 1e-9)
    seg_left = np.stack([-seg_dir[:, 1], seg_dir[:, 0]], axis=1)
    normals = np.empty_like(pts)
    normals[0] = seg_left[0]
    normals[-1] = seg_left[-1]
    if len(pts) > 2:
        mid = seg_left[:-1] + seg_left[1:]
        mid_len = np.linalg.norm(mid, axis=1, keepdims=True)
        mid = mid / np.maximum(mid_len, 1e-9)
        cos_half = np.sum(mid * seg_left[1:], axis=1, keepdims=True)
        normals[1:-1] = mid / np.clip(cos_half, 0.5, None)
    return pts + offset * normals


class _Painter:
    """Draws world-coordinate geometry into one map channel with sub-pixel precision."""

    def __init__(self, layers: np.ndarray, origin_xy: tuple[float, float], m_per_px: float):
        self.layers = layers
        self.x0, self.y1 = origin_xy
        self.m = m_per_px

    def _px(self, xy: np.ndarray) -> np.ndarray:
        col = (xy[:, 0] - self.x0) / self.m
        row = (self.y1 - xy[:, 1]) / self.m
        return np.round(np.stack([col, row], axis=1) * _SCALE).astype(np.int32)

    def polygon(self, channel: int, xy: np.ndarray) -> None:
        if len(xy) >= 3:
            cv2.fillPoly(self.layers[channel], [self._px(xy)], 255, cv2.LINE_8, _SHIFT)

    def thick_polyline(self, channel: int, xy: np.ndarray, width_m: float) -> None:
        """Fill a strip of ``width_m`` along the polyline: one quad per segment plus joint discs.

        Quads instead of ``cv2.polylines(thickness=...)`` so lane ends stay square (round caps
        would bulge half a lane width past every stop line).
        """
        if len(xy) < 2:
            return
        half = 0.5 * width_m
        for a, b in zip(xy[:-1], xy[1:], strict=True):
            d = b - a
            n = float(np.hypot(d[0], d[1]))
            if n < 1e-6:
                continue
            left = np.array([-d[1], d[0]]) / n * half
            quad = np.array([a + left, b + left, b - left, a - left])
            cv2.fillConvexPoly(self.layers[channel], self._px(quad), 255, cv2.LINE_8, _SHIFT)
        radius = int(round(half / self.m * _SCALE))
        for p in self._px(xy[1:-1]):
            centre = (int(p[0]), int(p[1]))
            cv2.circle(self.layers[channel], centre, radius, 255, -1, cv2.LINE_8, _SHIFT)

    def line(self, channel: int, xy: np.ndarray, thickness_px: int = 1) -> None:
        if len(xy) >= 2:
            cv2.polylines(
                self.layers[channel], [self._px(xy)], False, 255, thickness_px, cv2.LINE_8, _SHIFT
            )


def render_static_map(net_file: Path | str, m_per_px: float) -> StaticMap:
    """Read a SUMO network and render its static layers (no caching; see :func:`load_static_map`).

    Args:
        net_file: A ``.net.xml`` (or ``.net.xml.gz``) file.
        m_per_px: Resolution [m/px].

    Returns:
        The rendered :class:`StaticMap`.
    """
    import sumolib  # local: only needed when a map is (re)built, not when loaded from cache

    net = sumolib.net.readNet(str(net_file), withInternal=True, withPedestrianConnections=True)

    road_strips: list[tuple[np.ndarray, float]] = []
    walk_strips: list[tuple[np.ndarray, float]] = []
    walk_polys: list[np.ndarray] = []
    boundary_lines: list[np.ndarray] = []
    for edge in net.getEdges(withInternal=True):
        function = edge.getFunction()
        for lane in edge.getLanes():
            pts = _shape(lane.getShape())
            width = float(lane.getWidth())
            if function == "walkingarea":
                walk_polys.append(pts)  # a walking area's "shape" is its outline polygon
            elif function == "crossing":
                walk_strips.append((pts, width))
            elif lane.allows("passenger"):
                road_strips.append((pts, width))
                if function == "":  # markings on normal edges only; junctions stay unmarked
                    boundary_lines.append(_offset_polyline(pts, 0.5 * width))
                    boundary_lines.append(_offset_polyline(pts, -0.5 * width))
            elif lane.allows("pedestrian"):
                walk_strips.append((pts, width))
    junction_polys = [
        _shape(node.getShape())
        for node in net.getNodes()
        if node.getType() != "dead_end" and len(node.getShape()) >= 3
    ]

    all_pts = [p for p, _ in road_strips + walk_strips] + walk_polys + junction_polys
    if not all_pts:
        raise ValueError(f"network {net_file} has no drawable lanes")
    stacked = np.concatenate(all_pts, axis=0)
    x0, y0 = stacked.min(axis=0) - _PAD_M
    x1, y1 = stacked.max(axis=0) + _PAD_M
    width_px = int(np.ceil((x1 - x0) / m_per_px)) + 1
    height_px = int(np.ceil((y1 - y0) / m_per_px)) + 1
    layers = np.zeros((3, height_px, width_px), dtype=np.uint8)
    painter = _Painter(layers, (float(x0), float(y1)), m_per_px)
    road, bounds, walk = 0, 1, 2
    for poly in junction_polys:
        painter.polygon(road, poly)
    for pts, width in road_strips:
        painter.thick_polyline(road, pts, width)
    for pts, width in walk_strips:
        painter.thick_polyline(walk, pts, width)
    for poly in walk_polys:
        painter.polygon(walk, poly)
    for line in boundary_lines:
        painter.line(bounds, line)

    stop_lines: dict[str, np.ndarray] = {}
    for tls in net.getTrafficLights():
        for in_lane, _out_lane, _link in tls.getConnections():
            lane_id = in_lane.getID()
            if lane_id in stop_lines or not in_lane.allows("passenger"):
                continue  # pedestrian links (walking area → crossing) have no stop line
            pts = _shape(in_lane.getShape())
            if len(pts) < 2:
                continue
            d = pts[-1] - pts[-2]
            d = d / max(float(np.hypot(d[0], d[1])), 1e-9)
            left = np.array([-d[1], d[0]]) * 0.5 * float(in_lane.getWidth())
            stop_lines[lane_id] = np.stack([pts[-1] + left, pts[-1] - left])

    return StaticMap(
        layers=np.ascontiguousarray(layers.transpose(1, 2, 0)),
        origin_xy=(float(x0), float(y1)),
        m_per_px=float(m_per_px),
        stop_lines=stop_lines,
    )


def _cache_file(net_file: Path, m_per_px: float, cache_dir: Path) -> Path:
    st = net_file.stat()
    key = f"{net_file.resolve()}|{st.st_mtime_ns}|{st.st_size}|{m_per_px:.6f}|{_FORMAT_VERSION}"
    digest = hashlib.sha1(key.encode()).hexdigest()[:16]
    return cache_dir / f"{net_file.name}.{m_per_px:g}mpp.{digest}.npz"


def _save_npz(path: Path, smap: StaticMap) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    ids = sorted(smap.stop_lines)
    lines = np.stack([smap.stop_lines[i] for i in ids]) if ids else np.zeros((0, 2, 2))
    tmp = path.with_name(path.name + f".{os.getpid()}.tmp.npz")
    np.savez_compressed(
        tmp,
        layers=smap.layers,
        origin_xy=np.asarray(smap.origin_xy),
        m_per_px=np.asarray(smap.m_per_px),
        stop_line_ids=np.asarray(ids, dtype=str),
        stop_lines=lines,
    )
    os.replace(tmp, path)  # atomic: parallel workers never read a half-written cache


def _load_npz(path: Path) -> StaticMap:
    with np.load(path, allow_pickle=False) as data:
        ids = [str(i) for i in data["stop_line_ids"]]
        lines = data["stop_lines"]
        return StaticMap(
            layers=np.ascontiguousarray(data["layers"]),
            origin_xy=(float(data["origin_xy"][0]), float(data["origin_xy"][1])),
            m_per_px=float(data["m_per_px"]),
            stop_lines={i: lines[k].astype(np.float64) for k, i in enumerate(ids)},
        )


def load_static_map(
    net_file: Path | str, m_per_px: float, cache_dir: Path | str | None = None
) -> StaticMap:
    """Return a network's static map, rendered at most once per process (and per cache dir).

    Looks in an in-memory cache keyed by (resolved path, mtime, size, m_per_px), then in
    ``cache_dir`` (an ``.npz`` whose name hashes the same key, so an edited network is
    re-rendered), and renders only when both miss. Rendering a town takes seconds (sumolib
    parsing dominates); every environment worker would otherwise repeat it.

    Args:
        net_file: The SUMO network.
        m_per_px: Resolution [m/px].
        cache_dir: Optional directory for the on-disk cache.

    Returns:
        The :class:`StaticMap` (shared; treat it as read-only).
    """
    net_path = Path(net_file)
    st = net_path.stat()
    key = (str(net_path.resolve()), st.st_mtime_ns, st.st_size, float(m_per_px))
    cached = _MEMORY_CACHE.get(key)
    if cached is not None:
        return cached
    smap: StaticMap | None = None
    disk: Path | None = None
    if cache_dir is not None:
        disk = _cache_file(net_path, m_per_px, Path(cache_dir))
        if disk.exists():
            try:
                smap = _load_npz(disk)
            except (OSError, ValueError, KeyError):
                smap = None  # corrupt or foreign file: rebuild and overwrite
    if smap is None:
        smap = render_static_map(net_path, m_per_px)
        if disk is not None:
            _save_npz(disk, smap)
    smap.layers.setflags(write=False)
    _MEMORY_CACHE[key] = smap
    return smap
