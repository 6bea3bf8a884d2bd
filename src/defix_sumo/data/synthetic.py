"""Synthetic brake datasets for tests and smoke runs, without SUMO.

The rule is learnable but not trivial: brake = 1 iff the ``vehicles`` channel has pixels inside a
box ahead of the ego (the ego sits at the raster's lower centre, facing up). Other channels get
random clutter so the net has to pick the right channel and place.
"""

from __future__ import annotations

import os
from collections.abc import Sequence
from typing import Any

import numpy as np

from defix_sumo.data.dataset_store import DEFAULT_RASTER_CHANNELS, DatasetWriter


def brake_box(size: int) -> tuple[slice, slice]:
    """Rows and columns of the "ahead of the ego" box in a ``size × size`` raster."""
    return slice(size // 4, (3 * size) // 4), slice((3 * size) // 8, (5 * size) // 8)


def make_sample(
    rng: np.random.Generator,
    size: int = 32,
    channels: Sequence[str] = DEFAULT_RASTER_CHANNELS,
    speed_len: int = 120,
    brake: bool | None = None,
) -> dict[str, Any]:
    """Draw one synthetic sample (``raster``, ``target``, ``speed_hist``, ``brake``).

    Args:
        rng: random generator.
        size: raster side [px].
        channels: channel names; must contain ``"vehicles"``.
        speed_len: speed-history length.
        brake: force the label (None = random, about half).
    """
    c = len(channels)
    veh = list(channels).index("vehicles")
    raster = np.zeros((c, size, size), dtype=np.uint8)
    for ch in range(c):
        if ch != veh and rng.random() < 0.5:
            r0, c0 = rng.integers(0, size - 4, size=2)
            raster[ch, r0 : r0 + 4, c0 : c0 + rng.integers(2, size // 2)] = 255
    if brake is None:
        brake = bool(rng.random() < 0.5)
    rows, cols = brake_box(size)
    blob = max(2, size // 16)
    if brake:
        r = rng.integers(rows.start, rows.stop - blob + 1)
        q = rng.integers(cols.start, cols.stop - blob + 1)
        raster[veh, r : r + blob, q : q + blob] = 255
    for _ in range(int(rng.integers(0, 3))):  # distractor vehicles outside the box
        while True:
            r, q = rng.integers(0, size - blob + 1, size=2)
            inside = (r + blob > rows.start and r < rows.stop) and (
                q + blob > cols.start and q < cols.stop
            )
            if not inside:
                break
        raster[veh, r : r + blob, q : q + blob] = 255
    ego_r = (3 * size) // 4
    raster[list(channels).index("ego"), ego_r : ego_r + blob, size // 2 - 1 : size // 2 + 1] = 255
    target = np.array([rng.uniform(4.0, 12.0), rng.uniform(-2.0, 2.0)], dtype=np.float32)
    speed = np.clip(np.cumsum(rng.normal(0.0, 0.1, speed_len)) + rng.uniform(0, 8), 0, 15).astype(
        np.float32
    )
    return {"raster": raster, "target": target, "speed_hist": speed, "brake": np.uint8(brake)}


def make_synthetic_dataset(
    root: str | os.PathLike[str],
    part_name: str = "d0",
    n_routes: int = 4,
    samples_per_route: int = 32,
    size: int = 32,
    seed: int = 0,
    shard_size: int = 64,
    reward_terms: Sequence[str] = ("progress", "collision"),
) -> DatasetWriter:
    """Write one closed part of synthetic samples (routes ``r0``, ``r1``, ...).

    Returns:
        The (closed) writer, for its ``count`` and ``routes``.
    """
    rng = np.random.default_rng(seed)
    routes = [f"r{i}" for i in range(n_routes)]
    meta = {
        "source": "synthetic",
        "config": {"size": size, "seed": seed},
        "routes": routes,
        "seeds": [seed],
        "raster_channels": list(DEFAULT_RASTER_CHANNELS),
        "reward_terms": list(reward_terms),
    }
    w = DatasetWriter(root, part_name, meta, shard_size=shard_size)
    k = len(reward_terms)
    for ri, route in enumerate(routes):
        for step in range(samples_per_route):
            s = make_sample(rng, size=size)
            s.update(
                route_idx=np.int32(ri),
                seed=np.int32(seed),
                step=np.int32(step),
                time_s=np.float32(step * 0.05),
                reward=np.float32(rng.normal()),
                reward_terms=rng.normal(size=k).astype(np.float32),
                pose=rng.normal(size=3).astype(np.float32),
                speed=np.float32(s["speed_hist"][-1]),
            )
            w.add(s)
        w.mark_done(f"{route}:{seed}")
    w.close()
    return w
