"""The DeFIX loop: evaluate → mine → fix one failure with RL → retrain the classifier → evaluate.

Each iteration K writes ``RUN/iter_K/``:

========================  ==========================================================
``eval_train/``           the current agent on the training routes (MCAP logs; absent when
                          the agent is the previous iteration's, whose drives are mined)
``mined/``                every failure group of those logs and its mini-scenario
``pick.json``             the failure kind this iteration fixes, and why (or why none)
``minis/``                the mini-scenarios of that kind (``mine --scenario-kind``)
``classifier/``           the policy classifier, retrained from scratch on the library
``eval_val/``             the new DeFIX agent on the validation routes (``accept_routes``)
``accept.json``           whether its policy is kept: paired validation ΔDS against the
                          agent before it (``stage2/acceptance.py``)
``eval_SET/``             the DeFIX agent of this iteration on each evaluation set (kept
                          policies only)
``timings.json``          wall seconds per step (``runtime/step_timer.py``)
``scores.json``           its RC / IS / DS per set (the iteration is finished)
========================  ==========================================================

and ``RUN/lib/`` accumulates the kept policies (one per fixed kind); ``RUN/eval_val_il/`` holds
the IL agent's validation drives, ``RUN/timings.json`` the baselines' evaluation times. The
current agent of iteration 0 is the IL agent; of iteration K + 1, iteration K's DeFIX agent if
its policy was kept, else iteration K's own current agent — a rejected policy leaves the
library (its files stay in ``RUN/lib/NAME/``), and its kind counts as tried.

Pick rule: among the failure groups of the current agent on the training routes whose scenario
kind is one RL can fix (``fixable_kinds``), whose states the classifier's labels can name
(``classifier_data.LABELLED_KINDS``: every scenario kind, since the labels name the scenario
actor the ego faces, whether it stands ahead, walks onto its path or crosses it) and that no
library policy covers or was tried, the kind with the most failure occurrences (ties: the first
in ``fixable_kinds``); the loop stops when there is none, or after ``iterations``. Why the label
condition: a policy whose states no label names gets an empty class, the classifier never hands
it the wheel, and the iteration would "fix" a kind without changing the agent (``pick.json``
lists such kinds as ``unlabelled``). Failures with no scenario actor (the ego's own red-light
runs, collisions with background traffic) are not in ``FIXABLE_KINDS``: no actor names their
states, and their minis have nothing scripted to rebuild (docs/defix.md, "What the loop fixes").

Resumable at every point (``kill -9`` included): every step is skipped when its output says it
finished (``scores.json``, ``metrics.json``, ``pick.json``), and the steps it calls resume on
their own (``evaluate`` keeps finished routes, ``train-rl`` continues from ``last.pt``, classifier
data keep finished drives).
"""

from __future__ import annotations

import logging
import time
from collections import Counter
from collections.abc import Callable, Collection
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, ClassVar

from defix_sumo.agents.registry import AgentSpec
from defix_sumo.config import (
    AT_LEAST_0,
    AT_LEAST_1,
    Bound,
    ConfigError,
    dump_yaml,
    load_yaml,
    refuse_reported_set,
    to_dict,
)
from defix_sumo.errors import CheckpointError
from defix_sumo.io_utils import atomic_write_json, read_json
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.runtime.step_timer import StepTimer
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS

logger = logging.getLogger(__name__)

FIXABLE_KINDS = tuple(SCENARIO_KINDS)
"""Scenario kinds an RL policy is trained for by default: every kind a scenario spawns an actor
for (stuck vehicle, static obstacle, red-light runner, jaywalker, leading brake, oncoming left
turn), in that order for ties. Background failures have no scripted actor to rebuild a
mini-scenario around (module docs)."""


