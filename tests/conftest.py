"""Shared pytest fixtures and the ``--runslow`` switch."""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
EVAL_ROUTE = ROOT / "routes" / "short" / "short_00.rou.xml"


# A test drives what it tests: runs stored by an earlier session (or by a user's main job) in the
# default evaluation cache must not stand in for it. Tests of the cache name their own folder.
os.environ["DEFIX_SUMO_EVAL_CACHE"] = "off"


def pytest_addoption(parser: pytest.Parser) -> None:
    parser.addoption("--runslow", action="store_true", default=False, help="run slow tests")


LONGEST_FIRST = (
    "tests/stage2/test_train_rl.py::test_a_short_training_run_learns_to_pass_the_stuck_car",
    "tests/stage2/test_loop.py::test_tiny_loop_killed_then_resumed_then_reported",
    "tests/stage2/test_policy_classifier.py::test_train_classifier_then_evaluate_defix_from_the_cli",
    "tests/stage2/test_train_rl.py::test_kill_9_mid_training_then_the_same_command_resumes",
    "tests/stage2/test_train_rl.py::test_background_evaluations_select_what_in_process_ones_would",
)
"""Node ids (prefixes) of the default suite's longest tests, run first: with one test process
per core (``-n auto``) a two-minute test handed out last would run alone at the end."""


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    def rank(item: pytest.Item) -> int:
        hits = [i for i, prefix in enumerate(LONGEST_FIRST) if item.nodeid.startswith(prefix)]
        return hits[0] if hits else len(LONGEST_FIRST)

    items.sort(key=rank)  # stable: every other test keeps its collection order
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
