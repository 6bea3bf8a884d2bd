"""The hyper-parameters of one ``train-rl`` run and the env options they imply.

Apart from the script (:mod:`defix_sumo.stage2.train_rl`) so that every part of a run (the env
factory, the model, the loop, the greedy evaluations in their worker processes) reads one config
type without importing the script that assembles them.
"""

from __future__ import annotations

from dataclasses import dataclass, field, fields, replace
from pathlib import Path
from typing import Any, ClassVar

from defix_sumo.config import AT_LEAST_0, AT_LEAST_1, POSITIVE, SHARE, Bound

OBS_KEYS = ("raster", "target", "speed_history")
"""The sensor observation's keys, in the order the frozen IL features take them."""


@dataclass(slots=True)
class TrainRLConfig:
    """Hyper-parameters of one DQN training run (``configs/rl.yaml``)."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "frames": AT_LEAST_1,
        "decision_period": AT_LEAST_1,
        "frames_per_batch": AT_LEAST_1,
        "init_random_frames": AT_LEAST_0,
        "buffer_size": AT_LEAST_1,
        "batch_size": AT_LEAST_1,
        "updates_per_batch": AT_LEAST_1,
        "lr": POSITIVE,
        "reward_scale": POSITIVE,
        "gamma": SHARE,
        "n_steps": AT_LEAST_1,
        "vehicle_grid": AT_LEAST_0,
        "grid_encoder": AT_LEAST_0,
        "hidden": AT_LEAST_1,
        "target_update_every": AT_LEAST_1,
        "eps_init": SHARE,
        "eps_end": SHARE,
        "eps_anneal_frames": AT_LEAST_1,
        "explore_hold_max": AT_LEAST_1,
        "eval_every_frames": AT_LEAST_1,
        "eval_episodes": AT_LEAST_1,
        "eval_from_frames": AT_LEAST_0,
        "eval_workers": AT_LEAST_1,
        "workers": AT_LEAST_1,
        "checkpoint_every_s": AT_LEAST_0,
        "traffic_vehicles": AT_LEAST_0,
        "traffic_pedestrians": AT_LEAST_0,
        "torch_threads": AT_LEAST_1,
        "approach_share": SHARE,
        "warm_pool": AT_LEAST_0,
        "priority_alpha": AT_LEAST_0,
        "priority_beta": SHARE,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    frames: int = 30000
    """Environment decisions to collect [count] (one frame = one held action)."""
    decision_period: int = 5
    """Simulation steps an action is held [steps] (4 Hz decisions at 20 Hz)."""
    frames_per_batch: int = 64
    """Frames a collector batch holds [count]."""
    init_random_frames: int = 1000
    """Frames collected before the first gradient step [count]."""
    buffer_size: int = 200000
    """Replay capacity [frames]: 704 float32 features + 704 of the next state ≈ 5.6 kB a frame,
    so 200k frames ≈ 1.1 GB (the raster frames would be 2 × 164 kB)."""
    batch_size: int = 64
    updates_per_batch: int = 16
    """Gradient steps per collected batch (replay ratio = updates × batch / frames = 16)."""
    lr: float = 5e-4
    reward_scale: float = 0.01
    """Factor on the reward the learner sees (TorchRL ``RewardScaling``; the policy it optimises
    is unchanged). The paper's R runs to thousands a decision (−1500 a collision, 5 × V + δ a
    held action), so unscaled Q-targets are ~10³–10⁴ and Adam's ~lr-sized steps need far more
    updates than a 10-minute budget has to reach them."""
    gamma: float = 0.99
    n_steps: int = 5
    """n-step return (the paper's 5; 1 = one-step)."""
    double_dqn: bool = True
    dueling: bool = False
    vehicle_grid: int = 0
    """> 0: the state also holds the raster's ``vehicles`` channel pooled to N×N (the documented
    alternative to the frozen features alone; ``agents/dqn.FrozenFeatures``)."""
    grid_encoder: int = 0
    """> 0: a small trainable CNN (``agents/dqn.GridEncoder``) reads that grid and hands this
    many features to the MLP (``vehicle_grid`` a multiple of 4); 0: the cells go in flat."""
    reward: dict[str, float | bool] = field(default_factory=dict)
    """Overrides of the reward's weights in training (``sim/reward.RewardWeights`` fields, e.g.
    ``{brake_hazard_min_speed_mps: 0.5}``); the greedy evaluations score success, not reward."""
    grid_channels: list[str] = field(default_factory=lambda: ["vehicles"])
    """The raster channels pooled into that grid, each its own plane (``sensors.raster_config.
    CHANNELS``): ``vehicles`` alone shows no walker and no signal; add ``pedestrians`` for
    jaywalkers and ``light_red`` for runners (docs/results.md, "What the policy sees")."""
    hidden: list[int] = field(default_factory=lambda: [128, 64])
    target_update_every: int = 500
    """Gradient steps between hard target-network copies."""
    eps_init: float = 1.0
    eps_end: float = 0.05
    eps_anneal_frames: int = 15000
    """Frames over which ε falls from ``eps_init`` to ``eps_end``."""
    explore_hold_max: int = 20
    """Longest hold of an exploratory action [decisions] (``stage2/exploration.py``: a random
    action is held 1..N decisions; 1 = plain ε-greedy, which never passed a stuck car)."""
    eval_every_frames: int = 5000
    eval_episodes: int = 20
    eval_from_frames: int = 0
    """No checkpoint evaluation before this many frames [frames] (the last frame is always
    evaluated)."""
    eval_in_background: bool = True
    """Run the checkpoint evaluations in a second process while collection goes on
    (``stage2/background_eval.py``); the same results, ~40 % less wall time on 2 cores."""
    eval_workers: int = 2
    """Processes a background checkpoint evaluation's seeds are split over (the same figures
    as one process; the last evaluation, which the trainer waits for, runs on every core)."""
    eval_seed: int = 10000
    """Evaluation episodes use seeds eval_seed, eval_seed+1, ... (never used in training)."""
    seed: int = 0
    workers: int = 1
    """Collector processes (libsumo runs one simulation per process)."""
    pipelined: bool = True
    """The workers collect the next batch while the trainer runs its updates on this one, the
    policy they act on one batch behind (:class:`~defix_sumo.stage2.rl_loop.Batches`);
    ``False``: the workers wait for the updates (TorchRL's plain sync loop)."""
    checkpoint_every_s: float = 10.0
    """Longest wall time between two writes of ``last.pt`` [s] (it is also written whenever a
    checkpoint evaluation is handed out or comes back, and at the end): a killed run loses at
    most this much collection. Every batch would be 469 writes of 6.5 MB a 30k-frame run."""
    net_file: str | None = None
    """The SUMO network the minis run on (``None`` = the bundled town)."""
    traffic_vehicles: int | None = None
    """Background vehicles [count] (``None`` = the episode default)."""
    traffic_pedestrians: int | None = None
    torch_threads: int = 1
    approach_share: float = 0.0
    """Share of training resets that start on the approach, moving (``envs.driving.EnvConfig``);
    the greedy evaluations keep the minis' own starts."""
    warm_pool: int = 0
    """> 0: each collector's resets draw their traffic seed from a pool of this many and restore
    the saved warm-up of each (``envs.driving.EnvConfig.warm_pool``); the greedy evaluations
    always warm up afresh on their own seeds. 0: a new seed, warmed up afresh, every reset."""
    prioritized_replay: bool = False
    """Sample transitions by TD error (``stage2/prioritized_replay.py``; ``DQNLoss`` weights
    each by its importance weight). The question it answers: the starts that need a
    wait for an oncoming car are ~1 in 10 of the resets, and the policies pass half of them.
    Measured over 3 seeds: more waits passed, as many plain passes lost, the same mean
    (docs/results.md); off by default."""
    priority_alpha: float = 0.6
    """How strongly the TD error shapes sampling (0 = uniform; Schaul et al.'s 0.6)."""
    priority_beta: float = 0.4
    """Importance-weight exponent (1 = full correction; Schaul et al.'s 0.4)."""

    def __post_init__(self) -> None:
        from defix_sumo.config import ConfigError, check_values
        from defix_sumo.sensors.raster_config import CHANNELS

        unknown = [c for c in self.grid_channels if c not in CHANNELS]
        if unknown or not self.grid_channels:
            raise ConfigError(
                f"grid_channels = {self.grid_channels!r}: expected one or more of {list(CHANNELS)}"
            )
        from defix_sumo.sim.reward import RewardWeights

        names = [f.name for f in fields(RewardWeights)]
        if unknown := sorted(set(self.reward) - set(names)):
            raise ConfigError(f"reward: unknown weight(s) {unknown}: expected keys of {names}")
        check_values(RewardWeights, self.reward, "reward")

    @classmethod
    def default(cls) -> TrainRLConfig:
        """``configs/rl.yaml`` as shipped."""
        from defix_sumo.config import load_yaml

        return load_yaml(cls, Path(__file__).resolve().parents[1] / "configs" / "rl.yaml")

    @classmethod
    def load(cls, path: Path | str | None) -> TrainRLConfig:
        """A ``train-rl --config`` file: ``configs/rl.yaml`` with the keys the file gives.

        A file of a few keys (``frames: 60000``) changes only those, as the loop's ``rl``
        section does; the dataclass's own defaults (no grid, one worker) are not a recipe.
        """
        from defix_sumo.config import load_yaml

        return load_yaml(cls, path, base=cls.default())


def env_config(cfg: TrainRLConfig, *, training: bool = False) -> Any:
    """The mini-scenario env's options for training (``training``) or greedy evaluation."""
    from defix_sumo.envs.driving import EnvConfig
    from defix_sumo.runtime.episode import EpisodeConfig

    episode = EpisodeConfig(camera_every_n=0)
    if cfg.reward:
        overrides: dict[str, Any] = dict(cfg.reward)  # types checked on load (__post_init__)
        episode.reward = replace(episode.reward, **overrides)
    if cfg.traffic_vehicles is not None:
        episode.traffic.vehicles = cfg.traffic_vehicles
    if cfg.traffic_pedestrians is not None:
        episode.traffic.pedestrians = cfg.traffic_pedestrians
    share = cfg.approach_share if training else 0.0
    return EnvConfig(
        decision_period=cfg.decision_period,
        episode=episode,
        approach_share=share,
        warm_pool=cfg.warm_pool if training else 0,
    )
