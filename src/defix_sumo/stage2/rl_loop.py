"""The training loop's parts: collection, the gradient steps on each batch, resumable state.

The loop itself reads as TorchRL's: collect → extend → sample → loss → step → target update →
log, with a greedy checkpoint evaluation every ``eval_every_frames``
(:mod:`~defix_sumo.stage2.background_eval`) and ``last.pt`` written atomically every
``checkpoint_every_s`` and whenever an evaluation is handed out or comes back, so a killed run
resumes from it (its replay buffer restarts empty: refilled within a few batches).
"""

from __future__ import annotations

import copy
import logging
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch

from defix_sumo.agents.dqn import KIND, DQNPolicyNet
from defix_sumo.config import to_dict
from defix_sumo.io_utils import read_json
from defix_sumo.stage2.background_eval import CheckpointEvaluator, PendingEval
from defix_sumo.stage2.rl_config import TrainRLConfig
from defix_sumo.stage2.rl_model import Learner

logger = logging.getLogger(__name__)


@dataclass(slots=True)
class RunState:
    """A run's counters and history: what ``last.pt`` keeps beside the weights."""

    frames: int = 0
    updates: int = 0
    best_success: float = -1.0
    wall_before_s: float = 0.0
    """Wall time of the runs this one resumes [s]."""
    wait_before_s: float = 0.0
    update_s: float = 0.0
    history: list[dict[str, Any]] = field(default_factory=list)
    pending_evals: list[PendingEval] = field(default_factory=list)
    started: float = field(default_factory=time.perf_counter)
    saved_at: float = field(default_factory=time.perf_counter)

    @classmethod
    def resume(cls, last: Path, learner: Learner) -> RunState:
        """A fresh state, or the one ``last`` kept (its weights and optimiser loaded too)."""
        from defix_sumo.agents.checkpoint import load_checkpoint

        if not last.is_file():
            return cls()
        state = load_checkpoint(last, KIND)
        learner.policy_net.load_state_dict(state.state_dict)
        extra = state.extra
        learner.loss.load_state_dict(extra["loss"])
        learner.optim.load_state_dict(extra["optim"])
        learner.greedy.eps.fill_(float(extra["eps"]))
        logger.info("resuming %s at %d frames", last.parent, int(extra["frames"]))
        return cls(
            frames=int(extra["frames"]),
            updates=int(extra["updates"]),
            best_success=float(extra["best_success"]),
            wall_before_s=float(extra["wall_s"]),
            wait_before_s=float(extra.get("collect_wait_s", 0.0)),
            update_s=float(extra.get("update_s", 0.0)),
            history=list(extra.get("history", [])),
            pending_evals=[PendingEval(**p) for p in extra.get("pending_evals", [])],
        )

    def resubmit_pending(self, evaluator: CheckpointEvaluator, policy_net: DQNPolicyNet) -> None:
        """Queue an interrupted run's evaluations again, by the same weights."""
        for pending in self.pending_evals:
            kept = next((h for h in self.history if h["frames"] == pending.frames), pending.row)
            evaluator.resubmit(
                PendingEval(pending.frames, kept, pending.state_dict), policy_net.init_kwargs
            )

    def start_clock(self) -> None:
        """Start this process's share of the wall time (and of the checkpoint interval)."""
        self.started = self.saved_at = time.perf_counter()

    def wall_s(self) -> float:
        """Wall time of the run so far, resumed runs included [s]."""
        return self.wall_before_s + time.perf_counter() - self.started

    def checkpoint(
        self,
        last: Path,
        learner: Learner,
        evaluator: CheckpointEvaluator,
        batches: Batches,
        cfg: TrainRLConfig,
        *,
        force: bool,
    ) -> None:
        """Write ``last.pt`` when ``force``d or ``checkpoint_every_s`` after the last write.

        ``force`` when an evaluation was handed out or came back, so that ``best.pt`` and
        ``last.pt`` always agree; every batch would be 469 writes of 6.5 MB a 30k-frame run.
        """
        from defix_sumo.agents.checkpoint import save_checkpoint

        if not force and time.perf_counter() - self.saved_at < cfg.checkpoint_every_s:
            return
        self.saved_at = time.perf_counter()
        policy_net = learner.policy_net
        save_checkpoint(
            last,
            policy_net,
            KIND,
            policy_net.init_kwargs,
            config=to_dict(cfg),
            extra={
                "loss": learner.loss.state_dict(),
                "optim": learner.optim.state_dict(),
                "eps": float(learner.greedy.eps),
                "frames": self.frames,
                "updates": self.updates,
                "best_success": self.best_success,
                "wall_s": self.wall_s(),
                "collect_wait_s": self.wait_before_s + batches.wait_s,
                "update_s": self.update_s,
                "history": self.history,
                "pending_evals": [
                    {"frames": p.frames, "row": p.row, "state_dict": p.state_dict}
                    for p in evaluator.pending()
                ],
            },
        )


