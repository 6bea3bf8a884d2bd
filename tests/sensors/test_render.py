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
