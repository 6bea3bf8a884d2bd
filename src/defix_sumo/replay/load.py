"""Read an episode log for replay, and summarise it.

Everything here works from the MCAP log alone (see :mod:`defix_sumo.record.writer` for its
channels), so a log copied from a cluster can be inspected on a laptop:

* :func:`load_replay` decodes a log into a :class:`Replay`: the ``/ego`` samples with every field
  checked, the ``/actors`` scenes, the ``/policy`` messages and the infractions, sorted by time
  and looked up by time.
* :func:`summarize` / :func:`format_summary`: route, agent, duration, distance, scores, the
  infractions with their times, and which policy was in control when (:func:`policy_segments`).

The two consumers of a :class:`Replay` are modules of their own, one job each:
:mod:`~defix_sumo.replay.render` (the bird's-eye video) and
:mod:`~defix_sumo.replay.export` (a moment as a scenario file). What both need from a
log (the tolerant field readers ``_num`` / ``_dict`` / ``_str``, ``_resolve_file`` for the files
the log names, the cached ``_network``) is defined here, once, next to the reading it belongs to.

Damaged logs (a killed run, a truncated copy) are read as far as they go; the summary says what
was skipped.
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from defix_sumo.errors import UserError
from defix_sumo.record.reader import EpisodeLog, read_log, recorded_path
from defix_sumo.sim.state import ActorState

if TYPE_CHECKING:
    from defix_sumo.sim.network import NetworkMap

logger = logging.getLogger(__name__)

_MAX_JUMP_M = 50.0
"""A jump between consecutive ego samples larger than this is not counted as driven distance."""


class ReplayError(UserError, ValueError):
    """A replay request cannot be served (nothing in the asked range, missing network, ...)."""


# ---------------------------------------------------------------------------------- log parsing


def _num(value: Any, default: float = math.nan) -> float:
    """``value`` as a finite float, else ``default`` (corrupt or missing fields)."""
    if isinstance(value, bool):
        return float(value)
    if isinstance(value, (int, float)):
        f = float(value)
        return f if math.isfinite(f) else default
    return default


def _dict(value: Any) -> dict[str, Any]:
    return value if isinstance(value, dict) else {}


def _str(value: Any, default: str = "") -> str:
    return value if isinstance(value, str) else default


@dataclass(frozen=True, slots=True)
class EgoSample:
    """One ``/ego`` message, with every field checked."""

    time_s: float
    step: int
    x: float
    y: float
    yaw: float
    speed: float
    length: float
    width: float
    lane_id: str
    edge_id: str
    progress_m: float
    route_length_m: float
    steer: float
    throttle: float
    brake: float
    next_tls: dict[str, Any] | None


def _ego_sample(t: float, m: dict[str, Any]) -> EgoSample | None:
    pose = _dict(m.get("pose"))
    x, y = _num(pose.get("x")), _num(pose.get("y"))
    if math.isnan(x) or math.isnan(y):
        return None
    lane = _dict(m.get("lane"))
    route = _dict(m.get("route"))
    controls = _dict(m.get("controls"))
    tls = m.get("next_tls")
    step = m.get("step")
    return EgoSample(
        time_s=_num(m.get("time_s"), t),
        step=step if isinstance(step, int) and not isinstance(step, bool) else -1,
        x=x,
        y=y,
        yaw=_num(pose.get("yaw"), 0.0),
        speed=_num(m.get("speed"), 0.0),
        length=_num(m.get("length"), 4.6),
        width=_num(m.get("width"), 1.9),
        lane_id=_str(lane.get("lane_id")),
        edge_id=_str(lane.get("edge_id")),
        progress_m=_num(route.get("progress_m"), 0.0),
        route_length_m=_num(route.get("length_m"), 0.0),
        steer=_num(controls.get("steer"), 0.0),
        throttle=_num(controls.get("throttle"), 0.0),
        brake=_num(controls.get("brake"), 0.0),
        next_tls=tls if isinstance(tls, dict) else None,
    )


def _actor_from_entity(entity: Any) -> ActorState | None:
    """Turn an ``/actors`` ``SceneEntity`` (one cube) back into an ActorState (speed unknown)."""
    if not isinstance(entity, dict):
        return None
    cubes = entity.get("cubes")
    if not isinstance(cubes, list) or not cubes or not isinstance(cubes[0], dict):
        return None
    cube = cubes[0]
    pose = _dict(cube.get("pose"))
    pos, ori, size = (
        _dict(pose.get("position")),
        _dict(pose.get("orientation")),
        _dict(cube.get("size")),
    )
    x, y = _num(pos.get("x")), _num(pos.get("y"))
    if math.isnan(x) or math.isnan(y):
        return None
    meta: dict[str, str] = {}
    if isinstance(entity.get("metadata"), list):
        for kv in entity["metadata"]:
            if isinstance(kv, dict) and isinstance(kv.get("key"), str):
                meta[kv["key"]] = _str(kv.get("value"))
    yaw = 2.0 * math.atan2(_num(ori.get("z"), 0.0), _num(ori.get("w"), 1.0))
    return ActorState(
        actor_id=_str(entity.get("id"), "?"),
        kind=meta.get("kind", "vehicle"),
        x=x,
        y=y,
        yaw=yaw,
        speed=math.nan,
        length=max(_num(size.get("x"), 1.0), 0.1),
        width=max(_num(size.get("y"), 1.0), 0.1),
        role=meta.get("role", "background"),
    )


@dataclass(slots=True)
class Replay:
    """A log decoded for replay: checked ego samples, actor scenes, policy and infractions."""

    log: EpisodeLog
    ego: list[EgoSample] = field(default_factory=list)
    scenes: list[tuple[float, list[ActorState]]] = field(default_factory=list)
    """``(time_s, actors without the ego)`` per ``/actors`` message."""
    policy: list[tuple[float, dict[str, Any]]] = field(default_factory=list)
    infractions: list[dict[str, Any]] = field(default_factory=list)
    malformed: dict[str, int] = field(default_factory=dict)
    """Topic → messages dropped because a required field was missing or not a number."""
    _ego_t: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)
    _policy_t: np.ndarray = field(default_factory=lambda: np.zeros(0), repr=False)

    def index(self) -> None:
        """Sort the samples by time and (re)build the time lookups (after editing the lists)."""
        self.ego.sort(key=lambda e: e.time_s)
        self.scenes.sort(key=lambda sc: sc[0])
        self.policy.sort(key=lambda p: p[0])
        self._ego_t = np.fromiter((e.time_s for e in self.ego), np.float64, len(self.ego))
        self._policy_t = np.fromiter((p[0] for p in self.policy), np.float64, len(self.policy))

    @property
    def route_info(self) -> dict[str, Any]:
        """``/route_info`` (empty when it was not recorded or not readable)."""
        return self.log.route_info if isinstance(self.log.route_info, dict) else {}

    def ego_at(self, t: float) -> EgoSample | None:
        """Return the last ego sample at or before ``t`` (the first one if ``t`` precedes all)."""
        if not self.ego:
            return None
        if len(self._ego_t) != len(self.ego):
            self.index()
        i = int(np.searchsorted(self._ego_t, t + 1e-6, side="right")) - 1
        return self.ego[max(i, 0)]

    def policy_at(self, t: float) -> dict[str, Any] | None:
        """Return the last ``/policy`` message at or before ``t``."""
        if not self.policy:
            return None
        if len(self._policy_t) != len(self.policy):
            self.index()
        i = int(np.searchsorted(self._policy_t, t + 1e-6, side="right")) - 1
        return self.policy[i][1] if i >= 0 else None


def load_replay(log_or_path: EpisodeLog | Path | str) -> Replay:
    """Read (if needed) and decode a log; malformed messages are counted, not raised.

    Raises:
        LogReadError: The file is missing or not an MCAP file.
    """
    log = log_or_path if isinstance(log_or_path, EpisodeLog) else read_log(log_or_path)
    rep = Replay(log=log)
    bad: dict[str, int] = {}
    for t, m in log.topic("/ego"):
        s = _ego_sample(t, m) if isinstance(m, dict) else None
        if s is None:
            bad["/ego"] = bad.get("/ego", 0) + 1
        else:
            rep.ego.append(s)
    for t, m in log.topic("/actors"):
        ents = m.get("entities") if isinstance(m, dict) else None
        if not isinstance(ents, list):
            bad["/actors"] = bad.get("/actors", 0) + 1
            continue
        actors = [a for a in map(_actor_from_entity, ents) if a is not None and a.actor_id != "ego"]
        rep.scenes.append((t, actors))
    for t, m in log.topic("/policy"):
        if isinstance(m, dict):
            rep.policy.append((t, m))
        else:
            bad["/policy"] = bad.get("/policy", 0) + 1
    rep.index()
    infs = [i for i in log.infractions if isinstance(i, dict)]
    if (
        not infs
        and isinstance(log.result, dict)
        and isinstance(log.result.get("infractions"), list)
    ):
        infs = [i for i in log.result["infractions"] if isinstance(i, dict)]
    for inf in infs:
        rep.infractions.append(
            {
                "type": _str(inf.get("type"), "?"),
                "time_s": _num(inf.get("time_s"), 0.0),
                "x": _num(inf.get("x")),
                "y": _num(inf.get("y")),
                "other": _str(inf.get("other")),
            }
        )
    rep.infractions.sort(key=lambda i: i["time_s"])
    rep.malformed = bad
    return rep


# ---------------------------------------------------------------------------------- summary


def _brake_value(p: dict[str, Any]) -> float:
    b = p.get("brake")
    if isinstance(b, bool):
        return 1.0 if b else 0.0
    return 1.0 if _num(b, 0.0) > 0.5 else 0.0


def policy_segments(rep: Replay) -> list[dict[str, Any]]:
    """Consecutive runs of the same active policy: name, start/end time, steps, braking share."""
    segs: list[dict[str, Any]] = []
    for t, p in rep.policy:
        name = _str(p.get("name"), "?") or "?"
        if segs and segs[-1]["name"] == name:
            seg = segs[-1]
            seg["end_s"] = t
            seg["steps"] += 1
            seg["_brakes"] += _brake_value(p)
        else:
            segs.append(
                {"name": name, "start_s": t, "end_s": t, "steps": 1, "_brakes": _brake_value(p)}
            )
    for seg in segs:
        seg["brake_share"] = seg.pop("_brakes") / seg["steps"]
    return segs


def summarize(log_or_path: EpisodeLog | Replay | Path | str) -> dict[str, Any]:
    """Everything the ``replay`` summary prints, as a JSON-friendly dict."""
    rep = log_or_path if isinstance(log_or_path, Replay) else load_replay(log_or_path)
    log = rep.log
    ri = rep.route_info
    result = log.result if isinstance(log.result, dict) else None
    ego = rep.ego
    driven = 0.0
    for a, b in zip(ego, ego[1:], strict=False):
        d = math.hypot(b.x - a.x, b.y - a.y)
        if d <= _MAX_JUMP_M:
            driven += d
    route_len = _num(ri.get("length_m"), ego[-1].route_length_m if ego else 0.0)
    progress = max((e.progress_m for e in ego), default=0.0)
    times = [t for v in log.channels.values() for t, _ in v]
    out: dict[str, Any] = {
        "log": str(log.path),
        "complete": log.complete,
        "messages": {k: len(v) for k, v in sorted(log.channels.items())},
        "route": {
            "route_id": _str(ri.get("route_id"), "?"),
            "route_set": _str(ri.get("route_set")),
            "route_file": _str(ri.get("route_file")),
            "net_file": _str(ri.get("net_file")),
            "seed": ri.get("seed") if isinstance(ri.get("seed"), int) else None,
            "length_m": route_len,
        },
        "agent": _str(ri.get("agent"), "?"),
        "duration": {
            "start_s": ego[0].time_s if ego else (min(times) if times else 0.0),
            "end_s": ego[-1].time_s if ego else (max(times) if times else 0.0),
            "steps": len(ego),
        },
        "distance": {
            "driven_m": driven,
            "progress_m": progress,
            "route_length_m": route_len,
            "fraction": progress / route_len if route_len > 0 else 0.0,
            "max_speed_mps": max((e.speed for e in ego), default=0.0),
        },
        "scores": None
        if result is None
        else {
            "rc": _num(result.get("rc")),
            "is": _num(result.get("is")),
            "ds": _num(result.get("ds")),
            "termination": _str(result.get("termination"), "?"),
            "failed": _str(result.get("failed")),
        },
        "infractions": rep.infractions,
        "policy": policy_segments(rep),
        "skipped": list(log.skipped)
        + [f"{n} malformed {topic} messages ignored" for topic, n in sorted(rep.malformed.items())],
    }
    out["duration"]["sim_s"] = out["duration"]["end_s"] - out["duration"]["start_s"]
    return out


def _fmt_num(v: Any, spec: str) -> str:
    f = _num(v)
    return "?" if math.isnan(f) else format(f, spec)


def format_summary(summary: dict[str, Any], max_segments: int = 40) -> str:
    """Format the summary as the text ``python -m defix_sumo replay LOG`` prints."""
    r, d, dist = summary["route"], summary["duration"], summary["distance"]
    n_msgs = sum(summary["messages"].values())
    lines = [
        f"log          {summary['log']}  ({'complete' if summary['complete'] else 'INCOMPLETE'}, "
        f"{n_msgs} messages)",
        f"route        {r['route_id']}  (set {r['route_set'] or '?'}, seed {r['seed']})  "
        f"{r['route_file'] or '?'}",
        f"network      {r['net_file'] or '?'}",
        f"agent        {summary['agent']}",
        f"duration     {d['sim_s']:.2f} s simulated ({d['start_s']:.2f} -> {d['end_s']:.2f} s, "
        f"{d['steps']} steps)",
        f"distance     {dist['driven_m']:.1f} m driven; route progress {dist['progress_m']:.1f} / "
        f"{dist['route_length_m']:.1f} m ({100.0 * dist['fraction']:.1f} %); "
        f"max speed {dist['max_speed_mps']:.1f} m/s",
    ]
    sc = summary["scores"]
    if sc is None:
        lines.append("scores       not recorded (the run did not finish)")
    else:
        lines.append(
            f"scores       RC {_fmt_num(sc['rc'], '.2f')}  IS {_fmt_num(sc['is'], '.3f')}  "
            f"DS {_fmt_num(sc['ds'], '.2f')}   termination: {sc['termination']}"
        )
        if sc["failed"]:
            lines.append(f"FAILED       {sc['failed']}")
    infs = summary["infractions"]
    lines.append(f"infractions  {len(infs) or 'none'}")
    for k, inf in enumerate(infs):
        other = f"  with {inf['other']}" if inf["other"] else ""
        lines.append(
            f"  #{k:<3} t={inf['time_s']:8.2f} s  {inf['type']:<22}{other}  at "
            f"({_fmt_num(inf['x'], '.1f')}, {_fmt_num(inf['y'], '.1f')})"
        )
    segs = summary["policy"]
    if not segs:
        lines.append("policy       not recorded in this log")
    else:
        names = sorted({s["name"] for s in segs})
        lines.append(f"policy       {len(segs)} period(s) in control, policies: {', '.join(names)}")
        for s in segs[:max_segments]:
            lines.append(
                f"  {s['start_s']:8.2f} -> {s['end_s']:8.2f} s  {s['name']:<20} "
                f"{s['steps']:>6} steps, "
                f"braking {100.0 * s['brake_share']:.0f} %"
            )
        if len(segs) > max_segments:
            lines.append(f"  ... {len(segs) - max_segments} more periods (see --json)")
    if summary["skipped"]:
        lines.append("skipped      " + summary["skipped"][0])
        lines.extend(f"             {s}" for s in summary["skipped"][1:])
    else:
        lines.append("skipped      nothing (the file is intact)")
    return "\n".join(lines)


# ------------------------------------------------------------------------ files the log names

_NETWORKS: dict[str, Any] = {}


def _network(path: Path) -> NetworkMap:
    """The :class:`NetworkMap` of ``path``, parsed once per process.

    Rendering and scenario export both need the log's network; parsing it is the slow part of
    either, so repeated calls (a render then an export, or many logs on one town) share one.
    """
    from defix_sumo.sim.network import NetworkMap

    key = str(path.resolve())
    if key not in _NETWORKS:
        _NETWORKS[key] = NetworkMap(path)
    return _NETWORKS[key]


def _resolve_file(raw: str | Path | None) -> Path | None:
    """Find a file named in the log, as given or relative to the project root."""
    if not raw:
        return None
    p = Path(raw)
    if p.is_file():
        return p
    if not p.is_absolute():
        try:
            from defix_sumo.resources import project_root

            q = project_root() / p
            if q.is_file():
                return q
        except Exception:  # noqa: BLE001 - no project root: the path is simply not here
            pass
    return None


def attached_file(log_path: Path, prefix: str) -> Path | None:
    """An input the log carries as an attachment (``network/`` or ``route/``), unpacked once.

    Unpacked beside other unpacked attachments in the temporary folder, under the digest of its
    bytes, so every replay of every copy of the log shares one file. ``None``: not attached.
    """
    import gzip
    import hashlib
    import tempfile
    import zlib

    from defix_sumo.io_utils import atomic_write_bytes
    from defix_sumo.record.reader import read_attachments

    for name, data in sorted(read_attachments(log_path).items()):
        if not name.startswith(prefix + "/"):
            continue
        filename = Path(name).name
        if filename.endswith(".gz"):
            try:
                data, filename = gzip.decompress(data), filename[: -len(".gz")]
            except (OSError, EOFError, zlib.error):  # a damaged log's attachment: not usable
                continue
        digest = hashlib.sha256(data).hexdigest()[:16]
        out = Path(tempfile.gettempdir()) / "defix_sumo_attachments" / digest / filename
        if not out.is_file():
            atomic_write_bytes(out, data)
        return out
    return None


def input_file(rep: Replay, key: str, given: str | Path | None = None) -> Path | None:
    """The network (``key="net_file"``) or route file (``"route_file"``) a replay uses.

    ``given`` (an option) if any, else the path the log recorded when it is here, else the copy
    attached to the log.
    """
    if given is not None:
        return _resolve_file(given)
    found = _resolve_file(recorded_path(rep.route_info.get(key), rep.log.path))
    if found is None:
        found = attached_file(rep.log.path, "network" if key == "net_file" else "route")
    return found
