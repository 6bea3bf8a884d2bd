"""The contract between driving agents and the low-level controller.

Every agent of the paper decides only *high-level* things: whether to brake (IL, autopilot) and,
for RL agents, a lateral shift of the waypoints by one lane. Steering and throttle always come
from the same PID controllers (``defix_sumo.control``), so agents are comparable.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

import numpy as np

from defix_sumo.sim.state import PrivilegedState


@dataclass(frozen=True, slots=True)
class Decision:
    """A high-level decision for one step."""

    brake: bool
    lane_shift: int = 0
    """-1 = waypoints shifted one lane (3.5 m) right, 0 = keep, +1 = left (ego frame)."""
    policy: str = ""
    """Name of the policy that produced it (``"il"``, ``"rl:stuck_0"``, ``"autopilot"``)."""


@dataclass(frozen=True, slots=True)
class Control:
    """Low-level actuation, CARLA-style ranges."""

    steer: float
    """[-1, 1], positive = left (CCW)."""
    throttle: float
    """[0, 0.75]."""
    brake: float
    """[0, 1]."""


@dataclass(slots=True)
class AgentInputs:
    """What an agent may look at in one step.

    ``privileged`` is only for the autopilot (and labelling); learned agents must use the sensor
    fields: the bird's-eye raster, the target waypoint in the ego frame and the speed history.
    """

    privileged: PrivilegedState
    raster: np.ndarray | None
    """uint8 [C, H, W] bird's-eye raster, or None when no sensor is attached."""
    target_ego: np.ndarray
    """float32 (2,): the near target waypoint in the ego frame (x forward, y left) [m]."""
    speed_history: np.ndarray
    """float32 (120,): ego speed at the last 120 simulation steps (6 s at 20 Hz) [m/s], oldest
    first."""
    extras: dict = field(default_factory=dict)


class Agent(Protocol):
    """A driving policy: one high-level decision per step."""

    name: str

    def reset(self) -> None:
        """Forget per-episode state (called at the start of every route)."""

    def decide(self, inputs: AgentInputs) -> Decision:
        """Return this step's decision."""
        ...
