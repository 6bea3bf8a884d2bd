"""Mining: failures of logs the test writes itself → groups → mini-scenarios that re-create them."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path
from typing import Any

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "sim"))
import sim_kit as kit  # noqa: E402

from defix_sumo.agents.autopilot import Autopilot  # noqa: E402
from defix_sumo.agents.baselines import CruiseAgent  # noqa: E402
from defix_sumo.runtime.episode import EgoStart, run_route  # noqa: E402
from defix_sumo.sim.mini_scenario import MiniSpec, mini_spec, seeded_start  # noqa: E402
from defix_sumo.sim.network import NetworkMap  # noqa: E402
from defix_sumo.sim.scenario_file import load_scenario  # noqa: E402
from defix_sumo.stage2.mine import mine, standstill_standoff_m  # noqa: E402


@pytest.fixture(scope="module")
def town() -> NetworkMap:
    return NetworkMap(kit.TOWN_NET)


@pytest.fixture(scope="module")
def logs(town: NetworkMap, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Two agents on one stuck-car scenario, two seeds: the logs ``evaluate`` would write."""
    root = tmp_path_factory.mktemp("eval")
    path = kit.write_scenario(
        root / "scenarios",
        "stuck",
        kit.ego_xml(f"{kit.STREET} c2r1_c3r1", depart_pos=5.0),
        kit.stuck_xml("stuck", kit.STREET, 80.0),
    )
    scenario = load_scenario(path, town)
    cfg = kit.quiet_config(max_steps=4000)
    for agent in (CruiseAgent(), Autopilot()):
        for seed in (0, 1):
            run_route(
                town,
                scenario,
                agent,
                seed,
                cfg,
                log_path=root / agent.name / "logs" / f"stuck_s{seed}.mcap",
            )
    return root


def test_the_same_failure_is_one_group_across_seeds_and_agents(logs: Path, tmp_path: Path) -> None:
    result = mine([logs / "cruise", logs / "autopilot"], tmp_path / "mined")
    kinds = {(g.type, g.actor): len(g.occurrences) for g in result.groups}
    # cruise: a collision with the stuck car, then blocked; autopilot: blocked only
    assert kinds == {("agent_blocked", "stuck"): 4, ("collision_vehicle", "stuck"): 2}
    blocked = result.groups[0]
    assert blocked.type == "agent_blocked" and blocked.scenario_kind == "stuck_vehicle"
    report = json.loads((tmp_path / "mined" / "failures.json").read_text())
    entry = report["groups"][0]
    assert entry["count"] == 4 and entry["seeds"] == [0, 1]
    assert entry["agents"] == ["autopilot", "cruise"] and entry["routes"] == ["stuck"]
    assert len(entry["occurrences"]) == 4 and all(
        o["log"].endswith(".mcap") for o in entry["occurrences"]
    )
    assert (tmp_path / "mined" / entry["mini_scenario"]).is_file()


def test_the_mini_scenario_reproduces_the_failure_and_an_overtake_fixes_it(
    town: NetworkMap, logs: Path, tmp_path: Path
) -> None:
    result = mine([logs / "autopilot"], tmp_path / "mined")
    (group,) = result.groups
    scenario = load_scenario(tmp_path / "mined" / group.mini_scenario, town)
    spec = mini_spec(scenario)
    assert spec is not None and spec.failure == "agent_blocked" and spec.actor == "stuck"
    # the autopilot stood ~4.7 m behind the car: the range moves back by what lacks of 5 m
    standoff = round(standstill_standoff_m(group.occurrences[0]), 2)
    assert 0.0 < standoff < 1.0
    assert spec.max_steps == 250
    assert (spec.start_min_m, spec.start_max_m) == (3.0 + standoff, 10.0 + standoff)
    cfg = kit.quiet_config()
    for seed in (0, 1, 2):
        start = EgoStart(seeded_start(spec, seed), spec.start_speed_mps)
        again = run_route(town, scenario, Autopilot(), seed, cfg, start=start, mini=spec)
        assert again.success is False and again.termination == "max_steps"  # stays behind it
        fixed = run_route(
            town, scenario, kit.ShiftPastStuck(clear_m=12.0), seed, cfg, start=start, mini=spec
        )
        assert fixed.success is True and fixed.termination == "success", fixed
        assert not any(i["type"].startswith("collision") for i in fixed.infractions)


