"""The committed Town05-like network: reproducible from its sources and shaped as promised."""

from __future__ import annotations

import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest
import sumolib

from defix_sumo.authoring.town import DEFAULT_NET, DEFAULT_SOURCE_DIR, build_town, strip_header

LANE_WIDTH = 3.5  # [m]


@pytest.fixture(scope="module")
def net() -> sumolib.net.Net:
    return sumolib.net.readNet(str(DEFAULT_NET))


@pytest.fixture(scope="module")
def net_xml() -> ET.Element:
    return ET.parse(DEFAULT_NET).getroot()


def test_rebuild_equals_committed_network(tmp_path: Path) -> None:
    rebuilt = build_town(DEFAULT_SOURCE_DIR, tmp_path / "town05.net.xml")
    assert strip_header(rebuilt.read_text()) == strip_header(DEFAULT_NET.read_text())


def test_grid_size_and_block_lengths(net: sumolib.net.Net) -> None:
    grid = [n for n in net.getNodes() if not n.getID().startswith("mid_")]
    assert len(grid) == 30
    xs = sorted({n.getCoord()[0] for n in grid})
    ys = sorted({n.getCoord()[1] for n in grid})
    assert (len(xs), len(ys)) == (6, 5)
    for axis in (xs, ys):
        assert all(150 <= b - a <= 200 for a, b in zip(axis, axis[1:], strict=False))


def test_signalised_and_priority_junctions(net: sumolib.net.Net) -> None:
    types = [n.getType() for n in net.getNodes()]
    assert types.count("traffic_light") >= 12
    assert len(net.getTrafficLights()) >= 12
    assert types.count("priority") >= 5


def _driving(edge: sumolib.net.edge.Edge) -> list:
    return [lane for lane in edge.getLanes() if lane.allows("passenger")]


def test_arterials_have_two_lanes_per_direction(net: sumolib.net.Net) -> None:
    two_lane = [e for e in net.getEdges() if len(_driving(e)) == 2]
    assert len(two_lane) >= 20
    for edge in two_lane:
        reverse = [o for o in edge.getToNode().getOutgoing() if o.getToNode() == edge.getFromNode()]
        assert reverse and len(_driving(reverse[0])) == 2
        assert edge.getSpeed() == pytest.approx(13.89)


def test_single_lane_streets_know_their_opposite_lane(net: sumolib.net.Net) -> None:
    streets = [e for e in net.getEdges() if len(_driving(e)) == 1]
    assert len(streets) >= 30
    for edge in streets:
        lane = _driving(edge)[0]
        neigh = lane.getNeigh()  # sumolib gives the opposite lane's id
        assert neigh, edge.getID()
        assert net.getLane(neigh).getEdge().getToNode() == edge.getFromNode()
        assert edge.getSpeed() == pytest.approx(11.11)


def test_sidewalk_is_lane_zero_and_driving_lanes_are_3_5_m(net: sumolib.net.Net) -> None:
    for edge in net.getEdges():
        lanes = edge.getLanes()
        assert lanes[0].allows("pedestrian") and not lanes[0].allows("passenger")
        for lane in lanes[1:]:
            assert lane.allows("passenger") and not lane.allows("pedestrian")
            assert lane.getWidth() == pytest.approx(LANE_WIDTH)


def test_no_turnarounds(net: sumolib.net.Net) -> None:
    for edge in net.getEdges():
        for target in edge.getOutgoing():
            assert target.getToNode() != edge.getFromNode(), (edge.getID(), target.getID())


def test_crosswalks_and_unmarked_mid_block_crossings(net_xml: ET.Element) -> None:
    crossings = [e for e in net_xml.iter("edge") if e.get("function") == "crossing"]
    assert len(crossings) >= 60
    crossing_ids = {c.get("id") for c in crossings}
    # An unprioritised crossing: pedestrians enter it on a minor link ("m"), vehicles keep "M".
    minor = {
        c.get("to")
        for c in net_xml.iter("connection")
        if c.get("to") in crossing_ids and c.get("state") == "m"
    }
    mid_block = {cid for cid in minor if cid.startswith(":mid_")}
    assert len(mid_block) >= 3
    # Every mid-block node is just a split of one road: one crossing, vehicles pass with priority.
    for junction in net_xml.iter("junction"):
        if junction.get("id", "").startswith("mid_") and junction.get("type") != "internal":
            assert junction.get("type") == "priority"


def test_sumo_loads_the_net_with_a_pedestrian(tmp_path: Path) -> None:
    routes = tmp_path / "walk.rou.xml"
    routes.write_text(
        '<routes><person id="p" depart="0" departPos="70">'
        '<walk edges="c0r1_mid_r1_a mid_r1_a_c0r1" arrivalPos="5"/></person></routes>'
    )
    done = subprocess.run(
        ["sumo", "-n", str(DEFAULT_NET), "-r", str(routes), "--end", "1", "--no-step-log"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "Error" not in done.stderr
