"""Detect: failures mined from evaluation logs, grouped, and rebuilt as mini-scenarios.

``mine(runs, out)`` reads every MCAP log under the given evaluation directories (``evaluate``'s
``DIR/logs/*.mcap``; damaged files are read up to the break and said so), extracts each failure
(collisions with vehicles, walkers and static objects, red lights, agent blocked, route
deviation, route timeout), and groups the same failure across seeds and agents:

* caused by a scenario actor (the collided actor, or a blocked ego's root cause): the same
  infraction type, route and actor;
* otherwise: the same infraction type within :data:`SPOT_RADIUS_M` of an earlier one.

Each group becomes one mini-scenario (``sim/mini_scenario.py``): the original scenario file with
``defix.mini.*`` params on the ego saying where the failure happened, where an episode starts and
what counts as fixing it; two groups that rebuild the same drive (:func:`same_situation`: a
collision with a stuck car and the blocked end standing against it) share one file.
``OUT/failures.json`` ranks the groups (most frequent first).

Starting points, as in the paper: for a failure at standstill (blocked behind, or driven into, a
stuck car or an obstacle) the ego starts a random 3-10 m at rest before where a braking agent
stands, ``CONTACT_STANDOFF_M`` of bumper gap behind the actor (farther back than the spot by what
the ego's gap there lacks of it: a collision's contact, or the IL agent standing against a stuck
car, moves the range back 5 m; with no reverse action a pass needs that room); for a failure
a triggered actor causes (a red-light runner, a jaywalker, a braking leader, an oncoming car) it
starts far enough before the spot for the actor's trigger to fire as it did, at cruise speed.
"""

from __future__ import annotations

import logging
import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import TYPE_CHECKING, Any

from defix_sumo.io_utils import atomic_write_json, relative_within
from defix_sumo.sim.mini_scenario import DEFAULT_MAX_STEPS, MINI_PREFIX, MiniSpec
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
from defix_sumo.sim.scenario_xml import ScenarioError, write_scenario_file
from defix_sumo.sim.surroundings import Surroundings
from defix_sumo.sim.surroundings_file import (
    META_PREFIX,
    SIGNAL_PARAM_PREFIX,
    SURROUNDING_ROLE,
    fit_to_network,
    to_elements,
)
from defix_sumo.stage2.follower_room import start_with_follower_room

if TYPE_CHECKING:
    from defix_sumo.sim.network import NetworkMap, RouteGeometry
    from defix_sumo.sim.scenario_model import EgoSpec

logger = logging.getLogger(__name__)

FAILURE_TYPES = (
    "collision_vehicle",
    "collision_pedestrian",
    "collision_static",
    "red_light",
    "agent_blocked",
    "route_deviation",
    "route_timeout",
)
"""Infraction types that are failures worth fixing (``outside_lanes`` is a score, not one)."""

SPOT_RADIUS_M = 5.0
"""Failures without a scenario actor within this distance of each other are one group [m]."""
PASS_MARGIN_M = 15.0
"""Success: the ego's centre this far past the failure (past the stuck actor's front) [m]."""
TRIGGER_DEFAULTS_M = {
    k.name: k.trigger_default_m for k in SCENARIO_KINDS.values() if k.trigger_default_m is not None
}
"""Default trigger distances of the triggered kinds (their registry entries), when a log's
actor description carries none [m]."""
TRIGGER_LEAD_M = (10.0, 20.0)
"""A triggered actor's mini-scenario starts this much farther than its trigger distance before
the spot [m] (min, max): the trigger fires on the way, as it did."""
TRIGGERED_START_SPEED_MPS = 7.0
"""Start speed before a triggered actor's spot [m/s] (the cruise speed the ego arrived at)."""


@dataclass(slots=True)
class Occurrence:
    """One failure in one log."""

    type: str
    log: str
    time_s: float
    route_id: str
    route_file: str
    net_file: str
    route_set: str
    agent: str
    seed: int
    x: float
    y: float
    progress_m: float
    actor: str
    """The scenario actor that caused it (``""``: none)."""
    scenario_kind: str
    actor_distance_m: float = math.nan
    """Ego centre → actor centre at the failure [m]."""
    actor_length_m: float = math.nan
    ego_length_m: float = math.nan
    trigger_m: float = math.nan