@dataclass(slots=True)
class LoopConfig:
    """Scale and parts of a DeFIX run (``configs/tiny.yaml``, ``quick.yaml``, ``full.yaml``)."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "iterations": AT_LEAST_0,
        "train_seeds": AT_LEAST_0,
        "train_limit": AT_LEAST_1,
        "eval_seeds": AT_LEAST_0,
        "eval_limit": AT_LEAST_1,
        "classifier_limit": AT_LEAST_1,
        "classifier_seeds": AT_LEAST_0,
        "classifier_mini_seeds": AT_LEAST_0,
        "accept_seeds": AT_LEAST_0,
        "accept_limit": AT_LEAST_1,
        "accept_long_seeds": AT_LEAST_0,
        "accept_long_limit": AT_LEAST_1,
        "accept_margin_se": AT_LEAST_0,
        "workers": AT_LEAST_1,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    iterations: int = 2
    il_checkpoint: str = "models/il/best.pt"
    """The IL agent DeFIX starts from (relative paths: to the project root)."""
    net_file: str | None = None
    """The SUMO network every drive runs on (``None`` = the bundled town). With your own
    network, name your route directories in ``train_routes``, ``classifier_routes``,
    ``classifier_held_out`` and ``eval_sets`` (docs/defix.md, "Your own network")."""
    train_routes: str = "train-fit"
    """Where the current agent's failures are mined (``train`` less its validation routes)."""
    train_seeds: list[int] = field(default_factory=lambda: [0])
    train_limit: int | None = None
    """Use only the first N training routes (None = all)."""
    eval_sets: list[str] = field(default_factory=lambda: ["short", "long"])
    eval_seeds: list[int] = field(default_factory=lambda: [0, 1, 2])
    eval_limit: int | None = None
    """Evaluate only the first N routes of each set (None = all)."""
    eval_limit_per_set: dict[str, int] = field(default_factory=dict)
    """Per-set override of ``eval_limit``, e.g. ``{long: 2}``."""
    fixable_kinds: list[str] = field(default_factory=lambda: list(FIXABLE_KINDS))
    rl: dict[str, Any] = field(default_factory=dict)
    """Overrides of ``configs/rl.yaml`` (e.g. ``frames``)."""
    rl_by_kind: dict[str, dict[str, Any]] = field(default_factory=dict)
    """Further overrides for one scenario kind's policy, e.g. ``{red_light_runner:
    {grid_channels: [vehicles, light_red]}}`` (docs/results.md, "Red lights in the runner
    policy's grid"); none shipped."""
    site_minis: dict[str, int] = field(default_factory=dict)
    """Site minis per mined mini of a kind (``stage2/site_minis.py``), e.g. ``{jaywalker: 12}``:
    its failures moved to other sites of ``train_routes``, trained on beside the mined minis,
    and driven for the classifier's data like them (docs/results.md, "Jaywalkers: time to
    yield"); none shipped."""
    classifier: dict[str, Any] = field(default_factory=dict)
    """Overrides of ``configs/classifier.yaml``."""
    classifier_routes: str = "train-fit"
    classifier_held_out: str = "val"
    """The classifier's held-out drives, which pick its checkpoint: the validation routes, never
    an evaluation set (``validate``)."""
    classifier_limit: int | None = None
    classifier_seeds: list[int] = field(default_factory=lambda: [0])
    classifier_minis: bool = True
    """Also drive the IL agent through every library policy's training minis for the classifier's
    training data (``classifier_data.library_minis``); without them it sees a few stuck cars."""
    classifier_mini_seeds: list[int] = field(default_factory=lambda: [0, 1])
    classifier_policy_drives: bool = True
    """Also sample every library policy driving its own training minis (the paper's "data
    collected while evaluating the policies"; ``classifier_data.collect_policy_mini_data``):
    without them the classifier never sees a policy waiting behind its actor."""
    accept_routes: str | None = "val"
    """The validation routes an iteration's new policy must not make worse
    (``stage2/acceptance.py``; never an evaluation set); ``None`` keeps every policy."""
    accept_seeds: list[int] = field(default_factory=lambda: [0])
    accept_limit: int | None = None
    """Judge on the first N validation routes only (None = all)."""
    accept_long_routes: str | None = None
    """Validation routes of ``long``'s shape (``val-long``): when set, a policy is kept only if
    DeFIX loses on neither these nor ``accept_routes``, each judged by the same rule; ``None``
    judges on ``accept_routes`` alone."""
    accept_long_seeds: list[int] = field(default_factory=lambda: [0])
    accept_long_limit: int | None = None
    accept_margin_se: float = 1.0
    """A policy is rejected when the paired validation ΔDS falls below ``accept_min_gain`` by
    more than this many standard errors."""
    accept_min_gain: float = 0.0
    """The DS gain [points] a policy must bring (0: level is enough)."""
    baselines: list[str] = field(
        default_factory=lambda: ["autopilot", "cruise", "sumo", "overtaker", "il", "rl"]
    )
    """Rows of the report besides DeFIX, evaluated once on the evaluation sets (``rl`` = the
    first library policy driving alone)."""
    workers: int = 2
    backend: str = "process"
    """Where the route and mini drives run (``runtime.workers.BACKENDS``: ``process`` or
    ``ray``); RL training always runs here, in TorchRL's own collector processes."""
    ray_address: str | None = None
    """The Ray cluster with ``backend: ray`` (``None``: a local Ray instance)."""
    eval_cache: str = "auto"
    """Where finished route runs are stored and reused across loop runs
    (:mod:`defix_sumo.runtime.eval_cache`): ``auto`` is ``$DEFIX_SUMO_EVAL_CACHE`` or
    ``~/.cache/defix_sumo/evaluations``; ``off`` drives every run; else a folder."""
    episode: EpisodeConfig = field(default_factory=EpisodeConfig)

    @classmethod
    def load(cls, path: Path | str) -> LoopConfig:
        """A config file (the YAML of this dataclass), validated."""
        cfg = load_yaml(cls, path)
        cfg.validate(str(path))
        return cfg

    def validate(self, source: str = "LoopConfig") -> None:
        """Refuse training or selecting on a set results are reported on (before any work).

        ``train_routes`` (mining), ``classifier_routes`` (its training drives),
        ``classifier_held_out`` (its checkpoint choice) and ``accept_routes`` (keeping a policy)
        must not be ``short``, ``long`` or one of ``eval_sets``: those sets are only ever scored;
        and no two evaluation sets may be filed under one name (:func:`set_label`).
        """
        if self.net_file is not None and not _project_path(self.net_file).is_file():
            raise ConfigError(f"{source}: net_file = {self.net_file!r}: no such network file")
        labels = [set_label(s) for s in self.eval_sets]
        if len(set(labels)) < len(labels):
            raise ConfigError(
                f"{source}: eval_sets = {self.eval_sets!r}: two sets would be filed under one "
                f"name ({labels}); give the directories different names"
            )
        for key, kinds in (
            ("fixable_kinds", self.fixable_kinds),
            ("rl_by_kind", self.rl_by_kind),
            ("site_minis", self.site_minis),
        ):
            if unknown := sorted(set(kinds) - set(SCENARIO_KINDS)):
                raise ConfigError(
                    f"{source}: {key}: unknown scenario kind(s) {unknown}; "
                    f"expected some of {sorted(SCENARIO_KINDS)}"
                )
        for kind in dict.fromkeys([*self.fixable_kinds, *self.rl_by_kind]):
            rl_config_for(self, kind, source)  # a bad rl key stops here, not at iteration 0
        classifier_config_for(self, source)
        for kind, count in self.site_minis.items():
            if not isinstance(count, int) or isinstance(count, bool) or count < 0:
                raise ConfigError(
                    f"{source}: site_minis.{kind}: a whole number >= 0, got {count!r}"
                )
        for key in (
            "train_routes",
            "classifier_routes",
            "classifier_held_out",
            "accept_routes",
            "accept_long_routes",
        ):
            if getattr(self, key) is not None:
                refuse_reported_set(source, key, getattr(self, key), tuple(self.eval_sets))


