"""The DQN policy net, the RL agent, and the policy library."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
import torch

from defix_sumo.agents.base import SensorObservation
from defix_sumo.agents.checkpoint import save_checkpoint
from defix_sumo.agents.dqn import KIND, DQNPolicyNet, QHead, RLAgent, policy_from_il
from defix_sumo.agents.il_net import KIND as IL_KIND
from defix_sumo.agents.il_net import BrakeNet
from defix_sumo.agents.policy_library import FORMAT, PolicyEntry, PolicyLibrary
from defix_sumo.errors import CheckpointError


@pytest.fixture
def il_ckpt(tmp_path: Path) -> Path:
    torch.manual_seed(0)
    net = BrakeNet(in_channels=10, image_size=32)
    return save_checkpoint(tmp_path / "il.pt", net, IL_KIND, net.init_kwargs)


def _obs(rng: np.random.Generator) -> SensorObservation:
    # arrays only: no world exists for the agent to read
    return SensorObservation(
        raster=rng.integers(0, 256, (10, 32, 32), dtype=np.uint8),
        target_ego=rng.normal(size=2).astype(np.float32),
        speed_history=rng.uniform(0, 8, 120).astype(np.float32),
    )


def _eager_q(policy: DQNPolicyNet, obs: SensorObservation) -> np.ndarray:
    """The policy net's own eager Q-values for one observation (what the agent must give)."""
    assert obs.raster is not None
    with torch.no_grad():
        return policy(
            torch.from_numpy(obs.raster)[None],
            torch.from_numpy(obs.target_ego)[None],
            torch.from_numpy(obs.speed_history)[None],
        )[0].numpy()


@pytest.mark.parametrize("dueling", [False, True])
def test_q_head_shapes_and_only_the_head_learns(il_ckpt: Path, dueling: bool) -> None:
    policy = policy_from_il(il_ckpt, hidden=(32, 16), dueling=dueling)
    assert QHead(704, (8,), 4, dueling)(torch.zeros(3, 704)).shape == (3, 4)
    raster = torch.randint(0, 255, (5, 10, 32, 32), dtype=torch.uint8)
    q = policy(raster, torch.zeros(5, 2), torch.zeros(5, 120))
    assert q.shape == (5, 4)
    q.sum().backward()
    assert all(p.grad is None for p in policy.features.parameters())
    assert any(p.grad is not None and p.grad.abs().sum() > 0 for p in policy.head.parameters())


def test_frozen_features_are_the_il_nets(il_ckpt: Path) -> None:
    from defix_sumo.agents.checkpoint import load_model

    il, _ = load_model(il_ckpt, IL_KIND)
    policy = policy_from_il(il_ckpt, hidden=(8,), dueling=False)
    args = (
        torch.randint(0, 255, (2, 10, 32, 32), dtype=torch.uint8),
        torch.ones(2, 2),
        torch.ones(2, 120),
    )
    with torch.no_grad():
        torch.testing.assert_close(policy.features(*args), il.features(*args))


def test_rl_agent_round_trip_and_holds_its_action(il_ckpt: Path, tmp_path: Path) -> None:
    policy = policy_from_il(il_ckpt, hidden=(16,), dueling=False)
    path = save_checkpoint(
        tmp_path / "p.pt", policy, KIND, policy.init_kwargs, config={"decision_period": 3}
    )
    agent = RLAgent(path, name="stuck")
    assert agent.name == "rl:stuck" and agent.decision_period == 3 and not agent.privileged
    obs = _obs(np.random.default_rng(0))
    np.testing.assert_allclose(agent.q_values(obs), _eager_q(policy, obs), rtol=1e-5, atol=1e-6)
    agent.reset()
    first = agent.decide(obs)
    other = _obs(np.random.default_rng(1))
    assert agent.decide(other) == first and agent.decide(other) == first  # held 3 steps
    assert first.policy == "rl:stuck"


