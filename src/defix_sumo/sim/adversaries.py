"""The adversaries: one small class per scenario kind, saying when it is released and how it acts.

Triggers are distances along the ego route, so a scenario plays out the same way whatever the
agent's speed up to the trigger. Each class is named by its kind's entry in
:data:`defix_sumo.sim.scenario_kinds.SCENARIO_KINDS`, and every actor it spawns is registered in
``world.roles`` so privileged state, infractions and logs can say which scenario an actor
belongs to.
"""

from __future__ import annotations

import abc
import logging
import math
from dataclasses import dataclass
from typing import TYPE_CHECKING

import libsumo

from defix_sumo.sim.scenario_model import ActorSpec

if TYPE_CHECKING:
    from defix_sumo.sim.world import World

logger = logging.getLogger(__name__)

_IGNORE_ALL_RULES = 0b00110
"""speedMode: respect accel/decel limits, ignore safe speed, right of way and red lights."""
_IGNORE_LIGHTS_AND_PRIORITY = 0b00111
"""speedMode: keep safe following distance, ignore right of way and red lights."""


@dataclass(slots=True)
class ActorDirector(abc.ABC):
    """Base: one adversarial actor and its trigger."""

    spec: ActorSpec
    released: bool = False
    done: bool = False
    _conflict_s: float = math.nan

    def conflict_s(self, world: World) -> float:
        """Arc length along the ego route of the point the trigger refers to [m]."""
        edge = self.spec.edges[0]
        return world.route.edge_start_s.get(edge, 0.0) + self.spec.depart_pos_m

    def trigger_m(self) -> float:
        """Remaining ego distance to the conflict point that releases the actor [m]."""
        return self.spec.numeric.get("trigger_m", math.inf)

    def conflict_point_s(self, world: World) -> float:
        """:meth:`conflict_s`, computed once (it depends only on the spec and the route)."""
        if math.isnan(self._conflict_s):
            self._conflict_s = self.conflict_s(world)
        return self._conflict_s

    def update(self, world: World, ego_progress_m: float, ego_speed: float) -> None:
        """Called every step; releases the actor when the trigger fires."""
        if self.done:
            return
        if not self.released:
            remaining = self.conflict_point_s(world) - (ego_progress_m + 0.5 * world.ego_length_m)
            if remaining <= self.trigger_m():
                self.release(world, remaining, ego_speed)
                self.released = True
                logger.debug(
                    "released %s (%s) at %.1f m", self.spec.actor_id, self.spec.kind, remaining
                )
        else:
            self.after_release(world, ego_progress_m)

    @abc.abstractmethod
    def release(self, world: World, remaining_m: float, ego_speed: float) -> None:
        """Spawn the actor."""

    def after_release(self, world: World, ego_progress_m: float) -> None:
        """Per-step behaviour once released (default: nothing)."""
        self.done = True

    def reassert(self, world: World) -> None:
        """Put TraCI's hold on the released actor back, after SUMO's ``loadState``.

        A saved SUMO state keeps each vehicle's position, speed and route but not what TraCI
        imposed on it (speed and lane-change modes, a set speed): without this a restored stuck
        car drives off (``runtime/warm_start.py``). Default: nothing was imposed.
        """
        return None  # an override point (B027: not every kind imposes anything)

    def _add_vehicle(self, world: World, depart_pos: float, lane: int | None, speed: float) -> None:
        spec = self.spec
        route_id = f"__route_{spec.actor_id}"
        libsumo.route.add(route_id, list(spec.edges))
        vtype = spec.vtype or "DEFAULT_VEHTYPE"
        libsumo.vehicle.add(
            spec.actor_id,
            route_id,
            typeID=vtype,
            depart="now",
            departPos=f"{max(0.0, depart_pos):.2f}",
            departLane=str(lane) if lane is not None else "best",
            departSpeed=f"{max(0.0, speed):.2f}",
        )
        world.roles[spec.actor_id] = spec.kind


