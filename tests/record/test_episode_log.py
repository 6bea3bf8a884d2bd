"""EpisodeRecorder / read_log: round trip, schema conformance, and damaged files."""

from __future__ import annotations

import base64
import functools
import json
import math
import os
import signal
import struct
import subprocess
import sys
import textwrap
import zlib
from pathlib import Path

import jsonschema
import pytest
from mcap.reader import make_reader

from defix_sumo.record import (
    TOPICS,
    EpisodeRecorder,
    LogReadError,
    iter_messages,
    read_log,
)
from defix_sumo.record.reader import recorded_path
from defix_sumo.record.schemas import DEFIX_SCHEMAS, foxglove_schema_bytes, schema_dict
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.state import (
    ActorState,
    EgoState,
    Infraction,
    PrivilegedState,
    TrafficLightState,
)

ROUTE_INFO = {
    "route_id": "r7",
    "route_set": "town01_short",
    "agent": "autopilot",
    "seed": 3,
    "net_file": "nets/town01.net.xml",
    "route_file": "routes/town01_short.xml",
    "waypoints": [[0.0, 0.0], [50.0, 0.0], [50.0, 40.0]],
    "length_m": 90.0,
}
RESULT = {"rc": 42.5, "is": 0.6, "ds": 25.5, "termination": "collision"}


def tiny_png() -> bytes:
    """A valid 1x1 grey PNG (only the bytes matter to the recorder)."""

    def chunk(tag: bytes, data: bytes) -> bytes:
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body))

    ihdr = struct.pack(">IIBBBBB", 1, 1, 8, 0, 0, 0, 0)
    return (
        b"\x89PNG\r\n\x1a\n"
        + chunk(b"IHDR", ihdr)
        + chunk(b"IDAT", zlib.compress(b"\x00\x80"))
        + chunk(b"IEND", b"")
    )


def make_state(i: int, n_actors: int = 3) -> PrivilegedState:
    t = 0.05 * i
    ego = EgoState(
        x=1.0 + 0.5 * i,
        y=-2.0,
        yaw=0.1 * i,
        speed=5.0 + 0.01 * i,
        length=4.6,
        width=1.9,
        lane_id="e1_0",
        edge_id="e1",
        lateral_offset_m=0.2,
        steer=0.01,
        throttle=0.3,
        brake=0.0,
    )
    kinds = ("vehicle", "pedestrian", "static")
    actors = tuple(
        ActorState(
            actor_id=f"a{k}",
            kind=kinds[k % 3],
            x=10.0 * k + 0.1 * i,
            y=3.0,
            yaw=-0.5 * k,
            speed=2.0 * k,
            length=4.0 if k % 3 == 0 else 0.5,
            width=1.8 if k % 3 == 0 else 0.5,
            role="stuck_vehicle" if k == 0 else "background",
            lane_id="e1_1",
        )
        for k in range(n_actors)
    )
    tls = TrafficLightState("J1", 2, 30.0 - 0.5 * i, "r") if i % 2 else None
    return PrivilegedState(
        time_s=t,
        step=i,
        ego=ego,
        actors=actors,
        next_tls=tls,
        route_progress_m=0.5 * i,
        route_length_m=90.0,
        distance_to_route_m=0.1,
    )


def surroundings_message(st: PrivilegedState) -> dict[str, object]:
    """A ``/surroundings`` snapshot as :func:`defix_sumo.sim.surroundings.capture` writes it."""
    from defix_sumo.sim.surroundings import (
        SignalSnapshot,
        Surroundings,
        VehicleSnapshot,
        WalkerSnapshot,
    )

    return Surroundings(
        time_s=st.time_s,
        ego_x=st.ego.x,
        ego_y=st.ego.y,
        ego_progress_m=st.route_progress_m,
        vehicles=(
            VehicleSnapshot("v1", "DEFAULT_VEHTYPE", "e1_0", 12.5, 8.0, ("e1", "e2"), 10, 2, 0),
        ),
        walkers=(WalkerSnapshot("p1", "DEFAULT_PEDTYPE", "w1", 3.0, 1.2, ("w1",), 9.0, 5, 5, 1.5),),
        signals=(SignalSnapshot("j1", "0", 2, 11.5, "GgrR"),),
        skipped=("walker p2: inside junction area :j1_w0 (walkers enter on sidewalks)",),
    ).to_json()