def set_label(routes: str) -> str:
    """The name a route set's results are filed under in a run (``short``, ``my_routes/short``).

    The bundled set and a directory of the same name alike; a single scenario file: its stem.
    Why: a set given as a path must not become a path inside the run — joined as is, an
    absolute one would write the run's results into the route directory itself.
    """
    if "/" not in routes and "\\" not in routes:
        return routes
    path = Path(routes)
    return path.name.removesuffix(".rou.xml") if path.suffix == ".xml" else path.name


def _project_path(p: str) -> Path:
    from defix_sumo.resources import project_root

    path = Path(p)
    return path if path.is_absolute() else project_root() / path


def _record_il(library: Any, il: str) -> None:
    """Name the loop's IL checkpoint in its library (relative to the project when inside it).

    So ``evaluate --agent defix --library RUN/lib`` brakes with the IL agent the policies were
    trained on. A resumed run whose library names another IL is refused: its policies read
    the other net's features.
    """
    from defix_sumo.io_utils import relative_within
    from defix_sumo.resources import project_root

    shown = relative_within(il, project_root())
    recorded = library.il_checkpoint
    if recorded is None:
        library.set_il_checkpoint(shown)
    elif (project_root() / recorded).resolve() != Path(il).resolve():
        raise ConfigError(
            f"{library.manifest_path}: il_checkpoint is {recorded}, but the loop's config names "
            f"{shown}; resume with the IL checkpoint the library was trained on, or a new --run"
        )


def _network(cfg: LoopConfig) -> Path:
    from defix_sumo.resources import resolve_network

    return resolve_network(str(_project_path(cfg.net_file)) if cfg.net_file else None)


def _routes(name: str, limit: int | None) -> tuple[str, list[Path]]:
    from defix_sumo.resources import resolve_routes

    set_name, files = resolve_routes(name)
    return set_name, files[:limit] if limit else files


def _evaluate(
    cfg: LoopConfig,
    agent: AgentSpec,
    routes: str,
    seeds: list[int],
    limit: int | None,
    out: Path,
    record: bool,
    samples_dir: Path | None = None,
) -> dict[str, Any]:
    from defix_sumo.runtime.eval_cache import resolve_cache_dir
    from defix_sumo.runtime.evaluate import EvalRequest, evaluate

    set_name, files = _routes(routes, limit)
    return evaluate(
        EvalRequest(
            agent=agent,
            net_file=_network(cfg),
            route_set=set_name,
            route_files=files,
            out_dir=out,
            seeds=tuple(seeds),
            workers=cfg.workers,
            episode=cfg.episode,
            record=record,
            backend=cfg.backend,
            ray_address=cfg.ray_address,
            samples_dir=samples_dir,
            cache_dir=resolve_cache_dir(cfg.eval_cache),
        )
    )


def _shared_samples(
    cfg: LoopConfig, agent: AgentSpec, il: str, run_dir: Path, routes: str | None, split: str
) -> Path | None:
    """Where a drive of ``routes`` also leaves its classifier states, if it stands in for one.

    It does when the driver is the loop's IL agent (the classifier data's driver) and the routes
    are the classifier's ``split`` routes: ``collect_classifier_data`` then skips the drives
    whose states are there (same agent, route, seed and world: the same drive), and never reads
    the states of routes or seeds outside its own set.
    """
    wanted = cfg.classifier_routes if split == "train" else cfg.classifier_held_out
    if agent != AgentSpec("il", il) or routes is None or routes != wanted:
        return None
    return run_dir / "classifier_data" / split


