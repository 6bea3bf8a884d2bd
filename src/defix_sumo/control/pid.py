"""The windowed PID controller shared by every agent.

It reproduces the controller of the authors' code (inherited from "Learning by Cheating"): the
integral term is the *mean* of the last ``window`` errors rather than a growing sum, so it cannot
wind up, and the derivative is the plain difference between consecutive errors (no division by
``dt``: the gains were tuned for a fixed 20 Hz step, and we keep that step).
"""

from __future__ import annotations


class PIDController:
    """``output = kp·e + ki·mean(last window errors) + kd·(e − e_prev)``.

    As in the authors' code the window starts filled with zeros, so the integral term ramps up
    over the first ``window`` steps instead of jumping to the first error, and the first
    derivative is taken against ``e_prev = 0``. The mean is kept as a running sum over a ring
    buffer (O(1) per step; the sum is recomputed exactly once per wrap to stop float drift).
    """

    __slots__ = ("kp", "ki", "kd", "window", "_buf", "_pos", "_sum", "_prev")

    def __init__(self, kp: float, ki: float, kd: float, window: int = 40) -> None:
        """Create the controller.

        Args:
            kp: Proportional gain.
            ki: Gain on the windowed mean of the errors.
            kd: Gain on the one-step error difference.
            window: Number of past errors (current included) averaged by the integral term.
        """
        if window < 1:
            raise ValueError(f"window must be >= 1, got {window}")
        self.kp = float(kp)
        self.ki = float(ki)
        self.kd = float(kd)
        self.window = int(window)
        self._buf: list[float] = [0.0] * self.window
        self._pos = 0
        self._sum = 0.0
        self._prev = 0.0

    def reset(self) -> None:
        """Forget all past errors (start of a route, or after a controller hand-over)."""
        self._buf = [0.0] * self.window
        self._pos = 0
        self._sum = 0.0
        self._prev = 0.0

    def step(self, error: float) -> float:
        """Feed this step's error and return the (unclipped) controller output."""
        e = float(error)
        self._sum += e - self._buf[self._pos]
        self._buf[self._pos] = e
        self._pos += 1
        if self._pos == self.window:
            self._pos = 0
            self._sum = sum(self._buf)
        derivative = e - self._prev
        self._prev = e
        return self.kp * e + self.ki * (self._sum / self.window) + self.kd * derivative

    @property
    def integral(self) -> float:
        """Current windowed mean of the errors (for logging and tests)."""
        return self._sum / self.window
