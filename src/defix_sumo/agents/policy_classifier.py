"""The DeFIX policy classifier: which policy should drive now, from the sensors alone.

An N-way head: class 0 is the IL agent, class k ≥ 1 the k-th policy of the library. Retrained
from scratch whenever the library grows, so N is fixed per checkpoint and the class names travel
with it. Two forms (``TrainClassifierConfig.trunk``):

* :class:`PolicyClassifierNet` (``own``, the default): the paper's separate classifier, the IL
  net's trunk (raster → CNN → 512, target → 64, speed history → LSTM → 128) with weights of
  its own trained from scratch.
* :class:`FeatureClassifierNet` (``il_features``): the head (704 → 64 → 64 → 64 → N) on the IL
  net's frozen fused features, one image network a DeFIX step.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import torch
from torch import nn

from defix_sumo.agents.checkpoint import register_model
from defix_sumo.agents.il_net import BrakeNet

KIND = "policy_classifier"
"""Checkpoint kind of :class:`PolicyClassifierNet`."""


Margins = float | Sequence[float] | np.ndarray
"""A classifier's operating point: one margin for all policies or one per class
(:func:`votes_of`)."""


def votes_of(logits: np.ndarray, il_margin: Margins = 0.0) -> np.ndarray:
    """The class each sample's vote picks from logits ``[n, N]``: IL (0) unless a policy wins.

    A policy class ``c`` wins only when its logit beats IL's by more than its margin; of the
    policies that do, the one that beats it by most above its margin gets the wheel. Why a
    margin: rare policy classes are trained with heavy class weights, so at the plain argmax
    (``il_margin`` 0, the same vote) they win states where IL belongs. The margin is the
    classifier's operating point, chosen on validation drives and stored in its checkpoint:
    one for every policy (a float, ``stage2.train_classifier.choose_il_margin``, for a target IL
    recall) or one per class (``N`` floats, the first, IL's, unused;
    ``stage2.train_classifier.choose_class_margins``, also for a target precision per class).
    """
    logits = np.asarray(logits)
    margins = np.asarray(il_margin, dtype=np.float64)
    lead = logits[:, 1:] - logits[:, :1]  # how far each policy beats IL
    if margins.ndim and margins.shape != (logits.shape[1],):
        raise ValueError(f"{len(margins)} class margins for {logits.shape[1]} classes")
    if margins.ndim == 0 or np.all(margins[1:] == margins[1]):
        best = np.argmax(logits[:, 1:], axis=1)  # one margin: the likeliest policy
        margin = np.full(len(logits), float(margins.reshape(-1)[-1]))
    else:
        best = np.argmax(lead - margins[1:], axis=1)
        margin = margins[1:][best]
    won = lead[np.arange(len(logits)), best] > margin
    return np.where(won, best + 1, 0).astype(np.int64)


def vote_of(logits: np.ndarray, il_margin: Margins = 0.0) -> int:
    """:func:`votes_of` for one sample (logits ``[N]`` or ``[1, N]``)."""
    return int(votes_of(np.asarray(logits).reshape(1, -1), il_margin)[0])


def operating_point_of(extra: Mapping[str, Any]) -> float | list[float]:
    """A classifier checkpoint's margins (``extra``): per class, else one, else 0 (argmax)."""
    if "class_margins" in extra:
        return [float(m) for m in extra["class_margins"]]
    return float(extra.get("il_margin", 0.0))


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


HEAD_KIND = "policy_classifier_head"
"""Checkpoint kind of :class:`FeatureClassifierNet`."""


@register_model(HEAD_KIND)
class FeatureClassifierNet(nn.Module):
    """The policy classifier as a head on the IL net's frozen fused features.

    Why a second form: :class:`PolicyClassifierNet` runs a CNN of its own over the raster the IL
    net has just read, so a DeFIX step costs two image networks. This head reads the IL net's
    704 features (image 512 | target 64 | speed 128, the RL policies' state too) through the
    same 704 → 64 → 64 → 64 → N layers: the DeFIX agent computes one forward a step for IL,
    classifier and policies, and the classifier trains in seconds on features computed once.
    It is valid only beside the IL weights it was trained on: ``il_fingerprint``
    (:func:`~defix_sumo.agents.checkpoint.weights_fingerprint`) names them and the DeFIX agent
    refuses any other IL checkpoint.

    Args:
        class_names: ``["il", POLICY_1, ...]``, the library order.
        il_fingerprint: the weights fingerprint of the IL net whose features it reads.
        in_features: feature width (704).
    """

    def __init__(
        self, class_names: Sequence[str], il_fingerprint: str, in_features: int = 704
    ) -> None:
        super().__init__()
        if len(class_names) < 2 or class_names[0] != "il":
            raise ValueError(f"class_names must be ['il', policy, ...], got {list(class_names)}")
        self.class_names = [str(n) for n in class_names]
        self.il_fingerprint = str(il_fingerprint)
        self.in_features = int(in_features)
        self.head = nn.Sequential(
            nn.Linear(self.in_features, 64),
            nn.ReLU(inplace=True),
            nn.Linear(64, 64),
            nn.ReLU(inplace=True),
            nn.Linear(64, 64),
            nn.ReLU(inplace=True),
            nn.Linear(64, len(self.class_names)),
        )

    @property
    def n_classes(self) -> int:
        """Number of classes (IL + library policies)."""
        return len(self.class_names)

    @property
    def init_kwargs(self) -> dict:
        """Constructor arguments, stored in checkpoints to rebuild the net."""
        return {
            "class_names": list(self.class_names),
            "il_fingerprint": self.il_fingerprint,
            "in_features": self.in_features,
        }

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        """Class logits ``[B, N]`` from features ``[B, 704]``."""
        return self.head(features)

    def numpy_logits(self) -> NumpyHead:
        """The head as numpy matrices.

        At batch 1 four small matmuls cost a few µs in numpy against ~50 µs of torch dispatch.
        """
        layers = [m for m in self.head if isinstance(m, nn.Linear)]
        return NumpyHead(
            [m.weight.detach().float().numpy().T.copy() for m in layers],
            [m.bias.detach().float().numpy().copy() for m in layers],
        )


class NumpyHead:
    """Linear layers with ReLUs between them, in numpy (``FeatureClassifierNet.numpy_logits``)."""

    def __init__(self, weights: list[np.ndarray], biases: list[np.ndarray]) -> None:
        self.weights, self.biases = weights, biases

    def __call__(self, features: np.ndarray) -> np.ndarray:
        """Logits ``[..., N]`` of features ``[..., 704]``."""
        h = np.asarray(features, np.float32)
        last = len(self.weights) - 1
        for i, (w, b) in enumerate(zip(self.weights, self.biases, strict=True)):
            h = h @ w + b
            if i < last:
                np.maximum(h, 0.0, out=h)
        return h
