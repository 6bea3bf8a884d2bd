"""Write one evaluated route to an MCAP file that Foxglove opens and mini-scenarios are seeded from.

Design choices, all for the same two goals (a file that survives a crash, and a recorder cheap
enough to run at every 20 Hz step):

* JSON message encoding with ``jsonschema`` schemas: Foxglove renders the well-known
  ``foxglove.*`` names directly and everything else stays human-readable.
* Small chunks written through an unbuffered sink: the MCAP writer only emits bytes at chunk
  boundaries, so a SIGKILL loses at most the chunk in progress, never the ones before it.
* ``__exit__`` always calls :meth:`EpisodeRecorder.finish`, so an exception or KeyboardInterrupt
  still leaves an indexed, complete file.
* The per-actor ``SceneUpdate`` JSON is produced with a pre-built ``%`` template rather than dicts
  plus ``json.dumps``; that is what keeps a 50-actor step well under a millisecond.
"""

# ruff: noqa: UP031 - ``%`` templates are deliberate: they are the cheapest way to emit the
# per-step JSON (and ``{}`` format strings would need every JSON brace doubled).

from __future__ import annotations

import base64
import dataclasses
import functools
import json
import logging
import math
import os
from pathlib import Path
from types import TracebackType
from typing import IO, TYPE_CHECKING, Any, cast

from mcap.writer import CompressionType, Writer

from defix_sumo.record.schemas import schema_bytes
from defix_sumo.sim.state import ActorState, EgoState, Infraction, PrivilegedState

if TYPE_CHECKING:
    from defix_sumo.sim.network import NetworkMap

logger = logging.getLogger(__name__)

WORLD_FRAME = "world"
EGO_FRAME = "ego"

LOG_LEVELS = {"UNKNOWN": 0, "DEBUG": 1, "INFO": 2, "WARNING": 3, "WARN": 3, "ERROR": 4}
LOG_LEVELS |= {"FATAL": 5, "CRITICAL": 5}
"""Names accepted by :meth:`EpisodeRecorder.log`, mapped to ``foxglove.LogLevel``."""

KIND_COLORS = {
    "ego": (0.1, 0.8, 0.2, 1.0),
    "vehicle": (0.2, 0.45, 0.95, 0.9),
    "pedestrian": (1.0, 0.55, 0.0, 0.9),
    "static": (0.55, 0.55, 0.55, 0.9),
}
"""RGBA per actor kind in the ``/actors`` scene; unknown kinds are magenta."""
_UNKNOWN_COLOR = (0.9, 0.1, 0.9, 0.9)

KIND_HEIGHTS = {"ego": 1.5, "vehicle": 1.5, "pedestrian": 1.8, "static": 1.0}
"""Cube height [m] per kind (SUMO has no heights; this is only for the 3-D view)."""

TOPICS: dict[str, str] = {
    "/route_info": "defix.RouteInfo",
    "/map": "foxglove.SceneUpdate",
    "/ego": "defix.EgoState",
    "/reward": "defix.Reward",
    "/policy": "defix.Policy",
    "/tf": "foxglove.FrameTransform",
    "/actors": "foxglove.SceneUpdate",
    "/camera/bev": "foxglove.CompressedImage",
    "/infractions": "defix.Infraction",
    "/log": "foxglove.Log",
    "/result": "defix.RouteResult",
    "/surroundings": "defix.Surroundings",
}
"""Every channel the recorder writes, with its schema name."""

_ENTITY_HEAD_TEMPLATE = (
    '{"frame_id":"' + WORLD_FRAME + '","id":%s,"lifetime":{"sec":0,"nsec":0},'
    '"frame_locked":false,"metadata":[{"key":"kind","value":%s},{"key":"role","value":%s}],'
    '"arrows":[],"spheres":[],"cylinders":[],"lines":[],"triangles":[],"texts":[],"models":[],'
    '"cubes":[{"color":%s,"size":{"x":%.3f,"y":%.3f,"z":%.3f},"pose":{"position":{"z":%.3f,"x":'
)
"""Constant part of an actor's ``SceneEntity`` (JSON key order is free, so it goes first)."""
_ENTITY_TAIL_TEMPLATE = (
    '%.3f,"y":%.3f},"orientation":{"x":0,"y":0,"z":%.6f,"w":%.6f}}}],"timestamp":%s}'
)
"""Per-step part: position, orientation about z, timestamp."""
_DELETION_TEMPLATE = '{"timestamp":%s,"type":0,"id":%s}'


