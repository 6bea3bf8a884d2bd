"""Where the IL brake net runs at inference: ONNX Runtime, a frozen TorchScript graph, or eager.

Why more than one: at batch 1 on a CPU (one decision per simulation step) almost all of a
forward is per-op overhead, not arithmetic (the net is ~7 M multiply-adds). ONNX Runtime runs the
same graph in ~0.4 of the frozen TorchScript time (the IL agent's whole step: 266–293 → 398–418
steps/s, docs/benchmarks.md), so it is the default. TorchScript is the fallback when the ONNX
export or the runtime fails, eager PyTorch the last resort; all three give the same logits to
float rounding (tested to 1e-5), and the same runtime always gives the same logits.

``DEFIX_SUMO_IL_RUNTIME`` (``onnx`` | ``torchscript`` | ``eager``) pins one, e.g. to compare them;
worker processes inherit it.

``with_features=True`` compiles a graph with a second output, the net's fused 704-d feature
(:meth:`~defix_sumo.agents.il_net.BrakeNet.features`): the DeFIX agent's classifier and its RL
policies read those frozen features, so one forward a step serves all three.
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

from defix_sumo.agents.file_cache import FileVersionCache
from defix_sumo.agents.il_net import BrakeNet

logger = logging.getLogger(__name__)

RUNTIMES = ("onnx", "torchscript", "eager")
"""Inference runtimes, in the order ``auto`` tries them."""
RUNTIME_ENV = "DEFIX_SUMO_IL_RUNTIME"
ONNX_OPSET = 17

OutputsFn = Callable[[np.ndarray, np.ndarray, np.ndarray], list[np.ndarray]]
"""``(raster uint8 [B,C,H,W], target float32 [B,2], speeds float32 [B,L])`` → every output of
the graph: ``[logits [B]]``, or ``[logits [B], features [B, 704]]``."""


@dataclass(frozen=True, slots=True)
class CompiledForward:
    """A net's forward on one runtime."""

    runtime: str
    outputs: OutputsFn
    with_features: bool = False

    def logits(self, raster: np.ndarray, target: np.ndarray, speed: np.ndarray) -> np.ndarray:
        """Logits ``[B]`` float32."""
        return np.asarray(self.outputs(raster, target, speed)[0], np.float32).reshape(-1)

    def logits_and_features(
        self, raster: np.ndarray, target: np.ndarray, speed: np.ndarray
    ) -> tuple[np.ndarray, np.ndarray]:
        """Logits ``[B]`` and the fused features ``[B, 704]`` of one forward."""
        if not self.with_features:
            raise RuntimeError("this forward was compiled without features (with_features=False)")
        logits, features = self.outputs(raster, target, speed)
        return np.asarray(logits, np.float32).reshape(-1), np.asarray(features, np.float32)


class _LogitsAndFeatures(torch.nn.Module):
    """A :class:`BrakeNet` whose forward also returns the features its head read."""

    def __init__(self, net: BrakeNet) -> None:
        super().__init__()
        self.net = net
        self.speed_len = net.speed_len

    def forward(
        self, raster: torch.Tensor, target: torch.Tensor, speed: torch.Tensor
    ) -> tuple[torch.Tensor, torch.Tensor]:
        features = self.net.features(raster, target, speed)
        return self.net.head(features).squeeze(-1), features


def requested_runtime(runtime: str = "auto") -> str:
    """``runtime``, or the environment's choice when ``auto``; refuses unknown names."""
    choice = os.environ.get(RUNTIME_ENV, "auto") if runtime == "auto" else runtime
    choice = choice.strip().lower() or "auto"
    if choice != "auto" and choice not in RUNTIMES:
        raise ValueError(f"IL runtime must be auto or one of {RUNTIMES}, got {choice!r}")
    return choice


def compile_forward(
    model: BrakeNet,
    raster_shape: tuple[int, ...],
    device: torch.device,
    runtime: str = "auto",
    *,
    with_features: bool = False,
) -> CompiledForward:
    """The fastest runtime that works for ``model`` (or the one asked for, falling back).

    ``with_features``: the graph also returns the fused features (:class:`CompiledForward`).
    """
    choice = requested_runtime(runtime)
    order = list(RUNTIMES) if choice == "auto" else list(RUNTIMES[RUNTIMES.index(choice) :])
    if device.type != "cpu" and "onnx" in order:
        order.remove("onnx")  # the CPU execution provider only
    builders = {"onnx": _onnx_logits, "torchscript": _torchscript_logits, "eager": _eager_logits}
    module: torch.nn.Module = _LogitsAndFeatures(model).eval() if with_features else model
    for name in order:
        try:
            built = builders[name](module, raster_shape, device)
            return CompiledForward(name, _repeating_last(built), with_features)
        except Exception as exc:  # noqa: BLE001 - any failure of a faster runtime: try the next
            logger.warning("IL runtime %s unavailable (%s); trying the next", name, exc)
    raise RuntimeError("no IL runtime works")  # eager cannot fail to build; kept for mypy


