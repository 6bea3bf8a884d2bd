"""Data for the policy classifier: states of an agent's drives, labelled IL or a library policy.

An agent (the IL agent, the one DeFIX fixes) drives route × seed jobs; every ``every_n`` steps
the sensor observation is kept with what the labels need (the reward, and from ground truth the
scenario actor the ego faces and its kind: a stuck vehicle or obstacle or braking car ahead, a
jaywalker on its path, a red-light runner or turning car crossing it;
``state_sampler.scenario_hazard``). Ground truth is used for labels only; the classifier sees the
sensors.

Three label rules (:func:`label_states`):

* ``"paper"`` — the paper's Eq. (policy_classes): a state whose reward is positive is IL;
  otherwise the class of the library policy for the scenario kind of the actor the ego faces
  (IL when no policy covers it).
* ``"window"`` — a mined failure's window: from the ego's first stop behind a stuck
  actor of kind K for as long as that actor stays the hazard, the class of K's policy. Why: on
  our reward a state behind a stuck car earns δ ≥ 0 and ξ·V = 0, so the paper's rule calls it a
  failure only once the 60-s standstill term fires (``labels_report`` gives the numbers).
* ``"hazard"`` (default) — every state where a scenario actor of kind K is the one the ego faces
  (within the label range, which grows with speed), moving or not: the policy takes over while
  the IL agent is still approaching a stuck car, not after it has driven into it (docs/defix.md
  measures both), and while a runner or a jaywalker is on or crossing its path.

One job's samples go to one compressed ``.npz`` (rasters are sparse 0/255 planes: ~100× smaller
than raw), written atomically, so an interrupted collection resumes by skipping finished jobs.
"""

from __future__ import annotations

import logging
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from defix_sumo.agents.registry import AgentSpec, build_agent
from defix_sumo.config import ConfigError
from defix_sumo.errors import RunDirError
from defix_sumo.metrics.leaderboard import BLOCKED_SPEED_MPS as STANDSTILL_MPS
from defix_sumo.runtime.episode import EgoStart, EpisodeConfig, run_route
from defix_sumo.runtime.evaluate import job_key, network_for
from defix_sumo.runtime.state_sampler import (  # noqa: F401 - re-exported: the label facts
    LABEL_HAZARD_RULES,
    LABEL_VEHICLE_RANGE_M,
    STANDSTILL_KEEP_ONE_IN,
    StateSampler,
)
from defix_sumo.runtime.workers import run_jobs
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS

if TYPE_CHECKING:
    from defix_sumo.agents.policy_library import PolicyEntry

logger = logging.getLogger(__name__)

LABEL_RULES = ("window", "hazard", "paper")

LABELLED_KINDS = frozenset(SCENARIO_KINDS)
"""Scenario kinds whose states the label rules can name: every kind, since the sampler records
the scenario actor the ego faces whichever rule finds it (``state_sampler.scenario_hazard``: the
car ahead, the walker on the ego's path, the car crossing it). Failures with no scenario actor
(the ego's own red-light runs, collisions with background traffic) have none to key on; the loop
does not fix them (``loop.FIXABLE_KINDS``)."""


@dataclass(frozen=True, slots=True)
class ClassifierDataJob:
    """One route × seed to drive and sample (picklable)."""

    net_file: str
    route_file: str
    seed: int
    agent: AgentSpec
    episode: EpisodeConfig
    out_file: str
    every_n: int = 10


def label_states(
    samples: Mapping[str, np.ndarray], class_of_kind: Mapping[str, int], rule: str = "hazard"
) -> np.ndarray:
    """Class of every sample of one drive (0 = IL), in sample order; see the module docs.

    Args:
        samples: one job's arrays (:meth:`StateSampler.arrays`), in time order.
        class_of_kind: scenario kind → class index of the library policy trained for it.
        rule: ``"window"`` or ``"paper"``.
    """
    if rule not in LABEL_RULES:
        raise ConfigError(f"label rule {rule!r}: expected one of {LABEL_RULES}")
    roles = samples["hazard_role"]
    n = len(roles)
    labels = np.zeros(n, dtype=np.int64)
    if rule == "hazard":
        for i in range(n):
            if str(roles[i]):
                labels[i] = class_of_kind.get(str(roles[i]), 0)
        return labels
    if rule == "paper":
        for i in range(n):
            if float(samples["reward"][i]) <= 0.0:
                labels[i] = class_of_kind.get(str(roles[i]), 0)
        return labels
    actors = samples["hazard_actor"]
    speeds = samples["speed"]
    window_actor = ""
    for i in range(n):
        actor = str(actors[i])
        if not actor:
            window_actor = ""
            continue
        if actor != window_actor and float(speeds[i]) < STANDSTILL_MPS:
            window_actor = actor  # the first stop behind it opens the window
        if actor == window_actor:
            labels[i] = class_of_kind.get(str(roles[i]), 0)
    return labels


