"""The bird's-eye "camera": an ego-centred, heading-up raster of the privileged state.

It stands in for CARLA's front camera: only what a camera could see is drawn (road layout,
actors' current footprints, the lamps' colours at the stop lines, the route the navigation
shows), never privileged labels such as scenario roles, hazard flags or future positions.

Per frame: one ``cv2.warpAffine`` crops and rotates the three pre-rendered static layers at once
(they are packed into one 3-channel image), then dynamic layers are drawn directly in ego pixel
coordinates: all actor corners are transformed in one vectorised step, then one
``cv2.fillConvexPoly`` per actor (one polygon per call: several overlapping polygons in a single
``fillPoly`` call leave holes where they overlap).
"""

from __future__ import annotations

import math
from itertools import chain
from operator import attrgetter
from pathlib import Path

import cv2
import numpy as np

from defix_sumo.sensors.raster_config import CHANNELS, RasterConfig, channel_index
from defix_sumo.sensors.route_projection import NearestSegment
from defix_sumo.sensors.static_map import StaticMap, load_static_map
from defix_sumo.sim.state import EgoState, PrivilegedState

_SHIFT = 4
_SCALE = float(1 << _SHIFT)

_ROUTE = channel_index("route")
_VEHICLES = channel_index("vehicles")
_PEDESTRIANS = channel_index("pedestrians")
_RED = channel_index("light_red")
_YELLOW = channel_index("light_yellow")
_GREEN = channel_index("light_green")
_EGO = channel_index("ego")
_ACTOR_FIELDS = attrgetter("x", "y", "yaw", "length", "width")
if not (_ROUTE + 1 == _VEHICLES < _PEDESTRIANS < _RED < _EGO == len(CHANNELS) - 1):
    # render() keeps the layers that follow the ego's pose (channels below the vehicles, and
    # the ego's) apart from those that follow the other actors and the lights (the ones between)
    raise ImportError(
        f"bev.py expects the channel order road..route, actors, lights, ego: {CHANNELS}"
    )

SIGNAL_CHANNELS: dict[str, tuple[int, ...]] = {
    "r": (_RED,),
    "R": (_RED,),
    "y": (_YELLOW,),
    "Y": (_YELLOW,),
    "g": (_GREEN,),
    "G": (_GREEN,),
    "u": (_RED, _YELLOW),
}
"""SUMO signal character → light channels lit. ``u`` (red-yellow) lights both lamps, as a real
signal head does; ``o``/``O`` (off/blinking) and ``s`` (stop sign) light none."""


