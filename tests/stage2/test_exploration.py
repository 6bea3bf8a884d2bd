"""Held ε-greedy exploration: random actions are held for 1..max_hold decisions."""

from __future__ import annotations

import pytest
import torch
from tensordict import TensorDict
from torchrl.data import OneHot

from defix_sumo.stage2.exploration import HeldEGreedyModule

GREEDY = 2


def _actions(module: HeldEGreedyModule, steps: int) -> list[int]:
    spec = OneHot(4)
    out = []
    for _ in range(steps):
        td = TensorDict({"action": spec.encode(torch.tensor(GREEDY))}, [])
        out.append(int(module(td)["action"].long().argmax()))
    return out


def _runs(actions: list[int]) -> list[int]:
    runs, n = [], 1
    for a, b in zip(actions, actions[1:], strict=False):
        if a == b:
            n += 1
        else:
            runs.append(n)
            n = 1
    return runs


def test_eps_zero_is_greedy() -> None:
    torch.manual_seed(0)
    module = HeldEGreedyModule(OneHot(4), eps_init=0.0, eps_end=0.0, max_hold=20)
    assert set(_actions(module, 200)) == {GREEDY}


def test_random_actions_are_held_for_longer_runs_than_plain_eps_greedy() -> None:
    torch.manual_seed(0)
    held = _actions(HeldEGreedyModule(OneHot(4), 1.0, 1.0, max_hold=20), 4000)
    torch.manual_seed(0)
    plain = _actions(HeldEGreedyModule(OneHot(4), 1.0, 1.0, max_hold=1), 4000)
    assert set(held) == set(plain) == {0, 1, 2, 3}  # every action explored
    # uniform draws change every 4/3 decisions on average; holds of 1..20 last ~10.5
    assert sum(_runs(plain)) / len(_runs(plain)) < 2.0
    assert sum(_runs(held)) / len(_runs(held)) > 5.0
    longest_left = max((n for n, a in zip(_runs(held), held, strict=False) if a == 1), default=0)
    assert longest_left >= 15  # long enough to pass a stuck car


def test_eps_anneals_like_torchrl_and_bad_hold_is_refused() -> None:
    module = HeldEGreedyModule(OneHot(4), 1.0, 0.1, annealing_num_steps=10)
    module.step(5)
    assert float(module.eps) == pytest.approx(0.55)
    module.step(100)
    assert float(module.eps) == pytest.approx(0.1)
    with pytest.raises(ValueError, match="max_hold"):
        HeldEGreedyModule(OneHot(4), max_hold=0)
