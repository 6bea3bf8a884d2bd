"""The IL models shipped in models/: they load, say how they were made, and drive a route.

``models/il`` is Stage 1's agent (the round chosen on the validation routes); ``models/il_d2``
stays because ``models/defix``'s RL policies and classifier were trained on its frozen features.
"""

from __future__ import annotations

import hashlib
import json
from pathlib import Path

import pytest

from defix_sumo.resources import project_root

MODEL_DIRS = [project_root() / "models" / name for name in ("il", "il_d2")]


@pytest.mark.parametrize("model_dir", MODEL_DIRS, ids=lambda p: p.name)
def test_the_shipped_model_is_documented_and_intact(model_dir: Path) -> None:
    card = json.loads((model_dir / "model.json").read_text())
    for key in ("command", "commit", "config", "metrics", "dataset", "sha256", "machine"):
        assert card.get(key), key
    digest = hashlib.sha256((model_dir / "best.pt").read_bytes()).hexdigest()
    assert digest == card["sha256"], "best.pt is not the file model.json describes"
    assert (model_dir / "config.yaml").is_file() and (model_dir / "metrics.json").is_file()
    assert (model_dir / "best.pt").stat().st_size < 8 * 2**20  # a few MB


@pytest.mark.parametrize("model_dir", MODEL_DIRS, ids=lambda p: p.name)
def test_the_shipped_model_builds_an_il_agent_for_the_default_sensor(model_dir: Path) -> None:
    from defix_sumo.agents.registry import AgentSpec, build_agent

    agent = build_agent(AgentSpec("il", str(model_dir / "best.pt")))
    assert agent.name == "il" and not agent.privileged


@pytest.mark.slow
@pytest.mark.parametrize("model_dir", MODEL_DIRS, ids=lambda p: p.name)
def test_the_shipped_model_evaluates_on_one_route(tmp_path: Path, model_dir: Path) -> None:
    from defix_sumo.cli import main

    out = tmp_path / "eval"
    assert (
        main(
            [
                "evaluate",
                "--agent",
                "il",
                "--checkpoint",
                str(model_dir / "best.pt"),
                "--routes",
                "short",
                "--limit",
                "1",
                "--out",
                str(out),
            ]
        )
        == 0
    )
    summary = json.loads((out / "summary.json").read_text())
    (route,) = summary["routes"]
    assert route["failed"] == "" and route["steps"] > 100 and route["rc"] > 5.0


def test_the_stage1_model_names_the_validation_pick_that_chose_it() -> None:
    card = json.loads((MODEL_DIRS[0] / "model.json").read_text())
    selection = card["selection"]
    assert selection["validation_routes"] == "val"
    picked = max(selection["rounds"], key=lambda r: r["ds"])
    assert picked["agent"] == selection["selected"]
