"""The nearest point of a route polyline to the ego, searched among the segments near it.

The raster draws the route from the ego's projection on (``sensors/bev.py``). Where the sim's
own progress cannot place that projection (the waypoints' length is not the route's: the
interpolated waypoints cut corners by 1.3–8.5 m on all 9 ``long`` routes and 4 of the 32
``short`` ones), it is the nearest point over every segment of the route, each step: 434–871
segments on ``long``, 63–101 µs of an IL agent's 1.7–1.9 ms step
(``benchmarks/bench_route_projection.py``). :class:`NearestSegment` files the segments by the
grid cells their bounding boxes touch and searches only those in the 3 × 3 cells around the
query, with the very arithmetic of the full search on each; whenever a segment outside them
could be as near, it runs the full search. It returns the full search's segment and parameter,
always: the first of equally near segments, the same float parameter.
"""

from __future__ import annotations

import math

import numpy as np

_Block = tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray]
"""A block's segment indices and their start points, directions and squared lengths."""

CELL_M = 10.0
"""Side of a grid cell [m]: the 3 × 3 cells around the ego reach at least 10 m from it."""


class NearestSegment:
    """The nearest point of a polyline to a query point, as ``(segment, parameter)``.

    Args:
        xy: the polyline ``(N, 2+)``, world metres (columns after the second are ignored).
        cell_m: grid cell side [m].
    """

    def __init__(self, xy: np.ndarray, cell_m: float = CELL_M) -> None:
        pts = np.asarray(xy, dtype=np.float64)[:, :2]
        if len(pts) < 2:
            raise ValueError(f"a polyline needs at least 2 points, got {len(pts)}")
        self._a = pts[:-1]
        self._d = pts[1:] - self._a
        self._dd = np.maximum(np.einsum("ij,ij->i", self._d, self._d), 1e-12)
        self._cell = float(cell_m)
        lo = np.floor(np.minimum(pts[:-1], pts[1:]) / self._cell).astype(np.int64)
        hi = np.floor(np.maximum(pts[:-1], pts[1:]) / self._cell).astype(np.int64)
        cells: dict[tuple[int, int], list[int]] = {}
        for k, (x0, y0, x1, y1) in enumerate(np.hstack([lo, hi]).tolist()):
            for cx in range(x0, x1 + 1):
                for cy in range(y0, y1 + 1):
                    cells.setdefault((cx, cy), []).append(k)
        self._cells = cells
        self._blocks: dict[tuple[int, int], _Block] = {}

    def project(self, x: float, y: float) -> tuple[int, float]:
        """Segment index and parameter in [0, 1] of the point of the polyline nearest (x, y)."""
        p = np.array([x, y])
        cell = self._cell
        cx, cy = math.floor(x / cell), math.floor(y / cell)
        ids, a, d, dd = self._block(cx, cy)
        if len(ids):
            k, t, dist2 = _nearest(p, a, d, dd)
            # every segment outside the 3 × 3 cells lies at least `margin` from the query; half
            # of it leaves room for the rounding of the squared distances
            margin = min(x - (cx - 1) * cell, (cx + 2) * cell - x)
            margin = min(margin, y - (cy - 1) * cell, (cy + 2) * cell - y)
            if dist2 < 0.25 * margin * margin:
                return int(ids[k]), t
        k, t, _ = _nearest(p, self._a, self._d, self._dd)
        return k, t

    def _block(self, cx: int, cy: int) -> _Block:
        """The segments that touch the 3 × 3 cells around (cx, cy).

        Their indices (ascending) and their rows of the search's arrays, gathered once a block.
        """
        block = self._blocks.get((cx, cy))
        if block is None:
            found: set[int] = set()
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    found.update(self._cells.get((cx + dx, cy + dy), ()))
            ids = np.array(sorted(found), dtype=np.intp)
            block = (ids, self._a[ids], self._d[ids], self._dd[ids])
            self._blocks[(cx, cy)] = block
        return block


def nearest_full(xy: np.ndarray, x: float, y: float) -> tuple[int, float]:
    """The nearest point by the full search over every segment.

    What :class:`NearestSegment` returns, by definition; the raster's search before it.
    """
    pts = np.asarray(xy, dtype=np.float64)[:, :2]
    a, b = pts[:-1], pts[1:]
    d = b - a
    dd = np.maximum(np.einsum("ij,ij->i", d, d), 1e-12)
    k, t, _ = _nearest(np.array([x, y]), a, d, dd)
    return k, t


def _nearest(
    p: np.ndarray, a: np.ndarray, d: np.ndarray, dd: np.ndarray
) -> tuple[int, float, float]:
    tt = np.clip(np.einsum("ij,ij->i", p - a, d) / dd, 0.0, 1.0)
    proj = a + tt[:, None] * d
    dist2 = np.einsum("ij,ij->i", proj - p, proj - p)
    k = int(np.argmin(dist2))
    return k, float(tt[k]), float(dist2[k])