def pick_failure(
    groups: list[dict[str, Any]],
    covered: set[str],
    fixable: list[str],
    labelled: Collection[str] | None = None,
) -> dict[str, Any]:
    """The pick rule (module docs) on ``failures.json`` groups: ``{"kind": K or None, ...}``.

    Args:
        groups: the failure groups (``scenario_kind``, ``count``).
        covered: scenario kinds the library has a policy for.
        fixable: kinds RL may fix, in tie-break order.
        labelled: kinds the classifier's labels can name (None = every fixable kind).
    """
    counts: Counter[str] = Counter()
    unlabelled: Counter[str] = Counter()
    for g in groups:
        kind = str(g.get("scenario_kind", ""))
        if kind in fixable and kind not in covered:
            target = counts if labelled is None or kind in labelled else unlabelled
            target[kind] += int(g.get("count", 1))
    info: dict[str, Any] = {"covered": sorted(covered), "unlabelled": dict(unlabelled)}
    if not counts:
        why = "no failure of a fixable kind that the library does not cover"
        if labelled is not None:
            why += " and the classifier's labels can name"
        if unlabelled:
            why += f" (unlabelled: {', '.join(sorted(unlabelled))})"
        return {"kind": None, "why": why, **info}
    top = max(counts.values())
    kind = next(k for k in fixable if counts.get(k) == top)
    left = {k: n for k, n in counts.items() if k != kind}
    why = f"{kind}: the most failure occurrences ({top}) of the fixable kinds not yet covered"
    if list(counts.values()).count(top) > 1:
        why += " (a tie: the first in fixable_kinds)"
    return {
        "kind": kind,
        "occurrences": top,
        "why": why,
        "candidates": dict(counts),
        "left": left,
        **info,
    }


def run_loop(
    cfg: LoopConfig,
    run_dir: Path,
    *,
    iterations: int | None = None,
    say: Callable[[str], None] | None = None,
    start_from: Path | None = None,
) -> dict[str, Any]:
    """Run (or resume) the loop; returns ``{"iterations": [...], "stopped": why}``.

    ``start_from``: a shipped agent (``ship``) whose iterations become this run's first ones
    (:mod:`defix_sumo.stage2.loop_start`); ``iterations`` counts them too.
    """
    from defix_sumo.agents.policy_library import PolicyLibrary
    from defix_sumo.stage2.loop_start import shipped_card

    say = say or (lambda msg: logger.info("%s", msg))
    cfg.validate()
    if start_from is not None:
        shipped_card(Path(start_from))  # a folder that is not a shipped agent: before any file
    run_dir.mkdir(parents=True, exist_ok=True)
    il = str(_project_path(cfg.il_checkpoint))
    if not Path(il).is_file():
        raise CheckpointError(f"{il}: the IL checkpoint the loop starts from is missing")
    if start_from is not None:
        _start_from(cfg, run_dir, il, Path(start_from), say)
    dump_yaml(cfg, run_dir / "config.yaml")
    _drive_shipped_evaluation(cfg, run_dir, il, say)
    library = PolicyLibrary(run_dir / "lib")
    _record_il(library, il)
    ctx = _LoopRun(cfg, run_dir, il, library, say)
    state = _LoopState(AgentSpec("il", il), run_dir / "eval_val_il")
    n_iter = cfg.iterations if iterations is None else iterations
    stopped = f"{n_iter} iterations done"
    for k in range(n_iter):
        why = _iteration(ctx, state, k)
        if why:
            stopped = why
            break
    if state.done:
        _baselines(cfg, run_dir, il, ctx.lib_dir, say)
    out = {"iterations": state.done, "stopped": stopped, "config": to_dict(cfg)}
    atomic_write_json(run_dir / "loop.json", out)
    return out


def _start_from(
    cfg: LoopConfig, run_dir: Path, il: str, shipped: Path, say: Callable[[str], None]
) -> None:
    """Lay out the shipped agent's iterations as this run's first ones (``loop_start``)."""
    from defix_sumo.io_utils import relative_within
    from defix_sumo.resources import project_root
    from defix_sumo.stage2.loop_start import start_from_shipped

    record = start_from_shipped(shipped, run_dir, to_dict(cfg), relative_within(il, project_root()))
    k = int(record["iterations"]) - 1
    say(f"started from {record['from']}: its iterations 0..{k} ({', '.join(record['policies'])})")
    for key, change in record["config_differences"].items():
        say(f"  config {key}: {change['shipped']!r} there, {change['now']!r} here")


