"""The memory layout the image networks train in on a CPU.

Why channels-last: oneDNN's CPU convolutions, forward and backward, run in NHWC without the
reorders NCHW costs them; the IL brake net trains 1.17–1.27× faster on the project's 2-core VM
(``benchmarks/bench_il_train.py``; docs/benchmarks.md, "Stage 1"). The weights keep their values
and their checkpoints load into either layout; inference (ONNX Runtime) is unaffected.
"""

from __future__ import annotations

from typing import TypeVar

import torch
from torch import nn

M = TypeVar("M", bound=nn.Module)


def channels_last(module: M) -> M:
    """``module`` with its 4-D weights in channels-last order (in place; returned for chaining)."""
    return module.to(memory_format=torch.channels_last)  # type: ignore[call-overload,no-any-return]
