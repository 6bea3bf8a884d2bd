"""The committed route sets: reproducible, sized as promised and placed where SUMO agrees."""

from __future__ import annotations

import math
import subprocess
import xml.etree.ElementTree as ET
from collections import Counter
from pathlib import Path

import pytest

from defix_sumo.authoring.route_sets import (
    MIN_AFTER_DEPART,
    MIN_BEFORE_END,
    MIN_SPACING,
    REPO_ROOT,
    SET_NAMES,
    VALIDATION_SETS,
    Town,
    generate_route_sets,
    load_town,
    make_route,
    validate_route_file,
)
from defix_sumo.authoring.town import DEFAULT_NET

ROUTES = REPO_ROOT / "routes"
KINDS = {
    "stuck_vehicle",
    "static_obstacle",
    "red_light_runner",
    "jaywalker",
    "leading_brake",
    "oncoming_left_turn",
}
EXPECTED = {  # set -> (min count, length range [m], scenarios per route)
    "train": (40, (300.0, 1500.0), (1, 4)),
    "short": (32, (300.0, 800.0), (1, 3)),
    "long": (9, (1500.0, 4000.0), (3, 12)),
    "val-long": (9, (1500.0, 4000.0), (3, 12)),
}
ALL_SETS = (*SET_NAMES, *VALIDATION_SETS)


@pytest.fixture(scope="module")
def town() -> Town:
    return load_town(DEFAULT_NET)


def _files(name: str) -> list[Path]:
    return sorted((ROUTES / name).glob("*.rou.xml"))


def _ego(root: ET.Element) -> ET.Element:
    (ego,) = [v for v in root.iter("vehicle") if v.get("id") == "ego"]
    return ego


def _ego_edges(path: Path) -> tuple[str, ...]:
    return tuple(_ego(ET.parse(path).getroot()).find("route").get("edges").split())


def _param(elem: ET.Element, key: str) -> str | None:
    return next((p.get("value") for p in elem.iter("param") if p.get("key") == key), None)


def _actors(root: ET.Element) -> list[ET.Element]:
    return [a for a in [*root.iter("vehicle"), *root.iter("person")] if _param(a, "defix.kind")]


def test_regenerating_equals_the_committed_files(tmp_path: Path) -> None:
    written = generate_route_sets(DEFAULT_NET, tmp_path, seed=0)
    for name in ALL_SETS:
        assert [p.name for p in written[name]] == [p.name for p in _files(name)]
        for new in written[name]:
            assert new.read_text() == (ROUTES / name / new.name).read_text(), new.name


@pytest.mark.parametrize("name", sorted(EXPECTED))
def test_counts_lengths_and_scenarios_per_route(name: str, town: Town) -> None:
    min_count, (lo, hi), (smin, smax) = EXPECTED[name]
    files = _files(name)
    assert len(files) >= min_count
    kinds: Counter[str] = Counter()
    for path in files:
        root = ET.parse(path).getroot()
        route = make_route([town.net.getEdge(e) for e in _ego_edges(path)])
        assert lo <= route.length <= hi, (path.name, route.length)
        actors = _actors(root)
        assert smin <= len(actors) <= smax, path.name
        kinds.update(_param(a, "defix.kind") for a in actors)
        assert _param(_ego(root), "defix.route_id") == path.name.removesuffix(".rou.xml")
    assert set(kinds) == KINDS, kinds


def test_no_evaluation_route_repeats_a_train_route() -> None:
    train = {_ego_edges(p) for p in _files("train")}
    train_starts = {edges[0] for edges in train}
    for name in ("short", "long"):
        for path in _files(name):
            edges = _ego_edges(path)
            assert edges not in train, path.name
            assert edges[0] not in train_starts, path.name


def test_no_route_lies_in_two_sets_and_validation_starts_away_from_evaluation() -> None:
    """``val-long`` is drawn on the training side: never one of ``long``'s (or any set's)
    routes, and no route of it starts where an evaluation route does."""
    where: dict[tuple[str, ...], str] = {}
    for name in ALL_SETS:
        for path in _files(name):
            edges = _ego_edges(path)
            assert edges not in where, f"{path.name} repeats a route of {where.get(edges)}"
            where[edges] = name
    evaluation_starts = {e[0] for e, name in where.items() if name in ("short", "long")}
    for path in _files("val-long"):
        assert _ego_edges(path)[0] not in evaluation_starts, path.name
    assert len(_files("val-long")) == len(_files("long"))


@pytest.mark.parametrize("name", ALL_SETS)
def test_every_file_is_valid_for_the_network(name: str, town: Town) -> None:
    for path in _files(name):
        assert validate_route_file(path, town) == [], path.name
        root = ET.parse(path).getroot()
        for elem in root.iter():
            for edge in (elem.get("edges") or "").split():
                assert town.net.hasEdge(edge), (path.name, edge)
        assert {t.get("id") for t in root.iter("vType")} >= {
            "ego_car",
            "adversary_car",
            "runner_car",
            "jaywalker_ped",
        }


