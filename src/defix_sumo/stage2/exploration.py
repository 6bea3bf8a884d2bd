"""Temporally-extended ε-greedy exploration (Dabney et al., 2021, "εz-greedy").

Plain ε-greedy draws a fresh random action every decision. Passing a stuck car takes ~15–20
decisions of *lane left* in a row (the paper's lane change is a waypoint shift while the action
is held, not a manoeuvre that completes by itself), and any *keep lane* or *lane right* drawn
while beside the car steers back into it: on the bundled mini-scenario 100 uniformly random
episodes gave 100 collisions and no pass, so the Q-values of every state beside the car were
learned from collisions only and the greedy policy braked forever (docs/stage2.md).

Here an exploratory draw picks a random action *and a duration* (uniform in
``1..max_hold`` decisions) and holds it; greedy actions resume when the hold runs out. This is
TorchRL's :class:`~torchrl.modules.EGreedyModule` (same ε schedule, same spec handling, same
``step`` annealing, ε synced to collector workers as a buffer) with a per-environment hold state.
A hold may run on into the next episode for a few decisions: harmless for exploration, and it
spares the module knowing where episodes end.
"""

from __future__ import annotations

import torch
from tensordict import TensorDictBase
from tensordict.utils import expand_as_right
from torchrl.data.tensor_specs import Composite
from torchrl.envs.utils import ExplorationType, exploration_type
from torchrl.modules import EGreedyModule


class HeldEGreedyModule(EGreedyModule):
    """ε-greedy whose random actions are held for a random number of decisions.

    Args:
        spec: the action spec (as for ``EGreedyModule``).
        eps_init: initial probability that a decision starts a random hold.
        eps_end: final probability.
        annealing_num_steps: frames over which ε falls linearly.
        max_hold: longest hold [decisions]; 1 is plain ε-greedy.
    """

    def __init__(
        self,
        spec,  # type: ignore[no-untyped-def]
        eps_init: float = 1.0,
        eps_end: float = 0.05,
        annealing_num_steps: int = 1000,
        *,
        max_hold: int = 20,
    ) -> None:
        if max_hold < 1:
            raise ValueError(f"max_hold must be >= 1, got {max_hold}")
        super().__init__(spec, eps_init, eps_end, annealing_num_steps)
        self.max_hold = int(max_hold)
        self._held: torch.Tensor | None = None
        self._left: torch.Tensor | None = None

    def forward(self, tensordict: TensorDictBase) -> TensorDictBase:
        """Replace the greedy action where a hold is running or starts now."""
        if exploration_type() not in (ExplorationType.RANDOM, None):
            return tensordict
        action = tensordict.get(self.action_key)
        spec = self.spec
        if isinstance(spec, Composite):
            spec = spec[self.action_key]
        batch_shape = action.shape[: action.ndim - spec.ndim]
        if self._held is None or self._held.shape != action.shape:
            self._held = torch.zeros_like(action)
            self._left = torch.zeros(batch_shape, dtype=torch.long)
        assert self._left is not None
        start = (self._left == 0) & (torch.rand(batch_shape) < self.eps)
        if bool(start.any()):
            drawn = spec.rand(batch_shape).to(action.device)
            durations = torch.randint(1, self.max_hold + 1, batch_shape)
            self._held = torch.where(expand_as_right(start, action), drawn, self._held)
            self._left = torch.where(start, durations, self._left)
        active = self._left > 0
        tensordict.set(
            self.action_key, torch.where(expand_as_right(active, action), self._held, action)
        )
        self._left = torch.where(active, self._left - 1, self._left)
        return tensordict
