"""The accept/reject rule of the loop's new policies: paired validation ΔDS against its SE."""

from __future__ import annotations

import math

import pytest

from defix_sumo.stage2.acceptance import accept_policy, paired_change, paired_ds_change


def _summary(ds: dict[tuple[str, int], float]) -> dict:
    return {"routes": [{"route_id": r, "seed": s, "ds": v} for (r, s), v in ds.items()]}


BEFORE = _summary({("val_00", 0): 40.0, ("val_00", 1): 50.0, ("val_01", 0): 20.0})


def test_the_change_is_paired_over_the_starts_both_agents_drove() -> None:
    after = _summary({("val_00", 0): 44.0, ("val_00", 1): 50.0, ("val_01", 0): 26.0, ("x", 0): 0})
    change = paired_ds_change(BEFORE, after)
    deltas = [4.0, 0.0, 6.0]
    mean = sum(deltas) / 3
    se = math.sqrt(sum((d - mean) ** 2 for d in deltas) / 2 / 3)
    assert change["pairs"] == 3 and change["mean_delta_ds"] == pytest.approx(mean)
    assert change["se_delta_ds"] == pytest.approx(se)
    assert (change["better_starts"], change["worse_starts"]) == (2, 0)


def test_level_is_kept_a_fall_beyond_one_se_is_rejected_and_a_gain_can_be_required() -> None:
    assert accept_policy(BEFORE, BEFORE)["accepted"]  # level
    small_fall = _summary({("val_00", 0): 39.0, ("val_00", 1): 50.0, ("val_01", 0): 20.0})
    assert accept_policy(BEFORE, small_fall)["accepted"]  # -0.33 within one SE (0.33)
    big_fall = _summary({("val_00", 0): 30.0, ("val_00", 1): 41.0, ("val_01", 0): 9.0})
    verdict = accept_policy(BEFORE, big_fall)
    assert not verdict["accepted"] and verdict["why"].startswith("rejected")
    assert verdict["mean_delta_ds"] == pytest.approx(-10.0) and verdict["threshold"] < 0
    assert not accept_policy(BEFORE, BEFORE, min_gain=1.0)["accepted"]


def test_summaries_with_nothing_in_common_or_no_routes_are_named_errors() -> None:
    with pytest.raises(ValueError, match="no route × seed start in common"):
        paired_ds_change(BEFORE, _summary({("other", 0): 1.0}))
    with pytest.raises(ValueError, match="after: not an evaluation summary"):
        paired_ds_change(BEFORE, {"mean": {}})


def test_route_completion_is_paired_the_same_way_and_a_missing_score_is_named() -> None:
    before = {"routes": [{"route_id": "a", "seed": 0, "rc": 40.0, "ds": 30.0}]}
    after = {"routes": [{"route_id": "a", "seed": 0, "rc": 100.0, "ds": 20.0}]}
    rc = paired_change(before, after, "rc")
    assert (rc["before"], rc["after"], rc["mean_delta"], rc["better"]) == (40.0, 100.0, 60.0, 1)
    assert paired_change(before, after, "ds")["worse"] == 1
    with pytest.raises(ValueError, match="per-route IS"):
        paired_change(before, after, "is")
