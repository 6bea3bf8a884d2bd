"""Render an episode log as a bird's-eye video (or a folder of PNGs).

:func:`render` draws one frame per logged ``/actors`` message, re-rasterised from ``/ego``,
``/actors`` and the route waypoints over the network named in ``/route_info`` (the logged
``/camera/bev`` PNGs, one every few steps, are the fallback when that network is not here), with
overlays (HUD with time, speed, active policy, brake; scenario actors; infraction markers). It
writes an ``.mp4`` (OpenCV ``mp4v``) or a folder of PNGs, atomically (temp file + rename), so a
failed render never leaves half a video in place of the old one.

The log is read by :mod:`defix_sumo.replay.load`; this module only draws frames from a
:class:`~defix_sumo.replay.load.Replay`, so drawing can change without touching what the
summary reports or what the scenario export writes.
"""

from __future__ import annotations

import base64
import math
import os
import tempfile
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from defix_sumo.io_utils import publish
from defix_sumo.record.reader import EpisodeLog
from defix_sumo.replay.load import (
    EgoSample,
    Replay,
    ReplayError,
    _brake_value,
    _fmt_num,
    _network,
    _num,
    _str,
    input_file,
    load_replay,
    policy_segments,
)
from defix_sumo.sim.state import ActorState, EgoState, PrivilegedState

DEFAULT_WINDOW_S = 5.0
"""Seconds rendered before and after an infraction with ``--around-infraction``."""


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


STRIP_GAP_PX = 6
"""White gap between the frames of a ``*.png`` strip [px]."""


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
    line2 = f"policy: {name}{shift_txt}"
    cv2.putText(hud, line2, (8, 38), font, 0.45, _YELLOW, 1, cv2.LINE_AA)
    bar_w = max(w // 2 - 60, 20)
    # Where each HUD row's left text ends and its free right part begins [px]; a narrow frame
    # (--scale 2) puts the light and BRAKE on the bars' row rather than over the text.
    left_end = {
        18: 8 + cv2.getTextSize(line1, font, 0.45, 1)[0][0],
        38: 8 + cv2.getTextSize(line2, font, 0.45, 1)[0][0],
        60: 40 + bar_w,
    }
    notes = (
        ("BRAKE" if braking else "", 0.5, _RED, 2, (38, 60)),
        (_light_text(ego.next_tls) if ego is not None else "", 0.4, _GREY, 1, (18, 60)),
    )
    widths = [cv2.getTextSize(t, font, size, th)[0][0] for t, size, _, th, _ in notes]
    places = hud_note_places(left_end, w, [(wd, n[4]) for wd, n in zip(widths, notes, strict=True)])
    for (txt, size, color, thick, _), (x, y) in zip(notes, places, strict=True):
        if txt:
            cv2.putText(hud, txt, (x, y), font, size, color, thick, cv2.LINE_AA)
    if ego is not None:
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


def hud_note_places(
    left_end: dict[int, int], width: int, notes: list[tuple[int, tuple[int, ...]]]
) -> list[tuple[int, int]]:
    """Where right-aligned HUD notes go: ``(x, y)`` of each ``(text width, rows it may use)``.

    Each note takes the first of its rows whose free right part (from ``left_end[row]``, where
    that row's left text ends, to the frame's edge less what notes placed before took) holds it,
    else its last row. A note of width 0 (nothing to say) takes no room.
    """
    right_end = dict.fromkeys(left_end, width - 8)
    places = []
    for text_w, rows in notes:
        y = next((r for r in rows if right_end[r] - text_w >= left_end[r] + 8), rows[-1])
        x = right_end[y] - text_w
        places.append((x, y))
        if text_w > 0:
            right_end[y] = x - 8
    return places


def _light_text(tls: dict[str, Any] | None) -> str:
    """The HUD's note of the next light on the route, ``""`` when there is none."""
    if tls is None:
        return ""
    return f"light {_str(tls.get('state'), '?')} in {_fmt_num(tls.get('distance_m'), '.0f')} m"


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
    strip: int = 4,
) -> RenderResult:
    """Render the bird's-eye frames of a log to ``out`` (``*.mp4``, ``*.png``, or a folder).

    Args:
        log_or_path: The log (path, :class:`EpisodeLog` or :class:`Replay`).
        out: ``*.mp4`` for a video (OpenCV ``mp4v``); ``*.png`` for one picture of ``strip``
            frames side by side, evenly spaced over the range (first and last included: a
            figure for docs); any other path is a folder that receives ``frame_00000.png``, ...
            (earlier ``frame_*.png`` there are removed first).
        t_from: First time to render [s] (default: the start).
        t_to: Last time to render [s] (default: the end).
        around_infraction: Render ``window_s`` around infraction number K (0-based, as the
            summary lists them); ``t_from``/``t_to`` then narrow that window further.
        window_s: Seconds before and after the infraction.
        fps: Frame rate of the video (default: the log's rate, i.e. real time).
        scale: Integer upscaling of the 128 px raster (nearest neighbour).
        net: The network to re-rasterise on (default: ``/route_info`` ``net_file``). Without a
            network here, the logged ``/camera/bev`` frames are used instead.
        strip: How many frames a ``*.png`` picture shows.

    Raises:
        ReplayError: Nothing to render in the range, or the output cannot be written.
    """
    import cv2

    rep = log_or_path if isinstance(log_or_path, Replay) else load_replay(log_or_path)
    lo, hi = time_window(rep, t_from, t_to, around_infraction, window_s)
    scale = max(1, int(scale))
    out = Path(out)
    notes: list[str] = []
    net_path = input_file(rep, "net_file", net)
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
        publish(fd)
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
    elif out.suffix.lower() == ".png":
        from defix_sumo.io_utils import atomic_write_bytes

        # keep only the frame nearest each key moment, not the whole range
        last = max(t for t in times if first[0] - 1e-9 <= t <= hi + 1e-9)
        targets = np.asarray(key_moments(rep, first[0], last, strip))
        nearest: list[tuple[float, np.ndarray] | None] = [None] * len(targets)
        for t, img in _chain(first, iter_frames):
            n += 1
            end_s = t
            for k, target in enumerate(targets):
                kept = nearest[k]
                if kept is None or abs(t - target) < abs(kept[0] - target):
                    nearest[k] = (t, img)
        picked = list({id(f[1]): f[1] for f in nearest if f is not None}.values())
        gap = np.full((first[1].shape[0], STRIP_GAP_PX, 3), 255, dtype=np.uint8)
        tiles: list[np.ndarray] = []
        for img in picked:
            tiles.extend([gap, img] if tiles else [img])
        ok, buf = cv2.imencode(".png", np.hstack(tiles))
        if not ok:
            raise ReplayError(f"{out}: cannot encode the strip as PNG")
        out.parent.mkdir(parents=True, exist_ok=True)
        atomic_write_bytes(out, buf.tobytes())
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


