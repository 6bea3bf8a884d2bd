"""PyTorch view of a :mod:`~defix_sumo.data.dataset_store` dataset for the IL brake net.

Why a separate class: training reads a few fields of every sample in random order; mapping the
shard arrays lazily (per process, so DataLoader workers each map their own) keeps memory flat and
startup instant even for D0+D1+D2 together. Validation is split *by route*, not by frame:
neighbouring frames of one episode are near-duplicates, so a frame split would overstate
generalisation.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Iterable, Sequence
from pathlib import Path

import numpy as np
import torch
from torch.utils.data import Dataset

from defix_sumo.data.dataset_store import DatasetError, DatasetStore

logger = logging.getLogger(__name__)

_FIELDS = ("raster", "target", "speed_hist", "brake")


class BrakeDataset(Dataset):
    """Samples ``(raster, target, speed_hist, brake)`` for training the brake classifier.

    ``raster`` comes back as float32 ``[C, H, W]`` scaled to ``[0, 1]`` (uint8 / 255); ``target``
    ([m], ego frame) and ``speed_hist`` ([m/s]) are raw: :class:`~defix_sumo.agents.il_net.BrakeNet`
    scales them itself so that the agent feeds sensor values unchanged. ``brake`` is float32 0/1.

    Args:
        root: dataset root.
        parts: part names or indices to include (all by default).
        routes: keep only samples of these route ids.
        exclude_routes: drop samples of these route ids (applied after ``routes``).
    """

    def __init__(
        self,
        root: str | os.PathLike[str],
        parts: Sequence[str | int] | None = None,
        routes: Iterable[str] | None = None,
        exclude_routes: Iterable[str] | None = None,
    ) -> None:
        self.root = Path(root)
        store = DatasetStore(self.root)
        self.raster_channels = store.raster_channels
        self.raster_shape = store.raster_shape
        self.speed_len = store.field("speed_hist").shape[0]
        sel = store.parts if parts is None else [store.part(p) for p in parts]
        keep = None if routes is None else {str(r) for r in routes}
        drop = set() if exclude_routes is None else {str(r) for r in exclude_routes}

        self._shard_dirs: list[Path] = []
        shard_of: list[np.ndarray] = []
        row_of: list[np.ndarray] = []
        route_of: list[np.ndarray] = []
        labels: list[np.ndarray] = []
        for p in sel:
            routes_arr = np.asarray(p.routes, dtype=object)
            for (shard_dir, _n), ridx, brake in zip(
                store.shard_paths(p.name),
                store.shard_arrays(p.name, "route_idx"),
                store.shard_arrays(p.name, "brake"),
                strict=True,
            ):
                ridx = np.asarray(ridx)
                if len(ridx) and (ridx.min() < 0 or ridx.max() >= len(routes_arr)):
                    raise DatasetError(f"{shard_dir}: route_idx outside part {p.name!r} routes")
                rid = routes_arr[ridx] if len(routes_arr) else np.full(len(ridx), "", object)
                mask = np.ones(len(ridx), dtype=bool)
                if keep is not None:
                    mask &= np.isin(rid, list(keep))
                if drop:
                    mask &= ~np.isin(rid, list(drop))
                rows = np.nonzero(mask)[0]
                if len(rows) == 0:
                    continue
                shard_of.append(np.full(len(rows), len(self._shard_dirs), dtype=np.int32))
                row_of.append(rows.astype(np.int64))
                route_of.append(rid[rows])
                labels.append(np.asarray(brake)[rows].astype(np.uint8))
                self._shard_dirs.append(shard_dir)
        cat = np.concatenate
        self._shard_of = cat(shard_of) if shard_of else np.zeros(0, np.int32)
        self._row_of = cat(row_of) if row_of else np.zeros(0, np.int64)
        self.route_ids: np.ndarray = cat(route_of) if route_of else np.zeros(0, object)
        """Route id of every selected sample."""
        self.labels: np.ndarray = cat(labels) if labels else np.zeros(0, np.uint8)
        """Expert brake label (0/1) of every selected sample (for class weights, metrics)."""
        self._maps: dict[int, dict[str, np.ndarray]] = {}
        self._mem: dict[str, np.ndarray] | None = None

    def preload(self) -> BrakeDataset:
        """Read every selected sample into RAM, shard by shard (sequential reads).

        Random access to memory-mapped shards costs a page fault per sample, which on a slow
        disk made training ~30× slower than the network itself; D0+D1+D2 at the default scale
        is ~4 GB of uint8 rasters, which fits. Rasters stay uint8 in memory and in batches
        (the net scales uint8 input by 1/255 itself), so a batch moves 4× fewer bytes.
        """
        chunks: dict[str, list[np.ndarray]] = {f: [] for f in _FIELDS}
        for shard in range(len(self._shard_dirs)):
            rows = self._row_of[self._shard_of == shard]
            arrs = self._arrays(shard)
            for f in _FIELDS:
                chunks[f].append(np.asarray(arrs[f])[rows])
        self._mem = {
            f: (np.concatenate(v) if v else np.zeros((0,), np.float32)) for f, v in chunks.items()
        }
        self._maps = {}
        return self

    def __len__(self) -> int:
        return len(self._row_of)

    def __getstate__(self) -> dict:
        # Memmaps are re-opened in each DataLoader worker instead of pickled.
        state = self.__dict__.copy()
        state["_maps"] = {}
        return state

    def _arrays(self, shard: int) -> dict[str, np.ndarray]:
        arrs = self._maps.get(shard)
        if arrs is None:
            d = self._shard_dirs[shard]
            arrs = {f: np.load(d / f"{f}.npy", mmap_mode="r") for f in _FIELDS}
            self._maps[shard] = arrs
        return arrs

    def __getitem__(self, i: int) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor, torch.Tensor]:
        """Return ``(raster [C,H,W], target [2], speed_hist [L], brake [])``.

        The raster is float in [0, 1], or uint8 after :meth:`preload`.
        """
        if i < 0:
            i += len(self)
        if self._mem is not None:
            m = self._mem
            return (
                torch.from_numpy(m["raster"][i]),
                torch.from_numpy(m["target"][i].astype(np.float32)),
                torch.from_numpy(m["speed_hist"][i].astype(np.float32)),
                torch.tensor(float(m["brake"][i]), dtype=torch.float32),
            )
        arrs = self._arrays(int(self._shard_of[i]))
        r = int(self._row_of[i])
        raster = torch.from_numpy(np.array(arrs["raster"][r], dtype=np.float32))
        raster.mul_(1.0 / 255.0)
        target = torch.from_numpy(np.array(arrs["target"][r], dtype=np.float32))
        speed = torch.from_numpy(np.array(arrs["speed_hist"][r], dtype=np.float32))
        brake = torch.tensor(float(arrs["brake"][r]), dtype=torch.float32)
        return raster, target, speed, brake


def split_routes(
    routes: Sequence[str], val_fraction: float, seed: int = 0
) -> tuple[list[str], list[str]]:
    """Hold out a random ``val_fraction`` of routes (at least one, never all) for validation.

    Args:
        routes: distinct route ids.
        val_fraction: share of routes for validation; 0 gives no validation routes.
        seed: seed of the shuffle, so the split is reproducible.

    Returns:
        ``(train_routes, val_routes)``, each sorted.
    """
    routes = sorted({str(r) for r in routes})
    if not 0.0 <= val_fraction < 1.0:
        raise ValueError(f"val_fraction must be in [0, 1), got {val_fraction}")
    if val_fraction == 0.0 or len(routes) < 2:
        if val_fraction > 0.0:
            logger.warning("only %d route(s): no validation split", len(routes))
        return routes, []
    n_val = min(len(routes) - 1, max(1, round(val_fraction * len(routes))))
    perm = np.random.default_rng(seed).permutation(len(routes))
    val = sorted(routes[i] for i in perm[:n_val])
    train = sorted(set(routes) - set(val))
    return train, val


def split_by_route(
    root: str | os.PathLike[str],
    val_fraction: float,
    seed: int = 0,
    parts: Sequence[str | int] | None = None,
) -> tuple[BrakeDataset, BrakeDataset, list[str]]:
    """Build train/validation :class:`BrakeDataset` s with whole routes held out.

    Returns:
        ``(train_set, val_set, val_routes)``; ``val_set`` is empty when no routes are held out.
    """
    store = DatasetStore(root)
    _, val_routes = split_routes(
        store.all_routes(None if parts is None else list(parts)), val_fraction, seed
    )
    train = BrakeDataset(root, parts=parts, exclude_routes=val_routes)
    val = BrakeDataset(root, parts=parts, routes=val_routes)
    return train, val, val_routes
