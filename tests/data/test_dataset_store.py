from __future__ import annotations

import hashlib
import json
from pathlib import Path

import numpy as np
import pytest
import torch

from defix_sumo.data import (
    BrakeDataset,
    DatasetError,
    DatasetStore,
    DatasetWriter,
    split_by_route,
    split_routes,
)
from defix_sumo.data.synthetic import make_sample, make_synthetic_dataset

META = {
    "source": "autopilot",
    "config": {"town": "t"},
    "routes": ["a", "b", "c"],
    "seeds": [1, 2],
    "reward_terms": ["progress", "collision", "speed"],
}


def _samples(n: int, seed: int = 0, size: int = 16) -> list[dict]:
    rng = np.random.default_rng(seed)
    out = []
    for i in range(n):
        s = make_sample(rng, size=size)
        s.update(
            reward=np.float32(rng.normal()),
            reward_terms=rng.normal(size=3).astype(np.float32),
            hazard=np.uint8(i % 2),
            stuck_hazard=np.uint8(i % 3 == 0),
            route_idx=np.int32(i % 3),
            seed=np.int32(7),
            step=np.int32(i),
            time_s=np.float32(i / 20),
            pose=rng.normal(size=3).astype(np.float32),
            speed=np.float32(i),
            policy_label=np.int16(i % 4),
        )
        out.append(s)
    return out


def _hash_tree(d: Path) -> dict[str, str]:
    return {
        str(p.relative_to(d)): hashlib.sha256(p.read_bytes()).hexdigest()
        for p in sorted(d.rglob("*"))
        if p.is_file()
    }


def test_round_trip_values_equal(tmp_path: Path) -> None:
    samples = _samples(23)
    w = DatasetWriter(tmp_path, "d0", META, shard_size=8)
    for s in samples:
        w.add(s)
    w.close()
    store = DatasetStore(tmp_path)
    assert len(store) == 23 and store.counts == {"d0": 23}
    assert store.raster_shape == (10, 16, 16)
    assert store.reward_terms == ("progress", "collision", "speed")
    assert [n for _, n in store.shard_paths("d0")] == [8, 8, 7]
    for name in samples[0]:
        got = store.read("d0", name)
        want = np.stack([np.asarray(s[name]) for s in samples])
        assert got.dtype == want.dtype or got.dtype == np.dtype(store.field(name).dtype)
        np.testing.assert_array_equal(got, want.astype(got.dtype), err_msg=name)
    assert list(store.route_ids("d0")[:4]) == ["a", "b", "c", "a"]
    p = store.part("d0")
    assert p.source == "autopilot" and p.routes == ("a", "b", "c") and p.closed
    manifest = json.loads((tmp_path / "manifest.json").read_text())
    assert {f["name"] for f in manifest["fields"]} >= {"raster", "policy_label", "reward_terms"}
    # memory-mappable
    arr = store.shard_arrays("d0", "raster")[0]
    assert isinstance(arr, np.memmap)


def test_brake_dataset_reads_normalised_tensors(tmp_path: Path) -> None:
    samples = _samples(10)
    with DatasetWriter(tmp_path, "d0", META, shard_size=4) as w:
        for s in samples:
            w.add(s)
    ds = BrakeDataset(tmp_path)
    assert len(ds) == 10
    raster, target, speed, brake = ds[3]
    assert raster.dtype == torch.float32 and raster.shape == (10, 16, 16)
    torch.testing.assert_close(raster, torch.from_numpy(samples[3]["raster"]).float() / 255)
    torch.testing.assert_close(target, torch.from_numpy(samples[3]["target"]))
    torch.testing.assert_close(speed, torch.from_numpy(samples[3]["speed_hist"]))
    assert float(brake) == float(samples[3]["brake"])
    only_b = BrakeDataset(tmp_path, routes=["b"])
    assert len(only_b) == sum(1 for i in range(10) if i % 3 == 1)
    assert set(only_b.route_ids) == {"b"}
    not_b = BrakeDataset(tmp_path, exclude_routes=["b"])
    assert len(not_b) + len(only_b) == 10


