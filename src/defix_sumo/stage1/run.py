"""Stage 1 end to end: D0 from the autopilot → IL → DAgger (D1, D2) → the paper's Table I.

Every step writes to its own folder under ``OUT`` and is skipped when its outputs exist, so the
whole stage resumes after an interruption; the last step renders the table to markdown
(``docs/results.md`` when asked) with the configuration that produced it.
"""

from __future__ import annotations

import json
import logging
import os
import platform
import re
import time
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, ClassVar

from defix_sumo.agents.registry import AgentSpec
from defix_sumo.config import (
    AT_LEAST_0,
    AT_LEAST_1,
    Bound,
    ConfigError,
    refuse_reported_set,
    to_dict,
)
from defix_sumo.io_utils import atomic_write_bytes, read_json
from defix_sumo.resources import resolve_network, resolve_routes
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.runtime.evaluate import EvalRequest, evaluate
from defix_sumo.stage1.collect import COLLECT_DEGRADATION, CollectRequest, collect
from defix_sumo.stage1.dagger import DAGGER_MODES, DaggerRequest, dagger

logger = logging.getLogger(__name__)


BASELINES = (("Cruise", "cruise"), ("SUMO", "sumo"), ("Overtaker", "overtaker"))
"""Untrained peer rows beside the autopilot (label, agent kind): the autopilot's controllers
that never brake, SUMO's own driver models (agents/baselines.py), and the privileged
autopilot that also passes stuck actors (agents/overtaker.py)."""


@dataclass(slots=True)
class Stage1Config:
    """Scale of a Stage 1 run (defaults: the paper's scale, shrunk to fit 2 CPU cores)."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "validation_seeds": AT_LEAST_0,
        "collect_seeds": AT_LEAST_0,
        "moving_brake_every_n": AT_LEAST_0,
        "dagger_rounds": AT_LEAST_0,
        "dagger_samples": AT_LEAST_1,
        "dagger_seeds": AT_LEAST_0,
        "train_seeds": AT_LEAST_0,
        "epochs": AT_LEAST_0,
        "eval_seeds": AT_LEAST_0,
        "eval_limit": AT_LEAST_1,
        "workers": AT_LEAST_1,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    d0_samples: int = 20000
    """Samples of D0 [count] (the paper: ~22k)."""
    train_routes: str = "train-fit"
    """Routes D0 and the DAgger rounds are driven on (``train`` less its validation routes)."""
    validation_routes: str = "val"
    """Routes every IL round is scored on in closed loop to choose the one to ship; never a
    set the table reports (``short``, ``long``)."""
    validation_seeds: tuple[int, ...] = (0, 1, 2)
    """Seeds of the validation drives."""
    collect_seeds: tuple[int, ...] = (0,)
    """Seeds the autopilot drives the train routes with while collecting D0."""
    moving_brake_every_n: int = 0
    """D0 also samples every N steps while the expert brakes at speed (0 = off;
    :data:`~defix_sumo.stage1.collect.MOVING_BRAKE_SAMPLE_EVERY_N_STEPS`)."""
    dagger_rounds: int = 2
    dagger_samples: int | None = 4000
    """Samples budget per DAgger round [count] (the paper: ~2k per round)."""
    dagger_seeds: tuple[int, ...] = (0,)
    """Seeds the IL agent drives the train routes with in each DAgger round: more seeds, more
    of the learner's own states per round."""
    dagger_mode: str = "takeover"
    """``takeover`` (the paper: the expert acts where the two disagree, disagreements are
    recorded) or ``label`` (Ross et al.: the learner keeps the wheel, the expert labels every
    10th step); :data:`~defix_sumo.stage1.dagger.DAGGER_MODES`."""
    train_seeds: tuple[int, ...] = (0,)
    """Training seeds: each trains its own D0 agent and drives its own DAgger chain (parts
    ``d1s<seed>``, ...), so a round is scored as the mean over independent replications and its
    spread is the training seeds' (one evaluation's spread is as large as a round's effect)."""
    round_checkpoint: str = "best"
    """Which epoch of a training stands for its round: ``best`` (best open-loop F1 on the
    held-out frames, ``best.pt``) or ``last`` (the final epoch, ``last.pt``): open-loop F1 did
    not rank driving agents (docs/results.md), so ``last`` selects nothing on it."""
    validation_reference: bool = True
    """Also drive the autopilot on the validation routes, as the yardstick of the curve."""
    eval_rounds: str = "all"
    """Which IL rounds the report sets score: ``all`` or ``selected`` (the validation pick)."""
    peers: tuple[str, ...] = ("cruise", "sumo")
    """Untrained peer rows beside the autopilot (:data:`BASELINES` kinds) that the report
    sets score."""
    validate_last_epoch: bool = True
    """Also drive each round's final epoch (``last.pt``) on the validation routes when the
    best open-loop epoch (``best.pt``) is another one. Why: the epoch with the best validation
    F1 on frames is no guide to driving (a D1 picked its first epoch, F1 0.752); the closed-loop
    pick chooses between the two."""
    epochs: int | None = None
    """Override of the train-il config's epochs (None = the config's)."""
    eval_seeds: tuple[int, ...] = (0, 1, 2)
    eval_sets: tuple[str, ...] = ("short", "long")
    eval_limit: int | None = None
    """Evaluate only the first N routes of each set (None = all)."""
    eval_limit_per_set: dict[str, int] = field(default_factory=dict)
    """Per-set override of ``eval_limit``, e.g. ``{long: 3}``."""
    workers: int = 2
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)

    def validate(self) -> None:
        """Refuse a selection on a reported set, and unknown options (before any work)."""
        for key in ("train_routes", "validation_routes"):
            refuse_reported_set("Stage1Config", key, getattr(self, key), tuple(self.eval_sets))
        unknown = set(self.peers) - {kind for _label, kind in BASELINES}
        if unknown:
            raise ConfigError(f"Stage1Config.peers: unknown {sorted(unknown)}")
        if self.eval_rounds not in ("all", "selected"):
            raise ConfigError(
                f"Stage1Config.eval_rounds must be all or selected: {self.eval_rounds!r}"
            )
        if self.dagger_mode not in DAGGER_MODES:
            raise ConfigError(
                f"Stage1Config.dagger_mode must be one of {sorted(DAGGER_MODES)}: "
                f"{self.dagger_mode!r}"
            )
        if self.round_checkpoint not in ("best", "last"):
            raise ConfigError(
                f"Stage1Config.round_checkpoint must be best or last: {self.round_checkpoint!r}"
            )
        if not self.train_seeds or len(set(self.train_seeds)) != len(self.train_seeds):
            raise ConfigError(
                f"Stage1Config.train_seeds must be distinct seeds: {list(self.train_seeds)}"
            )


