"""Truncated and corrupt MCAP logs: replay reads what is there and says what was skipped.

Every damaged file must give either a summary (exit 0, the damage listed under ``skipped``) or,
when not even the MCAP magic is there, ``error: cannot read episode log`` (exit 2); rendering and
scenario export give frames/a scenario or a ``ReplayError`` — never a traceback.
"""

# ruff: noqa: E501 - the tables of bad inputs read better one case per line

from __future__ import annotations

import json
import os
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from mcap.writer import Writer

from defix_sumo import cli
from defix_sumo.record import LogReadError, read_log
from defix_sumo.replay.export import export_scenario
from defix_sumo.replay.load import ReplayError, load_replay, summarize
from defix_sumo.replay.render import render

EXAMPLES = int(os.environ.get("DEFIX_FUZZ_EXAMPLES", "25"))


def replay_cli(path: Path, capsys: pytest.CaptureFixture[str], *extra: str) -> tuple[int, str, str]:
    rc = cli.main(["replay", str(path), *extra])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return rc, out, err


def exercise(path: Path, tmp: Path) -> dict:
    """Summary, a short render and an export of a (damaged) log; only our errors are allowed."""
    try:
        rep = load_replay(path)
    except LogReadError:
        return {"unreadable": True}
    summary = summarize(rep)
    json.dumps(summary)  # --json must work too
    try:
        render(rep, tmp / "frames", t_from=2.0, t_to=2.3)
    except ReplayError:
        pass
    if rep.ego:
        try:
            export_scenario(rep, tmp / "s.rou.xml", rep.ego[len(rep.ego) // 2].time_s)
        except ReplayError:
            pass
    return summary


@pytest.mark.parametrize(
    "cut",
    [0, 4, 8, 9, 100, 0.02, 0.1, 0.5, 0.9, 0.99, -200, -40, -1],
    ids=lambda c: f"keep{c}",
)
def test_truncated_log(
    cut: float, real_log_bytes: bytes, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    size = len(real_log_bytes)
    n = int(cut * size) if isinstance(cut, float) else (cut if cut >= 0 else size + cut)
    path = tmp_path / "cut.mcap"
    path.write_bytes(real_log_bytes[:n])
    rc, out, err = replay_cli(path, capsys)
    if n < 8:
        assert rc == 2 and "error: cannot read episode log" in err and "not an MCAP file" in err
        return
    assert rc == 0, err
    assert "skipped      nothing" not in out
    log = read_log(path)
    assert log.skipped and not log.complete
    assert any("footer" in s or "truncated" in s or "indexed read failed" in s for s in log.skipped)
    full = read_log_cached(real_log_bytes, tmp_path)
    assert log.message_count <= full.message_count
    if n > size // 2:
        assert log.message_count > full.message_count // 3  # what is there is read
    assert "INCOMPLETE" in out
    if log.result is None:
        assert "scores       not recorded" in out
    exercise(path, tmp_path)


_FULL: dict[int, object] = {}


def read_log_cached(data: bytes, tmp: Path):  # noqa: ANN201
    if id(data) not in _FULL:
        p = tmp / "full.mcap"
        p.write_bytes(data)
        _FULL[id(data)] = read_log(p)
    return _FULL[id(data)]


@pytest.mark.parametrize(
    ("name", "mutate"),
    [
        ("zeroed middle chunk", lambda b: b[: len(b) // 2] + bytes(4096) + b[len(b) // 2 + 4096 :]),
        ("flipped bytes in the middle", lambda b: b[: len(b) // 3] + bytes(x ^ 0xFF for x in b[len(b) // 3 : len(b) // 3 + 64]) + b[len(b) // 3 + 64 :]),
        ("garbage appended", lambda b: b + os.urandom(3000)),
        ("footer overwritten", lambda b: b[:-30] + bytes(30)),
        ("summary section wiped", lambda b: b[: len(b) - 6000] + os.urandom(6000)),
        ("magic then noise", lambda b: b[:8] + os.urandom(20000)),
        ("two logs concatenated", lambda b: b + b),
    ],
)  # fmt: skip
def test_corrupt_log(
    name: str, mutate, real_log_bytes: bytes, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:  # noqa: ANN001
    path = tmp_path / "bad.mcap"
    path.write_bytes(mutate(real_log_bytes))
    rc, out, err = replay_cli(path, capsys)
    assert rc == 0, err
    assert "log          " in out and "skipped" in out
    exercise(path, tmp_path)


@pytest.mark.parametrize(
    ("name", "data"),
    [
        ("empty file", b""),
        ("text file", b"route_id,rc\nshort_00,20\n"),
        ("a PNG", b"\x89PNG\r\n\x1a\n" + bytes(100)),
        ("random bytes", bytes(range(256)) * 10),
    ],
)
def test_not_an_mcap_file(
    name: str, data: bytes, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = tmp_path / "x.mcap"
    path.write_bytes(data)
    rc, _, err = replay_cli(path, capsys)
    assert rc == 2 and "error: cannot read episode log" in err


def test_missing_file_and_directory(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    rc, _, err = replay_cli(tmp_path / "nope.mcap", capsys)
    assert rc == 2 and "cannot open" in err
    rc, _, err = replay_cli(tmp_path, capsys)
    assert rc == 2 and "error:" in err


@settings(max_examples=EXAMPLES, deadline=None, database=None, derandomize="DEFIX_FUZZ_EXAMPLES" not in os.environ,
          suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])  # fmt: skip
@given(
    keep=st.floats(0.0, 1.0),
    hits=st.lists(st.tuples(st.floats(0.0, 1.0), st.binary(min_size=1, max_size=16)), max_size=4),
)
def test_fuzz_damaged_logs(
    keep: float, hits: list[tuple[float, bytes]], real_log_bytes: bytes, tmp_path: Path
) -> None:
    data = bytearray(real_log_bytes[: max(8, int(keep * len(real_log_bytes)))])
    for where, junk in hits:
        i = int(where * (len(data) - 1))
        data[i : i + len(junk)] = junk
    path = tmp_path / "fuzz.mcap"
    path.write_bytes(bytes(data))
    exercise(path, tmp_path)


# ------------------------------------------------------------------------------ well-formed MCAP, odd content


def _raw_log(path: Path, messages: list[tuple[str, bytes]]) -> Path:
    """An MCAP file with arbitrary payloads on our topics (what a buggy writer could leave)."""
    with path.open("wb") as f:
        w = Writer(f)
        w.start()
        sid = w.register_schema("x", "jsonschema", b"{}")
        chans: dict[str, int] = {}
        for k, (topic, payload) in enumerate(messages):
            if topic not in chans:
                chans[topic] = w.register_channel(topic, "json", sid)
            w.add_message(chans[topic], (k + 1) * 50_000_000, payload, (k + 1) * 50_000_000)
        w.finish()
    return path


WEIRD = [
    ("/route_info", b"[1, 2, 3]"),
    ("/route_info", b'{"route_id": 7, "waypoints": "none", "ego_edges": [1, null], "net_file": 3}'),
    ("/ego", b'{"pose": "here"}'),
    ("/ego", b'{"pose": {"x": NaN, "y": 1}}'),
    (
        "/ego",
        b'{"time_s": 0.1, "pose": {"x": 1e308, "y": -1e308, "yaw": "n"}, "speed": null, "lane": 5}',
    ),
    (
        "/ego",
        b'{"time_s": 0.15, "step": true, "pose": {"x": 10, "y": 0, "yaw": 0}, "next_tls": {"state": 1}}',
    ),
    ("/ego", b"null"),
    (
        "/actors",
        b'{"entities": [null, 1, {"cubes": "x"}, {"id": 3, "cubes": [{"pose": {"position": {"x": "a"}}}]}]}',
    ),
    (
        "/actors",
        b'{"entities": [{"id": "a", "cubes": [{"size": {"x": -5, "y": Infinity}, "pose": {"position": {"x": 12, "y": 1}}}]}]}',
    ),
    ("/actors", b'"nothing"'),
    ("/policy", b'{"name": null, "brake": "yes", "lane_shift": "left"}'),
    ("/policy", b"[]"),
    ("/camera/bev", b'{"data": "not base64!!", "format": "png"}'),
    ("/camera/bev", b'{"data": "aGVsbG8=", "format": "png"}'),
    ("/infractions", b'{"type": 5, "time_s": "soon", "x": null}'),
    ("/infractions", b'"boom"'),
    ("/result", b'{"rc": "high", "is": null, "termination": 3, "failed": ["x"]}'),
    ("/log", b"{not json"),
    ("/unknown", b"{}"),
]


def test_wellformed_mcap_with_odd_content(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    path = _raw_log(tmp_path / "odd.mcap", WEIRD)
    rc, out, err = replay_cli(path, capsys)
    assert rc == 0, err
    assert "malformed /ego messages ignored" in out
    assert "undecodable message on /log" in out
    rc, out, err = replay_cli(path, capsys, "--json")
    assert rc == 0 and json.loads(out)["route"]["route_id"] == "?"
    exercise(path, tmp_path)
    rc, _, err = replay_cli(path, capsys, "--render", str(tmp_path / "o.mp4"))
    assert rc in (0, 2), err
    rc, _, err = replay_cli(path, capsys, "--scenario", str(tmp_path / "o.rou.xml"), "--at", "0.15")
    assert rc == 2 and "error:" in err


def test_log_without_route_info_still_summarises(
    real_log: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    log = read_log(real_log)
    msgs = [(t, json.dumps(m).encode()) for t, m in log.topic("/ego")[:50]]
    path = _raw_log(tmp_path / "ego_only.mcap", [("/ego", m) for _, m in msgs])
    rc, out, err = replay_cli(path, capsys)
    assert rc == 0, err
    assert "route        ?" in out and "50 steps" in out and "scores       not recorded" in out
    assert "policy       not recorded in this log" in out