@functools.cache
def _town() -> NetworkMap:
    return NetworkMap(Path(__file__).resolve().parents[2] / "networks" / "town05.net.xml")


def write_episode(path: Path, n_steps: int = 20, **kwargs: object) -> list[PrivilegedState]:
    states = [make_state(i) for i in range(n_steps)]
    with EpisodeRecorder(path, **kwargs) as rec:
        rec.route_info(ROUTE_INFO, network=_town())
        for st in states:
            rec.step(
                st,
                {"steer": -0.1, "throttle": 0.5, "brake": 0.0},
                {"progress": 0.5, "speed": 0.25, "comfort": -0.05},
                {"name": "base", "brake": False, "lane_shift": 0.0},
            )
            if st.step % 5 == 0:
                rec.camera(st.time_s, tiny_png())
            if st.step % 10 == 0:
                rec.surroundings(surroundings_message(st))
            if st.step == 10:
                rec.infraction(
                    Infraction("collision_vehicle", st.time_s, st.ego.x, st.ego.y, other="a1"),
                    {"scenario": "stuck_vehicle", "nan_value": float("nan")},
                )
        rec.log(states[-1].time_s, "INFO", "route done")
        rec.result(RESULT)
    return states


@pytest.fixture
def episode(tmp_path: Path) -> tuple[Path, list[PrivilegedState]]:
    path = tmp_path / "ep.mcap"
    return path, write_episode(path)


