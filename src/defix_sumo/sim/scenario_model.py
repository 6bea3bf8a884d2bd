"""A validated scenario file as plain data: the ego's route, its actors, what SUMO drives itself.

Kept apart from the reader (:mod:`defix_sumo.sim.scenario_file`) so the modules that read parts
of a file (:mod:`~defix_sumo.sim.mini_scenario`) and the directors that play its actors can use
the types without importing the reader, which imports them.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from defix_sumo.sim.surroundings import Surroundings


@dataclass(frozen=True, slots=True)
class EgoSpec:
    """The ego's route as the scenario file gives it."""

    edges: tuple[str, ...]
    depart_pos_m: float
    depart_lane: int | None
    vtype: str
    length_m: float
    width_m: float


@dataclass(frozen=True, slots=True)
class ActorSpec:
    """One adversarial actor; the scenario director spawns it when its trigger fires."""

    actor_id: str
    kind: str
    tag: str
    edges: tuple[str, ...]
    depart_pos_m: float
    depart_lane: int | None
    vtype: str
    numeric: dict[str, float]
    text: dict[str, str]
    line: int

    def describe(self) -> dict[str, object]:
        """The actor as logged (route info, infractions): enough to rebuild it later."""
        return {
            "id": self.actor_id,
            "kind": self.kind,
            "edges": list(self.edges),
            "depart_pos_m": self.depart_pos_m,
            "params": {**self.numeric, **self.text},
        }


@dataclass(frozen=True, slots=True)
class Scenario:
    """A validated scenario file."""

    path: Path
    route_id: str
    description: str
    ego: EgoSpec
    actors: tuple[ActorSpec, ...]
    vtypes: dict[str, dict[str, str]]
    """vType id → its attributes (ids of the file)."""
    vtype_xml: tuple[str, ...]
    traffic_xml: tuple[str, ...]
    """Elements SUMO drives on its own (plain vehicles, flows, persons)."""
    ego_params: dict[str, str] = field(default_factory=dict)
    """The ego's ``<param>`` key → value (``defix.role``, ``defix.route_id``, and the
    ``defix.mini.*`` params of a mini-scenario, :mod:`defix_sumo.sim.mini_scenario`)."""
    surroundings: Surroundings | None = None
    """A mini-scenario's re-inserted actors and signals (``None``: fresh traffic only),
    :mod:`defix_sumo.sim.surroundings_file`."""
    warnings: tuple[str, ...] = ()
    """What reading the file ignored or dropped: attributes the format does not honour, and
    surrounding actors that no longer fit the network."""
