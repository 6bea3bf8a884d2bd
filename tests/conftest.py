"""Shared pytest fixtures and the ``--runslow`` switch."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EVAL_ROUTE = ROOT / "routes" / "short" / "short_00.rou.xml"


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--runslow", action="store_true", default=False, help="run slow tests")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    if config.getoption("--runslow"):
        return
    skip_slow = pytest.mark.skip(reason="slow: pass --runslow")
    for item in items:
        if "slow" in item.keywords:
            item.add_marker(skip_slow)


def evaluate_once(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Run the real CLI evaluate once per session (400 steps of short_00); return its out dir.

    Shared by tests/replay/test_replay.py and tests/robustness/, so a session pays for one run.
    """
    out = tmp_path_factory.getbasetemp() / "replay_eval"
    log = out / "logs" / "short_00_s0.mcap"
    if log.is_file() and (out / "summary.json").is_file():
        return out
    cfg = tmp_path_factory.getbasetemp() / "replay_eval.yaml"
    cfg.write_text("max_steps: 400\n")
    cmd = [sys.executable, "-m", "defix_sumo", "evaluate", "--agent", "autopilot"]
    cmd += ["--routes", str(EVAL_ROUTE), "--out", str(out), "--vehicles", "5", "--pedestrians", "5"]
    cmd += ["--config", str(cfg)]
    proc = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert log.is_file()
    return out


@pytest.fixture(scope="session")
def real_log(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A complete MCAP log of a real 400-step autopilot run (read-only: copy before damaging)."""
    return evaluate_once(tmp_path_factory) / "logs" / "short_00_s0.mcap"
