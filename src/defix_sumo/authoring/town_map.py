"""A labelled picture of a network: every edge id and junction id, to write routes against.

A route file names edges and junctions by id (docs/scenarios.md); this draws where each one is.
Drawn with OpenCV from the network's own geometry, north up, lanes grey, sidewalks light,
junctions as dots with their ids, each edge's id beside its right-hand side in its direction.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import sumolib

MARGIN_M = 45.0
"""Blank border around the network [m]: room for the labels of its outer edges."""
LABEL_OFFSET_M = 4.5
"""How far an edge's label sits to the right of the edge's centre line [m], so the two
directions of a street are labelled apart."""


def render_town_map(net_file: Path, out: Path, px_per_m: float = 1.6) -> Path:
    """Write ``out`` (PNG): the network with its edge and junction ids."""
    import cv2

    from defix_sumo.io_utils import atomic_write_bytes

    net = sumolib.net.readNet(str(net_file))
    (x0, y0), (x1, y1) = net.getBBoxXY()
    width = int((x1 - x0 + 2 * MARGIN_M) * px_per_m)
    height = int((y1 - y0 + 2 * MARGIN_M) * px_per_m)
    img = np.full((height, width, 3), 255, dtype=np.uint8)

    def px(x: float, y: float) -> tuple[int, int]:
        return (
            int(round((x - x0 + MARGIN_M) * px_per_m)),
            int(round((y1 - y + MARGIN_M) * px_per_m)),
        )

    edges = sorted(net.getEdges(), key=lambda e: e.getID())
    for edge in edges:
        for lane in edge.getLanes():
            walk = not lane.allows("passenger")
            colour = (225, 225, 225) if walk else (150, 150, 150)
            points = np.array([px(*p) for p in lane.getShape()], dtype=np.int32)
            thickness = max(1, int(round(lane.getWidth() * px_per_m * (0.5 if walk else 0.8))))
            cv2.polylines(img, [points], False, colour, thickness, cv2.LINE_AA)
    font = cv2.FONT_HERSHEY_SIMPLEX
    for edge in edges:
        shape = edge.getShape()
        (ax, ay), (bx, by) = shape[0], shape[-1]
        length = math.hypot(bx - ax, by - ay) or 1.0
        mx, my = (ax + bx) / 2, (ay + by) / 2
        nx, ny = (by - ay) / length, -(bx - ax) / length  # the right-hand normal
        x, y = px(mx + nx * LABEL_OFFSET_M, my + ny * LABEL_OFFSET_M)
        w, h = cv2.getTextSize(edge.getID(), font, 0.32, 1)[0]
        if abs(nx) > 0.5:  # a north-south edge: the label reads away from the line
            left = x if nx > 0 else x - w
        else:
            left = x - w // 2
        label = (left, y + h // 2)
        cv2.putText(img, edge.getID(), label, font, 0.32, (170, 60, 0), 1, cv2.LINE_AA)
    for node in sorted(net.getNodes(), key=lambda n: n.getID()):
        x, y = px(*node.getCoord())
        signal = node.getType() == "traffic_light"
        cv2.circle(img, (x, y), 5, (0, 0, 200) if signal else (40, 40, 40), -1, cv2.LINE_AA)
        cv2.putText(img, node.getID(), (x + 7, y - 7), font, 0.45, (0, 0, 0), 1, cv2.LINE_AA)
    ok, buf = cv2.imencode(".png", img)
    if not ok:
        raise RuntimeError(f"{out}: cannot encode the map as PNG")
    atomic_write_bytes(out, buf.tobytes())
    return out
