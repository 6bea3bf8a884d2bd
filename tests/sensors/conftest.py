"""Fixtures for the sensor tests: a small SUMO grid built once per session."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest

from defix_sumo.sensors import BevRasterizer, RasterConfig


def _netgenerate() -> str | None:
    exe = shutil.which("netgenerate")
    if exe:
        return exe
    try:
        import sumo  # eclipse-sumo wheel

        cand = Path(sumo.SUMO_HOME) / "bin" / "netgenerate"
        return str(cand) if cand.exists() else None
    except ImportError:
        return None


@pytest.fixture(scope="session")
def grid_net(tmp_path_factory: pytest.TempPathFactory) -> Path:
    exe = _netgenerate()
    if exe is None:
        pytest.skip("netgenerate not available")
    out = tmp_path_factory.mktemp("net") / "grid.net.xml"
    subprocess.run(
        [
            exe,
            "--grid",
            "--grid.number",
            "3",
            "--grid.length",
            "100",
            "-L",
            "2",
            "--tls.guess",
            "--sidewalks.guess",
            "--crossings.guess",
            "--walkingareas",
            "--default.lanewidth",
            "3.5",
            "-o",
            str(out),
        ],
        check=True,
        capture_output=True,
    )
    return out


@pytest.fixture(scope="session")
def rasterizer(grid_net: Path) -> BevRasterizer:
    return BevRasterizer(grid_net, RasterConfig())
