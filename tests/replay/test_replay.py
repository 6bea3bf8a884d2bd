"""``replay``: summary, rendering and scenario export, on a real evaluate log and synthetic ones."""

from __future__ import annotations

import json
import math
from pathlib import Path

import cv2
import numpy as np
import pytest

from defix_sumo import cli
from defix_sumo.record import EpisodeRecorder, read_log
from defix_sumo.replay.export import export_scenario
from defix_sumo.replay.load import ReplayError, format_summary, load_replay, summarize
from defix_sumo.replay.render import STRIP_GAP_PX, render
from defix_sumo.resources import project_root
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.state import ActorState, EgoState, Infraction, PrivilegedState

ROOT = project_root()
NET = ROOT / "networks" / "town05.net.xml"
ROUTE = ROOT / "routes" / "short" / "short_00.rou.xml"


@pytest.fixture(scope="session")
def town() -> NetworkMap:
    return NetworkMap(NET)


# ------------------------------------------------------------------------------ synthetic logs

EDGE1 = "c3r0_c2r0"  # lane _1 runs from (522.5, 1.75) to (357.5, 1.75), heading -x
EDGE2 = "c2r0_c2r1"  # lane _1 runs from (351.75, 7.5) to (351.75, 162.5), heading +y


def _actor(
    aid: str, kind: str, x: float, y: float, yaw: float, role: str = "background"
) -> ActorState:
    size = (0.5, 0.5) if kind == "pedestrian" else (4.6, 1.9)
    return ActorState(aid, kind, x, y, yaw, 0.0, *size, role=role)


def write_synthetic_log(
    path: Path,
    town: NetworkMap,
    *,
    net_file: str = str(NET),
    where: str = "edge1",
    steps: int = 100,
    camera_every: int = 10,
    route: Path = ROUTE,
) -> Path:
    """A 5 s log on short_00's route with known actors, policy switches and two infractions.

    ``where``: ``"edge1"`` (ego on the first edge at 2 m/s, stopped vehicle ahead, stopped one on
    the opposite lane, a moving one and a pedestrian), ``"edge2"`` (ego 30 m into the second
    edge), ``"edge2_late"`` (100 m into it, past the stuck vehicle at 80 m) or ``"junction"``
    (3 m before the second edge, in the junction).
    """
    from defix_sumo.sensors.render import encode_png

    scenario = load_scenario(route, town)
    geo = town.route_geometry(scenario.ego.edges, scenario.ego.depart_lane)
    e2 = geo.edge_start_s[EDGE2]
    info = {
        "route_id": "synth",
        "route_set": "test",
        "agent": "il",
        "seed": 1,
        "net_file": net_file,
        "route_file": str(route),
        "length_m": geo.length_m,
        "waypoints": geo.xy[::2].round(2).tolist(),
        "ego_edges": list(scenario.ego.edges),
        "scenario_actors": [a.describe() for a in scenario.actors],
    }
    with EpisodeRecorder(path) as rec:
        rec.route_info(info)
        for n in range(steps):
            t = 0.05 * (n + 1)
            if where == "edge1":
                x, y, yaw, lane, edge, s = 480.0 - 2.0 * t, 1.75, math.pi, f"{EDGE1}_1", EDGE1, 0.0
                s = 522.5 - x
                actors = (
                    _actor("bg_stop", "vehicle", 440.0, 1.75, math.pi),
                    _actor("bg_opp", "vehicle", 470.0, -1.75, 0.0),
                    _actor("bg_move", "vehicle", 460.0 - 8.0 * t, 1.75, math.pi),
                    _actor("ped_0", "pedestrian", 470.0, 5.0, 0.0),
                )
            else:
                p = {"edge2": 30.0, "edge2_near": 50.0, "edge2_late": 100.0, "junction": -3.0}[
                    where
                ]
                p += 0.1 * t
                x, y, yaw = 351.75, 7.5 + p, math.pi / 2
                lane, edge = (f"{EDGE2}_1", EDGE2) if p >= 0 else (":c2r0_0_0", ":c2r0")
                s = e2 + p
                actors = (
                    _actor(
                        "stuck_vehicle_0", "vehicle", 351.75, 85.2, math.pi / 2, "stuck_vehicle"
                    ),
                )
            ego = EgoState(x, y, yaw, 2.0, 4.6, 1.9, lane, edge)
            state = PrivilegedState(
                t, n, ego, actors, None, route_progress_m=s, route_length_m=geo.length_m
            )
            expert = 2.0 <= t < 3.5
            policy = {"name": "defix_expert" if expert else "il", "brake": expert, "lane_shift": 0}
            control = {
                "steer": 0.0,
                "throttle": 0.0 if expert else 0.3,
                "brake": 1.0 if expert else 0.0,
            }
            rec.step(state, control, {"progress": 0.1}, policy)
            if camera_every and n % camera_every == 0:
                raster = np.zeros((10, 128, 128), dtype=np.uint8)
                raster[9, 100:112, 60:68] = 255
                rec.camera(t, encode_png(raster))
            if n == 59:
                rec.infraction(Infraction("collision_vehicle", t, x - 2.0, y, "bg_stop"))
            if n == 89:
                rec.infraction(Infraction("outside_lanes", t, x, y))
        rec.result({"rc": 1.5, "is": 0.5, "ds": 0.75, "termination": "max_steps", "failed": ""})
    return path


