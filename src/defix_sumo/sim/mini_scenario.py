"""Mini-scenarios: one failure re-created as an ordinary scenario file plus ``defix.mini.*`` params.

A mini-scenario is a scenario file in the documented format (docs/scenarios.md) whose ego carries
extra params saying where the failure happened and what counts as fixing it. ``evaluate`` runs it
like any route file; the RL environment (``defix_sumo/MiniScenario-v0``) reads the params to start
the ego shortly before the failure spot and to judge success. Keeping it one readable XML file
means a person can open, edit and re-run the situation an agent failed in.

Params on the ego (all optional except the first three; units in the names):

==================================== ===============================================================
``defix.mini.failure``               the infraction type that was mined (``agent_blocked``, ...)
``defix.mini.spot_progress_m``       route arc length of the ego at the failure [m]
``defix.mini.pass_progress_m``       success: the ego's centre reaches this arc length [m]
``defix.mini.scenario_kind``         the actor's kind (``stuck_vehicle``, ...; ``background``)
``defix.mini.actor``                 the scenario actor's id (``""``: none caused it)
``defix.mini.start_min_m``           the ego starts this far before the spot at least [m] (3)
``defix.mini.start_max_m``           ... and at most [m] (10)
``defix.mini.start_speed_mps``       initial speed [m/s] (0)
``defix.mini.max_steps``             episode limit [simulation steps] (250, the paper's)
``defix.mini.back_on_route_m``       success also needs the ego this close to the route [m] (1.0)
``defix.mini.forbid``                infractions that fail the episode besides collisions (``""``)
``defix.mini.stop_line_progress_m``  a stop line just past the success line [m]: success also
                                     needs the ego's front over it, or the ego standing before it
                                     at red or yellow (absent: none)
``defix.mini.spot_x``/``_y``         the failure spot [m] (for people and plots)
``defix.mini.source_log``            the MCAP log it was mined from
``defix.mini.source_time_s``         the failure's time in that log [s]
``defix.mini.group``                 the failure group id in ``failures.json``
==================================== ===============================================================
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from pathlib import Path

from defix_sumo.sim.scenario_model import Scenario
from defix_sumo.sim.scenario_xml import ScenarioError
from defix_sumo.sim.state import INFRACTION_TYPES

MINI_PREFIX = "defix.mini."
DEFAULT_MAX_STEPS = 250
"""Episode limit of a mini-scenario [simulation steps]: the paper's 250 (12.5 s at 20 Hz)."""