def _drive_shipped_evaluation(
    cfg: LoopConfig, run_dir: Path, il: str, say: Callable[[str], None]
) -> None:
    """The shipped iteration's agent on the evaluation sets, as the loop evaluates a kept one.

    The drives give the shipped iteration its rows in Table II and its pairs against the next
    one, and test the start: ``start.json`` records the card's DS beside the driven one for
    each set the card evaluated on as many runs. Resumed like every step (also without
    ``--from``: the run's ``start.json`` says it started so).
    """
    from defix_sumo.stage2.loop_start import START_RECORD, agent_iteration

    record = read_json(run_dir / START_RECORD)
    if not isinstance(record, dict) or record.get("state") != "done":
        return
    k = agent_iteration(record)
    it = run_dir / f"iter_{k}"
    scores = read_json(it / "scores.json") or {}
    for set_name in cfg.eval_sets:
        label = set_label(set_name)
        if label in scores.get("sets", {}):
            continue
        say(f"iteration {k} (shipped): evaluate DeFIX on {set_name}")
        with StepTimer(it / "timings.json", say).step(f"evaluate_{label}"):
            s = _evaluate(
                cfg,
                _defix_spec(il, run_dir / "lib", it),
                set_name,
                cfg.eval_seeds,
                _eval_limit(cfg, set_name),
                it / f"eval_{label}",
                record=False,
            )
        card = record["card_evaluation"].get(label) or {}
        comparable = card.get("runs") == len(s["routes"]) and "ds" in (card.get("mean") or {})
        card_ds = card["mean"]["ds"] if comparable else None
        same = card_ds == s["mean"]["ds"] if comparable else None
        record.setdefault("reproduced", {})[label] = {
            "card_ds": card_ds,
            "driven_ds": s["mean"]["ds"],
            "same": same,
        }
        if same is False:
            say(f"  {set_name}: DS {s['mean']['ds']:.2f} driven here, {card_ds:.2f} on the card")
        scores.setdefault("sets", {})[label] = _set_scores(s)
        atomic_write_json(it / "scores.json", scores)
        atomic_write_json(run_dir / START_RECORD, record)


@dataclass(frozen=True)
class _LoopRun:
    """What every iteration of one loop run shares."""

    cfg: LoopConfig
    run_dir: Path
    il: str
    library: Any
    say: Callable[[str], None]

    @property
    def lib_dir(self) -> Path:
        return self.run_dir / "lib"


@dataclass
class _LoopState:
    """Where the loop stands between iterations."""

    agent: AgentSpec
    reference: Path
    """Where the current agent's validation drives are (the accept/reject reference)."""
    tried: list[str] = field(default_factory=list)
    """Kinds whose policy was rejected on the validation routes: not picked again."""
    agent_drives: Path | None = None
    """The current agent's drives of the training routes, once made: an iteration whose policy
    was rejected leaves the agent as it was, and the next one mines the same drives again
    instead of repeating them (same agent and seeds, same drives)."""
    done: list[dict[str, Any]] = field(default_factory=list)


@dataclass(frozen=True)
class _Step:
    """One iteration: its index, its folder, its step timer and when it started."""

    k: int
    it: Path
    timer: StepTimer
    t0: float


def _iteration(ctx: _LoopRun, state: _LoopState, k: int) -> str:
    """Run (or take the finished result of) iteration ``k``; why the loop stops, or ``""``."""
    from defix_sumo.stage2.mine import mine

    cfg, it = ctx.cfg, ctx.run_dir / f"iter_{k}"
    finished = read_json(it / "scores.json")
    if isinstance(finished, dict):
        _take_finished(ctx, state, it, finished)
        return ""
    step = _Step(k, it, StepTimer(it / "timings.json", ctx.say), time.perf_counter())
    timer = step.timer
    drives = _drive_training_routes(ctx, state, step)
    ctx.say(f"iteration {k}: mine")
    with timer.step("mine"):
        result = mine([drives], it / "mined", source_root=ctx.run_dir)
    pick = _pick(ctx, state, it, result)
    kind = pick.get("kind")
    if not kind:
        ctx.say(f"iteration {k}: {pick['why']}")
        return f"iteration {k}: {pick['why']}"
    ctx.say(f"iteration {k}: fix {kind} ({pick['occurrences']} occurrences)")
    with timer.step("mine"):
        minis = mine([drives], it / "minis", scenario_kinds=[kind], source_root=ctx.run_dir)
    name = f"{kind}_iter{k}"
    decision = read_json(it / "accept.json")
    if not (isinstance(decision, dict) and not decision["accepted"]):
        # (resumed after a rejection: nothing to train; the policy leaves the library below)
        _train_policy_and_classifier(ctx, state, step, kind, name, minis)
    new_agent = _defix_spec(ctx.il, ctx.lib_dir, it)
    if cfg.accept_routes is not None and not isinstance(decision, dict):
        decision = _judge(ctx, state, step, kind, name, new_agent)
    if isinstance(decision, dict) and not decision["accepted"]:
        _reject(ctx, state, step, name, decision)
        return ""
    state.agent, state.agent_drives = new_agent, None
    if cfg.accept_routes is not None:
        state.reference = it / "eval_val"
    _evaluate_accepted(ctx, state, step, kind, name)
    return ""


