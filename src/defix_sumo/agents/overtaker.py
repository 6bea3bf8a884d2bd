"""``overtaker``: the privileged autopilot that also passes stuck cars — an oracle row.

DeFIX's claim is that RL policies fix the autopilot's one structural failure, waiting for ever
behind a stuck vehicle or a box. This baseline says how much a *scripted* fix with ground truth
earns, so the learned one has a ceiling to be compared against (Table II):

1. drive as the :class:`~defix_sumo.agents.autopilot.Autopilot` (every brake rule on);
2. after ``wait_s`` standing still because of a stuck vehicle or static obstacle (the
   autopilot's ``is_stuck_vehicle_hazard``), shift one lane left (the RL action's waypoint
   shift) and ignore *that* actor in the brake rules;
3. once it is ``clear_behind_m`` behind the ego, return to the route and stop ignoring it.

Everything else still brakes (walkers, lights, same-direction cars, another stuck car); like
the autopilot it does not yield to oncoming traffic, so a pass through the opposite lane of a
one-lane street can end in a collision — an honest property of the oracle, not hidden.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Any, ClassVar

from defix_sumo.agents.autopilot import AutopilotConfig, hazard_flags
from defix_sumo.agents.base import Decision, PrivilegedInputs
from defix_sumo.config import AT_LEAST_0, POSITIVE, Bound
from defix_sumo.metrics.leaderboard import BLOCKED_SPEED_MPS as STANDSTILL_MPS


@dataclass(frozen=True, slots=True)
class OvertakerConfig:
    """When to pass and when the pass is over."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "wait_s": AT_LEAST_0,
        "clear_behind_m": AT_LEAST_0,
        "give_up_s": POSITIVE,
        "step_s": POSITIVE,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    wait_s: float = 2.0
    """Standing time behind a stuck actor before the pass starts [s]."""
    clear_behind_m: float = 8.0
    """The pass ends when the ignored actor's centre is this far behind the ego's [m]."""
    give_up_s: float = 20.0
    """A pass that has not cleared the actor by then is abandoned [s] (it is not passable)."""
    step_s: float = 0.05
    """Simulation step [s] (the episode's default)."""


class Overtaker:
    """Autopilot + a scripted lane-left pass of stuck vehicles and static obstacles."""

    name = "overtaker"
    privileged = True

    def __init__(
        self, config: OvertakerConfig | None = None, rules: AutopilotConfig | None = None
    ) -> None:
        """Store the pass and brake-rule thresholds (defaults when ``None``)."""
        self.config = config or OvertakerConfig()
        self.rules = rules or AutopilotConfig()
        self.reset()

    def reset(self) -> None:
        """Forget any pass in progress."""
        self._standing_s = 0.0
        self._passing: str = ""
        self._passing_s = 0.0
        self._given_up: set[str] = set()
        self.last_flags: dict[str, Any] = {}

    def decide(self, inputs: PrivilegedInputs) -> Decision:
        """The autopilot's brake, with a lane-left pass around a stuck actor."""
        state = inputs.state
        c = self.config
        if self._passing:
            self._passing_s += c.step_s
            actor = next((a for a in state.actors if a.actor_id == self._passing), None)
            if actor is None or self._behind_m(state.ego, actor) >= c.clear_behind_m:
                self._passing = ""
            elif self._passing_s > c.give_up_s:
                self._given_up.add(self._passing)
                self._passing = ""
        if self._passing:
            seen = replace(
                state, actors=tuple(a for a in state.actors if a.actor_id != self._passing)
            )
            self.last_flags = hazard_flags(seen, self.rules)
            return Decision(brake=bool(self.last_flags["brake"]), lane_shift=+1, policy=self.name)

        flags = hazard_flags(state, self.rules)
        self.last_flags = flags
        blocker = flags["vehicle_id"] if flags["is_stuck_vehicle_hazard"] else ""
        if blocker and blocker not in self._given_up and state.ego.speed < STANDSTILL_MPS:
            self._standing_s += c.step_s
        else:
            self._standing_s = 0.0
        if (
            blocker
            and self._standing_s >= c.wait_s
            and not (flags["red_light"] or flags["pedestrian"])
        ):
            self._passing, self._passing_s, self._standing_s = blocker, 0.0, 0.0
            return self.decide(inputs)
        return Decision(brake=bool(flags["brake"]), lane_shift=0, policy=self.name)

    @staticmethod
    def _behind_m(ego: Any, actor: Any) -> float:
        """How far the actor's centre is behind the ego's, along the ego's heading [m]."""
        return -(math.cos(ego.yaw) * (actor.x - ego.x) + math.sin(ego.yaw) * (actor.y - ego.y))
