"""Drive one route with one agent: the loop every stage (evaluate, collect, DAgger, RL) shares.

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
from collections.abc import Callable
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any

import libsumo
import numpy as np

from defix_sumo.agents.autopilot import hazard_flags
from defix_sumo.agents.base import Agent, AgentInputs, Control, Decision
from defix_sumo.control.low_level import ControlConfig, LowLevelController
from defix_sumo.control.planner import RoutePlanner, point_to_ego_frame
from defix_sumo.control.vehicle_model import KinematicBicycle
from defix_sumo.metrics.leaderboard import (
    deduplicate_collisions,
    driving_score,
    infraction_score,
    route_completion,
)
from defix_sumo.sim.director import ScenarioDirector
from defix_sumo.sim.infractions import InfractionMonitor
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.reward import reward_terms, total_reward
from defix_sumo.sim.scenario_file import Scenario
from defix_sumo.sim.state import Infraction, PrivilegedState
from defix_sumo.sim.traffic import BackgroundTraffic, TrafficConfig
from defix_sumo.sim.world import World, WorldConfig

logger = logging.getLogger(__name__)

SPEED_HISTORY_LEN = 120
"""Speed samples an agent sees (6 s at 20 Hz)."""


@dataclass(slots=True)
class EpisodeConfig:
    """Everything that shapes one route run besides the agent and the seed."""

    world: WorldConfig = field(default_factory=WorldConfig)
    traffic: TrafficConfig = field(default_factory=TrafficConfig)
    control: ControlConfig = field(default_factory=ControlConfig)
    camera_every_n: int = 10
    """Log the bird's-eye frame to MCAP every N steps (0 = never) [steps]."""
    max_steps: int | None = None
    """Hard cap on steps (tests, mini-scenarios); ``None`` = until the route ends."""
    degradation: tuple[str, ...] = ()
    """Sensor degradation presets (off at evaluation by default)."""
    observer_raster_every_n: int = 0
    """Render the raster every N steps for observers even if the agent needs none (dataset
    collection samples every 10 steps) [steps]; 0 = only when the agent or the log needs it."""


@dataclass(slots=True)
class StepRecord:
    """What observers see of one step."""

    state: PrivilegedState
    inputs: AgentInputs
    decision: Decision
    control: Control
    reward_terms: dict[str, float]
    reward: float
    hazard: dict[str, Any]
    events: list[Infraction]
    render_raster: Callable[[], np.ndarray] | None = None
    """This step's raster, drawn on demand when the step had none (``None``: no rasterizer).

    For observers that sample off the ``observer_raster_every_n`` grid on what the agent just
    decided (collection samples a drive-off from a stop): drawing every step for the chance
    costs ~0.5 ms a step."""


