"""One route × seed as a steppable :class:`Episode`: the loop every stage drives.

Per step: the planner localises the ego, the scenario director fires due triggers, the world
reports the privileged state, the monitor scores it, the agent decides, the PID controllers turn
the decision into actuation, the kinematic model integrates it, and the world places the ego in
SUMO. Optional observers (the MCAP recorder, a dataset writer, DAgger) see every step through
:class:`StepRecord` without the loop knowing what they do.
"""

from __future__ import annotations

import logging
import time
from collections import deque
from collections.abc import Callable, Mapping
from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, ClassVar

import libsumo
import numpy as np

from defix_sumo.agents.autopilot import hazard_flags
from defix_sumo.agents.base import (
    Agent,
    Control,
    Decision,
    PrivilegedInputs,
    SensorObservation,
)
from defix_sumo.config import AT_LEAST_0, AT_LEAST_1, Bound
from defix_sumo.control.low_level import ControlConfig, LowLevelController
from defix_sumo.control.planner import RoutePlanner, point_to_ego_frame
from defix_sumo.control.vehicle_model import KinematicBicycle
from defix_sumo.metrics.brake_agreement import BrakeTally
from defix_sumo.metrics.leaderboard import (
    deduplicate_collisions,
    driving_score,
    infraction_score,
    route_completion,
)
from defix_sumo.runtime.warm_start import SUMO_ARGS as WARM_SUMO_ARGS
from defix_sumo.runtime.warm_start import WarmStarts, WarmTown
from defix_sumo.sim.contact import resolve_move
from defix_sumo.sim.director import ScenarioDirector
from defix_sumo.sim.infractions import InfractionMonitor
from defix_sumo.sim.mini_scenario import MiniSpec, mini_outcome, seeded_start
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.reward import RewardWeights, reward_terms, total_reward
from defix_sumo.sim.scenario_file import Scenario
from defix_sumo.sim.state import ActorState, Infraction, PrivilegedState
from defix_sumo.sim.surroundings import (
    SNAPSHOT_EVERY_N_STEPS,
    SNAPSHOT_PREFIX,
    SNAPSHOT_RADIUS_M,
    Rebuild,
    capture,
    rebuild,
    vehicles_route_xml,
)
from defix_sumo.sim.traffic import BackgroundTraffic, TrafficConfig
from defix_sumo.sim.world import World, WorldConfig

logger = logging.getLogger(__name__)

SPEED_HISTORY_LEN = 120
"""Speed samples an agent sees (6 s at 20 Hz)."""


@dataclass(slots=True)
class EpisodeConfig:
    """Everything that shapes one route run besides the agent and the seed."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "camera_every_n": AT_LEAST_0,
        "max_steps": AT_LEAST_1,
        "observer_raster_every_n": AT_LEAST_0,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    world: WorldConfig = field(default_factory=WorldConfig)
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    control: ControlConfig = field(default_factory=ControlConfig)
    camera_every_n: int = 10
    """Log the bird's-eye frame to MCAP every N steps (0 = never) [steps]."""
    max_steps: int | None = None
    """Hard cap on steps (tests, mini-scenarios); ``None`` = until the route ends."""
    degradation: tuple[str, ...] = ()
    """Sensor degradation presets (off at evaluation by default)."""
    contact_physics: bool = True
    """The ego cannot move into a vehicle or static obstacle: it stops at its last free pose
    (:mod:`defix_sumo.sim.contact`). ``False`` = the ego passes through whatever it hits (the
    behaviour before contact physics; a collision then costs IS but not RC)."""
    reward: RewardWeights = field(default_factory=RewardWeights)
    """The reward's weights (``sim/reward.py``, beside the formula)."""
    observer_raster_every_n: int = 0
    """Render the raster every N steps for observers even if the agent needs none (dataset
    collection samples every 10 steps) [steps]; 0 = only when the agent or the log needs it."""


@dataclass(slots=True)
class StepRecord:
    """What observers see of one step."""

    state: PrivilegedState
    sensors: SensorObservation
    """What a learned agent saw (the raster may be ``None`` off the sampling grid)."""
    decision: Decision
    control: Control
    reward_terms: dict[str, float]
    reward: float
    hazard: dict[str, Any]
    events: list[Infraction]
    extras: dict[str, Any] = field(default_factory=dict)
    """Marks a privileged wrapper left on this step's inputs (DAgger: ``dagger_disagree``,
    ``expert_brake``)."""
    render_raster: Callable[[], np.ndarray] | None = None
    """This step's raster, drawn on demand when the step had none (``None``: no rasterizer).

    For observers that sample off the ``observer_raster_every_n`` grid on what the agent just
    decided (collection samples a drive-off from a stop): drawing every step for the chance
    costs ~0.5 ms a step."""


