"""Flowing traffic from the first frame, and minis that start as their failure's log did."""

from __future__ import annotations

import json
import math
import sys
from pathlib import Path

import numpy as np
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import sim_kit as kit  # noqa: E402

from defix_sumo.agents.autopilot import Autopilot  # noqa: E402
from defix_sumo.agents.baselines import CruiseAgent  # noqa: E402
from defix_sumo.record.reader import read_log  # noqa: E402
from defix_sumo.runtime.episode import Episode, EpisodeConfig, run_route  # noqa: E402
from defix_sumo.sim.mini_scenario import mini_spec  # noqa: E402
from defix_sumo.sim.network import NetworkMap  # noqa: E402
from defix_sumo.sim.scenario_file import ScenarioError, load_scenario  # noqa: E402
from defix_sumo.sim.surroundings import SNAPSHOT_PREFIX, actor_pose  # noqa: E402
from defix_sumo.stage2.mine import mine  # noqa: E402

SHORT = kit.REPO_ROOT / "routes" / "short"
STEP_S = 0.05


@pytest.fixture(scope="module")
def town() -> NetworkMap:
    return NetworkMap(kit.TOWN_NET)


def _background_speed(episode: Episode) -> float | None:
    speeds = [
        a.speed for a in episode._state.actors if a.kind == "vehicle" and a.role == "background"
    ]
    return float(np.mean(speeds)) if speeds else None


def test_background_traffic_is_moving_when_the_ego_starts(town: NetworkMap) -> None:
    """Mean background speed near the ego: its first second within 20 % of seconds 30-90."""
    first: list[float] = []
    later: list[float] = []
    for name in ("short_00", "short_01", "short_02", "short_03"):
        scenario = load_scenario(SHORT / f"{name}.rou.xml", town)
        episode = Episode(town, scenario, 0, EpisodeConfig(max_steps=1800), needs_raster=False)
        agent = Autopilot()
        episode.reset()
        agent.reset()
        while not episode.done:
            speed = _background_speed(episode)
            if speed is not None and episode.steps < 20:
                first.append(speed)
            elif speed is not None and 600 <= episode.steps < 1800:
                later.append(speed)
            episode.step(agent.decide(episode.inputs_for(agent)))
        episode.close()
    assert len(first) >= 40 and len(later) >= 1000
    ratio = np.mean(first) / np.mean(later)
    assert 0.8 <= ratio <= 1.2, (np.mean(first), np.mean(later))


@pytest.fixture(scope="module")
def mined(town: NetworkMap, tmp_path_factory: pytest.TempPathFactory) -> Path:
    """``cruise`` (never brakes) on a busy `short` route, logged, and mined."""
    root = tmp_path_factory.mktemp("surroundings")
    scenario = load_scenario(SHORT / "short_03.rou.xml", town)
    cfg = EpisodeConfig(max_steps=1200, camera_every_n=0)
    cfg.traffic.vehicles, cfg.traffic.pedestrians = 120, 60
    run_route(town, scenario, CruiseAgent(), 0, cfg, log_path=root / "eval" / "logs" / "s0.mcap")
    mine([root / "eval"], root / "mined")
    return root