def time_to_ns(time_s: float) -> int:
    """SUMO time [s] → MCAP log time [ns]; negative or non-finite times clamp to 0."""
    if not math.isfinite(time_s) or time_s <= 0.0:
        return 0
    return int(round(time_s * 1e9))


def _stamp_json(ns: int) -> str:
    return '{"sec":%d,"nsec":%d}' % divmod(ns, 1_000_000_000)


def _stamp(ns: int) -> dict[str, int]:
    sec, nsec = divmod(ns, 1_000_000_000)
    return {"sec": sec, "nsec": nsec}


def _color_json(rgba: tuple[float, float, float, float]) -> str:
    return '{"r":%g,"g":%g,"b":%g,"a":%g}' % rgba


_KIND_COLOR_JSON = {k: _color_json(v) for k, v in KIND_COLORS.items()}
_UNKNOWN_COLOR_JSON = _color_json(_UNKNOWN_COLOR)


def to_jsonable(obj: Any) -> Any:
    """Make ``obj`` JSON-serialisable: dataclasses → dicts, tuples/sets → lists, NaN → None.

    Used for the rarely written, free-form messages (infraction details, route info, result),
    where correctness matters more than speed: Foxglove rejects ``NaN`` literals, and callers
    naturally pass ``ActorState`` objects or numpy scalars.
    """
    if obj is None or isinstance(obj, (bool, int, str)):
        return obj
    if isinstance(obj, float):
        return obj if math.isfinite(obj) else None
    if isinstance(obj, dict):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple, set, frozenset)):
        return [to_jsonable(v) for v in obj]
    if dataclasses.is_dataclass(obj) and not isinstance(obj, type):
        return {f.name: to_jsonable(getattr(obj, f.name)) for f in dataclasses.fields(obj)}
    if isinstance(obj, Path):
        return str(obj)
    if hasattr(obj, "tolist"):  # numpy arrays and scalars, torch tensors
        return to_jsonable(obj.tolist())
    if isinstance(obj, bytes):
        return base64.b64encode(obj).decode("ascii")
    return str(obj)


class _DirectSink:
    """File sink without a user-space buffer, so each chunk reaches the OS as it is written.

    ``mcap.writer.Writer`` wraps raw files in a ``BufferedWriter``; passing this (not a
    ``RawIOBase``) avoids that, and the writer only writes at chunk boundaries anyway, so the
    syscall count stays a handful per chunk.
    """

    def __init__(self, path: Path) -> None:
        self._fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
        self._pos = 0

    def write(self, data: bytes | bytearray | memoryview) -> int:
        view = memoryview(data)
        while view:
            n = os.write(self._fd, view)
            view = view[n:]
            self._pos += n
        return len(data)

    def tell(self) -> int:
        return self._pos

    def flush(self) -> None:
        """Nothing is buffered here."""

    def close(self) -> None:
        if self._fd >= 0:
            os.close(self._fd)
            self._fd = -1


