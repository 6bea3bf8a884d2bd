"""Train the policy classifier from scratch on labelled drives (``classifier_data``).

Classes: ``il`` plus one library policy per scenario kind (the best-scoring one when the library
holds several, e.g. three training seeds). Multi-class cross-entropy with class weights
``n / (K · n_k)`` (each class contributes equally to the loss however rare: the states behind a
stuck car are a few percent of a drive), Adam, a few epochs; the checkpoint with the best
macro-averaged recall on the held-out drives is kept, with per-class precision/recall and a
confusion-matrix PNG beside it.

``trunk: own`` (the default) trains the paper's classifier, a CNN of its own over the raster.
``trunk: il_features`` trains a head on the IL net's frozen features, computed once per sample
before the first epoch (:class:`~defix_sumo.agents.policy_classifier.FeatureClassifierNet`): one
image network a DeFIX step and a training of seconds, at a lower held-out recall where it was
measured (docs/benchmarks.md), so not the default.
"""

from __future__ import annotations

import logging
import time
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, ClassVar

import numpy as np
import torch
from torch import nn

from defix_sumo.agents.il_net import BrakeNet
from defix_sumo.agents.policy_classifier import Margins, votes_of
from defix_sumo.config import AT_LEAST_0, AT_LEAST_1, POSITIVE, Bound, ConfigError, to_dict
from defix_sumo.errors import LibraryError
from defix_sumo.io_utils import atomic_write_json

logger = logging.getLogger(__name__)

TRUNKS = ("il_features", "own")
"""What the classifier reads (``TrainClassifierConfig.trunk``)."""
SAMPLINGS = ("shuffle", "balanced")
"""How an epoch draws its training states (``TrainClassifierConfig.sampling``)."""
FEATURE_BATCH = 256
"""Samples per forward when the IL features of a data set are computed."""