@dataclass(frozen=True, slots=True)
class Candidate:
    """One IL round to validate: its checkpoint for each training seed."""

    label: str
    """Row name, e.g. ``IL (D1)``."""
    dataset: str
    """What it trained on, e.g. ``D0+D1 → 24.1k``."""
    specs: tuple[AgentSpec, ...]
    """One agent per training seed (in :attr:`Stage1Config.train_seeds` order)."""
    train_seeds: tuple[int, ...] = (0,)

    @classmethod
    def single(cls, label: str, spec: AgentSpec, dataset: str = "-") -> Candidate:
        """A round trained with one seed."""
        return cls(label, dataset, (spec,))


def run_stage1(
    out: Path,
    cfg: Stage1Config,
    train_config: Any = None,
    report: Path | None = None,
    progress: Callable[[str], None] | None = None,
    command: str = "",
) -> dict[str, Any]:
    """Run (or resume) Stage 1 and return the table's data (also written to ``OUT/table.json``)."""
    from defix_sumo.stage1.train_il import TrainILConfig, train_il

    say = progress or (lambda msg: logger.info("%s", msg))
    cfg.validate()
    net = resolve_network(None)
    _, train_routes = resolve_routes(cfg.train_routes)
    data = out / "data"
    tcfg = train_config if train_config is not None else TrainILConfig.default()
    if cfg.epochs is not None:
        tcfg = replace(tcfg, epochs=cfg.epochs)
    timings: dict[str, float] = {}

    t = time.perf_counter()
    say(
        f"collect D0 ({cfg.d0_samples} samples) from the autopilot on "
        f"{len(train_routes)} train routes"
    )
    collect(
        CollectRequest(
            agent=AgentSpec("autopilot"),
            net_file=net,
            route_files=train_routes,
            data_root=data,
            part_name="d0",
            seeds=cfg.collect_seeds,
            workers=cfg.workers,
            episode=replace(cfg.episode, degradation=COLLECT_DEGRADATION),
            max_samples=cfg.d0_samples,
            moving_brake_every_n=cfg.moving_brake_every_n,
        )
    )
    timings["collect_d0_s"] = time.perf_counter() - t

    several = cfg.train_seeds != (0,)
    ckpt_name = f"{cfg.round_checkpoint}.pt"
    d0_specs: list[AgentSpec] = []
    t = time.perf_counter()
    for seed in cfg.train_seeds:
        il_d0 = out / (f"il_d0_seed{seed}" if several else "il_d0")
        if not (il_d0 / ckpt_name).is_file() or read_json(il_d0 / "metrics.json") is None:
            say(f"train IL on D0 (training seed {seed})")
            train_il(data, il_d0, replace(tcfg, parts=["d0"], seed=seed))
        d0_specs.append(AgentSpec("il", str(il_d0 / ckpt_name)))
    timings["train_d0_s"] = time.perf_counter() - t

    t = time.perf_counter()
    say(f"DAgger: {cfg.dagger_rounds} rounds ({cfg.dagger_mode}) x {len(cfg.train_seeds)} chains")
    chains = [
        dagger(
            DaggerRequest(
                checkpoint=Path(str(d0_spec.checkpoint)),
                data_root=data,
                net_file=net,
                route_files=train_routes,
                out_dir=out / "dagger" / f"seed{seed}" if several else out / "dagger",
                rounds=cfg.dagger_rounds,
                seeds=cfg.dagger_seeds,
                workers=cfg.workers,
                train_config=replace(tcfg, seed=seed),
                episode=replace(cfg.episode, degradation=COLLECT_DEGRADATION),
                samples_per_round=cfg.dagger_samples,
                mode=cfg.dagger_mode,
                chain=f"s{seed}" if several else "",
                checkpoint_name=ckpt_name,
            )
        )
        for seed, d0_spec in zip(cfg.train_seeds, d0_specs, strict=True)
    ]
    timings["dagger_s"] = time.perf_counter() - t

    rounds: list[Candidate] = [
        Candidate("IL (D0)", _dataset_label(data, [["d0"]]), tuple(d0_specs), cfg.train_seeds)
    ]
    for k in range(1, len(chains[0]["rounds"]) + 1):
        specs = tuple(AgentSpec("il", chain["rounds"][k - 1]["checkpoint"]) for chain in chains)
        parts = [chain["rounds"][k - 1].get("parts") or _parts_upto(k) for chain in chains]
        rounds.append(Candidate(f"IL (D{k})", _dataset_label(data, parts), specs, cfg.train_seeds))
    if cfg.validate_last_epoch and cfg.round_checkpoint == "best":
        rounds = _with_last_epochs(rounds)
    t = time.perf_counter()
    selection = select_round(out, net, rounds, cfg, say)
    plot_validation_curve(selection, out / "validation_curve.png")
    timings["validation_s"] = time.perf_counter() - t
    if cfg.eval_rounds == "selected":
        rounds = [r for r in rounds if r.label == selection["selected"]]
    chosen = {r["agent"]: r["checkpoint"] for r in selection["rounds"]}
    agents: list[tuple[str, AgentSpec, str]] = [
        ("Autopilot", AgentSpec("autopilot"), "N/A"),
        *((label, AgentSpec(kind), "N/A") for label, kind in BASELINES if kind in cfg.peers),
        *((r.label, AgentSpec("il", chosen[r.label]), r.dataset) for r in rounds),
    ]
    from defix_sumo.data.dataset_store import DatasetStore

    table: dict[str, Any] = {
        "rows": [],
        "selection": selection,
        "config": to_dict(cfg),
        "timings": timings,
        "command": command or f"python -m defix_sumo stage1 --out {out}",
        "parts": DatasetStore(data).counts,
    }
    for route_set in cfg.eval_sets:
        _, files = resolve_routes(route_set)
        limit = cfg.eval_limit_per_set.get(route_set, cfg.eval_limit)
        if limit is not None:
            files = files[:limit]
        for label, spec, dataset in agents:
            slug = _slug(label)
            val = _val_metrics(spec.checkpoint)
            expert_val = _expert_val_metrics(spec.checkpoint, data)
            t = time.perf_counter()
            say(
                f"evaluate {label} on {route_set} "
                f"({len(files)} routes x {len(cfg.eval_seeds)} seeds)"
            )
            summary = evaluate(
                EvalRequest(
                    agent=spec,
                    net_file=net,
                    route_set=route_set,
                    route_files=files,
                    out_dir=out / "eval" / route_set / slug,
                    seeds=cfg.eval_seeds,
                    workers=cfg.workers,
                    episode=cfg.episode,
                )
            )
            timings[f"eval_{route_set}_{slug}_s"] = time.perf_counter() - t
            table["rows"].append(
                {
                    "route_set": route_set,
                    "agent": label,
                    "dataset": dataset,
                    "mean": summary["mean"],
                    "std_over_seeds": _std_over_seeds(summary),
                    "runs": len(summary["routes"]),
                    "blocked": summary["infraction_counts"]["by_type"].get("agent_blocked", 0),
                    "blocked_without_scenario_cause": _blocked_without_scenario_cause(summary),
                    "val": val,
                    "expert_val": expert_val,
                    "brake": _brake_rates(summary),
                    "per_km": summary.get("infractions_per_km", {}),
                }
            )
    atomic_write_bytes(out / "table.json", json.dumps(table, indent=1).encode())
    if report is not None:
        atomic_write_bytes(report, render_markdown(table, out).encode())
    return table