def test_round_trip(episode: tuple[Path, list[PrivilegedState]]) -> None:
    path, states = episode
    log = read_log(path)
    assert log.complete
    assert log.skipped == []
    files = ("net_file", "route_file")
    assert {k: v for k, v in log.route_info.items() if k not in files} == {
        k: v for k, v in ROUTE_INFO.items() if k not in files
    }
    for key in files:  # recorded relative to the log's folder, naming the same file
        assert not Path(log.route_info[key]).is_absolute()
        assert recorded_path(log.route_info[key], path) == os.path.abspath(ROUTE_INFO[key])
    assert log.result == {"time_s": states[-1].time_s, **RESULT}

    ego = log.topic("/ego")
    assert len(ego) == len(states)
    for (t, msg), st in zip(ego, states, strict=True):
        assert t == pytest.approx(st.time_s, abs=1e-9)
        assert msg["step"] == st.step
        assert msg["pose"] == {"x": st.ego.x, "y": st.ego.y, "yaw": st.ego.yaw}
        assert msg["speed"] == st.ego.speed
        assert msg["controls"] == {"steer": -0.1, "throttle": 0.5, "brake": 0.0}
        assert msg["lane"] == {"lane_id": "e1_0", "edge_id": "e1", "lateral_offset_m": 0.2}
        assert msg["route"]["progress_m"] == st.route_progress_m
        assert msg["route"]["fraction"] == pytest.approx(st.route_progress_m / 90.0)
        if st.next_tls is None:
            assert msg["next_tls"] is None
        else:
            assert msg["next_tls"]["state"] == "r"

    rewards = log.topic("/reward")
    assert len(rewards) == len(states)
    assert rewards[0][1]["total"] == pytest.approx(0.7)
    assert rewards[0][1]["terms"] == {"progress": 0.5, "speed": 0.25, "comfort": -0.05}
    assert [m["name"] for _, m in log.topic("/policy")] == ["base"] * len(states)

    scenes = log.topic("/actors")
    assert len(scenes) == len(states)
    for (_, scene), st in zip(scenes, states, strict=True):
        ents = {e["id"]: e for e in scene["entities"]}
        assert set(ents) == {"ego"} | {a.actor_id for a in st.actors}
        for a in st.actors:
            cube = ents[a.actor_id]["cubes"][0]
            assert cube["pose"]["position"]["x"] == pytest.approx(a.x, abs=1e-3)
            assert cube["pose"]["position"]["y"] == pytest.approx(a.y, abs=1e-3)
            q = cube["pose"]["orientation"]
            assert 2 * math.atan2(q["z"], q["w"]) == pytest.approx(a.yaw, abs=1e-5)
            assert cube["size"]["x"] == pytest.approx(a.length)
            assert cube["size"]["y"] == pytest.approx(a.width)
            meta = {kv["key"]: kv["value"] for kv in ents[a.actor_id]["metadata"]}
            assert meta == {"kind": a.kind, "role": a.role}

    tf = log.topic("/tf")
    assert tf[3][1]["translation"]["x"] == states[3].ego.x
    assert tf[3][1]["parent_frame_id"] == "world" and tf[3][1]["child_frame_id"] == "ego"

    cams = log.topic("/camera/bev")
    assert len(cams) == 4
    assert base64.b64decode(cams[0][1]["data"]) == tiny_png()
    assert cams[0][1]["format"] == "png"

    (inf,) = log.infractions
    assert inf["type"] == "collision_vehicle" and inf["other"] == "a1"
    det = inf["details"]
    assert det["scenario"] == "stuck_vehicle"
    assert det["nan_value"] is None  # NaN sanitised: Foxglove rejects NaN literals
    assert det["route_id"] == "r7" and det["seed"] == 3
    assert det["sumo_time_s"] == states[10].time_s and det["step"] == 10
    assert det["ego"]["x"] == states[10].ego.x
    assert {a["actor_id"] for a in det["actors"]} == {"a0", "a1"}  # scenario actor + other
    assert det["other_state"]["actor_id"] == "a1"
    assert det["route_progress_m"] == states[10].route_progress_m

    logs = [m for _, m in log.topic("/log")]
    assert logs[0]["level"] == 3 and "collision_vehicle" in logs[0]["message"]
    assert logs[-1] == {
        "timestamp": {"sec": 0, "nsec": 950_000_000},
        "level": 2,
        "message": "route done",
        "name": "defix_sumo",
        "file": "",
        "line": 0,
    }


def test_timestamps_match_log_time(episode: tuple[Path, list[PrivilegedState]]) -> None:
    path, _ = episode
    with path.open("rb") as f:
        for _schema, channel, msg in make_reader(f).iter_messages():
            data = json.loads(msg.data)
            if channel.topic in ("/tf", "/camera/bev", "/log"):
                ts = data["timestamp"]
                assert ts["sec"] * 1_000_000_000 + ts["nsec"] == msg.log_time
            if channel.topic == "/actors":
                for ent in data["entities"]:
                    ts = ent["timestamp"]
                    assert ts["sec"] * 1_000_000_000 + ts["nsec"] == msg.log_time
            if "time_s" in data:
                assert msg.log_time == int(round(data["time_s"] * 1e9))


def test_every_message_validates_against_its_schema(
    episode: tuple[Path, list[PrivilegedState]],
) -> None:
    path, _ = episode
    validators: dict[str, jsonschema.protocols.Validator] = {}
    seen: set[str] = set()
    with path.open("rb") as f:
        for schema, channel, msg in make_reader(f).iter_messages():
            assert schema is not None and schema.encoding == "jsonschema"
            assert channel.message_encoding == "json"
            assert TOPICS[channel.topic] == schema.name
            if schema.name.startswith("foxglove."):
                # the file carries the vendored upstream schema verbatim
                assert schema.data == foxglove_schema_bytes(schema.name)
            if schema.name not in validators:
                sd = json.loads(schema.data)
                cls = jsonschema.validators.validator_for(sd)
                cls.check_schema(sd)
                validators[schema.name] = cls(sd)
            validators[schema.name].validate(json.loads(msg.data))
            seen.add(channel.topic)
    assert seen == set(TOPICS)