def run_classifier_data_job(job: ClassifierDataJob) -> dict[str, Any]:
    """Drive one job, write its samples to ``job.out_file``; return a short summary."""
    network = network_for(job.net_file)
    scenario = load_scenario(job.route_file, network)
    sampler = StateSampler(job.every_n)
    # the raster is drawn on the sampling grid even for an agent that needs none (autopilot)
    episode = replace(job.episode, observer_raster_every_n=job.every_n)
    # a mini-scenario plays as one (its seeded start, limit and end rules), as in evaluate:
    # the states around a failure without the whole route before and after it
    spec = mini_spec(scenario)
    start = EgoStart.for_mini(spec, job.seed)
    result = run_route(
        network,
        scenario,
        build_agent(job.agent),
        job.seed,
        episode,
        observers=(sampler,),
        start=start,
        mini=spec,
    )
    n = sampler.save(Path(job.out_file), scenario.route_id, job.seed)
    return {
        "route_id": scenario.route_id,
        "seed": job.seed,
        "samples": n,
        "ds": result.ds,
    }


def collect_classifier_data(
    route_files: Sequence[Path],
    seeds: Sequence[int],
    agent: AgentSpec,
    out_dir: Path,
    *,
    net_file: Path,
    episode: EpisodeConfig | None = None,
    workers: int = 1,
    every_n: int = 10,
    on_result: Callable[[int, dict[str, Any]], None] | None = None,
    backend: str = "process",
    address: str | None = None,
) -> list[Path]:
    """Drive every route × seed not yet in ``out_dir``; return all of its ``.npz`` files.

    ``backend``/``address``: where the drives run (``runtime.workers.run_jobs``).
    """
    out_dir.mkdir(parents=True, exist_ok=True)
    episode = episode or EpisodeConfig(camera_every_n=0)
    network = network_for(str(net_file))
    jobs, files = [], []
    for route_file in route_files:
        scenario = load_scenario(route_file, network)  # bad input stops before any simulation
        for seed in seeds:
            out = out_dir / f"{job_key(scenario.route_id, seed)}.npz"
            files.append(out)
            if not out.is_file():
                jobs.append(
                    ClassifierDataJob(
                        str(net_file), str(route_file), seed, agent, episode, str(out), every_n
                    )
                )
    if len(jobs) < len(files):
        logger.info("resuming: %d of %d drives already sampled", len(files) - len(jobs), len(files))
    run_jobs(
        run_classifier_data_job,
        jobs,
        workers=workers,
        backend=backend,
        address=address,
        on_result=on_result,
    )
    return files


MINI_EVERY_N = 2
"""Sampling period in mini-scenario drives [steps]: a mini is a 250-step window on a failure, so
it is sampled densely (whole routes: every 10th step)."""


def library_minis(library: Path) -> list[Path]:
    """The training mini-scenarios of every policy in ``library`` (each file once, in order).

    The IL agent's drives through them are the classifier's main source of states of each
    policy's failure: a route set holds a handful of stuck cars, the minis of one kind dozens.
    A relative path is taken from the working directory, else from the library's folder.
    """
    from defix_sumo.agents.policy_library import PolicyLibrary

    seen: dict[str, Path] = {}
    for entry in PolicyLibrary(library).entries():
        for path in _entry_minis(library, entry):
            seen.setdefault(str(path.resolve()), path)
    return list(seen.values())


