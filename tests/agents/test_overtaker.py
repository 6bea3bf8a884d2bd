"""The overtaker oracle: the autopilot, plus a lane-left pass after 2 s behind a stuck car."""

from __future__ import annotations

from defix_sumo.agents.autopilot import Autopilot
from defix_sumo.agents.overtaker import Overtaker
from defix_sumo.agents.registry import AgentSpec, build_agent
from defix_sumo.resources import project_root, resolve_network
from defix_sumo.runtime.episode import EgoStart, EpisodeConfig, run_route
from defix_sumo.sim.mini_scenario import mini_spec, seeded_start
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.traffic import TrafficConfig

MINI = project_root() / "routes" / "mini" / "stuck_arterial.rou.xml"


def test_it_waits_then_passes_the_stuck_car_where_the_autopilot_stays() -> None:
    net = NetworkMap(resolve_network(None))
    scenario = load_scenario(MINI, net)
    spec = mini_spec(scenario)
    assert spec is not None
    cfg = EpisodeConfig(camera_every_n=0, traffic=TrafficConfig(vehicles=0, pedestrians=0))
    start = EgoStart(seeded_start(spec, 0), 0.0)
    waited = run_route(net, scenario, Autopilot(), 0, cfg, start=start, mini=spec)
    assert waited.termination == "max_steps" and not waited.success
    agent = Overtaker()
    shifts: list[int] = []

    class Spy(Overtaker):
        def decide(self, inputs):  # type: ignore[no-untyped-def]
            d = super().decide(inputs)
            shifts.append(d.lane_shift)
            return d

    passed = run_route(net, scenario, Spy(), 0, cfg, start=start, mini=spec)
    assert passed.success and not passed.infractions, passed.infractions
    first_shift = shifts.index(1)
    assert first_shift * 0.05 >= agent.config.wait_s  # stood behind the car first
    assert shifts[-1] == 0  # back on its route at the end


def test_registered_by_name() -> None:
    assert build_agent(AgentSpec("overtaker")).name == "overtaker"
