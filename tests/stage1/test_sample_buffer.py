"""Which steps become dataset samples: the 10-step stride, DAgger disagreements, standstill,
drive-offs after a stop."""

from __future__ import annotations

from types import SimpleNamespace

import numpy as np
import pytest

from defix_sumo.sim.reward import REWARD_TERMS
from defix_sumo.stage1.collect import (
    SAMPLE_EVERY_N_STEPS,
    START_SPEED_MPS,
    START_WINDOW_STEPS,
    SampleBuffer,
)


def _record(step: int, speed: float, brake: bool = True, disagree: bool = False) -> SimpleNamespace:
    ego = SimpleNamespace(x=0.0, y=0.0, yaw=0.0, speed=speed)
    return SimpleNamespace(
        state=SimpleNamespace(ego=ego, step=step, time_s=step * 0.05),
        sensors=SimpleNamespace(
            raster=np.zeros((10, 8, 8), np.uint8),
            target_ego=np.zeros(2),
            speed_history=np.full(120, speed, np.float32),
        ),
        extras={"dagger_disagree": disagree, "expert_brake": brake},
        decision=SimpleNamespace(brake=brake),
        render_raster=None,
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
    rec.sensors.speed_history[-60:] = 0.0
    rec.sensors.speed_history[:60] = 3.0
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


def test_dagger_label_mode_records_the_learners_drive_with_the_experts_brake() -> None:
    buf = SampleBuffer(0, 0, "dagger-label", None)
    for step in range(50):
        rec = _record(step, speed=4.0, brake=step >= 25, disagree=step >= 25)
        rec.decision.brake = False  # the learner drives on; the label is the expert's
        buf(rec)
    assert [int(s["step"]) for s in buf.samples] == [0, 10, 20, 30, 40]
    assert [int(s["brake"]) for s in buf.samples] == [0, 0, 0, 1, 1]
    # the standstill thinning applies to the expert's "brake" label as in D0
    still = SampleBuffer(0, 0, "dagger-label", None, standstill_keep_one_in=20)
    for step in range(2000):
        still(_record(step, speed=0.0, brake=True))
    assert still.standstill_seen == 200 and len(still.samples) == 10


def test_an_unknown_collect_mode_is_refused() -> None:
    with pytest.raises(ValueError, match="collect mode"):
        SampleBuffer(0, 0, "takeover", None)


def test_invalid_keep_ratio_is_refused() -> None:
    with pytest.raises(ValueError, match="standstill_keep_one_in"):
        SampleBuffer(0, 0, "expert", None, standstill_keep_one_in=0)


def _drive(buf: SampleBuffer, speeds: list[float], brakes: list[bool]) -> int:
    """Feed records as ``run_route`` does (a raster on the 10-step grid, others on demand);
    return how many rasters were drawn on demand."""
    drawn = [0]

    def draw() -> np.ndarray:
        drawn[0] += 1
        return np.ones((10, 8, 8), np.uint8)

    for step, (speed, brake) in enumerate(zip(speeds, brakes, strict=True)):
        rec = _record(step, speed=speed, brake=brake)
        rec.sensors.speed_history[:] = 0.0 if speed < 0.1 else speed
        if step % SAMPLE_EVERY_N_STEPS:
            rec.sensors.raster = None
        rec.render_raster = draw
        buf(rec)
    return drawn[0]


def test_a_drive_off_after_a_stop_is_sampled_every_second_step() -> None:
    wait = 95  # stopped with the brake on, then the expert releases at step 95 (off the grid)
    ramp = [0.0] + [0.15 * k for k in range(1, 20)]  # 0.15 m/s more each step
    speeds = [0.0] * wait + ramp
    brakes = [True] * wait + [False] * len(ramp)
    buf = SampleBuffer(0, 0, "expert", None, standstill_keep_one_in=1)
    drawn = _drive(buf, speeds, brakes)
    steps = [int(s["step"]) for s in buf.samples]
    grid = list(range(0, wait, SAMPLE_EVERY_N_STEPS))
    # from the release on, one step in 2 while below the start speed (step 100 is on the grid
    # and resets the stride), then back to the grid
    below = [wait + k for k, v in enumerate(ramp) if v < START_SPEED_MPS]
    assert below == [95, 96, 97, 98, 99, 100, 101]
    assert steps == grid + [95, 97, 99, 100, 110]
    assert buf.start_samples == 3 and drawn == 3
    released = [s for s in buf.samples if int(s["step"]) >= wait]
    assert all(int(s["brake"]) == 0 for s in released)
    # the release step itself: its whole speed history at rest, its raster drawn on demand
    assert float(released[0]["speed_hist"].max()) == 0.0 and released[0]["raster"].max() == 1


def test_a_creep_is_sampled_for_at_most_the_start_window() -> None:
    n = 100
    buf = SampleBuffer(0, 0, "expert", None)
    _drive(buf, [0.0] + [0.3] * (n - 1), [False] * n)  # the route start, then crawling at 0.3 m/s
    off_grid = [int(s["step"]) for s in buf.samples if int(s["step"]) % SAMPLE_EVERY_N_STEPS]
    assert off_grid and max(off_grid) < START_WINDOW_STEPS
    assert len(buf.samples) == len(off_grid) + n // SAMPLE_EVERY_N_STEPS


def test_standstill_frames_where_the_expert_drives_off_are_not_thinned() -> None:
    buf = SampleBuffer(0, 0, "expert", None, standstill_keep_one_in=20)
    _drive(buf, [0.0] * 2000, [False] * 2000)
    on_grid = [int(s["step"]) for s in buf.samples if int(s["step"]) % SAMPLE_EVERY_N_STEPS == 0]
    assert on_grid == list(range(0, 2000, SAMPLE_EVERY_N_STEPS)) and buf.standstill_seen == 0


def test_dagger_mode_ignores_starts() -> None:
    buf = SampleBuffer(0, 0, "dagger", None)
    assert _drive(buf, [0.0] * 30, [False] * 30) == 0 and buf.samples == []


def test_braking_at_speed_is_sampled_densely_when_asked() -> None:
    def drive(buf: SampleBuffer) -> list[int]:
        for step in range(40):
            # cruising, then the expert brakes from step 13 while still moving, then stands
            speed = 6.0 if step < 25 else 0.0
            buf(_record(step, speed=speed, brake=step >= 13))
        return [int(s["step"]) for s in buf.samples]

    assert drive(SampleBuffer(0, 0, "expert", None)) == [0, 10, 20, 30]
    dense = SampleBuffer(0, 0, "expert", None, moving_brake_every_n=2)
    assert drive(dense) == [0, 10, 13, 15, 17, 19, 20, 22, 24, 30]
    assert dense.moving_brake_samples == 6 and dense.start_samples == 0
    with pytest.raises(ValueError, match="moving_brake_every_n"):
        SampleBuffer(0, 0, "expert", None, moving_brake_every_n=-1)
