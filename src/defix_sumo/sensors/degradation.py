"""Sensor degradation: this project's stand-in for the paper's changing CARLA weather.

DeFIX trains under weather that changes during an episode so the learned features do not
over-fit one look of the world. A rasterised bird's-eye view has no rain or sun, so "weather"
becomes degradation of what the sensor reports, re-drawn every ``period_steps`` steps (20 by
default, i.e. every second at 20 Hz):

========== ===============================================================================
preset     effect
========== ===============================================================================
clear      nothing (the evaluation default)
jitter     actor positions get Gaussian noise (σ = 0.3 m) and headings σ = 0.03 rad, each step
dropout    10–20 % of the actors (rate drawn per period) vanish for the whole period
occlusion  a random rectangle (20–40 % of the side) is blanked in every channel but ``ego``
noise      salt-and-pepper: 1 % of the pixels of each channel but ``ego`` set to 0 or 255
mixed      milder versions of all four at once
========== ===============================================================================

The ego channel is never degraded: the agent always knows where it is. Everything is a pure
function of ``(seed, step)``: the same seed gives the same degradation for the same step,
whatever was asked before (a restored state replays identically). Degradation is meant for
training only; evaluation runs without it unless a config asks otherwise.
"""

from __future__ import annotations

import dataclasses
import zlib
from collections.abc import Sequence
from dataclasses import dataclass
from operator import attrgetter

import numpy as np

from defix_sumo.sensors.raster_config import CHANNELS
from defix_sumo.sim.state import ActorState, PrivilegedState


@dataclass(frozen=True, slots=True)
class DegradationParams:
    """Parameters of one preset (all zero = no degradation).

    Attributes:
        jitter_sigma_m: Std of the per-step position noise added to each actor [m].
        jitter_yaw_sigma_rad: Std of the per-step heading noise [rad].
        dropout_range: ``(low, high)`` fraction of actors removed; the rate is drawn once per
            period, and so is which actors go (an actor stays missing for the whole period, as a
            real detector misses an object for a while rather than flickering).
        occlusion_range: ``(low, high)`` side length of the blanked rectangle as a fraction of
            the raster side; size and place are drawn once per period.
        noise_prob: Fraction of pixels per channel flipped to 0 or 255, drawn each step.
    """

    jitter_sigma_m: float = 0.0
    jitter_yaw_sigma_rad: float = 0.0
    dropout_range: tuple[float, float] = (0.0, 0.0)
    occlusion_range: tuple[float, float] = (0.0, 0.0)
    noise_prob: float = 0.0

    @property
    def touches_state(self) -> bool:
        """Whether :meth:`SensorDegradation.apply_to_state` has anything to do."""
        return self.jitter_sigma_m > 0 or self.jitter_yaw_sigma_rad > 0 or self.dropout_range[1] > 0

    @property
    def touches_raster(self) -> bool:
        """Whether :meth:`SensorDegradation.apply_to_raster` has anything to do."""
        return self.occlusion_range[1] > 0 or self.noise_prob > 0


PRESETS: dict[str, DegradationParams] = {
    "clear": DegradationParams(),
    "jitter": DegradationParams(jitter_sigma_m=0.3, jitter_yaw_sigma_rad=0.03),
    "dropout": DegradationParams(dropout_range=(0.10, 0.20)),
    "occlusion": DegradationParams(occlusion_range=(0.20, 0.40)),
    "noise": DegradationParams(noise_prob=0.01),
    "mixed": DegradationParams(
        jitter_sigma_m=0.2,
        jitter_yaw_sigma_rad=0.02,
        dropout_range=(0.05, 0.10),
        occlusion_range=(0.15, 0.25),
        noise_prob=0.005,
    ),
}
"""Preset name → parameters (the registry; add entries here to make new presets available)."""

_TAG_PERIOD, _TAG_JITTER, _TAG_NOISE = 1, 2, 3

_ACTOR_FIELDS = tuple(f.name for f in dataclasses.fields(ActorState))
_GET_ACTOR = attrgetter(*_ACTOR_FIELDS)
_IX, _IY, _IYAW = (_ACTOR_FIELDS.index(n) for n in ("x", "y", "yaw"))


def _moved(actor: ActorState, dx: float, dy: float, dyaw: float) -> ActorState:
    """Copy of ``actor`` shifted by the jitter; ~5x cheaper than ``dataclasses.replace``."""
    values = list(_GET_ACTOR(actor))
    values[_IX] += dx
    values[_IY] += dy
    values[_IYAW] += dyaw
    return ActorState(*values)


@dataclass(frozen=True, slots=True)
class PeriodDraw:
    """What was drawn for one period: the preset and its per-period random parameters."""

    period: int
    preset: str
    params: DegradationParams
    dropout_rate: float
    occlusion_box: tuple[float, float, float, float]
    """``(row0, col0, height, width)`` as fractions of the raster size; zeros when none."""


