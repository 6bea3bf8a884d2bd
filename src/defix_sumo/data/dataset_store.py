"""An appendable, crash-safe, memory-mappable on-disk dataset of driving samples.

Why this layout: DeFIX aggregates data over rounds (D0 from the autopilot, then DAgger parts D1,
D2, ... appended by later stages), collection runs for hours inside SUMO and may be killed, and
training wants random access to ~10^5 rasters without loading them all. So:

* every *part* (one collection run) lives in its own folder and is never rewritten by later parts,
  so appending D1 leaves D0's bytes untouched;
* a part is a sequence of *shards*, each a folder of plain ``.npy`` arrays (one per field) that
  ``numpy.load(mmap_mode="r")`` maps without copying;
* a shard is written under a temporary name and renamed into place, and ``manifest.json`` (the
  only index readers trust) is replaced atomically with ``os.replace``; a killed writer therefore
  leaves every committed shard intact and the manifest consistent.

Layout (see ``docs/dataset.md``)::

    ROOT/manifest.json
    ROOT/parts/000_d0/shard_00000/{raster,target,speed_hist,brake,...}.npy
    ROOT/parts/001_d1/shard_00000/...

Commit semantics: samples become visible when the writer *commits* them: on ``flush()``,
``mark_done(key)`` and ``close()``. A shard that filled up in between is written to disk but only
listed in the manifest at the next commit, so the samples of an unfinished episode (route/seed
"key") never reach readers; a resumed writer deletes such unlisted shards and reports the
committed keys (``completed_keys``) so the caller can skip the episodes already stored.
"""

from __future__ import annotations

import contextlib
import fcntl
import json
import logging
import os
import re
import shutil
import time
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from defix_sumo.errors import UserError
from defix_sumo.sensors.raster_config import CHANNELS

logger = logging.getLogger(__name__)

FORMAT_NAME = "defix_sumo.dataset"
FORMAT_VERSION = 1
MANIFEST_NAME = "manifest.json"
PARTS_DIR = "parts"

DEFAULT_RASTER_CHANNELS: tuple[str, ...] = CHANNELS
"""Channel names of the default bird's-eye raster (the sensor module is the authority)."""

DEFAULT_SPEED_LEN = 120
"""Speed-history length [steps] (6 s at 20 Hz)."""

REQUIRED_FIELDS = ("raster", "target", "speed_hist", "brake")
"""Fields every sample must carry; all others default to zeros."""

_SHARD_RE = re.compile(r"^shard_(\d{5})$")


class DatasetError(UserError, RuntimeError):
    """The dataset on disk or a sample handed to the writer is inconsistent."""


@dataclass(frozen=True, slots=True)
class FieldSpec:
    """Name, dtype and per-sample shape of one stored array."""

    name: str
    dtype: str
    shape: tuple[int, ...]

    def to_json(self) -> dict[str, Any]:
        """Return the JSON form written to the manifest."""
        return {"name": self.name, "dtype": self.dtype, "shape": list(self.shape)}

    @staticmethod
    def from_json(d: dict[str, Any]) -> FieldSpec:
        """Parse the manifest form."""
        return FieldSpec(str(d["name"]), str(d["dtype"]), tuple(int(s) for s in d["shape"]))


def make_field_specs(
    raster_shape: tuple[int, int, int], n_reward_terms: int, speed_len: int = DEFAULT_SPEED_LEN
) -> tuple[FieldSpec, ...]:
    """Build the per-sample field specs for a raster shape and reward-term count.

    Args:
        raster_shape: ``(C, H, W)`` of the bird's-eye raster.
        n_reward_terms: K, the number of named reward terms stored per sample.
        speed_len: length of the speed history.

    Returns:
        The field specs in storage order.
    """
    c, h, w = (int(v) for v in raster_shape)
    return (
        FieldSpec("raster", "uint8", (c, h, w)),
        FieldSpec("target", "float32", (2,)),
        FieldSpec("speed_hist", "float32", (int(speed_len),)),
        FieldSpec("brake", "uint8", ()),
        FieldSpec("reward", "float32", ()),
        FieldSpec("reward_terms", "float32", (int(n_reward_terms),)),
        FieldSpec("hazard", "uint8", ()),
        FieldSpec("stuck_hazard", "uint8", ()),
        FieldSpec("route_idx", "int32", ()),
        FieldSpec("seed", "int32", ()),
        FieldSpec("step", "int32", ()),
        FieldSpec("time_s", "float32", ()),
        FieldSpec("pose", "float32", (3,)),
        FieldSpec("speed", "float32", ()),
        FieldSpec("policy_label", "int16", ()),
    )


