"""The raster's route projection: the grid search returns what the full search returns."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from defix_sumo.control.planner import RoutePlanner
from defix_sumo.resources import project_root, resolve_network
from defix_sumo.sensors.route_projection import NearestSegment, nearest_full
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario


@pytest.fixture(scope="module")
def town() -> NetworkMap:
    return NetworkMap(resolve_network(None))


def _waypoints(town: NetworkMap, route_file: Path) -> np.ndarray:
    scenario = load_scenario(route_file)
    geometry = town.route_geometry(scenario.ego.edges, scenario.ego.depart_lane)
    return RoutePlanner(geometry.xy).waypoints


def _queries(xy: np.ndarray, rng: np.random.Generator, n: int) -> np.ndarray:
    """Points on, beside, and far from the polyline, and anywhere in its bounding box."""
    on = xy[rng.integers(len(xy), size=n), :2]
    beside = on + rng.normal(scale=2.0, size=on.shape)
    far = on + rng.normal(scale=40.0, size=on.shape)
    lo, hi = xy[:, :2].min(axis=0) - 50.0, xy[:, :2].max(axis=0) + 50.0
    anywhere = rng.uniform(lo, hi, size=(n, 2))
    return np.vstack([on, beside, far, anywhere])


def _assert_same_as_full_search(xy: np.ndarray, queries: np.ndarray) -> None:
    index = NearestSegment(xy)
    for x, y in queries.tolist():
        assert index.project(x, y) == nearest_full(xy, x, y), (x, y)


@pytest.mark.parametrize("route", ["long/long_02", "long/long_07", "short/short_01"])
def test_the_grid_search_is_the_full_search_on_the_towns_routes(
    town: NetworkMap, route: str
) -> None:
    # routes whose waypoints are shorter than the route, where the raster projects the ego
    xy = _waypoints(town, project_root() / "routes" / f"{route}.rou.xml")
    _assert_same_as_full_search(xy, _queries(xy, np.random.default_rng(0), 300))


def test_the_grid_search_keeps_the_first_of_equally_near_segments() -> None:
    # a route that passes the same place twice (a loop back over its start) and a segment
    # walked there and back: points on it are equally near several segments
    loop = [(0.0, 0.0), (40.0, 0.0), (40.0, 40.0), (0.0, 40.0), (0.0, 0.0), (40.0, 0.0)]
    back = [(0.0, 0.0), (30.0, 0.0), (0.0, 0.0), (0.0, 25.0)]
    for pts in (loop, back):
        xy = np.asarray(pts, dtype=np.float64)
        fine = np.vstack(
            [np.linspace(a, b, 12, endpoint=False) for a, b in zip(xy[:-1], xy[1:], strict=True)]
        )
        fine = np.vstack([fine, xy[-1:]])
        queries = np.vstack([fine[:, :2], _queries(fine, np.random.default_rng(1), 100)])
        _assert_same_as_full_search(fine, queries)
        k, _ = NearestSegment(fine).project(10.0, 0.0)
        assert k == nearest_full(fine, 10.0, 0.0)[0]
        assert k < 12  # the first pass, not the second


def test_a_polyline_of_one_point_is_refused() -> None:
    with pytest.raises(ValueError, match="at least 2 points"):
        NearestSegment(np.zeros((1, 2)))


def test_far_from_every_cell_the_full_search_answers() -> None:
    xy = np.array([[0.0, 0.0], [100.0, 0.0]])
    index = NearestSegment(xy)
    assert index.project(5_000.0, 3_000.0) == nearest_full(xy, 5_000.0, 3_000.0) == (0, 1.0)
    assert index.project(50.0, 0.5) == nearest_full(xy, 50.0, 0.5) == (0, 0.5)