class SensorDegradation:
    """Deterministic, periodically changing degradation of states and rasters.

    Call :meth:`apply_to_state` on the privileged state before rendering, then
    :meth:`apply_to_raster` on the rendered raster (it uses the step of the last state unless
    ``step`` is given).
    """

    def __init__(self, presets: Sequence[str] = ("clear",), seed: int = 0, period_steps: int = 20):
        """Create the degradation schedule.

        Args:
            presets: Names from :data:`PRESETS`; each period picks one uniformly at random.
            seed: Non-negative seed; everything derives from ``(seed, step)``.
            period_steps: Steps between re-draws of the preset and its parameters.
        """
        presets = tuple(presets)
        if not presets:
            raise ValueError("presets must not be empty (use ('clear',) for none)")
        unknown = [p for p in presets if p not in PRESETS]
        if unknown:
            raise KeyError(f"unknown degradation presets {unknown}; known: {sorted(PRESETS)}")
        if period_steps < 1:
            raise ValueError(f"period_steps must be >= 1, got {period_steps}")
        if seed < 0:
            raise ValueError(f"seed must be >= 0, got {seed}")
        self.presets = presets
        self.seed = int(seed)
        self.period_steps = int(period_steps)
        self._step = 0
        self._draw: PeriodDraw | None = None

    @property
    def enabled(self) -> bool:
        """False when every preset is ``clear`` (both apply methods then return their input)."""
        return any(PRESETS[p].touches_state or PRESETS[p].touches_raster for p in self.presets)

    def period_draw(self, step: int) -> PeriodDraw:
        """Return the preset and per-period parameters in force at ``step``."""
        period = max(0, int(step)) // self.period_steps
        if self._draw is not None and self._draw.period == period:
            return self._draw
        rng = np.random.default_rng([self.seed, _TAG_PERIOD, period])
        name = self.presets[int(rng.integers(len(self.presets)))]
        params = PRESETS[name]
        lo, hi = params.dropout_range
        rate = float(rng.uniform(lo, hi)) if hi > 0 else 0.0
        box = (0.0, 0.0, 0.0, 0.0)
        lo, hi = params.occlusion_range
        if hi > 0:
            h, w = rng.uniform(lo, hi, size=2)
            box = (float(rng.uniform(0, 1 - h)), float(rng.uniform(0, 1 - w)), float(h), float(w))
        self._draw = PeriodDraw(period, name, params, rate, box)
        return self._draw

    def preset_at(self, step: int) -> str:
        """Name of the preset in force at ``step`` (for logging)."""
        return self.period_draw(step).preset

    def _dropped(self, period: int, actor_id: str, rate: float) -> bool:
        # crc32, not hash(): Python's str hash is salted per process
        h = zlib.crc32(f"{self.seed}:{period}:{actor_id}".encode())
        return h / 4294967296.0 < rate

    def apply_to_state(self, state: PrivilegedState) -> PrivilegedState:
        """Drop and jitter actors as the current period's preset says.

        Returns:
            A new state (the input is untouched), or the same object when nothing applies.
        """
        self._step = state.step
        draw = self.period_draw(state.step)
        params = draw.params
        if not params.touches_state or not state.actors:
            return state
        actors: list[ActorState] = list(state.actors)
        if draw.dropout_rate > 0:
            actors = [
                a for a in actors if not self._dropped(draw.period, a.actor_id, draw.dropout_rate)
            ]
        if actors and (params.jitter_sigma_m > 0 or params.jitter_yaw_sigma_rad > 0):
            rng = np.random.default_rng([self.seed, _TAG_JITTER, max(0, state.step)])
            noise = rng.standard_normal((len(actors), 3))
            noise[:, :2] *= params.jitter_sigma_m
            noise[:, 2] *= params.jitter_yaw_sigma_rad
            actors = [
                _moved(a, dx, dy, dyaw)
                for a, (dx, dy, dyaw) in zip(actors, noise.tolist(), strict=True)
            ]
        return dataclasses.replace(state, actors=tuple(actors))

    def apply_to_raster(
        self,
        raster: np.ndarray,
        step: int | None = None,
        channel_names: Sequence[str] = CHANNELS,
    ) -> np.ndarray:
        """Occlude and add noise to a ``[C, H, W]`` raster as the current preset says.

        Args:
            raster: The rendered raster (not modified).
            step: Simulation step; defaults to the step of the last :meth:`apply_to_state`.
            channel_names: Channel names of ``raster`` (the ``ego`` channel is left intact).

        Returns:
            A degraded copy, or the input itself when nothing applies.
        """
        step = self._step if step is None else int(step)
        draw = self.period_draw(step)
        params = draw.params
        if not params.touches_raster:
            return raster
        out = raster.copy()
        keep = [k for k, n in enumerate(channel_names) if n == "ego"]
        saved = out[keep].copy() if keep else None
        c, h, w = out.shape
        r0, c0, bh, bw = draw.occlusion_box
        if bh > 0 and bw > 0:
            top, left = int(r0 * h), int(c0 * w)
            out[:, top : top + max(1, int(bh * h)), left : left + max(1, int(bw * w))] = 0
        if params.noise_prob > 0:
            rng = np.random.default_rng([self.seed, _TAG_NOISE, max(0, step)])
            flat = out.reshape(-1)
            n = int(rng.binomial(flat.size, params.noise_prob))
            idx = rng.integers(0, flat.size, size=n)
            flat[idx] = rng.integers(0, 2, size=n, dtype=np.uint8) * np.uint8(255)
        if saved is not None:
            out[keep] = saved
        return out
