"""Inspect an episode log: a text summary, a bird's-eye video, and a moment exported as a scenario.

Everything here works from the MCAP log alone (see :mod:`defix_sumo.record.writer` for its
channels), so a log copied from a cluster can be inspected on a laptop:

* :func:`summarize` / :func:`format_summary`: route, agent, duration, distance, scores, the
  infractions with their times, and which policy was in control when.
* :func:`render`: one frame per logged ``/actors`` message, re-rasterised from ``/ego``,
  ``/actors`` and the route waypoints over the network named in ``/route_info`` (the logged
  ``/camera/bev`` PNGs, one every few steps, are the fallback when that network is not here),
  with overlays (HUD with time, speed, active policy, brake; scenario actors; infraction markers).
  Writes an ``.mp4`` (OpenCV ``mp4v``) or a folder of PNGs.
* :func:`export_scenario`: the situation at time ``T`` as a scenario file in the format users
  author (``docs/scenarios.md``), validated with :func:`~defix_sumo.sim.scenario_file.load_scenario`
  before it is written, so it can go straight into ``evaluate``.

Damaged logs (a killed run, a truncated copy) are read as far as they go; the summary says what
was skipped. Every output file is written atomically (temp file + rename).
"""

from __future__ import annotations

import base64
import logging
import math
import os
import re
import tempfile
import warnings
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any
from xml.sax.saxutils import quoteattr

import numpy as np

from defix_sumo.record.reader import EpisodeLog, read_log
from defix_sumo.sim.state import ActorState, EgoState, PrivilegedState

if TYPE_CHECKING:
    from defix_sumo.sim.network import NetworkMap

logger = logging.getLogger(__name__)

DEFAULT_WINDOW_S = 5.0
"""Seconds rendered before and after an infraction with ``--around-infraction``."""
NEAR_M = 50.0
"""Actors within this distance of the ego are considered by the scenario export [m]."""
STOPPED_MPS = 0.3
"""An actor slower than this (over the last second before ``T``) counts as stopped [m/s]."""
_STOPPED_WINDOW_S = 1.0
_MAX_JUMP_M = 50.0
"""A jump between consecutive ego samples larger than this is not counted as driven distance."""

ACTOR_VTYPES = {
    "stuck_vehicle": "adversary_car",
    "leading_brake": "adversary_car",
    "oncoming_left_turn": "adversary_car",
    "red_light_runner": "runner_car",
    "static_obstacle": "obstacle_box",
    "jaywalker": "jaywalker_ped",
}
"""Bundled vType of each scenario kind (used when the log's route file is not available)."""


class ReplayError(ValueError):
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


# ---------------------------------------------------------------------------------- rendering

_NETWORKS: dict[str, Any] = {}


def _network(path: Path) -> NetworkMap:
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


@dataclass(frozen=True, slots=True)
class RenderResult:
    """What :func:`render` wrote."""

    path: Path
    frames: int
    source: str
    """``"raster"`` (re-rasterised from /actors + /ego) or ``"camera"`` (logged /camera/bev)."""
    start_s: float
    end_s: float
    fps: float
    notes: tuple[str, ...] = ()


def time_window(
    rep: Replay,
    t_from: float | None = None,
    t_to: float | None = None,
    around_infraction: int | None = None,
    window_s: float = DEFAULT_WINDOW_S,
) -> tuple[float, float]:
    """Return the ``[start, end]`` time range asked for (the whole log by default)."""
    lo, hi = -math.inf, math.inf
    if around_infraction is not None:
        n = len(rep.infractions)
        if not 0 <= around_infraction < n:
            raise ReplayError(
                f"--around-infraction {around_infraction}: the log has {n} infraction(s)"
                + (f" (use 0..{n - 1})" if n else "")
            )
        t0 = rep.infractions[around_infraction]["time_s"]
        lo, hi = t0 - window_s, t0 + window_s
    if t_from is not None:
        lo = max(lo, t_from) if around_infraction is not None else t_from
    if t_to is not None:
        hi = min(hi, t_to) if around_infraction is not None else t_to
    if lo > hi:
        raise ReplayError(f"empty time range: from {lo:.2f} s to {hi:.2f} s")
    return lo, hi


