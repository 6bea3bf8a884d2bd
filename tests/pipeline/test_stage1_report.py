"""The Stage 1 report: Table I rows with the checkpoints' validation brake metrics."""

from __future__ import annotations

import json
from pathlib import Path

from defix_sumo.config import to_dict
from defix_sumo.pipeline.stage1 import (
    Stage1Config,
    _blocked_without_scenario_cause,
    _val_metrics,
    render_markdown,
)


def _row(agent: str, ds: float, val: dict | None) -> dict:
    return {
        "route_set": "short",
        "agent": agent,
        "dataset": "D0 → 20.0k",
        "mean": {"rc": 60.0, "is": 0.9, "ds": ds},
        "std_over_seeds": {"rc": 1.0, "is": 0.01, "ds": 2.0},
        "runs": 24,
        "blocked": 3,
        "val": val,
    }


def test_val_metrics_are_read_from_the_checkpoint_folder(tmp_path: Path) -> None:
    (tmp_path / "metrics.json").write_text(
        json.dumps(
            {
                "best_epoch": 5,
                "best": {
                    "val/f1": 0.91,
                    "val/precision": 0.9,
                    "val/recall": 0.92,
                    "val/accuracy": 0.97,
                },
            }
        )
    )
    assert _val_metrics(str(tmp_path / "best.pt")) == {
        "f1": 0.91,
        "precision": 0.9,
        "recall": 0.92,
        "accuracy": 0.97,
    }
    assert _val_metrics(None) is None
    assert _val_metrics(str(tmp_path / "missing" / "best.pt")) is None


def test_report_lists_each_agent_with_its_validation_f1(tmp_path: Path) -> None:
    table = {
        "rows": [
            _row("Autopilot", 58.2, None),
            _row("IL (D0)", 50.1, {"f1": 0.905, "precision": 0.9, "recall": 0.91, "accuracy": 1}),
        ],
        "config": to_dict(Stage1Config()),
        "timings": {"collect_d0_s": 12.0},
        "command": "python -m defix_sumo stage1 --out X",
        "parts": {"d0": 20000},
    }
    text = render_markdown(table, tmp_path)
    lines = text.splitlines()
    autopilot = next(line for line in lines if line.startswith("| Autopilot"))
    il = next(line for line in lines if line.startswith("| IL (D0)"))
    assert autopilot.endswith("| — |")
    assert "| 50.10 ± 2.00 |" in il and il.endswith("| 0.905 (0.90 / 0.91) |")
    assert "python -m defix_sumo stage1 --out X" in text and "d0 20000" in text
    assert "| 24 | 3 |" in il  # no stray-blocked count recorded: none shown


def test_blocked_runs_without_a_scenario_actor_ahead_are_counted() -> None:
    stuck = {"type": "agent_blocked", "details": {"scenario_actor": {"id": "stuck_vehicle_0"}}}
    stray = {"type": "agent_blocked", "details": {"scenario_kind": "background"}}
    crash = {"type": "collision_vehicle", "details": {}}
    summary = {
        "routes": [{"infractions": [stuck]}, {"infractions": [crash, stray]}, {"infractions": []}]
    }
    assert _blocked_without_scenario_cause(summary) == 1
    row = _row("IL (D2)", 40.0, None) | {"blocked_without_scenario_cause": 1}
    table = {
        "rows": [row],
        "config": to_dict(Stage1Config()),
        "timings": {},
        "command": "c",
        "parts": {},
    }
    assert "| 24 | 3 (1) |" in render_markdown(table, Path("."))
