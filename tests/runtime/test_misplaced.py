"""Where a policy drives with no actor of its kind in reach (`misplaced_by_policy`)."""

from __future__ import annotations

from typing import Any

import pytest

from defix_sumo.agents.base import Decision
from defix_sumo.resources import project_root, resolve_network
from defix_sumo.runtime.episode import (
    POLICY_REACH_AHEAD_M,
    POLICY_REACH_BEHIND_M,
    EgoStart,
    EpisodeConfig,
    run_route,
)
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario

STUCK_MINI = (
    project_root()
    / "models/defix/minis/stuck_vehicle/f002_agent_blocked_train_00_stuck_vehicle_1.rou.xml"
)
ROUTE_WITH_STUCK_CAR = project_root() / "routes" / "train" / "train_00.rou.xml"


class LabelledCruise:
    """Drives on, labelling every decision as policy ``rl:p`` of scenario kind ``kind``."""

    name = "labelled"
    privileged = False
    needs_raster = False

    def __init__(self, kind: str | None) -> None:
        self.policy_kinds = {"rl:p": kind} if kind else {}

    def reset(self) -> None:
        """Nothing to forget."""

    def decide(self, inputs: Any) -> Decision:
        return Decision(brake=False, policy="rl:p")


@pytest.fixture(scope="module")
def network() -> NetworkMap:
    return NetworkMap(resolve_network(None))


def _drive(network: NetworkMap, path: Any, kind: str | None, max_steps: int) -> Any:
    scenario = load_scenario(path, network)
    spec = mini_spec(scenario)
    start = EgoStart.for_mini(spec, 0) if spec is not None else None
    cfg = EpisodeConfig(max_steps=max_steps, camera_every_n=0)
    return run_route(network, scenario, LabelledCruise(kind), 0, cfg, start=start, mini=spec)


def test_a_policy_far_from_its_kind_drives_misplaced_and_near_it_does_not(
    network: NetworkMap,
) -> None:
    """The cruise agent drives ~660 m to the route's stuck car and into it, then stands there:
    only the last ≤ 50 m before it are driven in reach."""
    result = _drive(network, ROUTE_WITH_STUCK_CAR, "stuck_vehicle", 2500)
    assert "collision_vehicle" in {i["type"] for i in result.infractions}
    driven, misplaced = result.driven_by_policy["rl:p"], result.misplaced_by_policy["rl:p"]
    assert misplaced["m"] > 500.0, "the route starts far from its stuck car"
    in_reach_m = driven["m"] - misplaced["m"]
    assert 20.0 < in_reach_m <= POLICY_REACH_AHEAD_M + POLICY_REACH_BEHIND_M
    assert driven["steps"] - misplaced["steps"] > 200, "standing behind the car is in reach"


def test_a_policy_of_a_kind_the_scenario_lacks_is_misplaced_throughout(
    network: NetworkMap,
) -> None:
    result = _drive(network, STUCK_MINI, "jaywalker", 200)
    assert result.misplaced_by_policy["rl:p"] == result.driven_by_policy["rl:p"]
    near = _drive(network, STUCK_MINI, "stuck_vehicle", 200)
    assert near.misplaced_by_policy["rl:p"]["steps"] < near.driven_by_policy["rl:p"]["steps"]


def test_an_agent_that_names_no_kinds_is_not_measured(network: NetworkMap) -> None:
    result = _drive(network, STUCK_MINI, None, 50)
    assert result.driven_by_policy["rl:p"]["steps"] == 50
    assert result.misplaced_by_policy == {}
