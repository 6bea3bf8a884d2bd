from __future__ import annotations

import cv2
import numpy as np

from defix_sumo.sensors import CHANNELS, PALETTE, channel_index, colorize, encode_png, save_png


def sample() -> np.ndarray:
    r = np.zeros((len(CHANNELS), 32, 48), dtype=np.uint8)
    r[channel_index("road")] = 255
    r[channel_index("light_red"), 5, 5] = 255
    r[channel_index("vehicles"), 10:12, 10:14] = 255
    return r


def test_colorize_shape_dtype_and_palette() -> None:
    img = colorize(sample(), CHANNELS)
    assert img.shape == (32, 48, 3) and img.dtype == np.uint8
    assert tuple(img[5, 5]) == PALETTE["light_red"]
    assert tuple(img[10, 10]) == PALETTE["vehicles"]
    assert tuple(img[0, 0]) == PALETTE["road"]


def test_encode_png_is_rgb_correct(tmp_path) -> None:
    data = encode_png(sample())
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    bgr = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_COLOR)
    np.testing.assert_array_equal(cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB), colorize(sample()))
    path = save_png(tmp_path / "sub" / "x.png", sample())
    assert path.read_bytes() == data


def _paint_channel_by_channel(raster: np.ndarray, names: tuple[str, ...]) -> np.ndarray:
    """Reference painter: ground layers, then lane markings, then the rest, each over the last."""
    from defix_sumo.sensors.render import BACKGROUND_RGB

    ground = [k for k, n in enumerate(names) if n in ("road", "sidewalks_crosswalks")]
    marks = [k for k, n in enumerate(names) if n == "lane_boundaries"]
    rest = [k for k in range(len(names)) if k not in ground + marks]
    img = np.empty((*raster.shape[1:], 3), np.uint8)
    img[:] = BACKGROUND_RGB
    for k in ground + marks + rest:
        img[raster[k] > 127] = PALETTE.get(names[k], (255, 255, 255))
    return img


def test_colorize_paints_in_layer_order_on_random_rasters() -> None:
    rng = np.random.default_rng(0)
    for names in (tuple(CHANNELS), ("vehicles", "mystery", "road", "lane_boundaries")):
        for density in (0.0, 0.05, 0.5, 1.0):
            raster = (rng.random((len(names), 24, 20)) < density) * rng.integers(
                100, 256, (len(names), 24, 20)
            )
            raster = raster.astype(np.uint8)
            np.testing.assert_array_equal(
                colorize(raster, names), _paint_channel_by_channel(raster, names)
            )
    markings = np.zeros((len(CHANNELS), 4, 4), np.uint8)
    markings[channel_index("sidewalks_crosswalks")] = 255
    markings[channel_index("lane_boundaries"), 0, 0] = 255
    assert tuple(colorize(markings)[0, 0]) == PALETTE["lane_boundaries"]
    assert tuple(colorize(markings)[1, 1]) == PALETTE["sidewalks_crosswalks"]
