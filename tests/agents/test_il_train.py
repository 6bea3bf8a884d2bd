from __future__ import annotations

import json
from pathlib import Path

import pytest

from defix_sumo.agents.checkpoint import load_model
from defix_sumo.agents.il_net import KIND
from defix_sumo.config import ConfigError, load_yaml
from defix_sumo.data.synthetic import make_synthetic_dataset
from defix_sumo.stage1.train_il import TrainILConfig, default_config_path, train_il


def _cfg(**optim) -> dict:
    return {
        "data": {"val_fraction": 0.25},
        "model": {"widths": [8, 16, 16, 32, 32]},
        "optim": {"epochs": 2, "batch_size": 16, **optim},
        "run": {"torch_threads": 1},
    }


@pytest.fixture(scope="module")
def data_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    root = tmp_path_factory.mktemp("data")
    make_synthetic_dataset(root, n_routes=4, samples_per_route=24, size=32)
    return root


def test_smoke_run_writes_outputs(data_root: Path, tmp_path: Path) -> None:
    out = tmp_path / "run"
    metrics = train_il(data_root, out, _cfg())
    for name in ("best.pt", "last.pt", "metrics.json", "config.yaml", "run_info.json"):
        assert (out / name).is_file(), name
    hist = json.loads((out / "metrics.json").read_text())["history"]
    assert len(hist) == 2
    assert {
        "train/loss",
        "val/loss",
        "val/f1",
        "val/precision",
        "val/recall",
        "val/accuracy",
    } <= set(hist[0])
    assert metrics["best/epoch"] in (0, 1)
    cfg = TrainILConfig.from_yaml(out / "config.yaml")
    assert cfg.epochs == 2 and cfg.widths == [8, 16, 16, 32, 32]
    assert load_yaml(TrainILConfig, out / "config.yaml") == cfg  # the project's generic loader
    assert len(json.loads((out / "run_info.json").read_text())["val_routes"]) == 1
    model, ckpt = load_model(out / "best.pt", KIND)
    assert ckpt.model_kwargs["in_channels"] == 10 and ckpt.model_kwargs["image_size"] == [32, 32]
    assert len(ckpt.raster_channels) == 10


def test_deterministic_and_resumable(data_root: Path, tmp_path: Path) -> None:
    a = train_il(data_root, tmp_path / "a", _cfg())
    b1 = train_il(data_root, tmp_path / "b", {**_cfg(), "optim": {**_cfg()["optim"], "epochs": 1}})
    assert len(b1["history"]) == 1
    b = train_il(data_root, tmp_path / "b", _cfg())  # resumes from last.pt at epoch 1
    assert len(b["history"]) == 2
    for ra, rb in zip(a["history"], b["history"], strict=True):
        assert ra["train/loss"] == pytest.approx(rb["train/loss"], rel=1e-5)
        assert ra["val/loss"] == pytest.approx(rb["val/loss"], rel=1e-5)


def test_split_seed_keeps_the_validation_routes_of_another_init_seed(
    data_root: Path, tmp_path: Path
) -> None:
    def val_routes(name: str, run: dict) -> tuple[list[str], float]:
        cfg = _cfg()
        cfg["optim"]["epochs"] = 1
        cfg["run"] = {**cfg["run"], **run}
        out = train_il(data_root, tmp_path / name, cfg)
        info = json.loads((tmp_path / name / "run_info.json").read_text())
        return info["val_routes"], out["history"][0]["train/loss"]

    base, base_loss = val_routes("s0", {"seed": 0})
    by_seed = {k: val_routes(f"s{k}", {"seed": k}) for k in (1, 2, 3)}
    assert any(routes != base for routes, _ in by_seed.values())  # the seed moves the split...
    for k in (1, 2, 3):
        routes, loss = val_routes(f"s{k}_split0", {"seed": k, "split_seed": 0})
        assert routes == base  # ...unless split_seed pins it
        assert loss != pytest.approx(base_loss, rel=1e-6)  # while init and shuffle change


def test_unknown_config_key_errors(tmp_path: Path) -> None:
    with pytest.raises(ConfigError, match="optim.lrr"):
        TrainILConfig.from_dict({"optim": {"lrr": 0.1}})
    with pytest.raises(ValueError, match="bogus"):
        TrainILConfig.from_dict({"bogus": 1})
    with pytest.raises(ValueError, match="belongs in section"):
        TrainILConfig.from_dict({"run": {"lr": 0.1}})
    p = tmp_path / "c.yaml"
    p.write_text("optim:\n  epochz: 3\n")
    with pytest.raises(ValueError, match="epochz"):
        TrainILConfig.from_yaml(p)


def test_packaged_default_config_round_trips() -> None:
    cfg = TrainILConfig.default()
    assert cfg.optimizer in ("sgd", "adam") and cfg.epochs >= 1
    assert TrainILConfig.from_dict(cfg.to_dict()) == cfg
    assert load_yaml(TrainILConfig, default_config_path()) == cfg
    assert TrainILConfig() == cfg  # dataclass defaults match the packaged YAML


def test_speed_dropout_masks_survive_a_resume(data_root: Path, tmp_path: Path) -> None:
    # regression: the dropout masks come from torch's global generator, which a resume must
    # restore (last.pt keeps its state), or the resumed epochs draw other masks
    cfg = _cfg()
    cfg["model"] = {**cfg["model"], "speed_dropout": 0.5}
    a = train_il(data_root, tmp_path / "a", cfg)
    train_il(data_root, tmp_path / "b", {**cfg, "optim": {**cfg["optim"], "epochs": 1}})
    b = train_il(data_root, tmp_path / "b", cfg)
    assert [r["train/loss"] for r in b["history"]] == pytest.approx(
        [r["train/loss"] for r in a["history"]], rel=1e-5
    )
