"""Mini starts that leave a logged car behind the ego room to stop (stage2/follower_room.py)."""

from __future__ import annotations

import sys
from dataclasses import replace
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "sim"))
import sim_kit as kit  # noqa: E402

from defix_sumo.sim.mini_scenario import mini_spec  # noqa: E402
from defix_sumo.sim.network import NetworkMap  # noqa: E402
from defix_sumo.sim.scenario_file import load_scenario  # noqa: E402
from defix_sumo.stage2.follower_room import (  # noqa: E402
    start_with_follower_room,
    stopping_gap_m,
)


@pytest.fixture(scope="module")
def town() -> NetworkMap:
    return NetworkMap(kit.TOWN_NET)


def test_the_far_start_moves_forward_until_the_car_behind_can_stop(
    town: NetworkMap, tmp_path: Path
) -> None:
    """`short`'s `f022`, trimmed: a logged car 16 m along the lane at 7.7 m/s, the ego standing
    10-17 m ahead of it. SUMO's driver needs 7.7 + 6.6 + 2.5 = 16.8 m to stop behind it."""
    path = tmp_path / "queued_behind.rou.xml"
    path.write_text(kit.QUEUED_BEHIND_MINI)
    scenario = load_scenario(path, town)
    spec = mini_spec(scenario)
    assert spec is not None and scenario.surroundings is not None
    route = town.route_geometry(scenario.ego.edges, scenario.ego.depart_lane)
    assert stopping_gap_m(7.72) == pytest.approx(7.72 + 7.72**2 / 9.0 + 2.5)
    narrowed, notes = start_with_follower_room(
        spec, scenario.surroundings, route, scenario.ego.length_m
    )
    # every start of the range now lies as far forward as the range allows: still 0.1 m short
    assert narrowed.start_max_m == narrowed.start_min_m == spec.start_min_m
    assert len(notes) == 1 and notes[0].startswith("bg_v21 ")
    # a slower car needs less: the far start moves forward only as far as it must
    (car,) = scenario.surroundings.vehicles
    slower = replace(scenario.surroundings, vehicles=(replace(car, speed_mps=6.0),))
    room, notes = start_with_follower_room(spec, slower, route, scenario.ego.length_m)
    assert not notes and spec.start_min_m < room.start_max_m < spec.start_max_m
    far_back_m = spec.spot_progress_m - room.start_max_m - 0.5 * scenario.ego.length_m
    assert far_back_m - car.lane_pos_m == pytest.approx(stopping_gap_m(6.0), abs=0.01)
    # a standing car needs no room
    standing = replace(scenario.surroundings, vehicles=(replace(car, speed_mps=0.0),))
    assert start_with_follower_room(spec, standing, route, scenario.ego.length_m) == (spec, [])