class _StepRaster:
    """``StepRecord.render_raster``: :meth:`Episode.current_raster` of the record's own step.

    Observers call it during their call, while that step is current; called later it would
    draw another step's scene, so it refuses.
    """

    __slots__ = ("_episode", "_step")

    def __init__(self, episode: Episode, step: int) -> None:
        self._episode = episode
        self._step = step

    def __call__(self) -> np.ndarray:
        if self._episode.steps != self._step:
            raise RuntimeError("render_raster() after its step: call it from the observer")
        raster = self._episode.current_raster()
        assert raster is not None, "render_raster is only set when a rasterizer exists"
        return raster


@dataclass(slots=True)
class RouteResult:
    """One route × seed, as written to ``summary.json``."""

    route_id: str
    seed: int
    length_m: float
    rc: float
    is_: float
    ds: float
    infractions: list[dict[str, Any]]
    log: str
    termination: str
    steps: int
    sim_time_s: float
    wall_s: float
    outside_lanes_pct: float
    failed: str = ""
    """Non-empty when SUMO failed mid-route: the reason (the route is still scored so far)."""
    warnings: list[str] = field(default_factory=list)
    """Scenario actors SUMO refused to insert, and similar non-fatal problems."""
    success: bool | None = None
    """Mini-scenarios only: whether the episode ended in ``success`` (``None`` on a route)."""
    brake_agreement: dict[str, Any] | None = None
    """The agent's brake decisions against the autopilot's rules on the same states, while
    moving (:mod:`defix_sumo.metrics.brake_agreement`); ``None`` when SUMO drove the ego."""
    driven_by_policy: dict[str, dict[str, float]] = field(default_factory=dict)
    """Per policy that made the decisions (``Decision.policy``: ``il``, ``rl:NAME``, …): metres
    driven and steps. With each infraction's ``policy``, what each part of a switching agent
    costs (:func:`defix_sumo.metrics.aggregate.infractions_per_km_by_policy`)."""
    misplaced_by_policy: dict[str, dict[str, float]] = field(default_factory=dict)
    """Per RL policy whose kind the agent names (``policy_kinds``): metres and steps it drove
    while no actor of its kind was within reach (:data:`POLICY_REACH_AHEAD_M` ahead,
    :data:`POLICY_REACH_BEHIND_M` behind): wheel a switch handed over where the policy does not
    belong. Ground truth, for measurement only."""

    def to_json(self) -> dict[str, Any]:
        """The summary.json entry (``is`` is a Python keyword, hence ``is_`` here)."""
        out = asdict(self)
        out["is"] = out.pop("is_")
        return out


Observer = Callable[[StepRecord], None]


class _RasterCache:
    """One rasterizer per (network, config) per process: pre-rendering the map is the slow part."""

    _cache: dict[tuple[str, Any], Any] = {}

    @classmethod
    def get(cls, net_path: Path, raster_config: Any) -> Any:
        from defix_sumo.sensors.bev import BevRasterizer

        key = (str(net_path), repr(raster_config))
        if key not in cls._cache:
            cls._cache[key] = BevRasterizer(net_path, raster_config)
        return cls._cache[key]


def road_map(net_path: Path, raster_config: Any = None) -> Any:
    """The static map whose ``road`` layer says where the ego is off the road (shared)."""
    from defix_sumo.sensors.raster_config import RasterConfig
    from defix_sumo.sensors.static_map import load_static_map

    return load_static_map(net_path, (raster_config or RasterConfig()).m_per_px)


def get_rasterizer(net_path: Path, raster_config: Any = None) -> Any:
    """The process-wide rasterizer of a network."""
    from defix_sumo.sensors.raster_config import RasterConfig

    return _RasterCache.get(net_path, raster_config or RasterConfig())


def _infraction_json(inf: Infraction, director: ScenarioDirector) -> dict[str, Any]:
    details = dict(inf.details)
    spec = director.specs_by_id().get(inf.other)
    if spec is not None:
        details.setdefault("scenario_kind", spec.kind)
        details["scenario_actor"] = spec.describe()
    return {
        "type": inf.type,
        "time_s": round(inf.time_s, 3),
        "x": round(inf.x, 3),
        "y": round(inf.y, 3),
        "other": inf.other,
        "details": details,
    }


def _draw_raster(
    rasterizer: Any, sensed: PrivilegedState, waypoints: np.ndarray, degradation: Any
) -> np.ndarray:
    """The bird's-eye raster of what the sensor saw, degraded when collection asks for it."""
    raster = rasterizer.render(sensed, waypoints)
    if degradation is not None:
        raster = degradation.apply_to_raster(raster, sensed.step)
    return raster


ROOM_RADIUS_M = 60.0
"""When SUMO will not insert the ego (a car turning onto its lane could not stop for it), the
background within this distance of the depart position is moved elsewhere [m]."""


STANDING_MPS = 0.5
"""Slower than this the ego stands [m/s] (a mini's stop line: held at red counts as passed)."""


