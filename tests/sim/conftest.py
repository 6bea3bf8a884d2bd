"""Fixtures of the real-SUMO world tests: the bundled town, small scenario files, shared runs.

Every episode here runs real libsumo (one simulation at a time in this process). Episodes that
several tests look at are session-scoped and run once.
"""

from __future__ import annotations

import sys
from collections.abc import Callable
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))  # sim_kit, whatever the import mode

import libsumo  # noqa: E402
import sim_kit as kit  # noqa: E402

from defix_sumo.agents.autopilot import Autopilot  # noqa: E402
from defix_sumo.agents.baselines import CruiseAgent  # noqa: E402
from defix_sumo.sim.network import NetworkMap  # noqa: E402


@pytest.fixture(scope="session")
def town() -> NetworkMap:
    """The bundled Town05-like network."""
    return NetworkMap(kit.TOWN_NET)


@pytest.fixture
def scenario_file(tmp_path: Path) -> Callable[..., Path]:
    """``scenario_file(name, *elements)`` writes ``tmp_path/NAME.rou.xml`` with the vTypes."""

    def write(name: str, *elements: str) -> Path:
        return kit.write_scenario(tmp_path, name, *elements)

    return write


@pytest.fixture(scope="session")
def stuck_run(town: NetworkMap, tmp_path_factory: pytest.TempPathFactory) -> kit.Run:
    """The autopilot behind a car stuck 55 m ahead on an arterial, until the route ends.

    Real blocked timer: 180 s of sim time standing (~3,800 steps, a few seconds of wall time).
    """
    path = kit.write_scenario(
        tmp_path_factory.mktemp("stuck"),
        "stuck",
        kit.ego_xml(f"{kit.ARTERIAL} c1r2_c2r2", depart_pos=5.0),
        kit.stuck_xml("stuck", kit.ARTERIAL, 60.0),
    )
    return kit.run_scenario(town, path, Autopilot(), config=kit.quiet_config(max_steps=5000))


@pytest.fixture(scope="session")
def jaywalk_run(town: NetworkMap, tmp_path_factory: pytest.TempPathFactory) -> kit.Run:
    """The autopilot meets a jaywalker (default trigger) at the mid-block crossing of row r3."""
    path = kit.write_scenario(
        tmp_path_factory.mktemp("jaywalk"),
        "jaywalk",
        kit.ego_xml(f"{kit.JAYWALK_EDGE} mid_r3_d_c5r3", depart_pos=5.0),
        kit.jaywalker_xml("jaywalker"),
    )
    return kit.run_scenario(town, path, Autopilot(), config=kit.quiet_config(max_steps=400))


@pytest.fixture(scope="session")
def pedestrian_hit_run(town: NetworkMap, tmp_path_factory: pytest.TempPathFactory) -> kit.Run:
    """An agent that never brakes, and a jaywalker released early enough to be in its lane.

    With the default trigger (25 m) SUMO's walker stops at the kerb of the ego's lane when the
    ego reaches the crossing (it treats the vehicle on the crossing as an obstacle despite
    ``jmIgnoreFoeProb=1``); released at 34 m it is mid-lane when the ego arrives.
    """
    path = kit.write_scenario(
        tmp_path_factory.mktemp("pedhit"),
        "pedhit",
        kit.ego_xml(f"{kit.JAYWALK_EDGE} mid_r3_d_c5r3", depart_pos=5.0),
        kit.jaywalker_xml("jaywalker", trigger_m=34.0),
    )
    return kit.run_scenario(town, path, CruiseAgent(), config=kit.quiet_config(max_steps=400))


def _runner_probe(record: object) -> dict | None:
    """The runner's lane, its next signal (while before the junction) and that signal's state."""
    if "runner" not in libsumo.vehicle.getIDList():
        return None
    lane = libsumo.vehicle.getLaneID("runner")
    next_tls = libsumo.vehicle.getNextTLS("runner")
    first = tuple(next_tls[0][:2]) if next_tls else None
    states = {
        tls: libsumo.trafficlight.getRedYellowGreenState(tls)
        for tls in libsumo.trafficlight.getIDList()
    }
    return {
        "lane": lane,
        "next_tls": first,
        "states": states,
        "speed": libsumo.vehicle.getSpeed("runner"),
    }


@pytest.fixture(scope="session")
def runner_run(town: NetworkMap, tmp_path_factory: pytest.TempPathFactory) -> kit.Run:
    """The autopilot drives west through signalised c4r3 while a runner crosses north on red."""
    path = kit.write_scenario(
        tmp_path_factory.mktemp("runner"),
        "runner",
        kit.ego_xml("mid_r3_d_c4r3 c4r3_c3r3", depart_pos=10.0),
        kit.runner_xml("runner"),
    )
    return kit.run_scenario(
        town, path, Autopilot(), config=kit.quiet_config(max_steps=500), probe=_runner_probe
    )
