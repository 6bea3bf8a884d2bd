"""Evaluate an agent on a route set: route × seed jobs → per-route results → summary.json.

Each finished job writes its result atomically to ``DIR/routes/ROUTE_sSEED.json`` before the next
starts, so an interrupted evaluation (Ctrl-C, ``kill -9``) keeps what it finished and a rerun with
the same arguments continues where it stopped.
"""

from __future__ import annotations

import logging
import shutil
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from defix_sumo.agents.registry import AgentSpec, build_agent, check_spec
from defix_sumo.config import ConfigError, to_dict
from defix_sumo.io_utils import atomic_write_json, read_json
from defix_sumo.metrics.aggregate import (
    count_infractions,
    infractions_per_km_by_policy,
    misplaced_driving,
    summarize,
)
from defix_sumo.metrics.brake_agreement import pooled_brake_agreement
from defix_sumo.runtime.episode import EgoStart, EpisodeConfig, run_route
from defix_sumo.runtime.eval_cache import EvalCache, RunInputs, agent_key, file_digest, job_digest
from defix_sumo.runtime.state_sampler import StateSampler
from defix_sumo.runtime.workers import run_jobs
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import Scenario, load_scenario
from defix_sumo.sim.scenario_kinds import stuck_kinds

logger = logging.getLogger(__name__)


@dataclass(frozen=True, slots=True)
class EvalJob:
    """One route × seed to drive (picklable: crosses process boundaries)."""

    net_file: str
    route_file: str
    route_set: str
    seed: int
    agent: AgentSpec
    out_dir: str
    episode: EpisodeConfig
    record: bool = True
    estimated_steps: float = 0.0
    """Expected simulation steps (:func:`estimated_steps`), to start long jobs first."""
    samples_dir: str = ""
    """When set, the drive's classifier states also go to ``samples_dir/<route>_s<seed>.npz``
    (:class:`~defix_sumo.runtime.state_sampler.StateSampler`): the loop drives a route once
    where it needs it both scored and as classifier data."""
    cache_dir: str = ""
    """When set, the finished run is also stored there under :attr:`run_inputs`' digest
    (:class:`~defix_sumo.runtime.eval_cache.EvalCache`)."""
    run_inputs: RunInputs | None = None
    route_id: str = ""
    """The scenario's id (set by :func:`plan_jobs`; names the result and log files)."""

    @property
    def files(self) -> dict[str, Path]:
        """The run's files besides its result, by :data:`~.eval_cache.ARTIFACTS` role."""
        key = job_key(self.route_id, self.seed)
        return {
            "log": Path(self.out_dir) / "logs" / f"{key}.mcap",
            "samples": Path(self.samples_dir) / f"{key}.npz",
        }


def estimated_steps(scenario: Scenario, network: NetworkMap, episode: EpisodeConfig) -> float:
    """Rough length of a route run in simulation steps, for scheduling only.

    The route at cruise speed, plus the 180 s blocked timer when the route holds a stuck
    vehicle or static obstacle (the autopilot, and an agent that learned from it, waits there
    until the timer ends the route: most of such a run's time).
    """
    from defix_sumo.metrics.leaderboard import BLOCKED_TIME_S

    length_m = sum(network.edge_length(e) for e in scenario.ego.edges)
    dt = episode.world.step_length_s
    steps = length_m / max(episode.control.cruise_speed_mps, 0.1) / dt
    if any(a.kind in stuck_kinds() for a in scenario.actors):
        steps += BLOCKED_TIME_S / dt
    return steps


def job_key(route_id: str, seed: int) -> str:
    """File stem of a job's result and log."""
    return f"{route_id}_s{seed}"


_NETWORKS: dict[str, NetworkMap] = {}


def network_for(path: str) -> NetworkMap:
    """One parsed network per process (parsing the town takes ~0.3 s)."""
    if path not in _NETWORKS:
        _NETWORKS[path] = NetworkMap(path)
    return _NETWORKS[path]


