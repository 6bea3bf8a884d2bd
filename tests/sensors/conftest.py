"""Fixtures for the sensor tests: a small SUMO grid built once per session."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

from defix_sumo.authoring.town import build_grid_network
from defix_sumo.sensors import BevRasterizer, RasterConfig


@pytest.fixture(scope="session")
def grid_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if shutil.which("netgenerate") is None:
        pytest.skip("netgenerate not available")
    return build_grid_network(tmp_path_factory.mktemp("net") / "grid.net.xml", 3, 100.0)


@pytest.fixture(scope="session")
def rasterizer(grid_net: Path) -> BevRasterizer:
    return BevRasterizer(grid_net, RasterConfig())
