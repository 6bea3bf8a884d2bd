import math

import numpy as np
import pytest

from defix_sumo.metrics import (
    count_infractions,
    pooled_infractions_per_km,
    summarize,
    summarize_seeds,
)

ROUTES = [
    {"rc": 100.0, "is": 0.6, "ds": 60.0},
    {"rc": 50.0, "is": 1.0, "ds": 50.0},
    {"rc": 20.0, "is": 0.5, "ds": 10.0},
]


def test_summary_mean_std_vs_numpy():
    out = summarize(ROUTES)
    for key in ("rc", "is", "ds"):
        vals = np.array([r[key] for r in ROUTES])
        assert out["mean"][key] == pytest.approx(vals.mean())
        assert out["std"][key] == pytest.approx(vals.std(ddof=0))
    assert out["n"] == 3
    sample = summarize(ROUTES, ddof=1)
    assert sample["std"]["ds"] == pytest.approx(np.std([60.0, 50.0, 10.0], ddof=1))


def test_global_ds_is_mean_of_route_ds():
    out = summarize(ROUTES)
    assert out["mean"]["ds"] == pytest.approx(40.0)
    assert out["mean"]["ds"] != pytest.approx(out["mean"]["rc"] * out["mean"]["is"])


def test_summary_edge_cases():
    empty = summarize([])
    assert math.isnan(empty["mean"]["ds"]) and empty["n"] == 0
    one = summarize(ROUTES[:1], ddof=1)
    assert one["std"]["ds"] == 0.0


def test_summarize_seeds():
    by_seed = {0: ROUTES, 1: [{"rc": 100.0, "is": 1.0, "ds": 100.0}] * 3}
    out = summarize_seeds(by_seed)
    assert out["n_seeds"] == 2
    assert out["per_seed"][0]["mean"]["ds"] == pytest.approx(40.0)
    assert out["mean"]["ds"] == pytest.approx(70.0)
    assert out["std"]["ds"] == pytest.approx(30.0)
    assert out["pooled"]["n"] == 6
    assert out["pooled"]["mean"]["ds"] == pytest.approx(70.0)


def test_count_infractions_per_type_and_kind():
    routes = [
        {
            "infractions": [
                {"type": "collision_vehicle", "details": {"scenario_kind": "stuck_vehicle"}},
                {"type": "red_light"},
            ]
        },
        {
            "infractions": [
                {"type": "collision_vehicle", "details": {"scenario_kind": "stuck_vehicle"}},
                {"type": "collision_pedestrian", "details": {"scenario_kind": "crossing_ped"}},
            ]
        },
        {"infractions": []},
        {},
    ]
    out = count_infractions(routes)
    assert out["total"] == 4
    assert out["by_type"] == {"collision_vehicle": 2, "red_light": 1, "collision_pedestrian": 1}
    assert out["by_kind"] == {
        "stuck_vehicle": {"collision_vehicle": 2},
        "background": {"red_light": 1},
        "crossing_ped": {"collision_pedestrian": 1},
    }


def test_pooled_infractions_per_km():
    routes = [
        {"route_length_m": 1000.0, "rc": 100.0, "infractions": [{"type": "red_light"}]},
        {"route_length_m": 2000.0, "rc": 50.0, "infractions": [{"type": "red_light"}]},
    ]
    assert pooled_infractions_per_km(routes)["red_light"] == pytest.approx(1.0)


def test_infractions_per_km_are_split_by_the_policy_that_drove() -> None:
    from defix_sumo.metrics.aggregate import infractions_per_km_by_policy

    routes = [
        {
            "driven_by_policy": {
                "il": {"m": 1500.0, "steps": 900},
                "rl:a": {"m": 500.0, "steps": 300},
            },
            "infractions": [
                {"type": "red_light", "policy": "rl:a"},
                {"type": "collision_vehicle", "policy": "il"},
            ],
        },
        {
            "driven_by_policy": {"il": {"m": 500.0, "steps": 100}},
            "infractions": [{"type": "collision_vehicle", "policy": "il"}, {"type": "red_light"}],
        },
    ]
    parts = infractions_per_km_by_policy(routes)
    assert parts["il"] == {"km": 2.0, "steps": 1000, "per_km": {"collision_vehicle": 1.0}}
    assert parts["rl:a"] == {"km": 0.5, "steps": 300, "per_km": {"red_light": 2.0}}
    assert infractions_per_km_by_policy([{"infractions": []}]) == {}


def test_misplaced_driving_is_summed_per_policy_and_as_a_share_of_all_km() -> None:
    from defix_sumo.metrics.aggregate import infractions_per_km_by_policy, misplaced_driving

    routes = [
        {
            "driven_by_policy": {
                "il": {"m": 3000.0, "steps": 900},
                "rl:a": {"m": 600.0, "steps": 300},
                "rl:b": {"m": 400.0, "steps": 50},
            },
            "misplaced_by_policy": {
                "rl:a": {"m": 150.0, "steps": 60},
                "rl:b": {"m": 0.0, "steps": 0},
            },
            "infractions": [],
        },
        {
            "driven_by_policy": {"rl:a": {"m": 1000.0, "steps": 200}},
            "misplaced_by_policy": {"rl:a": {"m": 250.0, "steps": 40}},
            "infractions": [],
        },
    ]
    parts = infractions_per_km_by_policy(routes)
    assert "misplaced_km" not in parts["il"]
    assert (parts["rl:a"]["misplaced_km"], parts["rl:a"]["misplaced_steps"]) == (0.4, 100)
    assert (parts["rl:b"]["misplaced_km"], parts["rl:b"]["misplaced_steps"]) == (0.0, 0)
    total = misplaced_driving(parts)
    assert total is not None
    assert total["km"] == pytest.approx(0.4) and total["steps"] == 100
    assert total["share_of_km"] == pytest.approx(0.4 / 5.0)
    assert total["share_of_policy_km"] == pytest.approx(0.4 / 2.0)
    assert misplaced_driving({"il": parts["il"]}) is None
