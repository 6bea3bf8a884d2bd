"""The RL policies of DeFIX: a Q-head on the frozen features of the IL brake net.

As in the paper, an RL agent's state is the output of the IL agent's frozen backbone (here the
704-d fused feature of :class:`~defix_sumo.agents.il_net.BrakeNet`: raster 512 + target 64 +
speed history 128) and only fully connected layers learn. :class:`DQNPolicyNet` keeps both in one
module, so a policy checkpoint is self-contained (the frozen net travels with its head, a few
MB): :class:`RLAgent` needs nothing but that file.

Actions are the paper's high-level commands (``envs/driving.py``: brake, lane left, keep lane,
lane right), held for ``decision_period`` simulation steps.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torch import nn

from defix_sumo.agents.base import Decision, SensorObservation
from defix_sumo.agents.checkpoint import register_model
from defix_sumo.agents.file_cache import FileVersionCache
from defix_sumo.agents.il_net import BrakeNet

KIND = "dqn_policy"
"""Checkpoint kind of :class:`DQNPolicyNet`."""
N_ACTIONS = 4
FEATURES = 704
"""Width of the frozen IL feature (512 + 64 + 128)."""
GRID_CHANNELS = ("vehicles",)
"""The raster channels a policy's grid pools by default: the trainable part of its view."""