def test_a_corrupt_policy_checkpoint_names_the_file(tmp_path: Path) -> None:
    bad = tmp_path / "best.pt"
    bad.write_bytes(b"\x80\x04 definitely not a checkpoint")
    with pytest.raises(CheckpointError, match=str(bad)):
        RLAgent(bad)


def test_library_manifest_round_trip(il_ckpt: Path, tmp_path: Path) -> None:
    lib = PolicyLibrary(tmp_path / "lib")
    assert lib.entries() == []
    policy = policy_from_il(il_ckpt, hidden=(8,), dueling=False)
    save_checkpoint(tmp_path / "lib" / "stuck" / "best.pt", policy, KIND, policy.init_kwargs)
    entry = PolicyEntry(
        "stuck", "agent_blocked", "stuck_vehicle", ["a.rou.xml"], 0.9, "stuck/best.pt", frames=100
    )
    lib.add(entry)
    lib.add(PolicyEntry("runner", "collision_vehicle", "red_light_runner", [], 0.5, "r/best.pt"))
    again = PolicyLibrary(tmp_path / "lib")
    assert again.names() == ["stuck", "runner"]
    assert again.get("stuck") == entry
    assert again.checkpoint("stuck") == tmp_path / "lib" / "stuck" / "best.pt"
    with pytest.raises(CheckpointError, match="missing"):
        again.checkpoint("runner")
    with pytest.raises(CheckpointError, match="no policy 'nope'.*stuck, runner"):
        again.get("nope")
    lib.add(PolicyEntry("stuck", "agent_blocked", "stuck_vehicle", [], 1.0, "stuck/best.pt"))
    assert [e.success_rate for e in again.entries()] == [0.5, 1.0]  # replaced by name
    (tmp_path / "lib" / "manifest.json").write_text("[1, 2]")
    with pytest.raises(CheckpointError, match="manifest"):
        again.entries()


