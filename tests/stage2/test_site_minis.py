"""Training minis of a mined failure's kind at other sites (stage2/site_minis.py)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from defix_sumo.resources import project_root, resolve_network, resolve_routes
from defix_sumo.sim.kind_sites import Town, load_town
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_xml import ScenarioError
from defix_sumo.stage2.site_minis import (
    failure_site,
    held_out_placements,
    placement_of,
    placements,
    site_minis,
)

MINIS = project_root() / "models" / "defix" / "minis"


@pytest.fixture(scope="module")
def network() -> NetworkMap:
    return NetworkMap(resolve_network(None))


@pytest.fixture(scope="module")
def town() -> Town:
    return load_town(resolve_network(None))


def _actors(path: Path) -> list[ET.Element]:
    root = ET.parse(path).getroot()
    return [
        a
        for a in [*root.iter("vehicle"), *root.iter("person")]
        if any(p.get("key") == "defix.kind" for p in a.findall("param"))
    ]


def test_every_actor_of_the_bundled_sets_is_found_at_its_finders_site(town: Town) -> None:
    for name in ("short", "val-long", "train"):
        for path in resolve_routes(name)[1][:6]:
            assert len(placements(path, town)) == len(_actors(path)), path.name


@pytest.mark.parametrize("kind", ["jaywalker", "red_light_runner", "stuck_vehicle"])
def test_site_minis_move_the_failure_to_unseen_sites_and_say_where_from(
    tmp_path: Path, network: NetworkMap, town: Town, kind: str
) -> None:
    sources = sorted((MINIS / kind).glob("*.rou.xml"))[:2]
    routes = resolve_routes("train-fit")[1]
    held = held_out_placements(town)
    written = site_minis(sources, routes, tmp_path / "a", 3, 0, network, town, held)
    # the evaluation sets hold most signalised straight-through placements: runners find fewer
    assert (
        len(written) == len(sources) * 4
        if kind != "red_light_runner"
        else len(written) > len(sources)
    )
    again = site_minis(sources, routes, tmp_path / "b", 3, 0, network, town, held)
    assert [p.read_text() for p in written] == [p.read_text() for p in again]  # seeded
    other = site_minis(sources, routes, tmp_path / "c", 3, 1, network, town, held)
    assert [p.read_text() for p in written] != [p.read_text() for p in other]
    for source in sources:
        original, own, _ = failure_site(source, town, network)
        assert own is not None
        stem = source.stem.removesuffix(".rou")
        moved = [p for p in written if p.stem.startswith(stem + "_site")]
        assert 1 <= len(moved) <= 3
        for path in moved:
            spec = mini_spec(load_scenario(path, network))  # reads back
            assert spec is not None
            assert spec.failure == original.failure
            # more time only to drive on to a red light the new site has just past the pass
            light_ahead = math.isfinite(spec.stop_line_progress_m)
            assert spec.max_steps == original.max_steps or (
                light_ahead and spec.max_steps > original.max_steps
            )
            assert spec.start_max_m == original.start_max_m
            assert spec.pass_progress_m - spec.spot_progress_m == pytest.approx(
                original.pass_progress_m - original.spot_progress_m
            )
            assert spec.extra["variation_of"].startswith(source.name)
            assert spec.extra["variation"].startswith("site=train_")
            (actor,) = _actors(path)  # the one actor: the route's own are gone
            assert actor.get("id") == spec.actor
            (site,) = [p for p in placements(path, town)]
            assert site not in held and site != placement_of(own)
            assert any(spec.extra["variation"][5:].startswith(r.name.split(".")[0]) for r in routes)


def test_a_site_mini_keeps_the_failure_actors_timing(
    tmp_path: Path, network: NetworkMap, town: Town
) -> None:
    source = sorted((MINIS / "jaywalker").glob("*.rou.xml"))[0]
    spec = mini_spec(load_scenario(source, network))
    assert spec is not None
    root = ET.parse(source).getroot()
    (actor,) = [a for a in root.iter("person") if a.get("id") == spec.actor]
    ET.SubElement(actor, "param", {"key": "defix.speed_mps", "value": "1.23"})
    tuned = tmp_path / source.name
    tuned.write_text(ET.tostring(root, encoding="unicode"))
    routes = resolve_routes("train-fit")[1]
    (path,) = site_minis([tuned], routes, tmp_path / "o", 1, 0, network, town)[1:]
    (moved,) = _actors(path)
    params = {p.get("key"): p.get("value") for p in moved.findall("param")}
    assert params["defix.speed_mps"] == "1.23"


def test_a_plain_route_file_is_not_a_source(
    tmp_path: Path, network: NetworkMap, town: Town
) -> None:
    plain = resolve_routes("train-fit")[1][0]
    with pytest.raises(ScenarioError, match="mini"):
        site_minis([plain], [plain], tmp_path, 1, 0, network, town, set())


def test_a_site_minis_spot_stands_as_far_from_its_walker_as_the_mined_one(
    tmp_path: Path, network: NetworkMap, town: Town
) -> None:
    """The finders measure junctions as straight lines, the episode along internal lanes: the
    offset of the spot from the walker's crossing must be the source's in the episode's arc
    length, or the start window (and so the walker's release) moves by metres."""

    def spot_from_crossing(path: Path) -> float:
        scenario = load_scenario(path, network)
        spec = mini_spec(scenario)
        assert spec is not None
        root = ET.parse(path).getroot()
        (walker,) = [a for a in root.iter("person") if a.get("id") == spec.actor]
        params = {p.get("key"): p.get("value") for p in walker.findall("param")}
        geometry = network.route_geometry(tuple(scenario.ego.edges))
        crossing = geometry.edge_start_s[str(params["defix.cross_edge"])] + float(
            str(params["defix.cross_pos_m"])
        )
        return spec.spot_progress_m - crossing

    source = sorted((MINIS / "jaywalker").glob("*.rou.xml"))[0]
    moved = site_minis([source], resolve_routes("train-fit")[1], tmp_path, 4, 0, network, town)
    for path in moved[1:]:
        assert spot_from_crossing(path) == pytest.approx(spot_from_crossing(source), abs=0.05)