@dataclass(slots=True)
class TrainClassifierConfig:
    """Hyper-parameters (``configs/classifier.yaml``)."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "epochs": AT_LEAST_1,
        "batch_size": AT_LEAST_1,
        "lr": POSITIVE,
        "weight_decay": AT_LEAST_0,
        "widths": AT_LEAST_1,
        "speed_chunk": AT_LEAST_1,
        "torch_threads": AT_LEAST_1,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    trunk: str = "own"
    """``own``: a CNN of its own, trained from scratch; ``il_features``: a head on the frozen
    features of the IL checkpoint the DeFIX agent drives with (one image network a step)."""
    label_rule: str = "hazard"
    """``hazard`` (while a stuck actor is the hazard ahead, moving too), ``window`` (from the
    first stop behind it) or ``paper`` (classifier_data.label_states; docs/defix.md)."""
    epochs: int = 3
    batch_size: int = 64
    lr: float = 1e-3
    weight_decay: float = 1e-4
    widths: list[int] = field(default_factory=lambda: [16, 32, 64, 128, 128])
    speed_chunk: int = 10
    class_weighting: bool = True
    """Weight the loss ``n / (K · n_k)`` per class (False: plain cross-entropy)."""
    sampling: str = "shuffle"
    """``shuffle``: every state once an epoch; ``balanced``: an epoch of as many states drawn
    with replacement, each class equally often (``SAMPLINGS``; the rare classes' few states are
    seen many times instead of weighing more)."""
    seed: int = 0
    torch_threads: int = 2
    il_recall_target: float | None = None
    """The classifier's operating point: a policy wins a vote only when its logit beats IL's by
    the smallest margin that keeps this share of the held-out IL states with IL
    (:func:`choose_il_margin`, stored in the checkpoint); ``None``: the plain argmax."""
    policy_precision_target: float | None = None
    """With ``il_recall_target``: a margin per class instead, for this held-out precision of
    every policy class too (:func:`choose_class_margins`); ``None``: one margin for all."""

    def __post_init__(self) -> None:
        if self.il_recall_target is not None and not 0.0 < self.il_recall_target <= 1.0:
            raise ConfigError(
                f"classifier il_recall_target must be in (0, 1], got {self.il_recall_target}"
            )
        if self.policy_precision_target is not None and (
            self.il_recall_target is None or not 0.0 < self.policy_precision_target <= 1.0
        ):
            raise ConfigError(
                "classifier policy_precision_target must be in (0, 1] and needs "
                f"il_recall_target, got {self.policy_precision_target} with "
                f"il_recall_target {self.il_recall_target}"
            )
        if self.sampling not in SAMPLINGS:
            raise ConfigError(
                f"classifier sampling must be one of {SAMPLINGS}, got {self.sampling!r}"
            )
        if self.trunk not in TRUNKS:
            raise ConfigError(f"classifier trunk must be one of {TRUNKS}, got {self.trunk!r}")

    @classmethod
    def default(cls) -> TrainClassifierConfig:
        """``configs/classifier.yaml`` as shipped."""
        from defix_sumo.config import load_yaml

        return load_yaml(cls, Path(__file__).resolve().parents[1] / "configs" / "classifier.yaml")


def library_classes(
    library: Path, policies: Sequence[str] | None = None
) -> tuple[list[str], dict[str, int]]:
    """Class names (``il`` first) and scenario kind → class, from a policy library.

    ``policies``: the library policies to use (default: per scenario kind, the one with the best
    success rate, first added on ties).
    """
    from defix_sumo.agents.policy_library import PolicyLibrary

    if not Path(library).is_dir():
        raise LibraryError(f"{library}: no such policy library directory")
    entries = PolicyLibrary(library).entries()
    if policies:
        by_name = {e.name: e for e in entries}
        missing = [p for p in policies if p not in by_name]
        if missing:
            raise LibraryError(f"{library}: no policies {missing}; it has {sorted(by_name)}")
        chosen = [by_name[p] for p in policies]
    else:
        best: dict[str, Any] = {}
        for e in entries:
            if e.scenario_kind not in best or e.success_rate > best[e.scenario_kind].success_rate:
                best[e.scenario_kind] = e
        chosen = sorted(best.values(), key=lambda e: entries.index(e))
    if not chosen:
        raise LibraryError(f"{library}: the library holds no policy")
    kinds = [e.scenario_kind for e in chosen]
    if len(set(kinds)) != len(kinds):
        raise LibraryError(f"two chosen policies share a scenario kind: {kinds}")
    return ["il", *(e.name for e in chosen)], {e.scenario_kind: i + 1 for i, e in enumerate(chosen)}


def epoch_order(
    labels: np.ndarray, n_classes: int, sampling: str, rng: np.random.Generator
) -> np.ndarray:
    """The training states of one epoch, in order (``TrainClassifierConfig.sampling``)."""
    if sampling == "shuffle":
        return rng.permutation(len(labels))
    counts = np.bincount(labels, minlength=n_classes).astype(np.float64)
    present = counts > 0
    p = np.where(present, 1.0 / (present.sum() * np.maximum(counts, 1)), 0.0)[labels]
    return rng.choice(len(labels), size=len(labels), replace=True, p=p / p.sum())


def class_weights(labels: np.ndarray, n_classes: int) -> torch.Tensor:
    """``n / (K · n_k)`` per class present (absent classes weigh 0)."""
    counts = np.bincount(labels, minlength=n_classes).astype(np.float64)
    present = counts > 0
    w = np.zeros(n_classes)
    w[present] = counts.sum() / (present.sum() * counts[present])
    return torch.tensor(w, dtype=torch.float32)


def confusion(labels: np.ndarray, predicted: np.ndarray, n_classes: int) -> np.ndarray:
    """``[true, predicted]`` counts."""
    m = np.zeros((n_classes, n_classes), dtype=np.int64)
    np.add.at(m, (labels, predicted), 1)
    return m


def per_class_metrics(matrix: np.ndarray, names: Sequence[str]) -> dict[str, Any]:
    """Precision, recall and support per class, macro recall and accuracy."""
    out: dict[str, Any] = {}
    recalls = []
    for k, name in enumerate(names):
        tp = int(matrix[k, k])
        support = int(matrix[k].sum())
        predicted = int(matrix[:, k].sum())
        recall = tp / support if support else float("nan")
        out[name] = {
            "precision": tp / predicted if predicted else float("nan"),
            "recall": recall,
            "support": support,
        }
        if support:
            recalls.append(recall)
    out["macro_recall"] = float(np.mean(recalls)) if recalls else float("nan")
    out["accuracy"] = float(np.trace(matrix) / max(1, matrix.sum()))
    return out


def _batches(data: Mapping[str, np.ndarray], idx: np.ndarray, size: int):  # type: ignore[no-untyped-def]
    """``(inputs, labels)`` batches: the IL features when the data have them, else the sensors."""
    for s in range(0, len(idx), size):
        b = idx[s : s + size]
        if "features" in data:
            inputs: tuple[torch.Tensor, ...] = (torch.from_numpy(data["features"][b]),)
        else:
            inputs = (
                torch.from_numpy(data["raster"][b]),
                torch.from_numpy(data["target"][b]),
                torch.from_numpy(data["speed_hist"][b]),
            )
        yield inputs, torch.from_numpy(data["label"][b])


def logits_of(net: nn.Module, data: Mapping[str, np.ndarray], batch_size: int = 256) -> np.ndarray:
    """The classifier's logits ``[n, N]`` for every sample."""
    net.eval()
    out = []
    with torch.no_grad():
        for inputs, _ in _batches(data, np.arange(len(data["label"])), batch_size):
            out.append(net(*inputs).numpy())
    return np.concatenate(out) if out else np.zeros((0, 0), np.float32)