# --------------------------------------------------------------------------------------------
# manifest I/O


def _fsync_dir(path: Path) -> None:
    """Flush a directory entry so a rename survives a power cut (best effort)."""
    try:
        fd = os.open(path, os.O_RDONLY)
    except OSError:
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _write_json_atomic(path: Path, data: dict[str, Any]) -> None:
    """Write JSON to ``path`` via a temp file and ``os.replace`` so readers never see half."""
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1, sort_keys=False)
        f.write("\n")
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)
    _fsync_dir(path.parent)


def _read_manifest(root: Path) -> dict[str, Any] | None:
    path = root / MANIFEST_NAME
    if not path.exists():
        return None
    try:
        with open(path, encoding="utf-8") as f:
            m = json.load(f)
    except (OSError, json.JSONDecodeError) as e:
        raise DatasetError(f"{path}: unreadable manifest ({e})") from e
    if m.get("format") != FORMAT_NAME:
        raise DatasetError(f"{path}: not a {FORMAT_NAME} manifest (format={m.get('format')!r})")
    if int(m.get("version", -1)) > FORMAT_VERSION:
        raise DatasetError(
            f"{path}: format version {m.get('version')} is newer than supported {FORMAT_VERSION}"
        )
    return m


@contextlib.contextmanager
def _locked(root: Path) -> Iterator[None]:
    """Serialise manifest read-modify-write between writers of different parts."""
    root.mkdir(parents=True, exist_ok=True)
    with open(root / ".lock", "a+") as lock:
        fcntl.flock(lock.fileno(), fcntl.LOCK_EX)
        try:
            yield
        finally:
            fcntl.flock(lock.fileno(), fcntl.LOCK_UN)


def _update_manifest(root: Path, fn: Callable[[dict[str, Any] | None], dict[str, Any]]) -> dict:
    """Apply ``fn`` to the current manifest under the lock and write the result atomically."""
    with _locked(root):
        m = fn(_read_manifest(root))
        _write_json_atomic(root / MANIFEST_NAME, m)
        return m


