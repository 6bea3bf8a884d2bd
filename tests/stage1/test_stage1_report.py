"""The Stage 1 report: Table I rows with the checkpoints' validation brake metrics."""

from __future__ import annotations

import json
from pathlib import Path

from defix_sumo.config import to_dict
from defix_sumo.stage1.run import (
    Stage1Config,
    _blocked_without_scenario_cause,
    _expert_val_metrics,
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
    assert autopilot.endswith("| — | — |")
    assert "| 50.10 ± 2.00 |" in il and il.endswith("| 0.905 (0.90 / 0.91) | — |")
    assert "python -m defix_sumo stage1 --out X" in text and "d0 20000" in text
    assert "| 24 | 3 |" in il  # no stray-blocked count recorded: none shown


def test_blocked_runs_without_a_scenario_actor_ahead_are_counted() -> None:
    stuck = {"type": "agent_blocked", "details": {"scenario_kind": "stuck_vehicle"}}
    stray = {"type": "agent_blocked", "details": {"scenario_kind": "background"}}
    unexplained = {"type": "agent_blocked", "details": {"root_cause": None}}
    crash = {"type": "collision_vehicle", "details": {}}
    summary = {
        "routes": [
            {"infractions": [stuck]},
            {"infractions": [crash, stray]},
            {"infractions": [unexplained]},
            {"infractions": []},
        ]
    }
    assert _blocked_without_scenario_cause(summary) == 2
    row = _row("IL (D2)", 40.0, None) | {"blocked_without_scenario_cause": 1}
    table = {
        "rows": [row],
        "config": to_dict(Stage1Config()),
        "timings": {},
        "command": "c",
        "parts": {},
    }
    assert "| 24 | 3 (1) |" in render_markdown(table, Path("."))


def test_expert_frame_f1_is_shown_when_known(tmp_path: Path) -> None:
    expert = {"f1": 0.934, "precision": 0.9, "recall": 0.97, "accuracy": 0.96}
    row = _row("IL (D1)", 51.0, None) | {"expert_val": expert}
    table = {"rows": [row], "config": to_dict(Stage1Config()), "timings": {}, "command": "c"}
    lines = render_markdown(table, tmp_path).splitlines()
    assert any(line.startswith("| IL (D1)") and line.endswith("| — | 0.934 |") for line in lines)


def test_expert_frame_metrics_use_the_d0_frames_of_the_checkpoints_val_routes(
    tmp_path: Path,
) -> None:
    import numpy as np
    import torch

    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.il_net import KIND, BrakeNet
    from defix_sumo.data import DEFAULT_RASTER_CHANNELS, BrakeDataset
    from defix_sumo.data.synthetic import make_synthetic_dataset

    data = tmp_path / "data"
    make_synthetic_dataset(data, "d0", n_routes=3, samples_per_route=16, size=16)
    make_synthetic_dataset(data, "d1", n_routes=3, samples_per_route=16, size=16, seed=1)
    torch.manual_seed(0)
    net = BrakeNet(10, 16, widths=(8, 16)).eval()
    ckpt = tmp_path / "il" / "best.pt"
    ckpt.parent.mkdir()
    save_checkpoint(ckpt, net, KIND, net.init_kwargs, raster_channels=DEFAULT_RASTER_CHANNELS)
    assert _expert_val_metrics(str(ckpt), data) is None  # no metrics.json: no val routes known
    (ckpt.parent / "metrics.json").write_text(json.dumps({"val_routes": ["r1"]}))
    got = _expert_val_metrics(str(ckpt), data)
    frames = BrakeDataset(data, parts=["d0"], routes=["r1"])
    raster, target, speed, brake = (torch.stack(t) for t in zip(*frames, strict=True))
    with torch.no_grad():
        pred = (torch.sigmoid(net(raster, target, speed)) >= 0.5).numpy()
    assert got is not None and got["accuracy"] == np.mean(pred == (brake.numpy() >= 0.5))


def test_stage1_refuses_to_select_on_a_reported_set() -> None:
    import pytest

    from defix_sumo.config import ConfigError

    Stage1Config().validate()
    with pytest.raises(ConfigError, match="validation_routes = 'short'"):
        Stage1Config(validation_routes="short").validate()
    with pytest.raises(ConfigError, match="train_routes = 'long'"):
        Stage1Config(train_routes="long").validate()
    with pytest.raises(ConfigError, match="eval_rounds"):
        Stage1Config(eval_rounds="best").validate()


def test_the_round_to_ship_is_the_one_that_drives_best_on_the_validation_routes(
    tmp_path: Path,
) -> None:
    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.resources import project_root, resolve_network
    from defix_sumo.runtime.episode import EpisodeConfig
    from defix_sumo.stage1.run import Candidate, select_round

    route = project_root() / "routes" / "train" / "train_23.rou.xml"
    cfg = Stage1Config(
        validation_routes=str(route),
        validation_seeds=(0,),
        workers=1,
        episode=EpisodeConfig(max_steps=1500),
        validation_reference=False,
    )
    rounds = [
        Candidate.single("never brakes", AgentSpec("cruise")),
        Candidate.single("brakes by the rules", AgentSpec("autopilot")),
    ]
    selection = select_round(tmp_path, resolve_network(None), rounds, cfg, lambda _m: None)
    by_name = {r["agent"]: r for r in selection["rounds"]}
    assert by_name["brakes by the rules"]["mean"]["ds"] > by_name["never brakes"]["mean"]["ds"]
    assert selection["selected"] == "brakes by the rules"
    assert by_name["never brakes"]["brake"]["recall"] == 0.0
    written = json.loads((tmp_path / "selection.json").read_text())
    assert written["selected"] == selection["selected"]
    text = render_markdown(
        {"rows": [], "selection": selection, "config": to_dict(cfg), "timings": {}, "command": "c"},
        tmp_path,
    )
    assert "| brakes by the rules **(selected)** |" in text


def test_a_round_whose_best_epoch_is_not_its_last_is_also_validated_at_its_last(
    tmp_path: Path,
) -> None:
    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.stage1.run import Candidate, _slug, _with_last_epochs

    def round_dir(name: str, best_epoch: int) -> AgentSpec:
        folder = tmp_path / name
        folder.mkdir()
        history = [{"epoch": e} for e in range(8)]
        (folder / "metrics.json").write_text(
            json.dumps({"best_epoch": best_epoch, "history": history})
        )
        (folder / "last.pt").write_bytes(b"")
        return AgentSpec("il", str(folder / "best.pt"))

    rounds = [Candidate.single("IL (D0)", round_dir("d0", 7), "a")]
    rounds.append(Candidate.single("IL (D1)", round_dir("d1", 0), "b"))
    got = _with_last_epochs(rounds)
    assert [c.label for c in got] == ["IL (D0)", "IL (D1)", "IL (D1, epoch 8)"]
    assert got[2].specs[0].checkpoint == str(tmp_path / "d1" / "last.pt") and got[2].dataset == "b"
    # several training seeds: the final-epoch row takes every seed's last.pt once one differs
    two = Candidate("IL (D2)", "c", (round_dir("s0", 7), round_dir("s1", 3)), (0, 1))
    rows = _with_last_epochs([two])
    assert [c.label for c in rows] == ["IL (D2)", "IL (D2, epoch 8)"]
    assert [s.checkpoint for s in rows[1].specs] == [
        str(tmp_path / "s0" / "last.pt"),
        str(tmp_path / "s1" / "last.pt"),
    ]
    assert _slug("IL (D1, epoch 8)") == "il_d1_epoch_8" and _slug("IL (D0)") == "il_d0"
