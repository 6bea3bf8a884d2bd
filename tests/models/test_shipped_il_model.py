"""The IL model shipped in models/il_d2: it loads, says how it was made, and drives a route."""

from __future__ import annotations

import hashlib
import json

import pytest

from defix_sumo.resources import project_root

MODEL_DIR = project_root() / "models" / "il_d2"


def test_the_shipped_model_is_documented_and_intact() -> None:
    card = json.loads((MODEL_DIR / "model.json").read_text())
    for key in ("command", "commit", "config", "metrics", "dataset", "sha256", "machine"):
        assert card.get(key), key
    digest = hashlib.sha256((MODEL_DIR / "best.pt").read_bytes()).hexdigest()
    assert digest == card["sha256"], "best.pt is not the file model.json describes"
    assert (MODEL_DIR / "config.yaml").is_file() and (MODEL_DIR / "metrics.json").is_file()
    assert (MODEL_DIR / "best.pt").stat().st_size < 8 * 2**20  # a few MB


def test_the_shipped_model_builds_an_il_agent_for_the_default_sensor() -> None:
    from defix_sumo.agents.registry import AgentSpec, build_agent

    agent = build_agent(AgentSpec("il", str(MODEL_DIR / "best.pt")))
    assert agent.name == "il" and not agent.privileged


@pytest.mark.slow
def test_the_shipped_model_evaluates_on_one_route(tmp_path) -> None:  # noqa: ANN001
    from defix_sumo.cli import main

    out = tmp_path / "eval"
    assert (
        main(
            [
                "evaluate",
                "--agent",
                "il",
                "--checkpoint",
                str(MODEL_DIR / "best.pt"),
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