def _repeating_last(run: OutputsFn) -> OutputsFn:
    """``run``, answering a batch-1 call whose inputs equal the last one's with its outputs.

    Why: an ego standing behind a stuck car for the 180 s blocked timer sees the very same
    sensor input step after step (the stuck car does not move, its speed history is all zeros),
    and on the IL agent's `short` drives 60-73 % of the steps repeat the previous step's inputs
    to the bit. The net is a pure function of them, so the answer is the one it gave: not an
    approximation, the same floats. The comparison costs microseconds (the speeds first: they
    differ at once while the ego moves); the copies kept are of the last batch-1 call only.
    """
    last_in: tuple[np.ndarray, np.ndarray, np.ndarray] | None = None
    last_out: list[np.ndarray] = []

    def outputs(raster: np.ndarray, target: np.ndarray, speed: np.ndarray) -> list[np.ndarray]:
        nonlocal last_in, last_out
        batch_one = raster.shape[0] == 1
        if (
            batch_one
            and last_in is not None
            and np.array_equal(speed, last_in[2])
            and np.array_equal(target, last_in[1])
            and np.array_equal(raster, last_in[0])
        ):
            return [o.copy() for o in last_out]
        out = run(raster, target, speed)
        if batch_one:
            last_in = (raster.copy(), target.copy(), speed.copy())
            last_out = [np.array(o, copy=True) for o in out]
        return out

    return outputs


CACHE_SIZE = 8
"""Forwards a process keeps (the IL net and a DeFIX library's policies), oldest dropped."""
_FORWARDS: FileVersionCache[CompiledForward] = FileVersionCache(CACHE_SIZE)
"""Compiled forwards by checkpoint file version, device, runtime and outputs: exporting a
graph takes ~1 s and evaluate builds fresh agents for every route it drives."""


def cached_forward(
    checkpoint_path: str | os.PathLike[str],
    build_model: Callable[[], BrakeNet],
    raster_shape: tuple[int, ...],
    device: torch.device,
    runtime: str = "auto",
    *,
    with_features: bool = False,
) -> CompiledForward:
    """:func:`compile_forward` of a checkpoint's net, once per process and file version.

    ``build_model`` makes the inference net (BatchNorm folded) when it has to be compiled; a
    checkpoint rewritten in place (new mtime or size) is compiled afresh.
    """
    wanted = requested_runtime(runtime)
    return _FORWARDS.get(
        checkpoint_path,
        lambda: compile_forward(
            build_model(), raster_shape, device, wanted, with_features=with_features
        ),
        str(device),
        wanted,
        bool(with_features),
    )


def _example(
    model: torch.nn.Module, raster_shape: tuple[int, ...], device: torch.device
) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
    return (
        torch.zeros((1, *raster_shape), dtype=torch.uint8, device=device),
        torch.zeros((1, 2), dtype=torch.float32, device=device),
        torch.zeros((1, int(model.speed_len)), dtype=torch.float32, device=device),  # type: ignore[arg-type]
    )


def _onnx_logits(
    model: torch.nn.Module, raster_shape: tuple[int, ...], device: torch.device
) -> OutputsFn:
    """Export to ONNX (a temporary file) and open an ONNX Runtime ``InferenceSession`` on it."""
    import onnxruntime as ort

    with tempfile.TemporaryDirectory(prefix="defix_il_onnx_") as tmp, warnings.catch_warnings():
        path = Path(tmp) / "brake_net.onnx"
        warnings.simplefilter("ignore")  # TracerWarnings about the traced-away input checks
        batch = {0: "batch"}
        outputs = ["logit", "features"] if isinstance(model, _LogitsAndFeatures) else ["logit"]
        torch.onnx.export(
            model,
            _example(model, raster_shape, device),
            path,
            input_names=["raster", "target", "speed"],
            output_names=outputs,
            dynamic_axes={name: batch for name in ["raster", "target", "speed", *outputs]},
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

    def run(raster: np.ndarray, target: np.ndarray, speed: np.ndarray) -> list[np.ndarray]:
        return list(runner.run(None, {"raster": raster, "target": target, "speed": speed}))

    # a runtime that cannot run this graph fails here, not at the first decision
    run(*(t.cpu().numpy() for t in _example(model, raster_shape, device)))
    return run


def _torchscript_logits(
    model: torch.nn.Module, raster_shape: tuple[int, ...], device: torch.device
) -> OutputsFn:
    """The forward traced and frozen by TorchScript (~23 % faster than eager at batch 1)."""
    example = _example(model, raster_shape, device)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        with torch.inference_mode():
            frozen = torch.jit.freeze(torch.jit.trace(model, example))
            frozen(*example)
    return _torch_logits(frozen, device)


def _eager_logits(
    model: torch.nn.Module, raster_shape: tuple[int, ...], device: torch.device
) -> OutputsFn:
    return _torch_logits(model, device)


def _torch_logits(module: Callable[..., object], device: torch.device) -> OutputsFn:
    def run(raster: np.ndarray, target: np.ndarray, speed: np.ndarray) -> list[np.ndarray]:
        with torch.inference_mode():
            out = module(
                torch.from_numpy(raster).to(device),
                torch.from_numpy(target).to(device),
                torch.from_numpy(speed).to(device),
            )
            outs = out if isinstance(out, tuple) else (out,)
            return [o.float().cpu().numpy() for o in outs]  # type: ignore[union-attr]

    return run


def sigmoid(logits: np.ndarray) -> np.ndarray:
    """Numerically safe logistic function, float32."""
    x = np.asarray(logits, dtype=np.float32)
    out = np.empty_like(x)
    pos = x >= 0
    out[pos] = 1.0 / (1.0 + np.exp(-x[pos]))
    ex = np.exp(x[~pos])
    out[~pos] = ex / (1.0 + ex)
    return out