@dataclass(slots=True)
class FailureGroup:
    """The same failure across seeds and agents, and the mini-scenario rebuilt from it."""

    group: str
    type: str
    scenario_kind: str
    actor: str
    occurrences: list[Occurrence] = field(default_factory=list)
    mini_scenario: str = ""
    shares_mini_with: str = ""
    """The group whose mini-scenario this one re-uses (``""``: its own file). Set when both
    rebuild the same situation: the IL agent drives into a stuck car and then stands against it
    until the blocked clock ends the route, one drive with two failures of the same actor."""

    def to_json(self) -> dict[str, Any]:
        """The ``failures.json`` entry."""
        occ = self.occurrences
        return {
            "group": self.group,
            "kind": self.type,
            "scenario_kind": self.scenario_kind,
            "actor": self.actor,
            "count": len(occ),
            "routes": sorted({o.route_id for o in occ}),
            "seeds": sorted({o.seed for o in occ}),
            "agents": sorted({o.agent for o in occ}),
            "spot": {"x": round(occ[0].x, 2), "y": round(occ[0].y, 2)},
            "occurrences": [
                {
                    "log": o.log,
                    "time_s": round(o.time_s, 3),
                    "route": o.route_id,
                    "seed": o.seed,
                    "agent": o.agent,
                }
                for o in occ
            ],
            "mini_scenario": self.mini_scenario,
            "shares_mini_with": self.shares_mini_with,
        }


@dataclass(slots=True)
class MineResult:
    """What ``mine`` found and wrote."""

    groups: list[FailureGroup]
    logs_read: int
    skipped: list[str]
    """Human-readable notes: files that could not be read (or only in part)."""
    out_dir: Path


def _num(value: Any, default: float = math.nan) -> float:
    try:
        out = float(value)
    except (TypeError, ValueError):
        return default
    return out if math.isfinite(out) else default


def _cause(inf: dict[str, Any]) -> tuple[str, str, dict[str, Any] | None]:
    """(actor id, scenario kind, actor state) of the scenario actor behind an infraction."""
    details = inf.get("details") or {}
    root = details.get("root_cause")
    if isinstance(root, dict) and root.get("role") in SCENARIO_KINDS:
        return str(root.get("id", "")), str(root.get("role")), root
    actor = details.get("scenario_actor")
    kind = str(details.get("scenario_kind") or "background")
    if isinstance(actor, dict) and kind != "background":
        state = details.get("other_state") if isinstance(details.get("other_state"), dict) else None
        return str(actor.get("id", "")), str(actor.get("kind", kind)), state
    return "", "background", None


def read_failures(log_path: Path) -> tuple[list[Occurrence], list[str]]:
    """The failures of one log, and notes on what could not be read."""
    from defix_sumo.record.reader import LogReadError, read_log, recorded_path

    notes: list[str] = []
    try:
        log = read_log(log_path, topics=("/route_info", "/infractions"))
    except LogReadError as exc:
        return [], [f"{log_path}: skipped ({exc})"]
    if log.skipped:
        notes.append(f"{log_path}: read in part ({'; '.join(log.skipped)})")
    info = log.route_info
    if not info:
        notes.append(f"{log_path}: skipped (no /route_info message: not an episode log)")
        return [], notes
    name = str(log_path)
    out: list[Occurrence] = []
    for inf in log.infractions:
        kind = inf.get("type")
        if kind not in FAILURE_TYPES:
            continue
        details = inf.get("details") or {}
        actor, scenario_kind, state = _cause(inf)
        raw_ego = details.get("ego")
        ego: dict[str, Any] = raw_ego if isinstance(raw_ego, dict) else {}
        ex, ey = _num(ego.get("x"), _num(inf.get("x"))), _num(ego.get("y"), _num(inf.get("y")))
        occ = Occurrence(
            type=str(kind),
            log=name,
            time_s=_num(inf.get("time_s"), 0.0),
            route_id=str(info.get("route_id", "")),
            route_file=recorded_path(info.get("route_file"), log_path),
            net_file=recorded_path(info.get("net_file"), log_path),
            route_set=str(info.get("route_set", "")),
            agent=str(info.get("agent", "")),
            seed=int(_num(info.get("seed"), 0.0)),
            x=ex,
            y=ey,
            progress_m=_num(details.get("route_progress_m"), 0.0),
            actor=actor,
            scenario_kind=scenario_kind,
        )
        if state:
            occ.actor_distance_m = math.hypot(_num(state.get("x")) - ex, _num(state.get("y")) - ey)
            occ.actor_length_m = _num(state.get("length"))
            occ.ego_length_m = _num(ego.get("length"))
        described = details.get("scenario_actor")
        if isinstance(described, dict):
            occ.trigger_m = _num((described.get("params") or {}).get("trigger_m"))
        out.append(occ)
    return out, notes


