from __future__ import annotations

import numpy as np
import pytest

from defix_sumo.sensors import CHANNELS, PRESETS, SensorDegradation, channel_index
from defix_sumo.sim.state import ActorState, EgoState, PrivilegedState

EGO = EgoState(x=0.0, y=0.0, yaw=0.0, speed=0.0, length=4.5, width=1.8, lane_id="", edge_id="")


def make_state(step: int, n: int = 200) -> PrivilegedState:
    actors = tuple(
        ActorState(f"v{i}", "vehicle", float(i), float(-i), 0.1 * i, 1.0, 4.5, 1.8)
        for i in range(n)
    )
    return PrivilegedState(time_s=0.05 * step, step=step, ego=EGO, actors=actors, next_tls=None)


def raster() -> np.ndarray:
    r = np.zeros((len(CHANNELS), 128, 128), dtype=np.uint8)
    r[:, 20:100, 20:100] = 255
    return r


def test_registry_has_documented_presets() -> None:
    assert {"clear", "jitter", "dropout", "occlusion", "noise", "mixed"} <= set(PRESETS)
    with pytest.raises(KeyError):
        SensorDegradation(["fog"], seed=0)


def test_clear_is_identity() -> None:
    d = SensorDegradation(["clear"], seed=3)
    assert not d.enabled
    s = make_state(5)
    assert d.apply_to_state(s) is s
    r = raster()
    assert d.apply_to_raster(r) is r
    assert SensorDegradation().enabled is False  # default: off


@pytest.mark.parametrize("preset", ["jitter", "dropout", "occlusion", "noise", "mixed"])
def test_deterministic_per_seed(preset: str) -> None:
    a, b = SensorDegradation([preset], seed=7), SensorDegradation([preset], seed=7)
    c = SensorDegradation([preset], seed=8)
    # b is queried in a different order: results depend on (seed, step) only
    for step in (45, 3, 44, 0):
        b.apply_to_state(make_state(step))
    differs = False
    for step in (0, 3, 44, 45):
        sa, sb, sc = (d.apply_to_state(make_state(step)) for d in (a, b, c))
        assert sa == sb
        ra, rb, rc = (d.apply_to_raster(raster(), step=step) for d in (a, b, c))
        np.testing.assert_array_equal(ra, rb)
        differs |= sa != sc or not np.array_equal(ra, rc)
    assert differs


def test_changes_every_period() -> None:
    d = SensorDegradation(["occlusion"], seed=1, period_steps=20)
    boxes = [d.period_draw(step).occlusion_box for step in range(60)]
    assert len(set(boxes[0:20])) == 1
    assert len(set(boxes[20:40])) == 1
    assert boxes[0] != boxes[20] != boxes[40]
    mixed = SensorDegradation(["clear", "jitter", "dropout", "occlusion", "noise"], seed=2)
    names = {mixed.preset_at(20 * k + 5) for k in range(50)}
    assert len(names) >= 4
    assert all(mixed.preset_at(20 * k) == mixed.preset_at(20 * k + 19) for k in range(50))


def test_dropout_rate_and_persistence() -> None:
    d = SensorDegradation(["dropout"], seed=4)
    for period in range(5):
        rate = d.period_draw(20 * period).dropout_rate
        assert 0.10 <= rate <= 0.20
        kept = [
            {a.actor_id for a in d.apply_to_state(make_state(20 * period + k)).actors}
            for k in (0, 7, 19)
        ]
        assert kept[0] == kept[1] == kept[2]
        missing = 1 - len(kept[0]) / 200
        assert 0.03 <= missing <= 0.30


def test_jitter_scale() -> None:
    d = SensorDegradation(["jitter"], seed=5)
    s = make_state(3, n=2000)
    j = d.apply_to_state(s)
    dx = np.array([b.x - a.x for a, b in zip(s.actors, j.actors, strict=True)])
    assert dx.std() == pytest.approx(0.3, rel=0.1)
    assert s.actors[0].x == 0.0  # input untouched


def test_raster_degradations_keep_ego_channel() -> None:
    ego = channel_index("ego")
    occ = SensorDegradation(["occlusion"], seed=6)
    r = raster()
    o = occ.apply_to_raster(r, step=0)
    assert o is not r and (o != r).any()
    np.testing.assert_array_equal(o[ego], r[ego])
    assert r[:, 20:100, 20:100].min() == 255  # input untouched
    noise = SensorDegradation(["noise"], seed=6)
    n = noise.apply_to_raster(r, step=1)
    frac = (n != r).mean()
    assert 0.002 < frac < 0.02
    np.testing.assert_array_equal(n[ego], r[ego])
    assert set(np.unique(n).tolist()) <= {0, 255}
