"""The model factory of ``train-rl``: the Q-network on the frozen IL features and what trains it.

TorchRL's parts, as its ``sota-implementations/dqn`` scripts assemble them: a ``QValueActor`` on
the Q-head, held ε-greedy exploration (:mod:`~defix_sumo.stage2.exploration`), ``DQNLoss``
(double DQN) with its value estimator, a ``HardUpdate`` target, Adam, and the replay buffer.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from defix_sumo.agents.dqn import DQNPolicyNet, policy_from_il
from defix_sumo.stage2.rl_config import TrainRLConfig


@dataclass(slots=True)
class Learner:
    """The trained net and the TorchRL modules around it."""

    policy_net: DQNPolicyNet
    greedy: Any
    """The exploration module (``HeldEGreedyModule``): its ε is part of the run's state."""
    explore: Any
    """Q-value actor followed by exploration: what the collectors act with."""
    loss: Any
    target: Any
    optim: torch.optim.Optimizer


def make_policy_net(il_checkpoint: Path, cfg: TrainRLConfig) -> DQNPolicyNet:
    """The Q-network on the frozen IL net of ``il_checkpoint`` (its initial weights drawn now)."""
    return policy_from_il(
        il_checkpoint,
        cfg.hidden,
        cfg.dueling,
        cfg.vehicle_grid,
        cfg.grid_encoder,
        cfg.grid_channels,
    )


def frozen_il_state(policy_net: DQNPolicyNet) -> dict[str, Any]:
    """What a collector process needs to rebuild the frozen IL net (picklable)."""
    return {"kwargs": policy_net.il_kwargs, "state_dict": policy_net.features.net.state_dict()}


def action_spec_of(env_fn: Callable[[], Any]) -> Any:
    """The env's action spec, read from a probe env built and closed at once."""
    probe = env_fn()
    try:
        return probe.action_spec
    finally:
        probe.close()


def make_learner(policy_net: DQNPolicyNet, action_spec: Any, cfg: TrainRLConfig) -> Learner:
    """Actor, exploration, double-DQN loss, hard target update and Adam on ``policy_net``."""
    from tensordict.nn import TensorDictSequential
    from torchrl.modules import QValueActor
    from torchrl.objectives import DQNLoss, HardUpdate

    from defix_sumo.stage2.exploration import HeldEGreedyModule

    actor = QValueActor(policy_net.head, in_keys=["features"], spec=action_spec)
    greedy = HeldEGreedyModule(
        action_spec,
        eps_init=cfg.eps_init,
        eps_end=cfg.eps_end,
        annealing_num_steps=cfg.eps_anneal_frames,
        max_hold=cfg.explore_hold_max,
    )
    loss = DQNLoss(actor, delay_value=True, double_dqn=cfg.double_dqn, loss_function="l2")
    loss.make_value_estimator(gamma=cfg.gamma)
    target = HardUpdate(loss, value_network_update_interval=cfg.target_update_every)
    optim = torch.optim.Adam(loss.parameters(), lr=cfg.lr)
    explore = TensorDictSequential(actor, greedy)
    return Learner(policy_net, greedy, explore, loss, target, optim)


def make_replay_buffer(cfg: TrainRLConfig) -> Any:
    """The replay buffer: TorchRL's uniform one, or sampled by TD error (``prioritized_replay``).

    The prioritized one (:class:`~defix_sumo.stage2.prioritized_replay.PrioritizedReplay`, over
    the same TorchRL storage) hands each sample a ``priority_weight`` that ``DQNLoss`` applies to
    its TD loss, and takes the loss's ``td_error`` back through ``update``.
    """
    from torchrl.data import LazyTensorStorage, TensorDictReplayBuffer

    from defix_sumo.stage2.prioritized_replay import PrioritizedReplay

    buffer = TensorDictReplayBuffer(
        storage=LazyTensorStorage(cfg.buffer_size), batch_size=cfg.batch_size
    )
    if not cfg.prioritized_replay:
        return buffer
    return PrioritizedReplay(
        buffer, cfg.buffer_size, cfg.batch_size, cfg.priority_alpha, cfg.priority_beta, cfg.seed
    )
