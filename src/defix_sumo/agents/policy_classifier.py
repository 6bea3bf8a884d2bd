"""The DeFIX policy classifier: which policy should drive now, from the sensors alone.

Same inputs and trunk as the IL brake net (raster → CNN → 512, target → 64, speed history →
LSTM → 128, concatenated 704 → 64 → 64 → 64), its own weights trained from scratch (the paper
trains IL and classifier separately), and an N-way head: class 0 is the IL agent, class k ≥ 1
the k-th policy of the library. Retrained from scratch whenever the library grows, so N is
fixed per checkpoint and the class names travel with it.
"""

from __future__ import annotations

from collections.abc import Sequence

import torch
from torch import nn

from defix_sumo.agents.checkpoint import register_model
from defix_sumo.agents.il_net import BrakeNet

KIND = "policy_classifier"
"""Checkpoint kind of :class:`PolicyClassifierNet`."""


@register_model(KIND)
class PolicyClassifierNet(BrakeNet):
    """BrakeNet's trunk with an ``n_classes``-way head (logits ``[B, N]``).

    Args:
        class_names: ``["il", POLICY_1, ...]``, the library order.
        **trunk: :class:`~defix_sumo.agents.il_net.BrakeNet`'s arguments.
    """

    def __init__(self, class_names: Sequence[str], **trunk: object) -> None:
        super().__init__(**trunk)  # type: ignore[arg-type]
        if len(class_names) < 2 or class_names[0] != "il":
            raise ValueError(f"class_names must be ['il', policy, ...], got {list(class_names)}")
        self.class_names = [str(n) for n in class_names]
        last = self.head[-1]
        assert isinstance(last, nn.Linear)
        self.head[-1] = nn.Linear(last.in_features, len(self.class_names))

    @property
    def n_classes(self) -> int:
        """Number of classes (IL + library policies)."""
        return len(self.class_names)

    @property
    def init_kwargs(self) -> dict:
        """Constructor arguments, stored in checkpoints to rebuild the net."""
        return {"class_names": list(self.class_names), **super().init_kwargs}

    def forward(
        self, raster: torch.Tensor, target: torch.Tensor, speed_hist: torch.Tensor
    ) -> torch.Tensor:
        """Class logits ``[B, N]``."""
        return self.head(self.features(raster, target, speed_hist))

    @torch.no_grad()
    def vote(
        self, raster: torch.Tensor, target: torch.Tensor, speed_hist: torch.Tensor
    ) -> torch.Tensor:
        """The argmax class of each input ``[B]`` (no gradients)."""
        return self.forward(raster, target, speed_hist).argmax(-1)
