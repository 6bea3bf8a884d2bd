from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest
import torch

from defix_sumo.agents import il_runtime
from defix_sumo.agents.base import Decision, SensorObservation
from defix_sumo.agents.checkpoint import CheckpointError, save_checkpoint
from defix_sumo.agents.il_agent import ILAgent
from defix_sumo.agents.il_net import KIND, BrakeNet
from defix_sumo.agents.il_runtime import RUNTIME_ENV, RUNTIMES
from defix_sumo.data import DEFAULT_RASTER_CHANNELS


def _inputs(rng: np.random.Generator, size: int = 16) -> SensorObservation:
    # built from arrays alone: no world, no privileged state exists for the agent to read
    return SensorObservation(
        raster=rng.integers(0, 256, (10, size, size), dtype=np.uint8),
        target_ego=rng.normal(size=2).astype(np.float32),
        speed_history=rng.uniform(0, 10, 120).astype(np.float32),
    )


def _expected_proba(net: BrakeNet, inp: SensorObservation) -> float:
    """The eager net's brake probability for one input (what the agent must reproduce)."""
    with torch.no_grad():
        return float(
            net.predict_proba(
                torch.from_numpy(inp.raster[None]),
                torch.from_numpy(inp.target_ego[None]),
                torch.from_numpy(inp.speed_history[None]),
            )[0]
        )


@pytest.fixture
def ckpt(tmp_path: Path) -> tuple[Path, BrakeNet]:
    torch.manual_seed(0)
    net = BrakeNet(10, 16, widths=(8, 16)).eval()
    path = tmp_path / "best.pt"
    save_checkpoint(path, net, KIND, net.init_kwargs, raster_channels=DEFAULT_RASTER_CHANNELS)
    return path, net


def test_agent_matches_model_and_thresholds_sigmoid(ckpt: tuple[Path, BrakeNet]) -> None:
    path, net = ckpt
    rng = np.random.default_rng(0)
    batch = [_inputs(rng) for _ in range(5)]
    agent = ILAgent(path)
    assert agent.name == "il"
    agent.reset()
    probs = agent.brake_probabilities(batch)
    assert probs.shape == (5,)
    for inp, p in zip(batch, probs, strict=True):
        want = _expected_proba(net, inp)
        assert agent.brake_probability(inp) == pytest.approx(want, abs=1e-5)
        assert p == pytest.approx(want, abs=1e-5)
        d = agent.decide(inp)
        assert isinstance(d, Decision)
        assert d == Decision(brake=want >= 0.5, lane_shift=0, policy="il")


def test_threshold_not_truncation(ckpt: tuple[Path, BrakeNet]) -> None:
    """Regression for the authors' truncated sigmoid: p = 0.6 must brake at threshold 0.5."""
    path, _ = ckpt
    inp = _inputs(np.random.default_rng(1))
    agent = ILAgent(path)
    p = agent.brake_probability(inp)
    assert 0.0 < p < 1.0
    assert ILAgent(path, threshold=p).decide(inp).brake
    assert not ILAgent(path, threshold=min(1.0, p + 1e-3)).decide(inp).brake


def test_rejects_missing_or_wrong_raster(ckpt: tuple[Path, BrakeNet]) -> None:
    path, _ = ckpt
    agent = ILAgent(path)
    inp = _inputs(np.random.default_rng(2), size=32)
    with pytest.raises(ValueError, match="raster shape"):
        agent.decide(inp)
    inp = dataclasses.replace(inp, raster=None)
    with pytest.raises(ValueError, match="raster"):
        agent.decide(inp)


def test_optional_sensor_check_at_construction(ckpt: tuple[Path, BrakeNet]) -> None:
    path, _ = ckpt
    ILAgent(path, raster_channels=DEFAULT_RASTER_CHANNELS, raster_shape=(10, 16, 16))
    with pytest.raises(CheckpointError, match="in_channels"):
        ILAgent(path, raster_shape=(9, 16, 16))
    with pytest.raises(CheckpointError, match="raster channels"):
        ILAgent(path, raster_channels=DEFAULT_RASTER_CHANNELS[:9])


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_every_runtime_gives_the_eager_nets_probabilities(
    ckpt: tuple[Path, BrakeNet], runtime: str
) -> None:
    path, net = ckpt
    agent = ILAgent(path, runtime=runtime)
    assert agent.runtime == runtime
    rng = np.random.default_rng(7)
    batch = [_inputs(rng) for _ in range(3)]
    want = [_expected_proba(net, inp) for inp in batch]
    np.testing.assert_allclose(agent.brake_probabilities(batch), want, atol=1e-5)
    assert agent.brake_probability(batch[0]) == pytest.approx(want[0], abs=1e-5)


def test_auto_picks_onnx_runtime_and_falls_back_to_torchscript(
    ckpt: tuple[Path, BrakeNet], monkeypatch: pytest.MonkeyPatch
) -> None:
    path, net = ckpt
    assert ILAgent(path).runtime == "onnx"
    monkeypatch.setenv(RUNTIME_ENV, "torchscript")
    assert ILAgent(path).runtime == "torchscript"  # the environment pins one (workers inherit)
    monkeypatch.delenv(RUNTIME_ENV)

    def broken(*_args: object) -> None:
        raise ImportError("no onnxruntime here")

    monkeypatch.setattr(il_runtime, "_onnx_logits", broken)
    fallback = ILAgent(path, runtime="onnx")
    assert fallback.runtime == "torchscript"
    inp = _inputs(np.random.default_rng(8))
    assert fallback.brake_probability(inp) == pytest.approx(_expected_proba(net, inp), abs=1e-5)
    with pytest.raises(ValueError, match="IL runtime"):
        ILAgent(path, runtime="tensorrt")