def group_failures(occurrences: Iterable[Occurrence]) -> list[FailureGroup]:
    """Group the same failure (see the module docs), most frequent first, ids stable."""
    groups: list[FailureGroup] = []
    by_actor: dict[tuple[str, str, str], FailureGroup] = {}
    for occ in sorted(occurrences, key=lambda o: (o.route_id, o.seed, o.agent, o.time_s, o.type)):
        if occ.actor:
            key = (occ.type, occ.route_id, occ.actor)
            g = by_actor.get(key)
            if g is None:
                g = by_actor[key] = FailureGroup("", occ.type, occ.scenario_kind, occ.actor)
                groups.append(g)
            g.occurrences.append(occ)
            continue
        near = next(
            (
                g
                for g in groups
                if not g.actor
                and g.type == occ.type
                and math.hypot(g.occurrences[0].x - occ.x, g.occurrences[0].y - occ.y)
                <= SPOT_RADIUS_M
            ),
            None,
        )
        if near is None:
            near = FailureGroup("", occ.type, occ.scenario_kind, "")
            groups.append(near)
        near.occurrences.append(occ)
    groups.sort(key=lambda g: (-len(g.occurrences), g.type, g.occurrences[0].route_id, g.actor))
    for i, g in enumerate(groups):
        first = g.occurrences[0]
        who = g.actor or f"{first.x:.0f}_{first.y:.0f}"
        g.group = f"f{i:03d}_{g.type}_{first.route_id}_{who}".replace("/", "_")
    return groups


LIMIT_SLACK = 1.5
"""Episode limit = this × the cruise-speed time from the farthest start to success."""
STEP_S = 0.05
"""Simulation step [s] (the episode default) for the limit in steps."""
STANDSTILL_START_M = (3.0, 10.0)
"""Start range before a failure at standstill [m] (the paper's)."""
CONTACT_STANDOFF_M = 5.0
"""The bumper gap behind a stuck actor a standstill mini-scenario's start range is measured from
[m] (the autopilot stops 4-6 m behind a stuck car). The action set has no reverse, and a
full-lock lane change needs a 4 m gap to clear a car ahead (swept on the bundled
mini-scenario: 4.1 m passes, 3.1 m collides; on the `short` stuck-car minis a scripted lane-left
pass started 3.4 m before a contact spot collided in 24 of 24 episodes, from 4.2 m it passed).
The IL agent creeps into a stuck car and stands in contact, so "3-10 m before where it stood"
put 1 held-out start in 5 where no action could pass: the range is moved back by what the gap
at the spot lacks of this."""


def standstill_standoff_m(occ: Occurrence) -> float:
    """How much farther back than the spot a standstill start range begins [m].

    ``CONTACT_STANDOFF_M`` minus the bumper gap the ego had to the actor at the failure (0 when
    it stood that far back already); a collision's spot is a contact (gap 0). Unknown
    geometry: the full standoff for a collision, none for a blocked ego.
    """
    if occ.type.startswith("collision"):
        return CONTACT_STANDOFF_M
    lengths = (occ.actor_distance_m, occ.actor_length_m, occ.ego_length_m)
    if not all(math.isfinite(v) for v in lengths):
        return 0.0
    gap = occ.actor_distance_m - 0.5 * (occ.actor_length_m + occ.ego_length_m)
    return min(CONTACT_STANDOFF_M, max(0.0, CONTACT_STANDOFF_M - gap))