def _to_jsonable(obj: Any) -> Any:
    """Convert numpy scalars/arrays and paths inside part metadata to JSON types."""
    if isinstance(obj, dict):
        return {str(k): _to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [_to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return obj.tolist()
    if isinstance(obj, np.generic):
        return obj.item()
    if isinstance(obj, Path):
        return str(obj)
    return obj


# --------------------------------------------------------------------------------------------
# writer


class DatasetWriter:
    """Append the samples of one part (e.g. D0 or a DAgger round) to a dataset root.

    Opening a part that already exists resumes it: uncommitted shards are deleted, and
    ``count`` / ``completed_keys`` tell the caller what is already stored.

    Args:
        root: dataset root (created if missing).
        part_name: short name of the part, e.g. ``"d0"``; the folder is ``parts/NNN_<name>``.
        meta: part metadata: ``source`` (``"autopilot"``, ``"dagger"``), ``config`` (dict),
            ``routes`` (list of route ids; a sample's ``route_idx`` indexes it), ``seeds``,
            ``raster_channels`` (defaults to :data:`DEFAULT_RASTER_CHANNELS` on a new dataset),
            ``reward_terms`` (names of the K reward terms), optionally ``raster_shape``
            ``(C, H, W)`` and ``speed_len``; any other keys are stored verbatim.
        shard_size: samples per full shard.
        resume: allow opening an existing part; if False an existing part is an error.
    """

    def __init__(
        self,
        root: str | os.PathLike[str],
        part_name: str,
        meta: dict[str, Any] | None = None,
        shard_size: int = 2048,
        resume: bool = True,
    ) -> None:
        if not re.fullmatch(r"[A-Za-z0-9_.-]+", part_name):
            raise ValueError(f"part_name {part_name!r} must match [A-Za-z0-9_.-]+")
        if shard_size < 1:
            raise ValueError("shard_size must be >= 1")
        self.root = Path(root)
        self.part_name = part_name
        self.shard_size = int(shard_size)
        meta = dict(meta or {})
        self._closed = False
        self._specs: tuple[FieldSpec, ...] | None = None
        self._buffers: dict[str, np.ndarray] = {}
        self._n_buf = 0
        self._pending_shards: list[dict[str, Any]] = []
        self._pending_keys: list[str] = []

        m = _read_manifest(self.root)
        existing = None
        if m is not None:
            existing = next((p for p in m["parts"] if p["name"] == part_name), None)
            self._check_dataset_meta(m, meta)
            if m.get("fields"):
                self._specs = tuple(FieldSpec.from_json(f) for f in m["fields"])
        if existing is not None:
            if not resume:
                raise DatasetError(f"{self.root}: part {part_name!r} exists and resume=False")
            for key in ("routes",):
                if key in meta and list(meta[key]) != list(existing.get(key, [])):
                    raise DatasetError(
                        f"{self.root}: resuming part {part_name!r} with different {key!r} "
                        f"({list(meta[key])[:5]}... vs stored {existing.get(key, [])[:5]}...)"
                    )
            self.part_dir = self.root / existing["dir"]
            self._prune_unlisted(existing)
            logger.info(
                "resuming part %s: %d samples, %d completed keys",
                part_name,
                existing["count"],
                len(existing["completed_keys"]),
            )
        else:
            index = len(m["parts"]) if m else 0
            rel_dir = f"{PARTS_DIR}/{index:03d}_{part_name}"
            self.part_dir = self.root / rel_dir
            part = {
                "name": part_name,
                "index": index,
                "dir": rel_dir,
                "source": meta.pop("source", ""),
                "config": meta.pop("config", {}),
                "routes": [str(r) for r in meta.pop("routes", [])],
                "seeds": [int(s) for s in meta.pop("seeds", [])],
                "count": 0,
                "shards": [],
                "completed_keys": [],
                "closed": False,
                "created_unix": time.time(),
                "meta": {},
            }
            ds_meta = {
                "raster_channels": [
                    str(c) for c in meta.pop("raster_channels", DEFAULT_RASTER_CHANNELS)
                ],
                "reward_terms": [str(t) for t in meta.pop("reward_terms", [])],
            }
            raster_shape = meta.pop("raster_shape", None)
            speed_len = int(meta.pop("speed_len", DEFAULT_SPEED_LEN))
            part["meta"] = _to_jsonable(meta)
            part = _to_jsonable(part)
            if self._specs is None and raster_shape is not None:
                self._specs = make_field_specs(
                    tuple(raster_shape), len(ds_meta["reward_terms"]), speed_len
                )

            def add_part(cur: dict[str, Any] | None) -> dict[str, Any]:
                if cur is None:
                    cur = {
                        "format": FORMAT_NAME,
                        "version": FORMAT_VERSION,
                        "fields": [],
                        **ds_meta,
                        "parts": [],
                    }
                if any(p["name"] == part_name for p in cur["parts"]):
                    raise DatasetError(f"{self.root}: part {part_name!r} created concurrently")
                part["index"] = len(cur["parts"])
                part["dir"] = f"{PARTS_DIR}/{part['index']:03d}_{part_name}"
                if self._specs is not None and not cur["fields"]:
                    cur["fields"] = [s.to_json() for s in self._specs]
                cur["parts"].append(part)
                return cur

            m = _update_manifest(self.root, add_part)
            self.part_dir = self.root / part["dir"]
            self.part_dir.mkdir(parents=True, exist_ok=True)
            existing = part
        self._count = int(existing["count"])
        self._completed = list(existing["completed_keys"])
        self._next_shard = 1 + max(
            (int(_SHARD_RE.match(s["dir"]).group(1)) for s in existing["shards"]),  # type: ignore[union-attr]
            default=-1,
        )
        assert m is not None
        self._manifest: dict[str, Any] = m
        if self._specs is not None:
            self._alloc()

    # -- inspection ------------------------------------------------------------------------

    @property
    def count(self) -> int:
        """Samples committed to this part (visible to readers)."""
        return self._count

    @property
    def buffered(self) -> int:
        """Samples added but not yet committed."""
        return self._n_buf + sum(s["count"] for s in self._pending_shards)

    @property
    def completed_keys(self) -> set[str]:
        """Episode keys (e.g. ``"route_id:seed"``) whose samples are all committed."""
        return set(self._completed)

    @property
    def routes(self) -> list[str]:
        """The part's routes list (``route_idx`` indexes it)."""
        return list(self._part()["routes"])

    # -- writing ---------------------------------------------------------------------------

    def add(self, sample: dict[str, Any]) -> None:
        """Buffer one sample; writes a shard (not yet committed) when the buffer is full.

        Args:
            sample: field name → value. ``raster``, ``target``, ``speed_hist`` and ``brake`` are
                required; missing optional fields are stored as zeros; unknown names raise.
        """
        self._check_open()
        if self._specs is None:
            raster = np.asarray(sample["raster"])
            if raster.ndim != 3:
                raise DatasetError(f"raster must be [C, H, W], got shape {raster.shape}")
            k = len(self._manifest["reward_terms"])
            speed_len = int(np.asarray(sample["speed_hist"]).shape[0])
            self._specs = make_field_specs(raster.shape, k, speed_len)  # type: ignore[arg-type]
            self._alloc()
        missing = [f for f in REQUIRED_FIELDS if f not in sample]
        if missing:
            raise DatasetError(f"sample lacks required fields {missing}")
        unknown = set(sample) - set(self._buffers)
        if unknown:
            raise DatasetError(f"sample has unknown fields {sorted(unknown)}")
        i = self._n_buf
        for spec in self._specs:
            buf = self._buffers[spec.name]
            if spec.name in sample:
                value = np.asarray(sample[spec.name])
                if value.shape != spec.shape:
                    raise DatasetError(
                        f"field {spec.name!r}: shape {value.shape} != expected {spec.shape}"
                    )
                buf[i] = value
            else:
                buf[i] = 0
        self._n_buf += 1
        if self._n_buf >= self.shard_size:
            self._write_buffer()

    def flush(self) -> None:
        """Write buffered samples and commit them (make them visible in the manifest)."""
        self._check_open()
        self._commit()

    def mark_done(self, key: str) -> None:
        """Commit all buffered samples and record ``key`` (an episode) as completed.

        Call it after the last sample of an episode; a resumed writer then reports the key in
        :attr:`completed_keys`, so the caller skips that episode instead of duplicating it.
        """
        self._check_open()
        self._pending_keys.append(str(key))
        self._commit()

    def close(self) -> None:
        """Commit the buffer and mark the part closed; idempotent."""
        if self._closed:
            return
        self._commit(closed=True)
        self._closed = True
        self._buffers = {}

    def __enter__(self) -> DatasetWriter:
        return self

    def __exit__(self, exc_type: object, exc: object, tb: object) -> None:
        # On an exception keep committed data only: the unfinished episode must be redone.
        if exc_type is None:
            self.close()
        else:
            self._closed = True

    # -- internals -------------------------------------------------------------------------

    def _check_open(self) -> None:
        if self._closed:
            raise DatasetError(f"writer for part {self.part_name!r} is closed")

    def _check_dataset_meta(self, m: dict[str, Any], meta: dict[str, Any]) -> None:
        for key in ("raster_channels", "reward_terms"):
            if key in meta and [str(v) for v in meta[key]] != list(m.get(key, [])):
                raise DatasetError(
                    f"{self.root}: part {self.part_name!r} has {key}={list(meta[key])} but the "
                    f"dataset has {m.get(key)}"
                )
        if "raster_shape" in meta and m.get("fields"):
            specs = {f["name"]: f for f in m["fields"]}
            if list(meta["raster_shape"]) != list(specs["raster"]["shape"]):
                raise DatasetError(
                    f"{self.root}: raster_shape {list(meta['raster_shape'])} != dataset "
                    f"{specs['raster']['shape']}"
                )

    def _part(self) -> dict[str, Any]:
        return next(p for p in self._manifest["parts"] if p["name"] == self.part_name)

    def _alloc(self) -> None:
        assert self._specs is not None
        self._buffers = {
            s.name: np.zeros((self.shard_size, *s.shape), dtype=np.dtype(s.dtype))
            for s in self._specs
        }

    def _prune_unlisted(self, part: dict[str, Any]) -> None:
        """Delete shard folders a killed writer left behind without committing them."""
        listed = {s["dir"] for s in part["shards"]}
        if not self.part_dir.exists():
            return
        for child in self.part_dir.iterdir():
            if child.name not in listed:
                logger.warning("removing uncommitted %s", child)
                shutil.rmtree(child) if child.is_dir() else child.unlink()

    def _write_buffer(self) -> None:
        """Write the buffer as a new shard folder (temp name → rename); not yet committed."""
        n = self._n_buf
        if n == 0:
            return
        name = f"shard_{self._next_shard:05d}"
        final = self.part_dir / name
        tmp = self.part_dir / f".{name}.tmp-{os.getpid()}"
        if tmp.exists():
            shutil.rmtree(tmp)
        tmp.mkdir(parents=True)
        for fname, buf in self._buffers.items():
            with open(tmp / f"{fname}.npy", "wb") as f:
                np.save(f, np.ascontiguousarray(buf[:n]))
                f.flush()
                os.fsync(f.fileno())
        if final.exists():  # left over from a crash between rename and commit
            shutil.rmtree(final)
        os.rename(tmp, final)
        _fsync_dir(self.part_dir)
        self._pending_shards.append({"dir": name, "count": n})
        self._next_shard += 1
        self._n_buf = 0

    def _commit(self, closed: bool = False) -> None:
        self._write_buffer()
        shards = list(self._pending_shards)
        keys = list(self._pending_keys)
        if not shards and not keys and not closed:
            return
        specs = self._specs

        def apply(cur: dict[str, Any] | None) -> dict[str, Any]:
            if cur is None:
                raise DatasetError(f"{self.root}: manifest vanished while writing")
            if specs is not None and not cur["fields"]:
                cur["fields"] = [s.to_json() for s in specs]
            part = next(p for p in cur["parts"] if p["name"] == self.part_name)
            part["shards"].extend(shards)
            part["count"] = int(part["count"]) + sum(s["count"] for s in shards)
            done = part["completed_keys"]
            done.extend(k for k in keys if k not in done)
            part["closed"] = bool(closed)
            return cur

        self._manifest = _update_manifest(self.root, apply)
        part = self._part()
        self._count = int(part["count"])
        self._completed = list(part["completed_keys"])
        self._pending_shards.clear()
        self._pending_keys.clear()


# --------------------------------------------------------------------------------------------
# reader


@dataclass(frozen=True, slots=True)
class PartInfo:
    """One part as listed in the manifest."""

    name: str
    index: int
    dir: str
    source: str
    routes: tuple[str, ...]
    seeds: tuple[int, ...]
    count: int
    shards: tuple[tuple[str, int], ...]
    """(shard folder, sample count) in order."""
    completed_keys: tuple[str, ...]
    closed: bool
    config: dict[str, Any]
    meta: dict[str, Any]


class DatasetStore:
    """Read-only view of a dataset root: parts, counts and memory-mapped field arrays.

    Args:
        root: dataset root containing ``manifest.json``.
    """

    def __init__(self, root: str | os.PathLike[str]) -> None:
        self.root = Path(root)
        m = _read_manifest(self.root)
        if m is None:
            raise DatasetError(f"{self.root}: no {MANIFEST_NAME} (not a dataset root?)")
        self.manifest = m
        self.fields: tuple[FieldSpec, ...] = tuple(FieldSpec.from_json(f) for f in m["fields"])
        self.raster_channels: tuple[str, ...] = tuple(m.get("raster_channels", ()))
        self.reward_terms: tuple[str, ...] = tuple(m.get("reward_terms", ()))
        self.parts: tuple[PartInfo, ...] = tuple(
            PartInfo(
                name=p["name"],
                index=int(p["index"]),
                dir=p["dir"],
                source=p.get("source", ""),
                routes=tuple(p.get("routes", ())),
                seeds=tuple(int(s) for s in p.get("seeds", ())),
                count=int(p["count"]),
                shards=tuple((s["dir"], int(s["count"])) for s in p["shards"]),
                completed_keys=tuple(p.get("completed_keys", ())),
                closed=bool(p.get("closed", False)),
                config=p.get("config", {}),
                meta=p.get("meta", {}),
            )
            for p in m["parts"]
        )

    def __len__(self) -> int:
        return sum(p.count for p in self.parts)

    @property
    def counts(self) -> dict[str, int]:
        """Committed samples per part name."""
        return {p.name: p.count for p in self.parts}

    @property
    def raster_shape(self) -> tuple[int, int, int]:
        """``(C, H, W)`` of the stored rasters."""
        spec = self.field("raster")
        return spec.shape  # type: ignore[return-value]

    def field(self, name: str) -> FieldSpec:
        """Return the spec of field ``name``."""
        for f in self.fields:
            if f.name == name:
                return f
        raise KeyError(f"no field {name!r}; fields: {[f.name for f in self.fields]}")

    def part(self, name_or_index: str | int) -> PartInfo:
        """Look a part up by name or index."""
        for p in self.parts:
            if p.name == name_or_index or p.index == name_or_index:
                return p
        raise KeyError(f"{self.root}: no part {name_or_index!r}; parts: {self.counts}")

    def shard_paths(self, part: str | int) -> list[tuple[Path, int]]:
        """Return ``(shard folder, count)`` for every committed shard of a part."""
        p = self.part(part)
        return [(self.root / p.dir / d, n) for d, n in p.shards]

    def shard_arrays(self, part: str | int, name: str) -> list[np.ndarray]:
        """Memory-map field ``name`` of every shard of a part (no copy)."""
        self.field(name)
        return [np.load(d / f"{name}.npy", mmap_mode="r") for d, _ in self.shard_paths(part)]

    def read(self, part: str | int, name: str) -> np.ndarray:
        """Return field ``name`` of a whole part as one in-memory array (copies)."""
        spec = self.field(name)
        arrays = self.shard_arrays(part, name)
        if not arrays:
            return np.zeros((0, *spec.shape), dtype=np.dtype(spec.dtype))
        return np.concatenate(arrays, axis=0)

    def route_ids(self, part: str | int) -> np.ndarray:
        """Return the route id (string) of every sample of a part, via ``route_idx``."""
        p = self.part(part)
        idx = self.read(part, "route_idx")
        if len(idx) and (idx.min() < 0 or idx.max() >= len(p.routes)):
            raise DatasetError(
                f"{self.root}: part {p.name!r} has route_idx outside its {len(p.routes)} routes"
            )
        return np.asarray(p.routes, dtype=object)[idx] if len(idx) else np.zeros(0, dtype=object)

    def all_routes(self, parts: list[str | int] | None = None) -> list[str]:
        """Sorted distinct route ids over the given parts (all parts by default)."""
        sel = self.parts if parts is None else [self.part(p) for p in parts]
        routes: set[str] = set()
        for p in sel:
            routes.update(str(r) for r in set(self.route_ids(p.name).tolist()))
        return sorted(routes)