def _entry_minis(library: Path, entry: PolicyEntry) -> list[Path]:
    """One library policy's training minis, resolved as :func:`library_minis` does."""
    paths = []
    for s in entry.scenarios:
        path = Path(s)
        if not path.is_absolute() and not path.is_file():
            path = Path(library) / s  # a shipped library names its minis from its folder
        if not path.is_file():
            raise RunDirError(
                f"{library / 'manifest.json'}: policy {entry.name!r} lists the "
                f"mini-scenario {s}, which does not exist"
            )
        paths.append(path)
    return paths


def policy_drive_count(library: Path) -> int:
    """How many minis :func:`collect_policy_mini_data` drives per seed (progress bars)."""
    from defix_sumo.agents.policy_library import PolicyLibrary

    return sum(len(e.scenarios) for e in PolicyLibrary(library).entries())


def collect_policy_mini_data(
    library: Path,
    seeds: Sequence[int],
    out_dir: Path,
    *,
    net_file: Path,
    episode: EpisodeConfig | None = None,
    workers: int = 1,
    on_result: Callable[[int, dict[str, Any]], None] | None = None,
    backend: str = "process",
    address: str | None = None,
) -> list[Path]:
    """Every library policy driving its own training minis, sampled as the IL drives are.

    The paper collects the classifier's data "while evaluating the policies". The IL agent's
    drives alone miss the states a policy itself brings about: the IL agent drives into most
    stuck cars, a policy stops a few metres behind one and waits for a gap. A classifier that
    never saw that view behind a car can name the wrong policy there, and keep naming it
    (docs/defix.md, "Data"). Labels are the same rule as every drive's (the hazard ahead,
    from ground truth).
    """
    from defix_sumo.agents.policy_library import PolicyLibrary

    files: list[Path] = []
    for entry in PolicyLibrary(library).entries():
        agent = AgentSpec("rl", None, (("library", str(library)), ("policy", entry.name)))
        files += collect_classifier_data(
            _entry_minis(library, entry),
            seeds,
            agent,
            out_dir / entry.name,
            net_file=net_file,
            episode=episode,
            workers=workers,
            every_n=MINI_EVERY_N,
            on_result=on_result,
            backend=backend,
            address=address,
        )
    return files


def collect_library_mini_data(
    library: Path,
    seeds: Sequence[int],
    agent: AgentSpec,
    out_dir: Path,
    *,
    net_file: Path,
    episode: EpisodeConfig | None = None,
    workers: int = 1,
    on_result: Callable[[int, dict[str, Any]], None] | None = None,
    backend: str = "process",
    address: str | None = None,
) -> list[Path]:
    """:func:`collect_classifier_data` on :func:`library_minis`, sampled every ``MINI_EVERY_N``."""
    return collect_classifier_data(
        library_minis(library),
        seeds,
        agent,
        out_dir,
        net_file=net_file,
        episode=episode,
        workers=workers,
        every_n=MINI_EVERY_N,
        on_result=on_result,
        backend=backend,
        address=address,
    )


def load_labelled(
    files: Sequence[Path], class_of_kind: Mapping[str, int], rule: str = "hazard"
) -> dict[str, np.ndarray]:
    """Every file's samples and labels, concatenated, with the route id of each sample."""
    parts: dict[str, list[np.ndarray]] = {
        "raster": [],
        "target": [],
        "speed_hist": [],
        "label": [],
        "route": [],
        "reward": [],
    }
    for f in files:
        with np.load(f) as z:
            arrays = {k: z[k] for k in z.files}
        n = len(arrays["reward"])
        if n == 0:
            continue
        parts["raster"].append(arrays["raster"])
        parts["target"].append(arrays["target"])
        parts["speed_hist"].append(arrays["speed_hist"])
        parts["reward"].append(arrays["reward"].astype(np.float32))
        parts["label"].append(label_states(arrays, class_of_kind, rule))
        parts["route"].append(np.full(n, str(arrays["route_id"])))
    if not parts["label"]:
        raise ValueError(f"no samples in {len(files)} files")
    return {k: np.concatenate(v) for k, v in parts.items()}