class StuckVehicle(ActorDirector):
    """A vehicle stopped in the ego's lane for good: it never moves on and never teleports."""

    def trigger_m(self) -> float:
        """Distance that releases the actor [m]."""
        return math.inf  # present from the start

    def release(self, world: World, remaining_m: float, ego_speed: float) -> None:
        """Spawn the actor."""
        self._add_vehicle(world, self.spec.depart_pos_m, self.spec.depart_lane, 0.0)
        self.reassert(world)

    def reassert(self, world: World) -> None:
        """Stopped for good: no speed or lane-change model of its own."""
        libsumo.vehicle.setSpeedMode(self.spec.actor_id, 0)
        libsumo.vehicle.setLaneChangeMode(self.spec.actor_id, 0)
        libsumo.vehicle.setSpeed(self.spec.actor_id, 0.0)


class StaticObstacle(StuckVehicle):
    """A static object in the lane (a SUMO vehicle that never moves, scored as static)."""

    def release(self, world: World, remaining_m: float, ego_speed: float) -> None:
        """Spawn the actor."""
        super().release(world, remaining_m, ego_speed)
        world.static_ids.add(self.spec.actor_id)

    def reassert(self, world: World) -> None:
        """Stopped for good, with the obstacle's own footprint."""
        super().reassert(world)
        libsumo.vehicle.setLength(self.spec.actor_id, self.spec.numeric["length_m"])
        libsumo.vehicle.setWidth(self.spec.actor_id, self.spec.numeric["width_m"])


class RedLightRunner(ActorDirector):
    """A vehicle that enters a signalised junction against red across the ego's path.

    Released when the ego is ``trigger_m`` from the junction, at the distance from the junction
    that makes both arrive together at the runner's speed and the ego's current (or cruise) speed.
    """

    force_ego_green = True
    """Switch the junction to a phase where the ego has green and the runner red, so the
    scenario is what its name says whatever the signal timing when the trigger fires."""

    def conflict_s(self, world: World) -> float:
        """Arc length of the conflict point on the ego route [m]."""
        return world.route.junction_s.get(self.spec.text["junction"], math.inf)

    def release(self, world: World, remaining_m: float, ego_speed: float) -> None:
        """Spawn the actor."""
        speed = self.spec.numeric["speed_mps"]
        ego_v = max(ego_speed, 4.0)
        runner_gap = speed * max(remaining_m, 0.0) / ego_v
        first = self.spec.edges[0]
        length = world.network.edge_length(first)
        pos = min(max(length - runner_gap, 1.0), length - 1.0)
        self._add_vehicle(world, pos, self.spec.depart_lane, speed)
        if self.force_ego_green:
            _give_ego_green(world, self.spec)
        self.reassert(world)

    def reassert(self, world: World) -> None:
        """Through the junction at its speed, whatever the signal and the right of way."""
        libsumo.vehicle.setSpeedMode(self.spec.actor_id, _IGNORE_LIGHTS_AND_PRIORITY)
        libsumo.vehicle.setSpeed(self.spec.actor_id, self.spec.numeric["speed_mps"])
        libsumo.vehicle.setLaneChangeMode(self.spec.actor_id, 0)


class OncomingLeftTurn(RedLightRunner):
    """An oncoming vehicle through the junction where the ego turns left (it does not yield)."""

    force_ego_green = False


def _give_ego_green(world: World, spec: ActorSpec) -> None:
    """Jump the junction's signal program to a phase: ego link green, runner link red."""
    junction = spec.text["junction"]
    ego_link = next((s for s in world.route.stop_lines if s.junction_id == junction), None)
    if ego_link is None or len(spec.edges) < 2:
        return
    runner_link = world.network.tls_link(spec.edges[0], spec.edges[1])
    if runner_link is None or runner_link[0] != ego_link.tls_id:
        return
    tls = ego_link.tls_id
    current = libsumo.trafficlight.getRedYellowGreenState(tls)
    if current[ego_link.link_index] in "gG" and current[runner_link[1]] in "rR":
        return
    logic = libsumo.trafficlight.getAllProgramLogics(tls)[0]
    for index, phase in enumerate(logic.phases):
        st = phase.state
        if st[ego_link.link_index] == "G" and st[runner_link[1]] in "rR":
            libsumo.trafficlight.setPhase(tls, index)
            return