def test_our_schemas_are_valid_jsonschema() -> None:
    for name, sd in DEFIX_SCHEMAS.items():
        assert sd["title"] == name
        jsonschema.validators.validator_for(sd).check_schema(sd)
    assert schema_dict("foxglove.SceneEntity")["title"] == "foxglove.SceneEntity"


def test_disappearing_actor_is_deleted_and_decimation(tmp_path: Path) -> None:
    path = tmp_path / "d.mcap"
    with EpisodeRecorder(path, every_n_steps=2) as rec:
        for i in range(6):
            rec.step(make_state(i, n_actors=3 if i < 2 else 2), None, {}, None)
    log = read_log(path)
    assert len(log.topic("/ego")) == 6
    assert len(log.topic("/tf")) == 3 and len(log.topic("/actors")) == 3
    dels = log.topic("/actors")[1][1]["deletions"]
    assert [(d["type"], d["id"]) for d in dels] == [(0, "a2")]
    assert log.topic("/policy") == []
    assert log.topic("/ego")[0][1]["controls"] == {"steer": 0.01, "throttle": 0.3, "brake": 0.0}


@pytest.mark.parametrize("exc_type", [RuntimeError, KeyboardInterrupt])
def test_file_is_finished_when_the_run_raises(tmp_path: Path, exc_type: type) -> None:
    path = tmp_path / "boom.mcap"
    with pytest.raises(exc_type):
        with EpisodeRecorder(path, chunk_size=1024) as rec:
            for i in range(30):
                rec.step(make_state(i), None, {"r": 1.0}, None)
            raise exc_type("boom")
    with path.open("rb") as f:
        summary = make_reader(f).get_summary()
    assert summary is not None and summary.statistics is not None
    assert summary.statistics.message_count > 90
    log = read_log(path)
    assert log.complete and log.skipped == []
    assert len(log.topic("/ego")) == 30
    assert log.topic("/log")[-1][1]["level"] == 4
    assert "boom" in log.topic("/log")[-1][1]["message"]


def test_writing_after_finish_raises(tmp_path: Path) -> None:
    rec = EpisodeRecorder(tmp_path / "x.mcap")
    rec.finish()
    rec.finish()  # idempotent
    with pytest.raises(RuntimeError, match="finished"):
        rec.log(0.0, "INFO", "late")