def _take_finished(ctx: _LoopRun, state: _LoopState, it: Path, finished: dict[str, Any]) -> None:
    """A finished iteration, on resume: its agent and drives become the current ones."""
    state.done.append(finished)
    if finished.get("accepted", True):
        state.agent = _defix_spec(ctx.il, ctx.lib_dir, it)
        state.reference = it / "eval_val"
        state.agent_drives = None
    else:
        state.tried.append(str(finished["tried"]))
        if (it / "eval_train" / "summary.json").is_file():
            state.agent_drives = it / "eval_train"


def _drive_training_routes(
    ctx: _LoopRun,
    state: _LoopState,
    step: _Step,
) -> Path:
    """The current agent's drives of the training routes (driven now unless they are there)."""
    cfg = ctx.cfg
    if state.agent_drives is not None:
        where = state.agent_drives.parent.name
        ctx.say(f"iteration {step.k}: the agent is unchanged: its drives in {where}")
        return state.agent_drives
    drives = state.agent_drives = step.it / "eval_train"
    ctx.say(f"iteration {step.k}: evaluate {state.agent.kind} on {cfg.train_routes}")
    samples = _shared_samples(cfg, state.agent, ctx.il, ctx.run_dir, cfg.train_routes, "train")
    with step.timer.step("evaluate_train"):
        _evaluate(
            cfg,
            state.agent,
            cfg.train_routes,
            cfg.train_seeds,
            cfg.train_limit,
            drives,
            record=True,
            samples_dir=samples,
        )
    return drives


def _pick(ctx: _LoopRun, state: _LoopState, it: Path, result: Any) -> dict[str, Any]:
    """The failure kind this iteration fixes (``pick.json``, kept for a resume)."""
    from defix_sumo.stage2.classifier_data import LABELLED_KINDS

    pick = read_json(it / "pick.json")
    if isinstance(pick, dict):
        return pick
    covered = {e.scenario_kind for e in ctx.library.entries()}
    groups = [g.to_json() for g in result.groups]
    pick = pick_failure(groups, covered | set(state.tried), ctx.cfg.fixable_kinds, LABELLED_KINDS)
    pick["covered"], pick["tried"] = sorted(covered), list(state.tried)
    atomic_write_json(it / "pick.json", pick)
    return pick


def _train_policy_and_classifier(
    ctx: _LoopRun,
    state: _LoopState,
    step: _Step,
    kind: str,
    name: str,
    minis: Any,
) -> None:
    """Train the kind's RL policy on its minis, add it to the library, retrain the switch."""
    from defix_sumo.agents.policy_library import PolicyEntry
    from defix_sumo.stage2.train_classifier import library_classes, train_classifier
    from defix_sumo.stage2.train_rl import train_rl

    cfg, lib_dir = ctx.cfg, ctx.lib_dir
    # groups that share a situation share a file: train on each drive once
    files = list(
        dict.fromkeys(step.it / "minis" / g.mini_scenario for g in minis.groups if g.mini_scenario)
    )
    if cfg.site_minis.get(kind, 0):
        files += _site_minis(cfg, files, step, kind)
    rl_cfg = rl_config_for(cfg, kind)
    failure = minis.groups[0].type
    with step.timer.step("train_rl"):
        summary = train_rl(
            files,
            Path(ctx.il),
            lib_dir / name,
            rl_cfg,
            meta={"failure_kind": failure, "scenario_kind": kind},
        )
    ctx.library.add(PolicyEntry.from_training(name, failure, kind, list(files), summary))
    ctx.say(f"iteration {step.k}: policy classifier")
    clf_dir = step.it / "classifier"
    if read_json(clf_dir / "metrics.json") is not None:
        return
    held_out = _shared_samples(cfg, state.agent, ctx.il, ctx.run_dir, cfg.accept_routes, "held_out")
    if held_out is not None:  # the verdict's reference drives, done now and shared
        with step.timer.step("evaluate_val"):
            _validate(cfg, state.agent, state.reference, samples_dir=held_out)
    names, class_of_kind = library_classes(lib_dir)
    ccfg = classifier_config_for(cfg)
    with step.timer.step("classifier_data"):
        data = _classifier_data(cfg, ctx.run_dir, ctx.il, lib_dir, class_of_kind, ccfg.label_rule)
    with step.timer.step("train_classifier"):
        train_classifier(
            data["train"],
            data["held_out"],
            names,
            clf_dir,
            ccfg,
            meta={"iteration": step.k},
            il_checkpoint=ctx.il,
        )


def _site_minis(cfg: LoopConfig, mined: list[Path], step: _Step, kind: str) -> list[Path]:
    """The kind's site minis of this iteration's mined minis, in ``ITER/site_minis/``.

    Seeded by the iteration's index, so a resumed run writes the same files.
    """
    from defix_sumo.sim.kind_sites import load_town
    from defix_sumo.sim.network import NetworkMap
    from defix_sumo.stage2.site_minis import site_minis

    net = _network(cfg)
    _, routes = _routes(cfg.train_routes, cfg.train_limit)
    written = site_minis(
        mined,
        routes,
        step.it / "site_minis",
        cfg.site_minis[kind],
        step.k,
        NetworkMap(net),
        load_town(net),
    )
    copies = {m.name for m in mined}
    return [p for p in written if p.name not in copies]