def make_collector(
    env_fn: Callable[[], Any], explore: Any, cfg: TrainRLConfig, frames_done: int
) -> Any:
    """A seeded ``MultiSyncCollector`` of ``workers`` processes for the frames still to collect.

    The envs live in collector processes even with one worker: libsumo runs one simulation per
    process, and the greedy evaluation runs its own elsewhere. The weight sync is atomic:
    workers act on a private copy refreshed by ``update_policy_weights_()`` after each batch's
    updates, never on weights an optimizer step is halfway through. There is no collector-side
    uniform warm-up: ε starts at 1 with held random actions, which is the warm-up
    (``init_random_frames`` only delays the first gradient step).
    """
    from torchrl.collectors import MultiSyncCollector
    from torchrl.data.postprocs import MultiStep
    from torchrl.weight_update import SharedMemWeightSyncScheme

    postproc = MultiStep(gamma=cfg.gamma, n_steps=cfg.n_steps) if cfg.n_steps > 1 else None
    collector = MultiSyncCollector(
        [env_fn] * max(1, cfg.workers),
        explore,
        weight_sync_schemes={"policy": SharedMemWeightSyncScheme(atomic=True)},
        frames_per_batch=cfg.frames_per_batch,
        total_frames=cfg.frames - frames_done,
        postproc=postproc,
    )
    # one seed fixes the run: each worker's env RNG (starts, SUMO seeds), torch (exploration)
    # and numpy; then a reset, so the first episode is drawn from the seeded RNG too. A resumed
    # run reseeds with its frame count (it does not retrace the killed run's collection).
    collector.set_seed(cfg.seed + frames_done)
    collector.reset()
    return collector


