"""Training variations of mined minis (stage2/mini_variations.py)."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from defix_sumo.resources import project_root, resolve_network
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_xml import ScenarioError
from defix_sumo.stage2.mini_variations import MIN_START_M, TIMING_SCALE, vary_minis

MINIS = project_root() / "models" / "defix" / "minis" / "jaywalker"


@pytest.fixture(scope="module")
def network() -> NetworkMap:
    return NetworkMap(resolve_network(None))


def _actor_params(path: Path, actor: str) -> dict[str, str]:
    root = ET.parse(path).getroot()
    (elem,) = [a for a in [*root.iter("vehicle"), *root.iter("person")] if a.get("id") == actor]
    return {str(p.get("key")): str(p.get("value")) for p in elem.findall("param")}


def test_variations_keep_the_site_draw_the_timing_and_say_where_they_came_from(
    tmp_path: Path, network: NetworkMap
) -> None:
    sources = sorted(MINIS.glob("*.rou.xml"))[:2]
    written = vary_minis(sources, tmp_path / "a", per_mini=3, seed=0, network=network)
    assert len(written) == len(sources) * 4
    again = vary_minis(sources, tmp_path / "b", per_mini=3, seed=0, network=network)
    assert [p.read_text() for p in written] == [p.read_text() for p in again]  # seeded
    for source in sources:
        original = mini_spec(load_scenario(source, network))
        assert original is not None
        base = _actor_params(source, original.actor)
        variants = [
            p for p in written if p.name.startswith(source.stem.removesuffix(".rou") + "_v")
        ]
        assert len(variants) == 3
        speeds = set()
        for path in variants:
            scenario = load_scenario(path, network)
            spec = mini_spec(scenario)
            assert spec is not None
            assert spec.spot_progress_m == original.spot_progress_m  # the same failure spot
            assert spec.actor == original.actor
            assert spec.start_min_m >= MIN_START_M and spec.start_min_m <= spec.start_max_m
            assert spec.extra["variation_of"].startswith(source.name)
            assert "speed_mps=" in spec.extra["variation"]
            params = _actor_params(path, original.actor)
            assert params["defix.cross_edge"] == base["defix.cross_edge"]  # the same site
            speed = float(params["defix.speed_mps"])
            base_speed = float(base.get("defix.speed_mps", 1.6))
            assert (
                TIMING_SCALE[0] * base_speed * 0.99 <= speed <= TIMING_SCALE[1] * base_speed * 1.01
            )
            speeds.add(speed)
            assert scenario.route_id.endswith(tuple(f"_v{k}" for k in range(3)))
        assert len(speeds) == 3


def test_a_file_that_is_no_mini_is_refused_by_name(tmp_path: Path, network: NetworkMap) -> None:
    route = project_root() / "routes" / "short" / "short_00.rou.xml"
    with pytest.raises(ScenarioError, match="short_00.rou.xml: defix.mini.actor"):
        vary_minis([route], tmp_path, per_mini=1, seed=0, network=network)
