"""A scenario kind added in a test needs only its registry entry and its adversary class.

The toy kind (a parked van: a longer stuck vehicle with a vType of its own) is authored into a
route file by the generator's own functions, evaluated, mined and exported, without any module
naming it: each one reads what it needs from the kind's entry.
"""

from __future__ import annotations

import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "sim"))
import sim_kit as kit  # noqa: E402

from defix_sumo.agents.registry import AgentSpec  # noqa: E402
from defix_sumo.authoring.route_sets import render_route_file, validate_route_file  # noqa: E402
from defix_sumo.replay.export import export_scenario  # noqa: E402
from defix_sumo.runtime.evaluate import EvalRequest, evaluate  # noqa: E402
from defix_sumo.sim import adversaries, kind_sites  # noqa: E402
from defix_sumo.sim.network import NetworkMap  # noqa: E402
from defix_sumo.sim.scenario_file import load_scenario  # noqa: E402
from defix_sumo.sim.scenario_kinds import (  # noqa: E402
    SCENARIO_KINDS,
    ScenarioKind,
    register_kind,
    unregister_kind,
)
from defix_sumo.stage2.mine import mine  # noqa: E402


class ParkedVan(adversaries.StuckVehicle):
    """The toy kind's adversary: a stuck vehicle, as SUMO places it, with its own vType."""


PARKED_VAN = ScenarioKind(
    "parked_van",
    "vehicle",
    ParkedVan,
    "toy_van",
    "lane",
    kind_sites.lane_sites,
    authoring_weight=1.0,
    vtype_xml='<vType id="toy_van" vClass="passenger" length="6.5" width="2.2" sigma="0"/>',
)


@pytest.fixture
def parked_van() -> Iterator[ScenarioKind]:
    register_kind(PARKED_VAN)
    yield PARKED_VAN
    unregister_kind(PARKED_VAN.name)


def test_a_kind_registered_in_a_test_runs_authoring_evaluate_mine_and_export(
    parked_van: ScenarioKind, tmp_path: Path
) -> None:
    town = kind_sites.load_town(kit.TOWN_NET)
    network = NetworkMap(kit.TOWN_NET)
    route = kind_sites.make_route([town.net.getEdge(e) for e in (kit.STREET, "c2r1_c3r1")])
    sites = [s for s in parked_van.sites(town, route) if s.s >= kind_sites.MIN_AFTER_DEPART]
    assert sites and {s.kind for s in sites} == {"parked_van"}
    route_file = tmp_path / "routes" / "van_00.rou.xml"
    route_file.parent.mkdir()
    route_file.write_text(render_route_file("van_00", route, sites[:1], seed=0))
    assert validate_route_file(route_file, town, network) == []
    assert 'id="toy_van"' in route_file.read_text()
    (actor,) = load_scenario(route_file, network).actors
    assert actor.kind == "parked_van" and actor.vtype == "toy_van"

    # evaluate: the never-braking agent drives into the van
    summary = evaluate(
        EvalRequest(
            AgentSpec("cruise"),
            kit.TOWN_NET,
            "van",
            [route_file],
            tmp_path / "eval",
            episode=kit.quiet_config(max_steps=600),
        )
    )
    (entry,) = summary["routes"]
    hits = [i for i in entry["infractions"] if i["type"] == "collision_vehicle"]
    assert hits and hits[0]["details"]["scenario_kind"] == "parked_van"

    # mine: the collision becomes a mini-scenario of the new kind, which loads
    result = mine([tmp_path / "eval"], tmp_path / "mined", scenario_kinds=["parked_van"])
    group = next(g for g in result.groups if g.type == "collision_vehicle")
    mini = load_scenario(tmp_path / "mined" / group.mini_scenario, network)
    assert [a.kind for a in mini.actors] == ["parked_van"]

    # export: the situation at 2 s keeps the van ahead of the ego, as the log describes it
    (log,) = (tmp_path / "eval").rglob("*.mcap")
    exported = export_scenario(log, tmp_path / "exported.rou.xml", 2.0, net=kit.TOWN_NET)
    assert exported.kept == (actor.actor_id,)
    assert [a.kind for a in load_scenario(exported.path, network).actors] == ["parked_van"]

    # the mined mini and the exported situation come from one writer: they read alike
    for written in (tmp_path / "mined" / group.mini_scenario, exported.path):
        head = written.read_text().splitlines()
        assert head[0] == '<?xml version="1.0" encoding="UTF-8"?>'
        assert head[1].startswith("<!-- ") and head[1].endswith(" -->") and head[2] == "<routes>"
        assert written.stat().st_mode & 0o044  # readable by others


def test_a_registered_kind_that_blocks_the_lane_counts_as_stuck() -> None:
    from dataclasses import replace

    from defix_sumo.sim.scenario_kinds import stuck_kinds

    assert stuck_kinds() == {"stuck_vehicle", "static_obstacle"}
    register_kind(replace(PARKED_VAN, name="parked_truck", blocks_lane=True))
    try:
        assert "parked_truck" in stuck_kinds()
    finally:
        unregister_kind("parked_truck")
    assert "parked_truck" not in stuck_kinds()


def test_a_kind_is_registered_once_and_the_bundled_ones_stay() -> None:
    with pytest.raises(ValueError, match="registered already"):
        register_kind(SCENARIO_KINDS["stuck_vehicle"])
    with pytest.raises(ValueError, match="bundled"):
        unregister_kind("stuck_vehicle")