def test_a_collision_and_the_blocked_end_behind_it_share_one_mini_scenario(
    logs: Path, tmp_path: Path
) -> None:
    # cruise drives into the stuck car and stands against it until the blocked clock ends the
    # route: two groups, one situation, so one file (each seeded episode of two would be equal)
    result = mine([logs / "cruise"], tmp_path / "mined")
    blocked = next(g for g in result.groups if g.type == "agent_blocked")
    collision = next(g for g in result.groups if g.type == "collision_vehicle")
    assert blocked.mini_scenario == collision.mini_scenario != ""
    first, second = sorted((blocked, collision), key=result.groups.index)
    assert (first.shares_mini_with, second.shares_mini_with) == ("", first.group)
    assert [p.name for p in (tmp_path / "mined").glob("*.rou.xml")] == [first.mini_scenario]
    report = json.loads((tmp_path / "mined" / "failures.json").read_text())
    shared = {e["group"]: e["shares_mini_with"] for e in report["groups"]}
    assert shared == {first.group: "", second.group: first.group}
    # the autopilot stood 4.7 m back, the start range is measured from 5 m of bumper gap: its
    # blocked ends rebuild the same drive too
    both = mine([logs / "cruise", logs / "autopilot"], tmp_path / "both")
    assert len(both.groups) == 2 and len({g.mini_scenario for g in both.groups}) == 1


def test_only_the_same_drive_is_one_situation(tmp_path: Path) -> None:
    from dataclasses import replace

    from defix_sumo.stage2.mine import same_situation

    route, other_route = tmp_path / "a.rou.xml", tmp_path / "b.rou.xml"
    spec = MiniSpec("agent_blocked", 100.0, 124.6, "stuck_vehicle", "stuck", 3.3, 10.3)
    # a collision at the contact 4.7 m on, measured back from 5 m of bumper gap
    twin = replace(
        spec,
        failure="collision_vehicle",
        spot_progress_m=104.7,
        start_min_m=8.0,
        start_max_m=15.0,
        source_time_s=12.0,
    )
    assert same_situation(spec, twin, route, route)
    assert not same_situation(spec, twin, route, other_route)
    assert not same_situation(spec, replace(twin, actor="stuck2"), route, route)
    assert not same_situation(spec, replace(twin, spot_progress_m=106.0), route, route)
    assert not same_situation(spec, replace(twin, max_steps=300), route, route)
    assert not same_situation(replace(spec, actor=""), replace(twin, actor=""), route, route)


def test_written_read_written_is_unchanged(logs: Path, tmp_path: Path) -> None:
    first = mine([logs / "autopilot", logs / "cruise"], tmp_path / "a")
    mine([logs / "autopilot", logs / "cruise"], tmp_path / "b")
    for g in first.groups:
        assert (tmp_path / "a" / g.mini_scenario).read_text() == (
            tmp_path / "b" / g.mini_scenario
        ).read_text()
        scenario = load_scenario(tmp_path / "a" / g.mini_scenario)
        spec = mini_spec(scenario)
        assert spec is not None
        assert MiniSpec.from_params(scenario.path, spec.to_params()) == spec