def predict(
    net: nn.Module,
    data: Mapping[str, np.ndarray],
    batch_size: int = 256,
    il_margin: Margins = 0.0,
) -> np.ndarray:
    """The classifier's vote for every sample (``policy_classifier.votes_of`` at ``il_margin``)."""
    return votes_of(logits_of(net, data, batch_size), il_margin)


def choose_il_margin(logits: np.ndarray, labels: np.ndarray, il_recall_target: float) -> float:
    """The smallest margin ≥ 0 at which at least ``il_recall_target`` of the IL states vote IL.

    A state votes IL when no policy's logit beats IL's by more than the margin, so the margin
    is the target quantile of (best policy logit − IL logit) over the IL-labelled states.
    """
    il = labels == 0
    if not il.any() or logits.shape[1] < 2:
        return 0.0
    lead = logits[il, 1:].max(axis=1) - logits[il, 0]
    ranked = np.sort(lead)
    needed = int(np.ceil(il_recall_target * len(ranked)))  # states that must stay with IL
    return max(0.0, float(ranked[max(needed, 1) - 1]))


SILENT_MARGIN_ABOVE = 1.0
"""How far above its highest held-out lead a class's margin goes when no margin meets the
targets with it voting: the class then never wins a held-out vote [logit]."""


def choose_class_margins(
    logits: np.ndarray,
    labels: np.ndarray,
    il_recall_target: float,
    precision_target: float,
    *,
    sweeps: int = 5,
    candidates: int = 256,
) -> list[float]:
    """A margin per class (``votes_of``'s operating point) for the targets on held-out states.

    Why per class: one margin for all (:func:`choose_il_margin`) must be as high as the
    noisiest class needs, which silences a class whose states are separable at a lower one.
    Starting from that one margin, coordinate passes set each policy class's margin, from 0 and
    the quantiles of its held-out leads over IL, to the value that first meets the targets (IL
    recall ≥ ``il_recall_target``, precision ≥ ``precision_target`` for every class that wins a
    vote; least shortfall while none does) and then has the highest mean recall over the policy
    classes; ties take the smaller margin. A class no margin makes precise enough is silenced
    (:data:`SILENT_MARGIN_ABOVE`). Index 0 (IL) is 0.
    """
    n_classes = logits.shape[1]
    if n_classes < 2 or not len(labels):
        return [0.0] * n_classes
    lead = logits[:, 1:] - logits[:, :1]
    start = choose_il_margin(logits, labels, il_recall_target)
    margins = np.array([0.0] + [start] * (n_classes - 1))

    def judged(m: np.ndarray) -> tuple[float, float]:
        matrix = confusion(labels, votes_of(logits, m), n_classes)
        voted = matrix.sum(axis=0)
        support = matrix.sum(axis=1)
        diag = np.diag(matrix).astype(np.float64)
        il_recall = diag[0] / support[0] if support[0] else 1.0
        precision = np.where(voted > 0, diag / np.maximum(voted, 1), 1.0)
        shortfall = max(0.0, il_recall_target - il_recall) + float(
            np.clip(precision_target - precision[1:], 0.0, None).sum()
        )
        present = support[1:] > 0
        recall = float((diag[1:][present] / support[1:][present]).mean()) if present.any() else 0.0
        return round(shortfall, 9), recall

    for _ in range(sweeps):
        before = margins.copy()
        for c in range(1, n_classes):
            above = np.unique(lead[:, c - 1][lead[:, c - 1] > 0])
            if len(above) > candidates:
                above = np.quantile(above, np.linspace(0.0, 1.0, candidates))
            top = float(lead[:, c - 1].max()) + SILENT_MARGIN_ABOVE
            best: tuple[tuple[float, float, float], float] | None = None
            for g in np.concatenate([[0.0], above, [max(top, 0.0)]]):
                trial = margins.copy()
                trial[c] = g
                shortfall, recall = judged(trial)
                key = (-shortfall, recall, -float(g))
                if best is None or key > best[0]:
                    best = (key, float(g))
            assert best is not None
            margins[c] = best[1]
        if np.array_equal(margins, before):
            break
    return [float(m) for m in margins]