class _View:
    """The rasterizer's ego-centred pixel geometry, for overlays (needs no network)."""

    def __init__(self, config: Any, scale: int) -> None:
        self.config = config
        self.scale = scale

    def to_px(self, ego: EgoSample, xy: np.ndarray) -> np.ndarray:
        c, s = math.cos(ego.yaw), math.sin(ego.yaw)
        k = 1.0 / self.config.m_per_px
        d = np.asarray(xy, dtype=np.float64).reshape(-1, 2) - (ego.x, ego.y)
        ahead = d[:, 0] * c + d[:, 1] * s
        left = -d[:, 0] * s + d[:, 1] * c
        col = self.config.ego_col - left * k
        row = self.config.ego_row - ahead * k
        return (np.stack([col, row], axis=1) + 0.5) * self.scale


def _box_corners(a: ActorState) -> np.ndarray:
    c, s = math.cos(a.yaw), math.sin(a.yaw)
    hl, hw = 0.5 * a.length, 0.5 * a.width
    fx, fy, lx, ly = c * hl, s * hl, -s * hw, c * hw
    return np.array(
        [
            [a.x + fx + lx, a.y + fy + ly],
            [a.x + fx - lx, a.y + fy - ly],
            [a.x - fx - lx, a.y - fy - ly],
            [a.x - fx + lx, a.y - fy + ly],
        ]
    )


_HUD_H = 66
_RED = (40, 40, 235)
_WHITE = (235, 235, 235)
_GREY = (150, 150, 150)
_YELLOW = (0, 215, 255)


