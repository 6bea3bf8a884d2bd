from __future__ import annotations

import math

import numpy as np
import pytest

from defix_sumo.sensors import (
    CHANNELS,
    BevRasterizer,
    RasterConfig,
    channel_index,
    load_static_map,
)
from defix_sumo.sensors.static_map import _MEMORY_CACHE
from defix_sumo.sim.state import ActorState, EgoState, PrivilegedState

CFG = RasterConfig()
VEH = channel_index("vehicles")


def make_ego(x: float = 50.0, y: float = 50.0, yaw: float = 0.3) -> EgoState:
    return EgoState(x=x, y=y, yaw=yaw, speed=5.0, length=4.5, width=1.8, lane_id="", edge_id="")


def actor_at(ego: EgoState, ahead: float, left: float, kind: str = "vehicle", **kw) -> ActorState:
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    x = ego.x + ahead * c - left * s
    y = ego.y + ahead * s + left * c
    size = (0.5, 0.5) if kind == "pedestrian" else (4.5, 1.8)
    return ActorState(
        actor_id=kw.pop("actor_id", "a"),
        kind=kind,
        x=x,
        y=y,
        yaw=kw.pop("yaw", ego.yaw),
        speed=0.0,
        length=size[0],
        width=size[1],
    )


def state(ego: EgoState, actors=(), signals=None, **kw) -> PrivilegedState:
    return PrivilegedState(
        time_s=0.0,
        step=0,
        ego=ego,
        actors=tuple(actors),
        next_tls=None,
        signal_states=dict(signals or {}),
        **kw,
    )


def centroid(img: np.ndarray) -> tuple[float, float]:
    rows, cols = np.nonzero(img)
    assert len(rows) > 0, "channel is empty"
    return float(rows.mean()), float(cols.mean())


def test_output_shape_dtype_values(rasterizer: BevRasterizer) -> None:
    ego = make_ego()
    out = rasterizer.render(state(ego, [actor_at(ego, 10, 0)]), None)
    assert out.shape == (len(CHANNELS), CFG.size_px, CFG.size_px) == CFG.shape
    assert out.dtype == np.uint8
    assert set(np.unique(out).tolist()) <= {0, 255}
    assert rasterizer.channel_names == CHANNELS


def test_vehicle_ahead_lands_at_expected_pixel(rasterizer: BevRasterizer) -> None:
    ego = make_ego(yaw=0.7)
    out = rasterizer.render(state(ego, [actor_at(ego, 10.0, 0.0)]))
    row, col = centroid(out[VEH])
    assert row == pytest.approx(CFG.ego_row - 10.0 / CFG.m_per_px, abs=0.6)
    assert col == pytest.approx(CFG.ego_col, abs=0.6)
    # the box is long along the view's vertical axis
    rows, cols = np.nonzero(out[VEH])
    assert np.ptp(rows) > np.ptp(cols)


def test_vehicle_left_appears_left_of_centre(rasterizer: BevRasterizer) -> None:
    ego = make_ego(yaw=-1.2)
    out = rasterizer.render(state(ego, [actor_at(ego, 0.0, 10.0)]))
    row, col = centroid(out[VEH])
    assert col < CFG.ego_col - 20
    assert col == pytest.approx(CFG.ego_col - 10.0 / CFG.m_per_px, abs=0.6)
    assert row == pytest.approx(CFG.ego_row, abs=0.6)


def test_rotating_ego_rotates_view(rasterizer: BevRasterizer) -> None:
    ego1 = make_ego(yaw=0.4)
    actor = actor_at(ego1, 8.0, 6.0, yaw=1.0)
    ego2 = make_ego(yaw=0.4 + math.pi / 2)
    r1, c1 = centroid(rasterizer.render(state(ego1, [actor]))[VEH])
    r2, c2 = centroid(rasterizer.render(state(ego2, [actor]))[VEH])
    d1 = np.array([c1 - CFG.ego_col, r1 - CFG.ego_row])
    d2 = np.array([c2 - CFG.ego_col, r2 - CFG.ego_row])
    # turning the ego 90° CCW turns the scene 90° CW in the image: (dc, dr) -> (-dr, dc)
    np.testing.assert_allclose(d2, [-d1[1], d1[0]], atol=0.8)
    np.testing.assert_allclose(d1, [-6.0 / CFG.m_per_px, -8.0 / CFG.m_per_px], atol=0.8)


