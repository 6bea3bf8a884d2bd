"""States of a drive kept for the policy classifier, with the facts its labels read.

Every ``every_n``-th step's sensors, with what the label rules read from ground truth (the
hazard the autopilot's rules would brake for). Why in ``runtime``: an evaluation can keep them
while it drives (``EvalJob.samples_dir``), so a drive the loop needs both as a score and as
classifier data runs once (``stage2.loop``); ``stage2.classifier_data`` labels them. Ground
truth goes into the labels only; the classifier reads the sensor arrays.
"""

from __future__ import annotations

import io
from pathlib import Path
from typing import Any

import numpy as np

from defix_sumo.agents.autopilot import AutopilotConfig, hazard_flags
from defix_sumo.io_utils import atomic_write_bytes
from defix_sumo.metrics.leaderboard import BLOCKED_SPEED_MPS as STANDSTILL_MPS
from defix_sumo.runtime.episode import StepRecord

STANDSTILL_KEEP_ONE_IN = 4
"""Of the sampled standstill states only one in this many is kept: the IL agent waits up to
180 s behind a stuck car, 360 samples of one view that would swamp every other state."""

LABEL_VEHICLE_RANGE_M = 20.0
"""Labels look this far ahead at standstill for the stuck actor the ego stands behind [m]. The
autopilot's own vehicle rule looks 10 m: the IL agent stops farther back than that behind a
stuck car (and a mini-scenario starts it 8–15 m behind), which the window label must still
call a failure's state. Moving, the range grows with speed as the autopilot's does."""

LABEL_HAZARD_RULES = AutopilotConfig(vehicle_min_range_m=LABEL_VEHICLE_RANGE_M)


class StateSampler:
    """Observer keeping every ``every_n``-th step's sensors and label facts."""

    def __init__(self, every_n: int = 10) -> None:
        if every_n < 1:
            raise ValueError(f"every_n must be >= 1, got {every_n}")
        self.every_n = every_n
        self._step = 0
        self._standstill = 0
        self.rows: dict[str, list[Any]] = {
            k: []
            for k in (
                "raster",
                "target",
                "speed_hist",
                "reward",
                "speed",
                "stuck_hazard",
                "hazard_role",
                "hazard_actor",
                "step",
            )
        }

    def __call__(self, rec: StepRecord) -> None:
        """Sample this step if it is on the grid (and not a thinned standstill)."""
        step = self._step
        self._step += 1
        if step % self.every_n:
            return
        speed = float(rec.state.ego.speed)
        if speed < STANDSTILL_MPS:
            self._standstill += 1
            if (self._standstill - 1) % STANDSTILL_KEEP_ONE_IN:
                return
        raster = rec.sensors.raster
        if raster is None and rec.render_raster is not None:
            raster = rec.render_raster()
        if raster is None:
            return
        hazard = hazard_flags(rec.state, LABEL_HAZARD_RULES)
        stuck = bool(hazard["is_stuck_vehicle_hazard"])
        r = self.rows
        r["raster"].append(np.asarray(raster, np.uint8))
        r["target"].append(np.asarray(rec.sensors.target_ego, np.float32))
        r["speed_hist"].append(np.asarray(rec.sensors.speed_history, np.float32))
        r["reward"].append(float(rec.reward))
        r["speed"].append(speed)
        r["stuck_hazard"].append(stuck)
        r["hazard_role"].append(str(hazard["vehicle_role"]) if stuck else "")
        r["hazard_actor"].append(str(hazard["vehicle_id"]) if stuck else "")
        r["step"].append(step)

    def arrays(self) -> dict[str, np.ndarray]:
        """The samples as arrays (``raster`` ``[N, C, H, W]`` uint8, ...)."""
        out: dict[str, np.ndarray] = {}
        for k, v in self.rows.items():
            if k in ("hazard_role", "hazard_actor"):
                out[k] = np.asarray(v, dtype=str)
            elif k == "raster":
                out[k] = np.stack(v) if v else np.zeros((0, 1, 1, 1), np.uint8)
            else:
                out[k] = np.asarray(v)
        return out

    def save(self, path: Path, route_id: str, seed: int) -> int:
        """Write the samples to a compressed ``.npz`` atomically; returns how many."""
        arrays: dict[str, Any] = self.arrays()
        arrays.update(route_id=np.asarray(route_id), seed=np.asarray(seed))
        buf = io.BytesIO()
        np.savez_compressed(buf, **arrays)
        atomic_write_bytes(Path(path), buf.getvalue())
        return len(arrays["reward"])