def test_the_library_keeps_the_il_checkpoint_its_policies_were_trained_on(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The manifest's ``il_checkpoint`` survives adding and removing policies, and the DeFIX
    agent of the library brakes with that IL net unless told another."""
    from defix_sumo.agents import defix_agent
    from defix_sumo.resources import project_root

    lib = PolicyLibrary(tmp_path / "lib")
    assert lib.il_checkpoint is None
    lib.set_il_checkpoint("models/il/best.pt")
    lib.add(PolicyEntry("stuck", "agent_blocked", "stuck_vehicle", [], 0.9, "s/best.pt"))
    lib.add(PolicyEntry("runner", "collision_vehicle", "red_light_runner", [], 0.5, "r/best.pt"))
    assert lib.remove("runner")
    again = PolicyLibrary(tmp_path / "lib")
    assert again.il_checkpoint == "models/il/best.pt" and again.names() == ["stuck"]

    built: list[Path] = []

    class Recorded:
        def __init__(self, il: Path, clf: Path, lib: Path, switch: object) -> None:
            built.append(Path(il))

    monkeypatch.setattr(defix_agent, "DefixAgent", Recorded)
    defix_agent.defix_from_library(tmp_path / "lib")
    defix_agent.defix_from_library(tmp_path / "lib", il_checkpoint=tmp_path / "other.pt")
    assert built == [project_root() / "models" / "il" / "best.pt", tmp_path / "other.pt"]
    (tmp_path / "old").mkdir()  # a library that names no IL: the first shipped ones'
    (tmp_path / "old" / "manifest.json").write_text(json.dumps({"format": FORMAT}))
    defix_agent.defix_from_library(tmp_path / "old")
    assert built[2] == project_root() / defix_agent.DEFAULT_IL
    (tmp_path / "old" / "manifest.json").write_text(
        json.dumps({"format": FORMAT, "il_checkpoint": 3})
    )
    with pytest.raises(CheckpointError, match="il_checkpoint must be a path"):
        defix_agent.defix_from_library(tmp_path / "old")


def test_dqn_policy_rebuilds_from_its_kwargs(il_ckpt: Path) -> None:
    policy = policy_from_il(il_ckpt, hidden=(8, 8), dueling=True)
    twin = DQNPolicyNet(**policy.init_kwargs)
    twin.load_state_dict(policy.state_dict())
    x = (torch.zeros(1, 10, 32, 32, dtype=torch.uint8), torch.zeros(1, 2), torch.zeros(1, 120))
    torch.testing.assert_close(twin(*x), policy.eval()(*x))


def test_vehicle_grid_appends_the_pooled_vehicles_channel(il_ckpt: Path, tmp_path: Path) -> None:
    from defix_sumo.sensors.raster_config import channel_index

    policy = policy_from_il(il_ckpt, hidden=(8,), dueling=False, vehicle_grid=4)
    assert policy.features.dim == 704 + 16
    raster = torch.zeros(1, 10, 32, 32, dtype=torch.uint8)
    raster[0, channel_index("vehicles"), :8, :8] = 255  # a car in the top-left cell only
    with torch.no_grad():
        f = policy.features(raster, torch.zeros(1, 2), torch.zeros(1, 120))
    grid = f[0, 704:].reshape(4, 4)
    assert grid[0, 0] == 1.0 and grid.sum() == 1.0
    path = save_checkpoint(tmp_path / "p.pt", policy, KIND, policy.init_kwargs)
    agent = RLAgent(path)  # rebuilt from the checkpoint's kwargs, grid included
    assert agent.model.features.vehicle_grid == 4
    assert agent.q_values(_obs(np.random.default_rng(0))).shape == (4,)


def test_grid_encoder_reads_the_pooled_plane_and_learns_with_the_head(
    il_ckpt: Path, tmp_path: Path
) -> None:
    policy = policy_from_il(il_ckpt, hidden=(8,), dueling=False, vehicle_grid=8, grid_encoder=16)
    head = policy.head
    assert head.encoder is not None and head.body[0].in_features == 704 + 16
    feats = torch.zeros(5, 704 + 64)
    feats[0, 704] = 1.0  # one occupied cell changes the Q-values through the CNN
    q = head(feats)
    assert q.shape == (5, 4) and not torch.allclose(q[0], q[1])
    assert head(feats.reshape(1, 5, -1)).shape == (1, 5, 4)  # any leading batch shape
    trainable = {n for n, p in policy.named_parameters() if p.requires_grad}
    assert any(n.startswith("head.encoder.") for n in trainable)
    assert not any(n.startswith("features.") for n in trainable)
    path = save_checkpoint(tmp_path / "p.pt", policy, KIND, policy.init_kwargs)
    agent = RLAgent(path)
    assert agent.model.head.encoder is not None
    assert agent.q_values(_obs(np.random.default_rng(0))).shape == (4,)
    with pytest.raises(ValueError, match="multiple of 4"):
        QHead(704 + 36, (8,), 4, False, grid_encoder=16)
    with pytest.raises(ValueError, match="needs vehicle_grid"):
        policy_from_il(il_ckpt, hidden=(8,), dueling=False, grid_encoder=16)


@pytest.mark.parametrize("runtime", ["onnx", "torchscript", "eager"])
def test_rl_agent_gives_the_eager_nets_q_values_on_every_runtime(
    tmp_path: Path, runtime: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The policy's frozen features run on the IL agent's runtimes (ONNX Runtime first)."""
    from defix_sumo.agents.il_runtime import RUNTIME_ENV

    monkeypatch.setenv(RUNTIME_ENV, runtime)
    torch.manual_seed(2)
    # a backbone whose last map (2×2) the 2×2 pool divides: the shape ONNX export supports
    net = BrakeNet(in_channels=10, image_size=32, widths=(8, 16, 16))
    il = save_checkpoint(tmp_path / "il_small.pt", net, IL_KIND, net.init_kwargs)
    policy = policy_from_il(il, hidden=(16,), dueling=True, vehicle_grid=8)
    path = save_checkpoint(tmp_path / f"p_{runtime}.pt", policy, KIND, policy.init_kwargs)
    agent = RLAgent(path)
    assert agent.runtime == runtime
    for seed in range(3):
        obs = _obs(np.random.default_rng(seed))
        np.testing.assert_allclose(agent.q_values(obs), _eager_q(policy, obs), rtol=1e-4, atol=1e-5)
    wrong = SensorObservation(np.zeros((10, 16, 16), np.uint8), obs.target_ego, obs.speed_history)
    with pytest.raises(ValueError, match=r"\(10, 16, 16\).*\(10, 32, 32\)"):
        agent.q_values(wrong)


@pytest.mark.parametrize("batch", [1, 64])
def test_the_grid_encoders_fast_path_is_the_plain_convolutions(batch: int) -> None:
    """The encoder hands its planes over with channels-last strides for speed; the function,
    and its gradients, stay those of the plain NCHW convolutions."""
    import copy

    from defix_sumo.agents.dqn import GridEncoder

    torch.manual_seed(0)
    fast = GridEncoder(32, 64)
    plain = copy.deepcopy(fast)
    cells = torch.rand(batch, 32 * 32)
    out_fast = fast(cells)
    out_plain = plain.net(cells.reshape(-1, 1, 32, 32).contiguous())
    torch.testing.assert_close(out_fast, out_plain, rtol=1e-6, atol=1e-7)
    out_fast.square().sum().backward()
    out_plain.square().sum().backward()
    for p_fast, p_plain in zip(fast.parameters(), plain.parameters(), strict=True):
        torch.testing.assert_close(p_fast.grad, p_plain.grad, rtol=1e-5, atol=1e-6)


def test_grid_channels_stack_one_pooled_plane_per_channel(il_ckpt: Path, tmp_path: Path) -> None:
    """``grid_channels`` gives the trainable part walkers and lights: each named raster channel
    is its own pooled plane, in the named order, read by a multi-plane encoder."""
    from defix_sumo.config import ConfigError
    from defix_sumo.sensors.raster_config import channel_index
    from defix_sumo.stage2.rl_config import TrainRLConfig

    channels = ["vehicles", "pedestrians", "light_red"]
    policy = policy_from_il(
        il_ckpt, hidden=(8,), dueling=False, vehicle_grid=4, grid_encoder=8, grid_channels=channels
    )
    assert policy.features.dim == 704 + 3 * 16
    assert policy.head.encoder is not None and policy.head.encoder.planes == 3
    raster = torch.zeros(1, 10, 32, 32, dtype=torch.uint8)
    raster[0, channel_index("pedestrians"), 24:, 24:] = 255  # a walker in the last cell
    raster[0, channel_index("light_red"), :8, 8:16] = 255  # a red light in cell (0, 1)
    with torch.no_grad():
        f = policy.features(raster, torch.zeros(1, 2), torch.zeros(1, 120))
    planes = f[0, 704:].reshape(3, 4, 4)
    assert planes[0].sum() == 0.0  # no vehicle
    assert planes[1, 3, 3] == 1.0 and planes[1].sum() == 1.0
    assert planes[2, 0, 1] == 1.0 and planes[2].sum() == 1.0
    path = save_checkpoint(tmp_path / "p.pt", policy, KIND, policy.init_kwargs)
    agent = RLAgent(path)  # rebuilt with its channels
    assert agent.model.features.grid_channels == tuple(channels)
    assert agent.q_values(_obs(np.random.default_rng(0))).shape == (4,)
    default = policy_from_il(il_ckpt, hidden=(8,), dueling=False, vehicle_grid=4)
    assert default.features.grid_channels == ("vehicles",)
    with pytest.raises(ConfigError, match="grid_channels"):
        TrainRLConfig(grid_channels=["walkers"])
