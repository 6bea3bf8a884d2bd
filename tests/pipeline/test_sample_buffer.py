"""Which steps become dataset samples: the 10-step stride, DAgger disagreements, standstill."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from defix_sumo.pipeline.collect import SAMPLE_EVERY_N_STEPS, SampleBuffer
from defix_sumo.sim.reward import REWARD_TERMS


def _record(step: int, speed: float, brake: bool = True, disagree: bool = False) -> SimpleNamespace:
    ego = SimpleNamespace(x=0.0, y=0.0, yaw=0.0, speed=speed)
    return SimpleNamespace(
        state=SimpleNamespace(ego=ego, step=step, time_s=step * 0.05),
        inputs=SimpleNamespace(
            raster=np.zeros((10, 8, 8), np.uint8),
            target_ego=np.zeros(2),
            speed_history=np.full(120, speed, np.float32),
            extras={"dagger_disagree": disagree, "expert_brake": brake},
        ),
        decision=SimpleNamespace(brake=brake),
        reward=0.0,
        reward_terms={k: 0.0 for k in REWARD_TERMS},
        hazard={},
    )


def test_expert_mode_samples_every_tenth_step_while_driving() -> None:
    buf = SampleBuffer(0, 0, "expert", None)
    for step in range(100):
        buf(_record(step, speed=5.0))
    assert [int(s["step"]) for s in buf.samples] == list(range(0, 100, SAMPLE_EVERY_N_STEPS))


def test_standstill_frames_are_thinned_one_in_n() -> None:
    buf = SampleBuffer(0, 0, "expert", None, standstill_keep_one_in=20)
    for step in range(2000):
        buf(_record(step, speed=0.0))
    # 200 candidate frames, one in 20 kept
    assert buf.standstill_seen == 200
    assert len(buf.samples) == 10
    keep_all = SampleBuffer(0, 0, "expert", None, standstill_keep_one_in=1)
    for step in range(2000):
        keep_all(_record(step, speed=0.0))
    assert len(keep_all.samples) == 200


def test_a_moving_history_is_not_standstill_even_if_the_ego_stops_now() -> None:
    buf = SampleBuffer(0, 0, "expert", None)
    rec = _record(0, speed=0.0)
    rec.inputs.speed_history[-60:] = 0.0
    rec.inputs.speed_history[:60] = 3.0
    buf(rec)
    assert len(buf.samples) == 1 and buf.standstill_seen == 0


def test_dagger_mode_records_a_lasting_disagreement_once_per_ten_steps() -> None:
    buf = SampleBuffer(0, 0, "dagger", None)
    for step in range(50):
        buf(_record(step, speed=4.0, brake=True, disagree=True))
    assert [int(s["step"]) for s in buf.samples] == [0, 10, 20, 30, 40]
    assert all(int(s["brake"]) == 1 for s in buf.samples)
    quiet = SampleBuffer(0, 0, "dagger", None)
    for step in range(50):
        quiet(_record(step, speed=4.0, disagree=False))
    assert quiet.samples == []


def test_invalid_keep_ratio_is_refused() -> None:
    with pytest.raises(ValueError, match="standstill_keep_one_in"):
        SampleBuffer(0, 0, "expert", None, standstill_keep_one_in=0)