def run_eval_job(job: EvalJob) -> dict[str, Any]:
    """Drive one job and write its result file; returns the summary entry."""
    network = network_for(job.net_file)
    scenario = load_scenario(job.route_file, network)
    agent = build_agent(job.agent)
    key = job_key(scenario.route_id, job.seed)
    out = Path(job.out_dir)
    log_rel = f"logs/{key}.mcap" if job.record else ""
    # a mini-scenario starts before its failure spot (a seeded draw from its range) and ends
    # by its own rules; an ordinary route file runs as authored
    spec = mini_spec(scenario)
    start = EgoStart.for_mini(spec, job.seed)
    sampler = StateSampler() if job.samples_dir else None
    episode = job.episode
    if sampler is not None:  # the raster drawn on the sampling grid, for any agent
        episode = replace(episode, observer_raster_every_n=sampler.every_n)
    result = run_route(
        network,
        scenario,
        agent,
        job.seed,
        episode,
        start=start,
        mini=spec,
        log_path=out / log_rel if job.record else None,
        log_name=log_rel,
        route_set=job.route_set,
        observers=(sampler,) if sampler is not None else (),
    )
    if sampler is not None:
        sampler.save(Path(job.samples_dir) / f"{key}.npz", scenario.route_id, job.seed)
    entry = result.to_json()
    atomic_write_json(out / "routes" / f"{key}.json", entry)
    if job.cache_dir and job.run_inputs is not None and not entry.get("failed"):
        cache = EvalCache(Path(job.cache_dir))
        cache.store(job_digest(job.run_inputs), job.run_inputs, entry, job.files)
        if (il_run := il_stand_in(job.agent, job.run_inputs, entry)) is not None:
            cache.store(job_digest(il_run), il_run, entry, job.files)
    return entry


def il_stand_in(agent: AgentSpec, inputs: RunInputs, entry: dict[str, Any]) -> RunInputs | None:
    """The IL agent's run that a DeFIX run was, when IL decided every one of its steps.

    Until the switch first hands over, the DeFIX agent *is* its IL agent: the same net on the
    same graph (``ILAgent``), deciding from the same sensor inputs in the same simulation, and
    the classifier's votes move nothing. A DeFIX run whose ``driven_by_policy`` holds IL alone is
    therefore the IL agent's run of that route and seed, to the digit (result for result the
    same: ``tests/runtime/test_eval_cache.py``), and is kept under the IL agent's key too, so the
    IL row of Table II does not drive it again. Only runs that keep no files stand in: a DeFIX
    log records the switch's votes and names the DeFIX agent.
    """
    if agent.kind != "defix" or inputs.keeps:
        return None
    if set(entry.get("driven_by_policy") or {}) != {"il"}:
        return None
    from defix_sumo.agents.defix_agent import library_il_checkpoint

    library = dict(agent.options).get("library")
    il = agent.checkpoint or (library_il_checkpoint(str(library)) if library else None)
    if il is None:
        return None
    return replace(inputs, agent=agent_key(AgentSpec("il", str(il))))


@dataclass(slots=True)
class EvalRequest:
    """What ``evaluate`` was asked to do."""

    agent: AgentSpec
    net_file: Path
    route_set: str
    route_files: list[Path]
    out_dir: Path
    seeds: tuple[int, ...] = (0,)
    workers: int = 1
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)
    record: bool = True
    backend: str = "process"
    ray_address: str | None = None
    samples_dir: Path | None = None
    """Also keep each drive's classifier states there (:attr:`EvalJob.samples_dir`)."""
    cache_dir: Path | None = None
    """Reuse the runs stored there whose inputs are the same, and store the new ones
    (:mod:`~defix_sumo.runtime.eval_cache`); ``None`` drives every run."""


def plan_jobs(req: EvalRequest) -> tuple[list[EvalJob], list[dict[str, Any]]]:
    """Validate every scenario up front, and split jobs into to-do and already done.

    A stored run that ended in a simulation error is to do again: the error may be one that
    code since fixed (such runs are never put in the evaluation cache either).
    """
    network = network_for(str(req.net_file))
    todo: list[EvalJob] = []
    done: list[dict[str, Any]] = []
    for route_file in req.route_files:
        scenario = load_scenario(route_file, network)  # bad input stops before any simulation
        for seed in req.seeds:
            prev = read_json(req.out_dir / "routes" / f"{job_key(scenario.route_id, seed)}.json")
            if (
                isinstance(prev, dict)
                and prev.get("route_id") == scenario.route_id
                and not prev.get("failed")
            ):
                done.append(prev)
                continue
            todo.append(
                EvalJob(
                    net_file=str(req.net_file),
                    route_file=str(route_file),
                    route_set=req.route_set,
                    seed=seed,
                    agent=req.agent,
                    out_dir=str(req.out_dir),
                    episode=req.episode,
                    record=req.record,
                    estimated_steps=estimated_steps(scenario, network, req.episode),
                    samples_dir=str(req.samples_dir or ""),
                    route_id=scenario.route_id,
                )
            )
    return todo, done