def select_round(
    out: Path,
    net: Path,
    rounds: list[Candidate],
    cfg: Stage1Config,
    say: Callable[[str], None],
) -> dict[str, Any]:
    """Score every IL round in closed loop on the validation routes and pick the best by DS.

    Open-loop brake F1 does not rank driving agents (docs/results.md), so the round to ship is
    the one that *drives* best, on routes no round trained on and no table reports: mean DS over
    the training seeds of each seed's mean over the validation routes × seeds, an earlier round
    on a tie. Of the chosen round, the training seed that drove best there is the checkpoint to
    ship. Writes ``OUT/selection.json``.
    """
    _, files = resolve_routes(cfg.validation_routes)

    def drive(spec: AgentSpec, folder: Path, label: str) -> dict[str, Any]:
        say(f"validate {label} on {cfg.validation_routes} ({len(files)} routes x "
            f"{len(cfg.validation_seeds)} seeds)")  # fmt: skip
        summary = evaluate(
            EvalRequest(
                agent=spec,
                net_file=net,
                route_set=cfg.validation_routes,
                route_files=files,
                out_dir=folder,
                seeds=cfg.validation_seeds,
                workers=cfg.workers,
                episode=cfg.episode,
                record=False,
            )
        )
        return {
            "checkpoint": spec.checkpoint,
            "mean": summary["mean"],
            "std_over_seeds": _std_over_seeds(summary),
            "runs": len(summary["routes"]),
            "brake": _brake_rates(summary),
            "per_km": summary.get("infractions_per_km", {}),
        }

    scored: list[dict[str, Any]] = []
    for cand in rounds:
        slug = _slug(cand.label)
        several = len(cand.specs) > 1
        per_seed = []
        for seed, spec in zip(cand.train_seeds, cand.specs, strict=True):
            folder = out / "validation" / slug / (f"seed{seed}" if several else "")
            name = f"{cand.label} seed {seed}" if several else cand.label
            per_seed.append({"train_seed": seed, **drive(spec, folder, name)})
        scored.append(_combine_seeds(cand, per_seed))
    best = max(range(len(scored)), key=lambda i: (scored[i]["mean"]["ds"], -i))
    selection: dict[str, Any] = {
        "validation_routes": cfg.validation_routes,
        "route_files": [p.name for p in files],
        "seeds": list(cfg.validation_seeds),
        "train_seeds": list(rounds[0].train_seeds) if rounds else [],
        "rounds": scored,
        "selected": scored[best]["agent"],
        "selected_checkpoint": scored[best]["checkpoint"],
        "rule": "highest mean DS over the training seeds of the validation routes x seeds "
        "(earlier round on a tie); of that round, the training seed with the highest DS",
    }
    if cfg.validation_reference:
        selection["reference"] = {
            "agent": "Autopilot",
            **drive(AgentSpec("autopilot"), out / "validation" / "autopilot", "Autopilot"),
        }
    atomic_write_bytes(out / "selection.json", json.dumps(selection, indent=1).encode())
    return selection