@dataclass(frozen=True, slots=True)
class MiniSpec:
    """What the ``defix.mini.*`` params of a mini-scenario say (see the module docs)."""

    failure: str
    spot_progress_m: float
    pass_progress_m: float
    scenario_kind: str = "background"
    actor: str = ""
    start_min_m: float = 3.0
    start_max_m: float = 10.0
    start_speed_mps: float = 0.0
    max_steps: int = DEFAULT_MAX_STEPS
    back_on_route_m: float = 1.0
    forbid: tuple[str, ...] = ()
    stop_line_progress_m: float = math.nan
    """Route arc length of the first stop line past the success line, when it lies close
    enough that the ego meets its light while still fixing (``stage2/mine.py``,
    ``STOP_LINE_REACH_M``): a pass that then runs that red light has traded one failure for
    another, so the episode goes on to the line (``nan``: no such line)."""
    spot_x: float = math.nan
    spot_y: float = math.nan
    source_log: str = ""
    source_time_s: float = math.nan
    group: str = ""
    extra: dict[str, str] = field(default_factory=dict)
    """Other ``defix.mini.*`` params, kept verbatim (written back unchanged)."""

    def start_range_m(self) -> tuple[float, float]:
        """Arc lengths [m] between which a start is drawn (clamped at the route start)."""
        return (
            max(0.0, self.spot_progress_m - self.start_max_m),
            max(0.0, self.spot_progress_m - self.start_min_m),
        )

    def to_params(self) -> dict[str, str]:
        """The params to put on the ego (``defix.mini.NAME`` → text), in a fixed order."""
        out: dict[str, str] = {}
        for f in fields(self):
            if f.name == "extra":
                continue
            value = getattr(self, f.name)
            if isinstance(value, tuple):
                text = ",".join(value)
            elif isinstance(value, float):
                if math.isnan(value):
                    continue
                text = f"{value:.3f}".rstrip("0").rstrip(".")
            else:
                text = str(value)
            out[MINI_PREFIX + f.name] = text
        out.update({MINI_PREFIX + k: v for k, v in self.extra.items()})
        return out

    @classmethod
    def from_params(cls, path: Path, params: dict[str, str]) -> MiniSpec:
        """Read the spec from an ego's params; :class:`ScenarioError` names what is wrong."""
        mine = {k[len(MINI_PREFIX) :]: v for k, v in params.items() if k.startswith(MINI_PREFIX)}
        where = '<vehicle id="ego"> (defix.mini.* params)'
        for required in ("failure", "spot_progress_m", "pass_progress_m"):
            if required not in mine:
                raise ScenarioError(
                    path, where, f'a <param key="{MINI_PREFIX}{required}"> (a mini-scenario)'
                )
        known = {f.name: f for f in fields(cls) if f.name != "extra"}
        kwargs: dict[str, object] = {}
        extra: dict[str, str] = {}
        for name, raw in mine.items():
            f = known.get(name)
            if f is None:
                extra[name] = raw
                continue
            default = f.default
            try:
                if isinstance(default, bool):
                    value: object = raw.lower() in ("1", "true", "yes")
                elif isinstance(default, int):
                    value = int(raw)
                elif isinstance(default, float) or name in ("spot_progress_m", "pass_progress_m"):
                    value = float(raw)
                    if not math.isfinite(float(value)) and name not in ("spot_x", "spot_y"):
                        raise ValueError("not finite")
                elif isinstance(default, tuple):
                    value = tuple(s.strip() for s in raw.split(",") if s.strip())
                else:
                    value = raw
            except ValueError as exc:
                raise ScenarioError(
                    path, where, f"{MINI_PREFIX}{name}: a {type(default).__name__}, got {raw!r}"
                ) from exc
            kwargs[name] = value
        spec = cls(**kwargs, extra=extra)  # type: ignore[arg-type]
        if not 0.0 <= spec.start_min_m <= spec.start_max_m:
            raise ScenarioError(
                path,
                where,
                f"0 <= {MINI_PREFIX}start_min_m <= {MINI_PREFIX}start_max_m, got "
                f"{spec.start_min_m} and {spec.start_max_m}",
            )
        if spec.max_steps < 1:
            raise ScenarioError(path, where, f"{MINI_PREFIX}max_steps >= 1, got {spec.max_steps}")
        if spec.start_speed_mps < 0.0:
            raise ScenarioError(
                path, where, f"{MINI_PREFIX}start_speed_mps >= 0, got {spec.start_speed_mps}"
            )
        if spec.back_on_route_m <= 0.0:
            raise ScenarioError(
                path, where, f"{MINI_PREFIX}back_on_route_m > 0, got {spec.back_on_route_m}"
            )
        unknown = [t for t in (spec.failure, *spec.forbid) if t not in INFRACTION_TYPES]
        if unknown:
            raise ScenarioError(
                path,
                where,
                f"{MINI_PREFIX}failure and {MINI_PREFIX}forbid naming infraction types "
                f"({', '.join(sorted(INFRACTION_TYPES))}), got {unknown[0]!r}",
            )
        if spec.pass_progress_m <= spec.spot_progress_m - spec.start_min_m:
            raise ScenarioError(
                path,
                where,
                f"{MINI_PREFIX}pass_progress_m ahead of the start, got {spec.pass_progress_m}",
            )
        if spec.stop_line_progress_m <= spec.pass_progress_m:  # False for nan (none)
            raise ScenarioError(
                path,
                where,
                f"{MINI_PREFIX}stop_line_progress_m past {MINI_PREFIX}pass_progress_m "
                f"({spec.pass_progress_m}), got {spec.stop_line_progress_m}",
            )
        return spec


