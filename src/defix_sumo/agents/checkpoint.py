"""Self-describing model checkpoints with atomic writes and loud, specific load errors.

Why: checkpoints travel between pipeline stages (IL training → DAgger collection → evaluation →
RL feature extraction). A checkpoint therefore carries everything needed to rebuild its model
(kind + constructor kwargs) and to check it fits the sensor it will be fed (raster channel
names), and a failed load says which file and what is wrong instead of a bare unpickling or
``size mismatch`` traceback. Writes go to a temp file and ``os.replace`` so a killed trainer never
leaves a truncated ``best.pt``.
"""

from __future__ import annotations

import importlib
import logging
import os
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import torch
from torch import nn

from defix_sumo.errors import CheckpointError  # defined torch-free, so the CLI imports fast

logger = logging.getLogger(__name__)

FORMAT_NAME = "defix_sumo.checkpoint"
FORMAT_VERSION = 1

MODEL_REGISTRY: dict[str, Callable[..., nn.Module]] = {}
"""Checkpoint kind → model constructor (filled by :func:`register_model` and lazily below)."""

_BUILTIN_KINDS = {
    "il_brake_net": "defix_sumo.agents.il_net:BrakeNet",
    "dqn_policy": "defix_sumo.agents.dqn:DQNPolicyNet",
    "policy_classifier": "defix_sumo.agents.policy_classifier:PolicyClassifierNet",
    "policy_classifier_head": "defix_sumo.agents.policy_classifier:FeatureClassifierNet",
}
"""Kinds importable on demand, so loading a checkpoint needs no prior import of its module."""


def register_model(kind: str) -> Callable[[Callable[..., nn.Module]], Callable[..., nn.Module]]:
    """Class decorator registering a model constructor under a checkpoint ``kind``."""

    def deco(cls: Callable[..., nn.Module]) -> Callable[..., nn.Module]:
        MODEL_REGISTRY[kind] = cls
        return cls

    return deco


def model_class(kind: str) -> Callable[..., nn.Module]:
    """Return the constructor registered for ``kind``."""
    if kind not in MODEL_REGISTRY and kind in _BUILTIN_KINDS:
        mod, name = _BUILTIN_KINDS[kind].split(":")
        MODEL_REGISTRY[kind] = getattr(importlib.import_module(mod), name)
    try:
        return MODEL_REGISTRY[kind]
    except KeyError:
        known = sorted(set(MODEL_REGISTRY) | set(_BUILTIN_KINDS))
        raise KeyError(f"unknown model kind {kind!r}; known: {known}") from None


@dataclass
class Checkpoint:
    """The decoded content of a checkpoint file."""

    kind: str
    model_kwargs: dict[str, Any]
    state_dict: dict[str, torch.Tensor]
    config: dict[str, Any] = field(default_factory=dict)
    metrics: dict[str, Any] = field(default_factory=dict)
    raster_channels: tuple[str, ...] = ()
    extra: dict[str, Any] = field(default_factory=dict)
    """Free-form payload, e.g. optimizer state for resuming training."""
    path: Path | None = None
    format_version: int = FORMAT_VERSION