def test_truncated_and_foreign_logs_are_mined_as_far_as_readable(
    logs: Path, tmp_path: Path
) -> None:
    src = logs / "cruise" / "logs" / "stuck_s0.mcap"
    broken = tmp_path / "logs"
    broken.mkdir()
    data = src.read_bytes()
    (broken / "cut.mcap").write_bytes(data[: int(len(data) * 0.9)])
    (broken / "junk.mcap").write_bytes(b"not an mcap file at all")
    result = mine([broken], tmp_path / "mined")
    assert result.logs_read == 2
    assert any("junk.mcap" in s and "skipped" in s for s in result.skipped)
    assert any("cut.mcap" in s and "in part" in s for s in result.skipped)
    # the collision happened early: it is in the readable part
    assert any(g.type == "collision_vehicle" for g in result.groups)


def test_a_missing_run_directory_is_a_clear_error(tmp_path: Path) -> None:
    from defix_sumo.resources import ResourceError

    with pytest.raises(ResourceError, match="no such evaluation directory"):
        mine([tmp_path / "nope"], tmp_path / "out")


def test_collision_minis_start_short_of_the_contact_and_kinds_can_be_kept(
    logs: Path, tmp_path: Path
) -> None:
    from defix_sumo.stage2.mine import CONTACT_STANDOFF_M

    result = mine([logs / "cruise"], tmp_path / "mined")
    collision = next(g for g in result.groups if g.type == "collision_vehicle")
    spec = mini_spec(load_scenario(tmp_path / "mined" / collision.mini_scenario))
    assert spec is not None
    # the contact is not where an agent stands: 3-10 m before the standing spot
    assert (spec.start_min_m, spec.start_max_m) == (
        3.0 + CONTACT_STANDOFF_M,
        10.0 + CONTACT_STANDOFF_M,
    )
    kept = mine([logs / "cruise"], tmp_path / "only", scenario_kinds=["red_light_runner"])
    assert kept.groups == [] and not list((tmp_path / "only").glob("*.rou.xml"))
    kept = mine([logs / "cruise"], tmp_path / "stuck", scenario_kinds=["stuck_vehicle"])
    assert {g.scenario_kind for g in kept.groups} == {"stuck_vehicle"}
    report = json.loads((tmp_path / "stuck" / "failures.json").read_text())
    assert report["scenario_kinds"] == ["stuck_vehicle"]


def test_a_log_naming_another_checkout_finds_the_bundled_route_file(tmp_path: Path) -> None:
    from defix_sumo.resources import project_root
    from defix_sumo.stage2.mine import find_route_file

    bundled = project_root() / "routes" / "short" / "short_02.rou.xml"
    assert find_route_file(bundled) == bundled
    elsewhere = Path("/some/other/checkout/routes/short/short_02.rou.xml")
    assert find_route_file(elsewhere) == bundled
    assert find_route_file(Path("/some/other/checkout/routes/short/nope.rou.xml")) is None


def test_a_far_start_gets_the_time_to_reach_success() -> None:
    from defix_sumo.stage2.mine import episode_limit

    assert episode_limit(10.0, 25.0) == 250  # a stuck car: the paper's limit
    # a red-light runner's mini starts 65 m before the spot at 7 m/s: 80 m is 11.4 s of the
    # paper's 12.5 s; the limit leaves 1.5x that
    assert episode_limit(65.0, 15.0) == 343


def _occurrence(type_: str, actor: str, **fields: object) -> Any:
    from defix_sumo.stage2.mine import Occurrence

    base: dict[str, Any] = {
        "log": "x.mcap",
        "time_s": 10.0,
        "route_id": "r",
        "route_file": "r.xml",
        "net_file": "n.xml",
        "route_set": "short",
        "agent": "il",
        "seed": 0,
        "x": 0.0,
        "y": 0.0,
        "progress_m": 100.0,
    }
    kind = actor.rsplit("_", 1)[0]
    return Occurrence(type=type_, actor=actor, scenario_kind=kind, **{**base, **fields})