def _combine_seeds(cand: Candidate, per_seed: list[dict[str, Any]]) -> dict[str, Any]:
    """A round's validation record: the mean over its training seeds and the best seed."""
    import numpy as np

    ds = [p["mean"]["ds"] for p in per_seed]
    top = per_seed[int(np.argmax(ds))]
    mean = {k: float(np.mean([p["mean"][k] for p in per_seed])) for k in ("rc", "is", "ds")}
    if len(per_seed) > 1:
        spread = {k: float(np.std([p["mean"][k] for p in per_seed])) for k in ("rc", "is", "ds")}
    else:
        spread = per_seed[0]["std_over_seeds"]
    return {
        "agent": cand.label,
        "dataset": cand.dataset,
        "checkpoint": top["checkpoint"],
        "mean": mean,
        "std_over_seeds": spread,
        "spread_over": "training seeds" if len(per_seed) > 1 else "evaluation seeds",
        "runs": sum(p["runs"] for p in per_seed),
        "brake": _mean_brake([p["brake"] for p in per_seed]),
        "per_seed": per_seed,
    }


def _mean_brake(rates: list[dict[str, Any] | None]) -> dict[str, Any] | None:
    """Brake recall / precision (and recall by hazard) averaged over training seeds."""
    known = [r for r in rates if r]
    if not known:
        return None

    def avg(values: list[Any]) -> float | None:
        values = [v for v in values if v is not None]
        return float(sum(values) / len(values)) if values else None

    kinds = dict.fromkeys(k for r in known for k in (r.get("recall_by_kind") or {}))
    return {
        "recall": avg([r["recall"] for r in known]),
        "precision": avg([r["precision"] for r in known]),
        "onset_recall": avg([r.get("onset_recall") for r in known]),
        "onset_precision": avg([r.get("onset_precision") for r in known]),
        "recall_by_kind": {
            k: avg([(r.get("recall_by_kind") or {}).get(k) for r in known]) for k in kinds
        },
    }


