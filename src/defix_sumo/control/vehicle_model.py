"""A kinematic bicycle that turns CARLA-style controls into ego motion.

SUMO has no vehicle dynamics for an externally driven ego, so ``sim`` integrates this model and
places the result with ``moveToXY``. It is deliberately simple: no tyre slip, no steering lag,
a linear throttle map and a drag that lets a coasting car slow down (the authors' speed
controller never brakes, it only stops pushing, so some drag is needed to leave 7 m/s for the
4 m/s turn speed).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

THROTTLE_FULL = 0.75
"""Throttle at which :attr:`KinematicBicycle.max_accel_mps2` is reached (the PID clip) [-]."""


@dataclass(frozen=True, slots=True)
class KinematicBicycle:
    """Centre-referenced kinematic bicycle.

    The reference point is the centre of the car (half-way between the axles), matching
    :class:`defix_sumo.sim.state.EgoState`. With the slip angle
    ``β = atan(l_r / L · tan δ)`` (``l_r = L / 2``) the motion is
    ``ẋ = v cos(ψ + β)``, ``ẏ = v sin(ψ + β)``, ``ψ̇ = v / l_r · sin β``.

    Longitudinally ``a = throttle / 0.75 · max_accel − brake · max_brake − c_r − c_a · v²``;
    the speed is clamped at 0 (the ego never reverses).
    """

    wheelbase_m: float = 2.9
    """Axle distance of a mid-size car [m]."""
    max_steer_rad: float = 0.6
    """Road-wheel angle at steer = ±1 (≈ 34°) [rad]."""
    max_accel_mps2: float = 3.5
    """Acceleration at throttle 0.75 (the controller's clip) [m/s²]."""
    max_brake_mps2: float = 8.0
    """Deceleration at brake = 1 [m/s²]."""
    rolling_drag_mps2: float = 0.3
    """Speed-independent deceleration while moving (rolling resistance, engine braking) [m/s²]."""
    aero_drag_per_m: float = 0.01
    """Quadratic drag coefficient: deceleration = c · v² [1/m]; top speed ≈ 18 m/s."""

    def step(
        self,
        x: float,
        y: float,
        yaw: float,
        speed: float,
        steer: float,
        throttle: float,
        brake: float,
        dt: float,
    ) -> tuple[float, float, float, float]:
        """Advance the state by ``dt``.

        Args:
            x: Centre x [m].
            y: Centre y [m].
            yaw: Heading, CCW from +x [rad].
            speed: Forward speed [m/s] (negative values are treated as 0).
            steer: [-1, 1], positive = left (CCW yaw rate); clipped.
            throttle: [0, 1]; clipped. 0.75 gives ``max_accel_mps2``.
            brake: [0, 1]; clipped.
            dt: Time step [s].

        Returns:
            ``(x, y, yaw, speed)`` after the step; yaw wrapped to (-π, π].
        """
        steer = min(1.0, max(-1.0, steer))
        throttle = min(1.0, max(0.0, throttle))
        brake = min(1.0, max(0.0, brake))
        v0 = max(0.0, speed)
        accel = throttle / THROTTLE_FULL * self.max_accel_mps2 - brake * self.max_brake_mps2
        if v0 > 0.0:
            accel -= self.rolling_drag_mps2 + self.aero_drag_per_m * v0 * v0
        v1 = max(0.0, v0 + accel * dt)
        v = 0.5 * (v0 + v1)  # mean speed over the step (exact for constant acceleration)

        delta = steer * self.max_steer_rad
        lr = 0.5 * self.wheelbase_m
        beta = math.atan(0.5 * math.tan(delta))  # l_r / L = 0.5
        yaw_rate = v / lr * math.sin(beta)
        yaw_mid = yaw + 0.5 * yaw_rate * dt
        x1 = x + v * math.cos(yaw_mid + beta) * dt
        y1 = y + v * math.sin(yaw_mid + beta) * dt
        yaw1 = yaw + yaw_rate * dt
        yaw1 = math.atan2(math.sin(yaw1), math.cos(yaw1))
        return x1, y1, yaw1, v1
