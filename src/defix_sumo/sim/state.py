"""Plain data describing one world step: the privileged state every other layer consumes.

Only ``sim/`` talks to SUMO; everything above it (control, sensors, agents, record) sees
these dataclasses. They are read-only by convention, not ``frozen``: a frozen dataclass costs
~3 µs to build against ~0.6 µs, and the world builds about eight a step (a layer that alters a
state, like sensor degradation, builds a new one). Conventions, fixed here once so no layer
converts twice:

* positions are the *centre* of an actor's footprint in SUMO's network coordinates [m]
  (SUMO reports front bumpers; ``sim`` converts);
* ``yaw`` is in radians, counter-clockwise from +x (SUMO's angle is degrees clockwise from north);
* speeds are [m/s], lengths and widths [m], times [s].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

# the event vocabulary is owned by metrics (the scoring rules are defined over it)
from defix_sumo.metrics.events import INFRACTION_TYPES as INFRACTION_TYPES
from defix_sumo.metrics.events import Infraction as Infraction


def sumo_angle_to_yaw(angle_deg: float) -> float:
    """Convert SUMO's heading (deg, clockwise from north) to yaw (rad, CCW from +x)."""
    return math.radians(90.0 - angle_deg)


def yaw_to_sumo_angle(yaw: float) -> float:
    """Convert yaw (rad, CCW from +x) to SUMO's heading (deg, clockwise from north), in [0, 360)."""
    return (90.0 - math.degrees(yaw)) % 360.0


BACKGROUND_ROLE = "background"
"""The role of an actor no scenario spawned (``ActorState.role``)."""


@dataclass(slots=True)
class ActorState:
    """A vehicle, pedestrian or static obstacle near the ego."""

    actor_id: str
    kind: str
    """``"vehicle"``, ``"pedestrian"`` or ``"static"``."""
    x: float
    y: float
    yaw: float
    speed: float
    length: float
    width: float
    role: str = BACKGROUND_ROLE
    """``"background"`` or the scenario kind that spawned it (``"stuck_vehicle"``, ...)."""
    lane_id: str = ""


@dataclass(slots=True)
class TrafficLightState:
    """The next traffic light on the ego's path."""

    tls_id: str
    link_index: int
    distance_m: float
    """Distance from the ego's front bumper to the stop line [m]."""
    state: str
    """SUMO signal character of the ego's link: ``r``, ``y``, ``g``, ``G``, ``o``, ..."""

    @property
    def is_red_or_yellow(self) -> bool:
        """Whether an expert must stop for this light."""
        return self.state in ("r", "R", "y", "Y", "u")


@dataclass(slots=True)
class EgoState:
    """The ego vehicle, as integrated by our kinematic model and placed in SUMO."""

    x: float
    y: float
    yaw: float
    speed: float
    length: float
    width: float
    lane_id: str
    """SUMO lane the ego was mapped onto (``":..."`` inside junctions, ``""`` when off-road)."""
    edge_id: str
    lateral_offset_m: float = 0.0
    """Signed offset from the mapped lane's centre line (left positive) [m]."""
    steer: float = 0.0
    throttle: float = 0.0
    brake: float = 0.0


@dataclass(slots=True)
class PrivilegedState:
    """Everything the simulator knows at one step; agents without privilege see only sensors."""

    time_s: float
    step: int
    ego: EgoState
    actors: tuple[ActorState, ...]
    """Actors within the context radius of the ego (not the ego itself)."""
    next_tls: TrafficLightState | None
    signal_states: dict[str, str] = field(default_factory=dict)
    """Incoming lane id → signal character for every signalised lane near the ego (for sensors)."""
    route_progress_m: float = 0.0
    """Arc length along the route of the ego's projection [m]."""
    route_length_m: float = 0.0
    distance_to_route_m: float = 0.0
    """Lateral distance of the ego from the route polyline [m]."""
    on_route_lanes: bool = True
    """Whether the ego's footprint centre lies on a lane of a route edge in its direction."""