def test_a_jaywalkers_mini_gives_the_ego_the_walkers_crossing_to_wait_out() -> None:
    from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
    from defix_sumo.stage2.mine import FailureGroup, episode_limit, mini_spec_for

    group = FailureGroup("f000", "collision_pedestrian", "jaywalker", "jaywalker_0")
    group.occurrences.append(_occurrence("collision_pedestrian", "jaywalker_0", trigger_m=25.0))
    spec = mini_spec_for(group)
    # 60 m at 7 m/s with the 1.5 slack is 12.9 s (258 steps); the walker's crossing adds 8 s:
    # without it the autopilot, which waits for the walker, passed 3 of 50 held-out starts
    yield_s = SCENARIO_KINDS["jaywalker"].yield_s
    assert yield_s == 8.0
    assert spec.max_steps == episode_limit(45.0, 15.0, yield_s) == 418
    assert episode_limit(45.0, 15.0) == 258


def test_a_blocked_ego_standing_against_the_car_starts_far_enough_back_to_pass() -> None:
    from defix_sumo.stage2.mine import (
        CONTACT_STANDOFF_M,
        FailureGroup,
        Occurrence,
        mini_spec_for,
    )

    def blocked(distance_m: float) -> Occurrence:
        return _occurrence(
            "agent_blocked",
            "stuck_vehicle_0",
            actor_distance_m=distance_m,
            actor_length_m=4.6,
            ego_length_m=4.6,
        )

    # the IL agent creeps into the car (centres 4.6 m apart: bumpers touching): the range moves
    # back by the whole standoff, so the nearest start leaves a 3 + 5 m gap, not 3 m
    assert standstill_standoff_m(blocked(4.6)) == pytest.approx(CONTACT_STANDOFF_M)
    assert standstill_standoff_m(blocked(4.6 + 2.0)) == pytest.approx(CONTACT_STANDOFF_M - 2.0)
    assert standstill_standoff_m(blocked(4.6 + 6.0)) == 0.0  # stood back far enough already
    unknown = blocked(4.6)
    unknown.actor_distance_m = math.nan
    assert standstill_standoff_m(unknown) == 0.0
    group = FailureGroup("f000", "agent_blocked", "stuck_vehicle", "stuck_vehicle_0")
    group.occurrences.append(blocked(4.6 + 1.0))
    spec = mini_spec_for(group)
    assert (spec.start_min_m, spec.start_max_m) == (7.0, 14.0)
    assert spec.pass_progress_m == pytest.approx(100.0 + 5.6 + 2.3 + 15.0)


def test_a_mini_names_its_source_log_relative_to_the_run_not_by_a_machine_path(
    logs: Path, tmp_path: Path
) -> None:
    result = mine([logs / "cruise"], tmp_path / "mined", source_root=logs)
    mini = tmp_path / "mined" / result.groups[0].mini_scenario
    text = mini.read_text()
    assert str(logs) not in text and str(tmp_path) not in text
    spec = mini_spec(load_scenario(mini, NetworkMap(kit.TOWN_NET)))
    assert spec is not None and spec.source_log.startswith("cruise/logs/stuck_s")


def test_a_success_line_past_the_routes_end_is_moved_to_it(town: NetworkMap) -> None:
    """A stuck car near its route's end: the mini's success line goes to the end, not past it
    (the mini was refused); one already on the route is left alone."""
    from dataclasses import replace

    from defix_sumo.resources import project_root
    from defix_sumo.stage2.mine import _lines_on_route, _route_of

    path = project_root() / "routes" / "mini" / "stuck_arterial.rou.xml"
    scenario = load_scenario(path, town)
    spec = mini_spec(scenario)
    assert spec is not None
    length = town.route_length(scenario.ego.edges)
    route = _route_of(path, town)
    assert route is not None
    assert _lines_on_route(spec, route, town) == spec
    beyond = _lines_on_route(replace(spec, pass_progress_m=length + 4.1), route, town)
    assert length - 0.01 <= beyond.pass_progress_m <= length