def mini_spec_for(group: FailureGroup) -> MiniSpec:
    """Where a group's mini-scenario starts and what fixing it means (module docs)."""
    occ = group.occurrences[0]
    spot = occ.progress_m
    forbid: tuple[str, ...] = ("red_light",) if group.type == "red_light" else ()
    if group.scenario_kind in TRIGGER_DEFAULTS_M:
        trigger = (
            occ.trigger_m
            if math.isfinite(occ.trigger_m)
            else TRIGGER_DEFAULTS_M[group.scenario_kind]
        )
        lo, hi = TRIGGER_LEAD_M
        start_min, start_max = trigger + lo, trigger + hi
        start_speed = TRIGGERED_START_SPEED_MPS
        passed = spot + PASS_MARGIN_M
    else:
        # 3-10 m before where a braking agent stands behind the actor, not before a contact
        standoff = round(standstill_standoff_m(occ), 2)
        start_min = STANDSTILL_START_M[0] + standoff
        start_max = STANDSTILL_START_M[1] + standoff
        start_speed = 0.0
        ahead = occ.actor_distance_m if math.isfinite(occ.actor_distance_m) else 0.0
        half = 0.5 * occ.actor_length_m if math.isfinite(occ.actor_length_m) else 0.0
        passed = spot + ahead + half + PASS_MARGIN_M
    return MiniSpec(
        max_steps=episode_limit(start_max, passed - spot, _yield_s(group.scenario_kind)),
        failure=group.type,
        spot_progress_m=round(spot, 2),
        pass_progress_m=round(passed, 2),
        scenario_kind=group.scenario_kind,
        actor=group.actor,
        start_min_m=start_min,
        start_max_m=start_max,
        start_speed_mps=start_speed,
        forbid=forbid,
        spot_x=round(occ.x, 2),
        spot_y=round(occ.y, 2),
        source_log=occ.log,
        source_time_s=round(occ.time_s, 3),
        group=group.group,
    )


def episode_limit(start_max_m: float, past_spot_m: float, yield_s: float = 0.0) -> int:
    """The paper's 250 steps, or more when the drive to success needs more at cruise speed.

    A triggered actor's mini-scenario starts up to 65 m before the spot at 7 m/s and succeeds
    15 m past it: 80 m, 11.4 s of the 12.5 s the paper's limit gives, so one brake for the
    red-light runner timed the episode out (66 of 80 held-out RL episodes ended so). The limit
    is ``LIMIT_SLACK`` times the time to cover the distance at cruise speed, plus ``yield_s``
    (the kind's :attr:`~defix_sumo.sim.scenario_kinds.ScenarioKind.yield_s`: the time its actor
    may rightly hold the ego up), at least 250.
    """
    needed_s = LIMIT_SLACK * (start_max_m + past_spot_m) / TRIGGERED_START_SPEED_MPS + yield_s
    return max(DEFAULT_MAX_STEPS, math.ceil(round(needed_s / STEP_S, 6)))


STOP_LINE_REACH_M = 30.0
"""A stop line at most this far past the success line belongs to the mini [m]: about 4 s at the
7 m/s the ego drives off at, while its actor is still in the raster and the classifier still
hands the policy the wheel (`short`'s `f006`: 11 m, `f023` and `f044`: 26 m; the static-obstacle
training minis' next lights lie 41-86 m on)."""


def through_stop_line(
    spec: MiniSpec, stop_lines_m: Iterable[float], yield_s: float = 0.0
) -> MiniSpec:
    """``spec`` with the first stop line within reach past its success line, if there is one.

    A pass that then runs the red light there has traded one failure for another (docs/results.md,
    "Red lights just past the success line"), so the mini holds that light
    (``defix.mini.stop_line_progress_m``): it forbids red lights and succeeds once the ego's front
    is over the line or the ego stands before it at red or yellow
    (:func:`defix_sumo.sim.mini_scenario.mini_outcome`).

    ``stop_lines_m``: the route's stop lines (arc lengths [m], as the world's route geometry
    gives them). The episode limit grows to cover the drive to that line
    (:func:`episode_limit`, ``yield_s`` as there). A spec whose route has
    no line in reach gets none (a site mini copies its source's params from another route).
    """
    reach = (spec.pass_progress_m, spec.pass_progress_m + STOP_LINE_REACH_M)
    ahead = [s for s in stop_lines_m if reach[0] < s <= reach[1]]
    if not ahead:
        return replace(spec, stop_line_progress_m=math.nan)
    line = round(min(ahead), 2)
    needed = episode_limit(spec.start_max_m, line - spec.spot_progress_m, yield_s)
    forbid = spec.forbid if "red_light" in spec.forbid else (*spec.forbid, "red_light")
    return replace(
        spec, stop_line_progress_m=line, forbid=forbid, max_steps=max(spec.max_steps, needed)
    )