def test_every_log_declares_every_channel_used_or_not(tmp_path: Path) -> None:
    """Regression: a route without infractions had no /infractions channel, so a reader could
    not tell "none happened" from "not recorded"."""
    from defix_sumo.record.writer import TOPICS

    path = tmp_path / "quiet.mcap"
    rec = EpisodeRecorder(path)
    rec.finish()
    log = read_log(path)
    assert log.declared == set(TOPICS)
    assert log.infractions == [] and log.topic("/infractions") == []
    # a file cut short still shows what it declared (channels come first)
    full = tmp_path / "full.mcap"
    write_episode(full, n_steps=50, chunk_size=4096)
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(full.read_bytes()[: len(full.read_bytes()) // 2])
    assert read_log(cut).declared == set(TOPICS)


@pytest.mark.parametrize("keep", [0.5, 0.9, "minus_3_bytes"])
def test_truncated_file_reads_partially(tmp_path: Path, keep: float | str) -> None:
    full = tmp_path / "full.mcap"
    write_episode(full, n_steps=200, chunk_size=4096)
    ref = read_log(full)
    data = full.read_bytes()
    n = len(data) - 3 if keep == "minus_3_bytes" else int(len(data) * keep)  # type: ignore[operator]
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[:n])

    log = read_log(cut)
    assert not log.complete
    assert log.skipped, "a truncated file must say what was lost"
    assert any("truncated" in s or "without a footer" in s for s in log.skipped)
    assert 0 < log.message_count <= ref.message_count
    ego = log.topic("/ego")
    assert ego == ref.topic("/ego")[: len(ego)]  # what is read is an exact prefix
    if keep == 0.5:
        assert 0.3 * len(ref.topic("/ego")) < len(ego) < 0.7 * len(ref.topic("/ego"))
        assert log.result is None
    if keep == "minus_3_bytes":
        assert log.message_count == ref.message_count
        assert log.result == ref.result

    streamed = list(iter_messages(cut, topics=["/ego"]))
    assert [(m.time_s, m.data) for m in streamed] == ego


def test_corrupt_middle_does_not_raise(tmp_path: Path) -> None:
    path = tmp_path / "c.mcap"
    write_episode(path, n_steps=200, chunk_size=4096)
    data = bytearray(path.read_bytes())
    mid = len(data) // 2
    data[mid : mid + 64] = b"\xff" * 64
    path.write_bytes(bytes(data))
    log = read_log(path)  # must not raise
    assert log.skipped
    assert log.message_count > 0


def test_iter_messages_topics(episode: tuple[Path, list[PrivilegedState]]) -> None:
    path, states = episode
    msgs = list(iter_messages(path, topics=["/reward", "/result"]))
    assert {m.topic for m in msgs} == {"/reward", "/result"}
    assert len(msgs) == len(states) + 1
    assert all(isinstance(m.time_s, float) for m in msgs)


def test_non_mcap_file_raises_clear_error(tmp_path: Path) -> None:
    bad = tmp_path / "notes.mcap"
    bad.write_text("hello, this is not an MCAP file\n")
    with pytest.raises(LogReadError, match="notes.mcap") as info:
        read_log(bad)
    assert info.value.path == bad
    assert "not an MCAP file" in info.value.reason
    with pytest.raises(LogReadError, match="notes.mcap"):
        list(iter_messages(bad))

    tiny = tmp_path / "tiny.mcap"
    tiny.write_bytes(b"\x89MC")
    with pytest.raises(LogReadError, match="tiny.mcap"):
        read_log(tiny)
    with pytest.raises(LogReadError, match="missing.mcap"):
        read_log(tmp_path / "missing.mcap")


def test_sigkill_mid_write_keeps_earlier_chunks(tmp_path: Path) -> None:
    path = tmp_path / "killed.mcap"
    n_steps = 400
    code = textwrap.dedent(
        f"""
        import os, sys
        from pathlib import Path
        sys.path.insert(0, {str(Path(__file__).parent)!r})
        from test_episode_log import make_state
        from defix_sumo.record import EpisodeRecorder
        rec = EpisodeRecorder(Path({str(path)!r}), chunk_size=16 * 1024)
        rec.route_info({{"route_id": "r1", "route_set": "s", "agent": "a", "seed": 1,
                        "net_file": "n", "route_file": "r"}})
        for i in range({n_steps}):
            rec.step(make_state(i, n_actors=20), None, {{"r": 1.0}}, None)
        os.kill(os.getpid(), 9)
        """
    )
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, timeout=120)
    assert proc.returncode == -signal.SIGKILL, proc.stderr.decode()
    assert path.stat().st_size > 0

    log = read_log(path)
    assert not log.complete
    assert log.skipped
    assert log.result is None
    assert log.route_info is not None and log.route_info["route_id"] == "r1"
    steps = [m["step"] for _, m in log.topic("/ego")]
    assert steps == list(range(len(steps)))  # earlier chunks intact, in order
    # at most about one 16 kB chunk (~2 steps of 20 actors) is lost
    assert len(steps) >= n_steps - 5


@pytest.mark.skipif(os.environ.get("CI") == "true", reason="timing is noisy on shared runners")
def test_step_is_cheap(tmp_path: Path) -> None:
    import time

    states = [make_state(i, n_actors=50) for i in range(300)]
    with EpisodeRecorder(tmp_path / "t.mcap") as rec:
        t0 = time.process_time()
        for st in states:
            rec.step(st, {"steer": 0.0, "throttle": 0.5, "brake": 0.0}, {"a": 1.0}, None)
        per_step = (time.process_time() - t0) / len(states)
    assert per_step < 2e-3  # generous bound; ~0.3 ms measured on an idle core