def run_inputs(req: EvalRequest, job: EvalJob, agent: dict[str, Any]) -> RunInputs:
    """What decides ``job``'s run (:func:`~.eval_cache.job_digest`).

    ``agent`` is :func:`~.eval_cache.agent_key` of the request's agent, hashed once per request.
    """
    return RunInputs(
        agent=agent,
        episode=to_dict(job.episode),
        route_file_sha256=file_digest(Path(job.route_file)),
        network_sha256=file_digest(Path(job.net_file)),
        route_set=job.route_set,
        seed=job.seed,
        keeps=tuple(role for role, on in (("log", job.record), ("samples", job.samples_dir)) if on),
    )


def reuse_stored(
    req: EvalRequest, todo: list[EvalJob]
) -> tuple[list[EvalJob], list[dict[str, Any]]]:
    """Split ``todo`` into runs still to drive and results reused from ``req.cache_dir``.

    A reused run's result and files are copied to where its drive would have left them; a run
    still to drive is marked to be stored when it finishes.
    """
    if req.cache_dir is None or not todo:
        return todo, []
    cache = EvalCache(req.cache_dir)
    agent = agent_key(req.agent)
    drive: list[EvalJob] = []
    reused: list[dict[str, Any]] = []
    for job in todo:
        inputs = run_inputs(req, job, agent)
        hit = cache.lookup(job_digest(inputs))
        if hit is None:
            drive.append(replace(job, cache_dir=str(req.cache_dir), run_inputs=inputs))
            continue
        entry, files = hit
        for role, src in files.items():
            dst = job.files[role]
            dst.parent.mkdir(parents=True, exist_ok=True)
            shutil.copyfile(src, dst)
        key = job_key(job.route_id, job.seed)
        atomic_write_json(Path(job.out_dir) / "routes" / f"{key}.json", entry)
        reused.append(entry)
    return drive, reused


def check_inputs(agent: AgentSpec, route_files: Sequence[Path], net_file: Path) -> None:
    """Refuse a bad agent or scenario file before a verb writes or shows anything.

    Raises:
        AgentError, CheckpointError: :func:`~defix_sumo.agents.registry.check_spec`.
        ScenarioError: a route file that does not read, or does not fit the network.
    """
    check_spec(agent)
    network = network_for(str(net_file))
    for route_file in route_files:
        load_scenario(route_file, network)