def _slug(label: str) -> str:
    """A row's folder name: ``IL (D1, epoch 8)`` → ``il_d1_epoch_8``."""
    return re.sub(r"[^a-z0-9]+", "_", label.lower()).strip("_")


def _with_last_epochs(rounds: list[Candidate]) -> list[Candidate]:
    """Each round, followed by its final epoch when that is not the epoch ``best.pt`` holds.

    With several training seeds the final-epoch row takes every seed's ``last.pt`` once any
    seed's best epoch is not its last.
    """
    out: list[Candidate] = []
    for cand in rounds:
        out.append(cand)
        lasts, differs, epochs = [], False, 0
        for spec in cand.specs:
            folder = Path(str(spec.checkpoint)).parent
            record = read_json(folder / "metrics.json")
            if not isinstance(record, dict):
                break
            history = record.get("history", [])
            if not history or not (folder / "last.pt").is_file():
                break
            differs |= record.get("best_epoch") != history[-1]["epoch"]
            epochs = len(history)
            lasts.append(AgentSpec("il", str(folder / "last.pt")))
        else:
            if differs:
                label = f"{cand.label[:-1]}, epoch {epochs})"
                out.append(Candidate(label, cand.dataset, tuple(lasts), cand.train_seeds))
    return out


def _brake_rates(summary: dict[str, Any]) -> dict[str, Any] | None:
    """Recall / precision while moving against the autopilot's rules (None: not measured)."""
    brakes = summary.get("brake_agreement")
    if not brakes:
        return None
    keys = ("recall", "precision", "recall_by_kind", "onset_recall", "onset_precision")
    return {k: brakes.get(k) for k in keys}


