"""The contract between driving agents and the low-level controller.

Every agent of the paper decides only *high-level* things: whether to brake (IL, autopilot) and,
for RL agents, a lateral shift of the waypoints by one lane. Steering and throttle always come
from the same PID controllers (``defix_sumo.control``), so agents are comparable.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Protocol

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


ACTION_NAMES = ("brake", "lane_left", "keep_lane", "lane_right")
"""Meaning of each discrete action of the RL policies and their gym envs (the paper's high-level
RL actions)."""
ACTION_DECISIONS: tuple[Decision, ...] = (
    Decision(brake=True, lane_shift=0, policy="rl"),
    Decision(brake=False, lane_shift=+1, policy="rl"),
    Decision(brake=False, lane_shift=0, policy="rl"),
    Decision(brake=False, lane_shift=-1, policy="rl"),
)
"""Action index → the decision the shared controllers execute."""


@dataclass(frozen=True, slots=True)
class Control:
    """Low-level actuation, CARLA-style ranges."""

    steer: float
    """[-1, 1], positive = left (CCW)."""
    throttle: float
    """[0, 0.75]."""
    brake: float
    """[0, 1]."""


@dataclass(frozen=True, slots=True)
class SensorObservation:
    """What a *learned* agent sees in one step: sensor outputs only.

    There is deliberately no field through which privileged simulator state could reach a
    learned agent (IL, RL, the policy classifier, DeFIX): the raster is drawn from what the
    sensor saw, the target comes from GPS/IMU-like ego pose and the planned route, and the speed
    history is the speedometer's. An observation can be built from plain arrays, without any
    world (the tests do).
    """

    raster: np.ndarray | None
    """uint8 [C, H, W] bird's-eye raster, or None when no sensor is attached."""
    target_ego: np.ndarray
    """float32 (2,): the near target waypoint in the ego frame (x forward, y left) [m]."""
    speed_history: np.ndarray
    """float32 (120,): ego speed at the last 120 simulation steps (6 s at 20 Hz) [m/s], oldest
    first."""


@dataclass(slots=True)
class PrivilegedInputs:
    """What a *privileged* agent (the autopilot, the DAgger expert, labelling) sees in one step.

    Ground truth plus the sensor observation, so a privileged wrapper (DAgger) can hand the
    sensor part alone to the learned agent it watches.
    """

    state: PrivilegedState
    sensors: SensorObservation
    hazard: dict[str, Any]
    """The default-threshold brake-rule flags of this step (``hazard_flags``), computed once a
    step by the episode for the reward and reused by the autopilot."""
    extras: dict[str, Any] = field(default_factory=dict)
    """Scratch space for wrappers (DAgger marks its disagreements here for observers)."""


class Agent(Protocol):
    """A driving policy: one high-level decision per step.

    ``privileged`` says which input type ``decide`` takes: ``False`` (learned agents) gets a
    :class:`SensorObservation`, ``True`` gets :class:`PrivilegedInputs`.
    """

    name: str
    privileged: bool

    def reset(self) -> None:
        """Forget per-episode state (called at the start of every route)."""

    def decide(self, inputs: Any) -> Decision:
        """Return this step's decision."""
        ...


class LearnedAgent(Protocol):
    """An agent that decides from sensors alone."""

    name: str
    privileged: bool  # False

    def reset(self) -> None:
        """Forget per-episode state."""

    def decide(self, inputs: SensorObservation) -> Decision:
        """Return this step's decision."""
        ...


class PrivilegedAgent(Protocol):
    """An agent that decides from ground truth (the autopilot and its kin)."""

    name: str
    privileged: bool  # True

    def reset(self) -> None:
        """Forget per-episode state."""

    def decide(self, inputs: PrivilegedInputs) -> Decision:
        """Return this step's decision."""
        ...