class LeadingBrake(ActorDirector):
    """A vehicle ahead of the ego on its route that brakes hard when the ego closes in."""

    _braking_since: float | None = None

    def trigger_m(self) -> float:
        """Distance that releases the actor [m]."""
        return math.inf  # spawned at start; braking has its own trigger

    def release(self, world: World, remaining_m: float, ego_speed: float) -> None:
        """Spawn the actor."""
        self._add_vehicle(world, self.spec.depart_pos_m, self.spec.depart_lane, 0.0)
        self.reassert(world)

    def reassert(self, world: World) -> None:
        """It keeps its lane (its braking has not begun at a warm-up's end)."""
        libsumo.vehicle.setLaneChangeMode(self.spec.actor_id, 0)

    def after_release(self, world: World, ego_progress_m: float) -> None:
        """Per-step behaviour once released."""
        vid = self.spec.actor_id
        if vid not in libsumo.vehicle.getIDList():
            self.done = True
            return
        if self._braking_since is None:
            lead_s = self._lead_progress(world)
            gap = lead_s - (ego_progress_m + 0.5 * world.ego_length_m)
            if 0.0 < gap <= self.spec.numeric["trigger_m"] and libsumo.vehicle.getSpeed(vid) > 1.0:
                decel = self.spec.numeric["decel_mps2"]
                libsumo.vehicle.setSpeedMode(vid, 0)
                libsumo.vehicle.setDecel(vid, decel)
                libsumo.vehicle.slowDown(vid, 0.0, libsumo.vehicle.getSpeed(vid) / decel)
                self._braking_since = world.time_s
        elif world.time_s - self._braking_since > 6.0:
            libsumo.vehicle.setSpeedMode(vid, 31)
            libsumo.vehicle.setSpeed(vid, -1)
            self.done = True

    def _lead_progress(self, world: World) -> float:
        vid = self.spec.actor_id
        road = libsumo.vehicle.getRoadID(vid)
        base = world.route.edge_start_s.get(road)
        if base is None:
            return math.inf
        return base + libsumo.vehicle.getLanePosition(vid) - 0.5 * libsumo.vehicle.getLength(vid)


class Jaywalker(ActorDirector):
    """A pedestrian who steps onto the road in front of the ego, ignoring vehicles and signals.

    Released when the ego is ``trigger_m`` from the crossing point, or earlier when the ego,
    at its current speed, would reach it within ``lead_time_s``: a walker released on distance
    alone reaches the lane too late for a fast ego and too early for a slow one.
    """

    def update(self, world: World, ego_progress_m: float, ego_speed: float) -> None:
        """Release the actor when its trigger fires."""
        if not self.released:
            remaining = self.conflict_point_s(world) - (ego_progress_m + 0.5 * world.ego_length_m)
            lead = self.spec.numeric["lead_time_s"]
            if remaining > 0 and remaining <= max(self.trigger_m(), ego_speed * lead):
                self.release(world, remaining, ego_speed)
                self.released = True
            return
        self.done = True

    def conflict_s(self, world: World) -> float:
        """Arc length of the conflict point on the ego route [m]."""
        edge = self.spec.text["cross_edge"]
        pos = self.spec.numeric["cross_pos_m"]
        if pos < 0:
            pos = self.spec.depart_pos_m
        return world.route.edge_start_s.get(edge, 0.0) + pos

    def release(self, world: World, remaining_m: float, ego_speed: float) -> None:
        """Spawn the actor."""
        spec = self.spec
        vtype = spec.vtype or "DEFAULT_PEDTYPE"
        libsumo.person.add(spec.actor_id, spec.edges[0], spec.depart_pos_m, typeID=vtype)
        if len(spec.edges) >= 2:
            stages = libsumo.simulation.findIntermodalRoute(
                spec.edges[0], spec.edges[-1], pType=vtype, departPos=spec.depart_pos_m
            )
            for stage in stages:
                libsumo.person.appendStage(spec.actor_id, stage)
        else:
            libsumo.person.appendWalkingStage(spec.actor_id, list(spec.edges), -1)
        world.roles[spec.actor_id] = spec.kind
        self.reassert(world)

    def reassert(self, world: World) -> None:
        """It walks at its own speed."""
        libsumo.person.setSpeed(self.spec.actor_id, self.spec.numeric["speed_mps"])