def il_features(
    net: BrakeNet, data: Mapping[str, np.ndarray], batch_size: int = FEATURE_BATCH
) -> np.ndarray:
    """The IL net's fused features ``[N, 704]`` of every sample.

    ``net``: BatchNorm folded (``BrakeNet.for_inference``), as the DeFIX agent's forward has it.
    """
    out = np.zeros((len(data["label"]), 704), np.float32)
    with torch.inference_mode():
        for s in range(0, len(out), batch_size):
            out[s : s + batch_size] = net.features(
                torch.from_numpy(data["raster"][s : s + batch_size]),
                torch.from_numpy(data["target"][s : s + batch_size]),
                torch.from_numpy(data["speed_hist"][s : s + batch_size]),
            ).numpy()
    return out


def _classifier_net(
    cfg: TrainClassifierConfig,
    class_names: Sequence[str],
    train: Mapping[str, np.ndarray],
    il_fingerprint: str,
) -> nn.Module:
    from defix_sumo.agents.conv_layout import channels_last
    from defix_sumo.agents.policy_classifier import FeatureClassifierNet, PolicyClassifierNet

    if cfg.trunk == "il_features":
        return FeatureClassifierNet(class_names, il_fingerprint, train["features"].shape[1])
    c, h, w = train["raster"].shape[1:]
    return channels_last(
        PolicyClassifierNet(
            class_names,
            in_channels=c,
            image_size=[h, w],
            speed_len=train["speed_hist"].shape[1],
            widths=cfg.widths,
            speed_chunk=cfg.speed_chunk,
        )
    )


