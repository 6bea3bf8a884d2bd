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
