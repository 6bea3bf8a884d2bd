"""DAgger rounds: the IL agent drives with the autopilot watching; its states become D1, D2, ...

Each round appends a new dataset part (earlier parts are never touched) and retrains the IL
agent from scratch on D0 and the chain's parts so far, as in the paper (D0 → D1 → D2). Two
ways to drive a round (:data:`DAGGER_MODES`): the paper's, where the expert takes over at a
disagreement and only disagreements are recorded, and Ross et al.'s, where the learner keeps the
wheel and the expert labels its states. Several chains (one per training seed) share D0 and
keep their own parts (``d1s1``, ``d2s1``, ...). A round that finished (its checkpoint and
``round.json`` exist) is skipped on rerun, so an interrupted DAgger resumes.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from defix_sumo.agents.registry import AgentSpec, check_spec
from defix_sumo.data.dataset_store import DatasetStore
from defix_sumo.io_utils import atomic_write_json, read_json
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.stage1.collect import CollectRequest, collect

logger = logging.getLogger(__name__)

DAGGER_MODES = {"takeover": "dagger", "label": "dagger-label"}
"""DAgger round kinds → their collect mode (:data:`~defix_sumo.stage1.collect.COLLECT_MODES`):
``takeover`` is the paper's, ``label`` Ross et al.'s."""


@dataclass(slots=True)
class DaggerRequest:
    """What ``dagger`` was asked to do."""

    checkpoint: Path
    """The IL checkpoint of round 0 (trained on D0)."""
    data_root: Path
    net_file: Path
    route_files: list[Path]
    out_dir: Path
    rounds: int = 2
    seeds: tuple[int, ...] = (0,)
    workers: int = 1
    train_config: Any = None
    """A ``TrainILConfig`` (None = the defaults of ``configs/il.yaml``)."""
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)
    samples_per_round: int | None = None
    mode: str = "takeover"
    """A :data:`DAGGER_MODES` key."""
    chain: str = ""
    """Suffix of this chain's part names (``d1`` + chain); D0 is shared by every chain."""
    checkpoint_name: str = "best.pt"
    """Which checkpoint of a round drives the next one and is returned: ``best.pt`` (best
    open-loop epoch) or ``last.pt`` (final epoch)."""
    backend: str = "process"
    ray_address: str | None = None


def dagger(req: DaggerRequest) -> dict[str, Any]:
    """Run (or resume) the DAgger rounds; returns per-round stats and the final checkpoint."""
    from defix_sumo.stage1.train_il import TrainILConfig, train_il

    if req.mode not in DAGGER_MODES:
        raise ValueError(f"DAgger mode must be one of {sorted(DAGGER_MODES)}, got {req.mode!r}")
    base_cfg = req.train_config if req.train_config is not None else TrainILConfig.default()
    # bad input stops before the dataset or the out directory is touched
    check_spec(AgentSpec("il", str(req.checkpoint)))
    DatasetStore(req.data_root)  # DAgger adds parts to an existing dataset (its D0)
    req.out_dir.mkdir(parents=True, exist_ok=True)
    checkpoint = Path(req.checkpoint)
    rounds: list[dict[str, Any]] = []
    for r in range(1, req.rounds + 1):
        round_dir = req.out_dir / f"round{r}"
        record = read_json(round_dir / "round.json")
        if isinstance(record, dict) and (round_dir / req.checkpoint_name).is_file():
            logger.info("DAgger round %d already done: %s", r, round_dir / req.checkpoint_name)
            rounds.append(record)
            checkpoint = round_dir / req.checkpoint_name
            continue
        part = f"d{r}{req.chain}"
        stats = collect(
            CollectRequest(
                agent=AgentSpec("il", str(checkpoint)),
                net_file=req.net_file,
                route_files=req.route_files,
                data_root=req.data_root,
                part_name=part,
                seeds=req.seeds,
                workers=req.workers,
                episode=req.episode,
                mode=DAGGER_MODES[req.mode],
                max_samples=req.samples_per_round,
                backend=req.backend,
                ray_address=req.ray_address,
            )
        )
        parts = ["d0", *(f"d{k}{req.chain}" for k in range(1, r + 1))]
        train_cfg = replace(base_cfg, parts=parts)
        metrics = train_il(req.data_root, round_dir, train_cfg)
        record = {
            "round": r,
            "part": part,
            "parts": parts,
            "mode": req.mode,
            "driver_checkpoint": str(checkpoint),
            "samples_added": stats["samples_added"],
            "part_count": stats["part_count"],
            "metrics": metrics,
            "checkpoint": str(round_dir / req.checkpoint_name),
        }
        atomic_write_json(round_dir / "round.json", record)
        rounds.append(record)
        checkpoint = round_dir / req.checkpoint_name
    summary = {"rounds": rounds, "final_checkpoint": str(checkpoint)}
    atomic_write_json(req.out_dir / "dagger.json", summary)
    return summary
