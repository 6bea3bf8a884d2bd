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

Per step, an agent that brakes 0.5 s later than the rules and releases 0.5 s later loses half
of a 2 s stop on both counts although it stopped for the same thing. The *onset* figures say
whether it brakes *for* what the rules brake for: each time the rules start braking while the
ego moves, was the agent braking at some step within :data:`ONSET_TOLERANCE_STEPS` of it
(onset recall); each time the agent starts braking while moving, were the rules braking within
that tolerance (onset precision; a brake for nothing the rules see counts against it).
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any

MOVING_SPEED_MPS = 1.0
"""A step counts when the ego moves faster than this [m/s]."""

HAZARD_KINDS: tuple[str, ...] = ("red_light", "vehicle", "pedestrian", "stuck")
"""Hazard kinds reported separately, in table order."""

ONSET_TOLERANCE_STEPS = 20
"""How far apart two brake onsets may lie and still be the same brake [steps] (1 s at 20 Hz:
about the reaction time the leaderboard's human drivers are granted, and the stop of a car at
7 m/s braking at 4.5 m/s² takes 1.6 s)."""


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
    expert_onsets: int = 0
    """Times the rules started braking while the ego moved."""
    expert_onsets_met: int = 0
    """Of those, the ones the agent braked within :data:`ONSET_TOLERANCE_STEPS` of."""
    agent_onsets: int = 0
    """Times the agent started braking while the ego moved."""
    agent_onsets_met: int = 0
    """Of those, the ones the rules braked within :data:`ONSET_TOLERANCE_STEPS` of."""
    # the state of one drive's onset tracking (not counts: not saved, merged or compared)
    _step: int = field(default=0, compare=False, repr=False)
    _last: dict[str, int] = field(
        default_factory=lambda: {"expert": -(10**9), "agent": -(10**9)}, compare=False, repr=False
    )
    """Last step each side braked (any speed)."""
    _before: dict[str, bool] = field(
        default_factory=lambda: {"expert": False, "agent": False}, compare=False, repr=False
    )
    """Whether each side braked on the previous step."""
    _pending: dict[str, list[int]] = field(
        default_factory=lambda: {"expert": [], "agent": []}, compare=False, repr=False
    )
    """Onsets of each side still waiting for the other side's brake [step]."""

    def add(self, hazard: Mapping[str, Any], agent_brake: bool, speed_mps: float) -> None:
        """Count one step (every step of a drive; the rates count moving steps only)."""
        expert = bool(hazard.get("brake"))
        self._track_onsets(expert, bool(agent_brake), speed_mps > MOVING_SPEED_MPS)
        if speed_mps <= MOVING_SPEED_MPS:
            return
        self.moving_steps += 1
        self.expert_brakes += expert
        self.agent_brakes += bool(agent_brake)
        self.both_brake += expert and bool(agent_brake)
        if expert:
            for kind in hazard_kinds(hazard):
                row = self.by_kind.setdefault(kind, [0, 0])
                row[0] += 1
                row[1] += bool(agent_brake)

    def _track_onsets(self, expert: bool, agent: bool, moving: bool) -> None:
        """Open an onset where a side starts braking while moving; meet the other side's."""
        step, tol = self._step, ONSET_TOLERANCE_STEPS
        self._step += 1
        brakes = {"expert": expert, "agent": agent}
        for side, other in (("expert", "agent"), ("agent", "expert")):
            pending = self._pending[side]
            while pending and step - pending[0] > tol:
                pending.pop(0)  # the other side did not brake in time: the onset stays unmet
            if moving and brakes[side] and not self._before[side]:
                met = step - self._last[other] <= tol or brakes[other]
                self._count_onset(side, met)
                if not met:
                    pending.append(step)
        for side, other in (("expert", "agent"), ("agent", "expert")):
            if brakes[side]:
                self._last[side] = step
                for _ in self._pending[other]:
                    self._count_onset(other, met=True, new=False)
                self._pending[other].clear()
            self._before[side] = brakes[side]

    def _count_onset(self, side: str, met: bool, new: bool = True) -> None:
        if side == "expert":
            self.expert_onsets += new
            self.expert_onsets_met += met
        else:
            self.agent_onsets += new
            self.agent_onsets_met += met

    def merge(self, other: BrakeTally) -> None:
        """Add another tally's counts to this one."""
        self.expert_onsets += other.expert_onsets
        self.expert_onsets_met += other.expert_onsets_met
        self.agent_onsets += other.agent_onsets
        self.agent_onsets_met += other.agent_onsets_met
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
            "expert_onsets": self.expert_onsets,
            "expert_onsets_met": self.expert_onsets_met,
            "agent_onsets": self.agent_onsets,
            "agent_onsets_met": self.agent_onsets_met,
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
            expert_onsets=int(data.get("expert_onsets", 0)),
            expert_onsets_met=int(data.get("expert_onsets_met", 0)),
            agent_onsets=int(data.get("agent_onsets", 0)),
            agent_onsets_met=int(data.get("agent_onsets_met", 0)),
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
            "onset_recall": ratio(self.expert_onsets_met, self.expert_onsets),
            "onset_precision": ratio(self.agent_onsets_met, self.agent_onsets),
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