def _conflict_distance(actor: ET.Element, route, town: Town) -> float:
    kind = _param(actor, "defix.kind")
    ids = list(route.ids)
    if kind in ("red_light_runner", "oncoming_left_turn"):
        node = _param(actor, "defix.junction")
        (i,) = [i for i, e in enumerate(route.edges[:-1]) if e.getToNode().getID() == node]
        return route.starts[i] + route.edges[i].getLane(route.lanes[i]).getLength()
    if kind == "jaywalker":
        i = ids.index(_param(actor, "defix.cross_edge"))
        return route.starts[i] + float(_param(actor, "defix.cross_pos_m"))
    i = ids.index(actor.find("route").get("edges").split()[0])
    return route.starts[i] + float(actor.get("departPos"))


@pytest.mark.parametrize("name", ALL_SETS)
def test_scenarios_start_late_enough_and_keep_apart(name: str, town: Town) -> None:
    for path in _files(name):
        root = ET.parse(path).getroot()
        route = make_route([town.net.getEdge(e) for e in _ego_edges(path)])
        spots = sorted(_conflict_distance(a, route, town) for a in _actors(root))
        assert spots[0] >= MIN_AFTER_DEPART, path.name
        assert spots[-1] <= route.length - MIN_BEFORE_END, path.name
        gaps = [b - a for a, b in zip(spots, spots[1:], strict=False)]
        assert all(gap >= MIN_SPACING for gap in gaps), (path.name, gaps)


def test_stuck_vehicles_on_streets_and_arterials(town: Town) -> None:
    lanes = Counter()
    for name in ("short", "long"):
        for path in _files(name):
            for actor in _actors(ET.parse(path).getroot()):
                if _param(actor, "defix.kind") == "stuck_vehicle":
                    edge = town.net.getEdge(actor.find("route").get("edges"))
                    lanes[sum(lane.allows("passenger") for lane in edge.getLanes())] += 1
    assert lanes[1] >= 10 and lanes[2] >= 3, lanes


def _heading(edge) -> float:
    (x0, y0), (x1, y1) = edge.getFromNode().getCoord(), edge.getToNode().getCoord()
    return math.atan2(y1 - y0, x1 - x0)


def test_red_light_runner_crosses_a_signalised_junction_of_the_ego_route(town: Town) -> None:
    net = town.net
    seen = 0
    for name in ALL_SETS:
        for path in _files(name):
            root = ET.parse(path).getroot()
            ego = [net.getEdge(e) for e in _ego_edges(path)]
            for actor in _actors(root):
                if _param(actor, "defix.kind") != "red_light_runner":
                    continue
                seen += 1
                node = net.getNode(_param(actor, "defix.junction"))
                assert node.getType() == "traffic_light"
                runner = [net.getEdge(e) for e in actor.find("route").get("edges").split()]
                assert runner[0].getToNode() == node and runner[1].getFromNode() == node
                (i,) = [i for i, e in enumerate(ego[:-1]) if e.getToNode() == node]
                assert ego[i + 1] in ego[i].getOutgoing() and runner[1] in runner[0].getOutgoing()
                # Runner goes straight across, at right angles to the ego's straight pass.
                assert _heading(runner[0]) == pytest.approx(_heading(runner[1]), abs=0.1)
                assert _heading(ego[i]) == pytest.approx(_heading(ego[i + 1]), abs=0.1)
                across = abs(math.cos(_heading(runner[0]) - _heading(ego[i])))
                assert across < 0.1, path.name
                assert node.getConnections() and runner[0].getOutgoing()[runner[1]][0].getTLSID()
    assert seen >= 10


def test_sumo_walks_every_jaywalker_over_a_crossing_of_its_edge(tmp_path: Path, town: Town) -> None:
    people, expected = [], {}
    for name in ALL_SETS:
        for path in _files(name):
            for actor in _actors(ET.parse(path).getroot()):
                if actor.tag != "person":
                    continue
                pid = f"{path.stem}.{actor.get('id')}"
                walk = actor.find("walk")
                people.append(
                    f'<person id="{pid}" depart="0" departPos="{actor.get("departPos")}">'
                    f'<walk edges="{walk.get("edges")}" arrivalPos="{walk.get("arrivalPos")}"/>'
                    "</person>"
                )
                expected[pid] = _param(actor, "defix.cross_edge")
    assert len(people) >= 20
    demand = tmp_path / "walkers.rou.xml"
    demand.write_text("<routes>" + "".join(people) + "</routes>")
    fcd = tmp_path / "fcd.xml"
    cmd = ["sumo", "-n", str(DEFAULT_NET), "-r", str(demand), "--end", "40", "--no-step-log"]
    cmd += ["--fcd-output", str(fcd), "--fcd-output.attributes", "edge"]
    subprocess.run(cmd, check=True, capture_output=True)
    crossed_by = {cid: edges for crossings in town.crossings.values() for cid, edges in crossings}
    first_crossing: dict[str, float] = {}
    for step in ET.parse(fcd).getroot().iter("timestep"):
        for person in step.iter("person"):
            pid, edge = person.get("id"), person.get("edge")
            if pid not in first_crossing and expected[pid] in crossed_by.get(edge, ()):
                first_crossing[pid] = float(step.get("time"))
    # Everyone stands within a few metres of the crossing, so reaches it within seconds.
    assert set(first_crossing) == set(expected)
    assert max(first_crossing.values()) <= 10.0
