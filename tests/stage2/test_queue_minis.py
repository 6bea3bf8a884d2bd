"""Training minis of a stuck car with cars queued behind it (stage2/queue_minis.py)."""

from __future__ import annotations

import math
import sys
import xml.etree.ElementTree as ET
from pathlib import Path

import libsumo
import pytest

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "sim"))
import sim_kit as kit  # noqa: E402

from defix_sumo.agents.baselines import CruiseAgent
from defix_sumo.resources import project_root, resolve_network
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_xml import ScenarioError
from defix_sumo.sim.surroundings import SNAPSHOT_PREFIX
from defix_sumo.sim.world import EGO_ID
from defix_sumo.stage2.queue_minis import QUEUE_CAR_LENGTH_M, QUEUE_GAP_M, queue_minis

MINIS = project_root() / "models" / "defix" / "minis"


@pytest.fixture(scope="module")
def network() -> NetworkMap:
    return NetworkMap(resolve_network(None))


def _actor(path: Path) -> ET.Element:
    root = ET.parse(path).getroot()
    ego = next(v for v in root.iter("vehicle") if v.get("id") == "ego")
    actor_id = next(
        p.get("value") for p in ego.findall("param") if p.get("key") == "defix.mini.actor"
    )
    return next(v for v in root.iter("vehicle") if v.get("id") == actor_id)


def test_a_queue_mini_stands_cars_behind_the_actor_and_the_ego_behind_them(
    network: NetworkMap, tmp_path: Path
) -> None:
    sources = sorted((MINIS / "stuck_vehicle").glob("*.rou.xml"))[:4]
    written = queue_minis(sources, tmp_path / "q", 2, 0, network)
    queues = [p for p in written if "_q" in p.name]
    assert len(queues) == 2 * len(sources)
    for path in queues:
        source = next(s for s in sources if path.name.startswith(s.name.removesuffix(".rou.xml")))
        scenario, before = load_scenario(path, network), load_scenario(source, network)
        spec, was = mini_spec(scenario), mini_spec(before)
        assert spec is not None and was is not None and scenario.surroundings is not None
        actor = _actor(path)
        lane = f"{actor.find('route').get('edges').split()[0]}_{actor.get('departLane')}"
        cars = sorted(
            (v for v in scenario.surroundings.vehicles if v.id.startswith("queue_")),
            key=lambda v: v.id,
        )
        assert 1 <= len(cars) <= 3 and all(v.lane == lane and v.speed_mps == 0 for v in cars)
        fronts = [float(actor.get("departPos"))] + [v.lane_pos_m for v in cars]
        gaps = [a - b for a, b in zip(fronts, fronts[1:], strict=False)]
        assert all(g >= QUEUE_CAR_LENGTH_M + QUEUE_GAP_M - 2.6 for g in gaps)  # actor: 4.6 m
        slot_m = QUEUE_CAR_LENGTH_M + QUEUE_GAP_M
        assert spec.spot_progress_m == pytest.approx(was.spot_progress_m - len(cars) * slot_m)
        assert spec.pass_progress_m == was.pass_progress_m and spec.max_steps >= was.max_steps
        assert source.name in scenario.ego_params["defix.mini.variation_of"]
        assert scenario.ego_params["defix.mini.variation"].startswith(f"queue={len(cars)} ")
    again = queue_minis(sources, tmp_path / "again", 2, 0, network)
    assert [p.read_text() for p in again] == [p.read_text() for p in written]


def test_in_sumo_the_queue_stands_between_the_ego_and_the_stuck_car(
    network: NetworkMap, tmp_path: Path
) -> None:
    source = sorted((MINIS / "stuck_vehicle").glob("*.rou.xml"))[0]
    path = next(p for p in queue_minis([source], tmp_path, 3, 0, network) if "_q" in p.name)
    scenario = load_scenario(path, network)
    spec = mini_spec(scenario)
    assert spec is not None
    actor = _actor(path)
    episode = kit.start_mini(network, scenario, 0)
    agent = CruiseAgent()
    try:
        for _ in range(20):  # 1 s
            episode.step(agent.decide(episode.inputs_for(agent)))
        prefix = SNAPSHOT_PREFIX + "queue_"
        queued = [v for v in libsumo.vehicle.getIDList() if v.startswith(prefix)]
        assert queued
        lane = libsumo.vehicle.getLaneID(actor.get("id"))
        stuck_at = libsumo.vehicle.getLanePosition(actor.get("id"))
        for vid in queued:
            assert libsumo.vehicle.getLaneID(vid) == lane
            assert libsumo.vehicle.getSpeed(vid) < 0.1
            assert libsumo.vehicle.getLanePosition(vid) < stuck_at
        last = min(queued, key=libsumo.vehicle.getLanePosition)
        ego_xy = libsumo.vehicle.getPosition(EGO_ID)
        assert math.dist(ego_xy, libsumo.vehicle.getPosition(last)) < math.dist(
            ego_xy, libsumo.vehicle.getPosition(actor.get("id"))
        )
        if libsumo.vehicle.getLaneID(EGO_ID) == lane:  # else still in the junction before it
            assert libsumo.vehicle.getLanePosition(EGO_ID) < libsumo.vehicle.getLanePosition(last)
    finally:
        episode.close()