def test_a_mined_mini_starts_as_its_log_was(town: NetworkMap, mined: Path) -> None:
    """Every actor within 50 m of the ego: within 1 m and 1 m/s of the log's frame; signals too.

    The mini's actors are inserted as the snapshot at time t had them and its first frame is
    one simulation step later, so it is held against the log's own frame of t + 1 step (the
    ``/actors`` scene, every actor in the ego's 50 m context) and the snapshot's speeds.
    """
    import libsumo

    log = read_log(mined / "eval" / "logs" / "s0.mcap", topics=("/surroundings", "/actors"))
    report = json.loads((mined / "mined" / "failures.json").read_text())
    minis = sorted({g["mini_scenario"] for g in report["groups"] if g["mini_scenario"]})
    assert minis
    skipped = " ".join(report["skipped"])
    compared = 0
    for name in minis:
        scenario = load_scenario(mined / "mined" / name, town)
        spec, around = mini_spec(scenario), scenario.surroundings
        assert spec is not None and around is not None
        (logged,) = [m for _, m in log.topic("/surroundings") if m["time_s"] == around.time_s]
        speeds = {a["id"]: a["speed_mps"] for a in (*logged["vehicles"], *logged["walkers"])}
        next_t = around.time_s + STEP_S
        scene = next(m for t, m in log.topic("/actors") if abs(t - next_t) < 1e-6)
        episode = kit.start_mini(town, scenario, 0)
        try:
            for entity in scene["entities"]:
                if not entity["id"].startswith("bg_"):
                    continue  # the ego, and the scenario's actors (its director rebuilds them)
                pos = entity["cubes"][0]["pose"]["position"]
                if math.hypot(pos["x"] - around.ego_x, pos["y"] - around.ego_y) > 50:
                    continue
                if entity["id"] not in speeds:
                    # not captured at t (a walker inside a junction): named at mine time
                    assert entity["id"] in skipped, (name, entity["id"])
                    continue
                pose = actor_pose(SNAPSHOT_PREFIX + entity["id"])
                assert pose is not None, (name, entity["id"])
                x, y, speed = pose
                gap = math.hypot(x - pos["x"], y - pos["y"])
                assert gap <= 1.0, (name, entity["id"], gap)
                assert abs(speed - speeds[entity["id"]]) <= 1.0, (name, entity["id"])
                compared += 1
            for signal in around.signals:
                assert libsumo.trafficlight.getRedYellowGreenState(signal.id) == signal.state
        finally:
            episode.close()
    assert compared >= 3


def test_a_mini_with_surroundings_runs_the_same_twice(town: NetworkMap, mined: Path) -> None:
    report = json.loads((mined / "mined" / "failures.json").read_text())
    name = next(g["mini_scenario"] for g in report["groups"] if g["mini_scenario"])
    scenario = load_scenario(mined / "mined" / name, town)
    runs = []
    for _ in range(2):
        episode = kit.start_mini(town, scenario, 3)
        agent = CruiseAgent()
        poses = []
        while not episode.done and episode.steps < 120:
            poses.append([(a.actor_id, a.x, a.y) for a in episode._state.actors])
            episode.step(agent.decide(episode.inputs_for(agent)))
        episode.close()
        runs.append(poses)
    assert runs[0] == runs[1]


def test_a_mini_starts_when_its_logged_traffic_blocks_the_depart_position(
    town: NetworkMap, tmp_path: Path
) -> None:
    """The ego takes a free place on its first lane, is moved to its start, the car is kept."""
    path = tmp_path / "queued_behind.rou.xml"
    path.write_text(kit.QUEUED_BEHIND_MINI)
    scenario = load_scenario(path, town)
    for seed in (0, 1):
        episode = kit.start_mini(town, scenario, seed)
        assert episode.termination != "simulation_error", episode.result().failed
        assert episode.start is not None
        assert episode._planner.progress_m == pytest.approx(episode.start.progress_m, abs=1.0)
        ids = {a.actor_id for a in episode._state.actors}
        assert SNAPSHOT_PREFIX + "bg_v21" in ids
        episode.close()


# ---------------------------------------------------------------------- bad input
def _mini_text(mined: Path) -> tuple[str, str]:
    report = json.loads((mined / "mined" / "failures.json").read_text())
    name = next(g["mini_scenario"] for g in report["groups"] if g["mini_scenario"])
    return name, (mined / "mined" / name).read_text()


def test_a_surrounding_actor_off_the_network_is_skipped_with_a_warning(
    town: NetworkMap, mined: Path, tmp_path: Path
) -> None:
    name, text = _mini_text(mined)
    assert '<param key="defix.role" value="surrounding" />' in text
    first_route = text.index('<route edges="', text.index('value="surrounding"') - 400)
    broken = text[:first_route] + '<route edges="no_such_edge ' + text[first_route + 14 :]
    path = tmp_path / name
    path.write_text(broken)
    scenario = load_scenario(path, town)
    assert scenario.warnings and "no_such_edge" in scenario.warnings[0]
    assert str(path) in scenario.warnings[0] and "skipped" in scenario.warnings[0]
    original = load_scenario(mined / "mined" / name, town)
    assert original.surroundings is not None and scenario.surroundings is not None
    assert len(scenario.surroundings.vehicles) + len(scenario.surroundings.walkers) == (
        len(original.surroundings.vehicles) + len(original.surroundings.walkers) - 1
    )


