"""Route results stored under the digest of everything that decides them, reused across runs.

A route run is a pure function of its inputs: the agent (its spec and the bytes of every file
the spec names), the episode config, the route file's and the network's bytes, the seed, what
the run keeps (its MCAP log, its classifier states), and the code that moves the simulation and
the agent. :func:`job_digest` hashes all of them; :class:`EvalCache` keeps each finished run under
that digest. So a baseline row whose inputs have not changed is not driven again in another run
directory, and a change to any input (one byte of a checkpoint, one config value, another SUMO)
names another entry and drives it again.

"The code" is :func:`code_version`: the package version, a digest of the sources of every
package a drive imports (:data:`DRIVE_PACKAGES`), and the versions of the libraries that compute
it (SUMO, torch, numpy, ONNX Runtime). A stored run carries its key, so a folder of entries can be
audited; an entry that does not read back is a miss, never an error: the run is driven again.
"""

from __future__ import annotations

import hashlib
import json
import logging
import os
import shutil
import tempfile
from dataclasses import dataclass
from functools import cache
from importlib import metadata
from pathlib import Path
from typing import Any

from defix_sumo.io_utils import atomic_write_json, read_json

logger = logging.getLogger(__name__)

CACHE_ENV = "DEFIX_SUMO_EVAL_CACHE"
"""Overrides where ``auto`` puts the cache; ``off`` turns it off (the test suite sets this)."""

DRIVE_PACKAGES = ("agents", "control", "metrics", "record", "runtime", "sensors", "sim")
"""Sub-packages whose sources decide a drive: everything the episode and the agents import
(``tests/test_layers.py`` keeps them from importing anything else of the package)."""

DRIVE_MODULES = ("config.py", "errors.py", "io_utils.py")
"""Top-level modules those packages import."""

ARTIFACTS = {"log": "log.mcap", "samples": "samples.npz"}
"""A stored run's files besides its result, by role."""

_CHUNK = 1 << 20  # bytes read at a time when hashing a file


def default_cache_dir() -> Path | None:
    """Where ``auto`` keeps results: ``$DEFIX_SUMO_EVAL_CACHE``, else the user cache folder.

    ``None`` when the variable says ``off`` (or is set empty).
    """
    value = os.environ.get(CACHE_ENV)
    if value is not None:
        return None if value.strip().lower() in ("", "off", "none", "0") else Path(value)
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "defix_sumo" / "evaluations"


def resolve_cache_dir(setting: str) -> Path | None:
    """A config's ``eval_cache`` value as a folder, or ``None`` for ``off``.

    ``auto`` is :func:`default_cache_dir`; anything else is a folder.
    """
    if setting == "auto":
        return default_cache_dir()
    if setting.strip().lower() in ("", "off"):
        return None
    return Path(setting).expanduser()


def _package_version(name: str) -> str | None:
    try:
        return metadata.version(name)
    except metadata.PackageNotFoundError:
        return None


@cache
def code_version() -> dict[str, str | None]:
    """The code a drive runs: package version, sources digest, and the numeric libraries."""
    import numpy
    import torch

    import defix_sumo

    root = Path(defix_sumo.__file__).parent
    sources = hashlib.sha256()
    files = [root / m for m in DRIVE_MODULES]
    for package in DRIVE_PACKAGES:
        files += sorted((root / package).rglob("*.py"))
    for path in files:
        sources.update(path.relative_to(root).as_posix().encode() + b"\0")
        sources.update(path.read_bytes() + b"\0")
    try:
        import onnxruntime

        ort: str | None = onnxruntime.__version__
    except ImportError:
        ort = None
    return {
        "defix_sumo": defix_sumo.__version__,
        "world": sources.hexdigest(),
        "sumo": _package_version("eclipse-sumo") or _package_version("libsumo"),
        "torch": torch.__version__,
        "numpy": numpy.__version__,
        "onnxruntime": ort,
    }


@cache
def _file_digest(path: str, size: int, mtime_ns: int) -> str:
    """sha256 of a file (memoised on its size and modification time)."""
    h = hashlib.sha256()
    with open(path, "rb") as f:
        while chunk := f.read(_CHUNK):
            h.update(chunk)
    return h.hexdigest()


def file_digest(path: Path) -> str:
    """sha256 of a file's bytes."""
    st = path.stat()
    return _file_digest(str(path.resolve()), st.st_size, st.st_mtime_ns)


def path_digest(path: Path) -> str:
    """sha256 of a file, or of a folder's files (names and bytes, in name order)."""
    if path.is_file():
        return file_digest(path)
    h = hashlib.sha256()
    for f in sorted(p for p in path.rglob("*") if p.is_file() and "__pycache__" not in p.parts):
        h.update(f.relative_to(path).as_posix().encode() + b"\0" + file_digest(f).encode())
    return h.hexdigest()


@cache
def _checkpoint_key(path: str, size: int, mtime_ns: int) -> str:
    from defix_sumo.agents.checkpoint import checkpoint_fingerprint

    return checkpoint_fingerprint(path)


def _library_key(root: Path) -> dict[str, Any]:
    """A policy library by what drives: its policies and IL, and the classifier inside it."""
    from defix_sumo.agents.defix_agent import library_il_checkpoint
    from defix_sumo.agents.policy_library import PolicyLibrary

    il = library_il_checkpoint(root)
    classifier = root / "classifier" / "best.pt"
    return {
        "library": PolicyLibrary(root).fingerprint(),
        "il": _path_key(il) if il.is_file() else None,
        "classifier": _path_key(classifier) if classifier.is_file() else None,
    }


