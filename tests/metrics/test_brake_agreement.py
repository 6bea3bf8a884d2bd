from __future__ import annotations

import pytest

from defix_sumo.metrics.brake_agreement import (
    MOVING_SPEED_MPS,
    BrakeTally,
    hazard_kinds,
    pooled_brake_agreement,
)


def _hazard(**fired: bool) -> dict[str, bool]:
    flags = {"red_light": False, "vehicle": False, "pedestrian": False}
    flags.update(fired)
    flags["is_stuck_vehicle_hazard"] = fired.get("is_stuck_vehicle_hazard", False)
    flags["brake"] = any(flags.values())
    return flags


def test_a_stuck_actor_is_its_own_kind_not_a_leading_vehicle() -> None:
    assert hazard_kinds(_hazard(vehicle=True)) == ("vehicle",)
    assert hazard_kinds(_hazard(vehicle=True, is_stuck_vehicle_hazard=True)) == ("stuck",)
    assert hazard_kinds(_hazard(red_light=True, pedestrian=True)) == ("red_light", "pedestrian")
    assert hazard_kinds(_hazard()) == ()


def test_only_moving_steps_count_and_rates_follow_the_counts() -> None:
    tally = BrakeTally()
    fast = MOVING_SPEED_MPS + 5.0
    tally.add(_hazard(red_light=True), agent_brake=False, speed_mps=fast)  # missed red light
    tally.add(_hazard(red_light=True), agent_brake=True, speed_mps=fast)
    tally.add(_hazard(vehicle=True), agent_brake=True, speed_mps=fast)
    tally.add(_hazard(), agent_brake=True, speed_mps=fast)  # braked for nothing
    tally.add(_hazard(), agent_brake=False, speed_mps=fast)
    tally.add(_hazard(vehicle=True), agent_brake=True, speed_mps=0.0)  # standing: not counted
    tally.add(_hazard(vehicle=True), agent_brake=False, speed_mps=MOVING_SPEED_MPS)
    rates = tally.rates()
    assert tally.moving_steps == 5
    assert rates["recall"] == pytest.approx(2 / 3)
    assert rates["precision"] == pytest.approx(2 / 3)
    assert rates["recall_by_kind"] == {"red_light": 0.5, "vehicle": 1.0}
    assert rates["expert_brake_share"] == pytest.approx(3 / 5)


def test_routes_pool_by_steps_and_json_round_trips() -> None:
    a, b = BrakeTally(), BrakeTally()
    for _ in range(9):
        a.add(_hazard(pedestrian=True), agent_brake=True, speed_mps=5.0)
    b.add(_hazard(pedestrian=True), agent_brake=False, speed_mps=5.0)
    assert BrakeTally.from_json(a.to_json()) == a
    pooled = pooled_brake_agreement(
        [{"brake_agreement": a.to_json()}, {"brake_agreement": b.to_json()}, {}]
    )
    assert pooled is not None
    assert pooled["recall"] == pytest.approx(0.9)  # 9 of 10 steps, not the mean of 1.0 and 0.0
    assert pooled["recall_by_kind"] == {"pedestrian": pytest.approx(0.9)}
    assert pooled["precision"] == 1.0
    assert pooled_brake_agreement([{}, {"brake_agreement": None}]) is None


def test_nothing_to_count_is_none_not_zero() -> None:
    rates = BrakeTally().rates()
    assert rates["recall"] is None and rates["precision"] is None
    assert rates["recall_by_kind"] == {}


def _drive(expert: list[bool], agent: list[bool], speed: float = 5.0) -> BrakeTally:
    tally = BrakeTally()
    for e, a in zip(expert, agent, strict=True):
        tally.add(_hazard(vehicle=e), agent_brake=a, speed_mps=speed)
    return tally


def test_a_brake_half_a_second_late_meets_the_onset_that_per_step_recall_halves() -> None:
    from defix_sumo.metrics.brake_agreement import ONSET_TOLERANCE_STEPS as TOL

    late = TOL // 2
    expert = [False] * 10 + [True] * 20 + [False] * 40
    agent = [False] * (10 + late) + [True] * 20 + [False] * (40 - late)
    rates = _drive(expert, agent).rates()
    assert rates["recall"] == pytest.approx((20 - late) / 20)
    assert rates["onset_recall"] == 1.0 and rates["onset_precision"] == 1.0


def test_onsets_too_far_apart_or_for_nothing_are_unmet() -> None:
    from defix_sumo.metrics.brake_agreement import ONSET_TOLERANCE_STEPS as TOL

    # the rules brake at 10; the agent only TOL + 5 steps after they stop: a brake for nothing
    expert = [False] * 10 + [True] * 5 + [False] * 100
    agent = [False] * (15 + TOL + 5) + [True] * 3 + [False] * (100 - TOL - 8)
    tally = _drive(expert, agent)
    assert (tally.expert_onsets, tally.expert_onsets_met) == (1, 0)
    assert (tally.agent_onsets, tally.agent_onsets_met) == (1, 0)
    # an agent that brakes before the rules (within the tolerance) meets their onset
    early = _drive([False] * 10 + [True] * 5, [False] * 5 + [True] * 10)
    assert early.rates()["onset_recall"] == 1.0 and early.rates()["onset_precision"] == 1.0
    # standing still opens no onset
    still = _drive([False, True, True], [False, False, False], speed=0.0)
    assert still.expert_onsets == 0 and still.rates()["onset_recall"] is None


def test_onset_counts_pool_and_round_trip() -> None:
    a = _drive([False, True, False], [False, True, False])
    b = _drive([False, True, False], [False, False, False])
    back = BrakeTally.from_json(a.to_json())
    assert back.to_json() == a.to_json()
    pooled = pooled_brake_agreement(
        [{"brake_agreement": a.to_json()}, {"brake_agreement": b.to_json()}]
    )
    assert pooled is not None and pooled["onset_recall"] == 0.5
