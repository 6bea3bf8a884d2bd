"""The privileged rule-based expert: brake or go, from the simulator's full state.

It ports the brake rules of the authors' CARLA autopilot (the IL labels and the DAgger expert):

* **red light**: the next light on the route is red/yellow and the ego is inside its trigger
  area, here: the stop line is closer than ``max(6 m, v²/(2·4 m/s²) + 4 m)`` and not already
  behind the front bumper (SUMO reports the *next* light, so one left behind disappears anyway).
  Not in CARLA: a yellow that would need more than ``yellow_max_decel_mps2`` to stop for is
  driven through, instead of an emergency stop on the stop line.
* **pedestrian**: a walker's path segment (3 m behind it to 8 m along its heading) crosses the
  ego's 10 m heading segment drawn from its front bumper, or the walker stands within a small
  disc of that segment. The disc replaces CARLA's zero-length segment for standing walkers and
  also catches a walker moving *along* the ego's lane, whose parallel segment never crosses.
* **vehicle**: another vehicle within ``max(10 m, 3 s · v)``, bearing < 30° from the ego heading
  and heading difference < 60°, i.e. same-direction traffic ahead, stopped or not. Static
  obstacles are included without the heading test (their heading means nothing).

Honest consequences, kept on purpose because the paper's expert had them:

* The bearing cone is not a lane test. A car in the *adjacent* same-direction lane 20 m ahead and
  3.5 m aside has bearing ≈ 10°, so the expert brakes for it whenever it is within range
  (``max(10, 3·v)`` = 21 m at 7 m/s). Set ``AutopilotConfig.vehicle_max_lateral_m`` (e.g. 2.0)
  to restrict the rule to the ego's own lane corridor; the default ``None`` keeps CARLA's rule.
* Oncoming and crossing vehicles are ignored (SUMO's own drivers yield to the ego; the expert
  does not yield to them).
* The expert never changes lanes: behind a stuck vehicle it waits forever. That is the failure
  DeFIX's RL agents later fix; :func:`hazard_flags` reports it (``is_stuck_vehicle_hazard``) for
  the reward's ξ term and for labels. Behind ordinary cars queued behind a stuck one it waits
  too; :func:`hazard_flags` says so apart (``is_stuck_queue_hazard``), because the expert's rule
  fired for a background car there, not for the stuck one.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, ClassVar

from defix_sumo.agents.base import Decision, PrivilegedInputs
from defix_sumo.config import AT_LEAST_0, Bound
from defix_sumo.sim.scenario_kinds import stuck_kinds
from defix_sumo.sim.state import ActorState, PrivilegedState


@dataclass(frozen=True, slots=True)
class AutopilotConfig:
    """Thresholds of the brake rules (defaults = the authors' autopilot, see module docs)."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        name: AT_LEAST_0
        for name in (
            "light_min_stop_m",
            "light_margin_m",
            "light_past_tolerance_m",
            "walker_behind_m",
            "walker_ahead_m",
            "walker_moving_mps",
            "walker_disc_radius_m",
            "ego_ray_m",
            "vehicle_min_range_m",
            "vehicle_headway_s",
            "vehicle_max_bearing_deg",
            "vehicle_max_heading_diff_deg",
            "vehicle_max_lateral_m",
        )
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    light_min_stop_m: float = 6.0
    """Minimum trigger distance before a red/yellow stop line [m]."""
    light_decel_mps2: float = 4.0
    """Comfortable deceleration used to size the trigger distance v²/(2a) [m/s²]."""
    light_margin_m: float = 4.0
    """Added to the braking distance of the trigger [m]."""
    light_past_tolerance_m: float = 1.0
    """Keep stopping while the front bumper is at most this far past the stop line [m]."""
    yellow_max_decel_mps2: float | None = 6.0
    """Drive through a yellow needing more than this to stop before the line [m/s²];
    ``None`` = always stop (CARLA)."""
    walker_behind_m: float = 3.0
    """Walker segment starts this far behind the walker [m]."""
    walker_ahead_m: float = 8.0
    """Walker segment ends this far ahead of the walker along its heading [m]."""
    walker_moving_mps: float = 0.05
    """Below this speed a walker is standing: only the disc test applies [m/s]."""
    walker_disc_radius_m: float = 1.0
    """A walker this close to the ego's heading segment is a hazard, moving or not [m]."""
    ego_ray_m: float = 10.0
    """Length of the ego's heading segment, from its front bumper [m]."""
    vehicle_min_range_m: float = 10.0
    """Minimum vehicle look-ahead [m]."""
    vehicle_headway_s: float = 3.0
    """Vehicle look-ahead per m/s of ego speed [s]."""
    vehicle_max_bearing_deg: float = 30.0
    """Vehicles whose centre is more than this off the ego heading are ignored [deg]."""
    vehicle_max_heading_diff_deg: float = 60.0
    """Vehicles heading more than this away from the ego heading are ignored [deg]."""
    vehicle_max_lateral_m: float | None = None
    """Not in CARLA: when set, ignore vehicles farther than this from the ego's axis [m]."""


QUEUE_STANDING_MPS = 0.5
"""A queued vehicle moves slower than this [m/s] (SUMO's drivers creep at ~0.1 m/s in a queue)."""
QUEUE_MAX_GAP_M = 6.0
"""Largest bumper-to-bumper gap between two cars of one queue [m]: SUMO's ``minGap`` is 2.5 m and
a car stopping behind a standing one keeps 2.5-4 m."""
QUEUE_MAX_LATERAL_M = 1.6
"""Largest offset of a queue's next car from the axis of the car behind it [m] (half a 3.2 m
lane: a car in the next lane is not in the queue)."""
QUEUE_MAX_CARS = 8
"""Longest queue followed to its head [vehicles]."""


def hazard_flags(state: PrivilegedState, config: AutopilotConfig | None = None) -> dict[str, Any]:
    """Evaluate every brake rule and say which fired and for whom.

    Args:
        state: The privileged world state.
        config: Rule thresholds (defaults when ``None``).

    Returns:
        ``brake`` (any rule fired), ``red_light``, ``pedestrian``, ``vehicle`` (bools),
        ``red_light_id`` (tls id), ``pedestrian_id``, ``vehicle_id`` (the nearest actor that
        triggered the rule, ``""`` if none), ``pedestrian_role``, ``vehicle_role`` (their roles) and
        ``is_stuck_vehicle_hazard`` (the vehicle rule fired for an actor whose role is in
        :func:`~defix_sumo.sim.scenario_kinds.stuck_kinds`; a background car queued behind a
        stuck one does not count) and ``is_stuck_queue_hazard`` (it fired for a standing car at
        the back of a standing queue whose head is such an actor, :func:`_queued_behind_stuck`).
    """
    c = config or AutopilotConfig()
    ego = state.ego
    v = max(0.0, ego.speed)
    cy, sy = math.cos(ego.yaw), math.sin(ego.yaw)

    red_id = ""
    tls = state.next_tls
    if tls is not None and tls.is_red_or_yellow:
        trigger = max(c.light_min_stop_m, v * v / (2.0 * c.light_decel_mps2) + c.light_margin_m)
        d = tls.distance_m
        if -c.light_past_tolerance_m < d < trigger:
            stoppable = True
            if tls.state in ("y", "Y") and c.yellow_max_decel_mps2 is not None and v > 0.0:
                stoppable = v * v / (2.0 * max(d, 1e-3)) <= c.yellow_max_decel_mps2
            if stoppable:
                red_id = tls.tls_id

    # Cheap pure-Python pre-filter: only actors that could satisfy a rule reach numpy, whose
    # per-call overhead dominates for a handful of actors.
    rng = max(c.vehicle_min_range_m, c.vehicle_headway_s * v)
    walker_reach = (
        0.5 * ego.length
        + c.ego_ray_m
        + c.walker_ahead_m
        + c.walker_behind_m
        + c.walker_disc_radius_m
    )
    walker_reach2 = walker_reach * walker_reach
    walkers: list[ActorState] = []
    vehicles: list[ActorState] = []
    for a in state.actors:
        dx = a.x - ego.x
        dy = a.y - ego.y
        d2 = dx * dx + dy * dy
        if a.kind == "pedestrian":
            if d2 < walker_reach2:
                walkers.append(a)
        elif a.kind in ("vehicle", "static"):
            reach = rng + max(0.0, 0.5 * a.length - 0.5 * ego.length)
            if d2 < reach * reach:
                vehicles.append(a)

    walker = _walker_hazard(c, ego.x, ego.y, ego.length, cy, sy, walkers) if walkers else None
    ped_id = walker.actor_id if walker is not None else ""
    veh_id = ""
    veh_role = ""
    veh_actor: ActorState | None = None
    best_eff = math.inf
    max_bearing = math.radians(c.vehicle_max_bearing_deg)
    max_hdiff = math.radians(c.vehicle_max_heading_diff_deg)
    half_ego = 0.5 * ego.length
    for a in vehicles:
        rx = a.x - ego.x
        ry = a.y - ego.y
        lon = cy * rx + sy * ry
        lat = -sy * rx + cy * ry
        # Distance as CARLA measures it (centre to centre) for cars of the ego's length;
        # longer vehicles (buses) count from their rear instead of their far-away centre.
        eff = math.hypot(rx, ry) - max(0.0, 0.5 * a.length - half_ego)
        if eff >= rng or math.atan2(abs(lat), lon) >= max_bearing:
            continue
        if a.kind != "static":
            dyaw = a.yaw - ego.yaw
            if abs(math.atan2(math.sin(dyaw), math.cos(dyaw))) >= max_hdiff:
                continue
        if c.vehicle_max_lateral_m is not None and abs(lat) >= c.vehicle_max_lateral_m:
            continue
        if eff < best_eff:
            best_eff = eff
            veh_id = a.actor_id
            veh_role = a.role
            veh_actor = a

    stuck = bool(veh_id) and veh_role in stuck_kinds()
    queued = False
    if veh_actor is not None and not stuck and veh_actor.speed < QUEUE_STANDING_MPS:
        queued = _queued_behind_stuck(veh_actor, state.actors)
    return {
        "brake": bool(red_id or ped_id or veh_id),
        "red_light": bool(red_id),
        "pedestrian": bool(ped_id),
        "vehicle": bool(veh_id),
        "red_light_id": red_id,
        "pedestrian_id": ped_id,
        "pedestrian_role": walker.role if walker is not None else "",
        "vehicle_id": veh_id,
        "vehicle_role": veh_role,
        "is_stuck_vehicle_hazard": stuck,
        "is_stuck_queue_hazard": queued,
    }


def _queued_behind_stuck(back: ActorState, actors: tuple[ActorState, ...]) -> bool:
    """Whether standing ``back`` waits in a queue whose first car is a stuck vehicle or obstacle.

    Follows the nearest vehicle or obstacle ahead of each standing car (along that car's own
    heading, within ``QUEUE_MAX_LATERAL_M`` of its axis and ``QUEUE_MAX_GAP_M`` of its front
    bumper) until none is near or one moves. Geometry, not lane ids: a queue reaches across a
    junction's internal lanes. Only the state's actors near the ego are seen (the world's
    ``context_radius_m``), so a queue longer than that has no head here.
    """
    cur = back
    for _ in range(QUEUE_MAX_CARS):
        ch, sh = math.cos(cur.yaw), math.sin(cur.yaw)
        ahead: ActorState | None = None
        best_lon = math.inf
        for a in actors:
            if a is cur or a.kind == "pedestrian":
                continue
            rx, ry = a.x - cur.x, a.y - cur.y
            lon = ch * rx + sh * ry
            if lon <= 0.0 or lon >= best_lon:
                continue
            gap = lon - 0.5 * (a.length + cur.length)
            if gap <= QUEUE_MAX_GAP_M and abs(-sh * rx + ch * ry) <= QUEUE_MAX_LATERAL_M:
                ahead, best_lon = a, lon
        if ahead is None or ahead.speed >= QUEUE_STANDING_MPS:
            return False
        if ahead.role in stuck_kinds():
            return True
        cur = ahead
    return False


def _walker_hazard(
    c: AutopilotConfig,
    ex: float,
    ey: float,
    elen: float,
    cy: float,
    sy: float,
    walkers: list[ActorState],
) -> ActorState | None:
    """The nearest walker (by distance to the ego front) that is a hazard, or ``None``.

    Plain Python: a step sees a handful of walkers, where numpy's per-call overhead would cost
    more than the arithmetic.
    """
    px = ex + 0.5 * elen * cy  # ego segment p + t·u, t in [0, 1]
    py = ey + 0.5 * elen * sy
    ray = c.ego_ray_m
    ux, uy = ray * cy, ray * sy
    span = c.walker_behind_m + c.walker_ahead_m
    best: ActorState | None = None
    best_d = math.inf
    for a in walkers:
        wx, wy = a.x, a.y
        # Disc test: distance from the walker to the ego segment.
        t = min(1.0, max(0.0, ((wx - px) * ux + (wy - py) * uy) / (ray * ray)))
        hit = math.hypot(wx - (px + t * ux), wy - (py + t * uy)) < c.walker_disc_radius_m
        if not hit and a.speed >= c.walker_moving_mps:
            # Segment test for moving walkers: q + s·w, s in [0, 1].
            hx, hy = math.cos(a.yaw), math.sin(a.yaw)
            vx, vy = span * hx, span * hy
            qx, qy = wx - c.walker_behind_m * hx, wy - c.walker_behind_m * hy
            hit = segments_intersect(px, py, ux, uy, qx, qy, vx, vy)
        if hit:
            d = math.hypot(wx - px, wy - py)
            if d < best_d:
                best_d = d
                best = a
    return best


def segments_intersect(
    px: float, py: float, ux: float, uy: float, qx: float, qy: float, vx: float, vy: float
) -> bool:
    """Whether segments p + t·u and q + s·v (t, s in [0, 1]) meet; parallel ones never do."""
    denom = ux * vy - uy * vx
    if abs(denom) <= 1e-6:
        return False
    dx, dy = qx - px, qy - py
    t = (dx * vy - dy * vx) / denom
    s = (dx * uy - dy * ux) / denom
    return 0.0 <= t <= 1.0 and 0.0 <= s <= 1.0


class Autopilot:
    """Privileged expert: brakes by :func:`hazard_flags`, never shifts lanes.

    ``last_flags`` keeps the flags of the last decision for logging and labelling.
    """

    name = "autopilot"
    privileged = True
    """Decides from ground truth (:class:`~defix_sumo.agents.base.PrivilegedInputs`)."""

    def __init__(self, config: AutopilotConfig | None = None) -> None:
        """Store the rule thresholds (defaults when ``None``)."""
        self.config = config or AutopilotConfig()
        self._default_config = self.config == AutopilotConfig()
        self.last_flags: dict[str, Any] = {}

    def reset(self) -> None:
        """Clear the logged flags (the rules themselves are memoryless)."""
        self.last_flags = {}

    def hazard_flags(self, state: PrivilegedState) -> dict[str, Any]:
        """:func:`hazard_flags` with this agent's thresholds."""
        return hazard_flags(state, self.config)

    def is_stuck_vehicle_hazard(self, state: PrivilegedState) -> bool:
        """Whether the expert brakes because of a stuck vehicle / static obstacle (ξ)."""
        return bool(self.hazard_flags(state)["is_stuck_vehicle_hazard"])

    def decide(self, inputs: PrivilegedInputs) -> Decision:
        """Brake iff any rule fires on ``inputs.state``; lane shift is always 0.

        The episode computes the default-threshold flags once per step for the reward and
        passes them in ``inputs.hazard``; they are reused when this agent's thresholds are the
        defaults, so the rules run once a step, not twice.
        """
        if self._default_config and inputs.hazard:
            self.last_flags = inputs.hazard
        else:
            self.last_flags = self.hazard_flags(inputs.state)
        return Decision(brake=self.last_flags["brake"], lane_shift=0, policy=self.name)