def _path_key(path: Path) -> dict[str, Any]:
    """A file or folder an agent reads, by what in it decides a drive.

    A checkpoint by :func:`~defix_sumo.agents.checkpoint.checkpoint_fingerprint` (its
    weights and settings, not the training records in it), a policy library by
    :func:`_library_key`, anything else by its bytes.
    """
    if path.is_dir() and (path / "manifest.json").is_file():
        return _library_key(path)
    if path.is_file() and path.suffix == ".pt":
        from defix_sumo.errors import CheckpointError

        st = path.stat()
        try:
            return {"checkpoint": _checkpoint_key(str(path.resolve()), st.st_size, st.st_mtime_ns)}
        except CheckpointError:
            pass  # not one of ours: its bytes
    return {"sha256": path_digest(path)}


def _value_key(value: object) -> object:
    """An agent option as it enters the key: a path that exists by its contents."""
    if isinstance(value, str | os.PathLike) and str(value) and Path(value).exists():
        return _path_key(Path(value))
    return value if isinstance(value, int | float | bool | type(None)) else str(value)


def agent_key(spec: Any) -> dict[str, Any]:
    """An :class:`~defix_sumo.agents.registry.AgentSpec` with every file it names as a digest.

    An ``rl`` agent from a library is keyed by the one policy it drives.
    """
    options = dict(spec.options)
    library, policy = options.get("library"), options.get("policy")
    if spec.kind == "rl" and not spec.checkpoint and library and policy:
        from defix_sumo.agents.policy_library import PolicyLibrary

        return {
            "kind": spec.kind,
            "checkpoint": None,
            # the one policy it drives: the library's others change as the loop keeps and
            # rejects, the ``rl`` baseline row (the first policy alone) does not
            "policy": PolicyLibrary(str(library)).policy_key(str(policy)),
            "options": [
                [str(k), _value_key(v)] for k, v in spec.options if k not in ("library", "policy")
            ],
        }
    return {
        "kind": spec.kind,
        "checkpoint": _value_key(spec.checkpoint) if spec.checkpoint else None,
        "options": [[str(k), _value_key(v)] for k, v in spec.options],
    }


@dataclass(frozen=True, slots=True)
class RunInputs:
    """Everything that decides one route run, in hashable form (:func:`job_digest`)."""

    agent: dict[str, Any]
    episode: dict[str, Any]
    route_file_sha256: str
    network_sha256: str
    route_set: str
    seed: int
    keeps: tuple[str, ...]
    """The run's files besides its result (:data:`ARTIFACTS` roles): a run stored without its
    log cannot stand in for one that must leave a log."""

    def as_dict(self) -> dict[str, Any]:
        """The key as JSON, with :func:`code_version` (what a stored run records)."""
        return {
            "agent": self.agent,
            "episode": self.episode,
            "route_file_sha256": self.route_file_sha256,
            "network_sha256": self.network_sha256,
            "route_set": self.route_set,
            "seed": self.seed,
            "keeps": list(self.keeps),
            "code": code_version(),
        }


def job_digest(inputs: RunInputs) -> str:
    """The hex sha256 naming a run: of its inputs and :func:`code_version`, as sorted JSON."""
    text = json.dumps(inputs.as_dict(), sort_keys=True, separators=(",", ":"))
    return hashlib.sha256(text.encode()).hexdigest()


class EvalCache:
    """A folder of finished route runs: ``ROOT/ab/abcdef…/{result.json, log.mcap, samples.npz}``.

    Entries are written whole (into a temporary folder, then renamed), so a reader sees an entry
    complete or not at all, also when two runs store the same one at once.
    """

    def __init__(self, root: Path) -> None:
        self.root = Path(root)

    def _entry(self, digest: str) -> Path:
        return self.root / digest[:2] / digest

    def lookup(self, digest: str) -> tuple[dict[str, Any], dict[str, Path]] | None:
        """The stored result and its files, or ``None`` (absent, or does not read back)."""
        entry = self._entry(digest)
        stored = read_json(entry / "result.json")
        if not isinstance(stored, dict) or not isinstance(stored.get("result"), dict):
            if entry.exists():
                logger.warning("%s: unreadable cache entry, driving the run again", entry)
            return None
        files = {role: entry / name for role, name in ARTIFACTS.items()}
        missing = [role for role in stored.get("keeps", []) if not files[role].is_file()]
        if missing:
            logger.warning("%s: cache entry lacks its %s, driving again", entry, missing)
            return None
        return stored["result"], {r: p for r, p in files.items() if r in stored.get("keeps", [])}

    def store(
        self, digest: str, inputs: RunInputs, result: dict[str, Any], files: dict[str, Path]
    ) -> None:
        """Keep a finished run (its result, and the files named in ``inputs.keeps``)."""
        entry = self._entry(digest)
        if self.lookup(digest) is not None:
            return
        shutil.rmtree(entry, ignore_errors=True)  # a damaged entry is replaced
        entry.parent.mkdir(parents=True, exist_ok=True)
        tmp = Path(tempfile.mkdtemp(prefix=f".{digest[:8]}-", dir=entry.parent))
        try:
            for role in inputs.keeps:
                shutil.copyfile(files[role], tmp / ARTIFACTS[role])
            atomic_write_json(
                tmp / "result.json",
                {"key": inputs.as_dict(), "keeps": list(inputs.keeps), "result": result},
            )
            tmp.chmod(0o755)
            os.replace(tmp, entry)
        except OSError as exc:  # another run stored it first, or the disk is full: not fatal
            logger.warning("%s: could not store the run (%s)", entry, exc)
        finally:
            shutil.rmtree(tmp, ignore_errors=True)
