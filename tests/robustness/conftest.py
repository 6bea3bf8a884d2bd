"""Fixtures of the robustness suite: the bundled town, and one real evaluate log per session."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from defix_sumo.resources import project_root
from defix_sumo.sim.network import NetworkMap

ROOT = project_root()
NET = ROOT / "networks" / "town05.net.xml"
ROUTE = ROOT / "routes" / "short" / "short_00.rou.xml"


def evaluate_once(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Run the real CLI evaluate once per session (400 steps of short_00); return its out dir.

    Same directory as tests/pipeline/test_replay.py's helper, so a session running both pays
    for a single run.
    """
    out = tmp_path_factory.getbasetemp() / "replay_eval"
    log = out / "logs" / "short_00_s0.mcap"
    if log.is_file() and (out / "summary.json").is_file():
        return out
    cfg = tmp_path_factory.getbasetemp() / "replay_eval.yaml"
    cfg.write_text("max_steps: 400\n")
    cmd = [sys.executable, "-m", "defix_sumo", "evaluate", "--agent", "autopilot"]
    cmd += ["--routes", str(ROUTE), "--out", str(out), "--vehicles", "5", "--pedestrians", "5"]
    cmd += ["--config", str(cfg)]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert log.is_file()
    return out


@pytest.fixture(scope="session")
def real_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A complete MCAP log of a real 400-step autopilot run (read-only: copy before damaging)."""
    return evaluate_once(tmp_path_factory) / "logs" / "short_00_s0.mcap"


@pytest.fixture(scope="session")
def real_log_bytes(real_log: Path) -> bytes:
    return real_log.read_bytes()


@pytest.fixture(scope="session")
def town() -> NetworkMap:
    return NetworkMap(NET)
