"""Stage: train the IL brake net on the aggregated dataset (D0, D0+D1, ...).

``train_il(data_root, out_dir, config)`` writes into ``out_dir``:

* ``best.pt``: the checkpoint with the highest validation brake F1 (kind ``il_brake_net``);
* ``last.pt``: the latest epoch, with optimizer/scheduler state to resume from;
* ``config.yaml``: the resolved config (flat keys, loadable by ``TrainILConfig.from_yaml``);
* ``run_info.json``: data root, validation routes, sample counts, model kwargs;
* ``metrics.json``: per-epoch history with namespaced keys.

Metric keys: ``train/loss`` (mean BCE over the epoch, with ``pos_weight``), ``train/accuracy``,
``val/loss`` (unweighted BCE), ``val/accuracy``, ``val/precision``, ``val/recall``, ``val/f1``
(brake = positive class), ``val/brake_rate`` (share of expert brakes), ``optim/lr``,
``time/epoch_s``, ``time/train_samples_per_s``.

Validation runs under ``torch.no_grad()`` with ``model.eval()`` and never touches the optimizer
(the authors' code stepped the optimizer on validation batches). Splits are by route.
Determinism: the model init uses ``seed``; epoch ``e`` shuffles with a generator seeded by
``seed + e``, and ``last.pt`` keeps the state of torch's global generator (it draws the speed
dropout masks), so a resumed run draws the same batches and masks as an uninterrupted one.
"""

from __future__ import annotations

import dataclasses
import json
import logging
import math
import os
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import torch
import yaml
from torch import nn
from torch.utils.data import DataLoader
from tqdm import tqdm

from defix_sumo.agents.checkpoint import load_checkpoint, save_checkpoint
from defix_sumo.agents.conv_layout import channels_last
from defix_sumo.agents.il_net import KIND, BrakeNet
from defix_sumo.config import (
    AT_LEAST_0,
    AT_LEAST_1,
    POSITIVE,
    SHARE,
    Bound,
    ConfigError,
    check_values,
)
from defix_sumo.data.brake_dataset import split_by_route
from defix_sumo.data.dataset_store import DatasetError, DatasetStore

logger = logging.getLogger(__name__)


def _f(section: str, default: Any = dataclasses.MISSING, **kw: Any) -> Any:
    if isinstance(default, list | dict):
        value = default
        return field(default_factory=lambda: type(value)(value), metadata={"section": section})
    return field(default=default, metadata={"section": section}, **kw)