def test_a_spot_beyond_the_route_end_is_refused_when_read(
    town: NetworkMap, mined: Path, tmp_path: Path
) -> None:
    name, text = _mini_text(mined)
    path = tmp_path / name
    for key, value in (("spot_progress_m", "99999"), ("pass_progress_m", "100020")):
        head = f'<param key="defix.mini.{key}" value="'
        start = text.index(head) + len(head)
        text = text[:start] + value + text[text.index('"', start) :]
    path.write_text(text)
    with pytest.raises(ScenarioError, match="spot_progress_m on the route"):
        load_scenario(path, town)


def test_a_malformed_surrounding_speed_names_the_element(
    town: NetworkMap, mined: Path, tmp_path: Path
) -> None:
    name, text = _mini_text(mined)
    path = tmp_path / name
    at = text.index('departSpeed="', text.index('depart="0" departLane'))
    path.write_text(text[: at + 13] + "fast" + text[text.index('"', at + 13) :])
    with pytest.raises(ScenarioError, match="departSpeed: a number, got 'fast'"):
        load_scenario(path, town)


def test_a_mini_that_loses_its_scenario_actor_is_named_at_mine_time(
    town: NetworkMap, tmp_path: Path
) -> None:
    """The route file a log names no longer has the stuck car: no mini, the group is named."""
    route = kit.write_scenario(
        tmp_path / "scenarios",
        "stuck",
        kit.ego_xml(f"{kit.STREET} c2r1_c3r1", depart_pos=5.0),
        kit.stuck_xml("stuck", kit.STREET, 80.0),
    )
    scenario = load_scenario(route, town)
    run_route(
        town,
        scenario,
        CruiseAgent(),
        0,
        kit.quiet_config(max_steps=600),
        log_path=tmp_path / "eval" / "logs" / "s0.mcap",
    )
    # the scenario is edited after the run: its actor is gone
    route.write_text(kit.scenario_text(kit.ego_xml(f"{kit.STREET} c2r1_c3r1", depart_pos=5.0)))
    result = mine([tmp_path / "eval"], tmp_path / "mined")
    group = result.groups[0]
    assert group.actor == "stuck" and group.mini_scenario == ""
    assert any(group.group in s and "'stuck' is not one" in s for s in result.skipped)
    assert not list((tmp_path / "mined").glob("*.rou.xml"))


ARTERIAL_MINI = kit.REPO_ROOT / "routes" / "mini" / "stuck_arterial.rou.xml"


@pytest.mark.parametrize(
    ("key", "value", "expected"),
    [
        ("defix.mini.actor", "nobody", "'nobody' is not one"),
        ("defix.mini.scenario_kind", "jaywalker", "scenario_kind 'stuck_vehicle'"),
        ("defix.mini.pass_progress_m", "5000", "pass_progress_m on the route"),
        ("defix.mini.start_speed_mps", "-1", "start_speed_mps >= 0"),
        ("defix.mini.back_on_route_m", "0", "back_on_route_m > 0"),
        ("defix.mini.forbid", "red_lights", "got 'red_lights'"),
    ],
)
def test_every_mini_param_is_checked_against_its_file_and_route(
    town: NetworkMap, tmp_path: Path, key: str, value: str, expected: str
) -> None:
    text = ARTERIAL_MINI.read_text()
    line = f'<param key="{key}" value="'
    if line in text:
        start = text.index(line) + len(line)
        text = text[:start] + value + text[text.index('"', start) :]
    else:
        anchor = '<param key="defix.mini.max_steps"'
        text = text.replace(anchor, f'{line}{value}"/>\n        {anchor}')
    path = tmp_path / "mini.rou.xml"
    path.write_text(text)
    with pytest.raises(ScenarioError, match=expected.replace("(", r"\(")) as err:
        load_scenario(path, town)
    assert str(path) in str(err.value) and "defix.mini" in str(err.value)
