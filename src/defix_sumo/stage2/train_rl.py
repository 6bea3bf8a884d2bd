"""Fix: a TorchRL DQN per failure, trained on its mini-scenario(s).

The machinery is TorchRL's, assembled as in its ``sota-implementations/dqn`` scripts: the
gymnasium env (``defix_sumo/MiniScenario-v0``) behind ``GymWrapper``, a transform computing the
frozen IL features once per step (the replay buffer stores 704 floats a frame, not rasters), a
``QValueActor`` on the Q-head, ``EGreedyModule`` exploration, a ``MultiSyncCollector`` of
``workers`` collector processes (one simulation each), a ``TensorDictReplayBuffer``,
``DQNLoss`` (double DQN) with an n-step return (``MultiStep``) and a ``HardUpdate`` target. The
loop below is the usual one: collect → extend → sample → loss → step → target update → log.

Every ``eval_every_frames`` the greedy policy is evaluated on held-out seeds of the training
scenarios, on a snapshot of the weights in a second process while collection goes on
(``stage2/background_eval.py``); the best checkpoint is kept with its metadata. ``last.pt``
(weights, optimizer, exploration, counters, evaluations still running) is written atomically
every ``checkpoint_every_s`` and whenever an evaluation is handed out or comes back, so a killed
run resumes from it (its replay buffer restarts empty: refilled within a few batches). With
``pipelined`` the collector workers gather the next batch while the trainer updates on this one
(:class:`_Batches`). One ``seed`` fixes the run: the collector workers' env RNGs, torch and
numpy (two runs of a config on one host give the same weights).
"""

from __future__ import annotations

import copy
import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import torch
from torchrl.data import Unbounded
from torchrl.envs.transforms import Transform

from defix_sumo.agents.dqn import KIND, DQNPolicyNet, FrozenFeatures, policy_from_il
from defix_sumo.config import dump_yaml, to_dict
from defix_sumo.io_utils import atomic_write_json, read_json
from defix_sumo.stage2.background_eval import CheckpointEvaluator, PendingEval

logger = logging.getLogger(__name__)

OBS_KEYS = ("raster", "target", "speed_history")


