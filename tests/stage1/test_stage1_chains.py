"""Stage 1 with several training seeds and Ross-style DAgger, end to end at a tiny scale."""

from __future__ import annotations

import json
from pathlib import Path

from defix_sumo.config import from_dict
from defix_sumo.data.dataset_store import DatasetStore
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.stage1.run import Stage1Config, render_markdown, run_stage1
from defix_sumo.stage1.train_il import TrainILConfig

ROOT = Path(__file__).resolve().parents[2]
TRAIN = ROOT / "routes" / "short" / "short_04.rou.xml"  # 331 m, the autopilot completes it
VAL = ROOT / "routes" / "train" / "train_23.rou.xml"


def test_each_training_seed_drives_its_own_dagger_chain_and_rounds_are_scored_over_seeds(
    tmp_path: Path,
) -> None:
    episode = from_dict(
        EpisodeConfig, {"max_steps": 250, "traffic": {"vehicles": 5, "pedestrians": 2}}
    )
    cfg = Stage1Config(
        d0_samples=20,
        train_routes=str(TRAIN),
        validation_routes=str(VAL),
        validation_seeds=(0,),
        train_seeds=(0, 1),
        dagger_mode="label",
        dagger_rounds=1,
        dagger_samples=12,
        round_checkpoint="last",
        eval_sets=(),
        workers=1,
        episode=episode,
    )
    train = TrainILConfig(epochs=1, max_batches_per_epoch=2, batch_size=8, val_fraction=0.0)
    out = tmp_path / "s1"
    table = run_stage1(out, cfg, train_config=train)

    # one D0 for both seeds, then one DAgger part per chain, each recorded by its own agent
    counts = DatasetStore(out / "data").counts
    assert counts["d0"] == 20 and 0 < counts["d1s0"] <= 12 and 0 < counts["d1s1"] <= 12
    for seed in (0, 1):
        record = json.loads((out / "dagger" / f"seed{seed}" / "round1" / "round.json").read_text())
        assert record["parts"] == ["d0", f"d1s{seed}"] and record["mode"] == "label"
        assert record["driver_checkpoint"].endswith(f"il_d0_seed{seed}/last.pt")
        trained = json.loads((out / f"il_d0_seed{seed}" / "run_info.json").read_text())
        assert trained["n_train"] == 20

    selection = table["selection"]
    assert [r["agent"] for r in selection["rounds"]] == ["IL (D0)", "IL (D1)"]
    for r in selection["rounds"]:
        per_seed = [p["mean"]["ds"] for p in r["per_seed"]]
        assert [p["train_seed"] for p in r["per_seed"]] == [0, 1]
        assert abs(r["mean"]["ds"] - sum(per_seed) / 2) < 1e-9
        assert r["spread_over"] == "training seeds"
        # the round ships the checkpoint of the training seed that drove best
        best = max(r["per_seed"], key=lambda p: p["mean"]["ds"])
        assert r["checkpoint"] == best["checkpoint"]
    assert selection["reference"]["agent"] == "Autopilot"
    assert (out / "validation_curve.png").stat().st_size > 0
    text = render_markdown(table, out)
    assert "training seeds [0, 1]" in text and "| Autopilot (privileged) |" in text

    # shipping: the selected seed's weights, its config and metrics, a card made from the run
    import hashlib

    from defix_sumo.cli import main

    shipped = tmp_path / "models" / "il"
    assert main(["ship-il", str(out), "--out", str(shipped), "--commit", "abc1234"]) == 0
    card = json.loads((shipped / "model.json").read_text())
    assert card["sha256"] == hashlib.sha256((shipped / "best.pt").read_bytes()).hexdigest()
    assert card["selection"]["selected"] == selection["selected"]
    assert card["checkpoint"]["from"] == str(
        Path(selection["selected_checkpoint"]).relative_to(out)
    )
    assert card["commit"] == "abc1234" and card["dataset"]["d0"] == 20
    assert (shipped / "config.yaml").is_file() and (shipped / "metrics.json").is_file()
    readme = (shipped / "README.md").read_text()
    assert "**(shipped)**" in readme and str(tmp_path) not in json.dumps(card)
    from defix_sumo.agents.registry import AgentSpec, build_agent

    assert build_agent(AgentSpec("il", str(shipped / "best.pt"))).name == "il"