def _blocked_without_scenario_cause(summary: dict[str, Any]) -> int:
    """``agent_blocked`` ends whose root cause is no scenario actor (background traffic or nothing).

    The root cause is what the blocking chain ends at (``InfractionMonitor``): a queue of
    background cars behind a stuck vehicle still counts as the stuck vehicle.

    The autopilot is only ever blocked by the scenario's stuck vehicles and obstacles; an
    agent that stops for anything else and stays stopped shows up here (the IL inertia failure).
    """
    return sum(
        1
        for route in summary["routes"]
        for inf in route["infractions"]
        if inf["type"] == "agent_blocked"
        and (inf.get("details") or {}).get("scenario_kind") in (None, "", "background")
    )


def _val_metrics(checkpoint: str | None) -> dict[str, float] | None:
    """Best-epoch validation brake metrics stored beside a checkpoint (None: no checkpoint)."""
    if not checkpoint:
        return None
    record = read_json(Path(checkpoint).parent / "metrics.json")
    best = record.get("best", {}) if isinstance(record, dict) else {}
    keys = ("val/f1", "val/precision", "val/recall", "val/accuracy")
    if not all(k in best for k in keys):
        return None
    return {k.split("/", 1)[1]: float(best[k]) for k in keys}


def _expert_val_metrics(checkpoint: str | None, data: Path) -> dict[str, float] | None:
    """Brake metrics of a checkpoint on the *expert's* frames (D0) of its validation routes.

    Why beside the best-epoch figure: from D1 on, a round's validation set also holds that
    round's DAgger frames of the held-out routes, which are by construction the frames the
    previous agent got wrong, so that F1 is not one yardstick across rounds. The D0 frames of the
    same routes are (for rounds that share the route split).
    """
    if not checkpoint:
        return None
    record = read_json(Path(checkpoint).parent / "metrics.json")
    routes = record.get("val_routes") if isinstance(record, dict) else None
    if not routes:
        return None
    import torch
    from torch.utils.data import DataLoader

    from defix_sumo.agents.checkpoint import load_model
    from defix_sumo.agents.il_net import KIND
    from defix_sumo.data.brake_dataset import BrakeDataset
    from defix_sumo.stage1.train_il import evaluate as evaluate_net

    frames = BrakeDataset(data, parts=["d0"], routes=routes)
    if len(frames) == 0:
        return None
    model, _ = load_model(checkpoint, KIND)
    metrics = evaluate_net(
        model, DataLoader(frames, batch_size=256), torch.device("cpu"), threshold=0.5
    )
    return {k: float(metrics[k]) for k in ("f1", "precision", "recall", "accuracy")}


def _parts_upto(k: int) -> list[str]:
    """The parts a single-chain round ``k`` trained on (runs written before ``parts`` was)."""
    return [f"d{j}" for j in range(k + 1)]


def _dataset_label(data: Path, parts_by_chain: list[list[str]]) -> str:
    """``D0+D1 → 24.1k``: the round's parts and its mean sample count over the chains."""
    from defix_sumo.data.dataset_store import DatasetStore

    counts = DatasetStore(data).counts
    total = sum(sum(counts.get(p, 0) for p in parts) for parts in parts_by_chain)
    n = total / max(1, len(parts_by_chain))
    names = "+".join(f"D{j}" for j in range(len(parts_by_chain[0])))
    return f"{names} → {n / 1000:.1f}k"


def _std_over_seeds(summary: dict[str, Any]) -> dict[str, float]:
    import numpy as np

    per_seed = list(summary["per_seed_mean"].values())
    if not per_seed:
        return {"rc": 0.0, "is": 0.0, "ds": 0.0}
    return {k: float(np.std([m[k] for m in per_seed])) for k in ("rc", "is", "ds")}


def brake_cell(brake: dict[str, Any] | None, onsets: bool = False) -> str:
    """``R / P`` of the closed-loop brake agreement, per step or per onset (``—``: none)."""
    if not brake:
        return "—"
    keys = ("onset_recall", "onset_precision") if onsets else ("recall", "precision")
    return " / ".join("—" if brake.get(k) is None else f"{brake[k]:.2f}" for k in keys)


