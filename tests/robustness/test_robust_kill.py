"""``kill -9`` in the middle of evaluate: finished routes stay intact and a rerun continues.

Also: the writes that matter are atomic (a reader sees the old file or the new one, never half),
including replay's own outputs.
"""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

from defix_sumo.io_utils import read_json
from defix_sumo.record import read_log
from defix_sumo.replay import render as replay_render
from defix_sumo.replay.export import export_scenario
from defix_sumo.replay.load import ReplayError, summarize
from defix_sumo.replay.render import render
from defix_sumo.resources import project_root

ROOT = project_root()


def _evaluate_cmd(routes: Path, out: Path, cfg: Path) -> list[str]:
    return [
        sys.executable,
        "-m",
        "defix_sumo",
        "evaluate",
        "--routes",
        str(routes),
        "--out",
        str(out),
        "--config",
        str(cfg),
        "--vehicles",
        "2",
        "--pedestrians",
        "0",
    ]


def test_kill_9_mid_evaluate_then_resume(tmp_path: Path) -> None:
    routes = tmp_path / "set"
    routes.mkdir()
    for n in range(2):
        shutil.copy(ROOT / "routes" / "short" / f"short_0{n}.rou.xml", routes)
    cfg = tmp_path / "c.yaml"
    cfg.write_text("max_steps: 240\n")
    out = tmp_path / "ev"
    cmd = _evaluate_cmd(routes, out, cfg)
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    first = out / "routes" / "short_00_s0.json"
    deadline = time.monotonic() + 90
    while not first.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    assert first.exists(), "the first route never finished"
    partial = out / "logs" / "short_01_s0.mcap"
    while proc.poll() is None and time.monotonic() < deadline:  # until route 2 has logged chunks
        if partial.exists() and partial.stat().st_size > 65536:
            break
        time.sleep(0.005)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    proc.stderr.close()
    assert proc.returncode == -signal.SIGKILL

    # what was finished is intact
    done = read_json(first)
    assert done["route_id"] == "short_00" and done["steps"] == 240
    log0 = read_log(out / "logs" / "short_00_s0.mcap")
    assert log0.complete and not log0.skipped and log0.result["steps"] == 240
    assert not (out / "routes" / "short_01_s0.json").exists()
    assert not (out / "summary.json").exists()
    # the route in progress left a partial log that replay reads up to the cut
    assert partial.exists()
    s = summarize(partial)
    assert not s["complete"] and s["scores"] is None and s["skipped"]
    assert 0 < s["duration"]["steps"] < 240

    # the rerun continues: route 0 is not run again, route 1 is
    proc2 = subprocess.run(cmd, cwd=ROOT, capture_output=True, text=True, timeout=120)
    assert proc2.returncode == 0, proc2.stderr[-3000:]
    assert "resuming: 1 of 2 route runs already finished" in proc2.stderr
    summary = json.loads((out / "summary.json").read_text())
    assert [e["route_id"] for e in summary["routes"]] == ["short_00", "short_01"]
    assert summary["routes"][0] == done  # untouched, not re-run
    assert read_json(first) == done
    assert read_log(partial).complete  # the interrupted route was driven again from the start
    assert not list(out.rglob(".*.tmp"))


def test_atomic_json_write_survives_kill_9(tmp_path: Path) -> None:
    target = tmp_path / "summary.json"
    script = textwrap.dedent(
        f"""
        from pathlib import Path
        from defix_sumo.io_utils import atomic_write_json
        path = Path({str(target)!r})
        big = ["x" * 100] * 20000
        i = 0
        while True:
            atomic_write_json(path, {{"version": i, "payload": big}})
            i += 1
        """
    )
    proc = subprocess.Popen([sys.executable, "-c", script], cwd=ROOT)
    deadline = time.monotonic() + 30
    while not target.exists() and time.monotonic() < deadline:
        time.sleep(0.01)
    time.sleep(0.4)
    os.kill(proc.pid, signal.SIGKILL)
    proc.wait(timeout=10)
    doc = json.loads(target.read_text())  # never a half-written file
    assert doc["version"] >= 0 and len(doc["payload"]) == 20000
    assert len(list(tmp_path.glob(".summary.json.*.tmp"))) <= 1  # at most the write in flight


def test_replay_outputs_are_atomic(
    real_log: Path, tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    out = tmp_path / "clip.mp4"
    render(real_log, out, t_from=1.0, t_to=1.5)
    before = out.read_bytes()

    real = replay_render._draw_overlays
    calls = {"n": 0}

    def broken(*args, **kwargs):  # noqa: ANN002, ANN003, ANN202
        calls["n"] += 1
        if calls["n"] > 3:
            raise RuntimeError("disk on fire")
        return real(*args, **kwargs)

    monkeypatch.setattr(replay_render, "_draw_overlays", broken)
    with pytest.raises(RuntimeError, match="disk on fire"):
        render(real_log, out, t_from=1.0, t_to=3.0)
    assert out.read_bytes() == before  # the old video is untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == ["clip.mp4"]  # no partial file left

    scen = tmp_path / "s.rou.xml"
    export_scenario(real_log, scen, 5.0)
    old = scen.read_text()
    with pytest.raises(ReplayError):
        export_scenario(real_log, scen, 1e6)
    assert scen.read_text() == old