def _draw_overlays(
    img: np.ndarray,
    rep: Replay,
    t: float,
    ego: EgoSample | None,
    actors: Sequence[ActorState],
    view: _View | None,
) -> np.ndarray:
    """Scenario actors, infraction markers and the HUD panel; returns the full frame (BGR)."""
    import cv2

    h, w = img.shape[:2]
    font = cv2.FONT_HERSHEY_SIMPLEX
    if view is not None and ego is not None:
        for a in actors:
            if a.role in ("background", "", "ego"):
                continue
            px = view.to_px(ego, _box_corners(a))
            if not np.isfinite(px).all() or np.abs(px).max() > 1e5:
                continue
            cv2.polylines(img, [np.rint(px).astype(np.int32)], True, _YELLOW, 2, cv2.LINE_AA)
            c = px.mean(axis=0)
            if 0 <= c[0] < w and 0 <= c[1] < h:
                cv2.putText(
                    img, a.role, (int(c[0]) + 8, int(c[1])), font, 0.4, _YELLOW, 1, cv2.LINE_AA
                )
        for k, inf in enumerate(rep.infractions):
            if inf["time_s"] > t + 1e-6 or math.isnan(inf["x"]) or math.isnan(inf["y"]):
                continue
            p = view.to_px(ego, np.array([[inf["x"], inf["y"]]]))[0]
            if not (0 <= p[0] < w and 0 <= p[1] < h):
                continue
            q = (int(p[0]), int(p[1]))
            cv2.drawMarker(img, q, _RED, cv2.MARKER_TILTED_CROSS, 22, 3, cv2.LINE_AA)
            cv2.circle(img, q, 14, _RED, 2, cv2.LINE_AA)
            cv2.putText(img, f"#{k}", (q[0] + 14, q[1] - 10), font, 0.45, _RED, 1, cv2.LINE_AA)
    recent = [(k, i) for k, i in enumerate(rep.infractions) if 0.0 <= t - i["time_s"] <= 2.0]
    if recent:
        cv2.rectangle(img, (0, 0), (w - 1, h - 1), _RED, 6)
        k, inf = recent[-1]
        other = f" ({inf['other']})" if inf["other"] else ""
        cv2.putText(img, f"#{k} {inf['type']}{other}", (10, 24), font, 0.55, _RED, 2, cv2.LINE_AA)
    hud = np.full((_HUD_H, w, 3), 25, dtype=np.uint8)
    pol = rep.policy_at(t) or {}
    name = _str(pol.get("name"), "?") or "?"
    braking = _brake_value(pol) > 0.5 if pol else False
    line1 = f"t={t:7.2f}s"
    if ego is not None:
        line1 += f"  v={ego.speed:4.1f} m/s  step {ego.step}"
        if ego.route_length_m > 0:
            line1 += f"  route {100.0 * ego.progress_m / ego.route_length_m:4.1f}%"
    cv2.putText(hud, line1, (8, 18), font, 0.45, _WHITE, 1, cv2.LINE_AA)
    shift = pol.get("lane_shift")
    shift_txt = f"  shift {_num(shift, 0.0):+.1f}" if isinstance(shift, (int, float)) else ""
    cv2.putText(hud, f"policy: {name}{shift_txt}", (8, 38), font, 0.45, _YELLOW, 1, cv2.LINE_AA)
    if braking:
        cv2.putText(hud, "BRAKE", (w - 70, 38), font, 0.5, _RED, 2, cv2.LINE_AA)
    if ego is not None:
        tls = ego.next_tls
        if tls is not None:
            txt = (
                f"light {_str(tls.get('state'), '?')} in {_fmt_num(tls.get('distance_m'), '.0f')} m"
            )
            cv2.putText(hud, txt, (w - 150, 18), font, 0.4, _GREY, 1, cv2.LINE_AA)
        bar_w = max(w // 2 - 60, 20)
        for row, (label, value, color) in enumerate(
            (("thr", ego.throttle, (80, 200, 80)), ("brk", ego.brake, _RED))
        ):
            y0 = 46 + row * 9
            x0 = 40 + row * 0
            cv2.putText(hud, label, (8, y0 + 7), font, 0.3, _GREY, 1, cv2.LINE_AA)
            cv2.rectangle(hud, (x0, y0), (x0 + bar_w, y0 + 6), (70, 70, 70), 1)
            fill = int(bar_w * min(max(value, 0.0), 1.0))
            if fill > 0:
                cv2.rectangle(hud, (x0, y0), (x0 + fill, y0 + 6), color, -1)
    return np.vstack([img, hud])


def _frames_raster(
    rep: Replay, net_path: Path, lo: float, hi: float, scale: int, notes: list[str]
) -> Iterable[tuple[float, np.ndarray]]:
    import cv2

    from defix_sumo.sensors.bev import BevRasterizer
    from defix_sumo.sensors.raster_config import RasterConfig
    from defix_sumo.sensors.render import colorize

    config = RasterConfig()
    rasterizer = BevRasterizer(net_path, config)
    view = _View(config, scale)
    ri = rep.route_info
    wps = ri.get("waypoints")
    route_xy: np.ndarray | None = None
    if isinstance(wps, list):
        try:
            arr = np.asarray(wps, dtype=np.float64)
            if arr.ndim == 2 and arr.shape[0] >= 2 and arr.shape[1] >= 2 and np.isfinite(arr).all():
                route_xy = np.ascontiguousarray(arr[:, :2])
        except (TypeError, ValueError):
            route_xy = None
    if route_xy is None:
        notes.append("no usable route waypoints in /route_info: the route is not drawn")
    stop_lanes: dict[tuple[str, int], str] = {}
    edges = ri.get("ego_edges")
    if isinstance(edges, list) and edges and all(isinstance(e, str) for e in edges):
        try:
            geo = _network(net_path).route_geometry(tuple(edges))
            stop_lanes = {(s.tls_id, s.link_index): s.lane_id for s in geo.stop_lines}
        except Exception as exc:  # noqa: BLE001 - lights are a nicety; the frames still render
            notes.append(f"traffic lights not drawn ({type(exc).__name__}: {exc})")
    for t, actors in rep.scenes:
        if t < lo - 1e-6 or t > hi + 1e-6:
            continue
        ego = rep.ego_at(t)
        if ego is None:
            continue
        signals: dict[str, str] = {}
        tls = ego.next_tls
        if tls is not None:
            key = (_str(tls.get("tls_id")), int(_num(tls.get("link_index"), -1)))
            lane = stop_lanes.get(key)
            if lane is not None:
                signals[lane] = _str(tls.get("state"), "o")[:1] or "o"
        state = PrivilegedState(
            time_s=t,
            step=ego.step,
            ego=EgoState(
                x=ego.x,
                y=ego.y,
                yaw=ego.yaw,
                speed=ego.speed,
                length=ego.length,
                width=ego.width,
                lane_id=ego.lane_id,
                edge_id=ego.edge_id,
            ),
            actors=tuple(actors),
            next_tls=None,
            signal_states=signals,
            route_progress_m=ego.progress_m,
            route_length_m=ego.route_length_m,
        )
        raster = rasterizer.render(state, route_xy)
        bgr = cv2.cvtColor(colorize(raster, rasterizer.channel_names), cv2.COLOR_RGB2BGR)
        big = cv2.resize(bgr, None, fx=scale, fy=scale, interpolation=cv2.INTER_NEAREST)
        yield t, _draw_overlays(big, rep, t, ego, actors, view)


def _frames_camera(
    rep: Replay, lo: float, hi: float, scale: int, notes: list[str]
) -> Iterable[tuple[float, np.ndarray]]:
    import cv2

    size: tuple[int, int] | None = None
    bad = 0
    scenes = {round(t, 3): a for t, a in rep.scenes}
    for t, m in rep.log.topic("/camera/bev"):
        if t < lo - 1e-6 or t > hi + 1e-6:
            continue
        img = None
        try:
            data = base64.b64decode(
                _str(m.get("data") if isinstance(m, dict) else None), validate=True
            )
            img = cv2.imdecode(np.frombuffer(data, dtype=np.uint8), cv2.IMREAD_COLOR)
        except (ValueError, cv2.error):
            img = None
        if img is None or img.size == 0:
            bad += 1
            continue
        if size is None:
            size = (img.shape[1] * scale, img.shape[0] * scale)
        big = cv2.resize(img, size, interpolation=cv2.INTER_NEAREST)
        ego = rep.ego_at(t)
        view = None
        if img.shape[0] == img.shape[1]:
            from defix_sumo.sensors.raster_config import RasterConfig

            try:
                view = _View(RasterConfig(size_px=img.shape[0]), size[0] // img.shape[0])
            except ValueError:
                view = None
        yield t, _draw_overlays(big, rep, t, ego, scenes.get(round(t, 3), []), view)
    if bad:
        notes.append(f"{bad} /camera/bev frames could not be decoded")


def render(
    log_or_path: EpisodeLog | Replay | Path | str,
    out: Path | str,
    *,
    t_from: float | None = None,
    t_to: float | None = None,
    around_infraction: int | None = None,
    window_s: float = DEFAULT_WINDOW_S,
    fps: float | None = None,
    scale: int = 4,
    net: Path | str | None = None,
) -> RenderResult:
    """Render the bird's-eye frames of a log to ``out`` (``*.mp4``, else a folder of PNGs).

    Args:
        log_or_path: The log (path, :class:`EpisodeLog` or :class:`Replay`).
        out: ``*.mp4`` for a video (OpenCV ``mp4v``); any other path is a folder that receives
            ``frame_00000.png``, ... (earlier ``frame_*.png`` there are removed first).
        t_from: First time to render [s] (default: the start).
        t_to: Last time to render [s] (default: the end).
        around_infraction: Render ``window_s`` around infraction number K (0-based, as the
            summary lists them); ``t_from``/``t_to`` then narrow that window further.
        window_s: Seconds before and after the infraction.
        fps: Frame rate of the video (default: the log's rate, i.e. real time).
        scale: Integer upscaling of the 128 px raster (nearest neighbour).
        net: The network to re-rasterise on (default: ``/route_info`` ``net_file``). Without a
            network here, the logged ``/camera/bev`` frames are used instead.

    Raises:
        ReplayError: Nothing to render in the range, or the output cannot be written.
    """
    import cv2

    rep = log_or_path if isinstance(log_or_path, Replay) else load_replay(log_or_path)
    lo, hi = time_window(rep, t_from, t_to, around_infraction, window_s)
    scale = max(1, int(scale))
    out = Path(out)
    notes: list[str] = []
    net_path = _resolve_file(net if net is not None else _str(rep.route_info.get("net_file")))
    if net is not None and net_path is None:
        raise ReplayError(f"--net {net}: network file not found")
    source = "raster"
    iter_frames: Iterator[tuple[float, np.ndarray]] = iter(())
    first: tuple[float, np.ndarray] | None = None
    if net_path is None:
        notes.append("network not found here: using the logged /camera/bev frames")
    elif rep.scenes and rep.ego:
        try:
            iter_frames = iter(_frames_raster(rep, net_path, lo, hi, scale, notes))
            first = next(iter_frames, None)
        except Exception as exc:  # noqa: BLE001 - fall back to the logged pictures
            notes.append(f"cannot re-rasterise on {net_path} ({type(exc).__name__}: {exc})")
    if first is None:
        source = "camera"
        iter_frames = iter(_frames_camera(rep, lo, hi, scale, notes))
        first = next(iter_frames, None)
    if first is None:
        a = "the start" if math.isinf(lo) else f"{lo:.2f} s"
        b = "the end" if math.isinf(hi) else f"{hi:.2f} s"
        span = f"between {a} and {b}"
        raise ReplayError(
            f"{rep.log.path}: no frames to render {span} (no /actors + /ego or /camera/bev)"
        )

    times = (
        [t for t, _ in rep.scenes]
        if source == "raster"
        else [t for t, _ in rep.log.topic("/camera/bev")]
    )
    if fps is None:
        dts = np.diff(np.asarray(times, dtype=np.float64))
        dts = dts[dts > 1e-6]
        fps = float(1.0 / np.median(dts)) if len(dts) else 20.0
    fps = min(max(float(fps), 0.5), 120.0)

    n = 0
    start_s = end_s = first[0]
    if out.suffix.lower() == ".mp4":
        out.parent.mkdir(parents=True, exist_ok=True)
        fd, tmp_name = tempfile.mkstemp(
            prefix=f".{out.stem}.", suffix=".partial.mp4", dir=out.parent
        )
        os.close(fd)
        tmp = Path(tmp_name)
        h, w = first[1].shape[:2]
        fourcc = cv2.VideoWriter_fourcc(*"mp4v")  # type: ignore[attr-defined]
        writer = cv2.VideoWriter(str(tmp), fourcc, fps, (w, h))
        try:
            if not writer.isOpened():
                raise ReplayError(
                    f"{out}: OpenCV cannot write mp4v video here; render to a folder instead"
                )
            for t, img in _chain(first, iter_frames):
                writer.write(img)
                n += 1
                end_s = t
            writer.release()
            os.replace(tmp, out)
        except BaseException:
            writer.release()
            tmp.unlink(missing_ok=True)
            raise
    else:
        from defix_sumo.io_utils import atomic_write_bytes

        if out.exists() and not out.is_dir():
            raise ReplayError(f"{out}: exists and is not a folder (use a .mp4 name for a video)")
        out.mkdir(parents=True, exist_ok=True)
        for old in out.glob("frame_*.png"):
            old.unlink()
        for t, img in _chain(first, iter_frames):
            ok, buf = cv2.imencode(".png", img)
            if not ok:
                raise ReplayError(f"cannot encode frame at t={t:.2f} s as PNG")
            atomic_write_bytes(out / f"frame_{n:05d}.png", buf.tobytes())
            n += 1
            end_s = t
    return RenderResult(out, n, source, start_s, end_s, fps, tuple(notes))


def _chain(
    first: tuple[float, np.ndarray], rest: Iterable[tuple[float, np.ndarray]]
) -> Iterator[tuple[float, np.ndarray]]:
    yield first
    yield from rest


# ---------------------------------------------------------------------------------- export


@dataclass(frozen=True, slots=True)
class ExportResult:
    """What :func:`export_scenario` wrote and decided."""

    path: Path
    route_id: str
    time_s: float
    edges: tuple[str, ...]
    depart_pos_m: float
    depart_lane: int
    kept: tuple[str, ...]
    """Scenario actors of the log kept (still ahead of the ego)."""
    stuck: tuple[str, ...]
    """Stopped actors near the ego turned into stuck vehicles (their new ids)."""
    dropped: tuple[str, ...]
    """``"id: why"`` for actors not exported."""


def _lane_of(
    net: Any, x: float, y: float, yaw: float | None, radius: float = 3.0
) -> tuple[Any, float] | None:
    """Find the passenger lane under ``(x, y)`` heading like ``yaw``: ``(lane, position)``."""
    best: tuple[float, Any, float] | None = None
    try:
        with warnings.catch_warnings():  # sumolib warns once that rtree is not installed
            warnings.simplefilter("ignore", UserWarning)
            candidates = net.getNeighboringLanes(x, y, radius, includeJunctions=False)
    except Exception:  # noqa: BLE001 - sumolib geometry on odd input
        return None
    for lane, dist in candidates:
        if lane.getID().startswith(":") or not lane.allows("passenger"):
            continue
        pos, _ = lane.getClosestLanePosAndDist((x, y))
        penalty = 0.0
        if yaw is not None:
            heading = _lane_heading(lane, pos)
            diff = abs((yaw - heading + math.pi) % (2 * math.pi) - math.pi)
            if diff > math.radians(60):
                continue
            penalty = diff
        score = float(dist) + penalty
        if best is None or score < best[0]:
            best = (score, lane, float(pos))
    return None if best is None else (best[1], best[2])


def _lane_heading(lane: Any, pos: float) -> float:
    shape = lane.getShape()
    acc = 0.0
    for (x0, y0), (x1, y1) in zip(shape, shape[1:], strict=False):
        seg = math.hypot(x1 - x0, y1 - y0)
        if acc + seg >= pos or (x1, y1) == shape[-1]:
            return math.atan2(y1 - y0, x1 - x0)
        acc += seg
    return 0.0


def _edge_runs(geo: Any, n_edges: int) -> list[tuple[float, float]]:
    """``(s_start, s_end)`` along the route polyline of each route edge, in route order."""
    runs: list[tuple[float, float]] = []
    prev: str | None = None
    for i, lane in enumerate(geo.lanes):
        s0, s1 = float(geo.s[i]), float(geo.s[i + 1])
        if lane.startswith(":"):
            prev = lane
            continue
        if prev is not None and prev == lane and runs:
            runs[-1] = (runs[-1][0], s1)
        else:
            runs.append((s0, s1))
        prev = lane
    return runs[:n_edges]


def _safe_id(raw: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.\-]", "_", raw) or "actor"


def _fmt(v: float) -> str:
    return f"{v:.2f}".rstrip("0").rstrip(".") if math.isfinite(v) else "0"


def _stopped_ids(rep: Replay, t: float) -> set[str]:
    """Actors whose position moved less than ``STOPPED_MPS`` over the second before ``t``."""
    window = [
        (ts, acts) for ts, acts in rep.scenes if t - _STOPPED_WINDOW_S - 1e-6 <= ts <= t + 1e-6
    ]
    if len(window) < 2:
        return set()
    (t0, first), (t1, last) = window[0], window[-1]
    dt = t1 - t0
    if dt <= 1e-6:
        return set()
    start = {a.actor_id: a for a in first}
    out = set()
    for a in last:
        b = start.get(a.actor_id)
        if b is not None and math.hypot(a.x - b.x, a.y - b.y) / dt < STOPPED_MPS:
            out.add(a.actor_id)
    return out


def export_scenario(
    log_or_path: EpisodeLog | Replay | Path | str,
    out: Path | str,
    at_s: float,
    *,
    net: Path | str | None = None,
    near_m: float = NEAR_M,
) -> ExportResult:
    """Write the situation at time ``at_s`` as a scenario file that ``evaluate`` accepts.

    The ego's route is the rest of ``/route_info`` ``ego_edges`` from the edge it is on at
    ``at_s`` (a junction counts as the next edge), starting at its lane position there. Scenario
    actors of the log (``/route_info`` ``scenario_actors``) that are still ahead keep their
    elements (copied from the log's route file when it is here, else rebuilt from the log);
    other actors within ``near_m`` that are stopped at ``at_s`` become stuck vehicles when
    they are on the new route's edges, and every other actor is dropped. The ego starts from
    standstill (the format has no initial speed). The file is validated against the network
    before it is (atomically) written.

    Raises:
        ReplayError: ``at_s`` outside the log, the network or route edges missing, or the
            result does not validate.
    """
    from defix_sumo.authoring.route_sets import VTYPES
    from defix_sumo.sim.scenario_file import ScenarioError, load_scenario, parse_xml

    rep = log_or_path if isinstance(log_or_path, Replay) else load_replay(log_or_path)
    out = Path(out)
    ri = rep.route_info
    if not rep.ego:
        raise ReplayError(f"{rep.log.path}: no /ego messages, nothing to export")
    t_first, t_last = rep.ego[0].time_s, rep.ego[-1].time_s
    if not (math.isfinite(at_s) and t_first - 1e-6 <= at_s <= t_last + 1e-6):
        raise ReplayError(f"--at {at_s}: the log covers {t_first:.2f} .. {t_last:.2f} s")
    net_path = _resolve_file(net if net is not None else _str(ri.get("net_file")))
    if net_path is None:
        raise ReplayError(
            f"network {net or ri.get('net_file') or '?'} not found: "
            "pass --net NET to export a scenario"
        )
    edges_raw = ri.get("ego_edges")
    if not (
        isinstance(edges_raw, list) and edges_raw and all(isinstance(e, str) for e in edges_raw)
    ):
        raise ReplayError(f"{rep.log.path}: /route_info has no ego_edges (log too old or damaged)")
    all_edges = tuple(edges_raw)
    try:
        network = _network(net_path)
        geo = network.route_geometry(all_edges)
    except Exception as exc:  # noqa: BLE001 - log data that does not fit this network
        raise ReplayError(f"the log's route does not fit the network {net_path}: {exc}") from exc
    snet = network.sumolib_net
    ego = rep.ego_at(at_s)
    assert ego is not None

    # ---- which edge the ego is on, and where
    runs = _edge_runs(geo, len(all_edges))
    s = min(max(ego.progress_m, 0.0), float(geo.s[-1]))
    k = len(runs) - 1
    pos: float | None = None
    for i, (s0, s1) in enumerate(runs):
        if s < s0 - 1e-6:  # in the junction before edge i
            k, pos = i, 0.0
            break
        if s <= s1 + 1e-6:
            k, pos = i, s - s0
            break
    edge = all_edges[k]
    lane_index: int | None = None
    if ego.lane_id and not ego.lane_id.startswith(":") and ego.lane_id.rsplit("_", 1)[0] == edge:
        try:
            lane = snet.getLane(ego.lane_id)
            pos = float(lane.getClosestLanePosAndDist((ego.x, ego.y))[0])
            lane_index = int(lane.getIndex())
        except Exception:  # noqa: BLE001 - keep the progress-based position
            pass
    edge_len = network.edge_length(edge)
    depart_pos = 0.0 if pos is None else min(max(pos + 0.5 * ego.length, 0.0), edge_len)
    new_edges = all_edges[k:]
    new_geo = network.route_geometry(new_edges, lane_index)
    depart_lane = int(new_geo.lanes[0].rsplit("_", 1)[1])
    new_junctions = set(new_geo.junction_s)

    # ---- scenario actors still ahead
    original: dict[str, str] = {}
    bundled_types = {v.split('"')[1] for v in VTYPES}  # each starts <vType id="...
    extra_types: list[str] = []
    ego_type = "ego_car"
    route_file = _resolve_file(_str(ri.get("route_file")))
    if route_file is not None:
        try:
            root = parse_xml(route_file)
        except ScenarioError:
            root = None
        for n in root.children if root is not None else []:
            if n.tag in ("vehicle", "person"):
                original[n.attrib.get("id", "")] = n.to_xml()
                if n.params().get("defix.role") == "ego" and n.attrib.get("type"):
                    ego_type = n.attrib["type"]
            elif n.tag == "vType" and n.attrib.get("id", "") not in bundled_types:
                extra_types.append(n.to_xml())  # the user's own types, for the copied actors
        if ego_type not in bundled_types and not any(f'id="{ego_type}"' in v for v in extra_types):
            ego_type = "ego_car"
    first_edge = new_edges[0]
    kept: list[str] = []
    dropped: list[str] = []
    actor_xml: list[str] = []
    used_ids = {"ego"}

    def ahead_on(edge_id: str, at_m: float) -> bool:
        if edge_id not in new_edges:
            return False
        return edge_id != first_edge or new_edges.count(edge_id) > 1 or at_m > depart_pos + 0.5

    raw_specs = ri.get("scenario_actors")
    specs: list[Any] = raw_specs if isinstance(raw_specs, list) else []
    for spec in specs:
        if not isinstance(spec, dict):
            continue
        aid, kind = _str(spec.get("id")), _str(spec.get("kind"))
        a_edges = (
            [e for e in spec.get("edges", []) if isinstance(e, str)]
            if isinstance(spec.get("edges"), list)
            else []
        )
        params = _dict(spec.get("params"))
        dpos = _num(spec.get("depart_pos_m"), 0.0)
        if not aid or kind not in ACTOR_VTYPES or not a_edges:
            dropped.append(f"{aid or '?'}: incomplete scenario actor in /route_info")
            continue
        if kind in ("red_light_runner", "oncoming_left_turn"):
            ok = _str(params.get("junction")) in new_junctions
        elif kind == "jaywalker":
            cross = _str(params.get("cross_edge"))
            cpos = _num(params.get("cross_pos_m"), -1.0)
            ok = ahead_on(cross, dpos if cpos < 0 else cpos)
        else:
            ok = ahead_on(a_edges[0], dpos)
        if not ok:
            dropped.append(f"{aid}: {kind} already passed")
            continue
        xml = original.get(aid) or _actor_xml(aid, kind, a_edges, dpos, params)
        actor_xml.append(xml)
        kept.append(aid)
        used_ids.add(aid)

    # ---- other stopped actors near the ego
    stopped = _stopped_ids(rep, at_s)
    scene = min(rep.scenes, key=lambda sc: abs(sc[0] - at_s))[1] if rep.scenes else []
    stuck: list[str] = []
    for a in scene:
        if a.actor_id in used_ids or a.actor_id in kept:
            continue
        if math.hypot(a.x - ego.x, a.y - ego.y) > near_m:
            continue
        if a.kind == "pedestrian":
            dropped.append(f"{a.actor_id}: pedestrian")
            continue
        if a.actor_id not in stopped:
            dropped.append(f"{a.actor_id}: moving")
            continue
        hit = _lane_of(snet, a.x, a.y, a.yaw)
        if hit is None:
            dropped.append(f"{a.actor_id}: not on a driving lane")
            continue
        lane, lpos = hit
        a_edge = lane.getEdge().getID()
        front = min(max(lpos + 0.5 * a.length, 0.0), network.edge_length(a_edge))
        if a_edge not in new_edges:
            dropped.append(f"{a.actor_id}: stopped off the ego's route")
            continue
        if a_edge == first_edge and new_edges.count(a_edge) == 1:
            if front - a.length <= depart_pos + 1.0 and front + 1.0 >= depart_pos - ego.length:
                dropped.append(f"{a.actor_id}: overlaps the ego's start")
                continue
            if front < depart_pos:
                dropped.append(f"{a.actor_id}: behind the ego")
                continue
        new_id = _safe_id(f"stuck_{a.actor_id}")
        while new_id in used_ids:
            new_id += "_"
        used_ids.add(new_id)
        actor_xml.append(
            "\n".join(
                [
                    f'    <vehicle id={quoteattr(new_id)} type="adversary_car" depart="0" '
                    f'departPos="{_fmt(front)}" departLane="{lane.getIndex()}">',
                    f"        <route edges={quoteattr(a_edge)}/>",
                    '        <param key="defix.kind" value="stuck_vehicle"/>',
                    "    </vehicle>",
                ]
            )
        )
        stuck.append(new_id)

    rid = _str(ri.get("route_id"), "replay") or "replay"
    route_id = _safe_id(f"{rid}_t{at_s:.1f}s")
    desc = (
        f"exported by replay from {rep.log.path.name} at t={at_s:.2f} s (ego was at "
        f"{ego.speed:.1f} m/s); {len(kept)} scenario actor(s) kept, "
        f"{len(stuck)} stopped actor(s) as stuck_vehicle"
    )
    text = "\n".join(
        [
            '<?xml version="1.0" encoding="UTF-8"?>',
            f"<!-- exported by defix_sumo replay from {_comment(str(rep.log.path))} "
            f"at t={at_s:.2f} s -->",
            "<routes>",
            *(f"    {v}" for v in VTYPES),
            *extra_types,
            f'    <vehicle id="ego" type={quoteattr(ego_type)} depart="0" '
            f'departPos="{_fmt(depart_pos)}" '
            f'departLane="{depart_lane}">',
            f"        <route edges={quoteattr(' '.join(new_edges))}/>",
            '        <param key="defix.role" value="ego"/>',
            f'        <param key="defix.route_id" value={quoteattr(route_id)}/>',
            f'        <param key="defix.description" value={quoteattr(desc)}/>',
            "    </vehicle>",
            *actor_xml,
            "</routes>",
            "",
        ]
    )
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp_name = tempfile.mkstemp(prefix=f".{out.name}.", suffix=".tmp.rou.xml", dir=out.parent)
    tmp = Path(tmp_name)
    try:
        with os.fdopen(fd, "wb") as fh:
            fh.write(text.encode())
            fh.flush()
            os.fsync(fh.fileno())
        try:
            load_scenario(tmp, network)
        except ScenarioError as exc:
            raise ReplayError(
                f"the exported scenario does not validate ({exc}); nothing written"
            ) from exc
        os.replace(tmp, out)
    finally:
        tmp.unlink(missing_ok=True)
    return ExportResult(
        path=out,
        route_id=route_id,
        time_s=at_s,
        edges=new_edges,
        depart_pos_m=depart_pos,
        depart_lane=depart_lane,
        kept=tuple(kept),
        stuck=tuple(stuck),
        dropped=tuple(dropped),
    )


def _comment(text: str) -> str:
    return text.replace("--", "- -")


def _actor_xml(
    aid: str, kind: str, edges: list[str], depart_pos: float, params: dict[str, Any]
) -> str:
    """Rebuild a scenario actor's element from the log (when its route file is not here)."""
    vtype = ACTOR_VTYPES[kind]
    tag, child = ("person", "walk") if kind == "jaywalker" else ("vehicle", "route")
    lines = [
        f'    <{tag} id={quoteattr(aid)} type={quoteattr(vtype)} depart="0" '
        f'departPos="{_fmt(depart_pos)}">',
        f"        <{child} edges={quoteattr(' '.join(edges))}/>",
        f'        <param key="defix.kind" value={quoteattr(kind)}/>',
    ]
    for key, value in params.items():
        if isinstance(value, bool) or not isinstance(value, (int, float, str)):
            continue
        text = _fmt(float(value)) if isinstance(value, (int, float)) else value
        lines.append(
            f"        <param key={quoteattr('defix.' + str(key))} value={quoteattr(text)}/>"
        )
    lines.append(f"    </{tag}>")
    return "\n".join(lines)
