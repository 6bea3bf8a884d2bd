"""Fixtures of the robustness suite: the bundled town, and one real evaluate log per session."""

from __future__ import annotations

from pathlib import Path

import pytest

from defix_sumo.resources import project_root
from defix_sumo.sim.network import NetworkMap

ROOT = project_root()
NET = ROOT / "networks" / "town05.net.xml"
ROUTE = ROOT / "routes" / "short" / "short_00.rou.xml"


@pytest.fixture(scope="session")
def real_log_bytes(real_log: Path) -> bytes:
    return real_log.read_bytes()


@pytest.fixture(scope="session")
def town() -> NetworkMap:
    return NetworkMap(NET)
