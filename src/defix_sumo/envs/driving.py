"""Gymnasium environments over the shared stepping :class:`~defix_sumo.runtime.episode.Episode`.

* ``defix_sumo/MiniScenario-v0`` — one mined failure at a time (``sim/mini_scenario.py``): each
  reset draws a mini-scenario and a start 3–10 m (the file's range) before the failure spot;
  success is passing the spot (the file's rule) without a collision; it ends the episode as
  *truncated* (the drive goes on, so a value learner bootstraps past it), a collision as
  *terminated*.
* ``defix_sumo/Route-v0`` — the same spaces on whole routes (``routes=short|DIR|FILE``); success
  is completing the route.

Observation: a ``Dict`` of the sensor observation and nothing privileged — ``raster`` (uint8
C×H×W bird's-eye raster), ``target`` (the near waypoint in the ego frame [m]) and
``speed_history`` (the last 120 speeds [m/s]). Action: ``Discrete(4)`` — 0 brake, 1 lane left,
2 keep lane, 3 lane right (the waypoints shifted ±3.5 m at 90° to the ego's heading; the shared
PID controllers drive). An action is held for ``decision_period`` simulation steps (20 Hz); the
reward is the paper's R summed over them, its named terms in ``info["reward_terms"]``.

The environment never loops on its own: every simulation step is one ``Episode.step``. Ground
truth is used for the reward, termination and success (as the paper's privileged reward), never
for the observation.
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, ClassVar

import gymnasium as gym
import numpy as np
from gymnasium import spaces

from defix_sumo.agents.base import ACTION_DECISIONS, Decision, SensorObservation
from defix_sumo.config import AT_LEAST_0, AT_LEAST_1, SHARE, Bound
from defix_sumo.runtime.episode import SPEED_HISTORY_LEN, EgoStart, Episode, EpisodeConfig
from defix_sumo.runtime.warm_start import WarmStarts
from defix_sumo.sensors.raster_config import RasterConfig
from defix_sumo.sim.mini_scenario import MiniSpec, mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import Scenario, load_scenario

TARGET_BOUND_M = 100.0
"""Bound of the target's coordinates [m]: the near waypoint is 4-8 m ahead, and an episode ends
when the ego is 30 m off its route (route deviation)."""
SPEED_BOUND_MPS = 60.0
"""Bound of the speed history [m/s] (the kinematic ego tops out near 18 m/s)."""

RESET_ATTEMPTS = 10
"""Starts drawn before a reset gives up on a scenario whose every start ends at once."""
FAILURE_TERMINATIONS = frozenset({"route_deviation", "simulation_error"})
"""Episode ends that are a failure state (terminated, not truncated)."""
TRUNCATIONS = ("agent_blocked", "route_timeout")
"""Episode ends that only cut time short (truncated): the leaderboard's clocks."""


def action_decision(action: int, policy: str = "rl") -> Decision:
    """The :class:`Decision` of a discrete action, tagged with the acting policy's name."""
    base = ACTION_DECISIONS[int(action)]
    return replace(base, policy=policy) if policy != base.policy else base