class _OnDemandRaster:
    """Draws one step's raster at most once, after the agent decided (see StepRecord)."""

    __slots__ = ("_degradation", "_raster", "_rasterizer", "_sensed", "_waypoints", "_world")

    def __init__(
        self,
        raster: np.ndarray | None,
        rasterizer: Any,
        world: World,
        sensed: PrivilegedState,
        waypoints: np.ndarray,
        degradation: Any,
    ) -> None:
        self._raster = raster
        self._rasterizer = rasterizer
        self._world = world
        self._sensed = sensed
        self._waypoints = waypoints
        self._degradation = degradation

    def __call__(self) -> np.ndarray:
        if self._raster is None:
            # a step without a raster read its state without the sensor's signal states
            self._sensed.signal_states = self._world.sensor_signal_states()
            self._raster = _draw_raster(
                self._rasterizer, self._sensed, self._waypoints, self._degradation
            )
        return self._raster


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
) -> RouteResult:
    """Drive ``scenario`` with ``agent`` and score it with the leaderboard rules.

    Args:
        network: the network the scenario is written for.
        scenario: a validated scenario.
        agent: the driving policy.
        seed: fixes SUMO, background traffic and sensor degradation.
        config: episode options.
        log_path: write an MCAP log here (``None`` = no log).
        log_name: the ``log`` field of the result (path relative to the run directory).
        observers: called with every :class:`StepRecord` (dataset writers, DAgger).
        route_set: name of the route set, for the log's metadata.
    """
    from defix_sumo.sim.world import SimulationError

    cfg = config or EpisodeConfig()
    t_wall = time.perf_counter()
    world = World(network, scenario, seed, cfg.world)
    agent_needs_raster = bool(getattr(agent, "needs_raster", False))
    needs_raster = (
        agent_needs_raster
        or (log_path is not None and cfg.camera_every_n > 0)
        or cfg.observer_raster_every_n > 0
    )
    rasterizer = (
        get_rasterizer(network.path, getattr(agent, "raster_config", None))
        if needs_raster
        else None
    )
    degradation = None
    if cfg.degradation:
        from defix_sumo.sensors.degradation import SensorDegradation

        degradation = SensorDegradation(cfg.degradation, seed=seed)
    recorder = None
    if log_path is not None:
        from defix_sumo.record.writer import EpisodeRecorder

        log_path.parent.mkdir(parents=True, exist_ok=True)
        recorder = EpisodeRecorder(log_path)
    events: list[dict[str, Any]] = []
    raw_events: list[Infraction] = []
    termination = ""
    failed = ""
    steps = 0
    rc = 0.0
    monitor: InfractionMonitor | None = None
    director: ScenarioDirector | None = None
    try:
        world.start()
        traffic = BackgroundTraffic(network, cfg.traffic, seed, avoid_edges=scenario.ego.edges[:1])
        director = ScenarioDirector(world)
        director.update(0.0, 0.0)  # stuck vehicles etc. exist before traffic fills the lanes
        traffic.populate()
        planner = RoutePlanner(world.route.xy)
        controller = LowLevelController(cfg.control)
        model = KinematicBicycle()
        monitor = InfractionMonitor(
            world.route.length_m,
            [(s.tls_id, s.link_index, s.s_m) for s in world.route.stop_lines],
            cfg.world.step_length_s,
        )
        agent.reset()
        x, y, yaw, v = world.ego_pose
        planner.localize(x, y)
        speeds: deque[float] = deque([0.0] * SPEED_HISTORY_LEN, maxlen=SPEED_HISTORY_LEN)
        last_control = Control(0.0, 0.0, 0.0)
        if recorder is not None:
            recorder.route_info(
                {
                    "route_id": scenario.route_id,
                    "route_set": route_set,
                    "agent": getattr(agent, "name", type(agent).__name__),
                    "seed": seed,
                    "net_file": str(network.path),
                    "route_file": str(scenario.path),
                    "length_m": world.route.length_m,
                    "waypoints": planner.waypoints[::2].round(2).tolist(),
                    "ego_edges": list(scenario.ego.edges),
                    "scenario_actors": [a.describe() for a in scenario.actors],
                }
            )
        dt = cfg.world.step_length_s
        while True:
            progress = planner.update(x, y)
            director.update(progress, v)
            camera_step = (
                log_path is not None and cfg.camera_every_n > 0 and steps % cfg.camera_every_n == 0
            )
            observer_step = (
                cfg.observer_raster_every_n > 0 and steps % cfg.observer_raster_every_n == 0
            )
            render = rasterizer is not None and (agent_needs_raster or camera_step or observer_step)
            state = world.state(
                progress,
                abs(planner.lateral_error_m),
                (last_control.steer, last_control.throttle, last_control.brake),
                with_signals=render,
            )
            mon = monitor.update(state, world.signal_state)
            for inf in mon.events:
                raw_events.append(inf)
                events.append(_infraction_json(inf, director))
                if recorder is not None:
                    recorder.infraction(
                        inf,
                        {
                            "route_id": scenario.route_id,
                            "seed": seed,
                            "route_progress_m": progress,
                            "ego": asdict(state.ego),
                            **events[-1]["details"],
                        },
                    )
            passed = planner.s <= progress + 1e-6
            rc = route_completion(
                passed, cumulative_m=planner.s, ego_distance_to_goal_m=planner.remaining_m
            )
            if mon.terminated:
                termination = mon.terminated
                break
            if rc >= 100.0:
                termination = "completed"
                break
            if cfg.max_steps is not None and steps >= cfg.max_steps:
                termination = "max_steps"
                break
            sensed = degradation.apply_to_state(state) if degradation is not None else state
            raster = None
            if render:
                assert rasterizer is not None
                raster = _draw_raster(rasterizer, sensed, planner.waypoints, degradation)
            near = planner.near_waypoint()
            target_ego = np.array(
                point_to_ego_frame(float(near[0]), float(near[1]), x, y, yaw), dtype=np.float32
            )
            hazard = hazard_flags(state)
            inputs = AgentInputs(
                privileged=state,
                raster=raster,
                target_ego=target_ego,
                speed_history=np.fromiter(speeds, dtype=np.float32, count=SPEED_HISTORY_LEN),
                extras={"hazard": hazard},
            )
            decision = agent.decide(inputs)
            control = controller.control(decision, state.ego, planner)
            terms = reward_terms(
                progress_m=float(np.hypot(*(np.array([x, y]) - planner.waypoints[planner.index]))),
                speed_mps=v,
                brake=decision.brake,
                hazard=bool(hazard["brake"]),
                stuck_hazard=bool(hazard["is_stuck_vehicle_hazard"]),
                stopped_60s=monitor.stopped_60s,
                collided=mon.collided,
            )
            reward = total_reward(terms)
            if recorder is not None:
                recorder.step(
                    state,
                    {"steer": control.steer, "throttle": control.throttle, "brake": control.brake},
                    terms,
                    {
                        "name": decision.policy or getattr(agent, "name", ""),
                        "brake": decision.brake,
                        "lane_shift": decision.lane_shift,
                    },
                )
                if raster is not None and camera_step:
                    from defix_sumo.sensors.render import encode_png

                    assert rasterizer is not None
                    recorder.camera(state.time_s, encode_png(raster, rasterizer.channel_names))
            if observers:
                record = StepRecord(
                    state, inputs, decision, control, terms, reward, hazard, mon.events
                )
                if rasterizer is not None:
                    record.render_raster = _OnDemandRaster(
                        raster, rasterizer, world, sensed, planner.waypoints, degradation
                    )
                for observer in observers:
                    observer(record)
            x, y, yaw, v = model.step(
                x, y, yaw, v, control.steer, control.throttle, control.brake, dt
            )
            speeds.append(v)
            last_control = control
            world.place_ego(x, y, yaw, v)
            world.step()
            traffic.top_up()
            steps += 1
    except (SimulationError, libsumo.TraCIException) as exc:
        failed = str(exc) if isinstance(exc, SimulationError) else f"SUMO error: {exc}"
        termination = "simulation_error"
        logger.warning("route %s seed %d failed: %s", scenario.route_id, seed, exc)
    finally:
        sim_time = world.time_s if world._running else 0.0
        world.close()
        outside_pct = monitor.outside_lanes_pct if monitor is not None else 0.0
        is_ = infraction_score(deduplicate_collisions(raw_events), outside_pct)
        ds = driving_score(rc, is_)
        result = RouteResult(
            route_id=scenario.route_id,
            seed=seed,
            length_m=round(world.route.length_m, 2),
            rc=round(rc, 3),
            is_=round(is_, 4),
            ds=round(ds, 3),
            infractions=_dedup_json(events, raw_events),
            log=log_name,
            termination=termination or "interrupted",
            steps=steps,
            sim_time_s=round(sim_time, 2),
            wall_s=round(time.perf_counter() - t_wall, 3),
            outside_lanes_pct=round(outside_pct, 3),
            failed=failed,
            warnings=list(director.warnings) if director is not None else [],
        )
        if recorder is not None:
            for message in result.warnings:
                recorder.log(result.sim_time_s, "WARNING", message)
            recorder.result(result.to_json())
            recorder.finish()
    return result


def _dedup_json(events: list[dict[str, Any]], raw: list[Infraction]) -> list[dict[str, Any]]:
    """Keep the JSON entries of the events the leaderboard counts (collisions deduplicated)."""
    kept = {id(e) for e in deduplicate_collisions(raw)}
    return [j for j, e in zip(events, raw, strict=True) if id(e) in kept]
