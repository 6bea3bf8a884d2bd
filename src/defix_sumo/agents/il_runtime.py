"""Where the IL brake net runs at inference: ONNX Runtime, a frozen TorchScript graph, or eager.

Why more than one: at batch 1 on a CPU (one decision per simulation step) almost all of a
forward is per-op overhead, not arithmetic (the net is ~7 M multiply-adds). ONNX Runtime runs the
same graph in ~0.4 of the frozen TorchScript time (the IL agent's whole step: 266–293 → 398–418
steps/s, docs/benchmarks.md), so it is the default. TorchScript is the fallback when the ONNX
export or the runtime fails, eager PyTorch the last resort; all three give the same logits to
float rounding (tested to 1e-5), and the same runtime always gives the same logits.

``DEFIX_SUMO_IL_RUNTIME`` (``onnx`` | ``torchscript`` | ``eager``) pins one, e.g. to compare them;
worker processes inherit it.
"""

from __future__ import annotations

import logging
import os
import tempfile
import warnings
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import torch

from defix_sumo.agents.il_net import BrakeNet

logger = logging.getLogger(__name__)

RUNTIMES = ("onnx", "torchscript", "eager")
"""Inference runtimes, in the order ``auto`` tries them."""
RUNTIME_ENV = "DEFIX_SUMO_IL_RUNTIME"
ONNX_OPSET = 17

LogitFn = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]
"""``(raster uint8 [B,C,H,W], target float32 [B,2], speeds float32 [B,L]) → logits [B]``."""


@dataclass(frozen=True, slots=True)
class CompiledForward:
    """A net's forward on one runtime."""

    runtime: str
    logits: LogitFn


def requested_runtime(runtime: str = "auto") -> str:
    """``runtime``, or the environment's choice when ``auto``; refuses unknown names."""
    choice = os.environ.get(RUNTIME_ENV, "auto") if runtime == "auto" else runtime
    choice = choice.strip().lower() or "auto"
    if choice != "auto" and choice not in RUNTIMES:
        raise ValueError(f"IL runtime must be auto or one of {RUNTIMES}, got {choice!r}")
    return choice


def compile_forward(
    model: BrakeNet, raster_shape: tuple[int, ...], device: torch.device, runtime: str = "auto"
) -> CompiledForward:
    """The fastest runtime that works for ``model`` (or the one asked for, falling back)."""
    choice = requested_runtime(runtime)
    order = list(RUNTIMES) if choice == "auto" else list(RUNTIMES[RUNTIMES.index(choice) :])
    if device.type != "cpu" and "onnx" in order:
        order.remove("onnx")  # the CPU execution provider only
    builders = {"onnx": _onnx_logits, "torchscript": _torchscript_logits, "eager": _eager_logits}
    for name in order:
        try:
            return CompiledForward(name, builders[name](model, raster_shape, device))
        except Exception as exc:  # noqa: BLE001 - any failure of a faster runtime: try the next
            logger.warning("IL runtime %s unavailable (%s); trying the next", name, exc)
    raise RuntimeError("no IL runtime works")  # eager cannot fail to build; kept for mypy


def _example(
    model: BrakeNet, raster_shape: tuple[int, ...], device: torch.device
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    return (
        torch.zeros((1, *raster_shape), dtype=torch.uint8, device=device),
        torch.zeros((1, 2), dtype=torch.float32, device=device),
        torch.zeros((1, model.speed_len), dtype=torch.float32, device=device),
    )


def _onnx_logits(model: BrakeNet, raster_shape: tuple[int, ...], device: torch.device) -> LogitFn:
    """Export to ONNX (a temporary file) and open an ONNX Runtime ``InferenceSession`` on it."""
    import onnxruntime as ort

    with tempfile.TemporaryDirectory(prefix="defix_il_onnx_") as tmp, warnings.catch_warnings():
        path = Path(tmp) / "brake_net.onnx"
        warnings.simplefilter("ignore")  # TracerWarnings about the traced-away input checks
        batch = {0: "batch"}
        torch.onnx.export(
            model,
            _example(model, raster_shape, device),
            path,
            input_names=["raster", "target", "speed"],
            output_names=["logit"],
            dynamic_axes={"raster": batch, "target": batch, "speed": batch, "logit": batch},
            opset_version=ONNX_OPSET,
            dynamo=False,
        )
        graph = path.read_bytes()
    options = ort.SessionOptions()
    # as many threads as torch was given: worker processes run one each (runtime/backend.py)
    options.intra_op_num_threads = max(1, torch.get_num_threads())
    options.inter_op_num_threads = 1
    options.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
    options.log_severity_level = 3
    runner = ort.InferenceSession(graph, options, providers=["CPUExecutionProvider"])

    def logits(raster: np.ndarray, target: np.ndarray, speed: np.ndarray) -> np.ndarray:
        feed = {"raster": raster, "target": target, "speed": speed}
        return np.asarray(runner.run(None, feed)[0], dtype=np.float32).reshape(-1)

    # a runtime that cannot run this graph fails here, not at the first decision
    logits(*(t.cpu().numpy() for t in _example(model, raster_shape, device)))
    return logits


def _torchscript_logits(
    model: BrakeNet, raster_shape: tuple[int, ...], device: torch.device
) -> LogitFn:
    """The forward traced and frozen by TorchScript (~23 % faster than eager at batch 1)."""
    example = _example(model, raster_shape, device)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with torch.inference_mode():
            frozen = torch.jit.freeze(torch.jit.trace(model, example))
            frozen(*example)
    return _torch_logits(frozen, device)


def _eager_logits(model: BrakeNet, raster_shape: tuple[int, ...], device: torch.device) -> LogitFn:
    return _torch_logits(model, device)


def _torch_logits(module: Callable[..., torch.Tensor], device: torch.device) -> LogitFn:
    def logits(raster: np.ndarray, target: np.ndarray, speed: np.ndarray) -> np.ndarray:
        with torch.inference_mode():
            out = module(
                torch.from_numpy(raster).to(device),
                torch.from_numpy(target).to(device),
                torch.from_numpy(speed).to(device),
            )
            return out.float().cpu().numpy().reshape(-1)

    return logits


def sigmoid(logits: np.ndarray) -> np.ndarray:
    """Numerically safe logistic function, float32."""
    x = np.asarray(logits, dtype=np.float32)
    out = np.empty_like(x)
    pos = x >= 0
    out[pos] = 1.0 / (1.0 + np.exp(-x[pos]))
    ex = np.exp(x[~pos])
    out[~pos] = ex / (1.0 + ex)
    return out
