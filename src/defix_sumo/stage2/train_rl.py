"""Fix: a TorchRL DQN per failure, trained on its mini-scenario(s): the script that assembles it.

Read as TorchRL's ``sota-implementations/dqn`` scripts or a CleanRL file: each part lives in
its own module and :func:`train_rl` only puts them together.

* :mod:`~defix_sumo.stage2.rl_config`: the hyper-parameters (``configs/rl.yaml``);
* :mod:`~defix_sumo.stage2.rl_env`: the env factory (``defix_sumo/MiniScenario-v0`` behind
  ``GymWrapper``, the frozen IL features computed once per step, reward scaling);
* :mod:`~defix_sumo.stage2.rl_model`: the Q-network, exploration, ``DQNLoss`` (double DQN, an
  n-step return), the ``HardUpdate`` target, Adam and the replay buffer;
* :mod:`~defix_sumo.stage2.rl_loop`: the collector, the gradient steps on each batch, the
  resumable run state (``last.pt``), the best checkpoint (``best.pt``) and the curves;
* :mod:`~defix_sumo.stage2.greedy_eval` and :mod:`~defix_sumo.stage2.background_eval`: the
  greedy checkpoint evaluations on held-out seeds, in a second process while collection goes on.

One ``seed`` fixes the run: the collector workers' env RNGs, torch and numpy (two runs of a
config on one host give the same weights). A killed run resumes from ``last.pt``.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch

from defix_sumo.config import dump_yaml, to_dict
from defix_sumo.io_utils import atomic_write_json
from defix_sumo.stage2.background_eval import CheckpointEvaluator
from defix_sumo.stage2.rl_config import TrainRLConfig
from defix_sumo.stage2.rl_env import make_env
from defix_sumo.stage2.rl_loop import (
    Batches,
    EvalSchedule,
    RunState,
    final_metrics,
    keep_best,
    log_row,
    make_collector,
    plot_curves,
    progress_bar,
    train_on_batch,
)
from defix_sumo.stage2.rl_model import (
    action_spec_of,
    frozen_il_state,
    make_learner,
    make_policy_net,
    make_replay_buffer,
)

__all__ = ["TrainRLConfig", "train_rl"]


def train_rl(
    scenarios: Sequence[Path],
    il_checkpoint: Path,
    out_dir: Path,
    cfg: TrainRLConfig,
    *,
    meta: dict[str, Any] | None = None,
    progress: bool = True,
) -> dict[str, Any]:
    """Train (or resume) one DQN policy; returns the metrics of its best checkpoint."""
    from torchrl.record.loggers import CSVLogger

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    np.random.seed(cfg.seed)
    torch.set_num_threads(cfg.torch_threads)
    scenarios = [Path(s) for s in scenarios]
    dump_yaml(cfg, out_dir / "config.yaml")

    policy_net = make_policy_net(il_checkpoint, cfg)
    env_fn = make_env(scenarios, cfg, frozen_il_state(policy_net))
    learner = make_learner(policy_net, action_spec_of(env_fn), cfg)
    run = RunState.resume(out_dir / "last.pt", learner)
    if run.frames >= cfg.frames:
        return final_metrics(out_dir)
    collector = make_collector(env_fn, learner.explore, cfg, run.frames)
    buffer = make_replay_buffer(cfg)
    csv = CSVLogger(exp_name="dqn", log_dir=str(out_dir / "logs"))
    evaluator = CheckpointEvaluator(scenarios, cfg, background=cfg.eval_in_background)
    run.resubmit_pending(evaluator, policy_net)
    schedule = EvalSchedule(cfg, run.frames)
    train_meta = {**(meta or {}), "scenarios": [str(s) for s in scenarios]}
    bar = progress_bar(cfg.frames, run.frames, progress)
    batches = Batches(collector, pipelined=cfg.pipelined)
    run.start_clock()
    try:
        while (batch := batches.take()) is not None:
            row = train_on_batch(batch, learner, buffer, batches, cfg, run)
            submitted = schedule.due(run.frames)
            if submitted:
                evaluator.submit(run.frames, policy_net, row)
            log_row(csv, row)
            run.history.append(row)
            finished = evaluator.finished(wait=run.frames >= cfg.frames)  # the last one waits
            run.best_success = keep_best(
                finished,
                run.best_success,
                policy_net,
                out_dir / "best.pt",
                config=to_dict(cfg),
                meta=train_meta,
                csv=csv,
            )
            force = submitted or bool(finished)
            run.checkpoint(out_dir / "last.pt", learner, evaluator, batches, cfg, force=force)
            if bar is not None:
                bar.update(row["frames"] - bar.n)
                bar.set_postfix(eps=f"{row['train/epsilon']:.2f}", best=f"{run.best_success:.2f}")
    finally:
        batches.close()
        collector.shutdown()
        evaluator.close()
        if bar is not None:
            bar.close()
    atomic_write_json(out_dir / "history.json", run.history)
    plot_curves(run.history, out_dir / "learning_curve.png")
    summary = {
        **train_meta,
        "frames": run.frames,
        "updates": run.updates,
        "wall_s": run.wall_s(),
        "collect_wait_s": run.wait_before_s + batches.wait_s,
        "update_s": run.update_s,
        "best_eval_success_rate": run.best_success,
        "il_checkpoint": str(il_checkpoint),
        "config": to_dict(cfg),
    }
    atomic_write_json(out_dir / "metrics.json", summary)
    return summary