@pytest.fixture(scope="session")
def synth_log(tmp_path_factory: pytest.TempPathFactory, town: NetworkMap) -> Path:
    return write_synthetic_log(tmp_path_factory.mktemp("synth") / "synth.mcap", town)


def run_cli(argv: list[str], capsys: pytest.CaptureFixture[str]) -> tuple[int, str, str]:
    try:
        rc = cli.main(argv)
    except SystemExit as exc:  # argparse
        rc = int(exc.code or 0)
    out, err = capsys.readouterr()
    return rc, out, err


# ------------------------------------------------------------------------------ summary


def test_summary_of_a_real_evaluate_log(real_log: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rc, out, err = run_cli(["replay", str(real_log)], capsys)
    assert rc == 0, err
    print(out)  # visible with -s: the example in docs/replay.md
    assert "route        short_00" in out
    assert "agent        autopilot" in out
    assert "400 steps" in out
    assert "termination: max_steps" in out
    assert "infractions  none" in out
    assert "autopilot" in out.split("policy", 1)[1]
    assert "skipped      nothing" in out


def test_summary_json_matches_the_log(real_log: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rc, out, _ = run_cli(["replay", str(real_log), "--json"], capsys)
    assert rc == 0
    summary = json.loads(out)
    log = read_log(real_log)
    assert summary["complete"] is True
    assert summary["messages"]["/ego"] == len(log.topic("/ego")) == 400
    assert summary["scores"]["rc"] == pytest.approx(log.result["rc"])
    assert 0 < summary["distance"]["driven_m"] <= summary["distance"]["route_length_m"]
    assert summary["policy"][0]["name"] == "autopilot"
    assert summary["policy"][0]["steps"] == 400


def test_summary_lists_infractions_and_policy_periods(synth_log: Path) -> None:
    s = summarize(synth_log)
    assert [(i["type"], i["other"]) for i in s["infractions"]] == [
        ("collision_vehicle", "bg_stop"),
        ("outside_lanes", ""),
    ]
    assert s["infractions"][0]["time_s"] == pytest.approx(3.0)
    periods = [(p["name"], round(p["start_s"], 2), round(p["end_s"], 2)) for p in s["policy"]]
    assert periods == [("il", 0.05, 1.95), ("defix_expert", 2.0, 3.45), ("il", 3.5, 5.0)]
    assert s["policy"][1]["brake_share"] == 1.0
    assert s["policy"][0]["brake_share"] == 0.0
    text = format_summary(s)
    assert "#0   t=    3.00 s  collision_vehicle" in text and "with bg_stop" in text
    assert "#1   t=    4.50 s  outside_lanes" in text
    assert "defix_expert" in text and "braking 100 %" in text
    assert "IS 0.500" in text


def test_summary_of_a_failed_route_says_why(tmp_path: Path, town: NetworkMap) -> None:
    log = write_synthetic_log(tmp_path / "f.mcap", town, steps=20)
    # rewrite with a failure result (the recorder API is append-only, so build a fresh file)
    with EpisodeRecorder(tmp_path / "failed.mcap") as rec:
        for _, m in read_log(log).topic("/route_info"):
            rec.route_info(m)
        rec.result(
            {
                "rc": 0.0,
                "is": 1.0,
                "ds": 0.0,
                "termination": "simulation_error",
                "failed": "SUMO step failed at t=3.00s: boom",
            }
        )
    text = format_summary(summarize(tmp_path / "failed.mcap"))
    assert "termination: simulation_error" in text
    assert "FAILED       SUMO step failed at t=3.00s: boom" in text


# ------------------------------------------------------------------------------ render


def _video_frames(path: Path) -> list[np.ndarray]:
    cap = cv2.VideoCapture(str(path))
    frames = []
    while True:
        ok, f = cap.read()
        if not ok:
            break
        frames.append(f)
    cap.release()
    return frames


def test_render_mp4_of_a_time_range(
    real_log: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "clip.mp4"
    rc, stdout, err = run_cli(
        ["replay", str(real_log), "--render", str(out), "--from", "5", "--to", "7"], capsys
    )
    assert rc == 0, err
    n_expected = sum(1 for t, _ in read_log(real_log).topic("/actors") if 5 - 1e-6 <= t <= 7 + 1e-6)
    frames = _video_frames(out)
    assert len(frames) == n_expected == 41
    assert "from raster" in stdout
    h, w = frames[0].shape[:2]
    assert w == 512 and h > 512  # 128 px x4, plus the HUD panel
    # the ego (orange) is drawn near the bottom centre of the raster part
    ego_px = frames[0][int(0.85 * 512) - 8 : int(0.85 * 512) + 8, 248:264]
    assert (ego_px[..., 2].astype(int) - ego_px[..., 0] > 100).any()
    assert not list(tmp_path.glob(".*partial*")), "temporary video left behind"


def test_render_pngs_around_an_infraction_with_markers(synth_log: Path, tmp_path: Path) -> None:
    out = tmp_path / "frames"
    res = render(synth_log, out, around_infraction=0, window_s=1.0)
    pngs = sorted(out.glob("frame_*.png"))
    assert res.source == "raster" and len(pngs) == res.frames == 41  # 2.0 .. 4.0 s at 20 Hz
    assert res.start_s == pytest.approx(2.0) and res.end_s == pytest.approx(4.0)
    before = cv2.imread(str(pngs[0]))
    after = cv2.imread(str(pngs[25]))  # 3.25 s: 0.25 s after the collision

    def red(img: np.ndarray) -> int:
        b, g, r = (img[..., k].astype(int) for k in range(3))
        return int(((r > 200) & (g < 80) & (b < 80)).sum())

    assert red(after) > red(before) + 500  # red border, banner and marker
    # scenario actors (role != background) get a yellow outline: none in this window, but
    # rerendering into the same folder replaces the old frames
    res2 = render(synth_log, out, t_from=0.0, t_to=0.5)
    assert len(list(out.glob("frame_*.png"))) == res2.frames == 10


def test_render_a_png_strip_of_its_key_moments(synth_log: Path, tmp_path: Path) -> None:
    from defix_sumo.replay.render import key_moments

    out = tmp_path / "fig" / "strip.png"
    res = render(synth_log, out, t_from=2.0, t_to=4.0, scale=1, strip=3)
    img = cv2.imread(str(out))
    single = cv2.imread(str(next(iter(_single_frame(synth_log, tmp_path)))))
    h, w = single.shape[:2]
    tiles = len(key_moments(load_replay(synth_log), 2.0, 4.0, 3))
    assert tiles >= 3
    assert res.frames == 41 and img.shape[:2] == (h, tiles * w + (tiles - 1) * STRIP_GAP_PX)
    # the gaps are white, the tiles are not
    assert (img[:, w : w + STRIP_GAP_PX] == 255).all() and not (img[:, :w] == 255).all()


def _single_frame(log: Path, tmp_path: Path) -> list[Path]:
    render(log, tmp_path / "one", t_from=2.0, t_to=2.0, scale=1)
    return sorted((tmp_path / "one").glob("frame_*.png"))


def test_render_falls_back_to_logged_camera_frames(tmp_path: Path, town: NetworkMap) -> None:
    log = write_synthetic_log(tmp_path / "nonet.mcap", town, net_file="/nonexistent/town.net.xml")
    res = render(log, tmp_path / "cam.mp4")
    assert res.source == "camera"
    assert res.frames == 10 == len(_video_frames(tmp_path / "cam.mp4"))
    assert res.fps == pytest.approx(2.0)
    assert any("network not found" in n for n in res.notes)


def test_render_highlights_scenario_actors(tmp_path: Path, town: NetworkMap) -> None:
    log = write_synthetic_log(
        tmp_path / "e2.mcap", town, where="edge2_near", steps=10, camera_every=0
    )
    res = render(log, tmp_path / "f", t_from=0.0, t_to=0.1)
    img = cv2.imread(str(sorted((tmp_path / "f").glob("*.png"))[0]))[:512]  # raster part, no HUD
    b, g, r = (img[..., k].astype(int) for k in range(3))
    assert res.frames == 2
    yellow = (b < 60) & (g > 180) & (r > 230)
    rows, cols = np.nonzero(yellow)
    assert yellow.sum() > 50  # outline and role label of stuck_vehicle_0, 30 m ahead
    assert rows.min() > 100 and rows.max() < 435 and 230 < np.median(cols) < 300


def test_render_errors_are_user_errors(
    synth_log: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    rc, _, err = run_cli(
        ["replay", str(synth_log), "--render", str(tmp_path / "x.mp4"), "--around-infraction", "7"],
        capsys,
    )
    assert rc == 2 and "error: --around-infraction 7: the log has 2 infraction(s) (use 0..1)" in err
    rc, _, err = run_cli(
        ["replay", str(synth_log), "--render", str(tmp_path / "x.mp4"), "--from", "50"], capsys
    )
    assert rc == 2 and "no frames to render between 50.00 s and the end" in err
    rc, _, err = run_cli(
        ["replay", str(synth_log), "--render", str(tmp_path / "x.mp4"), "--from", "3", "--to", "2"],
        capsys,
    )
    assert rc == 2 and "empty time range" in err
    rc, _, err = run_cli(["replay", str(synth_log), "--from", "3"], capsys)
    assert rc == 2 and "--from/--to need --render" in err
    assert not (tmp_path / "x.mp4").exists()


# ------------------------------------------------------------------------------ scenario export


def test_export_real_log_then_evaluate_it(
    real_log: Path, tmp_path: Path, town: NetworkMap, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "moment.rou.xml"
    rc, stdout, err = run_cli(
        ["replay", str(real_log), "--scenario", str(out), "--at", "12"], capsys
    )
    assert rc == 0, err
    assert "wrote" in stdout and "run it: python -m defix_sumo evaluate --routes" in stdout
    sc = load_scenario(out, town)  # the users' format, validated against the network
    assert sc.route_id == "short_00_t12.0s"
    assert sc.ego.edges == ("c3r0_c2r0", "c2r0_c2r1", "c2r1_c3r1", "c3r1_c3r0")
    assert sorted(a.actor_id for a in sc.actors) == ["stuck_vehicle_0", "stuck_vehicle_1"]
    assert {v for v in sc.vtypes} >= {"ego_car", "adversary_car", "obstacle_box"}
    ego_t = load_replay(real_log).ego_at(12.0)
    assert sc.ego.depart_pos_m == pytest.approx(522.5 - ego_t.x + 2.3, abs=0.1)

    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.config import from_dict
    from defix_sumo.runtime.episode import EpisodeConfig
    from defix_sumo.runtime.evaluate import EvalRequest, evaluate

    cfg = from_dict(EpisodeConfig, {"max_steps": 20, "traffic": {"vehicles": 0, "pedestrians": 0}})
    summary = evaluate(
        EvalRequest(AgentSpec("autopilot"), NET, "exported", [out], tmp_path / "ev", episode=cfg)
    )
    (entry,) = summary["routes"]
    assert entry["route_id"] == "short_00_t12.0s" and not entry["failed"]
    assert entry["termination"] == "max_steps" and entry["steps"] == 20
    first = load_replay(tmp_path / "ev" / entry["log"]).ego[0]
    assert math.hypot(first.x - ego_t.x, first.y - ego_t.y) < 0.5  # starts where the ego was


def test_export_turns_stopped_actors_into_stuck_vehicles(
    synth_log: Path, tmp_path: Path, town: NetworkMap
) -> None:
    out = tmp_path / "stuck.rou.xml"
    res = export_scenario(synth_log, out, 4.0)
    assert res.stuck == ("stuck_bg_stop",)
    assert res.kept == ("stuck_vehicle_0", "stuck_vehicle_1")
    why = dict(d.split(": ", 1) for d in res.dropped)
    assert why == {
        "bg_opp": "stopped off the ego's route",
        "bg_move": "moving",
        "ped_0": "pedestrian",
    }
    sc = load_scenario(out, town)
    stuck = {a.actor_id: a for a in sc.actors}["stuck_bg_stop"]
    assert stuck.kind == "stuck_vehicle" and stuck.edges == (EDGE1,)
    assert stuck.depart_pos_m == pytest.approx(522.5 - 440.0 + 2.3, abs=0.05)
    assert sc.ego.depart_pos_m == pytest.approx(522.5 - 472.0 + 2.3, abs=0.05)

    # the director really places it where it was
    from defix_sumo.agents.autopilot import Autopilot
    from defix_sumo.config import from_dict
    from defix_sumo.runtime.episode import EpisodeConfig, run_route

    cfg = from_dict(EpisodeConfig, {"max_steps": 5, "traffic": {"vehicles": 0, "pedestrians": 0}})
    result = run_route(town, sc, Autopilot(), 0, cfg, log_path=tmp_path / "run.mcap")
    assert not result.failed
    rep = load_replay(tmp_path / "run.mcap")
    placed = {a.actor_id: a for a in rep.scenes[-1][1]}  # inserted on the first step
    assert math.hypot(placed["stuck_bg_stop"].x - 440.0, placed["stuck_bg_stop"].y - 1.75) < 0.5
    assert math.hypot(rep.ego[0].x - 472.0, rep.ego[0].y - 1.75) < 0.5


@pytest.mark.parametrize(
    ("where", "kept", "depart"),
    [
        ("edge2", ("stuck_vehicle_0", "stuck_vehicle_1"), 30.0 + 0.1 * 2.5 + 2.3),
        ("edge2_late", ("stuck_vehicle_1",), 100.0 + 0.1 * 2.5 + 2.3),
        ("junction", ("stuck_vehicle_0", "stuck_vehicle_1"), 2.3),
    ],
)
def test_export_later_in_the_route(
    where: str, kept: tuple[str, ...], depart: float, tmp_path: Path, town: NetworkMap
) -> None:
    log = write_synthetic_log(
        tmp_path / f"{where}.mcap", town, where=where, steps=60, camera_every=0
    )
    res = export_scenario(log, tmp_path / "s.rou.xml", 2.5)
    sc = load_scenario(tmp_path / "s.rou.xml", town)
    assert sc.ego.edges == ("c2r0_c2r1", "c2r1_c3r1", "c3r1_c3r0")
    assert res.kept == kept
    assert sc.ego.depart_pos_m == pytest.approx(depart, abs=0.05)
    if where == "edge2_late":
        assert "stuck_vehicle_0: stuck_vehicle already passed" in res.dropped


def test_export_without_the_route_file_rebuilds_actors(
    tmp_path: Path, town: NetworkMap, monkeypatch: pytest.MonkeyPatch
) -> None:
    log = write_synthetic_log(tmp_path / "a.mcap", town, steps=40, camera_every=0)
    from defix_sumo.replay import export as replay_export

    monkeypatch.setattr(  # the network is here; the route file neither here nor attached
        replay_export,
        "input_file",
        lambda rep, key, given=None: NET if key == "net_file" else None,
    )
    export_scenario(log, tmp_path / "r.rou.xml", 1.0)
    sc = load_scenario(tmp_path / "r.rou.xml", town)
    assert {
        a.actor_id: (a.kind, a.vtype, a.edges)
        for a in sc.actors
        if a.actor_id.startswith("stuck_v")
    } == {
        "stuck_vehicle_0": ("stuck_vehicle", "adversary_car", ("c2r0_c2r1",)),
        "stuck_vehicle_1": ("stuck_vehicle", "adversary_car", ("c2r1_c3r1",)),
    }


def test_export_errors_write_nothing(
    synth_log: Path,
    tmp_path: Path,
    capsys: pytest.CaptureFixture[str],
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    out = tmp_path / "bad.rou.xml"
    rc, _, err = run_cli(["replay", str(synth_log), "--scenario", str(out), "--at", "99"], capsys)
    assert rc == 2 and "error: --at 99.0: the log covers 0.05 .. 5.00 s" in err
    rc, _, err = run_cli(
        ["replay", str(synth_log), "--scenario", str(out), "--at", "1", "--net", "nope.xml"], capsys
    )
    assert rc == 2 and "not found" in err
    rc, _, err = run_cli(["replay", str(synth_log), "--at", "1"], capsys)
    assert rc == 2 and "--at needs --scenario" in err
    rc, _, err = run_cli(["replay", str(synth_log), "--scenario", str(out)], capsys)
    assert rc == 2 and "--scenario needs --at" in err
    # a result that does not validate is not written, and no temp file is left behind
    from defix_sumo.sim import scenario_file

    def refuse(path: Path, network: object = None) -> None:
        raise scenario_file.ScenarioError(path, "<routes>", "something else")

    monkeypatch.setattr(scenario_file, "load_scenario", refuse)
    with pytest.raises(ReplayError, match="does not validate"):
        export_scenario(synth_log, out, 1.0)
    assert list(tmp_path.iterdir()) == []


def test_export_around_infraction_defaults_at(
    synth_log: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    out = tmp_path / "inf.rou.xml"
    rc, stdout, err = run_cli(
        [
            "replay",
            str(synth_log),
            "--scenario",
            str(out),
            "--around-infraction",
            "1",
            "--window",
            "2",
        ],
        capsys,
    )
    assert rc == 0, err
    assert "at t=2.50 s" in stdout  # infraction #1 at 4.5 s, 2 s before
    assert load_scenario(out).route_id == "synth_t2.5s"


def test_export_keeps_the_users_own_vtypes(tmp_path: Path, town: NetworkMap) -> None:
    custom = tmp_path / "mine.rou.xml"
    text = ROUTE.read_text().replace('type="ego_car"', 'type="my_car"')
    text = text.replace('type="adversary_car"', 'type="my_truck"', 1)
    head, _, body = text.partition("\n    <vType ")  # the user's types before the bundled ones
    text = (
        head
        + '\n    <vType id="my_car" length="4.0" width="1.8"/>'
        + '\n    <vType id="my_truck" length="9.0" width="2.5"/>'
        + "\n    <vType "
        + body
    )
    custom.write_text(text)
    log = write_synthetic_log(tmp_path / "c.mcap", town, steps=30, camera_every=0, route=custom)
    export_scenario(log, tmp_path / "out.rou.xml", 1.0)
    sc = load_scenario(tmp_path / "out.rou.xml", town)
    assert sc.ego.vtype == "my_car" and sc.ego.length_m == 4.0
    assert {a.actor_id: a.vtype for a in sc.actors}["stuck_vehicle_0"] == "my_truck"


def test_a_strip_shows_start_each_infraction_the_policy_switches_and_end() -> None:
    from defix_sumo.record.reader import EpisodeLog
    from defix_sumo.replay.load import Replay
    from defix_sumo.replay.render import key_moments

    policy = [(t / 10, {"name": "il" if t < 50 or t >= 80 else "rl:stuck"}) for t in range(100)]
    infractions = [{"time_s": 6.0}, {"time_s": 6.2}, {"time_s": 20.0}]  # the last is outside
    rep = Replay(log=EpisodeLog(path=Path("x.mcap")), policy=policy, infractions=infractions)
    # start, both infractions (0.2 s apart: each keeps its frame), the two switches, end
    assert key_moments(rep, 0.0, 9.9, 4) == [0.0, 5.0, 6.0, 6.2, 8.0, 9.9]
    # a standing drive with nothing in it: evenly spaced, as many as asked
    quiet = Replay(log=EpisodeLog(path=Path("y.mcap")), policy=[(0.0, {"name": "il"})])
    assert key_moments(quiet, 0.0, 9.0, 4) == [0.0, 3.0, 6.0, 9.0]


def test_hud_notes_go_where_the_rows_text_leaves_room() -> None:
    """A narrow frame (``--scale 2``) moves the light and BRAKE off the text onto the bars' row."""
    from defix_sumo.replay.render import hud_note_places

    brake, light = (46, (38, 60)), (70, (18, 60))
    wide = hud_note_places({18: 250, 38: 200, 60: 260}, 512, [brake, light])
    assert wide == [(512 - 8 - 46, 38), (512 - 8 - 70, 18)]
    narrow = hud_note_places({18: 250, 38: 200, 60: 108}, 256, [brake, light])
    assert narrow == [(256 - 8 - 46, 60), (256 - 8 - 46 - 8 - 70, 60)]
    for (x, y), (text_w, _) in zip(narrow, [brake, light], strict=True):
        assert x >= {18: 250, 38: 200, 60: 108}[y] + 8 and x + text_w <= 256 - 8
    assert hud_note_places({18: 10, 38: 10, 60: 10}, 256, [(0, (38, 60)), light])[1] == (178, 18)
