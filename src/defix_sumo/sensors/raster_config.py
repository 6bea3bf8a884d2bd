"""Geometry and channel layout of the bird's-eye "camera" raster.

The DeFIX agents in CARLA look through a front camera; here they look at a rasterised bird's-eye
view centred on the ego. The view is *forward-looking*: the ego sits near the bottom edge, its
heading points up, its left is the image's left, so most pixels show what lies ahead (what a
front camera would show) and the few rows below the ego show what is right behind it.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from defix_sumo.config import AT_LEAST_0, AT_LEAST_1, POSITIVE, SHARE, Bound

CHANNELS: tuple[str, ...] = (
    "road",
    "lane_boundaries",
    "sidewalks_crosswalks",
    "route",
    "vehicles",
    "pedestrians",
    "light_red",
    "light_yellow",
    "light_green",
    "ego",
)
"""Channel order of every raster: channels-first ``uint8`` ``[C, H, W]`` with values 0 or 255."""

STATIC_CHANNELS: tuple[str, ...] = CHANNELS[:3]
"""Channels pre-rendered once per network (see :mod:`defix_sumo.sensors.static_map`)."""


def channel_index(name: str) -> int:
    """Index of a named channel in :data:`CHANNELS`, so callers never hard-code positions."""
    return CHANNELS.index(name)


@dataclass(frozen=True, slots=True)
class RasterConfig:
    """Size and scale of the raster.

    Attributes:
        size_px: Width and height of the square raster [px].
        m_per_px: Ground resolution [m/px]; 128 px at 0.4 m/px see ~43 m ahead, ~8 m behind and
            ±25 m sideways.
        ego_row_frac: Vertical position of the ego centre as a fraction of the height (0 = top).
        route_width_m: Drawn width of the route polyline [m] (about half a lane, so the route
            does not hide the lane boundaries).
        pedestrian_min_size_m: Pedestrians are drawn at least this long and wide [m]; a 0.5 m
            person would be about one pixel and vanish under any degradation.
        stop_line_thickness_px: Thickness of the stop lines in the light channels [px].
    """

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "size_px": AT_LEAST_1,
        "m_per_px": POSITIVE,
        "ego_row_frac": SHARE,
        "route_width_m": POSITIVE,
        "pedestrian_min_size_m": AT_LEAST_0,
        "stop_line_thickness_px": AT_LEAST_1,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    size_px: int = 128
    m_per_px: float = 0.4
    ego_row_frac: float = 0.85
    route_width_m: float = 2.0
    pedestrian_min_size_m: float = 1.0
    stop_line_thickness_px: int = 2

    def __post_init__(self) -> None:
        if self.size_px < 8:
            raise ValueError(f"size_px must be >= 8, got {self.size_px}")
        if self.m_per_px <= 0:
            raise ValueError(f"m_per_px must be > 0, got {self.m_per_px}")
        if not 0.0 <= self.ego_row_frac <= 1.0:
            raise ValueError(f"ego_row_frac must be in [0, 1], got {self.ego_row_frac}")

    @property
    def channels(self) -> tuple[str, ...]:
        """Channel names in output order (the module-level :data:`CHANNELS`)."""
        return CHANNELS

    @property
    def shape(self) -> tuple[int, int, int]:
        """Output shape ``(C, H, W)``."""
        return (len(CHANNELS), self.size_px, self.size_px)

    @property
    def ego_row(self) -> int:
        """Pixel row of the ego centre (pixel indices are pixel centres, as in OpenCV)."""
        return min(self.size_px - 1, int(self.ego_row_frac * self.size_px))

    @property
    def ego_col(self) -> int:
        """Pixel column of the ego centre."""
        return self.size_px // 2
