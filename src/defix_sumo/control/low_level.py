"""The low-level controller every agent shares: high-level Decision in, steer/throttle/brake out.

It follows the authors' ``_get_control``: steer from a PID on the heading error to the near
(possibly lane-shifted) waypoint; target speed 4 m/s when a turn is ahead, else the cruise speed,
0 when braking; throttle from a PID on the speed error, which is clipped to [0, 0.25] m/s before
the PID exactly as in their code (so the car never brakes to slow down: it coasts); a brake
decision means throttle 0, brake 1 and half the steer.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import ClassVar

import numpy as np

from defix_sumo.agents.base import Control, Decision
from defix_sumo.config import AT_LEAST_1, POSITIVE, SHARE, Bound
from defix_sumo.control.pid import PIDController
from defix_sumo.control.planner import LANE_WIDTH_M, RoutePlanner
from defix_sumo.sim.state import EgoState


@dataclass(frozen=True, slots=True)
class ControlConfig:
    """Gains, limits and speeds of the low-level controller (defaults = the authors' code)."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "steer_window": AT_LEAST_1,
        "speed_window": AT_LEAST_1,
        "max_throttle": SHARE,
        "cruise_speed_mps": POSITIVE,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    steer_kp: float = 1.25
    steer_ki: float = 0.75
    steer_kd: float = 0.3
    steer_window: int = 40
    """Steps averaged by the steering integral term [-] (2 s at 20 Hz)."""
    speed_kp: float = 5.0
    speed_ki: float = 0.5
    speed_kd: float = 1.0
    speed_window: int = 40
    """Steps averaged by the speed integral term [-]."""
    max_throttle: float = 0.75
    """Throttle clip [-]."""
    speed_error_min_mps: float = 0.0
    """Lower clip of (target − speed) before the speed PID [m/s] (authors: 0, i.e. never brake)."""
    speed_error_max_mps: float = 0.25
    """Upper clip of (target − speed) before the speed PID [m/s] (authors: 0.25)."""
    cruise_speed_mps: float = 7.0
    """Target speed on straight road [m/s]. The paper's 7 m/s; SUMO towns allow up to 13.9."""
    turn_speed_mps: float = 4.0
    """Target speed when a turn is ahead [m/s]."""
    turn_far_angle_deg: float = 45.0
    """A turn is ahead when the far point is more than this off the ego heading [deg] ..."""
    turn_near_angle_deg: float = 5.0
    """... or the near target is more than this off the ego heading [deg]."""
    brake_steer_factor: float = 0.5
    """Steer multiplier while braking [-]."""
    lane_width_m: float = LANE_WIDTH_M
    """Lateral shift of one ``Decision.lane_shift`` step [m]."""
    shift_far_point: bool = True
    """Whether a lane shift also moves the far point (the whole route is moved one lane)."""
    overspeed_brake_margin_mps: float | None = None
    """Not in the paper: when set, brake proportionally once the speed exceeds the target by
    this margin [m/s]. Useful with a cruise speed well above the 4 m/s turn speed, where
    coasting alone does not slow the car before a corner. ``None`` = the authors' behaviour."""
    overspeed_brake_gain_per_mps: float = 0.25
    """Brake per m/s of overspeed beyond the margin, when the overspeed brake is on [1/(m/s)]."""


def angle_to_deg(x: float, y: float, yaw: float, target: np.ndarray) -> float:
    """Signed angle from the ego heading to ``target`` (CCW = left positive) [deg]."""
    dx = float(target[0]) - x
    dy = float(target[1]) - y
    c, s = math.cos(yaw), math.sin(yaw)
    return math.degrees(math.atan2(-s * dx + c * dy, c * dx + s * dy))


class LowLevelController:
    """Steering and speed PIDs plus the turn-speed rule.

    After every :meth:`control` call the attributes ``target_xy`` (the steering target, shifted
    if asked), ``far_xy``, ``target_speed_mps``, ``angle_near_deg`` and ``angle_far_deg`` hold
    what was used, for logging.
    """

    def __init__(self, config: ControlConfig | None = None) -> None:
        """Build both PIDs from ``config`` (defaults when ``None``)."""
        self.config = config or ControlConfig()
        c = self.config
        self.steer_pid = PIDController(c.steer_kp, c.steer_ki, c.steer_kd, c.steer_window)
        self.speed_pid = PIDController(c.speed_kp, c.speed_ki, c.speed_kd, c.speed_window)
        self.reset()

    def reset(self) -> None:
        """Clear both PIDs and the logged targets (start of a route)."""
        self.steer_pid.reset()
        self.speed_pid.reset()
        self.target_xy = np.zeros(2)
        self.far_xy = np.zeros(2)
        self.target_speed_mps = 0.0
        self.angle_near_deg = 0.0
        self.angle_far_deg = 0.0

    def control(self, decision: Decision, ego: EgoState, planner: RoutePlanner) -> Control:
        """Turn this step's decision into actuation.

        Calls ``planner.update`` with the ego position first (idempotent), so the caller need
        not. Both PIDs are stepped every call, braking or not, as in the authors' code.

        Args:
            decision: Brake flag and lane shift of the acting agent.
            ego: Current ego state (centre, yaw, speed).
            planner: The route planner of this episode.

        Returns:
            The :class:`~defix_sumo.agents.base.Control` to apply.
        """
        c = self.config
        planner.update(ego.x, ego.y)
        near = planner.near_waypoint()
        far = planner.far_waypoint()
        if decision.lane_shift:
            near = RoutePlanner.shifted(near, decision.lane_shift, ego.yaw, c.lane_width_m)
            if c.shift_far_point:
                far = RoutePlanner.shifted(far, decision.lane_shift, ego.yaw, c.lane_width_m)

        angle_near = angle_to_deg(ego.x, ego.y, ego.yaw, near)
        angle_far = angle_to_deg(ego.x, ego.y, ego.yaw, far)
        steer = min(1.0, max(-1.0, self.steer_pid.step(angle_near / 90.0)))

        slow = abs(angle_far) > c.turn_far_angle_deg or abs(angle_near) > c.turn_near_angle_deg
        target_speed = c.turn_speed_mps if slow else c.cruise_speed_mps
        if decision.brake:
            target_speed = 0.0
        err = min(c.speed_error_max_mps, max(c.speed_error_min_mps, target_speed - ego.speed))
        throttle = min(c.max_throttle, max(0.0, self.speed_pid.step(err)))
        brake = 0.0
        if decision.brake:
            steer *= c.brake_steer_factor
            throttle = 0.0
            brake = 1.0
        elif c.overspeed_brake_margin_mps is not None:
            over = ego.speed - target_speed - c.overspeed_brake_margin_mps
            if over > 0.0:
                brake = min(1.0, over * c.overspeed_brake_gain_per_mps)
                throttle = 0.0

        self.target_xy = near
        self.far_xy = far
        self.target_speed_mps = target_speed
        self.angle_near_deg = angle_near
        self.angle_far_deg = angle_far
        return Control(steer=float(steer), throttle=float(throttle), brake=float(brake))