def test_world_to_pixel_matches_render(rasterizer: BevRasterizer) -> None:
    ego = make_ego(yaw=2.0)
    a = actor_at(ego, 12.0, -5.0)
    col, row = rasterizer.world_to_pixel(ego, np.array([a.x, a.y]))
    r, c = centroid(rasterizer.render(state(ego, [a]))[VEH])
    assert (r, c) == pytest.approx((row, col), abs=0.6)


def test_pedestrians_static_and_offscreen_actors(rasterizer: BevRasterizer) -> None:
    ego = make_ego()
    actors = [
        actor_at(ego, 5.0, 5.0, kind="pedestrian", actor_id="p"),
        actor_at(ego, 15.0, -5.0, kind="static", actor_id="s"),
        actor_at(ego, 500.0, 0.0, actor_id="far"),
    ]
    out = rasterizer.render(state(ego, actors))
    ped = out[channel_index("pedestrians")]
    assert ped.any()
    r, c = centroid(ped)
    assert (r, c) == pytest.approx((CFG.ego_row - 12.5, CFG.ego_col - 12.5), abs=0.8)
    r, c = centroid(out[VEH])  # the static obstacle, and nothing from the far actor
    assert (r, c) == pytest.approx((CFG.ego_row - 37.5, CFG.ego_col + 12.5), abs=0.8)


def test_ego_channel_and_road_under_ego(rasterizer: BevRasterizer) -> None:
    smap = rasterizer.static_map
    lane_id, seg = next(iter(sorted(smap.stop_lines.items())))
    mid = seg.mean(axis=0)
    across = seg[1] - seg[0]
    yaw = math.atan2(across[1], across[0]) + math.pi / 2  # travel direction (left of across)
    ego = make_ego(mid[0] - 10 * math.cos(yaw), mid[1] - 10 * math.sin(yaw), yaw)
    out = rasterizer.render(state(ego))
    ego_ch = out[channel_index("ego")]
    assert ego_ch[CFG.ego_row, CFG.ego_col] == 255
    r, c = centroid(ego_ch)
    assert (r, c) == pytest.approx((CFG.ego_row, CFG.ego_col), abs=0.6)
    assert out[channel_index("road"), CFG.ego_row, CFG.ego_col] == 255
    assert out[channel_index("lane_boundaries")].any()
    assert out[channel_index("sidewalks_crosswalks")].any()


def _before_stop_line(rasterizer: BevRasterizer) -> tuple[str, EgoState]:
    lane_id, seg = next(iter(sorted(rasterizer.static_map.stop_lines.items())))
    mid = seg.mean(axis=0)
    across = seg[1] - seg[0]  # left end → right end of the lane's end
    yaw = math.atan2(across[1], across[0]) + math.pi / 2
    ego = make_ego(mid[0] - 10 * math.cos(yaw), mid[1] - 10 * math.sin(yaw), yaw)
    return lane_id, ego


@pytest.mark.parametrize(
    ("char", "lit"),
    [
        ("r", {"light_red"}),
        ("R", {"light_red"}),
        ("y", {"light_yellow"}),
        ("G", {"light_green"}),
        ("g", {"light_green"}),
        ("u", {"light_red", "light_yellow"}),
        ("o", set()),
    ],
)
def test_light_channels_follow_signal(rasterizer: BevRasterizer, char: str, lit: set) -> None:
    lane_id, ego = _before_stop_line(rasterizer)
    out = rasterizer.render(state(ego, signals={lane_id: char, "no_such_lane": "r"}))
    for name in ("light_red", "light_yellow", "light_green"):
        assert out[channel_index(name)].any() == (name in lit), name
    if lit:
        r, c = centroid(out[channel_index(next(iter(lit)))])
        assert r == pytest.approx(CFG.ego_row - 10 / CFG.m_per_px, abs=1.5)
        assert c == pytest.approx(CFG.ego_col, abs=1.5)


def test_red_light_lights_red_not_green(rasterizer: BevRasterizer) -> None:
    lane_id, ego = _before_stop_line(rasterizer)
    out = rasterizer.render(state(ego, signals={lane_id: "r"}))
    assert out[channel_index("light_red")].any()
    assert not out[channel_index("light_green")].any()