def classifier_config_for(cfg: LoopConfig, source: str = "LoopConfig") -> Any:
    """``configs/classifier.yaml`` with the ``classifier`` section layered on it, checked."""
    from defix_sumo.config import with_overrides
    from defix_sumo.stage2.train_classifier import TrainClassifierConfig

    return with_overrides(
        TrainClassifierConfig.default(), cfg.classifier, where=f"{source}: classifier"
    )


def rl_config_for(cfg: LoopConfig, kind: str, source: str = "LoopConfig") -> Any:
    """The train-rl config of ``kind``'s policy.

    ``configs/rl.yaml``, then ``rl``, then ``rl_by_kind[kind]`` (a lever one kind needs, such as
    ``grid_channels``), layered as ``train-rl --config`` layers a file
    (:func:`~defix_sumo.config.with_overrides`) and checked as it is; ``source`` names the loop
    config in an error.
    """
    from defix_sumo.config import with_overrides
    from defix_sumo.stage2.rl_config import TrainRLConfig

    return with_overrides(
        TrainRLConfig.default(),
        cfg.rl,
        cfg.rl_by_kind.get(kind, {}),
        {"workers": cfg.workers, "net_file": str(_network(cfg)) if cfg.net_file else None},
        where=f"{source}: rl" + (f" + rl_by_kind.{kind}" if kind in cfg.rl_by_kind else ""),
    )


def _judge(
    ctx: _LoopRun,
    state: _LoopState,
    step: _Step,
    kind: str,
    name: str,
    new_agent: AgentSpec,
) -> dict[str, Any]:
    """Accept or reject the new policy on the validation routes (``accept.json``).

    With ``accept_long_routes`` the policy is judged on both shapes and kept only if it loses on
    neither; ``accept.json`` then holds each shape's verdict under ``sets`` and the first
    failing one's figures at the top.
    """
    from defix_sumo.stage2.acceptance import accept_policy

    cfg = ctx.cfg
    verdicts: dict[str, dict[str, Any]] = {}
    for check in _validation_sets(cfg):
        ctx.say(f"iteration {step.k}: accept or reject {name} on {check.routes}")
        with step.timer.step(f"evaluate_val{check.suffix}"):
            before = _validate(cfg, state.agent, check.beside(state.reference), check=check)
            after = _validate(cfg, new_agent, step.it / f"eval_val{check.suffix}", check=check)
        verdicts[check.routes] = accept_policy(
            before, after, cfg.accept_margin_se, cfg.accept_min_gain
        )
    failing = [v for v in verdicts.values() if not v["accepted"]]
    verdict = dict((failing or list(verdicts.values()))[0])
    if len(verdicts) > 1:
        verdict["why"] = "; ".join(f"{routes}: {v['why']}" for routes, v in verdicts.items())
        verdict["sets"] = verdicts
    decision = {"kind": kind, "policy": name, **verdict}
    atomic_write_json(step.it / "accept.json", decision)
    ctx.say(f"iteration {step.k}: {name} {decision['why']}")
    return decision


def _reject(
    ctx: _LoopRun,
    state: _LoopState,
    step: _Step,
    name: str,
    decision: dict[str, Any],
) -> None:
    """The policy leaves the library and its kind is not picked again."""
    ctx.library.remove(name)
    kind = str(decision["kind"])
    state.tried.append(kind)
    scores = {
        "iteration": step.k,
        "fixed": None,
        "tried": kind,
        "policy": name,
        "accepted": False,
        "why": decision["why"],
        "sets": {},
    }
    _finish(state, step, scores)


def _evaluate_accepted(
    ctx: _LoopRun,
    state: _LoopState,
    step: _Step,
    kind: str,
    name: str,
) -> None:
    """The new DeFIX agent on the reported sets (``scores.json``)."""
    cfg = ctx.cfg
    scores: dict[str, Any] = {
        "iteration": step.k,
        "fixed": kind,
        "policy": name,
        "accepted": True,
        "sets": {},
    }
    for set_name in cfg.eval_sets:
        ctx.say(f"iteration {step.k}: evaluate DeFIX on {set_name}")
        with step.timer.step(f"evaluate_{set_label(set_name)}"):
            s = _evaluate(
                cfg,
                state.agent,
                set_name,
                cfg.eval_seeds,
                _eval_limit(cfg, set_name),
                step.it / f"eval_{set_label(set_name)}",
                record=False,
            )
        scores["sets"][set_label(set_name)] = _set_scores(s)
    _finish(state, step, scores)


def _set_scores(summary: dict[str, Any]) -> dict[str, Any]:
    """What ``scores.json`` keeps of one evaluation set's ``summary.json``."""
    return {k: summary[k] for k in ("mean", "std", "per_seed_mean")}


