"""The imitation-learning agent: the trained brake net behind the :class:`Agent` protocol.

It decides only whether to brake; steering and throttle come from the shared PID controllers.
The brake is ``sigmoid(logit) >= threshold`` (the authors' code truncated the sigmoid instead,
which brakes only at p = 1 and is a known defect).
"""

from __future__ import annotations

import logging
import os
import warnings
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import cast

import numpy as np
import torch

from defix_sumo.agents.base import AgentInputs, Decision
from defix_sumo.agents.checkpoint import load_model
from defix_sumo.agents.il_net import KIND, BrakeNet

logger = logging.getLogger(__name__)


class ILAgent:
    """Brake decisions from a :class:`~defix_sumo.agents.il_net.BrakeNet` checkpoint.

    Args:
        checkpoint_path: a checkpoint of kind ``"il_brake_net"`` (e.g. ``train_il``'s best.pt).
        device: torch device for inference.
        threshold: brake when the predicted probability is at least this.
        raster_channels: channel names of the sensor that will feed the agent; when given, a
            checkpoint trained on other channels is refused here (CheckpointError) instead of
            failing at the first ``decide``.
        raster_shape: ``(C, H, W)`` of that sensor, checked the same way.
    """

    name = "il"
    needs_raster = True
    """The episode renders the bird's-eye raster every step for this agent."""

    def __init__(
        self,
        checkpoint_path: str | os.PathLike[str],
        device: str = "cpu",
        threshold: float = 0.5,
        raster_channels: Sequence[str] | None = None,
        raster_shape: Sequence[int] | None = None,
    ) -> None:
        if not 0.0 <= threshold <= 1.0:
            raise ValueError(f"threshold must be in [0, 1], got {threshold}")
        self.device = torch.device(device)
        self.threshold = float(threshold)
        expected = None
        if raster_shape is not None:
            c, h, w = (int(v) for v in raster_shape)
            expected = {"in_channels": c, "image_size": [h, w]}
        model, ckpt = load_model(
            checkpoint_path,
            KIND,
            expected_kwargs=expected,
            expected_raster_channels=raster_channels,
            map_location=self.device,
        )
        assert isinstance(model, BrakeNet)
        self.model: BrakeNet = model.to(self.device).eval().for_inference()
        self.checkpoint = ckpt
        self.raster_channels = ckpt.raster_channels
        self._raster_shape = (self.model.in_channels, *self.model.image_size)
        stat = os.stat(checkpoint_path)
        key = (str(Path(checkpoint_path).resolve()), stat.st_mtime_ns, stat.st_size, str(device))
        forward = _FROZEN_FORWARDS.get(key)
        if forward is None:
            forward = _frozen_forward(self.model, self._raster_shape, self.device)
            _FROZEN_FORWARDS.clear()  # one checkpoint per process at a time is the use case
            _FROZEN_FORWARDS[key] = forward
        self._forward = forward

    def reset(self) -> None:
        """Nothing to forget: the net sees the whole speed history in every input."""

    def _tensors(
        self, batch: Sequence[AgentInputs]
    ) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        rasters = []
        for inp in batch:
            if inp.raster is None:
                raise ValueError("ILAgent needs a bird's-eye raster (inputs.raster is None)")
            if tuple(inp.raster.shape) != self._raster_shape:
                raise ValueError(
                    f"raster shape {tuple(inp.raster.shape)} != model's {self._raster_shape}"
                )
            rasters.append(inp.raster)
            if np.shape(inp.speed_history) != (self.model.speed_len,):
                raise ValueError(
                    f"speed history shape {np.shape(inp.speed_history)} != "
                    f"model's ({self.model.speed_len},)"
                )
            if np.shape(inp.target_ego) != (2,):
                raise ValueError(f"target_ego shape {np.shape(inp.target_ego)} != (2,)")
        if len(batch) == 1:  # the per-step case: no stacking copies
            inp = batch[0]
            return (
                torch.from_numpy(np.ascontiguousarray(inp.raster))[None].to(self.device),
                torch.from_numpy(np.asarray(inp.target_ego, dtype=np.float32))[None].to(
                    self.device
                ),
                torch.from_numpy(np.asarray(inp.speed_history, dtype=np.float32))[None].to(
                    self.device
                ),
            )
        raster = torch.from_numpy(np.stack(rasters)).to(self.device)
        target = torch.from_numpy(
            np.stack([np.asarray(i.target_ego, dtype=np.float32) for i in batch])
        ).to(self.device)
        speed = torch.from_numpy(
            np.stack([np.asarray(i.speed_history, dtype=np.float32) for i in batch])
        ).to(self.device)
        return raster, target, speed

    def brake_probabilities(self, batch: Sequence[AgentInputs]) -> np.ndarray:
        """Return the brake probability of each input (one batched forward), float32 ``[N]``."""
        if len(batch) == 0:
            return np.zeros(0, dtype=np.float32)
        with torch.inference_mode():
            logits = self._forward(*self._tensors(batch))
            return torch.sigmoid(logits).float().cpu().numpy()

    def brake_probability(self, inputs: AgentInputs) -> float:
        """Return the brake probability for one step."""
        return float(self.brake_probabilities([inputs])[0])

    def decide(self, inputs: AgentInputs) -> Decision:
        """Brake iff the predicted probability reaches the threshold."""
        p = self.brake_probability(inputs)
        return Decision(brake=p >= self.threshold, lane_shift=0, policy=self.name)


_FROZEN_FORWARDS: dict[tuple[str, int, int, str], Callable[..., torch.Tensor]] = {}
"""The frozen graph of the last checkpoint loaded in this process: tracing and freezing take
~1.1 s, and evaluate builds a fresh agent for every route it drives."""


def _frozen_forward(
    model: BrakeNet, raster_shape: tuple[int, ...], device: torch.device
) -> Callable[..., torch.Tensor]:
    """The model's forward traced and frozen by TorchScript, or the eager model if that fails.

    Why: at batch 1 on a CPU most of a forward is per-module Python overhead; the frozen graph
    runs the same ops ~23 % faster (1.88 → 1.45 ms, docs/benchmarks.md) and gives identical
    outputs for any batch size (the input checks in ``BrakeNet.features`` are traced away, so
    ``_tensors`` checks shapes instead).
    """
    example = (
        torch.zeros((1, *raster_shape), dtype=torch.uint8, device=device),
        torch.zeros((1, 2), dtype=torch.float32, device=device),
        torch.zeros((1, model.speed_len), dtype=torch.float32, device=device),
    )
    try:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # TracerWarnings about the traced-away input checks
            with torch.inference_mode():
                frozen = torch.jit.freeze(torch.jit.trace(model, example))
                frozen(*example)
    except Exception as exc:  # noqa: BLE001 - any TorchScript failure: run eagerly instead
        logger.warning("TorchScript freeze failed (%s); running the IL net eagerly", exc)
        return model
    return cast("Callable[..., torch.Tensor]", frozen)
