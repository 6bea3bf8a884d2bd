"""The DeFIX agent's switch: votes → active policy, with the documented hysteresis."""

from __future__ import annotations

import pytest

from defix_sumo.agents.switching import IL_CLASS, PolicySwitch, SwitchConfig


def _run(switch: PolicySwitch, votes: list[int]) -> list[int]:
    return [switch.update(v) for v in votes]


def test_a_few_votes_switch_to_rl_and_it_keeps_control_for_the_hold() -> None:
    s = PolicySwitch(
        3, SwitchConfig(votes_to_switch=3, hold_steps=5, votes_to_return=2, vote_every=1)
    )
    # two votes are not enough; the third hands policy 1 control
    assert _run(s, [1, 1]) == [IL_CLASS, IL_CLASS]
    assert s.update(1) == 1
    # IL votes during the hold change nothing
    assert _run(s, [0, 0, 0, 0]) == [1, 1, 1, 1]
    # the hold is over (5 steps); the IL streak already counts: back to IL
    assert s.update(0) == IL_CLASS
    assert s.switches == 2


def test_isolated_votes_never_switch_and_an_interrupted_streak_starts_again() -> None:
    s = PolicySwitch(
        2, SwitchConfig(votes_to_switch=3, hold_steps=10, votes_to_return=1, vote_every=1)
    )
    assert set(_run(s, [1, 0, 1, 1, 0, 1, 0] * 5)) == {IL_CLASS}
    assert s.switches == 0


def test_after_the_hold_another_policy_can_take_over() -> None:
    s = PolicySwitch(
        3, SwitchConfig(votes_to_switch=2, hold_steps=3, votes_to_return=4, vote_every=1)
    )
    _run(s, [1, 1])
    assert s.active == 1
    assert _run(s, [2, 2, 2]) == [1, 1, 2]  # hold of 3 (steps 1, 2), then 2 has its streak
    assert s.switches == 2
    s.reset()
    assert s.active == IL_CLASS and s.switches == 0


def test_a_steady_run_of_votes_for_another_policy_takes_over_during_the_hold() -> None:
    """The full loop's short_16: two early votes for the wrong policy, then a steady run for the
    right one, which must get the wheel before the hold is over."""
    s = PolicySwitch(
        3, SwitchConfig(votes_to_switch=2, hold_steps=100, votes_to_return=5, vote_every=1)
    )
    assert _run(s, [2, 2]) == [IL_CLASS, 2]
    assert _run(s, [1, 1, 1, 1]) == [2, 2, 1, 1]  # votes_to_swap = 3
    assert s.switches == 2
    # alternating votes for the two policies swap nothing, and IL votes in the hold do nothing
    assert set(_run(s, [2, 1] * 10 + [0] * 20)) == {1}
    never = PolicySwitch(
        3, SwitchConfig(votes_to_switch=2, hold_steps=100, votes_to_swap=50, vote_every=1)
    )
    assert set(_run(never, [2, 2] + [1] * 40)) == {IL_CLASS, 2}


def test_bad_votes_and_configs_are_refused() -> None:
    with pytest.raises(ValueError, match="vote 3"):
        PolicySwitch(3).update(3)
    with pytest.raises(ValueError, match="hold_steps"):
        SwitchConfig(hold_steps=0)
