"""The policy library: trained RL policies by name, listed in ``LIB_DIR/manifest.json``.

Each policy lives in ``LIB_DIR/NAME/`` (``best.pt``, ``metrics.json``, ``config.yaml``, the
learning curve); the manifest lists name, failure kind, scenario kind, training scenarios,
evaluation success rate and checkpoint path (relative to the library), and the IL checkpoint whose
frozen features the policies read (``il_checkpoint``: the DeFIX agent of the library must brake
with that IL agent, not another). The manifest is rewritten atomically, so a crash never leaves a
half-written library, and adding a policy under a name that exists replaces that entry.
"""

from __future__ import annotations

import time
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

from defix_sumo.errors import CheckpointError
from defix_sumo.io_utils import atomic_write_json, read_json

MANIFEST = "manifest.json"
FORMAT = "defix_sumo.policy_library"


@dataclass(slots=True)
class PolicyEntry:
    """One policy of the library."""

    name: str
    failure_kind: str
    scenario_kind: str
    scenarios: list[str]
    success_rate: float
    checkpoint: str
    """Path of the checkpoint, relative to the library directory."""
    frames: int = 0
    wall_s: float = 0.0
    created: str = ""
    extra: dict[str, Any] = field(default_factory=dict)

    @classmethod
    def from_training(
        cls,
        name: str,
        failure_kind: str,
        scenario_kind: str,
        scenarios: list[Any],
        summary: dict[str, Any],
    ) -> PolicyEntry:
        """The entry of a policy ``train_rl`` just wrote to ``LIB/NAME`` (its summary dict)."""
        return cls(
            name=name,
            failure_kind=failure_kind,
            scenario_kind=scenario_kind,
            scenarios=[str(f) for f in scenarios],
            success_rate=float(summary.get("best_eval_success_rate", 0.0)),
            checkpoint=f"{name}/best.pt",
            frames=int(summary.get("frames", 0)),
            wall_s=float(summary.get("wall_s", 0.0)),
        )


class PolicyLibrary:
    """Read and extend a library directory."""

    def __init__(self, root: Path | str) -> None:
        self.root = Path(root)

    @property
    def manifest_path(self) -> Path:
        """``LIB_DIR/manifest.json``."""
        return self.root / MANIFEST

    def _manifest(self) -> dict[str, Any]:
        if not self.manifest_path.exists():
            return {"format": FORMAT, "policies": []}
        data = read_json(self.manifest_path)
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise CheckpointError(
                f"{self.manifest_path}: not a policy library manifest (expected a JSON object "
                f'with "format": "{FORMAT}")'
            )
        return data

    def _write(self, entries: list[PolicyEntry], il_checkpoint: str | None) -> None:
        data: dict[str, Any] = {"format": FORMAT}
        if il_checkpoint:
            data["il_checkpoint"] = il_checkpoint
        data["policies"] = [asdict(e) for e in entries]
        self.root.mkdir(parents=True, exist_ok=True)
        atomic_write_json(self.manifest_path, data)

    def entries(self) -> list[PolicyEntry]:
        """The policies, in the order they were added (empty for a new library)."""
        try:
            return [PolicyEntry(**e) for e in self._manifest().get("policies", [])]
        except TypeError as exc:
            raise CheckpointError(f"{self.manifest_path}: malformed policy entry ({exc})") from exc

    @property
    def il_checkpoint(self) -> str | None:
        """The IL checkpoint the policies were trained on, as recorded (``None``: not recorded).

        A relative path is relative to the project root (``models/il/best.pt``), so a shipped
        library names no directory of the machine that made it.
        """
        value = self._manifest().get("il_checkpoint")
        if value is not None and not isinstance(value, str):
            raise CheckpointError(
                f"{self.manifest_path}: il_checkpoint must be a path string, got {value!r}"
            )
        return value or None

    def set_il_checkpoint(self, path: str) -> None:
        """Record the IL checkpoint the library's policies read their features from."""
        self._write(self.entries(), path)

    def names(self) -> list[str]:
        """Policy names."""
        return [e.name for e in self.entries()]

    def get(self, name: str) -> PolicyEntry:
        """The entry called ``name``; :class:`CheckpointError` lists the names there are."""
        for e in self.entries():
            if e.name == name:
                return e
        raise CheckpointError(
            f"{self.manifest_path}: no policy {name!r}; the library has "
            f"{', '.join(self.names()) or 'none'}"
        )

    def policy_key(self, name: str) -> dict[str, str]:
        """What one policy makes an agent do, as the evaluation cache keys it.

        Its name, kinds and checkpoint
        (:func:`~defix_sumo.agents.checkpoint.checkpoint_fingerprint`); not its training
        records (wall times, scenario paths). The ``rl`` agent of a library drives this alone.
        """
        return self._entry_key(self.get(name))

    def _entry_key(self, entry: PolicyEntry) -> dict[str, str]:
        from defix_sumo.agents.checkpoint import checkpoint_fingerprint

        return {
            "name": entry.name,
            "failure_kind": entry.failure_kind,
            "scenario_kind": entry.scenario_kind,
            "checkpoint": checkpoint_fingerprint(self.root / entry.checkpoint),
        }

    def fingerprint(self) -> str:
        """SHA-256 of what the library makes an agent do: each policy's :meth:`policy_key`.

        Not the path of the IL checkpoint it records: a run's library and the same library
        shipped name it by other paths, and the evaluation cache keys the IL net by its weights
        beside this (``eval_cache._library_key``).
        """
        import hashlib
        import json

        policies = [self._entry_key(e) for e in self.entries()]
        text = json.dumps({"policies": policies}, sort_keys=True)
        return hashlib.sha256(text.encode()).hexdigest()

    def checkpoint(self, name: str) -> Path:
        """Absolute path of a policy's checkpoint (checked to exist)."""
        path = self.root / self.get(name).checkpoint
        if not path.is_file():
            raise CheckpointError(f"{path}: checkpoint of policy {name!r} is missing")
        return path

    def add(self, entry: PolicyEntry) -> None:
        """Add (or replace, by name) a policy and rewrite the manifest atomically."""
        if not entry.created:
            entry.created = time.strftime("%Y-%m-%dT%H:%M:%S%z")
        entries = [e for e in self.entries() if e.name != entry.name] + [entry]
        self._write(entries, self.il_checkpoint)

    def remove(self, name: str) -> bool:
        """Take a policy out of the manifest (its files stay); ``False`` if it was not there.

        Why the files stay: the loop removes a policy it rejected on the validation routes, and
        its checkpoint and learning curve are the record of what was tried.
        """
        entries = self.entries()
        kept = [e for e in entries if e.name != name]
        if len(kept) == len(entries):
            return False
        self._write(kept, self.il_checkpoint)
        return True
