"""Stage 1 data: drive routes with an agent and store a sample every 10 steps (D0, DAgger parts).

Workers drive route × seed jobs and send their samples back; the main process appends each job's
samples to the dataset and marks the job done, so the dataset is written by one process only and
an interrupted collection resumes by skipping the jobs already marked done.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

import numpy as np

from defix_sumo.agents.base import Agent, Decision, PrivilegedInputs
from defix_sumo.agents.registry import AgentSpec, build_agent, check_spec
from defix_sumo.config import to_dict
from defix_sumo.metrics.brake_agreement import MOVING_SPEED_MPS
from defix_sumo.runtime.episode import EpisodeConfig, StepRecord, run_route
from defix_sumo.runtime.evaluate import network_for
from defix_sumo.runtime.workers import run_jobs
from defix_sumo.sim.reward import REWARD_TERMS
from defix_sumo.sim.scenario_file import load_scenario

logger = logging.getLogger(__name__)

SAMPLE_EVERY_N_STEPS = 10
"""A dataset sample every 10 simulation steps, as in the paper."""

COLLECT_DEGRADATION = ("clear", "jitter", "dropout", "occlusion", "noise")
"""Sensor "weather" presets cycled every 20 steps during collection (the paper's weather)."""

STANDSTILL_SPEED_MPS = 0.1
"""A frame is a *standstill* frame when every speed of its history is below this [m/s]."""
STANDSTILL_KEEP_ONE_IN = 20
"""Of the standstill frames that would be sampled, keep one in this many [count].

Why: the autopilot waits up to 180 s behind every stuck car, so without this 61 % of a D0 were
standstill frames and 99.5 % of those were "brake"; a net trained on that learns "standing still
→ keep braking" (the inertia problem of imitation learning) and DAgger made it worse: the agent
of D0+D1 never left the start. One in 20 keeps the situation in the data at a weight close to
that of any other 10-step stretch of driving. Only frames where the expert *brakes* are thinned: a
standstill frame where it drives off is the rare, informative case and is always kept."""

START_SPEED_MPS = 1.0
"""A *start* lasts from the expert releasing the brake after a stop until the ego is above this
speed [m/s]."""
START_SAMPLE_EVERY_N_STEPS = 2
"""During a start, expert collection adds a sample every this many steps [steps] (off the 10-step
grid).

Why: after a stop the autopilot drives off within a step or two, so the 10-step grid almost
never sees it: in a 20k D0 only the 101 route starts were standstill frames labelled "drive",
against 2,826 frames "stopped for a second, brake" (96 %). A net trained on that keeps braking
once stopped with nothing ahead (an early IL D2 agent stood at empty corners
until the 180 s blocked timer, 14 of 24 short runs). Sampling the drive-off densely gives the
data the "stopped, road clear → go" case beside "stopped, car ahead → wait"."""
START_WINDOW_STEPS = 20
"""At most this many steps of a start are sampled [steps] (a slow creep is not a start)."""

MOVING_BRAKE_SAMPLE_EVERY_N_STEPS = 2
"""With ``moving_brake_every_n`` on (:class:`SampleBuffer`), the suggested stride [steps].

Why: the expert brakes hard, so a stop from 7 m/s lasts 1–2 s and the 10-step grid catches 2–4
frames of it: in a 20k D0 only 458 samples (2.3 %) are "brake" while moving faster than 1 m/s,
106 of them before the ego slows at all, against 3,800 "stopped, brake" frames. Those few frames
are the ones an IL agent must get right to start braking at speed."""


@dataclass(frozen=True, slots=True)
class CollectJob:
    """One route × seed of a collection (picklable)."""

    net_file: str
    route_file: str
    route_index: int
    seed: int
    agent: AgentSpec
    episode: EpisodeConfig
    mode: str = "expert"
    """One of :data:`COLLECT_MODES`."""
    max_samples: int | None = None
    standstill_keep_one_in: int = STANDSTILL_KEEP_ONE_IN
    moving_brake_every_n: int = 0


COLLECT_MODES = ("expert", "dagger", "dagger-label")
"""How a collection drives and labels.

- ``"expert"``: the expert drives; every 10th step is a sample (D0).
- ``"dagger"`` (the paper's rounds): the IL agent drives with the expert watching; where the two
  disagree the expert acts, and that step is a sample.
- ``"dagger-label"`` (Ross et al.'s DAgger): the IL agent keeps the wheel throughout; every 10th
  step of its own drive is a sample with the *expert's* brake as the label. Why: under the paper's
  rule a disagreement where the learner brakes and the expert would drive ends at the next step
  (the expert drives off) while one where the expert waits lasts the whole wait, so the round
  records mostly "standing → keep braking" (59 % "brake" in a measured D1, against 19.5 % in D0);
  here every state the learner reaches is recorded at the rate it occurs, including the ones its
  own mistakes lead to (the standstill thinning applies as in D0).
"""


class DaggerAgent:
    """The learner drives; the expert watches, and acts where the two disagree if ``takeover``.

    As in the paper (``takeover=True``): samples are recorded where ``|π(s) − π*(s)| > 0.5`` and
    the expert's action is applied in those states. With ``takeover=False`` the learner's
    decision is always applied and the expert only labels (see :data:`COLLECT_MODES`).
    """

    needs_raster = True
    privileged = True
    """The expert needs ground truth; the learner is handed the sensor part alone."""

    def __init__(self, learner: Agent, expert: Agent, takeover: bool = True) -> None:
        self.learner = learner
        self.expert = expert
        self.takeover = takeover
        self.name = f"dagger({getattr(learner, 'name', 'il')})"
        self.raster_config = getattr(learner, "raster_config", None)
        self.disagreements = 0

    def reset(self) -> None:
        """Forget per-episode state."""
        self.learner.reset()
        self.expert.reset()

    def decide(self, inputs: PrivilegedInputs) -> Decision:
        """Return this step's decision."""
        mine = self.learner.decide(inputs.sensors)
        theirs = self.expert.decide(inputs)
        disagree = mine.brake != theirs.brake
        inputs.extras["dagger_disagree"] = disagree
        inputs.extras["expert_brake"] = theirs.brake
        if disagree:
            self.disagreements += 1
            if self.takeover:
                return Decision(theirs.brake, 0, "autopilot")
        return mine


class SampleBuffer:
    """Observer turning step records into dataset samples (modes: :data:`COLLECT_MODES`).

    ``"expert"`` mode samples every 10th step, ``"dagger-label"`` mode too, labelled with the
    expert's brake. ``"dagger"`` mode samples steps where learner and expert disagree, at most
    one every 10 steps: a disagreement tends to last (the learner wants
    to drive on behind a stuck car for the whole 180 s the expert waits), and recording all 20
    steps a second of it filled a round's budget with copies of one frame. In both modes only
    one in ``standstill_keep_one_in`` standstill frames labelled "brake" is kept (see
    :data:`STANDSTILL_KEEP_ONE_IN`); 1 keeps them all. Expert mode also samples each *start*
    (drive-off after a stop, and the route's first) every
    :data:`START_SAMPLE_EVERY_N_STEPS` steps (see there).
    """

    def __init__(
        self,
        route_index: int,
        seed: int,
        mode: str,
        max_samples: int | None,
        standstill_keep_one_in: int = STANDSTILL_KEEP_ONE_IN,
        moving_brake_every_n: int = 0,
    ) -> None:
        if mode not in COLLECT_MODES:
            raise ValueError(f"collect mode must be one of {COLLECT_MODES}, got {mode!r}")
        if standstill_keep_one_in < 1:
            raise ValueError(f"standstill_keep_one_in must be >= 1, got {standstill_keep_one_in}")
        if moving_brake_every_n < 0:
            raise ValueError(f"moving_brake_every_n must be >= 0, got {moving_brake_every_n}")
        self.moving_brake_every_n = moving_brake_every_n
        self.route_index = route_index
        self.seed = seed
        self.mode = mode
        self.max_samples = max_samples
        self.standstill_keep_one_in = standstill_keep_one_in
        self.samples: list[dict[str, Any]] = []
        self.standstill_seen = 0
        """Standstill "brake" frames that would have been sampled (kept or not) [count]."""
        self.start_samples = 0
        """Samples added off the 10-step grid during starts [count]."""
        self.moving_brake_samples = 0
        """Samples added off the 10-step grid while the expert brakes at speed [count]."""
        self._step = 0
        self._last_sample_step = -SAMPLE_EVERY_N_STEPS
        self._stopped = True
        """The ego stood still with the brake on (or has not left the route start yet)."""
        self._release_step: int | None = None
        """Step at which the expert released the brake after the stop (None: not yet)."""

    def __call__(self, rec: StepRecord) -> None:
        """Turn one step record into a sample (every 10th step, or DAgger disagreements)."""
        step = self._step
        self._step += 1
        if self.max_samples is not None and len(self.samples) >= self.max_samples:
            return
        starting = braking = False
        if self.mode == "dagger":
            if not rec.extras.get("dagger_disagree"):
                return
            if step - self._last_sample_step < SAMPLE_EVERY_N_STEPS:
                return
            brake = bool(rec.extras.get("expert_brake"))
        elif self.mode == "dagger-label":
            if step % SAMPLE_EVERY_N_STEPS != 0:
                return
            brake = bool(rec.extras.get("expert_brake"))
        else:
            brake = bool(rec.decision.brake)
            speed = float(rec.state.ego.speed)
            starting = self._track_start(step, speed, brake)
            braking = self.moving_brake_every_n > 0 and brake and speed > MOVING_SPEED_MPS
            if step % SAMPLE_EVERY_N_STEPS != 0:
                since = step - self._last_sample_step
                starting = starting and since >= START_SAMPLE_EVERY_N_STEPS
                braking = braking and since >= self.moving_brake_every_n
                if not (starting or braking):
                    return
            else:
                starting = braking = False
        raster = rec.sensors.raster
        if raster is None and (starting or braking) and rec.render_raster is not None:
            raster = rec.render_raster()
        if raster is None:
            return
        if brake and float(np.max(rec.sensors.speed_history)) < STANDSTILL_SPEED_MPS:
            self.standstill_seen += 1
            if (self.standstill_seen - 1) % self.standstill_keep_one_in != 0:
                return
        self._last_sample_step = step
        self.start_samples += int(starting)
        self.moving_brake_samples += int(braking and not starting)
        ego = rec.state.ego
        self.samples.append(
            {
                "raster": raster,
                "target": rec.sensors.target_ego.astype(np.float32),
                "speed_hist": rec.sensors.speed_history.astype(np.float32),
                "brake": np.uint8(brake),
                "reward": np.float32(rec.reward),
                "reward_terms": np.array(
                    [rec.reward_terms[k] for k in REWARD_TERMS], dtype=np.float32
                ),
                "hazard": np.uint8(bool(rec.hazard.get("brake"))),
                "stuck_hazard": np.uint8(bool(rec.hazard.get("is_stuck_vehicle_hazard"))),
                "route_idx": np.int32(self.route_index),
                "seed": np.int32(self.seed),
                "step": np.int32(rec.state.step),
                "time_s": np.float32(rec.state.time_s),
                "pose": np.array([ego.x, ego.y, ego.yaw], dtype=np.float32),
                "speed": np.float32(ego.speed),
                "policy_label": np.int16(0),
            }
        )

    def _track_start(self, step: int, speed: float, brake: bool) -> bool:
        """Follow stop → release → speed-up; True while this step is within a start."""
        if brake:
            if speed < STANDSTILL_SPEED_MPS:
                self._stopped = True
            self._release_step = None
            return False
        if not self._stopped:
            return False
        if speed >= START_SPEED_MPS:
            self._stopped = False
            self._release_step = None
            return False
        if self._release_step is None:
            self._release_step = step
        return step - self._release_step < START_WINDOW_STEPS


def run_collect_job(job: CollectJob) -> dict[str, Any]:
    """Drive one job; return its samples and result (runs in a worker)."""
    network = network_for(job.net_file)
    scenario = load_scenario(job.route_file, network)
    agent = build_agent(job.agent)
    if job.mode != "expert":
        from defix_sumo.agents.autopilot import Autopilot

        agent = DaggerAgent(agent, Autopilot(), takeover=job.mode == "dagger")
    buffer = SampleBuffer(
        job.route_index,
        job.seed,
        job.mode,
        job.max_samples,
        job.standstill_keep_one_in,
        job.moving_brake_every_n,
    )
    episode = job.episode
    if job.mode == "expert" and episode.observer_raster_every_n == 0:
        episode = replace(episode, observer_raster_every_n=SAMPLE_EVERY_N_STEPS)
    result = run_route(network, scenario, agent, job.seed, episode, observers=(buffer,))
    return {
        "key": f"{scenario.route_id}:{job.seed}",
        "samples": buffer.samples,
        "result": result.to_json(),
    }


@dataclass(slots=True)
class CollectRequest:
    """What ``collect`` (or one DAgger round) was asked to do."""

    agent: AgentSpec
    net_file: Path
    route_files: list[Path]
    data_root: Path
    part_name: str = "d0"
    seeds: tuple[int, ...] = (0,)
    workers: int = 1
    episode: EpisodeConfig = field(
        default_factory=lambda: EpisodeConfig(degradation=COLLECT_DEGRADATION)
    )
    mode: str = "expert"
    max_samples: int | None = None
    """Budget of samples for the whole part; jobs stop adding once it is reached."""
    standstill_keep_one_in: int = STANDSTILL_KEEP_ONE_IN
    """Keep one in N standstill frames (1 = all); see :data:`STANDSTILL_KEEP_ONE_IN`."""
    moving_brake_every_n: int = 0
    """While the expert brakes at speed, add a sample every N steps (0 = the 10-step grid only);
    see :data:`MOVING_BRAKE_SAMPLE_EVERY_N_STEPS`."""
    backend: str = "process"
    ray_address: str | None = None


def collect(
    req: CollectRequest, on_result: Callable[[int, dict[str, Any]], None] | None = None
) -> dict[str, Any]:
    """Collect (or resume collecting) one dataset part; returns counts."""
    from defix_sumo.data.dataset_store import DatasetWriter
    from defix_sumo.sensors.raster_config import CHANNELS, RasterConfig

    if req.mode not in COLLECT_MODES:
        raise ValueError(f"collect mode must be one of {COLLECT_MODES}, got {req.mode!r}")
    network = network_for(str(req.net_file))
    check_spec(req.agent)  # a bad agent or scenario stops before the dataset is touched
    scenarios = [load_scenario(p, network) for p in req.route_files]
    route_ids = [s.route_id for s in scenarios]
    raster_cfg = RasterConfig()
    writer = DatasetWriter(
        req.data_root,
        req.part_name,
        meta={
            "source": req.agent.kind if req.mode == "expert" else f"dagger:{req.agent.checkpoint}",
            "config": {
                "episode": to_dict(req.episode),
                "mode": req.mode,
                "seeds": list(req.seeds),
                "sample_every_n_steps": SAMPLE_EVERY_N_STEPS,
                "standstill_keep_one_in": req.standstill_keep_one_in,
                "moving_brake_every_n": req.moving_brake_every_n,
                "start_sample_every_n_steps": START_SAMPLE_EVERY_N_STEPS,
                "start_speed_mps": START_SPEED_MPS,
                "start_window_steps": START_WINDOW_STEPS,
                "job_order": "seed-major",
            },
            "routes": route_ids,
            "seeds": list(req.seeds),
            "raster_channels": list(CHANNELS),
            "reward_terms": list(REWARD_TERMS),
            "raster_shape": (len(CHANNELS), raster_cfg.size_px, raster_cfg.size_px),
        },
    )
    done = writer.completed_keys
    jobs = [
        CollectJob(
            net_file=str(req.net_file),
            route_file=str(path),
            route_index=i,
            seed=seed,
            agent=req.agent,
            episode=req.episode,
            mode=req.mode,
            standstill_keep_one_in=req.standstill_keep_one_in,
            moving_brake_every_n=req.moving_brake_every_n,
        )
        # seed-major: a sample budget that fills before the last seed still covers every route
        # (route-major filled a 20k D0 after 34 of the 48 train routes)
        for seed in req.seeds
        for i, path in enumerate(req.route_files)
        if f"{route_ids[i]}:{seed}" not in done
    ]
    if done:
        logger.info("resuming part %s: %d jobs already stored", req.part_name, len(done))
    stats: dict[str, Any] = {
        "jobs": len(jobs),
        "skipped_jobs": len(done),
        "samples_added": 0,
        "start_samples": 0,
        "moving_brake_samples": 0,
        "results": [],
    }

    waiting: dict[int, dict[str, Any]] = {}
    next_index = [0]

    def store_in_order(i: int, out: dict[str, Any]) -> None:
        # workers finish in any order; the dataset is written in job order so that
        # --workers N gives the same dataset as --workers 1
        waiting[i] = out
        while next_index[0] in waiting:
            store(next_index[0], waiting.pop(next_index[0]))
            next_index[0] += 1

    def store(i: int, out: dict[str, Any]) -> None:
        budget_left = None if req.max_samples is None else max(0, req.max_samples - writer.count)
        if budget_left == 0:
            # the part is full: this job's samples are not stored, so it is not done either
            # (a later run with a larger budget must still drive it)
            return
        samples = out["samples"] if budget_left is None else out["samples"][:budget_left]
        for sample in samples:
            writer.add(sample)
        writer.mark_done(out["key"])
        stats["samples_added"] += len(samples)
        off_grid = [s for s in samples if int(s["step"]) % SAMPLE_EVERY_N_STEPS != 0]
        # off the grid, a sample is a drive-off (brake released) or a brake at speed
        braking = sum(1 for s in off_grid if int(s["brake"]))
        stats["start_samples"] += len(off_grid) - braking
        stats["moving_brake_samples"] += braking
        stats["results"].append(out["result"])
        if on_result is not None:
            on_result(i, out)

    try:
        if req.max_samples is not None:
            # sequential budget: stop submitting once the part is full
            chunk = max(1, req.workers)
            for start in range(0, len(jobs), chunk):
                if writer.count >= req.max_samples:
                    break
                part = jobs[start : start + chunk]
                outs = run_jobs(
                    run_collect_job,
                    part,
                    workers=req.workers,
                    backend=req.backend,
                    address=req.ray_address,
                )
                for k, out in enumerate(outs):
                    store(start + k, out)
        else:
            run_jobs(
                run_collect_job,
                jobs,
                workers=req.workers,
                backend=req.backend,
                address=req.ray_address,
                on_result=store_in_order,
            )
    finally:
        writer.close()
    stats["part_count"] = writer.count
    return stats
