from __future__ import annotations

from pathlib import Path

import pytest
import torch

from defix_sumo.agents.checkpoint import (
    CheckpointError,
    load_checkpoint,
    load_model,
    save_checkpoint,
)
from defix_sumo.agents.il_net import KIND, BrakeNet
from defix_sumo.data import DEFAULT_RASTER_CHANNELS


def _save(path: Path, in_channels: int = 10) -> BrakeNet:
    torch.manual_seed(0)
    net = BrakeNet(in_channels, 16, speed_len=20).eval()
    save_checkpoint(
        path,
        net,
        KIND,
        net.init_kwargs,
        config={"lr": 0.01},
        metrics={"val/f1": 0.5},
        raster_channels=DEFAULT_RASTER_CHANNELS[:in_channels],
    )
    return net


def _inputs():
    g = torch.Generator().manual_seed(1)
    return (
        torch.randint(0, 256, (4, 10, 16, 16), dtype=torch.uint8, generator=g),
        torch.randn(4, 2, generator=g),
        torch.rand(4, 20, generator=g) * 10,
    )


def test_save_load_identical_predictions(tmp_path: Path) -> None:
    path = tmp_path / "m.pt"
    net = _save(path)
    model, ckpt = load_model(path, KIND, expected_raster_channels=DEFAULT_RASTER_CHANNELS)
    assert ckpt.kind == KIND and ckpt.metrics == {"val/f1": 0.5} and ckpt.config == {"lr": 0.01}
    assert ckpt.raster_channels == DEFAULT_RASTER_CHANNELS
    assert not model.training
    with torch.no_grad():
        torch.testing.assert_close(model(*_inputs()), net(*_inputs()), rtol=0, atol=0)
    assert not list(tmp_path.glob(".*tmp*"))  # atomic write leaves no temp file


def test_missing_file(tmp_path: Path) -> None:
    path = tmp_path / "nope.pt"
    with pytest.raises(CheckpointError, match="not found") as e:
        load_checkpoint(path, KIND)
    assert str(path) in str(e.value)


def test_truncated_file(tmp_path: Path) -> None:
    path = tmp_path / "m.pt"
    _save(path)
    data = path.read_bytes()
    path.write_bytes(data[: len(data) // 2])
    with pytest.raises(CheckpointError) as e:
        load_checkpoint(path, KIND)
    assert str(path) in str(e.value)


def test_not_a_torch_file(tmp_path: Path) -> None:
    path = tmp_path / "m.pt"
    path.write_text("hello")
    with pytest.raises(CheckpointError, match="not a readable torch") as e:
        load_checkpoint(path)
    assert str(path) in str(e.value)
    torch.save({"a": 1}, path)
    with pytest.raises(CheckpointError, match="not a defix_sumo.checkpoint"):
        load_checkpoint(path)


def test_wrong_kind(tmp_path: Path) -> None:
    path = tmp_path / "m.pt"
    _save(path)
    with pytest.raises(CheckpointError, match="kind") as e:
        load_checkpoint(path, "dqn")
    assert str(path) in str(e.value)


def test_mismatched_in_channels_and_channel_names(tmp_path: Path) -> None:
    path = tmp_path / "m.pt"
    _save(path, in_channels=8)
    with pytest.raises(CheckpointError, match="in_channels") as e:
        load_model(path, KIND, expected_kwargs={"in_channels": 10})
    assert str(path) in str(e.value)
    with pytest.raises(CheckpointError, match="raster channels"):
        load_model(path, KIND, expected_raster_channels=DEFAULT_RASTER_CHANNELS)


def test_weights_not_fitting_kwargs(tmp_path: Path) -> None:
    path = tmp_path / "m.pt"
    net = BrakeNet(8, 16, speed_len=20)
    save_checkpoint(path, net, KIND, {**net.init_kwargs, "in_channels": 10})
    with pytest.raises(CheckpointError, match="do not fit") as e:
        load_model(path, KIND)
    assert str(path) in str(e.value)