def _standing_at_red(state: PrivilegedState) -> bool:
    """Whether the ego stands before its next light while it shows red or yellow."""
    light = state.next_tls
    return light is not None and light.is_red_or_yellow and state.ego.speed < STANDING_MPS


@dataclass(frozen=True, slots=True)
class EgoStart:
    """Where an episode puts the ego instead of its scenario's depart position."""

    progress_m: float
    """Arc length along the route at which the ego's centre starts [m]."""
    speed_mps: float = 0.0
    """Initial speed [m/s]."""

    @classmethod
    def for_mini(cls, spec: MiniSpec | None, seed: int) -> EgoStart | None:
        """A mini-scenario's seeded start (``None`` for an ordinary route: its depart)."""
        if spec is None:
            return None
        return cls(seeded_start(spec, seed), spec.start_speed_mps)


@dataclass(slots=True)
class StepOutcome:
    """What one :meth:`Episode.step` produced: the next observation and the transition's score.

    ``reward`` is the paper's R evaluated on the state the step led to, with this step's brake
    command (β): the consequence of the decision, so a collision it caused is paid on this very
    step even though the episode ends with it. (The per-step reward that logs and datasets store
    is R of the state the decision was taken in; see :class:`StepRecord`.)
    """

    observation: SensorObservation
    reward: float
    reward_terms: dict[str, float]
    events: list[Infraction]
    """Infractions that happened on this step (first contact with an actor, red light, ...)."""
    collided: bool
    """The ego touches (or was stopped by) another actor in the state the step led to."""
    done: bool
    termination: str
    """Why the episode ended (``completed``, an infraction type, ``max_steps``, ...) or ``""``."""


POLICY_REACH_AHEAD_M = 50.0
"""An actor whose conflict point is this far ahead is one a policy of its kind may act on [m]:
the raster's view ahead, and about twice the ego's stopping distance at the town's 50 km/h."""
POLICY_REACH_BEHIND_M = 20.0
"""...and this far behind the ego [m]: a policy passing a stuck car drives on beside it, then
back into its lane."""