def _straight_route(ego: EgoState, back: float = 30.0, ahead: float = 80.0) -> np.ndarray:
    d = np.array([math.cos(ego.yaw), math.sin(ego.yaw)])
    p = np.array([ego.x, ego.y])
    return np.array([p - back * d, p + 0.5 * ahead * d, p + ahead * d])


@pytest.mark.parametrize("use_progress", [False, True])
def test_route_drawn_from_ego_on(rasterizer: BevRasterizer, use_progress: bool) -> None:
    ego = make_ego(yaw=1.1)
    route = _straight_route(ego)
    kw = {"route_progress_m": 30.0, "route_length_m": 110.0} if use_progress else {}
    out = rasterizer.render(state(ego, **kw), route)
    ch = out[channel_index("route")]
    assert ch.any()
    assert ch[: CFG.ego_row, CFG.ego_col].all()  # all along the view ahead
    assert not ch[CFG.ego_row + 4 :].any()  # nothing behind the ego
    assert not rasterizer.render(state(ego), None)[channel_index("route")].any()


def test_static_map_cached_in_memory_and_on_disk(grid_net, tmp_path) -> None:
    a = load_static_map(grid_net, 0.4)
    assert load_static_map(grid_net, 0.4) is a
    _MEMORY_CACHE.clear()
    b = load_static_map(grid_net, 0.4, cache_dir=tmp_path)
    assert list(tmp_path.glob("*.npz"))
    _MEMORY_CACHE.clear()
    c = load_static_map(grid_net, 0.4, cache_dir=tmp_path)
    np.testing.assert_array_equal(b.layers, c.layers)
    assert b.origin_xy == c.origin_xy
    assert b.stop_lines.keys() == c.stop_lines.keys()
    for k in b.stop_lines:
        np.testing.assert_allclose(b.stop_lines[k], c.stop_lines[k])
    # stop lines only for vehicle lanes (signalised crossings' walking areas have none)
    assert all(not k.startswith(":") for k in c.stop_lines)


def test_resolution_mismatch_rejected(grid_net) -> None:
    smap = load_static_map(grid_net, 0.4)
    with pytest.raises(ValueError):
        BevRasterizer.from_static_map(smap, RasterConfig(m_per_px=0.5))


def test_other_size_and_resolution(grid_net) -> None:
    cfg = RasterConfig(size_px=64, m_per_px=0.5, ego_row_frac=0.5)
    r = BevRasterizer(grid_net, cfg)
    ego = make_ego()
    out = r.render(state(ego, [actor_at(ego, 10.0, 0.0)]))
    assert out.shape == (len(CHANNELS), 64, 64)
    row, col = centroid(out[VEH])
    assert (row, col) == pytest.approx((32 - 20, 32), abs=0.6)


def test_a_standing_ego_gets_the_frame_a_fresh_rasterizer_draws(grid_net) -> None:
    """Frames of an ego that has not moved reuse its layers (``BevRasterizer._pose``): the other
    actors, lights and a moved ego still come out pixel for pixel as a fresh rasterizer draws
    them."""
    smap = load_static_map(grid_net, CFG.m_per_px)
    reused = BevRasterizer.from_static_map(smap, CFG)
    ego, moved = make_ego(), make_ego(x=51.0, yaw=0.35)
    route = _straight_route(ego)
    lane = next(iter(reused._stop_index))
    along = {"route_progress_m": 30.0, "route_length_m": 110.0}
    frames = [
        state(ego, [actor_at(ego, 10.0, 0.0)], **along),
        state(ego, [actor_at(ego, 8.0, 3.5, actor_id="b")], {lane: "r"}, **along),
        state(ego, [actor_at(ego, 5.0, -2.0, kind="pedestrian")], **along),
        state(moved, [actor_at(moved, 10.0, 0.0)], **along),
        state(moved, [], **{**along, "route_progress_m": 31.0}),
        state(ego, [actor_at(ego, 10.0, 0.0)]),
    ]
    warps = []
    draw_static = reused._draw_static
    reused._draw_static = lambda out, m: (warps.append(1), draw_static(out, m))  # type: ignore[method-assign]
    for k, s in enumerate(frames):
        want = BevRasterizer.from_static_map(smap, CFG).render(s, route)
        np.testing.assert_array_equal(reused.render(s, route), want, err_msg=f"frame {k}")
    assert len(warps) == 4  # frames 1 and 2 reused frame 0's layers
    assert not reused.render(state(ego), None)[channel_index("route")].any()
