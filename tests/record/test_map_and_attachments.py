"""An episode log opens in Foxglove with its road, and travels with its inputs.

Checked with the ``mcap`` package's own reader, not the project's: ``/map`` is a
``foxglove.SceneUpdate`` with the lanes around the route and the route line, the network and the
route file are attachments, the run's identity is a metadata record, and the recorded paths are
relative to the log. A copy of the log, whose recorded files are gone, replays, renders and
exports from its attachments without ``--net``.
"""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import pytest
from mcap.reader import make_reader

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "sim"))
import sim_kit as kit  # noqa: E402

from defix_sumo import __version__  # noqa: E402
from defix_sumo.agents.autopilot import Autopilot  # noqa: E402
from defix_sumo.replay.export import export_scenario  # noqa: E402
from defix_sumo.replay.load import load_replay  # noqa: E402
from defix_sumo.replay.render import render  # noqa: E402
from defix_sumo.runtime.episode import run_route  # noqa: E402
from defix_sumo.sim.network import NetworkMap  # noqa: E402
from defix_sumo.sim.scenario_file import load_scenario  # noqa: E402


@pytest.fixture(scope="module")
def drive(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A short autopilot drive whose network and route file live in a folder deleted after."""
    root = tmp_path_factory.mktemp("drive")
    inputs = root / "inputs"
    inputs.mkdir()
    net = Path(shutil.copy(kit.TOWN_NET, inputs / "town05.net.xml"))
    route = Path(shutil.copy(kit.REPO_ROOT / "routes" / "short" / "short_00.rou.xml", inputs))
    network = NetworkMap(net)
    log = root / "eval" / "logs" / "short_00_s0.mcap"
    run_route(
        network,
        load_scenario(route, network),
        Autopilot(),
        0,
        kit.quiet_config(max_steps=60),
        log_path=log,
    )
    return log


def test_the_log_holds_the_map_its_inputs_and_its_identity(drive: Path) -> None:
    with drive.open("rb") as f:
        maps = [(s.name, json.loads(m.data)) for s, _, m in make_reader(f).iter_messages(["/map"])]
        f.seek(0)
        attachments = {a.name: a for a in make_reader(f).iter_attachments()}
        f.seek(0)
        metadata = {m.name: m.metadata for m in make_reader(f).iter_metadata()}
        f.seek(0)
        (info,) = [json.loads(m.data) for _, _, m in make_reader(f).iter_messages(["/route_info"])]
    ((schema, scene),) = maps
    assert schema == "foxglove.SceneUpdate"
    (entity,) = scene["entities"]
    route_line = entity["lines"][-1]
    assert route_line["color"]["g"] > 0.5 and len(route_line["points"]) == len(info["waypoints"])
    assert len(entity["lines"]) > 10  # the lanes around the route, not the whole town
    assert set(attachments) == {"network/town05.net.xml.gz", "route/short_00.rou.xml"}
    assert attachments["network/town05.net.xml.gz"].media_type == "application/gzip"
    meta = metadata["defix_sumo"]
    assert (meta["version"], meta["route_id"], meta["agent"], meta["seed"]) == (
        __version__,
        "short_00",
        "autopilot",
        "0",
    )
    assert not Path(info["net_file"]).is_absolute()
    assert not Path(info["route_file"]).is_absolute()


def test_a_copied_log_replays_renders_and_exports_without_its_files(
    drive: Path, tmp_path: Path
) -> None:
    copy = Path(shutil.copy(drive, tmp_path / "copied.mcap"))
    moved = drive.parents[2] / "inputs_gone"
    (drive.parents[2] / "inputs").rename(moved)  # the recorded files are no longer there
    try:
        rep = load_replay(copy)
        result = render(rep, tmp_path / "strip.png", strip=2)
        assert result.source == "raster" and not any("network" in n for n in result.notes)
        exported = export_scenario(rep, tmp_path / "again.rou.xml", 1.0)
        assert exported.path.is_file()
    finally:
        moved.rename(drive.parents[2] / "inputs")