@dataclass(slots=True)
class TrainRLConfig:
    """Hyper-parameters of one DQN training run (``configs/rl.yaml``)."""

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
    policy they act on one batch behind (:class:`_Batches`); ``False``: the workers wait for the
    updates (TorchRL's plain sync loop)."""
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

    @classmethod
    def default(cls) -> TrainRLConfig:
        """``configs/rl.yaml`` as shipped."""
        from defix_sumo.config import load_yaml

        return load_yaml(cls, Path(__file__).resolve().parents[1] / "configs" / "rl.yaml")


def _env_config(cfg: TrainRLConfig, *, training: bool = False) -> Any:
    from defix_sumo.envs.driving import EnvConfig
    from defix_sumo.runtime.episode import EpisodeConfig

    episode = EpisodeConfig(camera_every_n=0)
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
        features = FrozenFeatures(net, self.cfg.vehicle_grid)
        features.use_compiled(inference_forward(net))
        env = GymWrapper(
            MiniScenarioEnv(
                [Path(p) for p in self.scenarios],
                net=self.cfg.net_file,
                config=_env_config(self.cfg, training=True),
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


def evaluate_greedy(
    policy: DQNPolicyNet,
    scenarios: Sequence[Path],
    cfg: TrainRLConfig,
    seeds: Sequence[int],
) -> dict[str, float]:
    """Greedy success rate of ``policy`` on the scenarios, one episode per seed."""
    return summarise_episodes(greedy_episodes(policy, scenarios, cfg, seeds))


def greedy_episodes(
    policy: DQNPolicyNet,
    scenarios: Sequence[Path],
    cfg: TrainRLConfig,
    seeds: Sequence[int],
) -> dict[str, list[float]]:
    """Each seed's greedy episode: ``success`` (0/1), ``return`` and ``length`` [decisions].

    Runs in the calling process (the Q-head argmax on the env's own observations), not through
    the collector: evaluation must not explore and must not touch the replay buffer. Each
    episode is fixed by its seed alone, so seeds can be split over processes. The global torch
    and numpy RNG states are restored afterwards, so whether a trainer evaluates in its own
    process or in another one does not change what it samples next.
    """
    numpy_state = np.random.get_state()
    with torch.random.fork_rng(devices=[]):
        try:
            return _greedy_episodes(policy, scenarios, cfg, seeds)
        finally:
            np.random.set_state(numpy_state)


def summarise_episodes(episodes: dict[str, list[float]]) -> dict[str, float]:
    """The evaluation's figures from its episodes (:func:`greedy_episodes`)."""
    return {
        "success_rate": float(np.mean(episodes["success"])),
        "return": float(np.mean(episodes["return"])),
        "length": float(np.mean(episodes["length"])),
        "episodes": float(len(episodes["success"])),
    }


def _greedy_episodes(
    policy: DQNPolicyNet,
    scenarios: Sequence[Path],
    cfg: TrainRLConfig,
    seeds: Sequence[int],
) -> dict[str, list[float]]:
    from defix_sumo.envs.driving import MiniScenarioEnv

    env = MiniScenarioEnv(list(scenarios), net=cfg.net_file, config=_env_config(cfg))
    episodes: dict[str, list[float]] = {"success": [], "return": [], "length": []}
    try:
        for seed in seeds:
            obs, _ = env.reset(seed=int(seed))
            total, n = 0.0, 0
            while True:
                with torch.no_grad():
                    q = policy(*(torch.from_numpy(np.asarray(obs[k]))[None] for k in OBS_KEYS))
                obs, reward, terminated, truncated, info = env.step(int(q.argmax(-1)[0]))
                total += float(reward)
                n += 1
                if terminated or truncated:
                    break
            episodes["success"].append(float(bool(info["is_success"])))
            episodes["return"].append(total)
            episodes["length"].append(float(n))
    finally:
        env.close()
    return episodes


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
    from tensordict.nn import TensorDictSequential
    from torchrl.collectors import MultiSyncCollector
    from torchrl.data.postprocs import MultiStep
    from torchrl.modules import QValueActor
    from torchrl.objectives import DQNLoss, HardUpdate
    from torchrl.record.loggers import CSVLogger
    from torchrl.weight_update import SharedMemWeightSyncScheme

    from defix_sumo.agents.checkpoint import load_checkpoint, save_checkpoint
    from defix_sumo.stage2.exploration import HeldEGreedyModule

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    torch.manual_seed(cfg.seed)
    np.random.seed(cfg.seed)
    torch.set_num_threads(cfg.torch_threads)
    scenarios = [Path(s) for s in scenarios]
    dump_yaml(cfg, out_dir / "config.yaml")

    policy_net = policy_from_il(
        il_checkpoint, cfg.hidden, cfg.dueling, cfg.vehicle_grid, cfg.grid_encoder
    )
    il_state = {
        "kwargs": policy_net.il_kwargs,
        "state_dict": policy_net.features.net.state_dict(),
    }
    env_fn = make_env(scenarios, cfg, il_state)
    probe = env_fn()
    action_spec = probe.action_spec
    probe.close()

    actor = QValueActor(policy_net.head, in_keys=["features"], spec=action_spec)
    greedy = HeldEGreedyModule(
        action_spec,
        eps_init=cfg.eps_init,
        eps_end=cfg.eps_end,
        annealing_num_steps=cfg.eps_anneal_frames,
        max_hold=cfg.explore_hold_max,
    )
    explore = TensorDictSequential(actor, greedy)
    loss = DQNLoss(actor, delay_value=True, double_dqn=cfg.double_dqn, loss_function="l2")
    loss.make_value_estimator(gamma=cfg.gamma)
    target = HardUpdate(loss, value_network_update_interval=cfg.target_update_every)
    optim = torch.optim.Adam(loss.parameters(), lr=cfg.lr)

    frames, updates, best_success, wall_before = 0, 0, -1.0, 0.0
    wait_before, update_s = 0.0, 0.0
    history: list[dict[str, Any]] = []
    pending_evals: list[PendingEval] = []
    last = out_dir / "last.pt"
    if last.is_file():
        state = load_checkpoint(last, KIND)
        policy_net.load_state_dict(state.state_dict)
        extra = state.extra
        loss.load_state_dict(extra["loss"])
        optim.load_state_dict(extra["optim"])
        greedy.eps.fill_(float(extra["eps"]))
        frames, updates = int(extra["frames"]), int(extra["updates"])
        best_success = float(extra["best_success"])
        wall_before = float(extra["wall_s"])
        wait_before = float(extra.get("collect_wait_s", 0.0))
        update_s = float(extra.get("update_s", 0.0))
        history = list(extra.get("history", []))
        pending_evals = [PendingEval(**p) for p in extra.get("pending_evals", [])]
        logger.info("resuming %s at %d frames", out_dir, frames)
    remaining = cfg.frames - frames
    if remaining <= 0:
        return _final_metrics(out_dir)

    postproc = MultiStep(gamma=cfg.gamma, n_steps=cfg.n_steps) if cfg.n_steps > 1 else None
    # no collector-side uniform warm-up: ε starts at 1 with held random actions, which is the
    # warm-up; ``init_random_frames`` only delays the first gradient step
    collector_kwargs = dict(
        frames_per_batch=cfg.frames_per_batch,
        total_frames=remaining,
        postproc=postproc,
    )
    # the envs live in collector processes even with one worker: libsumo runs one simulation
    # per process, and the greedy evaluation runs its own in this one
    # atomic weight sync: workers act on a private copy refreshed by update_policy_weights_()
    # after each batch's updates, never on weights an optimizer step is halfway through
    collector = MultiSyncCollector(
        [env_fn] * max(1, cfg.workers),
        explore,
        weight_sync_schemes={"policy": SharedMemWeightSyncScheme(atomic=True)},
        **collector_kwargs,
    )
    # one seed fixes the run: each worker's env RNG (starts, SUMO seeds), torch (exploration)
    # and numpy; then a reset, so the first episode is drawn from the seeded RNG too. A resumed
    # run reseeds with its frame count (it does not retrace the killed run's collection).
    collector.set_seed(cfg.seed + frames)
    collector.reset()
    buffer = make_replay_buffer(cfg)
    csv = CSVLogger(exp_name="dqn", log_dir=str(out_dir / "logs"))
    evaluator = CheckpointEvaluator(scenarios, cfg, background=cfg.eval_in_background)
    for pending in pending_evals:  # an interrupted run's evaluations, by the same weights
        kept = next((h for h in history if h["frames"] == pending.frames), pending.row)
        evaluator.resubmit(
            PendingEval(pending.frames, kept, pending.state_dict), policy_net.init_kwargs
        )
    t0 = time.perf_counter()
    bar = _progress(cfg.frames, frames, progress)
    next_eval = (frames // cfg.eval_every_frames + 1) * cfg.eval_every_frames
    while next_eval < cfg.eval_from_frames:
        next_eval += cfg.eval_every_frames
    train_meta = {**(meta or {}), "scenarios": [str(s) for s in scenarios]}
    batches = _Batches(collector, pipelined=cfg.pipelined)
    saved_at = time.perf_counter()
    try:
        while (batch := batches.take()) is not None:
            batch = batch.reshape(-1)
            n = batch.numel()
            frames += n
            greedy.step(n)
            buffer.extend(batch)
            # pipelined: the workers collect the next batch with the weights of the updates
            # so far (one batch behind) while this process trains on the one just taken
            batches.ask_next()
            t_update = time.perf_counter()
            losses = []
            if frames >= cfg.init_random_frames:
                for _ in range(cfg.updates_per_batch):
                    sample = buffer.sample()
                    value = loss(sample)["loss"]
                    optim.zero_grad()
                    value.backward()
                    torch.nn.utils.clip_grad_norm_(loss.parameters(), 10.0)
                    optim.step()
                    if cfg.prioritized_replay:
                        buffer.update(sample)  # the loss wrote each sample's "td_error"
                    target.step()
                    updates += 1
                    losses.append(float(value.detach()))
            update_s += time.perf_counter() - t_update
            batches.trained()
            done = batch.get(("next", "done")).squeeze(-1)
            rewards = batch.get(("next", "reward")).squeeze(-1)
            wall = wall_before + time.perf_counter() - t0
            row: dict[str, Any] = {
                "frames": frames,
                "train/reward_mean": float(rewards.mean()),
                "train/episodes_done": int(done.sum()),
                "train/epsilon": float(greedy.eps),
                "train/loss": float(np.mean(losses)) if losses else float("nan"),
                "time/wall_s": wall,
                "time/fps": frames / max(wall, 1e-9),
                "time/collect_wait_s": wait_before + batches.wait_s,
                "time/update_s": update_s,
            }
            submitted = frames >= next_eval or frames >= cfg.frames
            if submitted:
                evaluator.submit(frames, policy_net, row)
                next_eval += cfg.eval_every_frames
            _log_row(csv, row)
            history.append(row)
            finished = evaluator.finished(wait=frames >= cfg.frames)  # the last batch waits
            best_success = _keep_best(
                finished,
                best_success,
                policy_net,
                out_dir / "best.pt",
                config=to_dict(cfg),
                meta=train_meta,
                csv=csv,
            )
            # last.pt (6.5 MB) at most every checkpoint_every_s, and whenever an evaluation
            # was handed out or came back, so that best.pt and last.pt always agree
            due = time.perf_counter() - saved_at >= cfg.checkpoint_every_s
            if due or submitted or finished:
                saved_at = time.perf_counter()
                save_checkpoint(
                    last,
                    policy_net,
                    KIND,
                    policy_net.init_kwargs,
                    config=to_dict(cfg),
                    extra={
                        "loss": loss.state_dict(),
                        "optim": optim.state_dict(),
                        "eps": float(greedy.eps),
                        "frames": frames,
                        "updates": updates,
                        "best_success": best_success,
                        "wall_s": wall,
                        "collect_wait_s": wait_before + batches.wait_s,
                        "update_s": update_s,
                        "history": history,
                        "pending_evals": [
                            {"frames": p.frames, "row": p.row, "state_dict": p.state_dict}
                            for p in evaluator.pending()
                        ],
                    },
                )
            if bar is not None:
                bar.update(n)
                bar.set_postfix(eps=f"{float(greedy.eps):.2f}", best=f"{best_success:.2f}")
    finally:
        batches.close()
        collector.shutdown()
        evaluator.close()
        if bar is not None:
            bar.close()
    atomic_write_json(out_dir / "history.json", history)
    _plot_curves(history, out_dir / "learning_curve.png")
    summary = {
        **train_meta,
        "frames": frames,
        "updates": updates,
        "wall_s": wall_before + time.perf_counter() - t0,
        "collect_wait_s": wait_before + batches.wait_s,
        "update_s": update_s,
        "best_eval_success_rate": best_success,
        "il_checkpoint": str(il_checkpoint),
        "config": to_dict(cfg),
    }
    atomic_write_json(out_dir / "metrics.json", summary)
    return summary


class _Batches:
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


def _log_row(csv: Any, row: dict[str, Any], prefix: str = "") -> None:
    for key, value in row.items():
        if key != "frames" and key.startswith(prefix) and np.isfinite(value):
            csv.log_scalar(key, value, step=row["frames"])


def _keep_best(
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
        _log_row(csv, pending.row, prefix="eval/")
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


def _final_metrics(out_dir: Path) -> dict[str, Any]:
    record = read_json(out_dir / "metrics.json")
    return record if isinstance(record, dict) else {}


def _progress(total: int, start: int, enabled: bool) -> Any:
    if not enabled:
        return None
    import sys

    from tqdm import tqdm

    return tqdm(total=total, initial=start, desc="train-rl", unit="frame", file=sys.stderr)


def _plot_curves(history: list[dict[str, Any]], path: Path) -> None:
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