class EvalSchedule:
    """When the next checkpoint evaluation is due.

    Every ``eval_every_frames`` from ``eval_from_frames`` on, and at the last frame.
    """

    def __init__(self, cfg: TrainRLConfig, frames_done: int) -> None:
        self.cfg = cfg
        self.next = (frames_done // cfg.eval_every_frames + 1) * cfg.eval_every_frames
        while self.next < cfg.eval_from_frames:
            self.next += cfg.eval_every_frames

    def due(self, frames: int) -> bool:
        """Whether an evaluation is handed out at ``frames`` (and the next one scheduled)."""
        if frames >= self.next or frames >= self.cfg.frames:
            self.next += self.cfg.eval_every_frames
            return True
        return False


def train_on_batch(
    batch: Any,
    learner: Learner,
    buffer: Any,
    batches: Batches,
    cfg: TrainRLConfig,
    run: RunState,
) -> dict[str, Any]:
    """Store one batch, run its ``updates_per_batch`` gradient steps; its training-log row."""
    batch = batch.reshape(-1)
    n = batch.numel()
    run.frames += n
    learner.greedy.step(n)
    buffer.extend(batch)
    # pipelined: the workers collect the next batch with the weights of the updates so far
    # (one batch behind) while this process trains on the one just taken
    batches.ask_next()
    t_update = time.perf_counter()
    losses = []
    if run.frames >= cfg.init_random_frames:
        params = learner.loss.parameters
        for _ in range(cfg.updates_per_batch):
            sample = buffer.sample()
            value = learner.loss(sample)["loss"]
            learner.optim.zero_grad()
            value.backward()
            torch.nn.utils.clip_grad_norm_(params(), 10.0)
            learner.optim.step()
            if cfg.prioritized_replay:
                buffer.update(sample)  # the loss wrote each sample's "td_error"
            learner.target.step()
            run.updates += 1
            losses.append(float(value.detach()))
    run.update_s += time.perf_counter() - t_update
    batches.trained()
    done = batch.get(("next", "done")).squeeze(-1)
    rewards = batch.get(("next", "reward")).squeeze(-1)
    wall = run.wall_s()
    return {
        "frames": run.frames,
        "train/reward_mean": float(rewards.mean()),
        "train/episodes_done": int(done.sum()),
        "train/epsilon": float(learner.greedy.eps),
        "train/loss": float(np.mean(losses)) if losses else float("nan"),
        "time/wall_s": wall,
        "time/fps": run.frames / max(wall, 1e-9),
        "time/collect_wait_s": run.wait_before_s + batches.wait_s,
        "time/update_s": run.update_s,
    }


class Batches:
    """The collector's batches, optionally one ahead of the trainer (``pipelined``).

    TorchRL's ``MultiSyncCollector`` starts collecting only when the next batch is asked for,
    so with the plain loop the collector workers sit idle while the trainer runs its
    ``updates_per_batch`` gradient steps (~0.3 s a batch, a third of a run's wall time on
    2 cores). Pipelined, the next batch is asked for (in a helper thread, which only waits on
    the workers' queue) as soon as one is taken, after the weights of the updates so far went
    to the workers: batch k+1 is collected by the policy as it stood after batch k−1's updates
    while the trainer works on batch k. The lag is always exactly one batch, whatever the
    timing, so a seed still fixes the run. Not pipelined, batch k+1 is collected by the weights
    after batch k's updates, as in TorchRL's examples.
    """

    def __init__(self, collector: Any, *, pipelined: bool) -> None:
        import concurrent.futures

        self._collector = collector
        self._source = iter(collector)
        self._thread = concurrent.futures.ThreadPoolExecutor(1) if pipelined else None
        self._ahead: Any = None
        self.wait_s = 0.0
        """Wall time spent waiting for the workers' batches [s]."""
        if self._thread is not None:
            self._ahead = self._thread.submit(next, self._source, None)

    def take(self) -> Any:
        """The next batch, ``None`` when the collector is done."""
        t = time.perf_counter()
        batch = self._ahead.result() if self._ahead is not None else next(self._source, None)
        self._ahead = None
        self.wait_s += time.perf_counter() - t
        return batch

    def ask_next(self) -> None:
        """Pipelined: hand the workers the current weights and start the next batch."""
        if self._thread is not None:
            self._collector.update_policy_weights_()
            self._ahead = self._thread.submit(next, self._source, None)

    def trained(self) -> None:
        """Not pipelined: the workers get the weights of this batch's updates."""
        if self._thread is None:
            self._collector.update_policy_weights_()

    def close(self) -> None:
        """Stop asking; a batch in flight is dropped (the collector's shutdown ends it)."""
        if self._thread is not None:
            self._thread.shutdown(wait=False, cancel_futures=True)


def log_row(csv: Any, row: dict[str, Any], prefix: str = "") -> None:
    """Log a row's finite figures (those under ``prefix``) at its frame count."""
    for key, value in row.items():
        if key != "frames" and key.startswith(prefix) and np.isfinite(value):
            csv.log_scalar(key, value, step=row["frames"])


def keep_best(
    finished: list[tuple[PendingEval, dict[str, float]]],
    best_success: float,
    policy_net: DQNPolicyNet,
    path: Path,
    *,
    config: dict[str, Any],
    meta: dict[str, Any],
    csv: Any,
) -> float:
    """Write each finished evaluation into its training row; keep the best snapshot as ``path``.

    Evaluations arrive oldest first, so "best" is the first checkpoint with the highest
    success rate, as when they ran in the trainer's process.
    """
    from defix_sumo.agents.checkpoint import save_checkpoint

    for pending, metrics in finished:
        pending.row.update({f"eval/{k}": v for k, v in metrics.items()})
        log_row(csv, pending.row, prefix="eval/")
        if metrics["success_rate"] > best_success:
            best_success = metrics["success_rate"]
            # a copy, not a new net: building one would draw initial weights from the
            # trainer's RNG, and when a result arrives would then change what it samples next
            snapshot = copy.deepcopy(policy_net)
            snapshot.load_state_dict(pending.state_dict)
            save_checkpoint(
                path,
                snapshot,
                KIND,
                snapshot.init_kwargs,
                config=config,
                metrics={**pending.row, **meta},
            )
    return best_success


def final_metrics(out_dir: Path) -> dict[str, Any]:
    """A finished run's ``metrics.json`` (what a rerun of it returns)."""
    record = read_json(out_dir / "metrics.json")
    return record if isinstance(record, dict) else {}


def progress_bar(total: int, start: int, enabled: bool) -> Any:
    """A tqdm bar over frames on stderr, or ``None``."""
    if not enabled:
        return None
    import sys

    from tqdm import tqdm

    return tqdm(total=total, initial=start, desc="train-rl", unit="frame", file=sys.stderr)


def plot_curves(history: list[dict[str, Any]], path: Path) -> None:
    """Return, success rate, ε and loss against frames (matplotlib PNG)."""
    if not history:
        return
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    f = [h["frames"] for h in history]
    fig, axes = plt.subplots(2, 2, figsize=(10, 6), sharex=True)
    panels = (
        ("train/reward_mean", "reward / frame"),
        ("eval/success_rate", "greedy success rate (held-out seeds)"),
        ("train/epsilon", "ε"),
        ("train/loss", "TD loss"),
    )
    for ax, (key, title) in zip(axes.flat, panels, strict=True):
        xs = [x for x, h in zip(f, history, strict=True) if key in h and np.isfinite(h[key])]
        ys = [h[key] for h in history if key in h and np.isfinite(h[key])]
        ax.plot(xs, ys, marker="o" if key.startswith("eval") else None)
        ax.set_title(title)
        ax.grid(alpha=0.3)
    for ax in axes[1]:
        ax.set_xlabel("frames (decisions)")
    fig.tight_layout()
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=100)
    plt.close(fig)