KEY_MOMENT_MIN_GAP_S = 0.5
"""Two key moments closer than this are one frame of a strip [s] (infractions always keep
theirs)."""
MAX_STRIP_SWITCHES = 8
"""Most policy switches a strip shows, when ``--strip`` asks for fewer frames than that."""


def key_moments(rep: Replay, start_s: float, end_s: float, strip: int) -> list[float]:
    """The times a ``*.png`` strip shows: start, each infraction, the policy switches, end.

    Every infraction in ``[start_s, end_s]`` gets its frame, and so does every policy switch
    (at most ``max(strip, MAX_STRIP_SWITCHES)`` of them, evenly chosen); when the key moments
    are fewer than ``strip``, evenly spaced times fill the rest. A standing ego makes evenly
    spaced frames alike; the moments where something happens do not.
    """
    inside = [t for t in (_num(i.get("time_s")) for i in rep.infractions) if start_s <= t <= end_s]
    switches = [seg["start_s"] for seg in policy_segments(rep)[1:]]
    switches = [t for t in switches if start_s < t < end_s]
    room = max(int(strip), MAX_STRIP_SWITCHES)
    if len(switches) > room:
        switches = [switches[int(i)] for i in np.linspace(0, len(switches) - 1, room)]
    moments = sorted({start_s, end_s, *inside, *switches})
    if len(moments) < strip:
        fill = np.linspace(start_s, end_s, int(strip) - len(moments) + 2)[1:-1]
        moments = sorted({*moments, *(float(t) for t in fill)})
    kept: list[float] = []
    for t in moments:
        if not kept or t - kept[-1] >= KEY_MOMENT_MIN_GAP_S or t in inside:
            kept.append(t)
    return kept


def _chain(
    first: tuple[float, np.ndarray], rest: Iterable[tuple[float, np.ndarray]]
) -> Iterator[tuple[float, np.ndarray]]:
    yield first
    yield from rest
