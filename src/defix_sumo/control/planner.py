"""Route following: dense waypoints, a monotonic progress index, near/far target points.

The paper interpolates the sparse route waypoints of the CARLA leaderboard to ~4 m spacing and
steers towards the nearest waypoint *ahead* of the ego; a far point (7.5–50 m ahead in the paper)
decides whether the ego is approaching a turn. Here the route arrives as the centre line of the
ego's driving lanes, which we resample uniformly by arc length.

Progress only moves forward, and the nearest-segment search looks a bounded window ahead of the
current index: routes that loop or pass the same junction twice would otherwise make the
projection jump to a later (or earlier) pass.
"""

from __future__ import annotations

import math
from bisect import bisect_left, bisect_right

import numpy as np

DEFAULT_SPACING_M = 4.0
"""Waypoint spacing of the paper's planner [m]."""
DEFAULT_NEAR_DISTANCE_M = 4.0
"""The near target is the first waypoint at least this far ahead of the ego's projection [m]."""
DEFAULT_FAR_DISTANCE_M = 20.0
"""Arc length ahead of the ego's projection of the far point used by the turn-speed rule [m]."""
DEFAULT_SEARCH_AHEAD_M = 30.0
"""How far ahead of the current index the projection may move in one update [m]."""
DEFAULT_SEARCH_BEHIND_M = 4.0
"""How far behind the current index the projection search starts (progress never drops) [m]."""
LANE_WIDTH_M = 3.5
"""Lateral shift of one lane change, as in the paper [m]."""


def to_ego_frame(points: np.ndarray, x: float, y: float, yaw: float) -> np.ndarray:
    """Express world points in the ego frame (x forward, y left).

    Args:
        points: (2,) or (N, 2) world coordinates [m].
        x: Ego centre x [m].
        y: Ego centre y [m].
        yaw: Ego heading, CCW from +x [rad].

    Returns:
        Array of the same shape, float64 [m].
    """
    p = np.asarray(points, dtype=np.float64)
    c, s = math.cos(yaw), math.sin(yaw)
    dx = p[..., 0] - x
    dy = p[..., 1] - y
    return np.stack([c * dx + s * dy, -s * dx + c * dy], axis=-1)


def point_to_ego_frame(px: float, py: float, x: float, y: float, yaw: float) -> tuple[float, float]:
    """Express one world point in the ego frame (x forward, y left) [m].

    :func:`to_ego_frame` for a single point in plain floats: the per-step loop calls this, and
    numpy's per-call overhead would dominate for one point.
    """
    c, s = math.cos(yaw), math.sin(yaw)
    dx = px - x
    dy = py - y
    return c * dx + s * dy, -s * dx + c * dy