def train_classifier(
    train: Mapping[str, np.ndarray],
    held_out: Mapping[str, np.ndarray],
    class_names: Sequence[str],
    out_dir: Path,
    cfg: TrainClassifierConfig,
    *,
    meta: dict[str, Any] | None = None,
    il_checkpoint: str | Path | None = None,
) -> dict[str, Any]:
    """Train from scratch; write ``best.pt``, ``metrics.json`` and ``confusion.png``.

    ``il_checkpoint``: the IL net whose frozen features a ``trunk: il_features`` head reads
    (required there; the DeFIX agent must drive with the same checkpoint).
    """
    from defix_sumo.agents.checkpoint import load_checkpoint, save_checkpoint
    from defix_sumo.agents.policy_classifier import HEAD_KIND, KIND, operating_point_of
    from defix_sumo.sensors.raster_config import CHANNELS

    out_dir.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    torch.set_num_threads(cfg.torch_threads)
    rng = np.random.default_rng(cfg.seed)
    n_classes = len(class_names)
    t0 = time.perf_counter()
    il_fingerprint = ""
    if cfg.trunk == "il_features":
        from defix_sumo.agents.checkpoint import load_model, weights_fingerprint
        from defix_sumo.agents.il_net import KIND as IL_KIND

        if il_checkpoint is None:
            raise ConfigError("trunk il_features needs the IL checkpoint whose features it reads")
        il, il_ckpt = load_model(il_checkpoint, IL_KIND)
        assert isinstance(il, BrakeNet)
        il_fingerprint = weights_fingerprint(il_ckpt.state_dict)
        frozen = il.for_inference()
        train = {"features": il_features(frozen, train), "label": train["label"]}
        held_out = {"features": il_features(frozen, held_out), "label": held_out["label"]}
        logger.info("IL features of %d + %d states", len(train["label"]), len(held_out["label"]))
    net = _classifier_net(cfg, class_names, train, il_fingerprint)
    init_kwargs: dict[str, Any] = dict(getattr(net, "init_kwargs"))  # noqa: B009 - both nets have it
    kind = HEAD_KIND if cfg.trunk == "il_features" else KIND
    weights = class_weights(train["label"], n_classes) if cfg.class_weighting else None
    loss_fn = nn.CrossEntropyLoss(weight=weights)
    optim = torch.optim.Adam(net.parameters(), lr=cfg.lr, weight_decay=cfg.weight_decay)
    best: dict[str, Any] = {"macro_recall": -1.0}

    def save_best(model: nn.Module, extra: dict[str, Any] | None = None) -> None:
        save_checkpoint(
            out_dir / "best.pt",
            model,
            kind,
            init_kwargs,
            config=to_dict(cfg),
            metrics={k: v for k, v in best.items() if k != "confusion"},
            raster_channels=list(CHANNELS),
            extra=extra,
        )

    history = []
    from tqdm import tqdm

    for epoch in range(cfg.epochs):
        net.train()
        idx = epoch_order(train["label"], n_classes, cfg.sampling, rng)
        losses = []
        for inputs, y in tqdm(
            _batches(train, idx, cfg.batch_size),
            total=-(-len(idx) // cfg.batch_size),
            desc=f"classifier epoch {epoch + 1}/{cfg.epochs}",
            leave=False,
        ):
            loss = loss_fn(net(*inputs), y)
            optim.zero_grad()
            loss.backward()
            optim.step()
            losses.append(float(loss.detach()))
        matrix = confusion(held_out["label"], predict(net, held_out), n_classes)
        metrics = per_class_metrics(matrix, class_names)
        row = {"epoch": epoch + 1, "train_loss": float(np.mean(losses)), **metrics}
        history.append(row)
        logger.info(
            "epoch %d loss %.3f held-out macro recall %.3f",
            epoch + 1,
            row["train_loss"],
            metrics["macro_recall"],
        )
        if metrics["macro_recall"] > best["macro_recall"]:
            best = {**row, "confusion": matrix.tolist()}
            save_best(net)
    operating_point = None
    if cfg.il_recall_target is not None:
        best_net = _classifier_net(cfg, class_names, train, il_fingerprint)
        best_net.load_state_dict(load_checkpoint(out_dir / "best.pt").state_dict)
        logits = logits_of(best_net, held_out)
        point: dict[str, Any]
        if cfg.policy_precision_target is None:
            point = {"il_margin": choose_il_margin(logits, held_out["label"], cfg.il_recall_target)}
        else:
            point = {
                "class_margins": choose_class_margins(
                    logits, held_out["label"], cfg.il_recall_target, cfg.policy_precision_target
                )
            }
        margins = operating_point_of(point)
        matrix = confusion(held_out["label"], votes_of(logits, margins), n_classes)
        operating_point = {
            **point,
            "il_recall_target": cfg.il_recall_target,
            "policy_precision_target": cfg.policy_precision_target,
            **per_class_metrics(matrix, class_names),
            "confusion": matrix.tolist(),
        }
        save_best(best_net, point)
        logger.info(
            "operating point: margins %s, held-out IL recall %.3f",
            np.round(margins, 3).tolist(),
            operating_point["il"]["recall"],
        )
    summary = {
        **(meta or {}),
        "class_names": list(class_names),
        "train_counts": np.bincount(train["label"], minlength=n_classes).tolist(),
        "held_out_counts": np.bincount(held_out["label"], minlength=n_classes).tolist(),
        "class_weights": weights.tolist() if weights is not None else None,
        "best": best,
        "operating_point": operating_point,
        "history": history,
        "wall_s": time.perf_counter() - t0,
        "config": to_dict(cfg),
    }
    atomic_write_json(out_dir / "metrics.json", summary)
    plot_confusion(np.asarray(best["confusion"]), class_names, out_dir / "confusion.png")
    return summary


def plot_confusion(matrix: np.ndarray, names: Sequence[str], path: Path) -> None:
    """Row-normalised confusion matrix with the counts written in (matplotlib PNG)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rows = matrix.sum(axis=1, keepdims=True)
    norm = np.divide(matrix, rows, out=np.zeros_like(matrix, dtype=float), where=rows > 0)
    fig, ax = plt.subplots(figsize=(1.6 + 1.2 * len(names), 1.2 + 1.1 * len(names)))
    ax.imshow(norm, cmap="Blues", vmin=0, vmax=1)
    for i in range(len(names)):
        for j in range(len(names)):
            ax.text(
                j,
                i,
                f"{matrix[i, j]}\n{norm[i, j]:.0%}",
                ha="center",
                va="center",
                color="white" if norm[i, j] > 0.5 else "black",
                fontsize=9,
            )
    ax.set_xticks(range(len(names)), names, rotation=30, ha="right")
    ax.set_yticks(range(len(names)), names)
    ax.set_xlabel("predicted")
    ax.set_ylabel("label")
    ax.set_title("policy classifier, held-out drives")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
