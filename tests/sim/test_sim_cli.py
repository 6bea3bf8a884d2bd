"""Smoke run of ``python -m defix_sumo evaluate`` on one short scenario, then a resumed rerun."""

from __future__ import annotations

import json
import logging
import os
import subprocess
import sys
from pathlib import Path

import pytest
import sim_kit as kit

from defix_sumo.cli import main
from defix_sumo.record import read_log

ROUTE_KEYS = {"route_id", "seed", "length_m", "rc", "is", "ds", "infractions", "log"}
INFRACTION_KEYS = {"type", "time_s", "x", "y", "other"}
SCORE_KEYS = {"rc", "is", "ds"}


def _evaluate(routes: Path, out: Path) -> subprocess.CompletedProcess[str]:
    env = {**os.environ, "DEFIX_SUMO_ROOT": str(kit.REPO_ROOT)}
    return subprocess.run(
        [
            sys.executable,
            "-m",
            "defix_sumo",
            "evaluate",
            "--agent",
            "autopilot",
            "--routes",
            str(routes),
            "--out",
            str(out),
            "--seeds",
            "0",
        ],
        cwd=routes.parent,
        env=env,
        capture_output=True,
        text=True,
        timeout=300,
    )


def test_cli_evaluate_writes_summary_and_log_and_resumes(
    tmp_path: Path, caplog: pytest.LogCaptureFixture, capsys: pytest.CaptureFixture[str]
) -> None:
    routes = tmp_path / "one_route"
    # 250 m through a signalised junction where a red-light runner hits the autopilot: a short
    # route that still produces an infraction to check the entry format
    kit.write_scenario(
        routes, "runner", kit.ego_xml("mid_r3_d_c4r3 c4r3_c3r3", depart_pos=10.0), kit.runner_xml()
    )
    out = tmp_path / "out"
    proc = _evaluate(routes, out)
    assert proc.returncode == 0, proc.stderr[-3000:]
    assert "Traceback" not in proc.stderr

    summary = json.loads((out / "summary.json").read_text())
    assert summary["agent"] == "autopilot"
    assert summary["route_set"] == "one_route"
    assert summary["seeds"] == [0]
    assert SCORE_KEYS <= set(summary["mean"]) and SCORE_KEYS <= set(summary["std"])
    (entry,) = summary["routes"]
    assert ROUTE_KEYS <= set(entry)
    assert entry["route_id"] == "runner" and entry["seed"] == 0
    assert entry["length_m"] > 200.0
    assert 0.0 <= entry["rc"] <= 100.0 and 0.0 <= entry["is"] <= 1.0
    assert abs(entry["ds"] - entry["rc"] * entry["is"]) < 0.01
    assert summary["mean"]["ds"] == entry["ds"] and summary["std"]["ds"] == 0.0
    assert entry["infractions"], "expected the runner's collision"
    for inf in entry["infractions"]:
        assert INFRACTION_KEYS <= set(inf)
        assert isinstance(inf["time_s"], float) and isinstance(inf["x"], float)
    assert "collision_vehicle" in {i["type"] for i in entry["infractions"]}

    log_path = out / entry["log"]
    assert entry["log"].endswith(".mcap") and log_path.is_file()
    log = read_log(log_path)
    assert log.complete and not log.skipped
    assert log.route_info is not None and log.route_info["route_id"] == "runner"
    assert log.result is not None and log.result["ds"] == entry["ds"]
    assert len(log.infractions) >= len(entry["infractions"])

    # rerun (in-process, the same main() that -m runs, to spare a second interpreter start):
    # the finished job is not driven again
    route_json = out / "routes" / "runner_s0.json"
    stamps = (route_json.stat().st_mtime_ns, log_path.stat().st_mtime_ns)
    caplog.set_level(logging.INFO, logger="defix_sumo")
    rc = main(
        [
            "evaluate",
            "--agent",
            "autopilot",
            "--routes",
            str(routes),
            "--out",
            str(out),
            "--seeds",
            "0",
        ]
    )
    assert rc == 0
    assert (route_json.stat().st_mtime_ns, log_path.stat().st_mtime_ns) == stamps
    assert "resuming: 1 of 1 route runs already finished" in caplog.text
    assert "runner" in capsys.readouterr().out  # the score table is printed again
    assert json.loads((out / "summary.json").read_text())["routes"] == summary["routes"]


def test_evaluate_on_mini_scenarios_reports_their_success_rate(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """The autopilot waits behind the bundled mini's stuck car: 0 successes, said so."""
    mini = kit.REPO_ROOT / "routes" / "mini"
    rc = main(
        [
            "evaluate",
            "--agent",
            "autopilot",
            "--routes",
            str(mini),
            "--out",
            str(tmp_path / "out"),
            "--seeds",
            "0,1",
            "--no-log",
            "--vehicles",
            "0",
            "--pedestrians",
            "0",
        ]
    )
    assert rc == 0
    summary = json.loads((tmp_path / "out" / "summary.json").read_text())
    m = summary["mini_success"]
    assert (m["episodes"], m["successes"], m["rate"]) == (2, 0, 0.0)
    assert m["per_scenario"] == {"mini_stuck_arterial": {"rate": 0.0, "episodes": 2}}
    assert "mini-scenario success: 0 of 2 episodes" in capsys.readouterr().out