class EpisodeRecorder:
    """Context manager that records one route to ``path`` as MCAP (JSON messages).

    Example::

        with EpisodeRecorder(out / "route.mcap") as rec:
            rec.route_info({...})
            for state in run():
                rec.step(state, control, reward_terms, policy)
            rec.result({"rc": 80.0, "is": 0.6, "ds": 48.0, "termination": "route_completed"})

    Args:
        path: Output file; parent directories are created.
        chunk_size: Uncompressed bytes per chunk. Small chunks bound what a SIGKILL loses.
        every_n_steps: Write ``/actors`` and ``/tf`` only every n-th :meth:`step` (the heavy
            channels); ``/ego``, ``/reward`` and ``/policy`` are written every step.
        compression: MCAP chunk compression. LZ4 by default: it costs ~10 us less per 50-actor
            step than zstd for ~1.5x the size (about 2.5 vs 1.6 kB per step); Foxglove reads
            both.
    """

    def __init__(
        self,
        path: Path,
        *,
        chunk_size: int = 64 * 1024,
        every_n_steps: int = 1,
        compression: CompressionType = CompressionType.LZ4,
    ) -> None:
        if every_n_steps < 1:
            raise ValueError(f"every_n_steps must be >= 1, got {every_n_steps}")
        self.path = Path(path)
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._sink = _DirectSink(self.path)
        self._writer = Writer(
            cast("IO[bytes]", self._sink), chunk_size=chunk_size, compression=compression
        )
        self._writer.start(profile="", library="defix_sumo")
        self._every_n = every_n_steps
        self._schemas: dict[str, int] = {}
        self._channels: dict[str, int] = {}
        self._jstr_cache: dict[str, str] = {}
        self._heads: dict[tuple[str, str, str, float, float], str] = {}
        self._shown_ids: set[str] = set()
        self._n_steps = 0
        self._now_s = 0.0
        self._now_ns = 0
        self._last_state: PrivilegedState | None = None
        self._route_info: dict[str, Any] = {}
        self._finished = False
        self.message_count = 0
        # every log declares every channel, used or not: a reader can tell "no infraction" (a
        # declared, empty /infractions) from "not recorded" (no such channel)
        for topic in TOPICS:
            self._channel(topic)

    # ------------------------------------------------------------------ lifecycle

    def __enter__(self) -> EpisodeRecorder:
        return self

    def __exit__(
        self,
        exc_type: type[BaseException] | None,
        exc: BaseException | None,
        tb: TracebackType | None,
    ) -> None:
        if exc is not None:
            logger.warning("recording %s ended by %s; finishing the file", self.path, exc_type)
            try:
                self.log(self._now_s, "ERROR", f"run aborted: {type(exc).__name__}: {exc}")
            except Exception:  # noqa: BLE001 - never mask the original exception
                logger.exception("could not log the abort to %s", self.path)
            try:
                self.finish()
            except Exception:  # noqa: BLE001 - never mask the original exception
                logger.exception("could not finish %s", self.path)
        else:
            self.finish()

    def finish(self) -> None:
        """Write the open chunk, the summary and the footer, and close the file (idempotent)."""
        if self._finished:
            return
        self._finished = True
        try:
            self._writer.finish()
        finally:
            self._sink.close()
        logger.debug("finished %s (%d messages)", self.path, self.message_count)

    @property
    def finished(self) -> bool:
        """Whether :meth:`finish` has run (no more messages can be written)."""
        return self._finished

    # ------------------------------------------------------------------ plumbing

    def _channel(self, topic: str) -> int:
        """The channel id of ``topic``, registering it and its schema the first time."""
        cid = self._channels.get(topic)
        if cid is None:
            name = TOPICS[topic]
            sid = self._schemas.get(name)
            if sid is None:
                sid = self._writer.register_schema(name, "jsonschema", schema_bytes(name))
                self._schemas[name] = sid
            cid = self._writer.register_channel(topic, "json", sid)
            self._channels[topic] = cid
        return cid

    def _write(self, topic: str, ns: int, payload: str | bytes) -> None:
        if self._finished:
            raise RuntimeError(f"{self.path} is already finished; cannot write {topic}")
        data = payload.encode() if isinstance(payload, str) else payload
        self._writer.add_message(self._channel(topic), ns, data, ns)
        self.message_count += 1

    def _write_obj(self, topic: str, ns: int, obj: Any) -> None:
        """Write a free-form (rare) message, sanitised so NaN or dataclasses cannot break it."""
        self._write(topic, ns, json.dumps(to_jsonable(obj), separators=(",", ":")))

    def _jstr(self, s: str) -> str:
        """JSON-quote ``s``, cached: actor ids, kinds and roles repeat every step."""
        q = self._jstr_cache.get(s)
        if q is None:
            q = json.dumps(s)
            if len(self._jstr_cache) < 100_000:
                self._jstr_cache[s] = q
        return q

    # ------------------------------------------------------------------ channels

    def route_info(self, info: dict[str, Any], network: NetworkMap | None = None) -> None:
        """Write ``/route_info`` (defix.RouteInfo) once, and keep it for infraction details.

        Args:
            info: route_id, route_set, agent, seed, net_file, route_file, waypoints ([x, y]
                pairs), length_m, plus anything else worth keeping.
            network: the drive's network; with it ``/map`` draws the road around the route.
        """
        self._route_info = dict(info)
        recorded = {
            **info,
            **{
                key: os.path.relpath(str(info[key]), self.path.parent)
                for key in ("net_file", "route_file")
                if info.get(key)
            },
        }
        self._write_obj("/route_info", self._now_ns, recorded)
        if network is not None:
            self._write("/map", self._now_ns, map_scene(network, info.get("waypoints") or []))
        self._attach_inputs(info)

    def _attach_inputs(self, info: dict[str, Any]) -> None:
        """The network and the route file as attachments, the run's identity as metadata.

        So a log copied to another machine replays, and can be re-exported, without the
        checkout that drove it (``replay`` falls back to the attached network).
        """
        from defix_sumo import __version__

        net_file, route_file = info.get("net_file"), info.get("route_file")
        if net_file and Path(str(net_file)).is_file():
            name = f"network/{Path(str(net_file)).name}.gz"
            data = _gzipped(str(net_file))
            self._writer.add_attachment(0, self._now_ns, name, "application/gzip", data)
        if route_file and Path(str(route_file)).is_file():
            name = f"route/{Path(str(route_file)).name}"
            data = Path(str(route_file)).read_bytes()
            self._writer.add_attachment(0, self._now_ns, name, "application/xml", data)
        meta: dict[str, str] = {
            "version": __version__,
            **{k: str(info[k]) for k in ("route_id", "route_set", "agent", "seed") if k in info},
        }
        self._writer.add_metadata("defix_sumo", meta)

    def step(
        self,
        state: PrivilegedState,
        control: dict[str, float] | None,
        reward_terms: dict[str, float],
        policy: dict[str, Any] | None,
    ) -> None:
        """Record one simulation step.

        Writes ``/ego`` and ``/reward`` always, ``/policy`` when given, and ``/tf`` and
        ``/actors`` every ``every_n_steps``-th call.

        Args:
            state: The step's privileged state.
            control: ``steer``/``throttle``/``brake`` commanded this step; ``None`` uses the
                values stored on ``state.ego``.
            reward_terms: Named reward terms; ``total`` is their sum unless a ``"total"`` key
                is given explicitly.
            policy: ``name``, ``brake``, ``lane_shift`` (+ extras) of the active policy.
        """
        ns = time_to_ns(state.time_s)
        self._now_s, self._now_ns = state.time_s, ns
        self._last_state = state
        ego = state.ego
        t = state.time_s
        if control is None:
            steer, throttle, brake = ego.steer, ego.throttle, ego.brake
        else:
            steer = float(control.get("steer", ego.steer))
            throttle = float(control.get("throttle", ego.throttle))
            brake = float(control.get("brake", ego.brake))
        length = state.route_length_m
        tls = state.next_tls
        ego_msg = {
            "time_s": t,
            "step": state.step,
            "pose": {"x": ego.x, "y": ego.y, "yaw": ego.yaw},
            "speed": ego.speed,
            "length": ego.length,
            "width": ego.width,
            "controls": {"steer": steer, "throttle": throttle, "brake": brake},
            "lane": {
                "lane_id": ego.lane_id,
                "edge_id": ego.edge_id,
                "lateral_offset_m": ego.lateral_offset_m,
            },
            "route": {
                "progress_m": state.route_progress_m,
                "length_m": length,
                "fraction": state.route_progress_m / length if length > 0 else 0.0,
                "distance_to_route_m": state.distance_to_route_m,
                "on_route_lanes": state.on_route_lanes,
            },
            "next_tls": None
            if tls is None
            else {
                "tls_id": tls.tls_id,
                "link_index": tls.link_index,
                "distance_m": tls.distance_m,
                "state": tls.state,
            },
            "num_actors": len(state.actors),
        }
        self._write("/ego", ns, _dumps_fast(ego_msg))

        terms = {k: float(v) for k, v in reward_terms.items()}
        total = terms.pop("total", None)
        if total is None:
            total = math.fsum(terms.values())
        self._write(
            "/reward",
            ns,
            _dumps_fast({"time_s": t, "step": state.step, "total": total, "terms": terms}),
        )

        if policy is not None:
            self._write("/policy", ns, _dumps_fast({"time_s": t, **policy}))

        if self._n_steps % self._every_n == 0:
            stamp = _stamp_json(ns)
            half_yaw = _fin(ego.yaw) / 2.0
            qz, qw = math.sin(half_yaw), math.cos(half_yaw)
            self._write(
                "/tf",
                ns,
                '{"timestamp":%s,"parent_frame_id":"%s","child_frame_id":"%s",'
                '"translation":{"x":%r,"y":%r,"z":0},"rotation":{"x":0,"y":0,"z":%r,"w":%r}}'
                % (stamp, WORLD_FRAME, EGO_FRAME, _fin(ego.x), _fin(ego.y), qz, qw),
            )
            self._write("/actors", ns, self._scene_json(stamp, ego, state.actors))
        self._n_steps += 1

    def _entity_head(self, actor_id: str, kind: str, role: str, length: float, width: float) -> str:
        """Return the cached constant JSON prefix of an actor's entity (rebuilt on size change)."""
        key = (actor_id, kind, role, length, width)
        head = self._heads.get(key)
        if head is None:
            if not math.isfinite(length + width):
                length, width = _fin(length), _fin(width)
            height = KIND_HEIGHTS.get(kind, 1.0)
            head = _ENTITY_HEAD_TEMPLATE % (
                json.dumps(actor_id),
                json.dumps(kind),
                json.dumps(role),
                _KIND_COLOR_JSON.get(kind, _UNKNOWN_COLOR_JSON),
                length,
                width,
                height,
                height * 0.5,
            )
            if len(self._heads) > 50_000:  # bound memory over very long runs
                self._heads.clear()
            self._heads[key] = head
        return head

    def _scene_json(self, stamp: str, ego: EgoState, actors: tuple[ActorState, ...]) -> str:
        """Build the ``foxglove.SceneUpdate`` text: one cube entity per actor plus the ego."""
        heads = self._heads
        tail = _ENTITY_TAIL_TEMPLATE
        sin, cos, isfinite = math.sin, math.cos, math.isfinite
        half = _fin(ego.yaw) * 0.5
        parts = [
            self._entity_head("ego", "ego", "ego", ego.length, ego.width)
            + tail % (_fin(ego.x), _fin(ego.y), sin(half), cos(half), stamp)
        ]
        append = parts.append
        for a in actors:
            head = heads.get((a.actor_id, a.kind, a.role, a.length, a.width))
            if head is None:
                head = self._entity_head(a.actor_id, a.kind, a.role, a.length, a.width)
            x, y, yaw = a.x, a.y, a.yaw
            if not isfinite(x + y + yaw):
                x, y, yaw = _fin(x), _fin(y), _fin(yaw)
            half = yaw * 0.5
            append(head + tail % (x, y, sin(half), cos(half), stamp))
        ids = {a.actor_id for a in actors}
        ids.add("ego")
        gone = self._shown_ids - ids
        self._shown_ids = ids
        if gone:
            deletions = ",".join(_DELETION_TEMPLATE % (stamp, self._jstr(g)) for g in sorted(gone))
        else:
            deletions = ""
        return '{"deletions":[%s],"entities":[%s]}' % (deletions, ",".join(parts))

    def surroundings(self, message: dict[str, Any]) -> None:
        """Write one ``/surroundings`` snapshot (defix.Surroundings; ``time_s`` stamps it)."""
        self._write_obj("/surroundings", time_to_ns(float(message["time_s"])), message)

    def camera(self, time_s: float, png_bytes: bytes) -> None:
        """Write one BEV frame to ``/camera/bev`` (foxglove.CompressedImage, PNG, base64)."""
        ns = time_to_ns(time_s)
        data = base64.b64encode(png_bytes).decode("ascii")
        self._write(
            "/camera/bev",
            ns,
            '{"timestamp":%s,"frame_id":"%s","format":"png","data":"%s"}'
            % (_stamp_json(ns), EGO_FRAME, data),
        )

    def infraction(self, inf: Infraction, extra: dict[str, Any] | None = None) -> None:
        """Write ``/infractions`` (defix.Infraction) and a WARNING line on ``/log``.

        ``details`` merges ``inf.details`` and ``extra``; the documented keys of
        :data:`defix_sumo.record.schemas.INFRACTION_SCHEMA` that neither gives (ego state,
        scenario actors, the other actor, route id/progress, seed, SUMO time) are filled from the
        last recorded step and the route info, so a mini-scenario can be rebuilt from the record
        alone.
        """
        details: dict[str, Any] = {**inf.details, **(extra or {})}
        st = self._last_state
        if st is not None:
            details.setdefault("sumo_time_s", st.time_s)
            details.setdefault("step", st.step)
            details.setdefault("ego", st.ego)
            details.setdefault(
                "actors",
                [a for a in st.actors if a.role != "background" or a.actor_id == inf.other],
            )
            other = next((a for a in st.actors if inf.other and a.actor_id == inf.other), None)
            details.setdefault("other_state", other)
            details.setdefault("route_progress_m", st.route_progress_m)
            details.setdefault("route_length_m", st.route_length_m)
        else:
            details.setdefault("sumo_time_s", inf.time_s)
        if "route_id" in self._route_info:
            details.setdefault("route_id", self._route_info["route_id"])
        if "seed" in self._route_info:
            details.setdefault("seed", self._route_info["seed"])
        ns = time_to_ns(inf.time_s)
        msg = {
            "type": inf.type,
            "time_s": inf.time_s,
            "x": inf.x,
            "y": inf.y,
            "other": inf.other,
            "details": details,
        }
        self._write_obj("/infractions", ns, msg)
        other_txt = f" with {inf.other}" if inf.other else ""
        self.log(
            inf.time_s,
            "WARNING",
            f"infraction {inf.type}{other_txt} at ({inf.x:.1f}, {inf.y:.1f}) t={inf.time_s:.2f}s",
            name="defix_sumo.infraction",
        )

    def log(self, time_s: float, level: str | int, text: str, *, name: str = "defix_sumo") -> None:
        """Write a ``/log`` line (foxglove.Log).

        Args:
            time_s: SUMO time [s].
            level: A name (``"INFO"``, ``"WARNING"``, ...), a ``foxglove.LogLevel`` (0-5) or a
                :mod:`logging` level (10-50).
            text: The message.
            name: Emitting component, shown in Foxglove's log panel.
        """
        ns = time_to_ns(time_s)
        msg = {
            "timestamp": _stamp(ns),
            "level": _log_level(level),
            "message": str(text),
            "name": name,
            "file": "",
            "line": 0,
        }
        self._write("/log", ns, json.dumps(msg, separators=(",", ":")))

    def result(self, result: dict[str, Any]) -> None:
        """Write the final ``/result`` (defix.RouteResult: rc, is, ds, termination, extras)."""
        missing = {"rc", "is", "ds", "termination"} - result.keys()
        if missing:
            logger.warning("route result for %s lacks %s", self.path, sorted(missing))
        msg = {"time_s": self._now_s, **result}
        self._write_obj("/result", time_to_ns(float(msg["time_s"])), msg)


