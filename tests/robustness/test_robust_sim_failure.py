"""A route whose SUMO simulation fails mid-way is recorded as failed, and the evaluation goes on."""

from __future__ import annotations

import shutil
from pathlib import Path

import libsumo
import pytest

from defix_sumo.agents.autopilot import Autopilot
from defix_sumo.agents.registry import AgentSpec
from defix_sumo.config import from_dict
from defix_sumo.io_utils import read_json
from defix_sumo.record import read_log
from defix_sumo.replay.load import format_summary, summarize
from defix_sumo.resources import project_root
from defix_sumo.runtime import evaluate as evaluate_mod
from defix_sumo.runtime.episode import EpisodeConfig, StepRecord, run_route
from defix_sumo.runtime.evaluate import EvalRequest, evaluate
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import ScenarioError, load_scenario
from defix_sumo.sim.world import SimulationError

ROOT = project_root()
NET = ROOT / "networks" / "town05.net.xml"
SHORT = ROOT / "routes" / "short"
CFG = from_dict(EpisodeConfig, {"max_steps": 40, "traffic": {"vehicles": 0, "pedestrians": 0}})


def fail_at(step: int, exc: BaseException | None = None):  # noqa: ANN201
    """An observer that breaks the simulation at ``step`` (``exc`` raised, or the ego removed)."""

    def observer(rec: StepRecord) -> None:
        if rec.state.step == step:
            if exc is None:
                libsumo.vehicle.remove("ego")  # SUMO itself fails on the next call
            else:
                raise exc

    return observer


def test_failed_route_is_recorded_with_its_reason(town: NetworkMap, tmp_path: Path) -> None:
    sc = load_scenario(SHORT / "short_00.rou.xml", town)
    log = tmp_path / "f.mcap"
    reason = "SUMO step failed at t=1.05s: injected"
    result = run_route(
        town,
        sc,
        Autopilot(),
        0,
        CFG,
        log_path=log,
        observers=(fail_at(20, SimulationError(reason)),),
    )
    assert result.failed == reason and result.termination == "simulation_error"
    assert result.steps == 20
    rec = read_log(log)
    assert rec.complete and rec.result["failed"] == reason
    text = format_summary(summarize(log))
    assert f"FAILED       {reason}" in text and "termination: simulation_error" in text


def test_evaluation_goes_on_after_a_failed_route(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    routes = [SHORT / "short_00.rou.xml", SHORT / "short_01.rou.xml"]
    real_run_route = evaluate_mod.run_route

    def flaky(network, scenario, agent, seed, config, **kw):  # noqa: ANN001, ANN202
        if scenario.route_id == "short_00":
            kw["observers"] = (fail_at(10, SimulationError("SUMO step failed: injected")),)
        return real_run_route(network, scenario, agent, seed, config, **kw)

    monkeypatch.setattr(evaluate_mod, "run_route", flaky)
    req = EvalRequest(AgentSpec("autopilot"), NET, "short", routes, tmp_path / "ev", episode=CFG)
    summary = evaluate(req)
    assert summary["failed_routes"] == ["short_00_s0"]
    by_id = {e["route_id"]: e for e in summary["routes"]}
    assert by_id["short_00"]["failed"] == "SUMO step failed: injected"
    assert not by_id["short_01"]["failed"] and by_id["short_01"]["steps"] == 40
    for key in ("short_00_s0", "short_01_s0"):
        assert read_json(tmp_path / "ev" / "routes" / f"{key}.json")["route_id"] == key[:-3]
        assert read_log(tmp_path / "ev" / "logs" / f"{key}.mcap").complete


def test_impossible_actor_lane_is_rejected_before_any_simulation(tmp_path: Path) -> None:
    # departLane 7 on a one-lane edge: the network check rejects it before SUMO starts
    bad = tmp_path / "bad_actor.rou.xml"
    text = (SHORT / "short_00.rou.xml").read_text()
    bad.write_text(
        text.replace('departPos="80.0" departLane="1"', 'departPos="80.0" departLane="7"', 1)
    )
    req = EvalRequest(
        AgentSpec("autopilot"),
        NET,
        "x",
        [bad, SHORT / "short_01.rou.xml"],
        tmp_path / "ev",
        episode=CFG,
    )
    with pytest.raises(ScenarioError, match="departLane"):
        evaluate(req)
    assert not (tmp_path / "ev" / "routes").exists()


def test_actor_sumo_rejects_is_recorded(tmp_path: Path, town: NetworkMap) -> None:
    bad = tmp_path / "bad_actor.rou.xml"
    text = (SHORT / "short_00.rou.xml").read_text()
    bad.write_text(
        text.replace('departPos="80.0" departLane="1"', 'departPos="80.0" departLane="7"', 1)
    )
    log = tmp_path / "a.mcap"
    # read without the network check (which now rejects the lane up front) so SUMO sees it
    result = run_route(town, load_scenario(bad), Autopilot(), 0, CFG, log_path=log)
    messages = [m["message"] for _, m in read_log(log).topic("/log")]
    assert any("stuck_vehicle_0" in w for w in result.warnings)
    assert any("stuck_vehicle_0" in m for m in messages)


@pytest.mark.parametrize("how", ["ego removed mid-route", "ego departLane SUMO rejects"])
def test_sumo_exception_mid_route_is_a_failed_route(
    how: str, tmp_path: Path, town: NetworkMap
) -> None:
    # regression: libsumo.TraCIException ("Vehicle 'ego' is not known." from place_ego, or
    # "Invalid departLane definition for vehicle 'ego'." from World.start) used to escape
    # run_route and end the whole evaluation with a traceback
    route = SHORT / "short_00.rou.xml"
    observers = (fail_at(20),) if how.startswith("ego removed") else ()
    if how.startswith("ego departLane"):
        route = tmp_path / "lane.rou.xml"
        shutil.copy(SHORT / "short_00.rou.xml", route)
        route.write_text(
            route.read_text().replace(
                'departPos="10.0" departLane="1"', 'departPos="10.0" departLane="7"'
            )
        )
    result = run_route(
        town,
        load_scenario(route),  # no network check: the lane must reach SUMO
        Autopilot(),
        0,
        CFG,
        log_path=tmp_path / "x.mcap",
        observers=observers,
    )
    assert result.termination == "simulation_error" and result.failed
