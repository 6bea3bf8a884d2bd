"""What a shipped model's card says about where it came from: commit, machine, paths.

Shared by ``ship`` (a loop iteration's DeFIX agent, ``stage2/ship.py``) and ``ship-il`` (a Stage 1
run's IL agent, ``stage1/ship.py``): a card is written from the run's files on the machine that
ships it, and must name no directory of that machine.
"""

from __future__ import annotations

import os
import platform
import subprocess
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path

from defix_sumo.io_utils import relative_within


def git_commit() -> str:
    """The short commit of the checkout in the working directory (``unknown`` outside git)."""
    out = subprocess.run(
        ["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True, check=False
    )
    return out.stdout.strip() or "unknown"


def cpu_model() -> str:
    """The CPU's model name (``AMD EPYC``), as ``/proc/cpuinfo`` gives it.

    Torch and ONNX Runtime pick kernels by CPU type, so floating-point results, and with them
    a learned agent's trajectories, can differ in the last bits between CPU models: a recorded
    drive is reproduced exactly only on the CPU model that drove it.
    """
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo", encoding="utf-8") as f:
            names = [line.split(":", 1)[1].strip() for line in f if line.startswith("model name")]
        cpu = names[0] if names else cpu
    except OSError:
        pass
    return cpu


def machine_description() -> str:
    """The machine running this: ``2-core AMD EPYC, 24 GiB, no GPU; torch 2.13.0+cpu, SUMO 1.28.0``.

    Read, not typed: hosts of one class differ up to 2× in speed, so a card names the CPU its
    figures came from.
    """
    import torch

    cpu = cpu_model()
    try:
        mem = f", {os.sysconf('SC_PAGE_SIZE') * os.sysconf('SC_PHYS_PAGES') / 2**30:.0f} GiB"
    except (ValueError, OSError, AttributeError):
        mem = ""
    gpu = "a GPU" if torch.cuda.is_available() else "no GPU"
    try:
        sumo = f", SUMO {version('eclipse-sumo')}"
    except PackageNotFoundError:
        sumo = ""
    return f"{os.cpu_count()}-core {cpu}{mem}, {gpu}; torch {torch.__version__}{sumo}"


def shown_path(path: Path) -> str:
    """A path as a card shows it: relative to the working directory, else its last part.

    Never a directory of the machine that shipped it.
    """
    shown = relative_within(path, None)
    return Path(shown).name if Path(shown).is_absolute() else shown
