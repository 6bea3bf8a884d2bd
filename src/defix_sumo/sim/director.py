"""The scenario director: releases each adversarial actor of a scenario when its trigger fires.

Each actor is played by its kind's adversary class (:mod:`defix_sumo.sim.adversaries`), looked up
in the kind registry (:data:`~defix_sumo.sim.scenario_kinds.SCENARIO_KINDS`), not in an if/elif
chain; an actor SUMO refuses is dropped with a warning and the route runs on without it.
"""

from __future__ import annotations

import logging

import libsumo

from defix_sumo.sim.adversaries import ActorDirector
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
from defix_sumo.sim.scenario_model import ActorSpec
from defix_sumo.sim.world import World

logger = logging.getLogger(__name__)


class ScenarioDirector:
    """All adversaries of one scenario."""

    def __init__(self, world: World) -> None:
        self.world = world
        self.actors: list[ActorDirector] = [
            SCENARIO_KINDS[spec.kind].director(spec) for spec in world.scenario.actors
        ]
        self.warnings: list[str] = []
        """Actors SUMO refused (the route runs on without them; the result says so)."""

    def update(self, ego_progress_m: float, ego_speed: float) -> None:
        """Fire due triggers; run released actors' behaviours."""
        for actor in self.actors:
            if actor.done:
                continue
            try:
                actor.update(self.world, ego_progress_m, ego_speed)
            except libsumo.TraCIException as exc:
                message = f"scenario actor {actor.spec.actor_id} ({actor.spec.kind}) failed: {exc}"
                logger.warning("%s", message)
                self.warnings.append(message)
                actor.done = True

    def reassert(self) -> None:
        """After a restored state: each released actor's TraCI hold again (its ``reassert``)."""
        for actor in self.actors:
            if actor.released and not actor.done:
                try:
                    actor.reassert(self.world)
                except libsumo.TraCIException:
                    pass  # gone during the warm-up: its next update finds it gone, as unrestored

    def kinds_within(self, ego_progress_m: float, ahead_m: float, behind_m: float) -> set[str]:
        """Kinds of the actors whose conflict point is near the ego's route position.

        Near: from ``behind_m`` behind it to ``ahead_m`` ahead, released or not (ground truth).
        """
        return {
            a.spec.kind
            for a in self.actors
            if -behind_m <= a.conflict_point_s(self.world) - ego_progress_m <= ahead_m
        }

    def specs_by_id(self) -> dict[str, ActorSpec]:
        """Actor id → its spec (for infraction details)."""
        return {a.spec.actor_id: a.spec for a in self.actors}
