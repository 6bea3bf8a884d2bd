"""Hysteresis between the IL agent and the library's RL policies (the DeFIX agent's switch).

The policy classifier votes for IL (class 0) or one RL policy (class k ≥ 1), every
``vote_every`` steps. Acting
on every vote would flicker between policies whose actions contradict each other (IL keeps the
lane, the RL policy holds "lane left" for 20 decisions to pass a car). The paper switches to RL
"after a few positive votes" and lets it act for 100 steps before handing back; this module
makes those rules explicit and testable:

* IL → policy k after ``votes_to_switch`` consecutive votes for k;
* policy k keeps control from IL for at least ``hold_steps`` steps, whatever the IL votes;
* policy k hands over to another policy j after ``votes_to_swap`` consecutive votes for j,
  during the hold too (j's hold starts afresh);
* after the hold, back to IL after ``votes_to_return`` consecutive IL votes.

Why RL → RL during the hold: the hold keeps control from flickering back to IL mid-manoeuvre,
but the classifier's first votes for an actor seen from afar can name the wrong failure kind
(a stuck car 20 m ahead can draw a few votes for the static-obstacle policy before a steady run
for the stuck-vehicle one). Without the swap the hold would lock the wrong policy onto the
actor for its whole length; with it, a steady run for the right policy takes over.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from defix_sumo.config import AT_LEAST_0, AT_LEAST_1, Bound

IL_CLASS = 0
"""Class index of the IL agent; RL policies are 1..N in library order."""


@dataclass(frozen=True, slots=True)
class SwitchConfig:
    """Thresholds of the hysteresis (steps are simulation steps, 20 Hz)."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "votes_to_switch": AT_LEAST_1,
        "hold_steps": AT_LEAST_1,
        "votes_to_return": AT_LEAST_1,
        "votes_to_swap": AT_LEAST_1,
        "vote_every": AT_LEAST_1,
        "standstill_limit_steps": AT_LEAST_0,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    votes_to_switch: int = 3
    """Consecutive votes for one RL policy that hand it control [steps]."""
    hold_steps: int = 100
    """Steps an RL policy keeps control once given it (the paper's 100)."""
    votes_to_return: int = 5
    """Consecutive IL votes, after the hold, that hand control back to IL [steps]."""
    votes_to_swap: int = 3
    """Consecutive votes for another RL policy that take control from the acting one, hold or
    not [steps]."""
    vote_every: int = 5
    """The classifier votes every this many steps [steps]; the policy in control keeps it in
    between. The vote counts above are then counts of votes (``votes_to_switch`` 3 at
    ``vote_every`` 5 = 15 steps), the hold stays in steps. Why 5, the RL policies' decision
    period: the classifier's forward is the one image network the DeFIX agent adds to the IL
    agent's step, and on the validation routes (``models/defix``, ``val`` × seeds 0–2) voting
    every 5th step scored DS 44.5 against 41.5 every step (paired ΔDS +3.1 ± 2.1 SE), and a
    step with IL acting runs 1.26× faster (docs/benchmarks.md, "IL and DeFIX episodes").
    1 = every step."""
    standstill_limit_steps: int = 600
    """A policy that has held the ego at a standstill this long hands back to IL, and the
    classifier's votes for it count as IL votes until the ego moves again [steps] (30 s at
    20 Hz; the DeFIX agent applies it, ``agents/defix_agent.py``). Why: the classifier votes
    for a policy as long as its actor is ahead, so a policy that waits behind a car it cannot
    pass, or at a junction, would otherwise keep the wheel until the leaderboard's 180-s
    blocked timer ends the route. 30 s is half the reward's 60-s standstill term (τ), which
    every policy was trained to avoid. 0 = no limit."""

    def __post_init__(self) -> None:
        for name in (
            "votes_to_switch",
            "hold_steps",
            "votes_to_return",
            "votes_to_swap",
            "vote_every",
        ):
            if getattr(self, name) < 1:
                raise ValueError(f"SwitchConfig.{name} must be >= 1, got {getattr(self, name)}")
        if self.standstill_limit_steps < 0:
            raise ValueError(
                f"SwitchConfig.standstill_limit_steps must be >= 0, got "
                f"{self.standstill_limit_steps}"
            )


class PolicySwitch:
    """Turns per-step classifier votes into the active policy's class index."""

    def __init__(self, n_classes: int, config: SwitchConfig | None = None) -> None:
        if n_classes < 1:
            raise ValueError(f"n_classes must be >= 1, got {n_classes}")
        self.n_classes = int(n_classes)
        self.config = config or SwitchConfig()
        self.reset()

    def reset(self) -> None:
        """IL in control, no votes counted."""
        self.active = IL_CLASS
        self._held = 0
        self._streak_class = IL_CLASS
        self._streak = 0
        self.switches = 0

    def update(self, vote: int) -> int:
        """Count a vote; return the class that acts from this step for ``vote_every`` steps."""
        if not 0 <= vote < self.n_classes:
            raise ValueError(f"vote {vote} outside 0..{self.n_classes - 1}")
        c = self.config
        if vote == self._streak_class:
            self._streak += 1
        else:
            self._streak_class, self._streak = vote, 1
        if self.active != IL_CLASS:
            self._held += c.vote_every
            if vote not in (IL_CLASS, self.active) and self._streak >= c.votes_to_swap:
                self._give(vote)
                return self.active
            if self._held < c.hold_steps:
                return self.active
        if self.active == IL_CLASS and vote != IL_CLASS and self._streak >= c.votes_to_switch:
            self._give(vote)
        elif vote == IL_CLASS and self.active != IL_CLASS and self._streak >= c.votes_to_return:
            self._give(IL_CLASS)
        return self.active

    def hand_back(self) -> None:
        """IL takes control now, whatever the votes (the DeFIX agent's standstill limit)."""
        if self.active != IL_CLASS:
            self._give(IL_CLASS)
        self._streak_class, self._streak = IL_CLASS, 0

    def _give(self, cls: int) -> None:
        self.active = cls
        self._held = 0
        self.switches += 1