@dataclass
class TrainILConfig:
    """Hyper-parameters of IL training; YAML groups them as data/model/optim/run."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "val_fraction": Bound(0, 1),
        "pool_grid": AT_LEAST_1,
        "speed_chunk": AT_LEAST_1,
        "speed_window": AT_LEAST_1,
        "speed_dropout": SHARE,
        "lr": POSITIVE,
        "momentum": AT_LEAST_0,
        "weight_decay": AT_LEAST_0,
        "batch_size": AT_LEAST_1,
        "epochs": AT_LEAST_0,
        "lr_gamma": POSITIVE,
        "pos_weight_cap": POSITIVE,
        "grad_clip": POSITIVE,
        "moving_brake_weight": AT_LEAST_0,
        "num_workers": AT_LEAST_0,
        "torch_threads": AT_LEAST_0,
        "threshold": SHARE,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    parts: list[str | int] | None = _f("data", None)
    """Dataset parts to train on (None = all)."""
    val_fraction: float = _f("data", 0.15)
    """Share of routes held out for validation."""

    widths: list[int] = _f("model", [16, 32, 64, 128, 128])
    """Conv channels of the backbone."""
    pool_grid: int = _f("model", 2)
    """Final feature map pooled to pool_grid × pool_grid."""
    speed_chunk: int = _f("model", 10)
    """Speeds per LSTM step: 12 steps of 10 speeds (1 = 120 steps of one speed, the literal
    reading of the paper, at 3x the LSTM's CPU time)."""
    speed_window: int | None = _f("model", None)
    """Newest speeds the net may use (None = the whole history; 1 = the current speed only;
    :class:`~defix_sumo.agents.il_net.BrakeNet`)."""
    speed_dropout: float = _f("model", 0.5)
    """Probability of zeroing a sample's speed features in training (CILRS-style)."""

    optimizer: str = _f("optim", "adam")
    """``adam`` (default: SGD at the paper's settings barely moves in a CPU budget) or ``sgd``."""
    lr: float = _f("optim", 1e-3)
    """Initial learning rate."""
    momentum: float = _f("optim", 0.9)
    """SGD momentum."""
    weight_decay: float = _f("optim", 0.0)
    """L2 penalty."""
    batch_size: int = _f("optim", 32)
    """Samples per step."""
    epochs: int = _f("optim", 12)
    """Epochs (paper: 50)."""
    lr_milestones: list[int] = _f("optim", [10, 20])
    """Epochs at which the lr is multiplied by ``lr_gamma``."""
    lr_gamma: float = _f("optim", 0.1)
    """Lr decay factor."""
    pos_weight: float | str | None = _f("optim", 2.0)
    """BCE weight of the brake class: None, ``"auto"`` (neg/pos, capped) or a number."""
    pos_weight_cap: float = _f("optim", 10.0)
    """Upper bound of the automatic pos_weight."""
    grad_clip: float | None = _f("optim", 10.0)
    """Max gradient norm (None = off)."""
    moving_brake_weight: float = _f("optim", 4.0)
    """Loss weight of the "brake" samples taken while the ego moves (current speed above
    :data:`~defix_sumo.metrics.brake_agreement.MOVING_SPEED_MPS`), on top of ``pos_weight``.
    They are the onsets of braking, rare in the data (the expert slows within a second or two)
    and exactly what an agent misses when it brakes only once already slow."""

    seed: int = _f("run", 0)
    """Seed of model init, split and shuffling."""
    split_seed: int | None = _f("run", None)
    """Seed of the held-out route split only (None = ``seed``): retrain with another init and
    shuffle on the same validation routes, to see how much of a result is retraining variance."""
    num_workers: int = _f("run", 0)
    """DataLoader workers."""
    torch_threads: int = _f("run", 2)
    """``torch.set_num_threads`` for training (0 = leave as is)."""
    device: str = _f("run", "cpu")
    """Torch device."""
    threshold: float = _f("run", 0.5)
    """Brake iff sigmoid(logit) >= threshold, for the metrics."""
    resume: bool = _f("run", True)
    """Continue from ``out_dir/last.pt`` when it exists."""
    max_batches_per_epoch: int | None = _f("run", None)
    """Cap on training batches per epoch (smoke runs)."""
    in_memory: bool = _f("data", True)
    """Load the selected samples into RAM before training (see ``BrakeDataset.preload``)."""

    @classmethod
    def from_dict(cls, d: dict[str, Any]) -> TrainILConfig:
        """Build from a flat dict (as in ``configs/il.yaml``) or one grouped by section.

        Flat keys keep the file loadable by :func:`defix_sumo.config.load_yaml` too; the grouped
        form (``{optim: {lr: ...}}``) is accepted for hand-written overrides.

        Raises:
            ConfigError: naming the first unknown key (``section.key`` when grouped) or a key
                in the wrong section.
        """
        fields = {f.name: f for f in dataclasses.fields(cls)}
        sections = {f.metadata["section"] for f in fields.values()}
        flat: dict[str, Any] = {}
        for key, value in (d or {}).items():
            if key in sections and isinstance(value, dict):
                for sub, v in value.items():
                    if sub not in fields:
                        raise ConfigError(f"unknown TrainILConfig key {key}.{sub!s}")
                    if fields[sub].metadata["section"] != key:
                        raise ConfigError(
                            f"TrainILConfig key {key}.{sub} belongs in section "
                            f"{fields[sub].metadata['section']!r}"
                        )
                    flat[sub] = v
            elif key in fields:
                flat[key] = value
            else:
                raise ConfigError(
                    f"unknown TrainILConfig key {key!r}; expected some of {sorted(fields)}"
                )
        check_values(cls, flat, "TrainILConfig")
        cfg = cls(**flat)
        cfg.validate()
        return cfg

    @classmethod
    def from_yaml(cls, path: str | os.PathLike[str]) -> TrainILConfig:
        """Load a YAML file (see ``defix_sumo/configs/il.yaml``)."""
        with open(path, encoding="utf-8") as f:
            return cls.from_dict(yaml.safe_load(f) or {})

    @classmethod
    def default(cls) -> TrainILConfig:
        """Load the packaged ``configs/il.yaml``."""
        return cls.from_yaml(default_config_path())

    def to_dict(self) -> dict[str, Any]:
        """Return a flat plain dict (lists, not tuples), the inverse of :meth:`from_dict`."""
        return {
            f.name: list(v) if isinstance(v := getattr(self, f.name), tuple) else v
            for f in dataclasses.fields(self)
        }

    def validate(self) -> None:
        """Reject values that would fail late (mid-training) with a cryptic error."""
        if self.optimizer not in _OPTIMIZERS:
            raise ConfigError(f"optimizer must be one of {sorted(_OPTIMIZERS)}: {self.optimizer!r}")
        if self.batch_size < 1 or self.epochs < 0:
            raise ConfigError("batch_size must be >= 1 and epochs >= 0")
        if not 0.0 <= self.val_fraction < 1.0:
            raise ConfigError(f"val_fraction must be in [0, 1): {self.val_fraction}")
        if isinstance(self.pos_weight, str) and self.pos_weight != "auto":
            raise ConfigError(f"pos_weight must be null, 'auto' or a number: {self.pos_weight!r}")


def default_config_path() -> Path:
    """Path of the packaged ``configs/il.yaml`` (the defaults, flat keys)."""
    return Path(str(resources.files("defix_sumo").joinpath("configs/il.yaml")))


def _sgd(params: Any, cfg: TrainILConfig) -> torch.optim.Optimizer:
    return torch.optim.SGD(params, lr=cfg.lr, momentum=cfg.momentum, weight_decay=cfg.weight_decay)


def _adam(params: Any, cfg: TrainILConfig) -> torch.optim.Optimizer:
    return torch.optim.Adam(params, lr=cfg.lr, weight_decay=cfg.weight_decay)


_OPTIMIZERS = {"sgd": _sgd, "adam": _adam}


def _binary_metrics(probs: np.ndarray, labels: np.ndarray, threshold: float) -> dict[str, float]:
    pred = probs >= threshold
    y = labels >= 0.5
    tp = float(np.sum(pred & y))
    fp = float(np.sum(pred & ~y))
    fn = float(np.sum(~pred & y))
    precision = tp / (tp + fp) if tp + fp else 0.0
    recall = tp / (tp + fn) if tp + fn else 0.0
    f1 = 2 * precision * recall / (precision + recall) if precision + recall else 0.0
    return {
        "accuracy": float(np.mean(pred == y)) if len(y) else 0.0,
        "precision": precision,
        "recall": recall,
        "f1": f1,
        "brake_rate": float(np.mean(y)) if len(y) else 0.0,
    }


@torch.no_grad()
def evaluate(
    model: nn.Module, loader: DataLoader, device: torch.device, threshold: float
) -> dict[str, float]:
    """Loss and brake classification metrics over a loader; no optimizer involved."""
    model.eval()
    probs, labels, loss_sum, n = [], [], 0.0, 0
    for raster, target, speed, brake in loader:
        logits = model(raster.to(device), target.to(device), speed.to(device))
        brake = brake.to(device)
        loss_sum += float(
            nn.functional.binary_cross_entropy_with_logits(logits, brake, reduction="sum")
        )
        n += len(brake)
        probs.append(torch.sigmoid(logits).cpu().numpy())
        labels.append(brake.cpu().numpy())
    if n == 0:
        return {}
    out = _binary_metrics(np.concatenate(probs), np.concatenate(labels), threshold)
    out["loss"] = loss_sum / n
    return out


def train_il(
    data_root: str | os.PathLike[str],
    out_dir: str | os.PathLike[str],
    config: TrainILConfig | dict[str, Any] | str | os.PathLike[str] | None = None,
) -> dict[str, Any]:
    """Train the brake net; see the module docstring for outputs and metric keys.

    Args:
        data_root: a dataset root written by :class:`~defix_sumo.data.DatasetWriter`.
        out_dir: output folder (created).
        config: a :class:`TrainILConfig`, a dict, a YAML path, or None for the packaged default.

    Returns:
        ``{"best/epoch", "best/val/f1", ..., "final": <last epoch's metrics>, "history": [...]}``.
    """
    if config is None:
        cfg = TrainILConfig.default()
    elif isinstance(config, TrainILConfig):
        cfg = config
        cfg.validate()
    elif isinstance(config, dict):
        cfg = TrainILConfig.from_dict(config)
    else:
        cfg = TrainILConfig.from_yaml(config)
    out = Path(out_dir)
    DatasetStore(data_root)  # a bad dataset root stops here, before the out directory exists
    out.mkdir(parents=True, exist_ok=True)
    device = torch.device(cfg.device)
    prev_threads = torch.get_num_threads()
    if cfg.torch_threads > 0:
        torch.set_num_threads(cfg.torch_threads)
    try:
        return _train(Path(data_root), out, cfg, device)
    finally:
        torch.set_num_threads(prev_threads)


def _train(data_root: Path, out: Path, cfg: TrainILConfig, device: torch.device) -> dict:
    train_set, val_set, val_routes = split_by_route(
        data_root,
        cfg.val_fraction,
        seed=cfg.seed if cfg.split_seed is None else cfg.split_seed,
        parts=cfg.parts,
    )
    if len(train_set) == 0:
        raise DatasetError(f"{data_root}: no training samples (parts={cfg.parts})")
    if cfg.in_memory:
        train_set.preload()
        val_set.preload()
    c, h, w = train_set.raster_shape
    model_kwargs: dict[str, Any] = {
        "in_channels": c,
        "image_size": [h, w],
        "speed_len": train_set.speed_len,
        "widths": list(cfg.widths),
        "pool_grid": cfg.pool_grid,
        "speed_chunk": cfg.speed_chunk,
        "speed_window": cfg.speed_window,
        "speed_dropout": cfg.speed_dropout,
    }
    resolved = cfg.to_dict()
    run_info = {
        "data_root": str(data_root),
        "val_routes": val_routes,
        "n_train": len(train_set),
        "n_val": len(val_set),
        "model_kwargs": model_kwargs,
        "raster_channels": list(train_set.raster_channels),
    }
    with open(out / "config.yaml", "w", encoding="utf-8") as f:
        yaml.safe_dump(resolved, f, sort_keys=False)
    with open(out / "run_info.json", "w", encoding="utf-8") as f:
        json.dump(run_info, f, indent=1)

    n_pos = float(train_set.labels.sum())
    n_neg = float(len(train_set) - n_pos)
    if cfg.pos_weight == "auto":
        pos_weight = min(cfg.pos_weight_cap, n_neg / n_pos) if n_pos > 0 else 1.0
    elif cfg.pos_weight is None:
        pos_weight = 1.0
    else:
        pos_weight = float(cfg.pos_weight)
    logger.info(
        "train %d samples (%.1f%% brake, pos_weight %.2f), val %d samples on %d routes",
        len(train_set),
        100 * n_pos / max(1, len(train_set)),
        pos_weight,
        len(val_set),
        len(val_routes),
    )

    torch.manual_seed(cfg.seed)
    np.random.seed(cfg.seed)
    model = channels_last(BrakeNet(**model_kwargs).to(device))
    optimizer = _OPTIMIZERS[cfg.optimizer](model.parameters(), cfg)
    scheduler = torch.optim.lr_scheduler.MultiStepLR(
        optimizer, milestones=list(cfg.lr_milestones), gamma=cfg.lr_gamma
    )
    loss_fn = _weighted_bce(pos_weight, cfg.moving_brake_weight, device)
    history: list[dict[str, Any]] = []
    best: dict[str, Any] = {}
    start_epoch = 0
    last_path, best_path = out / "last.pt", out / "best.pt"
    if cfg.resume and last_path.exists():
        ckpt = load_checkpoint(last_path, KIND, map_location=device)
        state = ckpt.extra
        model.load_state_dict(ckpt.state_dict)
        optimizer.load_state_dict(state["optimizer"])
        scheduler.load_state_dict(state["scheduler"])
        history = list(state["history"])
        best = dict(state["best"])
        start_epoch = int(state["epoch"]) + 1
        if "torch_rng_state" in state:
            torch.set_rng_state(state["torch_rng_state"])
        logger.info("resuming from %s at epoch %d", last_path, start_epoch)

    val_loader = DataLoader(
        val_set, batch_size=max(64, cfg.batch_size), shuffle=False, num_workers=cfg.num_workers
    )
    channels = list(train_set.raster_channels)

    def save(path: Path, **kw: Any) -> None:
        save_checkpoint(
            path, model, KIND, model_kwargs, config={**resolved, **run_info},
            raster_channels=channels, **kw,
        )  # fmt: skip

    n_batches = math.ceil(len(train_set) / cfg.batch_size)
    if cfg.max_batches_per_epoch is not None:
        n_batches = min(n_batches, cfg.max_batches_per_epoch)

    for epoch in range(start_epoch, cfg.epochs):
        gen = torch.Generator().manual_seed(cfg.seed + epoch)
        loader = DataLoader(
            train_set,
            batch_size=cfg.batch_size,
            shuffle=True,
            generator=gen,
            num_workers=cfg.num_workers,
            drop_last=len(train_set) > cfg.batch_size,  # BatchNorm dislikes a batch of 1
        )
        model.train()
        t0 = time.perf_counter()
        loss_sum, correct, seen = 0.0, 0, 0
        lr = optimizer.param_groups[0]["lr"]
        bar = tqdm(loader, total=n_batches, desc=f"il epoch {epoch + 1}/{cfg.epochs}", leave=False)
        for i, (raster, target, speed, brake) in enumerate(bar):
            if i >= n_batches:
                break
            raster, target, speed, brake = (t.to(device) for t in (raster, target, speed, brake))
            logits = model(raster, target, speed)
            loss = loss_fn(logits, brake, speed)
            optimizer.zero_grad(set_to_none=True)
            loss.backward()
            if cfg.grad_clip:
                nn.utils.clip_grad_norm_(model.parameters(), cfg.grad_clip)
            optimizer.step()
            loss_sum += loss.item() * len(brake)
            correct += int(((logits >= 0) == (brake >= 0.5)).sum())
            seen += len(brake)
            bar.set_postfix(loss=f"{loss_sum / seen:.4f}")
        bar.close()
        scheduler.step()
        train_time = time.perf_counter() - t0
        row: dict[str, Any] = {
            "epoch": epoch,
            "optim/lr": lr,
            "train/loss": loss_sum / max(1, seen),
            "train/accuracy": correct / max(1, seen),
            "time/train_samples_per_s": seen / max(train_time, 1e-9),
        }
        val = evaluate(model, val_loader, device, cfg.threshold) if len(val_set) else {}
        row.update({f"val/{k}": v for k, v in val.items()})
        row["time/epoch_s"] = time.perf_counter() - t0
        history.append(row)
        score = row.get("val/f1", -row["train/loss"])
        is_best = not best or score > best["score"]
        if is_best:
            best = {"score": score, "epoch": epoch, "metrics": row}
        logger.info(
            "epoch %d: train/loss %.4f val/loss %s val/f1 %s",
            epoch,
            row["train/loss"],
            row.get("val/loss"),
            row.get("val/f1"),
        )
        if is_best:
            save(best_path, metrics=row)
        save(
            last_path,
            metrics=row,
            extra={
                "epoch": epoch,
                "optimizer": optimizer.state_dict(),
                "scheduler": scheduler.state_dict(),
                "history": history,
                "best": best,
                "torch_rng_state": torch.get_rng_state(),
            },
        )
        _write_metrics(out, history, best, val_routes)

    if not best_path.exists():  # epochs == 0 (or all done before): still leave a usable model
        save(best_path)
    _write_metrics(out, history, best, val_routes)
    result: dict[str, Any] = {"history": history, "final": history[-1] if history else {}}
    if best:
        result["best/epoch"] = best["epoch"]
        result.update({f"best/{k}": v for k, v in best["metrics"].items() if k != "epoch"})
    return result


def _weighted_bce(pos_weight: float, moving_brake_weight: float, device: torch.device) -> Any:
    """BCE with ``pos_weight`` on brake samples and ``moving_brake_weight`` on those at speed."""
    from defix_sumo.metrics.brake_agreement import MOVING_SPEED_MPS

    pw = torch.tensor(pos_weight, device=device)

    def loss(logits: torch.Tensor, brake: torch.Tensor, speed: torch.Tensor) -> torch.Tensor:
        if moving_brake_weight == 1.0:
            return nn.functional.binary_cross_entropy_with_logits(logits, brake, pos_weight=pw)
        moving = (speed[:, -1] > MOVING_SPEED_MPS) & (brake >= 0.5)
        weight = 1.0 + (moving_brake_weight - 1.0) * moving.to(logits.dtype)
        return nn.functional.binary_cross_entropy_with_logits(
            logits, brake, weight=weight, pos_weight=pw
        )

    return loss


def _write_metrics(out: Path, history: list, best: dict, val_routes: list[str]) -> None:
    data = {
        "history": history,
        "best_epoch": best.get("epoch"),
        "best": best.get("metrics", {}),
        "val_routes": val_routes,
    }
    tmp = out / f".metrics.json.tmp-{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        json.dump(data, f, indent=1)
    os.replace(tmp, out / "metrics.json")