class Episode:
    """One route × seed in SUMO, driven from outside one decision at a time.

    ``reset()`` starts SUMO and returns the first observation; each ``step(decision)`` turns the
    decision into actuation (the shared PID controllers), moves the ego, advances SUMO, scores
    the new state and returns a :class:`StepOutcome`; ``result()`` is the leaderboard score of
    the episode so far (final once ``done``). ``run_route`` (evaluate, collect, DAgger), the gym
    environments and the DeFIX agent are all drivers of this one loop.

    Args:
        network: the network the scenario is written for.
        scenario: a validated scenario.
        seed: fixes SUMO, background traffic and sensor degradation.
        config: episode options.
        needs_raster: draw the bird's-eye raster every step (learned agents).
        raster_config: the sensor's raster configuration (``None`` = the default sensor).
        driver: the driver's name, for the log and the ``/policy`` channel.
        start: start the ego mid-route (mini-scenarios); ``None`` = the scenario's depart.
        log_path: write an MCAP log here (``None`` = no log).
        log_name: the ``log`` field of the result (path relative to the run directory).
        observers: called with every :class:`StepRecord` (dataset writers, DAgger).
        route_set: name of the route set, for the log's metadata.
        sumo_drives_ego: SUMO's own models drive the ego (the ``sumo`` peer agent); decisions
            passed to :meth:`step` are then only logged.
        mini: play ``scenario`` as this mini-scenario: its step limit, and its end rules
            (``success`` once past the failure, any collision or forbidden infraction ends it;
            :func:`~defix_sumo.sim.mini_scenario.mini_outcome`). The start is ``start``'s.
        warm_starts: restore the town's warm-up from this cache when it holds one for this
            scenario, seed and options, and save it there when not
            (:mod:`~defix_sumo.runtime.warm_start`: the same episode, without the warm-up's
            cost); ``None`` = warm up every time.
        policy_kinds: ``Decision.policy`` label → the scenario kind that policy was trained for
            (an agent's ``policy_kinds``): the steps such a policy drives with no actor of its
            kind within reach are tallied in :attr:`RouteResult.misplaced_by_policy`.
    """

    def __init__(
        self,
        network: NetworkMap,
        scenario: Scenario,
        seed: int,
        config: EpisodeConfig | None = None,
        *,
        needs_raster: bool = True,
        raster_config: Any = None,
        driver: str = "",
        start: EgoStart | None = None,
        log_path: Path | None = None,
        log_name: str = "",
        observers: tuple[Observer, ...] = (),
        route_set: str = "",
        sumo_drives_ego: bool = False,
        mini: MiniSpec | None = None,
        warm_starts: WarmStarts | None = None,
        policy_kinds: Mapping[str, str] | None = None,
    ) -> None:
        self.network = network
        self.policy_kinds = dict(policy_kinds or {})
        self.warm_starts = warm_starts
        self._key: str | None = None
        self._town: WarmTown | None = None
        self.sumo_drives_ego = sumo_drives_ego
        self.mini = mini
        self.scenario = scenario
        self.seed = int(seed)
        self.config = config or EpisodeConfig()
        self.needs_raster = needs_raster
        self.raster_config = raster_config
        self.driver = driver
        self.start = start
        self.log_path = log_path
        self.log_name = log_name
        self.observers = observers
        self.route_set = route_set
        self.done = False
        self.termination = ""
        self.steps = 0
        self._world: World | None = None
        self._result: RouteResult | None = None
        self._raster: np.ndarray | None = None
        self._recorder: Any = None

    # ------------------------------------------------------------------ lifecycle
    def reset(self) -> SensorObservation:
        """Start (or restart) the simulation and return the first observation."""
        from defix_sumo.sim.world import SimulationError

        if self._world is not None:
            self.close()
        cfg = self.config
        self._t_wall = time.perf_counter()
        self._result = None
        self.done = False
        self.termination = ""
        self._failed = ""
        self.steps = 0
        self._rc = 0.0
        self._events: list[dict[str, Any]] = []
        self._raw_events: list[Infraction] = []
        self._brakes = BrakeTally()
        self._acting = self.driver
        self._driven_by: dict[str, list[float]] = {}
        self._misplaced_by: dict[str, list[float]] = {}
        self._progress_m = 0.0
        self._rebuild: Rebuild | None = None
        self._snapshot_ids: set[str] = set()
        self._warnings: list[str] = list(self.scenario.warnings)
        self._monitor: InfractionMonitor | None = None
        self._director: ScenarioDirector | None = None
        world_cfg = cfg.world
        if self.warm_starts is not None:
            world_cfg = replace(
                world_cfg, extra_sumo_args=[*world_cfg.extra_sumo_args, *WARM_SUMO_ARGS]
            )
        world = self._world = World(self.network, self.scenario, self.seed, world_cfg)
        self._camera = self.log_path is not None and cfg.camera_every_n > 0
        wants_raster = self.needs_raster or self._camera or cfg.observer_raster_every_n > 0
        self._rasterizer = (
            get_rasterizer(self.network.path, self.raster_config) if wants_raster else None
        )
        self._degradation = None
        if cfg.degradation:
            from defix_sumo.sensors.degradation import SensorDegradation

            self._degradation = SensorDegradation(cfg.degradation, seed=self.seed)
        if self.log_path is not None:
            from defix_sumo.record.writer import EpisodeRecorder

            self.log_path.parent.mkdir(parents=True, exist_ok=True)
            self._recorder = EpisodeRecorder(self.log_path)
        try:
            self._traffic = BackgroundTraffic(
                self.network, cfg.traffic, self.seed, avoid_edges=self.scenario.ego.edges[:1]
            )
            self._director = ScenarioDirector(world)
            self._planner = RoutePlanner(world.route.xy)
            ego_time_s = self._traffic.warmup_end_s(cfg.world.step_length_s)
            around = self.scenario.surroundings if self.mini is not None else None
            warm = self.warm_starts
            self._town = warm.get(self._warm_key()) if warm is not None else None
            world.start(
                before_ego=self._before_ego,
                make_room=self._make_room,
                ego_time_s=ego_time_s,
                state_file=self._town.state_file if self._town is not None else None,
                extra_xml=vehicles_route_xml(around, ego_time_s, self.network)
                if around is not None
                else (),
                moved_to_start=self.start is not None,
            )
            self._controller = LowLevelController(cfg.control)
            self._model = KinematicBicycle()
            self._monitor = InfractionMonitor(
                world.route.length_m,
                [(s.tls_id, s.link_index, s.s_m) for s in world.route.stop_lines],
                cfg.world.step_length_s,
            )
            self._pose = world.ego_pose
            if self.start is not None:
                self._place_at_start(self.start)
            else:
                # Anchor the projection at the depart position and search near it only: a
                # whole-route search puts an ego that starts near the end of a looping route
                # (the town's routes return to their start) at the goal, RC 100 at step 0.
                self._planner.reset(
                    max(0.0, self.scenario.ego.depart_pos_m - 0.5 * self.scenario.ego.length_m)
                )
                self._planner.update(self._pose[0], self._pose[1])
            if self.sumo_drives_ego:
                world.hand_ego_to_sumo(cfg.control.cruise_speed_mps)
            self._start_progress_m = self._planner.progress_m
            self._speeds: deque[float] = deque([0.0] * SPEED_HISTORY_LEN, maxlen=SPEED_HISTORY_LEN)
            self._last_control = Control(0.0, 0.0, 0.0)
            self._last_brake = False
            self._contacts: tuple[ActorState, ...] = ()
            self._road_map = (
                self._rasterizer.static_map
                if self._rasterizer is not None
                else road_map(self.network.path, self.raster_config)
            )
            self._on_road = True
            self._left_road = False
            self._ran_red_light = False
            if self._recorder is not None:
                self._recorder.route_info(self._route_info(), network=self.network)
            self._observe()
        except (SimulationError, libsumo.TraCIException) as exc:
            self._fail(exc)
        return self._observation

    def _before_ego(self) -> None:
        """Standing actors, then the town warmed up, and the ego's start cleared (SUMO is up)."""
        assert self._director is not None and self._world is not None
        warm, town = self.warm_starts, self._town
        if warm is None:
            self._director.update(0.0, 0.0)  # stuck vehicles etc. exist before traffic
            self._traffic.populate()
            self._traffic.warm_up()
        else:
            if town is None:
                warm.mark_start()
                self._director.update(0.0, 0.0)
                self._traffic.populate()
                # saved one step short, then started again from the saved state: the first
                # episode of a key is every later one (SUMO draws otherwise after a restore
                # than in the simulation that warmed up)
                self._traffic.warm_up(self._traffic.warmup_steps() - 1)
                town = warm.save(self._warm_key(), self._world, self._director, self._traffic)
                self._world.restart_from_state(town.state_file)
            warm.restore(town, self._world, self._director, self._traffic)
            # the last warm-up step in the restored simulation: SUMO's per-step bookkeeping
            # (who approaches which junction link) is rebuilt before anything is removed;
            # removing a car straight after --load-state crashed SUMO 1.28
            self._traffic.warm_up(1)
        keep = set(self._world.roles)
        starts = [self._depart_progress_m()]
        if self.start is not None:
            starts.append(self.start.progress_m)
        for s_m in starts:
            x, y = (float(v) for v in self._planner.point_at(s_m))
            self._traffic.clear_start(x, y, self._planner.heading_at(s_m), keep)
        around = self.scenario.surroundings
        if self.mini is not None and around is not None:
            # the failure's own surroundings replace the warmed-up traffic near the spot
            self._traffic.clear_disc(around.ego_x, around.ego_y, SNAPSHOT_RADIUS_M, keep)
            self._rebuild = rebuild(around, self.network)
            ids = [v.id for v in around.vehicles] + [w.id for w in around.walkers]
            self._snapshot_ids = {SNAPSHOT_PREFIX + i for i in ids}

    def _warm_key(self) -> str:
        """The key of this episode's warm-up in :attr:`warm_starts` ("" without one)."""
        if self.warm_starts is None:
            return ""
        if self._key is None:
            cfg = self.config
            self._key = self.warm_starts.key(
                self.scenario, self.seed, (cfg.world, cfg.traffic), self.network.path
            )
        return self._key

    def _make_room(self) -> None:
        """Clear a wide disc around the depart position when SUMO refused to insert the ego."""
        assert self._world is not None
        x, y = (float(v) for v in self._planner.point_at(self._depart_progress_m()))
        self._traffic.clear_disc(x, y, ROOM_RADIUS_M, set(self._world.roles))

    def _depart_progress_m(self) -> float:
        return max(0.0, self.scenario.ego.depart_pos_m - 0.5 * self.scenario.ego.length_m)

    def _place_at_start(self, start: EgoStart) -> None:
        """Move the freshly inserted ego to ``start`` (one SUMO step maps it onto its lane)."""
        assert self._world is not None
        if self._rebuild is not None:
            self._warnings.extend(self._rebuild.finish())
        planner = self._planner
        x, y = (float(v) for v in planner.point_at(start.progress_m))
        yaw = planner.heading_at(start.progress_m)
        self._world.place_ego(x, y, yaw, start.speed_mps)
        self._world.step()
        if self._rebuild is not None:
            self._rebuild.release()
        self._traffic.top_up()
        planner.reset(start.progress_m)
        self._pose = (x, y, yaw, float(start.speed_mps))

    def _route_info(self) -> dict[str, Any]:
        assert self._world is not None
        return {
            "route_id": self.scenario.route_id,
            "route_set": self.route_set,
            "agent": self.driver,
            "seed": self.seed,
            "net_file": str(self.network.path),
            "route_file": str(self.scenario.path),
            "length_m": self._world.route.length_m,
            "waypoints": self._planner.waypoints[::2].round(2).tolist(),
            "ego_edges": list(self.scenario.ego.edges),
            "scenario_actors": [a.describe() for a in self.scenario.actors],
        }

    def close(self) -> None:
        """End the simulation and finish the log (idempotent); the result stays readable."""
        if self._world is None or self._result is not None:
            return
        world = self._world
        sim_time = world.time_s if world._running else 0.0
        world.close()
        monitor = self._monitor
        outside_pct = monitor.outside_lanes_pct if monitor is not None else 0.0
        is_ = infraction_score(deduplicate_collisions(self._raw_events), outside_pct)
        ds = driving_score(self._rc, is_)
        self._result = RouteResult(
            route_id=self.scenario.route_id,
            seed=self.seed,
            length_m=round(world.route.length_m, 2),
            rc=round(self._rc, 3),
            is_=round(is_, 4),
            ds=round(ds, 3),
            infractions=_dedup_json(self._events, self._raw_events),
            log=self.log_name,
            termination=self.termination or "interrupted",
            steps=self.steps,
            sim_time_s=round(sim_time, 2),
            wall_s=round(time.perf_counter() - self._t_wall, 3),
            outside_lanes_pct=round(outside_pct, 3),
            failed=self._failed,
            warnings=[
                *self._warnings,
                *(self._director.warnings if self._director is not None else []),
            ],
            success=(self.termination == "success") if self.mini is not None else None,
            brake_agreement=None if self.sumo_drives_ego else self._brakes.to_json(),
            driven_by_policy={
                name: {"m": round(m, 2), "steps": int(n)}
                for name, (m, n) in sorted(self._driven_by.items())
            },
            misplaced_by_policy={
                name: {
                    "m": round(self._misplaced_by.get(name, (0.0, 0))[0], 2),
                    "steps": int(self._misplaced_by.get(name, (0.0, 0))[1]),
                }
                for name in sorted(self._driven_by)
                if name in self.policy_kinds
            },
        )
        self.done = True
        if self._recorder is not None:
            for message in self._result.warnings:
                self._recorder.log(self._result.sim_time_s, "WARNING", message)
            self._recorder.result(self._result.to_json())
            self._recorder.finish()
            self._recorder = None

    def result(self) -> RouteResult:
        """The leaderboard score of the episode (closes it if it is still running)."""
        if self._result is None:
            self.close()
        assert self._result is not None, "result() before reset()"
        return self._result

    # ------------------------------------------------------------------ views of this step
    @property
    def observation(self) -> SensorObservation:
        """The sensor observation of this step (what learned agents decide from)."""
        return self._observation

    @property
    def privileged_inputs(self) -> PrivilegedInputs:
        """Ground truth of this step, with the sensors (privileged agents only)."""
        return self._privileged

    def current_raster(self) -> np.ndarray | None:
        """The raster of the current step, drawn now if the step was observed without one.

        For drivers and observers that need a sensor frame only now and then (the RL env holds
        an action for several steps and needs the raster of the step it returns; collection
        samples a drive-off off its 10-step grid). ``None`` without a sensor.
        """
        if self._raster is None and self._rasterizer is not None and self._world is not None:
            if self._world._running:
                # a step without a raster read its state without the sensor's signal states
                self._sensed.signal_states = self._world.sensor_signal_states()
                self._raster = _draw_raster(
                    self._rasterizer, self._sensed, self._planner.waypoints, self._degradation
                )
        return self._raster

    def inputs_for(self, agent: Agent) -> SensorObservation | PrivilegedInputs:
        """The input type ``agent`` declares: sensors only unless it is privileged."""
        return self._privileged if getattr(agent, "privileged", False) else self._observation

    # ------------------------------------------------------------------ stepping
    def step(self, decision: Decision) -> StepOutcome:
        """Apply ``decision`` for one simulation step and return what followed."""
        from defix_sumo.sim.world import SimulationError

        if self.done:
            raise RuntimeError("step() on a finished episode: call reset()")
        assert self._world is not None and self._monitor is not None
        try:
            world, planner, state = self._world, self._planner, self._state
            x, y, yaw, v = self._pose
            control = self._controller.control(decision, state.ego, planner)
            terms = self._reward_terms(decision.brake, self._hazard, self._mon.collided)
            reward = total_reward(terms)
            recorder = self._recorder
            if recorder is not None:
                recorder.step(
                    state,
                    {"steer": control.steer, "throttle": control.throttle, "brake": control.brake},
                    terms,
                    {
                        "name": decision.policy or self.driver,
                        "brake": decision.brake,
                        "lane_shift": decision.lane_shift,
                    },
                )
                if self._raster is not None and self._camera_step:
                    from defix_sumo.sensors.render import encode_png

                    assert self._rasterizer is not None
                    recorder.camera(
                        state.time_s, encode_png(self._raster, self._rasterizer.channel_names)
                    )
            if self.observers:
                record = StepRecord(
                    state,
                    self._observation,
                    decision,
                    control,
                    terms,
                    reward,
                    self._hazard,
                    self._mon.events,
                    self._privileged.extras,
                )
                if self._rasterizer is not None:
                    record.render_raster = _StepRaster(self, self.steps)
                for observer in self.observers:
                    observer(record)
            self._brakes.add(self._hazard, decision.brake, state.ego.speed)
            self._last_control = control
            self._last_brake = decision.brake
            if self.sumo_drives_ego:
                world.step()
                self._pose = world.ego_pose
                self._speeds.append(self._pose[3])
            else:
                x, y, yaw, v = self._move(state, control)
                self._speeds.append(v)
                world.place_ego(x, y, yaw, v)
                self._pose = (x, y, yaw, v)
                world.step()
            self._traffic.top_up()
            self.steps += 1
            self._acting = decision.policy or self.driver
            metres = self._pose[3] * self.config.world.step_length_s
            tally = self._driven_by.setdefault(self._acting, [0.0, 0])
            tally[0] += metres
            tally[1] += 1
            if self._misplaced():
                tally = self._misplaced_by.setdefault(self._acting, [0.0, 0])
                tally[0] += metres
                tally[1] += 1
            self._observe()
        except (SimulationError, libsumo.TraCIException) as exc:
            self._fail(exc)
        return self._outcome

    def _misplaced(self) -> bool:
        """Whether this step's policy is one of a kind with no actor of that kind in reach."""
        kind = self.policy_kinds.get(self._acting)
        if kind is None or self._director is None:
            return False
        near = self._director.kinds_within(
            self._progress_m, POLICY_REACH_AHEAD_M, POLICY_REACH_BEHIND_M
        )
        return kind not in near

    def _move(self, state: PrivilegedState, control: Control) -> tuple[float, float, float, float]:
        """Integrate the ego one step; contact physics may stop it short (speed 0)."""
        x, y, yaw, v = self._model.step(
            *self._pose,
            control.steer,
            control.throttle,
            control.brake,
            self.config.world.step_length_s,
        )
        self._contacts = ()
        if self.config.contact_physics:
            moved = resolve_move(state.ego, x, y, yaw, v, state.actors)
            self._contacts = moved.contacts
            x, y, yaw, v = moved.x, moved.y, moved.yaw, moved.speed
        return x, y, yaw, v

    def _reward_terms(
        self, brake: bool, hazard: dict[str, Any], collided: bool
    ) -> dict[str, float]:
        """The paper's reward terms at the current pose, with brake command ``brake``."""
        assert self._monitor is not None
        v = self._pose[3]
        planner = self._planner
        return reward_terms(
            progress_m=max(0.0, planner.progress_m - float(planner.s[planner.index])),
            speed_mps=v,
            brake=brake,
            hazard=bool(hazard["brake"]),
            stuck_hazard=bool(hazard["is_stuck_vehicle_hazard"]),
            stopped_60s=self._monitor.stopped_60s,
            collided=collided,
            off_route_m=abs(planner.lateral_error_m),
            left_road=self._left_road,
            red_light_hazard=bool(hazard["red_light"]),
            ran_red_light=self._ran_red_light,
            stuck_queue_hazard=bool(hazard["is_stuck_queue_hazard"]),
            weights=self.config.reward,
        )

    def _fail(self, exc: Exception) -> None:
        from defix_sumo.sim.world import SimulationError

        self._failed = str(exc) if isinstance(exc, SimulationError) else f"SUMO error: {exc}"
        self.termination = "simulation_error"
        self.done = True
        logger.warning("route %s seed %d failed: %s", self.scenario.route_id, self.seed, exc)
        if not hasattr(self, "_observation"):
            self._observation = SensorObservation(
                None, np.zeros(2, np.float32), np.zeros(SPEED_HISTORY_LEN, np.float32)
            )
        self._outcome = StepOutcome(self._observation, 0.0, {}, [], False, True, self.termination)

    def _observe(self) -> None:
        """Score the current state and build this step's observation."""
        assert self._world is not None and self._monitor is not None
        assert self._director is not None
        cfg = self.config
        world, planner, steps = self._world, self._planner, self.steps
        x, y, yaw, v = self._pose
        progress = self._progress_m = planner.update(x, y)
        self._director.update(progress, v)
        self._camera_step = self._camera and steps % cfg.camera_every_n == 0
        observer_step = cfg.observer_raster_every_n > 0 and steps % cfg.observer_raster_every_n == 0
        render = self._rasterizer is not None and (
            self.needs_raster or self._camera_step or observer_step
        )
        lc = self._last_control
        state = world.state(
            progress,
            abs(planner.lateral_error_m),
            (lc.steer, lc.throttle, lc.brake),
            with_signals=render,
        )
        mon = self._monitor.update(state, world.signal_state, self._contacts)
        on_road = self._road_map.is_road(x, y)
        self._left_road = self._on_road and not on_road
        self._on_road = on_road
        self._ran_red_light = any(inf.type == "red_light" for inf in mon.events)
        for inf in mon.events:
            self._raw_events.append(inf)
            self._events.append({**_infraction_json(inf, self._director), "policy": self._acting})
            if self._recorder is not None:
                self._recorder.infraction(
                    inf,
                    {
                        "route_id": self.scenario.route_id,
                        "seed": self.seed,
                        "route_progress_m": progress,
                        "ego": asdict(state.ego),
                        **self._events[-1]["details"],
                    },
                )
        # RC counts the route from where the ego started: distance driven, not distance given
        # (a mid-route start, or the few metres before the depart position, are not "completed")
        passed = planner.s <= progress + 1e-6
        self._rc = route_completion(
            passed,
            cumulative_m=np.maximum(planner.s - self._start_progress_m, 0.0),
            ego_distance_to_goal_m=planner.remaining_m,
        )
        mini = (
            mini_outcome(
                self.mini,
                progress,
                state.distance_to_route_m,
                mon.collided,
                [e.type for e in mon.events],
                off_road=not on_road,
                front_m=progress + 0.5 * state.ego.length,
                standing_at_red=_standing_at_red(state),
            )
            if self.mini is not None
            else ""
        )
        if mini:
            self.termination = mini
        elif mon.terminated:
            self.termination = mon.terminated
        elif self._rc >= 100.0:
            self.termination = "completed"
        elif cfg.max_steps is not None and steps >= cfg.max_steps:
            self.termination = "max_steps"
        elif self.mini is not None and steps >= self.mini.max_steps:
            self.termination = "max_steps"
        self.done = bool(self.termination)
        degradation = self._degradation
        sensed = degradation.apply_to_state(state) if degradation is not None else state
        raster: np.ndarray | None = None
        if render:
            assert self._rasterizer is not None
            raster = _draw_raster(self._rasterizer, sensed, planner.waypoints, degradation)
        near = planner.near_waypoint()
        target_ego = np.array(
            point_to_ego_frame(float(near[0]), float(near[1]), x, y, yaw), dtype=np.float32
        )
        hazard = hazard_flags(state)
        observation = SensorObservation(
            raster=raster,
            target_ego=target_ego,
            speed_history=np.fromiter(self._speeds, dtype=np.float32, count=SPEED_HISTORY_LEN),
        )
        if self._recorder is not None and steps % SNAPSHOT_EVERY_N_STEPS == 0:
            self._recorder.surroundings(
                capture(
                    state.time_s,
                    (x, y),
                    progress,
                    self._traffic.ids() | self._snapshot_ids,
                ).to_json()
            )
        self._state, self._sensed, self._raster = state, sensed, raster
        self._mon, self._hazard, self._observation = mon, hazard, observation
        self._privileged = PrivilegedInputs(state, observation, hazard)
        terms = self._reward_terms(self._last_brake, hazard, mon.collided)
        self._outcome = StepOutcome(
            observation,
            total_reward(terms),
            terms,
            list(mon.events),
            mon.collided,
            self.done,
            self.termination,
        )