@dataclass(slots=True)
class EnvConfig:
    """Options of both environments."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "decision_period": AT_LEAST_1,
        "success_bonus": AT_LEAST_0,
        "approach_share": SHARE,
        "approach_start_m": AT_LEAST_0,
        "approach_speed_mps": AT_LEAST_0,
        "warm_pool": AT_LEAST_0,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    decision_period: int = 5
    """Simulation steps an action is held [steps] (5 = 4 Hz decisions at 20 Hz). Deciding
    every step, a DQN learns too little from each exploratory action to pass a stuck car."""
    episode: EpisodeConfig = field(default_factory=lambda: EpisodeConfig(camera_every_n=0))
    """Simulation options (traffic, controllers, contact physics; no MCAP log)."""
    policy_name: str = "rl"
    """Name the decisions carry (``/policy`` channel when a log is written)."""
    success_bonus: float = 500.0
    """Reward added on the decision that reaches success [reward units] (term ``success``).
    Without it nothing but the small off-route term tells passing-and-rejoining from passing
    and staying a lane over, and a DQN learned the latter (docs/stage2.md)."""
    approach_share: float = 0.0
    """Share of mini-scenario resets that start on the approach instead of at rest: between
    ``approach_start_m`` before the failure spot, at ``approach_speed_mps``. The question it
    answers: the DeFIX agent hands a stuck car to its policy while the ego still approaches it
    (the classifier's ``hazard`` labels), but the mined minis start the ego at rest 3-10 m
    before the spot. Measured: no gain — a policy trained at rest passes as many approach
    starts (docs/stage2.md). 0 keeps the minis' own starts (and the RNG stream of earlier
    runs)."""
    approach_start_m: tuple[float, float] = (15.0, 25.0)
    """Range of approach starts before the failure spot [m]."""
    approach_speed_mps: float = 7.0
    """Speed of an approach start [m/s] (the controllers' cruise speed)."""
    warm_pool: int = 0
    """> 0: each reset draws its SUMO seed from a pool of this many, drawn once from the env's
    seed, and the town's warm-up of each (scenario, seed) is saved at its first reset and
    restored at every later one (``runtime/warm_start.py``: ~60 ms a warm reset against
    ~110 ms a fresh one, docs/benchmarks.md).
    The start, and everything the agent does, stay drawn per reset. 0: a new seed every reset,
    warmed up afresh (the greedy evaluations keep this)."""


def observation_space(raster_shape: tuple[int, int, int]) -> spaces.Dict:
    """The sensor observation as a gymnasium space."""
    return spaces.Dict(
        {
            "raster": spaces.Box(0, 255, raster_shape, np.uint8),
            "target": spaces.Box(-TARGET_BOUND_M, TARGET_BOUND_M, (2,), np.float32),
            "speed_history": spaces.Box(0.0, SPEED_BOUND_MPS, (SPEED_HISTORY_LEN,), np.float32),
        }
    )


def to_gym_observation(obs: SensorObservation, raster_shape: tuple[int, ...]) -> dict[str, Any]:
    """The ``Dict`` observation of a :class:`SensorObservation` (zeros where no raster exists)."""
    raster = obs.raster if obs.raster is not None else np.zeros(raster_shape, np.uint8)
    return {
        "raster": np.ascontiguousarray(raster, dtype=np.uint8),
        "target": np.clip(np.asarray(obs.target_ego, np.float32), -TARGET_BOUND_M, TARGET_BOUND_M),
        "speed_history": np.clip(
            np.asarray(obs.speed_history, dtype=np.float32), 0.0, SPEED_BOUND_MPS
        ),
    }


class DrivingEnv(gym.Env[dict[str, Any], int]):
    """Common machinery: pick a scenario, drive an :class:`Episode`, judge success."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 20}

    def __init__(
        self,
        scenario_files: list[Path],
        net: str | Path | None = None,
        config: EnvConfig | None = None,
        render_mode: str | None = None,
    ) -> None:
        from defix_sumo.resources import resolve_network

        if not scenario_files:
            raise ValueError("no scenario files to draw episodes from")
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode {render_mode!r}: expected one of rgb_array, None")
        self.config = config or EnvConfig()
        if self.config.decision_period < 1:
            raise ValueError(f"decision_period must be >= 1, got {self.config.decision_period}")
        self.render_mode = render_mode
        self.network = NetworkMap(resolve_network(None if net is None else str(net)))
        # validated up front: a broken file stops here, not in the middle of training
        self.scenarios: list[Scenario] = [load_scenario(p, self.network) for p in scenario_files]
        self.specs: list[MiniSpec | None] = [mini_spec(s) for s in self.scenarios]
        self._raster_shape = RasterConfig().shape
        self.observation_space = observation_space(self._raster_shape)
        self.action_space: spaces.Discrete = spaces.Discrete(len(ACTION_DECISIONS))  # type: ignore[assignment]
        self._episode: Episode | None = None
        self._last_raster: np.ndarray | None = None
        if self.config.warm_pool < 0:
            raise ValueError(f"warm_pool must be >= 0, got {self.config.warm_pool}")
        self._warm = WarmStarts() if self.config.warm_pool > 0 else None
        self._seed_pool: list[int] = []

    # ------------------------------------------------------------------ gymnasium API
    def reset(
        self, *, seed: int | None = None, options: dict[str, Any] | None = None
    ) -> tuple[dict[str, Any], dict[str, Any]]:
        """Draw a scenario and a start from the env's RNG, start SUMO, return the observation.

        ``options``: ``scenario`` (index or file path) pins the scenario, ``start_m`` the start
        arc length [m].
        """
        super().reset(seed=seed)
        pool = self.config.warm_pool
        if pool and (seed is not None or not self._seed_pool):
            self._seed_pool = [int(x) for x in self.np_random.integers(0, 2**31 - 1, size=pool)]
        options = options or {}
        index = self._scenario_index(options.get("scenario"))
        scenario, spec = self.scenarios[index], self.specs[index]
        # a start can be over before the first decision (a background car parked where the ego
        # appears: about 1 reset in 75 on the stuck-car minis of `train`); draw again, from the
        # same RNG, so a seed still fixes the episode
        for _ in range(RESET_ATTEMPTS):
            start = self._draw_start(spec, options.get("start_m"))
            if pool:
                sumo_seed = self._seed_pool[int(self.np_random.integers(pool))]
            else:
                sumo_seed = int(self.np_random.integers(0, 2**31 - 1))
            if self._episode is not None:
                self._episode.close()
            episode = Episode(
                self.network,
                scenario,
                sumo_seed,
                self.config.episode,
                needs_raster=True,
                driver=self.config.policy_name,
                start=start,
                mini=spec,
                warm_starts=self._warm,
            )
            self._episode = episode
            obs = episode.reset()
            if not episode.done:
                break
        else:
            raise RuntimeError(
                f"{scenario.path}: {RESET_ATTEMPTS} starts in a row ended before the first "
                f"decision ({episode.termination}); is the start range clear of traffic?"
            )
        self._last_raster = obs.raster
        info = {
            "scenario": str(scenario.path),
            "route_id": scenario.route_id,
            "start_m": start.progress_m if start is not None else None,
            "sumo_seed": sumo_seed,
        }
        return to_gym_observation(obs, self._raster_shape), info

    def step(self, action: int) -> tuple[dict[str, Any], float, bool, bool, dict[str, Any]]:
        """Hold ``action`` for ``decision_period`` simulation steps (fewer if the episode ends)."""
        episode = self._episode
        if episode is None:
            raise RuntimeError("step() before reset()")
        if not self.action_space.contains(action):
            raise ValueError(f"action {action!r}: expected an int in [0, {self.action_space.n})")
        decision = action_decision(int(action), self.config.policy_name)
        period = self.config.decision_period
        reward = 0.0
        terms: dict[str, float] = {}
        infractions: list[str] = []
        outcome = None
        for k in range(period):
            # the raster is only needed for the observation returned after the last held step
            episode.needs_raster = k == period - 1
            outcome = episode.step(decision)
            reward += outcome.reward
            for name, value in outcome.reward_terms.items():
                terms[name] = terms.get(name, 0.0) + value
            infractions.extend(e.type for e in outcome.events)
            if outcome.done or outcome.collided:
                break
        assert outcome is not None
        obs_raster = episode.current_raster()  # drawn if the loop stopped before the last step
        self._last_raster = obs_raster if obs_raster is not None else self._last_raster
        end = outcome.termination
        success = end == ("success" if episode.mini is not None else "completed")
        if success and self.config.success_bonus:
            reward += self.config.success_bonus
            terms["success"] = terms.get("success", 0.0) + self.config.success_bonus
        # a collision of any kind, a forbidden infraction or leaving the route is a failure
        # state (terminated); success, the step limit and the leaderboard's blocked/timeout
        # clocks only cut the episode short (truncated). Success is not an absorbing state: the
        # ego drives on, and a learner that saw it as terminal (no value after it) learned that
        # never succeeding pays more (docs/stage2.md, "Design of the reward and the episode end")
        terminated = bool(
            not success
            and (
                outcome.collided
                or end in FAILURE_TERMINATIONS
                or (episode.mini is not None and end not in ("", "max_steps", *TRUNCATIONS))
            )
        )
        truncated = bool(not terminated and outcome.done)
        if terminated or truncated:
            episode.close()
        state = episode.privileged_inputs.state
        info = {
            "reward_terms": terms,
            "infractions": infractions,
            "is_success": bool(success),
            "termination": end,
            "sim_steps": episode.steps,
            "route_progress_m": state.route_progress_m,
            "distance_to_route_m": state.distance_to_route_m,
        }
        obs = to_gym_observation(outcome.observation, self._raster_shape)
        if obs_raster is not None:
            obs["raster"] = np.ascontiguousarray(obs_raster, dtype=np.uint8)
        return obs, reward, terminated, truncated, info

    def render(self) -> np.ndarray | None:  # type: ignore[override]
        """The last raster in colour, H×W×3 uint8 (``render_mode="rgb_array"``)."""
        if self.render_mode != "rgb_array":
            return None
        from defix_sumo.sensors.render import colorize

        raster = self._last_raster
        if raster is None:
            raster = np.zeros(self._raster_shape, np.uint8)
        return colorize(raster)

    def close(self) -> None:
        """End the simulation (idempotent)."""
        if self._episode is not None:
            self._episode.close()
            self._episode = None
        if self._warm is not None:
            self._warm.close()

    # ------------------------------------------------------------------ rules
    def _scenario_index(self, pinned: Any) -> int:
        if pinned is None:
            return int(self.np_random.integers(len(self.scenarios)))
        if isinstance(pinned, int | np.integer):
            if not 0 <= int(pinned) < len(self.scenarios):
                raise ValueError(f"options['scenario'] {pinned}: out of range")
            return int(pinned)
        wanted = Path(pinned).resolve()
        for i, s in enumerate(self.scenarios):
            if Path(s.path).resolve() == wanted:
                return i
        raise ValueError(f"options['scenario'] {pinned}: not one of this env's scenario files")

    def _draw_start(self, spec: MiniSpec | None, pinned: float | None) -> EgoStart | None:
        if spec is None:
            return None if pinned is None else EgoStart(float(pinned))
        if pinned is not None:
            return EgoStart(float(pinned), spec.start_speed_mps)
        c = self.config
        if c.approach_share > 0.0 and float(self.np_random.uniform()) < c.approach_share:
            near, far = c.approach_start_m
            back = float(self.np_random.uniform(near, far))
            return EgoStart(max(0.0, spec.spot_progress_m - back), c.approach_speed_mps)
        lo, hi = spec.start_range_m()
        return EgoStart(float(self.np_random.uniform(lo, hi)), spec.start_speed_mps)


class MiniScenarioEnv(DrivingEnv):
    """``defix_sumo/MiniScenario-v0``: episodes on mined failures.

    Args:
        scenarios: a mini-scenario file, a directory of them (``*.rou.xml``), or a list of
            files; default: the bundled ``routes/mini`` examples.
        net: the network (default: the bundled town).
        config: :class:`EnvConfig`.
        render_mode: ``"rgb_array"`` or ``None``.
    """

    def __init__(
        self,
        scenarios: str | Path | list[str | Path] | None = None,
        net: str | Path | None = None,
        config: EnvConfig | None = None,
        render_mode: str | None = None,
    ) -> None:
        files = _scenario_files(scenarios, default="mini")
        super().__init__(files, net, config, render_mode)
        plain = [
            str(s.path) for s, spec in zip(self.scenarios, self.specs, strict=True) if not spec
        ]
        if plain:
            raise ValueError(
                f"not mini-scenarios (no defix.mini.* params on the ego): {', '.join(plain[:3])}"
                " — use defix_sumo/Route-v0 for whole routes"
            )


class RouteEnv(DrivingEnv):
    """``defix_sumo/Route-v0``: the same spaces on whole routes.

    Args:
        routes: ``train``/``short``/``long``, a directory of scenario files, one file, or a list.
        net: the network (default: the bundled town).
        config: :class:`EnvConfig`.
        render_mode: ``"rgb_array"`` or ``None``.
    """

    def __init__(
        self,
        routes: str | Path | list[str | Path] = "short",
        net: str | Path | None = None,
        config: EnvConfig | None = None,
        render_mode: str | None = None,
    ) -> None:
        super().__init__(_scenario_files(routes, default="short"), net, config, render_mode)


def _scenario_files(source: str | Path | list[str | Path] | None, default: str) -> list[Path]:
    from defix_sumo.resources import resolve_routes

    if source is None:
        source = default
    if isinstance(source, list | tuple):
        return [Path(p) for p in source]
    return resolve_routes(str(source))[1]
