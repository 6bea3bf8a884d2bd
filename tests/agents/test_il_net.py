from __future__ import annotations

import numpy as np
import pytest
import torch

from defix_sumo.agents.il_net import CONCAT_FEATURES, BrakeNet
from defix_sumo.data.synthetic import make_sample


def _batch(n: int, size: int, seed: int = 0):
    rng = np.random.default_rng(seed)
    s = [make_sample(rng, size=size) for _ in range(n)]
    raster = torch.from_numpy(np.stack([x["raster"] for x in s]))
    target = torch.from_numpy(np.stack([x["target"] for x in s]))
    speed = torch.from_numpy(np.stack([x["speed_hist"] for x in s]))
    brake = torch.tensor([float(x["brake"]) for x in s])
    return raster, target, speed, brake


def test_shapes_and_704_concat() -> None:
    torch.manual_seed(0)
    net = BrakeNet(10, 32).eval()
    raster, target, speed, _ = _batch(3, 32)
    feats = net.features(raster, target, speed)
    assert feats.shape == (3, CONCAT_FEATURES) == (3, 704)
    logits = net(raster, target, speed)
    assert logits.shape == (3,)
    p = net.predict_proba(raster, target, speed)
    assert p.shape == (3,) and bool(((p >= 0) & (p <= 1)).all())
    # uint8 input is scaled by /255 inside: same as the dataset's float input
    torch.testing.assert_close(net(raster.float() / 255, target, speed), logits)
    assert net.speed_lstm.input_size == 1 and net.speed_lstm.hidden_size == 128


def test_other_channel_counts_and_chunked_lstm() -> None:
    net = BrakeNet(4, (24, 40), speed_len=60, speed_chunk=5)
    out = net(torch.rand(2, 4, 24, 40), torch.zeros(2, 2), torch.zeros(2, 60))
    assert out.shape == (2,)
    with pytest.raises(ValueError, match="raster"):
        net(torch.rand(2, 3, 24, 40), torch.zeros(2, 2), torch.zeros(2, 60))
    with pytest.raises(ValueError, match="speed_chunk"):
        BrakeNet(4, 24, speed_len=60, speed_chunk=7)


def test_gradient_nonzero_and_input_unmutated() -> None:
    net = BrakeNet(10, 32)
    raster, target, speed, brake = _batch(4, 32)
    r0, t0, s0 = raster.clone(), target.clone(), speed.clone()
    loss = torch.nn.functional.binary_cross_entropy_with_logits(net(raster, target, speed), brake)
    loss.backward()
    assert all(p.grad is not None and p.grad.abs().sum() > 0 for p in net.head.parameters())
    assert net.speed_lstm.weight_hh_l0.grad.abs().sum() > 0
    assert torch.equal(raster, r0) and torch.equal(target, t0) and torch.equal(speed, s0)


@pytest.fixture(autouse=True)
def one_thread():
    # One thread: small ops gain nothing from two, and OpenMP barriers suffer on a busy machine.
    prev = torch.get_num_threads()
    torch.set_num_threads(1)
    yield
    torch.set_num_threads(prev)


def test_learns_vehicle_ahead_rule() -> None:
    """A tiny net must learn brake = vehicle pixels in the box ahead (loss clearly down)."""
    torch.manual_seed(0)
    # short history and narrow convs keep it fast: the rule is in the raster
    net = BrakeNet(10, 32, speed_len=20, widths=(16, 16, 32, 32, 32))
    raster, target, speed, brake = _batch(128, 32, seed=1)
    speed = speed[:, -20:].contiguous()
    opt = torch.optim.Adam(net.parameters(), lr=1e-3)
    losses = []
    for step in range(120):
        idx = torch.randint(0, 128, (32,), generator=torch.Generator().manual_seed(step))
        loss = torch.nn.functional.binary_cross_entropy_with_logits(
            net(raster[idx], target[idx], speed[idx]), brake[idx]
        )
        opt.zero_grad()
        loss.backward()
        opt.step()
        losses.append(loss.item())
    first, last = np.mean(losses[:10]), np.mean(losses[-10:])
    assert last < 0.3 * first, (first, last)
    net.eval()
    acc = float(((net(raster, target, speed) >= 0) == (brake >= 0.5)).float().mean())
    assert acc > 0.9


def test_a_speed_window_of_one_sees_only_the_current_speed() -> None:
    torch.manual_seed(0)
    net = BrakeNet(10, 16, widths=(8, 16), speed_chunk=10, speed_window=1).eval()
    raster = torch.rand(2, 10, 16, 16)
    target = torch.randn(2, 2)
    slowing = torch.linspace(8.0, 3.0, 120).repeat(2, 1)
    steady = torch.full((2, 120), 3.0)
    with torch.no_grad():
        torch.testing.assert_close(net(raster, target, slowing), net(raster, target, steady))
        faster = steady.clone()
        faster[:, -1] = 6.0
        assert not torch.allclose(net(raster, target, steady), net(raster, target, faster))
    full = BrakeNet(10, 16, widths=(8, 16), speed_chunk=10).eval()
    with torch.no_grad():
        assert not torch.allclose(full(raster, target, slowing), full(raster, target, steady))
    with pytest.raises(ValueError, match="speed_window"):
        BrakeNet(10, 16, speed_window=0)


def test_speed_dropout_drops_the_speed_branch_in_training_only() -> None:
    torch.manual_seed(0)
    net = BrakeNet(10, 16, widths=(8, 16), speed_chunk=10, speed_dropout=0.5)
    raster, target, speed = torch.rand(64, 10, 16, 16), torch.randn(64, 2), torch.rand(64, 120)
    net.train()
    speed_part = net.features(raster, target, speed)[:, -128:]
    dropped = (speed_part.abs().sum(dim=1) == 0).float().mean().item()
    assert 0.25 < dropped < 0.75
    net.eval()
    speed_part = net.features(raster, target, speed)[:, -128:]
    assert (speed_part.abs().sum(dim=1) > 0).all()