def test_append_part_keeps_d0_bytes(tmp_path: Path) -> None:
    make_synthetic_dataset(tmp_path, "d0", n_routes=3, samples_per_route=10, size=16)
    d0_dir = tmp_path / "parts" / "000_d0"
    before = _hash_tree(d0_dir)
    d0_raster = DatasetStore(tmp_path).read("d0", "raster")
    meta = {"source": "dagger", "routes": ["r0", "r2"], "reward_terms": ["progress", "collision"]}
    with DatasetWriter(tmp_path, "d1", meta, shard_size=4) as w:
        rng = np.random.default_rng(5)
        for i in range(6):
            s = make_sample(rng, size=16)
            s["route_idx"] = np.int32(i % 2)
            w.add(s)
    assert _hash_tree(d0_dir) == before
    store = DatasetStore(tmp_path)
    assert store.counts == {"d0": 30, "d1": 6}
    assert (tmp_path / "parts" / "001_d1").is_dir()
    np.testing.assert_array_equal(store.read("d0", "raster"), d0_raster)
    assert len(BrakeDataset(tmp_path)) == 36
    assert len(BrakeDataset(tmp_path, parts=["d1"])) == 6
    assert store.all_routes() == ["r0", "r1", "r2"]


def test_mismatched_part_meta_rejected(tmp_path: Path) -> None:
    make_synthetic_dataset(tmp_path, "d0", n_routes=1, samples_per_route=2, size=16)
    with pytest.raises(DatasetError, match="raster_channels"):
        DatasetWriter(tmp_path, "d1", {"raster_channels": ["a", "b"]})
    w = DatasetWriter(tmp_path, "d1", {})
    with pytest.raises(DatasetError, match="shape"):
        w.add(make_sample(np.random.default_rng(0), size=8))
    with pytest.raises(DatasetError, match="unknown fields"):
        w.add({**make_sample(np.random.default_rng(0), size=16), "bogus": 1})


def test_killed_writer_keeps_committed_shards_and_resumes(tmp_path: Path) -> None:
    samples = _samples(30)
    w = DatasetWriter(tmp_path, "d0", META, shard_size=4)
    for s in samples[:10]:
        w.add(s)
    w.mark_done("a:1")  # 10 samples committed (shards of 4, 4, 2)
    for s in samples[10:19]:  # 9 more: two full shards written but not committed, 1 buffered
        w.add(s)
    assert w.count == 10 and w.buffered == 9
    del w  # "killed": no close, no flush

    store = DatasetStore(tmp_path)  # manifest still readable and consistent
    assert store.counts == {"d0": 10}
    assert not store.part("d0").closed
    np.testing.assert_array_equal(
        store.read("d0", "step"), np.array([s["step"] for s in samples[:10]])
    )
    assert len(BrakeDataset(tmp_path)) == 10

    w2 = DatasetWriter(tmp_path, "d0", META, shard_size=4)
    assert w2.count == 10 and w2.completed_keys == {"a:1"}
    part_dir = tmp_path / "parts" / "000_d0"
    assert sorted(p.name for p in part_dir.iterdir()) == [
        "shard_00000",
        "shard_00001",
        "shard_00002",
    ]
    for s in samples[10:30]:
        w2.add(s)
    w2.mark_done("b:1")
    w2.close()
    store = DatasetStore(tmp_path)
    assert store.counts == {"d0": 30} and store.part("d0").closed
    np.testing.assert_array_equal(store.read("d0", "step"), np.array([s["step"] for s in samples]))
    assert set(store.part("d0").completed_keys) == {"a:1", "b:1"}
    with pytest.raises(DatasetError, match="resume=False"):
        DatasetWriter(tmp_path, "d0", META, resume=False)
    with pytest.raises(DatasetError, match="routes"):
        DatasetWriter(tmp_path, "d0", {**META, "routes": ["x"]})


def test_exception_in_context_does_not_commit_buffer(tmp_path: Path) -> None:
    samples = _samples(5)
    with pytest.raises(KeyboardInterrupt), DatasetWriter(tmp_path, "d0", META) as w:
        w.add(samples[0])
        w.flush()
        w.add(samples[1])
        raise KeyboardInterrupt
    assert DatasetStore(tmp_path).counts == {"d0": 1}


def test_missing_root_is_a_clear_error(tmp_path: Path) -> None:
    with pytest.raises(DatasetError, match="manifest"):
        DatasetStore(tmp_path / "nope")


def test_split_by_route_holds_out_whole_routes(tmp_path: Path) -> None:
    make_synthetic_dataset(tmp_path, "d0", n_routes=6, samples_per_route=5, size=16)
    train, val, val_routes = split_by_route(tmp_path, 0.34, seed=3)
    assert len(val_routes) == 2
    assert set(val.route_ids) == set(val_routes)
    assert not set(train.route_ids) & set(val_routes)
    assert len(train) + len(val) == 30
    assert split_routes(["x", "y", "z"], 0.5, seed=1) == split_routes(["z", "y", "x"], 0.5, seed=1)
    assert split_routes(["x"], 0.5) == (["x"], [])