def save_checkpoint(
    path: str | os.PathLike[str],
    model: nn.Module,
    kind: str,
    model_kwargs: dict[str, Any],
    *,
    config: dict[str, Any] | None = None,
    metrics: dict[str, Any] | None = None,
    raster_channels: Sequence[str] = (),
    extra: dict[str, Any] | None = None,
) -> Path:
    """Write a checkpoint atomically (temp file in the same folder, then ``os.replace``).

    Args:
        path: destination file.
        model: the model whose ``state_dict`` is saved.
        kind: registry kind used to rebuild it (e.g. ``"il_brake_net"``).
        model_kwargs: constructor kwargs (plain Python types).
        config: resolved training config (plain types).
        metrics: metrics at save time.
        raster_channels: names of the raster channels the model was trained on.
        extra: anything else (plain types and tensors), e.g. optimizer state.

    Returns:
        The path written.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    payload = {
        "format": FORMAT_NAME,
        "format_version": FORMAT_VERSION,
        "kind": kind,
        "model_kwargs": dict(model_kwargs),
        "state_dict": {k: v.detach().cpu() for k, v in model.state_dict().items()},
        "config": config or {},
        "metrics": metrics or {},
        "raster_channels": list(raster_channels),
        "extra": extra or {},
    }
    tmp = path.with_name(f".{path.name}.tmp-{os.getpid()}")
    try:
        with open(tmp, "wb") as f:
            torch.save(payload, f)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    finally:
        if tmp.exists():
            tmp.unlink()
    return path


def load_checkpoint(
    path: str | os.PathLike[str],
    expected_kind: str | None = None,
    map_location: str | torch.device = "cpu",
) -> Checkpoint:
    """Read and validate a checkpoint file (``weights_only``: no arbitrary code is unpickled).

    Raises:
        CheckpointError: naming ``path``, when the file is missing, not a torch file or
            truncated, not a defix_sumo checkpoint, newer than this code, or of another kind.
    """
    path = Path(path)
    if not path.is_file():
        raise CheckpointError(f"{path}: checkpoint file not found")
    try:
        raw = torch.load(path, map_location=map_location, weights_only=True)
    except Exception as e:  # noqa: BLE001 - torch raises anything from KeyError to BadZipFile
        raise CheckpointError(f"{path}: not a readable torch checkpoint (truncated?): {e}") from e
    if not isinstance(raw, dict) or raw.get("format") != FORMAT_NAME:
        raise CheckpointError(f"{path}: not a {FORMAT_NAME} file")
    try:
        version = int(raw.get("format_version", -1))
    except (TypeError, ValueError) as e:
        raise CheckpointError(f"{path}: format_version is not an integer") from e
    if version > FORMAT_VERSION:
        raise CheckpointError(
            f"{path}: checkpoint format version {version} is newer than supported {FORMAT_VERSION}"
        )
    kind = str(raw.get("kind", ""))
    if expected_kind is not None and kind != expected_kind:
        raise CheckpointError(f"{path}: checkpoint kind is {kind!r}, expected {expected_kind!r}")
    state_dict = raw.get("state_dict")
    if not isinstance(state_dict, dict):
        raise CheckpointError(f"{path}: no state_dict mapping of weights")
    model_kwargs = raw.get("model_kwargs", {})
    if not isinstance(model_kwargs, dict):
        raise CheckpointError(f"{path}: model_kwargs is not a mapping")
    return Checkpoint(
        kind=kind,
        model_kwargs=dict(model_kwargs),
        state_dict=state_dict,
        config=raw.get("config", {}),
        metrics=raw.get("metrics", {}),
        raster_channels=tuple(raw.get("raster_channels", ())),
        extra=raw.get("extra", {}),
        path=path,
        format_version=version,
    )


def build_model(
    ckpt: Checkpoint,
    *,
    expected_kwargs: dict[str, Any] | None = None,
    expected_raster_channels: Sequence[str] | None = None,
) -> nn.Module:
    """Rebuild the model of a checkpoint and load its weights.

    Args:
        ckpt: a loaded checkpoint.
        expected_kwargs: constructor kwargs the caller needs (e.g. ``in_channels`` of its
            sensor); any that differ from the checkpoint's raise.
        expected_raster_channels: channel names of the caller's raster; must equal the
            checkpoint's (same order).

    Raises:
        CheckpointError: naming the file, on mismatched kwargs, channels or tensor shapes.
    """
    where = ckpt.path or "<checkpoint>"
    if expected_kwargs:
        diff = {
            k: (ckpt.model_kwargs.get(k), v)
            for k, v in expected_kwargs.items()
            if _norm(ckpt.model_kwargs.get(k)) != _norm(v)
        }
        if diff:
            desc = ", ".join(
                f"{k}: checkpoint {a!r} vs expected {b!r}" for k, (a, b) in diff.items()
            )
            raise CheckpointError(f"{where}: model mismatch ({desc})")
    if expected_raster_channels is not None and tuple(expected_raster_channels) != tuple(
        ckpt.raster_channels
    ):
        raise CheckpointError(
            f"{where}: raster channels {list(ckpt.raster_channels)} != expected "
            f"{list(expected_raster_channels)}"
        )
    try:
        model = model_class(ckpt.kind)(**ckpt.model_kwargs)
    except (KeyError, TypeError, ValueError, RuntimeError) as e:
        raise CheckpointError(f"{where}: cannot build {ckpt.kind!r}: {e}") from e
    try:
        model.load_state_dict(ckpt.state_dict, strict=True)
    except (RuntimeError, TypeError, KeyError) as e:
        raise CheckpointError(f"{where}: weights do not fit {ckpt.kind!r}: {e}") from e
    return model


def load_model(
    path: str | os.PathLike[str],
    expected_kind: str,
    *,
    expected_kwargs: dict[str, Any] | None = None,
    expected_raster_channels: Sequence[str] | None = None,
    map_location: str | torch.device = "cpu",
) -> tuple[nn.Module, Checkpoint]:
    """Load a checkpoint and rebuild its model in eval mode; see :func:`build_model`."""
    ckpt = load_checkpoint(path, expected_kind, map_location=map_location)
    model = build_model(
        ckpt, expected_kwargs=expected_kwargs, expected_raster_channels=expected_raster_channels
    )
    return model.eval(), ckpt


def weights_fingerprint(weights: nn.Module | Mapping[str, torch.Tensor]) -> str:
    """SHA-256 of a model's weights (names, shapes, dtypes and values; not the file's bytes).

    Why: a net that reads another net's frozen features is only valid beside those very
    weights; the fingerprint lets a consumer check that, whatever file or copy they came from.
    ``weights``: a module or a state dict (e.g. :attr:`Checkpoint.state_dict`).
    """
    import hashlib

    state = weights.state_dict() if isinstance(weights, nn.Module) else weights
    digest = hashlib.sha256()
    for name, tensor in sorted(state.items()):
        t = tensor.detach().cpu().contiguous()
        digest.update(f"{name}:{tuple(t.shape)}:{t.dtype};".encode())
        digest.update(t.numpy().tobytes())
    return digest.hexdigest()


DECIDING_EXTRA = ("il_margin", "class_margins")
"""Keys of a checkpoint's ``extra`` that change what its model decides (the policy classifier's
operating point, ``agents.policy_classifier.vote_of``); the rest of ``extra`` is resume state."""


def checkpoint_fingerprint(path: str | os.PathLike[str]) -> str:
    """SHA-256 of what a checkpoint makes a model do: kind, kwargs, config, sensor, weights.

    Not its bytes: a checkpoint also records how its training went (``metrics``: wall times)
    and how to resume it (``extra``), which differ between two runs that give the same weights.
    Of ``extra`` only what decides is kept (:data:`DECIDING_EXTRA`: a classifier's operating
    point). The evaluation cache keys a drive by this (``runtime/eval_cache.py``).

    Raises:
        CheckpointError: the file is not a readable checkpoint.
    """
    import hashlib
    import json

    ckpt = load_checkpoint(path)
    decided = {
        "kind": ckpt.kind,
        "model_kwargs": ckpt.model_kwargs,
        "config": ckpt.config,
        "raster_channels": list(ckpt.raster_channels),
        "format_version": ckpt.format_version,
        "weights": weights_fingerprint(ckpt.state_dict),
    }
    decided.update({k: ckpt.extra[k] for k in DECIDING_EXTRA if k in ckpt.extra})
    text = json.dumps(decided, sort_keys=True, default=str)
    return hashlib.sha256(text.encode()).hexdigest()


def _norm(v: Any) -> Any:
    """Compare tuples and lists alike (YAML/JSON round trips turn tuples into lists)."""
    if isinstance(v, tuple | list):
        return [_norm(x) for x in v]
    return v