def spec_through_stop_line(spec: MiniSpec, ego: EgoSpec, network: NetworkMap) -> MiniSpec:
    """:func:`through_stop_line` on the stop lines of ``ego``'s route, as the world sees them."""
    return _through_route_stop_line(spec, network.route_geometry(ego.edges, ego.depart_lane))


def _through_route_stop_line(spec: MiniSpec, route: RouteGeometry) -> MiniSpec:
    stop_lines = (s.s_m for s in route.stop_lines)
    return through_stop_line(spec, stop_lines, _yield_s(spec.scenario_kind))


def _yield_s(scenario_kind: str) -> float:
    kind = SCENARIO_KINDS.get(scenario_kind)
    return kind.yield_s if kind is not None else 0.0


def write_mini_scenario(
    route_file: Path,
    spec: MiniSpec,
    out: Path,
    route_id: str,
    surroundings: Surroundings | None = None,
) -> Path:
    """The original scenario file with the mini-scenario params on its ego, written to ``out``.

    Existing ``defix.mini.*`` params and surroundings are replaced; the rest of the file
    (actors, traffic, vTypes) is kept, so the failure's situation is the original one; with
    ``surroundings``, the actors and signals around the ego when the mini starts are added
    (:mod:`defix_sumo.sim.surroundings_file`).
    """
    try:
        tree = ET.parse(route_file)
    except (OSError, ET.ParseError) as exc:
        raise ScenarioError(route_file, "file", f"a readable scenario file ({exc})") from exc
    root = tree.getroot()
    ego = next(
        (
            v
            for v in root.iter("vehicle")
            if any(
                p.get("key") == "defix.role" and p.get("value") == "ego" for p in v.iter("param")
            )
        ),
        None,
    )
    if ego is None:
        raise ScenarioError(route_file, root.tag, 'a <vehicle> with defix.role "ego"')
    for p in list(ego.findall("param")):
        key = p.get("key", "")
        if key.startswith(MINI_PREFIX) or key == "defix.route_id":
            ego.remove(p)
    ET.SubElement(ego, "param", {"key": "defix.route_id", "value": route_id})
    for key, value in spec.to_params().items():
        ET.SubElement(ego, "param", {"key": key, "value": value})
    for el in list(root):
        key = el.get("key", "") if el.tag == "param" else ""
        role = next((p.get("value") for p in el.iter("param") if p.get("key") == "defix.role"), "")
        if key.startswith((META_PREFIX, SIGNAL_PARAM_PREFIX)) or role == SURROUNDING_ROLE:
            root.remove(el)
    if surroundings is not None:
        root.extend(to_elements(surroundings))
    for key in [k for k in root.attrib if k.startswith(XSI)]:
        del root.attrib[key]  # a mini's top-level surroundings params are beyond SUMO's schema
    comment = (
        f"mini-scenario mined by defix_sumo.stage2.mine from {spec.source_log} "
        f"(t={spec.source_time_s} s): {spec.failure}"
        f"{' at ' + spec.actor if spec.actor else ''}; edit freely (docs/scenarios.md)"
    )
    return write_scenario_file(out, root, comment)


XSI = "{http://www.w3.org/2001/XMLSchema-instance}"
"""The schema-instance namespace, as ElementTree spells its attributes."""

SAME_SITUATION_M = 1.0
"""Two groups' mini-scenarios whose start ranges and success lines lie this close along the
same route, behind the same actor, are one situation and share a file [m]."""


def same_situation(a: MiniSpec, b: MiniSpec, route_a: Path, route_b: Path) -> bool:
    """Whether two mini-scenarios re-create the same drive (only their metadata differ).

    The same route file, scenario actor and kind, start speed, rules and step limit, and
    absolute start windows and success lines within :data:`SAME_SITUATION_M`. Without it a
    stuck car the IL agent drove into and then stood against was mined as two files whose every
    seeded episode is identical: 13 of the 17 stuck cars of the held-out ``short`` set counted
    twice in a success rate, and 14 of the 22 training cars were drawn twice as often.
    """
    if not a.actor or (route_a.resolve(), a.actor, a.scenario_kind) != (
        route_b.resolve(),
        b.actor,
        b.scenario_kind,
    ):
        return False
    rules = ("start_speed_mps", "forbid", "max_steps", "back_on_route_m")
    if any(getattr(a, r) != getattr(b, r) for r in rules):
        return False

    def lines(m: MiniSpec) -> tuple[float, float, float]:  # along the route [m]
        return (
            m.spot_progress_m - m.start_max_m,
            m.spot_progress_m - m.start_min_m,
            m.pass_progress_m,
        )

    return all(abs(x - y) <= SAME_SITUATION_M for x, y in zip(lines(a), lines(b), strict=True))