def run_route(
    network: NetworkMap,
    scenario: Scenario,
    agent: Agent,
    seed: int,
    config: EpisodeConfig | None = None,
    *,
    log_path: Path | None = None,
    log_name: str = "",
    observers: tuple[Observer, ...] = (),
    route_set: str = "",
    start: EgoStart | None = None,
    mini: MiniSpec | None = None,
) -> RouteResult:
    """Drive ``scenario`` with ``agent`` and score it with the leaderboard rules.

    Args:
        network: the network the scenario is written for.
        scenario: a validated scenario.
        agent: the driving policy; it gets sensors only unless it declares ``privileged``.
        seed: fixes SUMO, background traffic and sensor degradation.
        config: episode options.
        log_path: write an MCAP log here (``None`` = no log).
        log_name: the ``log`` field of the result (path relative to the run directory).
        observers: called with every :class:`StepRecord` (dataset writers, DAgger).
        route_set: name of the route set, for the log's metadata.
        start: start the ego mid-route (``None`` = the scenario's depart position).
        mini: play the scenario as this mini-scenario (see :class:`Episode`).
    """
    episode = Episode(
        network,
        scenario,
        seed,
        config,
        needs_raster=bool(getattr(agent, "needs_raster", False)),
        raster_config=getattr(agent, "raster_config", None),
        driver=getattr(agent, "name", type(agent).__name__),
        start=start,
        log_path=log_path,
        log_name=log_name,
        observers=observers,
        route_set=route_set,
        sumo_drives_ego=bool(getattr(agent, "drives_in_sumo", False)),
        mini=mini,
        policy_kinds=getattr(agent, "policy_kinds", None),
    )
    # an agent that reads the raster only on some steps (an RL policy holding its action, the
    # DeFIX agent between votes while a policy drives) says so: the raster is drawn for those
    # steps only, the same drawing of the same state (camera and observers keep their own grid)
    wants_raster = getattr(agent, "wants_raster", None)
    try:
        episode.reset()
        agent.reset()
        while not episode.done:
            decision = agent.decide(episode.inputs_for(agent))
            if wants_raster is not None:
                episode.needs_raster = bool(wants_raster())
            episode.step(decision)
    finally:
        episode.close()
    return episode.result()


def _dedup_json(events: list[dict[str, Any]], raw: list[Infraction]) -> list[dict[str, Any]]:
    """Keep the JSON entries of the events the leaderboard counts (collisions deduplicated)."""
    kept = {id(e) for e in deduplicate_collisions(raw)}
    return [j for j, e in zip(events, raw, strict=True) if id(e) in kept]
