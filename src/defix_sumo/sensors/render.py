"""Colour pictures of rasters, for people: PNG files and the MCAP ``foxglove.CompressedImage``.

The network never sees these; they exist so a person (or Foxglove) can look at what the agent
saw. Channels are painted onto a dark background, static ground layers first, then lane markings,
then the dynamic channels in ``CHANNELS`` order, so actors and lights stay visible over the road.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import cv2
import numpy as np

from defix_sumo.sensors.raster_config import CHANNELS

PALETTE: dict[str, tuple[int, int, int]] = {
    "road": (70, 70, 70),
    "lane_boundaries": (200, 200, 200),
    "sidewalks_crosswalks": (150, 120, 90),
    "route": (40, 90, 200),
    "vehicles": (0, 200, 220),
    "pedestrians": (230, 60, 230),
    "light_red": (255, 30, 30),
    "light_yellow": (255, 220, 0),
    "light_green": (30, 220, 60),
    "ego": (255, 140, 0),
}
"""Channel name → RGB colour. Unknown channel names are drawn white."""

BACKGROUND_RGB: tuple[int, int, int] = (15, 15, 20)

_PAINT_LAST = ("lane_boundaries",)
"""Painted after the other static layers so markings stay visible where sidewalks touch them."""


def _paint_order(channel_names: Sequence[str]) -> list[int]:
    static_first = [k for k, n in enumerate(channel_names) if n in ("road", "sidewalks_crosswalks")]
    rest = [k for k in range(len(channel_names)) if k not in static_first]
    marks = [k for k in rest if channel_names[k] in _PAINT_LAST]
    return static_first + marks + [k for k in rest if k not in marks]


def _palette_lut(channel_names: tuple[str, ...]) -> tuple[np.ndarray, np.ndarray]:
    """Paint rank per channel ``[C, 1, 1]`` and the RGB of each rank ``[C + 1, 3]`` (0 = none)."""
    cached = _LUTS.get(channel_names)
    if cached is None:
        order = _paint_order(channel_names)
        ranks = np.zeros((len(channel_names), 1, 1), dtype=np.uint8)
        lut = np.empty((len(channel_names) + 1, 3), dtype=np.uint8)
        lut[0] = BACKGROUND_RGB
        for rank, k in enumerate(order, start=1):
            ranks[k] = rank
            lut[rank] = PALETTE.get(channel_names[k], (255, 255, 255))
        cached = _LUTS[channel_names] = (ranks, lut)
    return cached


_LUTS: dict[tuple[str, ...], tuple[np.ndarray, np.ndarray]] = {}


def colorize(raster: np.ndarray, channel_names: Sequence[str] = CHANNELS) -> np.ndarray:
    """Paint a ``[C, H, W]`` raster into an ``(H, W, 3)`` uint8 RGB image.

    Each pixel takes the colour of the last channel set there in paint order. Computed as the
    maximum paint rank over channels plus one palette lookup: one boolean-mask assignment per
    channel cost ~1 ms a 128 px frame, which evaluate pays every 10 steps for the MCAP camera.

    Args:
        raster: Channels-first raster; a pixel counts as set where its value is > 127 (so
            degraded or interpolated rasters still colour sensibly).
        channel_names: Name of each channel, in order (``len == C``).

    Returns:
        ``(H, W, 3)`` uint8 RGB.
    """
    raster = np.asarray(raster)
    if raster.ndim != 3 or raster.shape[0] != len(channel_names):
        raise ValueError(
            f"raster shape {raster.shape} does not match {len(channel_names)} channel names"
        )
    ranks, lut = _palette_lut(tuple(channel_names))
    top = np.max((raster > 127) * ranks, axis=0)
    return lut[top]


def encode_png(raster: np.ndarray, channel_names: Sequence[str] = CHANNELS) -> bytes:
    """PNG bytes of the colourised raster (for ``foxglove.CompressedImage``, format ``png``).

    OpenCV encodes BGR; the RGB picture is converted first so red lights stay red in Foxglove.
    """
    rgb = colorize(raster, channel_names)
    ok, buf = cv2.imencode(".png", cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
    if not ok:
        raise RuntimeError("cv2.imencode failed to encode the raster as PNG")
    return buf.tobytes()


def save_png(path: Path | str, raster: np.ndarray, channel_names: Sequence[str] = CHANNELS) -> Path:
    """Write the colourised raster as a PNG file (parent directories are created).

    Returns:
        The written path.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_bytes(encode_png(raster, channel_names))
    return path