def start_snapshot(log_path: Path, spec: MiniSpec, failure_time_s: float) -> Surroundings | None:
    """The logged surroundings at the moment the mini starts (``None``: the log has none).

    The moment is the last snapshot, no later than the failure, at which the logged ego was
    still behind the middle of the mini's start range: where the mini puts its ego, give or take
    half the range and one snapshot interval.
    """
    from defix_sumo.record.reader import LogReadError, read_log

    try:
        log = read_log(log_path, topics=("/surroundings",))
    except LogReadError:
        return None
    snapshots = [m for _, m in log.topic("/surroundings")]
    if not snapshots:
        return None
    lo, hi = spec.start_range_m()
    target = 0.5 * (lo + hi)
    chosen = snapshots[0]
    for msg in snapshots:
        if float(msg["time_s"]) > failure_time_s + 1e-6:
            break
        if float(msg["ego_progress_m"]) <= target:
            chosen = msg
    try:
        return Surroundings.from_json(chosen)
    except (KeyError, TypeError, ValueError) as exc:
        logger.warning("%s: a /surroundings message is malformed (%s)", log_path, exc)
        return None


def find_network(recorded: Path) -> Path | None:
    """The network a log names, or its namesake in this checkout's ``networks/``."""
    from defix_sumo.resources import project_root

    if recorded.is_file():
        return recorded
    bundled = project_root() / "networks" / recorded.name
    return bundled if recorded.name and bundled.is_file() else None


def _network_for(occ: Occurrence, cache: dict[str, NetworkMap | None]) -> NetworkMap | None:
    """The loaded network of an occurrence's log (one load per file)."""
    from defix_sumo.sim.network import NetworkError, NetworkMap

    if occ.net_file not in cache:
        path = find_network(Path(occ.net_file))
        try:
            cache[occ.net_file] = NetworkMap(path) if path is not None else None
        except NetworkError as exc:
            logger.warning("%s", exc)
            cache[occ.net_file] = None
    return cache[occ.net_file]


def _route_of(route_file: Path, network: NetworkMap) -> tuple[EgoSpec, RouteGeometry] | None:
    """The ego of a mined drive's route file and its route as the world lays it out.

    Read once per mini for its success line, its light and its starts; ``None`` when the file
    does not read (``_check_mini`` names what is wrong with it).
    """
    from defix_sumo.sim.scenario_file import load_scenario

    try:
        ego = load_scenario(route_file, network).ego
    except ScenarioError:
        return None
    return ego, network.route_geometry(ego.edges, ego.depart_lane)


def _lines_on_route(
    spec: MiniSpec, route: tuple[EgoSpec, RouteGeometry], network: NetworkMap
) -> MiniSpec:
    """The spec with its success line on the route, and the stop line just past it if any.

    A stuck car within ``PASS_MARGIN_M`` of the route's end put the line beyond it, and the
    mini was refused (one of the 12 quick-loop training routes' five stuck cars, 2026-12-18):
    the route ends there, so reaching its end past the car is the pass. A red light just past
    the line is part of the mini (:func:`through_stop_line`).
    """
    ego, geometry = route
    length = network.route_length(ego.edges)
    if spec.pass_progress_m > length:
        spec = replace(spec, pass_progress_m=math.floor(length * 100.0) / 100.0)
    return _through_route_stop_line(spec, geometry)


def _check_mini(path: Path, network: NetworkMap | None) -> str:
    """Why a written mini cannot run (``""``: it can), read as every consumer reads it."""
    from defix_sumo.sim.mini_scenario import mini_spec
    from defix_sumo.sim.scenario_file import load_scenario

    try:
        mini_spec(load_scenario(path, network))
    except ScenarioError as exc:
        return f"{path.name}: no mini-scenario ({exc})"
    return ""


def _logs(runs: Iterable[Path]) -> list[Path]:
    from defix_sumo.resources import ResourceError

    files: list[Path] = []
    for run in runs:
        run = Path(run)
        if not run.exists():
            raise ResourceError(f"{run}: no such evaluation directory or log file")
        if run.is_file():
            files.append(run)
        elif (run / "logs").is_dir():
            files.extend(sorted((run / "logs").glob("*.mcap")))
        else:
            files.extend(sorted(run.rglob("*.mcap")))
    return files