def _per_km_cell(row: dict[str, Any], kind: str) -> str:
    """Infractions of one type per km driven (``—`` for rows written without the rates)."""
    per_km = row.get("per_km")
    return "—" if per_km is None else f"{per_km.get(kind, 0.0):.2f}"


def _selection_lines(selection: dict[str, Any]) -> list[str]:
    """The validation table that chose the round to ship (the DAgger curve, in numbers)."""
    train_seeds = selection.get("train_seeds") or [0]
    over = "training seeds" if len(train_seeds) > 1 else "evaluation seeds"
    lines = [
        f"## Validation: the round to ship (`{selection['validation_routes']}`, "
        f"{len(selection['route_files'])} routes × seeds {selection['seeds']}, "
        f"training seeds {train_seeds})",
        "",
        f"± is the standard deviation over the {over}; `DS by seed` lists each training seed's "
        "mean DS.",
        "",
        "| round | trained on | RC | IS | DS | DS by seed | brake R / P (moving) "
        "| brake onsets R / P | recall by hazard |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    reference = selection.get("reference")
    if reference:
        m, s = reference["mean"], reference["std_over_seeds"]
        lines.append(
            f"| {reference['agent']} (privileged) | N/A | {m['rc']:.2f} ± {s['rc']:.2f} "
            f"| {m['is']:.3f} ± {s['is']:.3f} | {m['ds']:.2f} ± {s['ds']:.2f} | — "
            f"| {brake_cell(reference.get('brake'))} "
            f"| {brake_cell(reference.get('brake'), onsets=True)} | — |"
        )
    for r in selection["rounds"]:
        m, s = r["mean"], r["std_over_seeds"]
        brake = r.get("brake") or {}
        kinds = ", ".join(
            f"{k} {v:.2f}" for k, v in (brake.get("recall_by_kind") or {}).items() if v is not None
        )
        by_seed = " / ".join(f"{p['mean']['ds']:.1f}" for p in r.get("per_seed", [])) or "—"
        mark = " **(selected)**" if r["agent"] == selection["selected"] else ""
        lines.append(
            f"| {r['agent']}{mark} | {r['dataset']} | {m['rc']:.2f} ± {s['rc']:.2f} "
            f"| {m['is']:.3f} ± {s['is']:.3f} | {m['ds']:.2f} ± {s['ds']:.2f} | {by_seed} "
            f"| {brake_cell(r.get('brake'))} | {brake_cell(r.get('brake'), onsets=True)} "
            f"| {kinds or '—'} |"
        )
    lines += ["", f"Rule: {selection['rule']}.", ""]
    return lines


def plot_validation_curve(selection: dict[str, Any], path: Path) -> Path:
    """The DAgger curve: each round's validation DS, mean ± std over training seeds, as a PNG.

    Each training seed is a dot; the autopilot's validation DS, where measured, is a line.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    rounds = selection["rounds"]
    fig, ax = plt.subplots(figsize=(6.4, 3.6), dpi=120)
    xs = list(range(len(rounds)))
    means = [r["mean"]["ds"] for r in rounds]
    spreads = [r["std_over_seeds"]["ds"] for r in rounds]
    ax.errorbar(
        xs, means, yerr=spreads, fmt="o-", capsize=4, color="tab:blue", label="IL mean ± std"
    )
    for x, r in zip(xs, rounds, strict=True):
        seeds = [p["mean"]["ds"] for p in r.get("per_seed", [])]
        ax.scatter([x] * len(seeds), seeds, s=12, color="tab:blue", alpha=0.4)
    reference = selection.get("reference")
    if reference:
        ax.axhline(reference["mean"]["ds"], color="tab:green", ls="--", label="autopilot")
    ax.set_xticks(xs, [r["agent"].removeprefix("IL ").strip("()") for r in rounds], fontsize=8)
    ax.set_ylabel(f"DS on {selection['validation_routes']} [%]")
    ax.set_title(
        f"IL rounds on {selection['validation_routes']}: {len(selection['route_files'])} routes "
        f"x seeds {selection['seeds']}, training seeds {selection.get('train_seeds', [0])}",
        fontsize=9,
    )
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path)
    plt.close(fig)
    return path


def render_markdown(table: dict[str, Any], out: Path) -> str:
    """The paper's Table I layout: RC / IS / DS, mean ± std over seeds, per route set."""
    lines = [
        "# Stage 1 results: the paper's Table I on the SUMO town",
        "",
        "RC and DS in percent, IS in 0–1; mean over all routes × seeds, ± the standard",
        "deviation of the per-seed means (the paper's ± is over its 3 runs). `blocked` counts",
        "`agent_blocked` route ends (the stuck-vehicle failure DeFIX's Stage 2 fixes), and in",
        "brackets those with no scenario actor ahead (stopped for traffic, or for nothing). The",
        "validation brake F1 (precision / recall) is the checkpoint's best epoch on the held-out",
        "train routes, at the 0.5 threshold; from D1 on that set includes the round's DAgger",
        "frames (what the previous agent got wrong), so the last column also gives the F1 on the",
        "expert's own (D0) frames of the same held-out routes. `brake R / P` is measured while",
        "the agent drives: on every step at more than 1 m/s, the autopilot's brake rules are",
        "evaluated on the agent's state and compared with its decision (recall = share of the",
        "rules' brakes the agent also made, precision = share of its brakes the rules made).",
        "",
    ]
    for route_set in dict.fromkeys(r["route_set"] for r in table["rows"]):
        lines += [
            f"## {route_set}",
            "",
            "| agent | trained on | RC | IS | DS | runs | blocked | brake R / P (moving) "
            "| brake onsets R / P | red light /km | vehicle coll. /km | walker coll. /km "
            "| val brake F1 (P / R) | F1 on expert val frames |",
            "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
        ]
        for r in (r for r in table["rows"] if r["route_set"] == route_set):
            m, s = r["mean"], r["std_over_seeds"]
            v = r.get("val")
            val = f"{v['f1']:.3f} ({v['precision']:.2f} / {v['recall']:.2f})" if v else "—"
            e = r.get("expert_val")
            expert = f"{e['f1']:.3f}" if e else "—"
            n_stray = r.get("blocked_without_scenario_cause")
            stray = "" if n_stray is None else f" ({n_stray})"
            lines.append(
                f"| {r['agent']} | {r['dataset']} | {m['rc']:.2f} ± {s['rc']:.2f} "
                f"| {m['is']:.3f} ± {s['is']:.3f} "
                f"| {m['ds']:.2f} ± {s['ds']:.2f} | {r['runs']} | {r['blocked']}{stray} "
                f"| {brake_cell(r.get('brake'))} | {brake_cell(r.get('brake'), onsets=True)} "
                f"| {_per_km_cell(r, 'red_light')} | {_per_km_cell(r, 'collision_vehicle')} "
                f"| {_per_km_cell(r, 'collision_pedestrian')} | {val} | {expert} |"
            )
        lines.append("")
    selection = table.get("selection")
    if selection:
        lines += _selection_lines(selection)
    cfg = table["config"]
    lines += [
        "## How this was produced",
        "",
        f"- command: `{table['command']}` (every step resumes from `{out}`)",
        "- dataset parts: " + ", ".join(f"{k} {v}" for k, v in table.get("parts", {}).items()),
        f"- machine: {platform.platform()}, {platform.processor() or 'cpu'}, "
        f"{os.cpu_count()} cores, no GPU",
        f"- D0: {cfg['d0_samples']} samples on `{cfg.get('train_routes', 'train')}`, collect "
        f"seeds {cfg['collect_seeds']}; DAgger: {cfg['dagger_rounds']} rounds, ≤ "
        f"{cfg['dagger_samples']} samples each, seeds {cfg.get('dagger_seeds', [0])}; "
        "evaluation seeds "
        f"{cfg['eval_seeds']}, route limit {cfg['eval_limit']} {cfg['eval_limit_per_set'] or ''}",
        f"- background traffic: {cfg['episode']['traffic']['vehicles']} vehicles, "
        f"{cfg['episode']['traffic']['pedestrians']} pedestrians; cruise speed "
        f"{cfg['episode']['control']['cruise_speed_mps']} m/s",
        "- wall times of this invocation [s] (≈ 0 = done by an earlier, resumed invocation): "
        + ", ".join(f"{k} {v:.0f}" for k, v in table["timings"].items()),
        "",
    ]
    return "\n".join(lines)