class BevRasterizer:
    """Renders :class:`PrivilegedState` into a ``[C, H, W]`` uint8 raster (see ``CHANNELS``).

    Pixel geometry: the ego centre is at ``(config.ego_row, config.ego_col)``; a point ``a``
    metres ahead and ``b`` metres to the ego's left is at row ``ego_row - a / m_per_px`` and
    column ``ego_col - b / m_per_px``.
    """

    def __init__(
        self,
        net_file: Path | str,
        config: RasterConfig | None = None,
        cache_dir: Path | str | None = None,
    ) -> None:
        """Load (or render once and cache) the network's static layers.

        Args:
            net_file: The SUMO network the states come from.
            config: Raster geometry; defaults to :class:`RasterConfig`'s defaults.
            cache_dir: Optional on-disk cache of the static map (see ``load_static_map``).
        """
        config = config or RasterConfig()
        self._init(load_static_map(net_file, config.m_per_px, cache_dir), config)

    @classmethod
    def from_static_map(cls, static_map: StaticMap, config: RasterConfig) -> BevRasterizer:
        """Build a rasterizer over an already loaded map (its resolution must match the config)."""
        obj = cls.__new__(cls)
        obj._init(static_map, config)
        return obj

    def _init(self, static_map: StaticMap, config: RasterConfig) -> None:
        if abs(static_map.m_per_px - config.m_per_px) > 1e-9:
            raise ValueError(
                f"static map is at {static_map.m_per_px} m/px, config wants {config.m_per_px}"
            )
        self.config = config
        self.static_map = static_map
        self._size = config.size_px
        self._inv_m = 1.0 / config.m_per_px
        self._cx = float(config.ego_col)
        self._cy = float(config.ego_row)
        ids = sorted(static_map.stop_lines)
        self._stop_index = {lane_id: k for k, lane_id in enumerate(ids)}
        self._stop_xy = (
            np.stack([static_map.stop_lines[i] for i in ids])
            if ids
            else np.zeros((0, 2, 2), dtype=np.float64)
        )
        self._route_key: int | None = None
        self._route_xy = np.zeros((0, 2))
        self._route_cum = np.zeros(0)
        self._route_nearest: NearestSegment | None = None
        self._view_radius_m = math.hypot(self._size, self._size) * config.m_per_px
        self._pose: tuple[object, ...] | None = None
        """The last frame's ego pose and route position (its view matrix' bytes, the route
        array's identity, progress and length, the ego's size): an ego standing behind a stuck
        car keeps it for up to the 180 s blocked timer, half of an IL evaluation's steps, and its
        static, route and ego layers are then the last frame's, pixel for pixel."""
        self._pose_layers = np.zeros((_VEHICLES, self._size, self._size), np.uint8)
        self._pose_ego = np.zeros((self._size, self._size), np.uint8)

    @property
    def channel_names(self) -> tuple[str, ...]:
        """Channel names in output order."""
        return CHANNELS

    # -- geometry -------------------------------------------------------------------------------

    def _world_to_px_matrix(self, ego: EgoState) -> np.ndarray:
        """``2×3`` affine taking world ``(x, y, 1)`` to ego-view pixel ``(col, row)``."""
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        k = self._inv_m
        # col = cx - left/m, row = cy - ahead/m; ahead = d·(c, s), left = d·(-s, c)
        a00, a01, a10, a11 = k * s, -k * c, -k * c, -k * s
        x, y = ego.x, ego.y
        return np.array(
            [
                [a00, a01, self._cx - a00 * x - a01 * y],
                [a10, a11, self._cy - a10 * x - a11 * y],
            ]
        )

    def world_to_pixel(self, ego: EgoState, xy: np.ndarray) -> np.ndarray:
        """Ego-view pixel coordinates ``(col, row)`` (float) of world points ``(..., 2)``.

        Exposed so other layers (e.g. logging a target waypoint) use the same geometry.
        """
        m = self._world_to_px_matrix(ego)
        xy = np.asarray(xy, dtype=np.float64)
        return xy @ m[:, :2].T + m[:, 2]

    # -- rendering ------------------------------------------------------------------------------

    def render(
        self,
        state: PrivilegedState,
        route_xy: np.ndarray | None = None,
        out: np.ndarray | None = None,
    ) -> np.ndarray:
        """Rasterise one state.

        Args:
            state: The world step; the view follows ``state.ego``.
            route_xy: The ego's route as an ``(N, 2)`` world polyline, or ``None``. Only the part
                from the ego's projection on is drawn. Pass the same array object every step:
                its cumulative lengths are cached by identity.
            out: Optional ``uint8`` C-contiguous ``(C, H, W)`` buffer to render into (it is
                overwritten), for callers that write straight into a replay buffer.

        Returns:
            ``uint8`` array ``(C, H, W)`` with values 0/255, channels as in ``CHANNELS``.
        """
        size = self._size
        if out is None:
            out = np.empty((len(CHANNELS), size, size), dtype=np.uint8)
        elif out.shape != (len(CHANNELS), size, size) or out.dtype != np.uint8:
            raise ValueError(f"out must be uint8 {(len(CHANNELS), size, size)}, got {out.shape}")
        elif not out.flags.c_contiguous:
            raise ValueError("out must be C-contiguous (OpenCV draws into its channel views)")
        ego = state.ego
        m = self._world_to_px_matrix(ego)
        pose = (
            m.tobytes(),
            None if route_xy is None else (id(route_xy), len(route_xy)),
            state.route_progress_m,
            state.route_length_m,
            ego.length,
            ego.width,
        )
        if pose == self._pose:  # the ego has not moved: its layers are the last frame's
            out[:_VEHICLES] = self._pose_layers
            out[_VEHICLES:_EGO] = 0
            out[_EGO] = self._pose_ego
        else:
            out[3:] = 0  # the static channels 0..2 are fully overwritten by the warp
            self._draw_static(out, m)
            if route_xy is not None and len(route_xy) >= 2:
                self._draw_route(out[_ROUTE], state, route_xy, m)
            self._draw_box(out[_EGO], m, ego.x, ego.y, ego.yaw, ego.length, ego.width)
            self._pose = pose
            self._pose_layers = out[:_VEHICLES].copy()
            self._pose_ego = out[_EGO].copy()
        if state.signal_states:
            self._draw_lights(out, state.signal_states, m)
        if state.actors:
            self._draw_actors(out, state, m)
        return out

    def _draw_static(self, out: np.ndarray, m: np.ndarray) -> None:
        # map px → world → view px, composed into one affine; one warp for all three layers,
        # then cv2.split straight into the output's channel views (cheaper than a transpose copy)
        x0, y1 = self.static_map.origin_xy
        mpp = self.static_map.m_per_px
        a00, a01, a10, a11 = m[0, 0] * mpp, -m[0, 1] * mpp, m[1, 0] * mpp, -m[1, 1] * mpp
        mm = np.array(
            [
                [a00, a01, m[0, 0] * x0 + m[0, 1] * y1 + m[0, 2]],
                [a10, a11, m[1, 0] * x0 + m[1, 1] * y1 + m[1, 2]],
            ]
        )
        crop = cv2.warpAffine(
            self.static_map.layers,
            mm,
            (self._size, self._size),
            flags=cv2.INTER_NEAREST,
            borderMode=cv2.BORDER_CONSTANT,
            borderValue=0,
        )
        cv2.split(crop, [out[0], out[1], out[2]])

    def _draw_box(
        self,
        img: np.ndarray,
        m: np.ndarray,
        x: float,
        y: float,
        yaw: float,
        length: float,
        width: float,
    ) -> None:
        c, s = math.cos(yaw), math.sin(yaw)
        hl, hw = 0.5 * length, 0.5 * width
        fx, fy, lx, ly = c * hl, s * hl, -s * hw, c * hw
        corners = np.array(
            [
                [x + fx + lx, y + fy + ly],
                [x + fx - lx, y + fy - ly],
                [x - fx - lx, y - fy - ly],
                [x - fx + lx, y - fy + ly],
            ]
        )
        px = np.rint((corners @ m[:, :2].T + m[:, 2]) * _SCALE).astype(np.int32)
        cv2.fillConvexPoly(img, px, 255, cv2.LINE_8, _SHIFT)

    def _draw_actors(self, out: np.ndarray, state: PrivilegedState, m: np.ndarray) -> None:
        actors = state.actors
        n = len(actors)
        params = np.fromiter(
            chain.from_iterable(map(_ACTOR_FIELDS, actors)), np.float64, count=5 * n
        ).reshape(n, 5)
        # centres in view pixels; cull before any per-corner work: an actor whose centre is
        # farther outside the image than its half-diagonal cannot touch it
        centre = params[:, :2] @ m[:, :2].T + m[:, 2]
        reach = (params[:, 3] + params[:, 4]) * (0.5 * self._inv_m) + 2.0
        lo = centre.min(axis=1) + reach
        hi = centre.max(axis=1) - reach
        visible = np.flatnonzero((lo > 0.0) & (hi < self._size))
        if not len(visible):
            return
        vis = visible.tolist()
        is_ped = [actors[k].kind == "pedestrian" for k in vis]
        p = params[visible]
        half = p[:, 3:5] * (0.5 * self._inv_m)  # (half length, half width) [px]
        if any(is_ped):
            half[is_ped] = np.maximum(
                half[is_ped], 0.5 * self.config.pedestrian_min_size_m * self._inv_m
            )
        # the actor's forward / left unit vectors in the view: with rel = yaw - ego yaw,
        # forward → (-sin rel, -cos rel) and left → (-cos rel, sin rel) in (col, row)
        rel = p[:, 2] - state.ego.yaw
        sr, cr = np.sin(rel), np.cos(rel)
        fc, fr = -sr * half[:, 0], -cr * half[:, 0]
        lc, lr = -cr * half[:, 1], sr * half[:, 1]
        cc, rr = centre[visible, 0], centre[visible, 1]
        # corners front-left, front-right, rear-right, rear-left
        corners = np.empty((len(vis), 4, 2))
        corners[:, 0, 0], corners[:, 0, 1] = cc + fc + lc, rr + fr + lr
        corners[:, 1, 0], corners[:, 1, 1] = cc + fc - lc, rr + fr - lr
        corners[:, 2, 0], corners[:, 2, 1] = cc - fc - lc, rr - fr - lr
        corners[:, 3, 0], corners[:, 3, 1] = cc - fc + lc, rr - fr + lr
        pts = np.rint(corners * _SCALE).astype(np.int32)
        veh_img, ped_img = out[_VEHICLES], out[_PEDESTRIANS]
        for poly, ped in zip(pts, is_ped, strict=True):
            # vehicles and static obstacles share the vehicles channel (both block the lane)
            cv2.fillConvexPoly(ped_img if ped else veh_img, poly, 255, cv2.LINE_8, _SHIFT)

    def _route_cumlen(self, route_xy: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        if self._route_key != id(route_xy) or len(self._route_xy) != len(route_xy):
            xy = np.asarray(route_xy, dtype=np.float64)[:, :2]
            seg = np.hypot(*np.diff(xy, axis=0).T)
            self._route_xy = xy
            self._route_cum = np.concatenate([[0.0], np.cumsum(seg)])
            self._route_key = id(route_xy)
            self._route_nearest = None
        return self._route_xy, self._route_cum

    def _draw_route(
        self, img: np.ndarray, state: PrivilegedState, route_xy: np.ndarray, m: np.ndarray
    ) -> None:
        xy, cum = self._route_cumlen(route_xy)
        ego = state.ego
        if state.route_length_m > 0.0 and abs(cum[-1] - state.route_length_m) < 1.0:
            # the sim's own progress: unambiguous where the route passes the same place twice
            s0 = min(max(state.route_progress_m, 0.0), cum[-1])
            i = int(np.clip(np.searchsorted(cum, s0, side="right") - 1, 0, len(xy) - 2))
            t = (s0 - cum[i]) / max(cum[i + 1] - cum[i], 1e-9)
        else:
            # the nearest point of the whole route (sensors/route_projection.py: searched near
            # the ego, the full search's answer)
            if self._route_nearest is None:
                self._route_nearest = NearestSegment(xy)
            i, t = self._route_nearest.project(ego.x, ego.y)
            s0 = cum[i] + t * (cum[i + 1] - cum[i])
        start = xy[i] + t * (xy[i + 1] - xy[i])
        # only the stretch that can still be in view (OpenCV clips the rest for free)
        j = int(np.searchsorted(cum, s0 + self._view_radius_m, side="right")) + 1
        ahead = np.vstack([start[None], xy[i + 1 : j]])
        if len(ahead) < 2:
            return
        px = np.rint((ahead @ m[:, :2].T + m[:, 2]) * _SCALE).astype(np.int32)
        thickness = max(1, int(round(self.config.route_width_m * self._inv_m)))
        cv2.polylines(img, [px], False, 255, thickness, cv2.LINE_8, _SHIFT)

    def _draw_lights(self, out: np.ndarray, signals: dict[str, str], m: np.ndarray) -> None:
        index = self._stop_index
        lanes = [
            (index[lane], ch)
            for lane, ch in signals.items()
            if lane in index and ch in SIGNAL_CHANNELS
        ]
        if not lanes:
            return
        seg = self._stop_xy[[k for k, _ in lanes]]  # (N, 2, 2)
        px = np.rint((seg @ m[:, :2].T + m[:, 2]) * _SCALE).astype(np.int32)
        hi = int(self._size * _SCALE)
        lo_c, hi_c = px[:, :, 0].min(axis=1), px[:, :, 0].max(axis=1)
        lo_r, hi_r = px[:, :, 1].min(axis=1), px[:, :, 1].max(axis=1)
        visible = np.flatnonzero((hi_c >= 0) & (lo_c <= hi) & (hi_r >= 0) & (lo_r <= hi))
        if not len(visible):
            return
        thickness = self.config.stop_line_thickness_px
        for k, ((c0, r0), (c1, r1)) in zip(visible.tolist(), px[visible].tolist(), strict=True):
            for channel in SIGNAL_CHANNELS[lanes[k][1]]:
                cv2.line(out[channel], (c0, r0), (c1, r1), 255, thickness, cv2.LINE_8, _SHIFT)
