"""The imitation-learning agent: the trained brake net behind the :class:`Agent` protocol.

It decides only whether to brake; steering and throttle come from the shared PID controllers.
The brake is ``sigmoid(logit) >= threshold`` (the authors' code truncated the sigmoid instead,
which brakes only at p = 1 and is a known defect).
"""

from __future__ import annotations

import logging
import os
from collections.abc import Sequence
from typing import Any

import numpy as np
import torch

from defix_sumo.agents.base import Decision, SensorObservation
from defix_sumo.agents.checkpoint import Checkpoint, load_model
from defix_sumo.agents.file_cache import FileVersionCache
from defix_sumo.agents.il_net import KIND, BrakeNet
from defix_sumo.agents.il_runtime import cached_forward, sigmoid

logger = logging.getLogger(__name__)

_NETS: FileVersionCache[tuple[BrakeNet, Checkpoint]] = FileVersionCache(4)
"""Inference nets a process has loaded (:func:`_inference_net`)."""


def _inference_net(
    checkpoint_path: str | os.PathLike[str],
    device: torch.device,
    expected_kwargs: dict[str, Any] | None,
    raster_channels: Sequence[str] | None,
) -> tuple[BrakeNet, Checkpoint]:
    """The checkpoint's net, BatchNorm folded, loaded once per process and file version.

    ``evaluate`` builds a fresh agent for every route it drives; loading and folding the net
    took ~0.15 s of each (the compiled forward is cached apart, ``il_runtime.cached_forward``).
    The net is never trained or changed in place here, so the agents of one process share it.
    """

    def load() -> tuple[BrakeNet, Checkpoint]:
        model, ckpt = load_model(
            checkpoint_path,
            KIND,
            expected_kwargs=expected_kwargs,
            expected_raster_channels=raster_channels,
            map_location=device,
        )
        assert isinstance(model, BrakeNet)
        return model.to(device).eval().for_inference(), ckpt

    channels = tuple(raster_channels) if raster_channels is not None else None
    return _NETS.get(checkpoint_path, load, str(device), repr(expected_kwargs), channels)


class ILAgent:
    """Brake decisions from a :class:`~defix_sumo.agents.il_net.BrakeNet` checkpoint.

    The net runs as one graph with two outputs, the brake logit and the fused features
    (:meth:`logits_and_features`), wherever it runs: alone, inside the DeFIX agent (whose
    classifier and policies read the features) or under an RL policy. So a DeFIX drive in which
    IL decided every step *is* this agent's drive, by construction, and the evaluation cache
    keeps it as one (``runtime/evaluate.il_stand_in``).

    Args:
        checkpoint_path: a checkpoint of kind ``"il_brake_net"`` (e.g. ``train_il``'s best.pt).
        device: torch device for inference.
        threshold: brake when the predicted probability is at least this.
        raster_channels: channel names of the sensor that will feed the agent; when given, a
            checkpoint trained on other channels is refused here (CheckpointError) instead of
            failing at the first ``decide``.
        raster_shape: ``(C, H, W)`` of that sensor, checked the same way.
        runtime: ``auto`` (ONNX Runtime, else TorchScript, else eager; ``$DEFIX_SUMO_IL_RUNTIME``
            pins one) or one of :data:`~defix_sumo.agents.il_runtime.RUNTIMES`; see that module.
    """

    name = "il"
    needs_raster = True
    """The episode renders the bird's-eye raster every step for this agent."""
    privileged = False
    """Decides from :class:`~defix_sumo.agents.base.SensorObservation` alone."""

    def __init__(
        self,
        checkpoint_path: str | os.PathLike[str],
        device: str = "cpu",
        threshold: float = 0.5,
        raster_channels: Sequence[str] | None = None,
        raster_shape: Sequence[int] | None = None,
        runtime: str = "auto",
    ) -> None:
        if not 0.0 <= threshold <= 1.0:
            raise ValueError(f"threshold must be in [0, 1], got {threshold}")
        self.device = torch.device(device)
        self.threshold = float(threshold)
        expected = None
        if raster_shape is not None:
            c, h, w = (int(v) for v in raster_shape)
            expected = {"in_channels": c, "image_size": [h, w]}
        self.model, self.checkpoint = _inference_net(
            checkpoint_path, self.device, expected, raster_channels
        )
        ckpt = self.checkpoint
        self.raster_channels = ckpt.raster_channels
        self._raster_shape = (self.model.in_channels, *self.model.image_size)
        forward = cached_forward(
            checkpoint_path,
            lambda: self.model,
            self._raster_shape,
            self.device,
            runtime,
            with_features=True,
        )
        self._forward = forward
        self.runtime = forward.runtime
        """The runtime the net runs on (``onnx``, ``torchscript`` or ``eager``)."""

    def reset(self) -> None:
        """Nothing to forget: the net sees the whole speed history in every input."""

    def _arrays(
        self, batch: Sequence[SensorObservation]
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Checked, contiguous model inputs (the compiled graphs no longer check shapes)."""
        for inp in batch:
            if inp.raster is None:
                raise ValueError("ILAgent needs a bird's-eye raster (inputs.raster is None)")
            if tuple(inp.raster.shape) != self._raster_shape:
                raise ValueError(
                    f"raster shape {tuple(inp.raster.shape)} != model's {self._raster_shape}"
                )
            if np.shape(inp.speed_history) != (self.model.speed_len,):
                raise ValueError(
                    f"speed history shape {np.shape(inp.speed_history)} != "
                    f"model's ({self.model.speed_len},)"
                )
            if np.shape(inp.target_ego) != (2,):
                raise ValueError(f"target_ego shape {np.shape(inp.target_ego)} != (2,)")
        if len(batch) == 1:  # the per-step case: views, no stacking copies
            inp = batch[0]
            assert inp.raster is not None
            return (
                np.ascontiguousarray(inp.raster, dtype=np.uint8)[None],
                np.ascontiguousarray(inp.target_ego, dtype=np.float32)[None],
                np.ascontiguousarray(inp.speed_history, dtype=np.float32)[None],
            )
        return (
            np.stack([np.asarray(i.raster, dtype=np.uint8) for i in batch]),
            np.stack([np.asarray(i.target_ego, dtype=np.float32) for i in batch]),
            np.stack([np.asarray(i.speed_history, dtype=np.float32) for i in batch]),
        )

    def brake_probabilities(self, batch: Sequence[SensorObservation]) -> np.ndarray:
        """Return the brake probability of each input (one batched forward), float32 ``[N]``."""
        if len(batch) == 0:
            return np.zeros(0, dtype=np.float32)
        return sigmoid(self._forward.logits(*self._arrays(batch)))

    def logits_and_features(self, inputs: SensorObservation) -> tuple[float, np.ndarray]:
        """One forward: the brake logit and the fused features ``[704]``."""
        logits, features = self._forward.logits_and_features(*self._arrays([inputs]))
        return float(logits[0]), features[0]

    def decide_from_logit(self, logit: float) -> Decision:
        """The decision :meth:`decide` makes for a step whose logit is already computed."""
        p = float(sigmoid(np.array([logit], np.float32))[0])
        return Decision(brake=p >= self.threshold, lane_shift=0, policy=self.name)

    def brake_probability(self, inputs: SensorObservation) -> float:
        """Return the brake probability for one step."""
        return float(self.brake_probabilities([inputs])[0])

    def decide(self, inputs: SensorObservation) -> Decision:
        """Brake iff the predicted probability reaches the threshold."""
        return self.decide_from_logit(float(self._forward.logits(*self._arrays([inputs]))[0]))