class GridEncoder(nn.Module):
    """A small trainable CNN over the pooled ``vehicles`` plane (the state's grid part).

    The frozen brake features were trained to brake, not to find a gap in oncoming traffic;
    fed to an MLP as a flat vector the pooled plane loses its 2-D layout. Two stride-2
    convolutions keep it (a car in the opposite lane 30 m ahead is a blob in one column), and
    they learn with the Q-head: the one trainable encoder of a policy.

    Args:
        grid: side of the pooled plane [cells]; a multiple of 4.
        out_features: width of the code handed to the MLP.
        planes: pooled raster channels stacked in the grid (``grid_channels``).
    """

    def __init__(self, grid: int, out_features: int = 64, planes: int = 1) -> None:
        super().__init__()
        if grid < 4 or grid % 4:
            raise ValueError(f"the grid encoder needs vehicle_grid a multiple of 4, got {grid}")
        self.grid = int(grid)
        self.planes = int(planes)
        self.net = nn.Sequential(
            nn.Conv2d(self.planes, 16, 3, stride=2, padding=1),
            nn.ReLU(),
            nn.Conv2d(16, 32, 3, stride=2, padding=1),
            nn.ReLU(),
            nn.Flatten(),
            nn.Linear(32 * (grid // 4) ** 2, int(out_features)),
            nn.ReLU(),
        )

    def forward(self, cells: torch.Tensor) -> torch.Tensor:
        """``[B, planes·grid²]`` pooled cells → ``[B, out_features]``.

        The one-channel planes are handed over with channels-last strides (the same memory:
        one channel): oneDNN then takes its fast kernel for the first convolution, 0.26 against
        1.6 ms a forward at batch 64 on this project's CPUs (the trainer runs this encoder three
        times an update). Outputs and gradients are the same to float rounding (tested; a
        training's first TD losses agree to 8 digits, then drift like any change of float order).
        """
        planes = cells.reshape(-1, self.planes, self.grid, self.grid)
        return self.net(planes.contiguous(memory_format=torch.channels_last))


class QHead(nn.Module):
    """Q-values from features: an MLP, or a dueling head (value + advantage streams).

    Args:
        in_features: feature width (704, plus ``vehicle_grid²`` pooled cells).
        hidden: widths of the hidden layers (the paper's 64-64).
        n_actions: number of discrete actions.
        dueling: split the last layer into V(s) and A(s, a) − mean A (Wang et al. 2016).
        grid_encoder: > 0: the cells after the first 704 features go through a
            :class:`GridEncoder` with this output width before the MLP (0: straight in).
        grid_planes: how many pooled channels those cells hold (``grid_channels``).
    """

    def __init__(
        self,
        in_features: int = FEATURES,
        hidden: Sequence[int] = (128, 64),
        n_actions: int = N_ACTIONS,
        dueling: bool = False,
        grid_encoder: int = 0,
        grid_planes: int = 1,
    ) -> None:
        super().__init__()
        layers: list[nn.Module] = []
        width = in_features
        self.encoder: GridEncoder | None = None
        if grid_encoder:
            grid = round(math.sqrt((in_features - FEATURES) / grid_planes))
            if grid_planes * grid * grid != in_features - FEATURES:
                raise ValueError(
                    f"grid_encoder needs {FEATURES} features + {grid_planes} square grid(s), "
                    f"got {in_features}"
                )
            self.encoder = GridEncoder(grid, grid_encoder, grid_planes)
            width = FEATURES + int(grid_encoder)
        for h in hidden:
            layers += [nn.Linear(width, int(h)), nn.ReLU()]
            width = int(h)
        self.body = nn.Sequential(*layers)
        self.dueling = bool(dueling)
        if self.dueling:
            self.value = nn.Linear(width, 1)
            self.advantage = nn.Linear(width, n_actions)
        else:
            self.out = nn.Linear(width, n_actions)

    def forward(self, features: torch.Tensor) -> torch.Tensor:
        """Q-values ``[..., n_actions]``."""
        if self.encoder is not None:
            lead = features.shape[:-1]
            flat = features.reshape(-1, features.shape[-1])
            code = self.encoder(flat[:, FEATURES:])
            features = torch.cat([flat[:, :FEATURES], code], dim=1).reshape(*lead, -1)
        h = self.body(features)
        if self.dueling:
            adv = self.advantage(h)
            return self.value(h) + adv - adv.mean(dim=-1, keepdim=True)
        return self.out(h)


class FrozenFeatures(nn.Module):
    """The IL brake net's fused feature, frozen (no gradients, inference mode, BN folded).

    ``vehicle_grid`` > 0 appends the raster's ``vehicles`` channel average-pooled to
    ``grid × grid`` cells (values 0–1): the documented alternative state for when the brake
    features do not show what a pass needs. The IL expert ignores oncoming traffic, and a linear
    probe finds a car in the left lane from the frozen features at 0.81 balanced accuracy, from
    the pooled channel at 0.91 (16×16) – 0.98 (32×32) (``benchmarks/probe_features.py``).
    """

    def __init__(
        self,
        net: BrakeNet,
        vehicle_grid: int = 0,
        grid_channels: Sequence[str] = GRID_CHANNELS,
    ) -> None:
        super().__init__()
        self.net = net.eval()
        for p in self.net.parameters():
            p.requires_grad_(False)
        if vehicle_grid < 0:
            raise ValueError(f"vehicle_grid must be >= 0, got {vehicle_grid}")
        self.vehicle_grid = int(vehicle_grid)
        from defix_sumo.sensors.raster_config import CHANNELS, channel_index

        unknown = [c for c in grid_channels if c not in CHANNELS]
        if unknown or not grid_channels:
            raise ValueError(f"grid_channels must name raster channels {CHANNELS}, got {unknown}")
        self.grid_channels = tuple(str(c) for c in grid_channels)
        self._grid_index = [channel_index(c) for c in self.grid_channels]
        self._compiled: Any = None

    def use_compiled(self, forward: Any) -> None:
        """Compute the features with ``forward``: this net compiled with features.

        A forward of the IL agent's runtimes (``agents/il_runtime.py``): ONNX Runtime takes
        ~0.7 ms a batch-1 forward against ~2.4 ms eager, the same features to 1e-5 (tested).
        The RL agent decides on it (:class:`RLAgent`), and ``train-rl``'s collector workers and
        checkpoint evaluations compute their states with it (``stage2/train_rl.py``).
        """
        self._compiled = forward

    @property
    def dim(self) -> int:
        """Width of the feature vector."""
        return FEATURES + len(self.grid_channels) * self.vehicle_grid**2

    @torch.no_grad()
    def forward(
        self, raster: torch.Tensor, target: torch.Tensor, speed_history: torch.Tensor
    ) -> torch.Tensor:
        """Features ``[..., 704]`` for any leading batch shape."""
        lead = raster.shape[:-3]
        flat = raster.reshape(-1, *raster.shape[-3:])
        targets = target.reshape(-1, target.shape[-1])
        speeds = speed_history.reshape(-1, speed_history.shape[-1])
        if self._compiled is not None and flat.device.type == "cpu":
            _, out = self._compiled.logits_and_features(
                np.ascontiguousarray(flat.numpy(), dtype=np.uint8),
                np.ascontiguousarray(targets.numpy(), dtype=np.float32),
                np.ascontiguousarray(speeds.numpy(), dtype=np.float32),
            )
            feats = torch.from_numpy(out)
        else:
            feats = self.net.features(flat, targets, speeds)
        feats = self.with_grid(feats, flat)
        return feats.reshape(*lead, feats.shape[-1])

    @torch.no_grad()
    def with_grid(self, net_features: torch.Tensor, raster: torch.Tensor) -> torch.Tensor:
        """The policy's state from the IL net's features and the rasters.

        ``net_features`` ``[B, 704]``, ``raster`` ``[B, C, H, W]``: the pooled cells of each
        ``grid_channels`` plane are appended (plane after plane) when ``vehicle_grid`` > 0.
        """
        if not self.vehicle_grid:
            return net_features
        planes = raster[:, self._grid_index].float()
        if raster.dtype == torch.uint8:
            planes = planes / 255.0
        pooled = nn.functional.adaptive_avg_pool2d(planes, self.vehicle_grid).flatten(1)
        return torch.cat([net_features, pooled], dim=1)


@register_model(KIND)
class DQNPolicyNet(nn.Module):
    """Frozen IL features + a trainable Q-head: what a policy checkpoint holds.

    Args:
        il_kwargs: the IL net's constructor kwargs (from its checkpoint).
        hidden: Q-head hidden widths.
        dueling: dueling Q-head.
        n_actions: number of actions.
        vehicle_grid: also feed pooled raster channels (:class:`FrozenFeatures`).
        grid_encoder: read that grid with a trainable :class:`GridEncoder` of this width.
        grid_channels: the raster channels pooled into the grid (default: ``vehicles``).
    """

    def __init__(
        self,
        il_kwargs: dict,
        hidden: Sequence[int] = (128, 64),
        dueling: bool = False,
        n_actions: int = N_ACTIONS,
        vehicle_grid: int = 0,
        grid_encoder: int = 0,
        grid_channels: Sequence[str] = GRID_CHANNELS,
    ) -> None:
        super().__init__()
        if grid_encoder and not vehicle_grid:
            raise ValueError("grid_encoder needs vehicle_grid > 0 (a grid to encode)")
        self.il_kwargs = dict(il_kwargs)
        self.features = FrozenFeatures(BrakeNet(**self.il_kwargs), vehicle_grid, grid_channels)
        planes = len(self.features.grid_channels)
        self.head = QHead(self.features.dim, hidden, n_actions, dueling, grid_encoder, planes)
        self.init_kwargs = {
            "il_kwargs": self.il_kwargs,
            "hidden": [int(h) for h in hidden],
            "dueling": bool(dueling),
            "n_actions": int(n_actions),
            "vehicle_grid": int(vehicle_grid),
            "grid_encoder": int(grid_encoder),
            "grid_channels": list(self.features.grid_channels),
        }

    def forward(
        self, raster: torch.Tensor, target: torch.Tensor, speed_history: torch.Tensor
    ) -> torch.Tensor:
        """Q-values from the sensor observation."""
        return self.head(self.features(raster, target, speed_history))


def policy_from_il(
    il_checkpoint: str | os.PathLike[str],
    hidden: Sequence[int],
    dueling: bool,
    vehicle_grid: int = 0,
    grid_encoder: int = 0,
    grid_channels: Sequence[str] = GRID_CHANNELS,
) -> DQNPolicyNet:
    """A fresh policy net whose frozen features are the given IL checkpoint's."""
    from defix_sumo.agents.checkpoint import load_model
    from defix_sumo.agents.il_net import KIND as IL_KIND

    il, _ = load_model(il_checkpoint, IL_KIND)
    assert isinstance(il, BrakeNet)
    policy = DQNPolicyNet(
        il.init_kwargs,
        hidden=hidden,
        dueling=dueling,
        vehicle_grid=vehicle_grid,
        grid_encoder=grid_encoder,
        grid_channels=grid_channels,
    )
    policy.features.net.load_state_dict(il.state_dict())
    policy.features.net.eval()
    return policy


_POLICIES: FileVersionCache[tuple[DQNPolicyNet, Any]] = FileVersionCache(16)
"""Policy nets a process has loaded (:func:`_loaded_policy`)."""


def _loaded_policy(checkpoint_path: str | os.PathLike[str]) -> tuple[DQNPolicyNet, Any]:
    """A ``dqn_policy`` checkpoint's net in eval mode, loaded once per process and file version.

    ``evaluate`` builds a fresh DeFIX agent, and so every library policy, for each route it
    drives (~0.08 s a policy). The agents share the net: its decisions read it, nothing trains
    it here (the compiled IL features it is given are the same for every agent of the file).
    """
    from defix_sumo.agents.checkpoint import load_model

    def load() -> tuple[DQNPolicyNet, Any]:
        model, ckpt = load_model(checkpoint_path, KIND)
        assert isinstance(model, DQNPolicyNet)
        return model.eval(), ckpt

    return _POLICIES.get(checkpoint_path, load)


class RLAgent:
    """A trained DQN policy driving from sensors alone; each action held ``decision_period`` steps.

    Args:
        checkpoint_path: a ``dqn_policy`` checkpoint (``train-rl``'s ``best.pt``).
        name: the policy's name (``/policy`` channel: ``rl:NAME``).
        decision_period: simulation steps an action is held (default: the checkpoint's).
        kind: the scenario kind it was trained for (its library entry's), when known: the
            episode then measures where it drives without one (``policy_kinds``).
    """

    needs_raster = True
    privileged = False

    def __init__(
        self,
        checkpoint_path: str | os.PathLike[str],
        name: str = "rl",
        decision_period: int | None = None,
        kind: str | None = None,
    ) -> None:
        from defix_sumo.agents.base import ACTION_DECISIONS

        self.model, self.checkpoint = _loaded_policy(checkpoint_path)
        ckpt = self.checkpoint
        self.policy_name = name
        self.name = f"rl:{name}"
        self.kind = kind
        self.policy_kinds = {self.name: kind} if kind else {}
        """``Decision.policy`` label → scenario kind (read by the episode)."""
        period = decision_period or int(ckpt.config.get("decision_period", 5))
        if period < 1:
            raise ValueError(f"decision_period must be >= 1, got {period}")
        self.decision_period = period
        self._decisions = [
            Decision(d.brake, d.lane_shift, policy=self.name) for d in ACTION_DECISIONS
        ]
        self.path = Path(checkpoint_path)
        self._fingerprint: str | None = None
        from defix_sumo.agents.il_runtime import cached_forward

        net = self.model.features.net
        forward = cached_forward(
            self.path,
            net.for_inference,
            (net.in_channels, *net.image_size),
            torch.device("cpu"),
            with_features=True,
        )
        self.model.features.use_compiled(forward)
        self.runtime = forward.runtime
        """Where the frozen features run (``onnx``, ``torchscript`` or ``eager``; see
        ``agents/il_runtime.py``): the IL agent's runtimes, same features to 1e-5."""
        self.reset()

    def reset(self) -> None:
        """Start a new episode: the next step decides afresh."""
        self._held = 0
        self._action = 2  # keep lane until the first decision

    @property
    def deciding(self) -> bool:
        """Whether the next :meth:`decide` chooses a new action (it holds one otherwise)."""
        return self._held == 0

    def wants_raster(self) -> bool:
        """Whether the next :meth:`decide` reads the raster: only when it decides.

        ``runtime.episode.run_route`` draws the raster for those steps only.
        """
        return self.deciding

    @property
    def last_action(self) -> int:
        """The action being held (``agents.base.ACTION_NAMES`` index; 2 = keep lane)."""
        return self._action

    def q_values(self, obs: SensorObservation) -> np.ndarray:
        """Q-values of one observation, float32 ``[4]``."""
        if obs.raster is None:
            raise ValueError("RLAgent needs a bird's-eye raster (observation.raster is None)")
        net = self.model.features.net
        raster = np.ascontiguousarray(obs.raster, dtype=np.uint8)
        speeds = np.ascontiguousarray(obs.speed_history, dtype=np.float32)
        if raster.shape != (net.in_channels, *net.image_size) or speeds.shape != (net.speed_len,):
            raise ValueError(
                f"observation raster {raster.shape} / speed history {speeds.shape} do not fit "
                f"the policy's features: ({net.in_channels}, {net.image_size[0]}, "
                f"{net.image_size[1]}) / ({net.speed_len},)"
            )
        target = np.ascontiguousarray(obs.target_ego, dtype=np.float32).reshape(1, 2)
        with torch.no_grad():
            q = self.model(
                torch.from_numpy(raster)[None],
                torch.from_numpy(target),
                torch.from_numpy(speeds)[None],
            )
        return q[0].numpy()

    def q_values_from_features(self, obs: SensorObservation, il_features: np.ndarray) -> np.ndarray:
        """Q-values from the IL net's features of ``obs``, computed elsewhere.

        The DeFIX agent's one forward a step; valid only where :meth:`reads_features_of` holds.
        """
        if obs.raster is None:
            raise ValueError("RLAgent needs a bird's-eye raster (observation.raster is None)")
        with torch.no_grad():
            state = self.model.features.with_grid(
                torch.from_numpy(np.asarray(il_features, np.float32).reshape(1, -1)),
                torch.from_numpy(np.ascontiguousarray(obs.raster, dtype=np.uint8))[None],
            )
            return self.model.head(state)[0].numpy()

    def reads_features_of(self, il_fingerprint: str) -> bool:
        """Whether this policy's frozen features are the IL net of that weights fingerprint."""
        from defix_sumo.agents.checkpoint import weights_fingerprint

        if self._fingerprint is None:
            self._fingerprint = weights_fingerprint(self.model.features.net)
        return self._fingerprint == il_fingerprint

    def decide(self, inputs: SensorObservation, il_features: np.ndarray | None = None) -> Decision:
        """The greedy action, re-decided every ``decision_period`` steps.

        ``il_features``: the IL net's features of ``inputs``, when the caller has them and this
        policy reads that very net (:meth:`reads_features_of`): its own forward is skipped.
        """
        if self._held == 0:
            q = (
                self.q_values(inputs)
                if il_features is None
                else self.q_values_from_features(inputs, il_features)
            )
            self._action = int(np.argmax(q))
        self._held = (self._held + 1) % self.decision_period
        return self._decisions[self._action]
