"""A red light just past a mini's success line is part of the mini (mine.through_stop_line)."""

from __future__ import annotations

import math
import shutil
import sys
from dataclasses import replace
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "sim"))
import sim_kit as kit  # noqa: E402

from defix_sumo.agents.autopilot import Autopilot  # noqa: E402
from defix_sumo.agents.baselines import CruiseAgent  # noqa: E402
from defix_sumo.runtime.episode import EgoStart, run_route  # noqa: E402
from defix_sumo.sim.mini_scenario import MiniSpec, mini_spec  # noqa: E402
from defix_sumo.sim.network import NetworkMap  # noqa: E402
from defix_sumo.sim.scenario_file import load_scenario  # noqa: E402
from defix_sumo.sim.scenario_xml import ScenarioError  # noqa: E402
from defix_sumo.stage2.mine import STOP_LINE_REACH_M, through_stop_line  # noqa: E402
from defix_sumo.stage2.mini_stop_line import add_stop_line  # noqa: E402

ARTERIAL_STOP_LINE_M = 161.5
"""The arterial's signal on the route ``ARTERIAL c1r2_c2r2``: the end of its first edge [m]."""


def _mini_xml(pass_m: float, extra: str = "", spot_m: float = 130.0) -> str:
    """A mini of no actor on the arterial: the ego starts 3-10 m before ``spot_m``."""
    params = (
        '        <param key="defix.mini.failure" value="agent_blocked"/>\n'
        f'        <param key="defix.mini.spot_progress_m" value="{spot_m}"/>\n'
        f'        <param key="defix.mini.pass_progress_m" value="{pass_m}"/>\n'
        f"{extra}"
    )
    return kit.ego_xml(f"{kit.ARTERIAL} c1r2_c2r2").replace(
        '<param key="defix.role" value="ego"/>\n',
        '<param key="defix.role" value="ego"/>\n' + params,
    )


@pytest.fixture(scope="module")
def town() -> NetworkMap:
    return NetworkMap(kit.TOWN_NET)


def _drive(town: NetworkMap, path: Path, agent: object, seed: int = 0) -> tuple[str, list[str]]:
    scenario = load_scenario(path, town)
    spec = mini_spec(scenario)
    assert spec is not None
    result = run_route(
        town,
        scenario,
        agent,  # type: ignore[arg-type]
        seed,
        kit.quiet_config(max_steps=4000),
        start=EgoStart.for_mini(spec, seed),
        mini=spec,
    )
    return result.termination, [i["type"] for i in result.infractions]


def test_a_pass_that_runs_the_next_red_light_fails_and_one_that_stops_there_succeeds(
    town: NetworkMap, tmp_path: Path
) -> None:
    """The arterial's light shows red as the ego arrives. Ending at the success line, 21.5 m
    before it, the mini counts a car that never brakes as passed; with the light in the mini
    that car fails on the red light, and the autopilot, which stands before it, succeeds."""
    plain = kit.write_scenario(tmp_path, "plain", _mini_xml(140.0))
    with_line = tmp_path / "with_line.rou.xml"
    shutil.copy(plain, with_line)
    spec = add_stop_line(with_line, town)
    assert spec.stop_line_progress_m == pytest.approx(ARTERIAL_STOP_LINE_M)
    assert spec.forbid == ("red_light",)
    assert _drive(town, plain, CruiseAgent()) == ("success", [])
    assert _drive(town, plain, Autopilot()) == ("success", [])
    assert _drive(town, with_line, CruiseAgent()) == ("red_light", ["red_light"])
    assert _drive(town, with_line, Autopilot()) == ("success", [])


def test_only_the_first_stop_line_within_reach_joins_the_mini() -> None:
    spec = MiniSpec(failure="agent_blocked", spot_progress_m=100.0, pass_progress_m=115.0)
    near = through_stop_line(spec, [90.0, 126.0, 140.0])
    assert near.stop_line_progress_m == 126.0
    assert near.forbid == ("red_light",)
    assert near.max_steps >= spec.max_steps
    far = through_stop_line(spec, [90.0, 115.0 + STOP_LINE_REACH_M + 1.0])
    assert math.isnan(far.stop_line_progress_m) and far.forbid == ()
    # a site mini copies its source's line from another route: the new route's lines decide
    assert math.isnan(through_stop_line(near, []).stop_line_progress_m)
    runner = replace(spec, forbid=("red_light",))
    assert through_stop_line(runner, [126.0]).forbid == ("red_light",)  # not named twice
    long_way = through_stop_line(replace(spec, start_max_m=60.0), [140.0])
    assert long_way.max_steps > spec.max_steps  # time to drive on to the line


def test_a_mini_with_no_light_in_reach_keeps_its_file_byte_for_byte(
    town: NetworkMap, tmp_path: Path
) -> None:
    path = kit.write_scenario(tmp_path, "far", _mini_xml(110.0, spot_m=100.0))
    before = path.read_bytes()
    assert math.isnan(add_stop_line(path, town).stop_line_progress_m)
    assert path.read_bytes() == before


def test_a_stop_line_short_of_the_success_line_is_refused(town: NetworkMap, tmp_path: Path) -> None:
    line = '        <param key="defix.mini.stop_line_progress_m" value="135"/>\n'
    path = kit.write_scenario(tmp_path, "bad", _mini_xml(140.0, line))
    with pytest.raises(ScenarioError, match="stop_line_progress_m past"):
        mini_spec(load_scenario(path, town))