def test_compiled_graph_checks_what_the_graph_no_longer_checks(
    ckpt: tuple[Path, BrakeNet],
) -> None:
    path, _ = ckpt
    agent = ILAgent(path)
    inp = _inputs(np.random.default_rng(3))
    inp = dataclasses.replace(inp, speed_history=inp.speed_history[:100])
    with pytest.raises(ValueError, match="speed history shape"):
        agent.decide(inp)
    inp = _inputs(np.random.default_rng(4))
    inp = dataclasses.replace(inp, target_ego=np.zeros(3, np.float32))
    with pytest.raises(ValueError, match="target_ego shape"):
        agent.decide(inp)


def test_compiled_graph_is_reused_per_checkpoint_and_rebuilt_when_the_file_changes(
    ckpt: tuple[Path, BrakeNet],
) -> None:
    path, _ = ckpt
    first = ILAgent(path)
    assert ILAgent(path)._forward is first._forward  # evaluate builds an agent per route
    torch.manual_seed(1)
    other = BrakeNet(10, 16, widths=(8, 16)).eval()
    save_checkpoint(path, other, KIND, other.init_kwargs, raster_channels=DEFAULT_RASTER_CHANNELS)
    fresh = ILAgent(path)
    assert fresh._forward is not first._forward
    inp = _inputs(np.random.default_rng(5))
    want = _expected_proba(other, inp)
    assert fresh.brake_probability(inp) == pytest.approx(want, abs=1e-5)


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_every_runtime_applies_the_speed_window(tmp_path: Path, runtime: str) -> None:
    torch.manual_seed(1)
    net = BrakeNet(10, 16, widths=(8, 16), speed_chunk=10, speed_window=1).eval()
    path = tmp_path / "window.pt"
    save_checkpoint(path, net, KIND, net.init_kwargs, raster_channels=DEFAULT_RASTER_CHANNELS)
    agent = ILAgent(path, runtime=runtime)
    rng = np.random.default_rng(3)
    batch = [_inputs(rng) for _ in range(3)]
    want = [_expected_proba(net, inp) for inp in batch]
    np.testing.assert_allclose(agent.brake_probabilities(batch), want, atol=1e-5)
    # only the newest speed matters to it
    older_changed = dataclasses.replace(
        batch[0], speed_history=np.r_[np.zeros(119, np.float32), batch[0].speed_history[-1:]]
    )
    assert agent.brake_probability(older_changed) == pytest.approx(want[0], abs=1e-5)


@pytest.mark.parametrize("runtime", RUNTIMES)
def test_every_runtime_gives_the_eager_nets_logits_and_features_in_one_forward(
    ckpt: tuple[Path, BrakeNet], runtime: str
) -> None:
    """The IL agent's one graph: the logit a graph without features gives, to the bit (so IL's
    decisions are those of the plain net), and the fused features the classifier head and the RL
    policies read."""
    path, net = ckpt
    agent = ILAgent(path, runtime=runtime)
    assert agent.runtime == runtime
    plain = il_runtime.compile_forward(
        net.for_inference(), agent._raster_shape, torch.device("cpu"), runtime
    )
    assert plain.runtime == runtime
    rng = np.random.default_rng(11)
    for _ in range(20):
        inp = _inputs(rng)
        logit, features = agent.logits_and_features(inp)
        assert np.array_equal(np.float32([logit]), plain.logits(*agent._arrays([inp])))
        assert agent.decide_from_logit(logit) == agent.decide(inp)
    with torch.no_grad():
        want = net.features(
            torch.from_numpy(inp.raster[None]),
            torch.from_numpy(inp.target_ego[None]),
            torch.from_numpy(inp.speed_history[None]),
        )[0].numpy()
    assert features.shape == (704,)
    np.testing.assert_allclose(features, want, atol=1e-5)
    assert float(il_runtime.sigmoid(np.array([logit]))[0]) == pytest.approx(
        _expected_proba(net, inp), abs=1e-5
    )
    with pytest.raises(RuntimeError, match="with_features"):
        plain.logits_and_features(*agent._arrays([inp]))


def test_a_repeated_input_gets_the_last_answer_without_a_forward() -> None:
    """``il_runtime._repeating_last``: the same batch-1 inputs as the last call give its outputs
    (copies) without running the net; any other input, or a batch, runs it."""
    calls = []

    def net(raster: np.ndarray, target: np.ndarray, speed: np.ndarray) -> list[np.ndarray]:
        calls.append(len(raster))
        return [raster.reshape(len(raster), -1).sum(axis=1).astype(np.float32) + speed[:, -1]]

    forward = il_runtime._repeating_last(net)
    rng = np.random.default_rng(0)
    inp = _inputs(rng)
    raster, target, speed = inp.raster[None], inp.target_ego[None], inp.speed_history[None]
    first = forward(raster, target, speed)
    again = forward(raster.copy(), target.copy(), speed.copy())
    assert calls == [1] and np.array_equal(first[0], again[0])
    again[0][:] = -1  # the caller's copy: the remembered answer stays
    assert np.array_equal(forward(raster, target, speed)[0], first[0]) and calls == [1]
    raster[0, 0, 0, 0] ^= 1  # one pixel
    forward(raster, target, speed)
    other_speed = speed.copy()
    other_speed[0, -1] += 1.0
    forward(raster, target, other_speed)
    forward(np.concatenate([raster, raster]), np.r_[target, target], np.r_[speed, speed])
    assert calls == [1, 1, 1, 2]