def _log_level(level: str | int) -> int:
    if isinstance(level, str):
        return LOG_LEVELS.get(level.upper(), 0)
    lvl = int(level)
    if 0 <= lvl <= 5:
        return lvl
    # logging: DEBUG=10, INFO=20, WARNING=30, ERROR=40, CRITICAL=50
    return min(max(lvl // 10, 0), 5)


_encoder = json.JSONEncoder(separators=(",", ":"), allow_nan=True)


def _dumps_fast(obj: Any) -> str:
    """Encode a per-step message; non-finite floats (never expected) fall back to sanitising."""
    try:
        text = _encoder.encode(obj)
    except TypeError:  # e.g. numpy scalars from a caller
        return json.dumps(to_jsonable(obj), separators=(",", ":"))
    if "NaN" in text or "Infinity" in text:
        text = json.dumps(to_jsonable(obj), separators=(",", ":"))
    return text


def _fin(v: float) -> float:
    """``float(v)``, or 0 when non-finite (``%r`` would write an invalid ``nan`` literal)."""
    f = float(v)
    return f if math.isfinite(f) else 0.0


MAP_CORRIDOR_M = 60.0
"""Lanes and crossings with a point this close to the route go into ``/map`` [m]: the part of
the town the 3-D panel shows around the drive, a few kB instead of the whole network."""
MAP_COLORS = {
    "lane": (0.55, 0.55, 0.55, 1.0),
    "crossing": (0.95, 0.95, 0.95, 1.0),
    "route": (0.1, 0.8, 0.2, 1.0),
}


def map_scene(network: NetworkMap, waypoints: list[list[float]]) -> str:
    """``/map``: one static ``foxglove.SceneUpdate`` of the road around the route.

    The lanes near it, the crossings and the ego's route line, so Foxglove's 3-D panel draws
    the road under the cubes.
    """
    import numpy as np

    route = np.asarray(waypoints, dtype=float).reshape(-1, 2)
    lines = []
    for lane_id, kind in network.lane_ids_near(route, MAP_CORRIDOR_M):
        shape = network.lane_shape(lane_id)
        lines.append(_line(shape, MAP_COLORS[kind], 0.15 if kind == "lane" else 0.5))
    if len(route) >= 2:
        lines.append(_line(route, MAP_COLORS["route"], 0.4, z=0.05))
    entity = {
        "timestamp": _stamp(0),
        "frame_id": WORLD_FRAME,
        "id": "map",
        "lifetime": {"sec": 0, "nsec": 0},
        "frame_locked": True,
        "metadata": [{"key": "kind", "value": "map"}],
        "arrows": [],
        "cubes": [],
        "spheres": [],
        "cylinders": [],
        "lines": lines,
        "triangles": [],
        "texts": [],
        "models": [],
    }
    return json.dumps({"deletions": [], "entities": [entity]}, separators=(",", ":"))


def _line(points: Any, rgba: tuple[float, float, float, float], thickness: float, z: float = 0.0):
    """A ``foxglove.LinePrimitive`` strip through ``points`` ([x, y] rows)."""
    r, g, b, a = rgba
    return {
        "type": 0,
        "pose": {
            "position": {"x": 0, "y": 0, "z": z},
            "orientation": {"x": 0, "y": 0, "z": 0, "w": 1},
        },
        "thickness": thickness,
        "scale_invariant": False,
        "points": [{"x": round(float(x), 2), "y": round(float(y), 2), "z": 0} for x, y in points],
        "color": {"r": r, "g": g, "b": b, "a": a},
        "colors": [],
        "indices": [],
    }


@functools.lru_cache(maxsize=4)
def _gzipped(path: str) -> bytes:
    """A file's bytes, gzip-compressed once per process (every log of a run attaches it)."""
    import gzip

    return gzip.compress(Path(path).read_bytes(), compresslevel=6, mtime=0)