def find_route_file(recorded: Path) -> Path | None:
    """The scenario file a log names, or its namesake in this checkout's bundled route sets.

    Logs store the absolute path of the file they ran; an evaluation made in another checkout
    (or copied from another machine) names a path that does not exist here, while the bundled
    ``routes/<set>/<file>`` it came from does.
    """
    from defix_sumo.resources import project_root

    if recorded.is_file():
        return recorded
    bundled = project_root() / "routes" / recorded.parent.name / recorded.name
    return bundled if recorded.name and bundled.is_file() else None


def mine(
    runs: Iterable[Path],
    out_dir: Path,
    scenario_kinds: Iterable[str] | None = None,
    source_root: Path | None = None,
) -> MineResult:
    """Mine every log of ``runs`` and write the mini-scenarios and ``failures.json``.

    ``scenario_kinds``: keep only the groups a scenario of these kinds caused (e.g. the
    stuck-vehicle failures one RL policy is trained on); ``None`` keeps every group.
    ``source_root``: the minis name their source log relative to it (default: the working
    directory; see :func:`defix_sumo.io_utils.relative_within`: a shipped mini must not
    carry the directory layout of the machine that mined it).
    """
    out_dir = Path(out_dir)
    runs = [Path(r) for r in runs]
    occurrences: list[Occurrence] = []
    skipped: list[str] = []
    logs = _logs(runs)  # a missing run stops here, before the out directory exists
    out_dir.mkdir(parents=True, exist_ok=True)
    for path in logs:
        found, notes = read_failures(path)
        occurrences.extend(found)
        skipped.extend(notes)
    groups = group_failures(occurrences)
    kinds = None if scenario_kinds is None else sorted(set(scenario_kinds))
    if kinds is not None:
        groups = [g for g in groups if g.scenario_kind in kinds]
    written: list[tuple[FailureGroup, MiniSpec, Path]] = []
    networks: dict[str, NetworkMap | None] = {}
    for g in groups:
        occ = g.occurrences[0]
        route_file = find_route_file(Path(occ.route_file))
        if route_file is None:
            skipped.append(f"{g.group}: no mini-scenario (route file {occ.route_file} not found)")
            continue
        spec = replace(mini_spec_for(g), source_log=relative_within(occ.log, source_root))
        network = _network_for(occ, networks)
        route = _route_of(route_file, network) if network is not None else None
        if route is not None and network is not None:
            spec = _lines_on_route(spec, route, network)
        twin = next((w for w, ws, wr in written if same_situation(ws, spec, wr, route_file)), None)
        if twin is not None:
            # the same drive as a more frequent group's file: one mini-scenario, two groups
            g.mini_scenario, g.shares_mini_with = twin.mini_scenario, twin.group
            continue
        target = out_dir / f"{g.group}.rou.xml"
        situation = spec  # what the next groups are matched against (before any narrowing)
        around = start_snapshot(Path(occ.log), spec, occ.time_s)
        if around is None:
            skipped.append(f"{g.group}: its log has no /surroundings; the mini draws fresh traffic")
        if around is not None and network is not None:
            around, misfits = fit_to_network(around, network, f"{target.name}")
            skipped.extend(misfits)
            skipped.extend(f"{target.name}: {why}" for why in around.skipped)
        if around is not None and route is not None:
            # starts that leave the logged cars behind them room to stop (stage2/follower_room)
            spec, tight = start_with_follower_room(spec, around, route[1], route[0].length_m)
            skipped.extend(f"{target.name}: {why}" for why in tight)
        write_mini_scenario(route_file, spec, target, f"mini_{g.group}", around)
        problem = _check_mini(target, network)
        if problem:
            # never a crash later in train-rl or loop: the group is named here, without a mini
            logger.error("%s", problem)
            skipped.append(problem)
            target.unlink(missing_ok=True)
            continue
        g.mini_scenario = target.name
        written.append((g, situation, route_file))
    atomic_write_json(
        out_dir / "failures.json",
        {
            "runs": [str(r) for r in runs],
            "scenario_kinds": kinds,
            "logs_read": len(logs),
            "skipped": skipped,
            "groups": [g.to_json() for g in groups],
        },
    )
    return MineResult(groups, len(logs), skipped, out_dir)
