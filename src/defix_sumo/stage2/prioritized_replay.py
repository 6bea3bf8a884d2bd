"""Proportional prioritized replay (Schaul et al., 2016) over a TorchRL replay buffer.

TorchRL has this as ``TensorDictPrioritizedReplayBuffer``, but its ``PrioritizedSampler`` needs
the package's C++ sum tree, and the ``_torchrl`` extension of torchrl 0.15 does not load beside
the torch 2.13 CPU build this project pins (``undefined symbol …autograd13_wrap_outputs…``:
"SumSegmentTreeFp32 is not available"). This keeps TorchRL's storage and writer (a
``TensorDictReplayBuffer``) and draws the indices itself: one numpy draw over the stored
priorities per batch, O(N) — 0.6 ms at the 40k frames of ``configs/rl.yaml`` (measured); a
30k-frame run with it took 331–374 s, the uniform buffer's 328–352 s.

Samples carry ``priority_weight``, the importance weight TorchRL's ``DQNLoss`` applies to each
transition's TD loss, and the loss writes ``td_error`` (the squared TD error) back into the
sample, from which :meth:`PrioritizedReplay.update` sets the new priorities.
"""

from __future__ import annotations

from typing import Any

import numpy as np
import torch

PRIORITY_EPS = 1e-3
"""Added to every |TD error| so no transition's priority is 0 [reward units × reward_scale]."""


class PrioritizedReplay:
    """Sample a TorchRL buffer in proportion to ``|TD error| ** alpha``.

    Args:
        buffer: the ``TensorDictReplayBuffer`` that stores the transitions.
        capacity: its storage size [frames].
        batch_size: transitions a :meth:`sample` returns.
        alpha: how strongly priorities shape sampling (0 = uniform).
        beta: importance-weight exponent (1 = full correction of the sampling bias).
        seed: seeds the index draws.
    """

    def __init__(
        self, buffer: Any, capacity: int, batch_size: int, alpha: float, beta: float, seed: int
    ) -> None:
        if alpha < 0 or not 0 <= beta <= 1:
            raise ValueError(f"need alpha >= 0 and 0 <= beta <= 1, got {alpha}, {beta}")
        self.buffer = buffer
        self.batch_size = int(batch_size)
        self.alpha, self.beta = float(alpha), float(beta)
        self._priority = np.zeros(int(capacity), np.float64)
        self._max_priority = 1.0
        self._rng = np.random.default_rng(seed)

    def __len__(self) -> int:
        return len(self.buffer)

    def extend(self, batch: Any) -> torch.Tensor:
        """Store ``batch``; new transitions get the highest priority seen (replayed soon)."""
        index = self.buffer.extend(batch)
        self._priority[np.asarray(index).reshape(-1)] = self._max_priority
        return index

    def sample(self) -> Any:
        """A batch drawn by priority, with ``priority_weight`` and its storage ``index``."""
        n = len(self.buffer)
        if n == 0:
            raise RuntimeError("sample() from an empty replay buffer")
        p = self._priority[:n] ** self.alpha
        p /= p.sum()
        index = self._rng.choice(n, size=self.batch_size, p=p)
        weight = (n * p[index]) ** -self.beta
        weight /= weight.max()
        batch = self.buffer[torch.as_tensor(index)]
        batch.set("index", torch.as_tensor(index))
        batch.set("priority_weight", torch.as_tensor(weight, dtype=torch.float32))
        return batch

    def update(self, batch: Any) -> None:
        """New priorities from the ``td_error`` (squared TD error) the loss wrote into ``batch``."""
        error = batch.get("td_error").detach().reshape(-1).clamp_min(0).sqrt().numpy()
        priority = error.astype(np.float64) + PRIORITY_EPS
        self._priority[batch.get("index").numpy().reshape(-1)] = priority
        self._max_priority = max(self._max_priority, float(priority.max()))