def test_the_expert_waiting_behind_the_queue_sees_a_stuck_car_at_its_head(
    network: NetworkMap, tmp_path: Path
) -> None:
    """Its rule fires for the queue's last car, not the stuck one: the reward's ξ needs this."""
    from defix_sumo.agents.autopilot import Autopilot, hazard_flags

    source = sorted((MINIS / "stuck_vehicle").glob("*.rou.xml"))[0]
    path = next(p for p in queue_minis([source], tmp_path, 3, 0, network) if "_q" in p.name)
    episode = kit.start_mini(network, load_scenario(path, network), 0)
    agent = Autopilot()
    flags: list[dict[str, object]] = []
    try:
        done = False
        while not done:  # drive up to the queue and wait behind it until the mini's time is up
            inputs = episode.inputs_for(agent)
            flags.append(hazard_flags(inputs.state))
            done = episode.step(agent.decide(inputs)).done
    finally:
        episode.close()
    queued = [f for f in flags if f["is_stuck_queue_hazard"]]
    assert len(queued) >= 40  # 2 s of the 12.5 s
    assert all(f["vehicle"] and not f["is_stuck_vehicle_hazard"] for f in queued)
    assert all(str(f["vehicle_id"]).startswith(SNAPSHOT_PREFIX + "queue_") for f in queued)


def test_only_a_car_or_box_in_the_lane_gets_a_queue(network: NetworkMap, tmp_path: Path) -> None:
    walker = sorted((MINIS / "jaywalker").glob("*.rou.xml"))[0]
    with pytest.raises(ScenarioError, match="an actor of stuck_vehicle or static_obstacle"):
        queue_minis([walker], tmp_path, 1, 0, network)


def test_the_cars_that_stood_behind_the_ego_give_way_where_it_now_starts(
    network: NetworkMap, tmp_path: Path
) -> None:
    """The ego moves back by the queue's length: cars logged there would spawn inside it."""
    from sumolib import geomhelper

    from defix_sumo.stage2.queue_minis import SAME_LANE_M

    source = sorted((MINIS / "stuck_vehicle").glob("*.rou.xml"))[0]
    root = ET.parse(source).getroot()
    ego = next(v for v in root.iter("vehicle") if v.get("id") == "ego")
    params = {p.get("key"): p.get("value") for p in ego.findall("param")}
    spot = float(params["defix.mini.spot_progress_m"])
    edges = tuple(ego.find("route").get("edges").split())
    line = [tuple(p) for p in network.route_geometry(edges, int(ego.get("departLane"))).xy]
    for i in range(6):  # a car every 7.5 m behind the ego's logged start
        x, y = geomhelper.positionAtShapeOffset(line, spot - 10.0 - 7.5 * i)
        car = ET.SubElement(root, "vehicle", {"id": f"behind_{i}", "type": "DEFAULT_VEHTYPE"})
        car.attrib.update(depart="0", departLane="0", departPos="0", departSpeed="0")
        ET.SubElement(car, "route", {"edges": edges[0]})
        for key, value in (("defix.role", "surrounding"), ("defix.pose", f"{x} {y} 0")):
            ET.SubElement(car, "param", {"key": key, "value": value})
    crowded = tmp_path / source.name
    ET.ElementTree(root).write(crowded, encoding="unicode")
    path = next(p for p in queue_minis([crowded], tmp_path / "q", 1, 0, network) if "_q" in p.name)
    spec = mini_spec(load_scenario(path, network))
    assert spec is not None
    lo, hi = spec.spot_progress_m - spec.start_max_m, spec.spot_progress_m - spec.start_min_m
    left = [
        v for v in ET.parse(path).getroot().iter("vehicle") if v.get("id", "").startswith("behind_")
    ]
    assert 0 < len(left) < 6
    for car in left:
        x, y, _ = (float(v) for v in car.find("param[@key='defix.pose']").get("value").split())
        s_m, off_m = geomhelper.polygonOffsetAndDistanceToPoint((x, y), line)
        assert off_m <= SAME_LANE_M and not lo - 10.0 <= s_m <= hi + 2.0