def check_against_route(spec: MiniSpec, scenario: Scenario, route_length_m: float) -> None:
    """Check a mini's params against its own file and route; :class:`ScenarioError` if off.

    The spot and the success line must lie on the route (a spot past the route's end started
    the ego off the road, ending the episode at step 0 as ``off_road``), and the scenario
    actor a mini names must be one of the file's actors, of the kind it says.
    """
    where = '<vehicle id="ego"> (defix.mini.* params)'
    if not 0.0 <= spec.spot_progress_m <= route_length_m:
        raise ScenarioError(
            scenario.path,
            where,
            f"{MINI_PREFIX}spot_progress_m on the route [0, {route_length_m:.1f}] m, got "
            f"{spec.spot_progress_m}",
        )
    if spec.pass_progress_m > route_length_m:
        raise ScenarioError(
            scenario.path,
            where,
            f"{MINI_PREFIX}pass_progress_m on the route (<= {route_length_m:.1f} m), got "
            f"{spec.pass_progress_m}",
        )
    if spec.actor:
        actor = next((a for a in scenario.actors if a.actor_id == spec.actor), None)
        if actor is None:
            raise ScenarioError(
                scenario.path,
                where,
                f"{MINI_PREFIX}actor naming a scenario actor of the file, {spec.actor!r} is not "
                f"one (actors: {', '.join(a.actor_id for a in scenario.actors) or 'none'})",
            )
        if spec.scenario_kind not in ("background", actor.kind):
            raise ScenarioError(
                scenario.path,
                where,
                f"{MINI_PREFIX}scenario_kind {actor.kind!r} (the kind of {spec.actor!r}), "
                f"got {spec.scenario_kind!r}",
            )


def seeded_start(spec: MiniSpec, seed: int) -> float:
    """The start arc length [m] ``evaluate`` uses for a mini-scenario and seed (reproducible)."""
    import numpy as np

    lo, hi = spec.start_range_m()
    return float(np.random.default_rng(seed).uniform(lo, hi))


def mini_outcome(
    spec: MiniSpec,
    progress_m: float,
    distance_to_route_m: float,
    collided: bool,
    new_events: list[str],
    off_road: bool = False,
    front_m: float = math.inf,
    standing_at_red: bool = False,
) -> str:
    """How a mini-scenario episode ends at this step: ``""`` (goes on) or the termination.

    A collision of any kind ends it (its infraction type, a failure); so does leaving the road
    (``off_road``: over a sidewalk or verge, which a pass through the opposite lane never needs)
    and an infraction the spec forbids; ``"success"`` once the ego's centre is past
    ``pass_progress_m`` and within ``back_on_route_m`` of its route, and, where the spec has a
    stop line just past that, once the ego's front (``front_m``, route arc length) is over it
    too or the ego stands before it at red or yellow (``standing_at_red``).
    """
    for event in new_events:
        if event.startswith("collision") or event in spec.forbid:
            return event
    if collided:
        return "collision"
    if off_road:
        return "off_road"
    if progress_m >= spec.pass_progress_m and distance_to_route_m <= spec.back_on_route_m:
        if front_m < spec.stop_line_progress_m and not standing_at_red:
            return ""  # past the actor, not yet past (or held at) the light after it
        return "success"
    return ""


def mini_spec(scenario: Scenario) -> MiniSpec | None:
    """The mini-scenario spec of a scenario (``None``: an ordinary route file)."""
    if not any(k.startswith(MINI_PREFIX) for k in scenario.ego_params):
        return None
    return MiniSpec.from_params(scenario.path, scenario.ego_params)