def _finish(
    state: _LoopState,
    step: _Step,
    scores: dict[str, Any],
) -> None:
    """Write an iteration's ``scores.json`` (with its times): it is done, also on resume."""
    scores["wall_s"] = time.perf_counter() - step.t0
    scores["timings_s"] = dict(step.timer.seconds)
    atomic_write_json(step.it / "scores.json", scores)
    state.done.append(scores)


def _classifier_data(
    cfg: LoopConfig,
    run_dir: Path,
    il: str,
    lib_dir: Path,
    class_of_kind: dict[str, int],
    label_rule: str,
) -> dict[str, Any]:
    """The classifier's labelled train and held-out samples.

    The ``train-classifier`` verb's sequence, on the loop's routes, network and episode,
    without camera frames.
    """
    from defix_sumo.stage2.classifier_data import ClassifierDrives, collect_labelled

    drives = ClassifierDrives(
        train_routes=_routes(cfg.classifier_routes, cfg.classifier_limit)[1],
        held_out_routes=_routes(cfg.classifier_held_out, cfg.classifier_limit)[1],
        seeds=cfg.classifier_seeds,
        mini_seeds=cfg.classifier_mini_seeds,
        library_minis=cfg.classifier_minis,
        policy_drives=cfg.classifier_policy_drives,
    )
    return collect_labelled(
        drives,
        AgentSpec("il", il),
        lib_dir,
        run_dir / "classifier_data",
        class_of_kind,
        label_rule,
        net_file=_network(cfg),
        episode=replace(cfg.episode, camera_every_n=0),
        workers=cfg.workers,
        backend=cfg.backend,
        address=cfg.ray_address,
    )


@dataclass(frozen=True)
class _ValidationSet:
    """One shape of validation routes the judge drives."""

    routes: str
    seeds: list[int]
    limit: int | None
    suffix: str
    """Appended to a drive folder's name (``eval_val`` → ``eval_val_long``)."""

    def beside(self, reference: Path) -> Path:
        """Where the current agent's drives of this shape are, beside its ``accept_routes`` ones."""
        return reference.with_name(reference.name + self.suffix)


def _validation_sets(cfg: LoopConfig) -> list[_ValidationSet]:
    """``accept_routes``, then ``accept_long_routes`` when set."""
    assert cfg.accept_routes is not None
    sets = [_ValidationSet(cfg.accept_routes, cfg.accept_seeds, cfg.accept_limit, "")]
    if cfg.accept_long_routes is not None:
        sets.append(
            _ValidationSet(
                cfg.accept_long_routes, cfg.accept_long_seeds, cfg.accept_long_limit, "_long"
            )
        )
    return sets


def _validate(
    cfg: LoopConfig,
    agent: AgentSpec,
    out: Path,
    samples_dir: Path | None = None,
    check: _ValidationSet | None = None,
) -> dict[str, Any]:
    """An agent's drives of validation routes (resumed; cheap when they exist).

    ``check`` names the shape (default: ``accept_routes``).
    """
    check = check or _validation_sets(cfg)[0]
    return _evaluate(
        cfg,
        agent,
        check.routes,
        check.seeds,
        check.limit,
        out,
        record=False,
        samples_dir=samples_dir,
    )


def _eval_limit(cfg: LoopConfig, set_name: str) -> int | None:
    return cfg.eval_limit_per_set.get(set_name, cfg.eval_limit)


def _defix_spec(il: str, lib_dir: Path, it: Path) -> AgentSpec:
    return AgentSpec(
        "defix",
        il,
        (("library", str(lib_dir)), ("classifier", str(it / "classifier" / "best.pt"))),
    )


def _baselines(
    cfg: LoopConfig, run_dir: Path, il: str, lib_dir: Path, say: Callable[[str], None]
) -> None:
    """The report's other rows, each evaluated once on every evaluation set."""
    from defix_sumo.agents.policy_library import PolicyLibrary

    policies = PolicyLibrary(lib_dir).entries()
    timer = StepTimer(run_dir / "timings.json", say)
    specs = {"il": AgentSpec("il", il)}
    if policies:  # the first kept policy, driving alone
        specs["rl"] = AgentSpec(
            "rl", None, (("library", str(lib_dir)), ("policy", policies[0].name))
        )
    for name in cfg.baselines:
        if name == "rl" and not policies:
            continue
        spec = specs.get(name, AgentSpec(name))
        for set_name in cfg.eval_sets:
            out = run_dir / "baselines" / name / set_label(set_name)
            if read_json(out / "summary.json") is not None:
                continue
            say(f"baseline {name} on {set_name}")
            with timer.step(f"baseline_{name}_{set_label(set_name)}"):
                summary = _evaluate(
                    cfg,
                    spec,
                    set_name,
                    cfg.eval_seeds,
                    _eval_limit(cfg, set_name),
                    out,
                    record=False,
                )
            if reused := summary.get("runs", {}).get("reused", 0):
                say(
                    f"baseline {name} on {set_name}: {reused} of {len(summary['routes'])} "
                    "runs reused from the evaluation cache"
                )
