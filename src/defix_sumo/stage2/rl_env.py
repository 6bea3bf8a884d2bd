"""The env factory of ``train-rl``: the mini-scenario gym env as the collectors' TorchRL env.

Each collector process builds its own env from :func:`make_env`'s picklable factory: the
``defix_sumo/MiniScenario-v0`` env behind ``GymWrapper``, a transform computing the frozen IL
features once per step (the replay buffer stores 704 floats a frame, not rasters) and TorchRL's
``RewardScaling``.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torchrl.data import Unbounded
from torchrl.envs.transforms import Transform

from defix_sumo.agents.dqn import FrozenFeatures
from defix_sumo.stage2.rl_config import OBS_KEYS, TrainRLConfig, env_config


class FrozenILFeatures(Transform):
    """raster + target + speed history → the frozen 704-d IL feature (the inputs are dropped).

    Computed once per environment step, in the collector process, so the replay buffer stores
    features rather than rasters.
    """

    def __init__(self, features: FrozenFeatures) -> None:
        super().__init__(in_keys=list(OBS_KEYS), out_keys=["features"])
        self.features = features

    def _call(self, next_tensordict):  # type: ignore[no-untyped-def]
        values = [next_tensordict.get(k) for k in OBS_KEYS]
        next_tensordict.set("features", self.features(*values))
        return next_tensordict.exclude(*OBS_KEYS)

    forward = _call

    def _reset(self, tensordict, tensordict_reset):  # type: ignore[no-untyped-def]
        return self._call(tensordict_reset)

    def transform_observation_spec(self, observation_spec):  # type: ignore[no-untyped-def]
        """The raw sensor keys give way to ``features`` (704 float32)."""
        for k in OBS_KEYS:
            del observation_spec[k]
        observation_spec["features"] = Unbounded(shape=(self.features.dim,), dtype=torch.float32)
        return observation_spec


def make_env(
    scenarios: Sequence[Path], cfg: TrainRLConfig, il_state: dict[str, Any]
) -> Callable[[], Any]:
    """A picklable factory of the transformed TorchRL env (one per collector process)."""
    return _EnvFactory([str(p) for p in scenarios], cfg, il_state)


class _EnvFactory:
    def __init__(self, scenarios: list[str], cfg: TrainRLConfig, il_state: dict[str, Any]) -> None:
        self.scenarios = scenarios
        self.cfg = cfg
        self.il_state = il_state

    def __call__(self) -> Any:
        from torchrl.envs import Compose, GymWrapper, RewardScaling, TransformedEnv

        from defix_sumo.agents.il_net import BrakeNet
        from defix_sumo.envs.driving import MiniScenarioEnv

        torch.set_num_threads(self.cfg.torch_threads)
        # the collector probes the exploring policy once when it is built, before its seeds
        # are set, and that call can start an exploratory hold that outlives the seeding
        torch.manual_seed(self.cfg.seed)
        np.random.seed(self.cfg.seed)
        net = BrakeNet(**self.il_state["kwargs"])
        net.load_state_dict(self.il_state["state_dict"])
        features = FrozenFeatures(net, self.cfg.vehicle_grid, self.cfg.grid_channels)
        features.use_compiled(inference_forward(net))
        env = GymWrapper(
            MiniScenarioEnv(
                [Path(p) for p in self.scenarios],
                net=self.cfg.net_file,
                config=env_config(self.cfg, training=True),
            )
        )
        return TransformedEnv(
            env,
            Compose(
                FrozenILFeatures(features),
                RewardScaling(loc=0.0, scale=self.cfg.reward_scale),
            ),
        )


def inference_forward(net: Any) -> Any:
    """The frozen IL net on the IL agent's fastest runtime (``agents/il_runtime.py``).

    ONNX Runtime at batch 1: ~0.7 ms a forward against ~2.4 ms eager, the same features to
    1e-5 (tested); the collectors and the checkpoint evaluations step their envs one frame at
    a time, so this forward is paid on every decision.
    """
    from defix_sumo.agents.il_runtime import compile_forward

    return compile_forward(
        net.for_inference(),
        (net.in_channels, *net.image_size),
        torch.device("cpu"),
        with_features=True,
    )
