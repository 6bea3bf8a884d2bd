"""Closed-loop brake agreement: whether a driving agent brakes where the expert's rules would.

Open-loop brake F1 on a held-out dataset does not predict driving (Codevilla et al., ECCV 2018):
an IL net can score 0.95 on the expert's frames and still drive through red lights, because the
states it reaches in closed loop are not the expert's. This metric is taken *while the agent
drives*: on every step, the autopilot's brake rules (:func:`~defix_sumo.agents.autopilot.
hazard_flags`, computed by the episode anyway for the reward) are evaluated on the state the
agent is in, and compared with the agent's own brake decision. Privileged, for scoring only:
no agent ever sees it.

Only *moving* steps count (ego speed above :data:`MOVING_SPEED_MPS`): standing still with the
brake on behind a stuck car is easy to agree with and would swamp the figures, while the
inertia failure of behaviour cloning is exactly an agent that does not start braking while it
moves.

* recall = moving steps where both brake / moving steps where the rules brake;
* precision = moving steps where both brake / moving steps where the agent brakes;
* per hazard kind, the recall over the moving steps where that rule fired (``red_light``: a
  red or yellow signal, ``vehicle``: a leading vehicle that is not a scenario's stuck actor,
  ``pedestrian``: a walker, ``stuck``: a stuck vehicle or static obstacle). A step can hold
  several kinds.

An agent that drives *around* a stuck car (an RL policy) does not brake for it: its ``stuck``
recall is low by design; the other kinds still apply to it.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

MOVING_SPEED_MPS = 1.0
"""A step counts when the ego moves faster than this [m/s]."""

HAZARD_KINDS: tuple[str, ...] = ("red_light", "vehicle", "pedestrian", "stuck")
"""Hazard kinds reported separately, in table order."""


def hazard_kinds(hazard: Mapping[str, Any]) -> tuple[str, ...]:
    """The kinds of the rules that fired in one step's ``hazard_flags`` (may be several)."""
    kinds: list[str] = []
    if hazard.get("red_light"):
        kinds.append("red_light")
    stuck = bool(hazard.get("is_stuck_vehicle_hazard"))
    if hazard.get("vehicle") and not stuck:
        kinds.append("vehicle")
    if hazard.get("pedestrian"):
        kinds.append("pedestrian")
    if stuck:
        kinds.append("stuck")
    return tuple(kinds)


@dataclass(slots=True)
class BrakeTally:
    """Counts of one drive (or of many, after :meth:`merge`); JSON in and out."""

    moving_steps: int = 0
    expert_brakes: int = 0
    """Moving steps where the rules brake."""
    agent_brakes: int = 0
    """Moving steps where the agent brakes."""
    both_brake: int = 0
    """Moving steps where both brake."""
    by_kind: dict[str, list[int]] = field(default_factory=dict)
    """Kind → [moving steps where that rule fired, of those where the agent braked]."""

    def add(self, hazard: Mapping[str, Any], agent_brake: bool, speed_mps: float) -> None:
        """Count one step (ignored unless the ego moves)."""
        if speed_mps <= MOVING_SPEED_MPS:
            return
        self.moving_steps += 1
        expert = bool(hazard.get("brake"))
        self.expert_brakes += expert
        self.agent_brakes += bool(agent_brake)
        self.both_brake += expert and bool(agent_brake)
        if expert:
            for kind in hazard_kinds(hazard):
                row = self.by_kind.setdefault(kind, [0, 0])
                row[0] += 1
                row[1] += bool(agent_brake)

    def merge(self, other: BrakeTally) -> None:
        """Add another tally's counts to this one."""
        self.moving_steps += other.moving_steps
        self.expert_brakes += other.expert_brakes
        self.agent_brakes += other.agent_brakes
        self.both_brake += other.both_brake
        for kind, (fired, braked) in other.by_kind.items():
            row = self.by_kind.setdefault(kind, [0, 0])
            row[0] += fired
            row[1] += braked

    def to_json(self) -> dict[str, Any]:
        """Counts, as stored in a route's result."""
        return {
            "moving_steps": self.moving_steps,
            "expert_brakes": self.expert_brakes,
            "agent_brakes": self.agent_brakes,
            "both_brake": self.both_brake,
            "by_kind": {k: list(v) for k, v in sorted(self.by_kind.items())},
        }

    @classmethod
    def from_json(cls, data: Mapping[str, Any]) -> BrakeTally:
        """Inverse of :meth:`to_json`."""
        return cls(
            moving_steps=int(data.get("moving_steps", 0)),
            expert_brakes=int(data.get("expert_brakes", 0)),
            agent_brakes=int(data.get("agent_brakes", 0)),
            both_brake=int(data.get("both_brake", 0)),
            by_kind={k: [int(v[0]), int(v[1])] for k, v in (data.get("by_kind") or {}).items()},
        )

    def rates(self) -> dict[str, Any]:
        """Recall, precision and per-kind recall (``None`` where nothing was there to count)."""

        def ratio(a: int, b: int) -> float | None:
            return a / b if b else None

        return {
            "recall": ratio(self.both_brake, self.expert_brakes),
            "precision": ratio(self.both_brake, self.agent_brakes),
            "expert_brake_share": ratio(self.expert_brakes, self.moving_steps),
            "agent_brake_share": ratio(self.agent_brakes, self.moving_steps),
            "recall_by_kind": {
                k: ratio(self.by_kind[k][1], self.by_kind[k][0])
                for k in HAZARD_KINDS
                if k in self.by_kind
            },
            "counts": self.to_json(),
        }


def pooled_brake_agreement(route_results: Iterable[Mapping[str, Any]]) -> dict[str, Any] | None:
    """Pool the routes' tallies (``brake_agreement`` of each result) into one set of rates.

    Pooled over steps, not averaged over routes: a route with one brake event would otherwise
    weigh as much as one with fifty. ``None`` when no route carries a tally (the ``sumo`` peer,
    whose decisions SUMO makes, or results written before the metric existed).
    """
    total = BrakeTally()
    seen = False
    for route in route_results:
        data = route.get("brake_agreement")
        if data:
            total.merge(BrakeTally.from_json(data))
            seen = True
    return total.rates() if seen else None