def load_data_dir(
    data_dir: Path, class_of_kind: Mapping[str, int], rule: str = "hazard"
) -> dict[str, dict[str, np.ndarray]]:
    """The ``train`` and ``held_out`` samples of a folder :func:`collect_labelled` filled.

    ``train``: the route drives (``train/``), the IL agent through the library's minis
    (``minis/``) and each policy through its own (``policies/NAME/``); ``held_out``: the
    held-out route drives. Drives nothing: for work on data already collected.
    """
    train = [
        *sorted((data_dir / "train").glob("*.npz")),
        *sorted((data_dir / "minis").glob("*.npz")),
    ]
    train += sorted((data_dir / "policies").rglob("*.npz"))
    held_out = sorted((data_dir / "held_out").glob("*.npz"))
    return {
        "train": load_labelled(train, class_of_kind, rule),
        "held_out": load_labelled(held_out, class_of_kind, rule),
    }


def labels_report(data: Mapping[str, np.ndarray], class_names: Sequence[str]) -> dict[str, Any]:
    """Counts per class (how imbalanced the data are)."""
    counts = np.bincount(data["label"], minlength=len(class_names))
    return {name: int(c) for name, c in zip(class_names, counts, strict=True)}


@dataclass(frozen=True)
class ClassifierDrives:
    """Which drives the policy classifier's data are made of (the loop's and the verb's)."""

    train_routes: Sequence[Path]
    """Route files of the training drives."""
    held_out_routes: Sequence[Path]
    """Route files of the held-out drives, which pick the checkpoint."""
    seeds: Sequence[int]
    mini_seeds: Sequence[int]
    """Seeds of the drives through the library's training minis."""
    library_minis: bool = True
    """The IL agent also drives every library policy's training minis (``DATA/minis``)."""
    policy_drives: bool = True
    """Each library policy also drives its own training minis (``DATA/policies``)."""


ProgressFactory = Callable[[int, str], Any]
"""(jobs, description) → a bar with ``update(n)`` and ``close()``."""


def collect_labelled(
    drives: ClassifierDrives,
    il_agent: AgentSpec,
    library: Path,
    data_dir: Path,
    class_of_kind: Mapping[str, int],
    label_rule: str,
    *,
    net_file: Path,
    episode: EpisodeConfig | None = None,
    workers: int = 1,
    backend: str = "process",
    address: str | None = None,
    progress: ProgressFactory | None = None,
) -> dict[str, dict[str, np.ndarray]]:
    """The classifier's labelled ``train`` and ``held_out`` samples, driving what is missing.

    The IL agent drives the train and held-out routes (``DATA/train``, ``DATA/held_out``);
    for ``train`` also every library policy's minis (``DATA/minis``) and each policy its own
    (``DATA/policies``). Each drive resumes on its own, so a rerun drives only what is missing.
    """
    where: dict[str, Any] = {
        "net_file": net_file,
        "episode": episode,
        "workers": workers,
        "backend": backend,
        "address": address,
    }

    def drive(jobs: int, desc: str, collect: Callable[..., list[Path]], *args: Any) -> list[Path]:
        bar = progress(jobs, desc) if progress is not None else None
        on_result = (lambda _i, _r: bar.update(1)) if bar is not None else None
        try:
            return collect(*args, on_result=on_result, **where)
        finally:
            if bar is not None:
                bar.close()

    data = {}
    for split, routes in (("train", drives.train_routes), ("held_out", drives.held_out_routes)):
        jobs = len(routes) * len(drives.seeds)
        npz = drive(
            jobs,
            f"classifier data ({split})",
            collect_classifier_data,
            routes,
            drives.seeds,
            il_agent,
            data_dir / split,
        )
        if split == "train" and drives.library_minis:
            jobs = len(library_minis(library)) * len(drives.mini_seeds)
            npz += drive(
                jobs,
                "classifier data (minis)",
                collect_library_mini_data,
                library,
                drives.mini_seeds,
                il_agent,
                data_dir / "minis",
            )
        if split == "train" and drives.policy_drives:
            jobs = policy_drive_count(library) * len(drives.mini_seeds)
            npz += drive(
                jobs,
                "classifier data (policy drives)",
                collect_policy_mini_data,
                library,
                drives.mini_seeds,
                data_dir / "policies",
            )
        data[split] = load_labelled(npz, class_of_kind, label_rule)
    return data
