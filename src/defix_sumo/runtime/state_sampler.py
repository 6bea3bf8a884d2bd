"""States of a drive kept for the policy classifier, with the facts its labels read.

Every ``every_n``-th step's sensors, with what the label rules read from ground truth: the
scenario actor the ego faces (:func:`scenario_hazard`: the hazard the autopilot's rules brake
for, or a scenario car crossing the ego's path) and its kind. Why in ``runtime``: an evaluation
can keep them while it drives (``EvalJob.samples_dir``), so a drive the loop needs both as a
score and as classifier data runs once (``stage2.loop``); ``stage2.classifier_data`` labels
them. Ground truth goes into the labels only; the classifier reads the sensor arrays.
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import Any

import numpy as np

from defix_sumo.agents.autopilot import AutopilotConfig, hazard_flags, segments_intersect
from defix_sumo.io_utils import atomic_write_bytes
from defix_sumo.metrics.leaderboard import BLOCKED_SPEED_MPS as STANDSTILL_MPS
from defix_sumo.runtime.episode import StepRecord
from defix_sumo.sim.state import BACKGROUND_ROLE, ActorState, PrivilegedState

STANDSTILL_KEEP_ONE_IN = 4
"""Of the sampled standstill states only one in this many is kept: the IL agent waits up to
180 s behind a stuck car, 360 samples of one view that would swamp every other state."""

LABEL_VEHICLE_RANGE_M = 20.0
"""Labels look this far ahead at standstill for the stuck actor the ego stands behind [m]. The
autopilot's own vehicle rule looks 10 m: the IL agent stops farther back than that behind a
stuck car (and a mini-scenario starts it 8–15 m behind), which the window label must still
call a failure's state. Moving, the range grows with speed as the autopilot's does."""

LABEL_HAZARD_RULES = AutopilotConfig(vehicle_min_range_m=LABEL_VEHICLE_RANGE_M)

CROSSING_HORIZON_S = 3.0
"""How far ahead in time the crossing rule draws both paths [s]: the autopilot's vehicle headway
(``AutopilotConfig.vehicle_headway_s``), so a runner is a hazard as early as a car ahead is."""
CROSSING_MIN_REACH_M = 15.0
"""The shortest ego path the crossing rule draws [m]: a junction's width, so a runner is seen
crossing while the ego waits at or creeps up to the junction."""
CROSSING_ACTOR_MIN_REACH_M = 5.0
"""The shortest path drawn ahead of a crossing actor [m], so one that has stopped on the ego's
path (a runner that braked mid-junction) still crosses it."""


def scenario_hazard(state: PrivilegedState, flags: dict[str, Any]) -> tuple[str, str]:
    """The scenario actor the ego is facing now, as ``(role, actor_id)``, or ``("", "")``.

    Three ground-truth tests, in order, each for an actor a scenario spawned (role not
    ``background``):

    * the expert's vehicle rule fired for it (a stuck vehicle or obstacle, a leading car that
      brakes): the car ahead in the ego's lane;
    * the expert's walker rule fired for it (a jaywalker on or stepping onto the ego's path);
    * its path over the next ``CROSSING_HORIZON_S`` crosses the ego's (a red-light runner, a
      car turning across the ego's lane): the expert's rules ignore crossing traffic (SUMO's
      drivers yield to the ego), so without this test no label could name a runner's states.

    Labels only: the classifier reads the sensors, where the same actor is in the raster.
    """
    role = str(flags.get("vehicle_role", ""))
    if flags.get("vehicle_id") and role not in ("", BACKGROUND_ROLE):
        return role, str(flags["vehicle_id"])
    role = str(flags.get("pedestrian_role", ""))
    if flags.get("pedestrian_id") and role not in ("", BACKGROUND_ROLE):
        return role, str(flags["pedestrian_id"])
    crossing = _crossing_actor(state)
    if crossing is not None:
        return crossing.role, crossing.actor_id
    return "", ""


def _crossing_actor(state: PrivilegedState) -> ActorState | None:
    """The nearest scenario vehicle whose path segment crosses the ego's (see above)."""
    ego = state.ego
    cy, sy = math.cos(ego.yaw), math.sin(ego.yaw)
    reach = max(CROSSING_MIN_REACH_M, CROSSING_HORIZON_S * max(0.0, ego.speed))
    ax, ay = ego.x + 0.5 * ego.length * cy, ego.y + 0.5 * ego.length * sy
    best: ActorState | None = None
    best_d2 = math.inf
    for a in state.actors:
        if a.kind != "vehicle" or a.role == BACKGROUND_ROLE:
            continue
        d2 = (a.x - ego.x) ** 2 + (a.y - ego.y) ** 2
        a_reach = max(CROSSING_ACTOR_MIN_REACH_M, CROSSING_HORIZON_S * max(0.0, a.speed))
        if d2 >= best_d2 or d2 > (reach + a_reach + a.length) ** 2:
            continue
        ca, sa = math.cos(a.yaw), math.sin(a.yaw)
        span = a.length + a_reach  # from its rear bumper to a_reach ahead of its front
        bx, by = a.x - 0.5 * a.length * ca, a.y - 0.5 * a.length * sa
        if segments_intersect(ax, ay, reach * cy, reach * sy, bx, by, span * ca, span * sa):
            best, best_d2 = a, d2
    return best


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
        role, actor = scenario_hazard(rec.state, hazard)
        r = self.rows
        r["raster"].append(np.asarray(raster, np.uint8))
        r["target"].append(np.asarray(rec.sensors.target_ego, np.float32))
        r["speed_hist"].append(np.asarray(rec.sensors.speed_history, np.float32))
        r["reward"].append(float(rec.reward))
        r["speed"].append(speed)
        r["stuck_hazard"].append(stuck)
        r["hazard_role"].append(role)
        r["hazard_actor"].append(actor)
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