def evaluate(
    req: EvalRequest, on_result: Callable[[int, dict[str, Any]], None] | None = None
) -> dict[str, Any]:
    """Run (or resume) an evaluation and write ``summary.json``; returns the summary.

    The agent and every scenario file are checked before anything is written.
    """
    check_spec(req.agent)
    todo, done = plan_jobs(req)  # bad input stops here, before the out directory exists
    req.out_dir.mkdir(parents=True, exist_ok=True)
    identity = {
        "agent": {"kind": req.agent.kind, "checkpoint": req.agent.checkpoint},
        "net_file": str(req.net_file),
        "episode": to_dict(req.episode),
    }
    previous = read_json(req.out_dir / "request.json")
    previous_summary = read_json(req.out_dir / "summary.json")
    if done and isinstance(previous, dict):
        changed = [k for k, v in identity.items() if previous.get(k) != v]
        if changed:
            raise ConfigError(
                f"{req.out_dir / 'request.json'}: this directory holds results of a run with a "
                f"different {', '.join(changed)}; resuming would mix them. Use another --out."
            )
    if done:
        logger.info(
            "resuming: %d of %d route runs already finished", len(done), len(done) + len(todo)
        )
        if on_result is not None:
            for entry in done:
                on_result(-1, entry)
    atomic_write_json(
        req.out_dir / "request.json",
        {
            **identity,
            "route_set": req.route_set,
            "route_files": [str(p) for p in req.route_files],
            "seeds": list(req.seeds),
        },
    )
    todo, reused = reuse_stored(req, todo)
    if reused:
        logger.info(
            "reused %d of %d route runs stored in %s",
            len(reused),
            len(reused) + len(todo),
            req.cache_dir,
        )
        if on_result is not None:
            for entry in reused:
                on_result(-1, entry)
    results = run_jobs(
        run_eval_job,
        todo,
        workers=req.workers,
        backend=req.backend,
        address=req.ray_address,
        on_result=on_result,
        cost=lambda job: job.estimated_steps,
    )
    entries = [*done, *reused, *results]
    entries.sort(key=lambda e: (str(e["route_id"]), int(e["seed"])))
    summary = build_summary(req.agent.kind, req.route_set, list(req.seeds), entries)
    summary["runs"] = _run_origins(previous_summary, len(entries), len(reused), len(results))
    atomic_write_json(req.out_dir / "summary.json", summary)
    return summary


def _run_origins(previous: Any, total: int, reused: int, driven: int) -> dict[str, int]:
    """Where a summary's runs came from.

    ``driven`` here, ``reused`` from the evaluation cache, and ``resumed``: finished by an
    interrupted call whose summary was never written. A call that resumes a finished folder
    adds to the counts its last summary recorded, so the folder keeps saying how each run was
    made.
    """
    before = previous.get("runs") if isinstance(previous, dict) else None
    if isinstance(before, dict):
        driven += int(before.get("driven", 0))
        reused += int(before.get("reused", 0))
    driven = min(driven, total)
    reused = min(reused, total - driven)
    return {"resumed": total - driven - reused, "reused": reused, "driven": driven}


def build_summary(
    agent: str, route_set: str, seeds: list[int], entries: list[dict[str, Any]]
) -> dict[str, Any]:
    """The ``summary.json`` document: per-route entries, mean and std over routes × seeds."""
    stats = summarize(entries)
    per_seed = {}
    for seed in seeds:
        rows = [e for e in entries if int(e["seed"]) == seed]
        if rows:
            per_seed[str(seed)] = summarize(rows)["mean"]
    km = sum(e["length_m"] * e["rc"] / 100.0 for e in entries) / 1000.0
    counts = count_infractions(entries)
    by_policy = infractions_per_km_by_policy(entries)
    misplaced = misplaced_driving(by_policy)
    return {
        "agent": agent,
        "route_set": route_set,
        "seeds": seeds,
        "routes": entries,
        "mean": stats["mean"],
        "std": stats["std"],
        "per_seed_mean": per_seed,
        "infractions_per_km": {
            t: (n / km if km > 0 else 0.0) for t, n in counts["by_type"].items()
        },
        "infraction_counts": counts,
        "failed_routes": [job_key(e["route_id"], e["seed"]) for e in entries if e.get("failed")],
        "brake_agreement": pooled_brake_agreement(entries),
        "by_policy": by_policy,
        **({"misplaced": misplaced} if misplaced is not None else {}),
        **mini_success(entries),
    }


def mini_success(entries: list[dict[str, Any]]) -> dict[str, Any]:
    """``{"mini_success": ...}`` when the runs were mini-scenarios, else ``{}``.

    The success rate over all episodes, and per mini-scenario (its rate and episode count):
    what "the RL policy fixes this failure" is measured by.
    """
    minis = [e for e in entries if e.get("success") is not None]
    if not minis:
        return {}
    per: dict[str, list[bool]] = {}
    for e in minis:
        per.setdefault(str(e["route_id"]), []).append(bool(e["success"]))
    return {
        "mini_success": {
            "episodes": len(minis),
            "successes": sum(bool(e["success"]) for e in minis),
            "rate": sum(bool(e["success"]) for e in minis) / len(minis),
            "per_scenario": {
                k: {"rate": sum(v) / len(v), "episodes": len(v)} for k, v in per.items()
            },
        }
    }