class RoutePlanner:
    """Dense waypoints along a route polyline and the ego's progress on it."""

    def __init__(
        self,
        route_xy: np.ndarray,
        spacing_m: float = DEFAULT_SPACING_M,
        near_distance_m: float = DEFAULT_NEAR_DISTANCE_M,
        far_distance_m: float = DEFAULT_FAR_DISTANCE_M,
        search_ahead_m: float = DEFAULT_SEARCH_AHEAD_M,
        search_behind_m: float = DEFAULT_SEARCH_BEHIND_M,
    ) -> None:
        """Resample the route and place the ego at its start.

        Args:
            route_xy: (N, 2) polyline of the route centre line in the ego's driving lane [m],
                N >= 2. Consecutive duplicate points are dropped.
            spacing_m: Target waypoint spacing; the actual spacing is the largest value
                <= ``spacing_m`` that divides the route length evenly [m].
            near_distance_m: See :data:`DEFAULT_NEAR_DISTANCE_M`.
            far_distance_m: See :data:`DEFAULT_FAR_DISTANCE_M`.
            search_ahead_m: See :data:`DEFAULT_SEARCH_AHEAD_M`.
            search_behind_m: See :data:`DEFAULT_SEARCH_BEHIND_M`.
        """
        pts = np.asarray(route_xy, dtype=np.float64).reshape(-1, 2)
        if len(pts) >= 2:
            keep = np.ones(len(pts), dtype=bool)
            keep[1:] = np.linalg.norm(np.diff(pts, axis=0), axis=1) > 1e-6
            pts = pts[keep]
        if len(pts) < 2:
            raise ValueError("route_xy needs at least two distinct points")
        if spacing_m <= 0:
            raise ValueError("spacing_m must be positive")
        self.route_xy: np.ndarray = pts
        self.spacing_m = float(spacing_m)
        self.near_distance_m = float(near_distance_m)
        self.far_distance_m = float(far_distance_m)

        seg = np.diff(pts, axis=0)
        seg_len = np.linalg.norm(seg, axis=1)
        cum = np.concatenate([[0.0], np.cumsum(seg_len)])
        self.length_m = float(cum[-1])
        n_seg = max(1, math.ceil(self.length_m / self.spacing_m - 1e-9))
        s = np.linspace(0.0, self.length_m, n_seg + 1)
        self.s: np.ndarray = s
        """Arc length of every waypoint from the route start [m]."""
        self.waypoints: np.ndarray = np.stack(
            [np.interp(s, cum, pts[:, 0]), np.interp(s, cum, pts[:, 1])], axis=1
        )
        """(M, 2) resampled waypoints [m]."""
        # Heading = tangent of the original polyline at each waypoint (not the chord to the
        # next waypoint, which would cut corners of the original shape).
        seg_idx = np.clip(np.searchsorted(cum, s, side="right") - 1, 0, len(seg) - 1)
        self.headings: np.ndarray = np.arctan2(seg[seg_idx, 1], seg[seg_idx, 0])
        """(M,) route heading at each waypoint, CCW from +x [rad]."""
        # plain-float copies for the per-step scalar lookups (bisect beats numpy for one value)
        self._s_list: list[float] = s.tolist()
        self._wx: list[float] = self.waypoints[:, 0].tolist()
        self._wy: list[float] = self.waypoints[:, 1].tolist()
        self._seg_vec = np.diff(self.waypoints, axis=0)
        self._seg_len2 = np.maximum(np.einsum("ij,ij->i", self._seg_vec, self._seg_vec), 1e-12)
        self._ahead = max(1, math.ceil(search_ahead_m / (self.length_m / n_seg)))
        self._behind = max(0, math.ceil(search_behind_m / (self.length_m / n_seg)))
        self.reset()

    def reset(self, progress_m: float = 0.0) -> None:
        """Place the ego's projection at ``progress_m`` along the route (default: its start).

        Episodes that start mid-route (the RL mini-scenarios start 3–10 m before a failure
        spot) pass the start progress here, or call :meth:`localize`.
        """
        self.progress_m = float(np.clip(progress_m, 0.0, self.length_m))
        """Arc length of the ego's projection on the route (never decreases) [m]."""
        self._seg = int(
            np.clip(
                np.searchsorted(self.s, self.progress_m, side="right") - 1,
                0,
                len(self._seg_vec) - 1,
            )
        )
        self._last_xy: tuple[float, float] | None = None
        self.lateral_error_m = 0.0
        """Signed distance of the ego from the route at the last update (left positive) [m]."""

    def localize(self, ego_x: float, ego_y: float) -> float:
        """Search the *whole* route for the nearest point and restart progress there.

        For a ego placed anywhere on the route. On a route that passes the same place twice
        this picks the nearer pass (the first on ties); use ``reset(progress_m)`` when the
        intended pass is known.

        Returns:
            The new :attr:`progress_m` [m].
        """
        self.progress_m = 0.0
        self._seg = 0
        return self._advance(ego_x, ego_y, 0, len(self._seg_vec))

    def _project(
        self, ego_x: float, ego_y: float, lo: int, hi: int
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
        """Squared distances, segment parameters and offsets of the ego to segments lo..hi-1."""
        a = self.waypoints[lo:hi]
        v = self._seg_vec[lo:hi]
        px = ego_x - a[:, 0]
        py = ego_y - a[:, 1]
        t = np.clip((px * v[:, 0] + py * v[:, 1]) / self._seg_len2[lo:hi], 0.0, 1.0)
        dx = px - t * v[:, 0]
        dy = py - t * v[:, 1]
        return dx * dx + dy * dy, t, px, py

    @property
    def remaining_m(self) -> float:
        """Route length still ahead of the ego's projection [m]."""
        return max(0.0, self.length_m - self.progress_m)

    @property
    def index(self) -> int:
        """Index of the waypoint that starts the segment the ego is projected onto."""
        return self._seg

    def update(self, ego_x: float, ego_y: float) -> float:
        """Project the ego onto the route within the search window and advance progress.

        Calling it twice with the same position is harmless (idempotent), so both the world and
        the low-level controller may call it in a step.

        Returns:
            The new :attr:`progress_m` [m].
        """
        if (ego_x, ego_y) == self._last_xy:
            return self.progress_m  # same position as the last call: nothing can change
        self._last_xy = (ego_x, ego_y)
        lo = max(0, self._seg - self._behind)
        hi = min(len(self._seg_vec), self._seg + self._ahead + 1)
        return self._advance(ego_x, ego_y, lo, hi)

    def _advance(self, ego_x: float, ego_y: float, lo: int, hi: int) -> float:
        """Project onto segments lo..hi-1 and move progress forward to the nearest one."""
        d2, t, px, py = self._project(ego_x, ego_y, lo, hi)
        k = int(np.argmin(d2))
        seg = lo + k
        s_proj = float(self.s[seg] + t[k] * (self.s[seg + 1] - self.s[seg]))
        vx, vy = float(self._seg_vec[seg, 0]), float(self._seg_vec[seg, 1])
        norm = math.hypot(vx, vy)
        self.lateral_error_m = (vx * float(py[k]) - vy * float(px[k])) / max(norm, 1e-9)
        if s_proj >= self.progress_m:
            self.progress_m = s_proj
            self._seg = seg
        return self.progress_m

    def point_at(self, s_m: float) -> np.ndarray:
        """Route point at arc length ``s_m``, extrapolated along the end headings beyond the ends.

        Extrapolating keeps a target ahead of the ego near the goal, where the last waypoint
        would otherwise fall behind it and flip the steering error.
        """
        if s_m <= 0.0:
            h = self.headings[0]
            return self.waypoints[0] + s_m * np.array([math.cos(h), math.sin(h)])
        if s_m >= self.length_m:
            h = self.headings[-1]
            extra = s_m - self.length_m
            return self.waypoints[-1] + extra * np.array([math.cos(h), math.sin(h)])
        # np.interp's formula on plain floats: one value, so bisect beats numpy's call overhead
        sl = self._s_list
        j = min(bisect_right(sl, s_m) - 1, len(sl) - 2)
        f = (s_m - sl[j]) / (sl[j + 1] - sl[j])
        wx, wy = self._wx, self._wy
        return np.array([wx[j] + f * (wx[j + 1] - wx[j]), wy[j] + f * (wy[j + 1] - wy[j])])

    def heading_at(self, s_m: float) -> float:
        """Route heading at arc length ``s_m`` (that of the waypoint at or before it) [rad]."""
        i = int(np.clip(np.searchsorted(self.s, s_m, side="right") - 1, 0, len(self.s) - 1))
        return float(self.headings[i])

    def near_waypoint(self) -> np.ndarray:
        """Return the steering target: the first waypoint at least ``near_distance_m`` ahead.

        As in the authors' planner, which pops waypoints within 4 m of the ego and aims at the
        next one, the target distance saw-tooths between ``near_distance_m`` and
        ``near_distance_m + spacing``. Past the last waypoint the target is extrapolated.

        Returns:
            (2,) world coordinates [m] (a fresh array).
        """
        s_target = self.progress_m + self.near_distance_m
        i = bisect_left(self._s_list, s_target - 1e-9)
        if i >= len(self._s_list):
            return self.point_at(s_target)
        return np.array([self._wx[i], self._wy[i]])

    def far_waypoint(self) -> np.ndarray:
        """Return the point ``far_distance_m`` ahead along the route (turn-speed rule), (2,) [m]."""
        return self.point_at(self.progress_m + self.far_distance_m)

    @staticmethod
    def shifted(
        waypoint_xy: np.ndarray, lane_shift: int, ego_yaw: float, lane_width_m: float = LANE_WIDTH_M
    ) -> np.ndarray:
        """Shift a point by whole lanes perpendicular to the *ego's* heading.

        The paper defines the RL lane-change actions as the target waypoints shifted "±3.5 m with
        ±90° relative to the heading angle of the agent vehicle", i.e. relative to the ego, not
        to the road.

        Args:
            waypoint_xy: (2,) world point [m].
            lane_shift: +1 = one lane left, -1 = one lane right, 0 = unchanged.
            ego_yaw: Ego heading, CCW from +x [rad].
            lane_width_m: Shift per lane [m].

        Returns:
            (2,) shifted world point [m] (a fresh array).
        """
        p = np.array(waypoint_xy, dtype=np.float64)
        if lane_shift:
            d = lane_shift * lane_width_m
            p[0] -= d * math.sin(ego_yaw)
            p[1] += d * math.cos(ego_yaw)
        return p
