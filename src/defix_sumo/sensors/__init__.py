"""Sensors: the bird's-eye "camera" that replaces CARLA's front camera, and its degradation.

* :class:`BevRasterizer` renders a :class:`~defix_sumo.sim.state.PrivilegedState` into an
  ego-centred, heading-up ``uint8`` raster ``[C, H, W]`` (values 0/255) with the named channels of
  :data:`CHANNELS`; static layers come pre-rendered from :func:`load_static_map`.
* :class:`SensorDegradation` is the paper's changing weather: presets of :data:`PRESETS`
  (``clear``, ``jitter``, ``dropout``, ``occlusion``, ``noise``, ``mixed``; see
  :mod:`defix_sumo.sensors.degradation` for what each does) re-drawn every 20 steps,
  deterministic per seed; off (``clear``) at evaluation.
* :func:`colorize`, :func:`save_png` and :func:`encode_png` turn rasters into RGB pictures for
  people and the MCAP ``foxglove.CompressedImage`` log.

Pure numpy/OpenCV: nothing here imports torch.

Owns: :mod:`.bev`, :mod:`.static_map`, :mod:`.route_projection`, :mod:`.raster_config`,
:mod:`.degradation` and :mod:`.render`.

May import: ``sim`` (the state it draws) and the foundation modules. Never ``agents`` or above:
a sensor is the same for every agent (``tests/test_layers.py``).
"""

from defix_sumo.sensors.bev import SIGNAL_CHANNELS, BevRasterizer
from defix_sumo.sensors.degradation import (
    PRESETS,
    DegradationParams,
    PeriodDraw,
    SensorDegradation,
)
from defix_sumo.sensors.raster_config import CHANNELS, STATIC_CHANNELS, RasterConfig, channel_index
from defix_sumo.sensors.render import PALETTE, colorize, encode_png, save_png
from defix_sumo.sensors.static_map import StaticMap, load_static_map, render_static_map

__all__ = [
    "CHANNELS",
    "PALETTE",
    "PRESETS",
    "SIGNAL_CHANNELS",
    "STATIC_CHANNELS",
    "BevRasterizer",
    "DegradationParams",
    "PeriodDraw",
    "RasterConfig",
    "SensorDegradation",
    "StaticMap",
    "channel_index",
    "colorize",
    "encode_png",
    "load_static_map",
    "render_static_map",
    "save_png",
]
