"""The scenario kinds: one registry entry each, holding everything the project knows of a kind.

Every module that treats kinds differently derives from an entry here rather than naming kinds
in an if/elif chain: the scenario reader (the element and its ``defix.*`` params), the director
(the adversary class that plays it), the network checks (where the actor must stand relative to
the ego's route: its ``anchor``), the route-set generator (its weight and site finder), mining
(its trigger default, whether it blocks the lane for good), the scenario export (its bundled
vType, what must still lie ahead) and Table II (its column). Adding a kind is one entry, its
adversary class and its docs (``docs/scenarios.md``); :func:`register_kind` adds one at run time.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from functools import partial
from typing import Literal

from defix_sumo.sim import adversaries, kind_sites
from defix_sumo.sim.kind_sites import Route, Site, Town

Anchor = Literal["lane", "junction", "crosswalk"]
"""Where a kind's actor meets the ego: ``lane``, on an edge of the ego's route (its first edge);
``junction``, at ``defix.junction``, a junction the ego passes, coming from one of its incoming
edges; ``crosswalk``, over ``defix.cross_edge``, an edge of the ego's route that it walks."""

SiteFinder = Callable[[Town, Route, str, str], list[Site]]
"""(town, route, kind name, vType id) → every spot on the route the kind fits."""


@dataclass(frozen=True, slots=True)
class ParamSpec:
    """One numeric ``defix.*`` param of a scenario kind."""

    default: float | None
    """None = required."""
    minimum: float = 0.0
    timing: bool = False
    """The param sets the actor's speed or timing (not where it stands): a training variation of
    a mined mini draws it anew (``stage2/mini_variations.py``)."""


@dataclass(frozen=True, slots=True)
class ScenarioKind:
    """Everything the project knows of one scenario kind."""

    name: str
    tag: Literal["vehicle", "person"]
    """The element its actor is written as."""
    director: type[adversaries.ActorDirector]
    """The adversary class that releases and plays it."""
    vtype: str
    """The vType id the generator and the export write for it (:data:`BUNDLED_VTYPES`, or the
    kind's own ``vtype_xml``)."""
    anchor: Anchor
    find_sites: SiteFinder
    authoring_weight: float
    """Relative share of the kind among the generated route sets' scenarios."""
    numeric: Mapping[str, ParamSpec] = field(default_factory=dict)
    text: tuple[str, ...] = ()
    """Required string params (node or edge ids)."""
    signalised: bool = False
    """The anchor junction must have a traffic light (a runner runs a red)."""
    blocks_lane: bool = False
    """Blocks the ego's lane for good: the expert waits behind it until the leaderboard's
    blocked timer ends the route (the reward's ξ term, the blocked attribution, the standing
    start of its minis and job scheduling key on this)."""
    arterial_share: float | None = None
    """Of its placements, the share drawn on multi-lane roads where the route offers both kinds
    (``None``: no preference); one-lane streets need the opposite lane to pass."""
    vtype_xml: str = ""
    """Its own ``<vType>`` element, for a vType not among :data:`BUNDLED_VTYPES`."""
    report_label: str = ""
    """Its column in Table II (the name when empty)."""
    yield_s: float = 0.0
    """How long its actor may hold the conflict point while the ego rightly waits for it [s].
    Added to its mined minis' episode limit (``stage2/mine.episode_limit``): a limit of the
    drive at cruise speed alone times out an ego that yields as the expert does."""

    @property
    def trigger_default_m(self) -> float | None:
        """Distance from the conflict point that releases it by default [m] (None: at start)."""
        spec = self.numeric.get("trigger_m")
        return None if spec is None else spec.default

    @property
    def column(self) -> str:
        """Its Table II column."""
        return self.report_label or self.name

    def sites(self, town: Town, route: Route) -> list[Site]:
        """Every spot on ``route`` this kind fits, each with its actor's element."""
        return self.find_sites(town, route, self.name, self.vtype)


BUNDLED_VTYPES = (
    '<vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0"/>',
    '<vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0"/>',
    '<vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0"'
    ' jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89"/>',
    '<vType id="obstacle_box" vClass="passenger" length="2.0" width="1.5" sigma="0"/>',
    '<vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50"/>',
)
"""The vTypes every generated or exported route file carries (the ego's first)."""

OBSTACLE_PARAMS = {"defix.length_m": "2.0", "defix.width_m": "1.5"}  # [m], as obstacle_box

SCENARIO_KINDS: dict[str, ScenarioKind] = {
    "stuck_vehicle": ScenarioKind(
        "stuck_vehicle",
        "vehicle",
        adversaries.StuckVehicle,
        "adversary_car",
        "lane",
        kind_sites.lane_sites,
        authoring_weight=3.0,  # the failures DeFIX's RL agents are trained to fix
        blocks_lane=True,
        arterial_share=0.35,
    ),
    "static_obstacle": ScenarioKind(
        "static_obstacle",
        "vehicle",
        adversaries.StaticObstacle,
        "obstacle_box",
        "lane",
        partial(kind_sites.lane_sites, params=OBSTACLE_PARAMS),
        authoring_weight=1.0,
        numeric={"length_m": ParamSpec(2.0, 0.1), "width_m": ParamSpec(1.5, 0.1)},
        blocks_lane=True,
    ),
    "red_light_runner": ScenarioKind(
        "red_light_runner",
        "vehicle",
        adversaries.RedLightRunner,
        "runner_car",
        "junction",
        partial(kind_sites.crossing_traffic_sites, speed_mps="12"),
        authoring_weight=2.0,
        numeric={
            "trigger_m": ParamSpec(45.0, 1.0, timing=True),
            "speed_mps": ParamSpec(12.0, 0.5, timing=True),
        },
        text=("junction",),
        signalised=True,
    ),
    "jaywalker": ScenarioKind(
        "jaywalker",
        "person",
        adversaries.Jaywalker,
        "jaywalker_ped",
        "crosswalk",
        kind_sites.crosswalk_sites,
        authoring_weight=1.5,
        numeric={
            "trigger_m": ParamSpec(25.0, 1.0, timing=True),
            "speed_mps": ParamSpec(1.6, 0.1, timing=True),
            "cross_pos_m": ParamSpec(-1.0, -1.0),
            "lead_time_s": ParamSpec(4.0, 0.0, timing=True),
        },
        text=("cross_edge",),
        # the walker's crossing: a two-lane street and its walking areas, ~12 m at the default
        # 1.6 m/s. Without it the privileged autopilot, which waits for the walker, passed 3 of
        # 50 held-out jaywalker mini starts in time (docs/results.md, "Jaywalkers: time to yield")
        yield_s=8.0,
    ),
    "leading_brake": ScenarioKind(
        "leading_brake",
        "vehicle",
        adversaries.LeadingBrake,
        "adversary_car",
        "lane",
        partial(kind_sites.lane_sites, span_edges=4),
        authoring_weight=1.0,
        numeric={
            "trigger_m": ParamSpec(20.0, 1.0, timing=True),
            "decel_mps2": ParamSpec(7.0, 0.5, timing=True),
        },
    ),
    "oncoming_left_turn": ScenarioKind(
        "oncoming_left_turn",
        "vehicle",
        adversaries.OncomingLeftTurn,
        "adversary_car",
        "junction",
        partial(kind_sites.oncoming_sites, speed_mps="11"),
        authoring_weight=1.0,
        numeric={
            "trigger_m": ParamSpec(40.0, 1.0, timing=True),
            "speed_mps": ParamSpec(11.0, 0.5, timing=True),
        },
        text=("junction",),
    ),
}
"""Kind name → its entry, in the order the loop breaks ties between kinds."""

_stuck_kinds: frozenset[str] | None = None


def stuck_kinds() -> frozenset[str]:
    """The kinds that block the ego's lane for good (``blocks_lane``), registered ones included.

    Kept between registry changes: the autopilot asks every step.
    """
    global _stuck_kinds
    if _stuck_kinds is None:
        _stuck_kinds = frozenset(k.name for k in SCENARIO_KINDS.values() if k.blocks_lane)
    return _stuck_kinds


def register_kind(kind: ScenarioKind) -> None:
    """Add ``kind`` to the registry (a new kind, or one a test or a plug-in defines)."""
    global _stuck_kinds
    if kind.name in SCENARIO_KINDS:
        raise ValueError(f"scenario kind {kind.name!r} is registered already")
    SCENARIO_KINDS[kind.name] = kind
    _stuck_kinds = None


def unregister_kind(name: str) -> None:
    """Remove a kind :func:`register_kind` added (the bundled ones stay)."""
    global _stuck_kinds
    if name in _BUNDLED:
        raise ValueError(f"scenario kind {name!r} is bundled")
    SCENARIO_KINDS.pop(name, None)
    _stuck_kinds = None


def vtype_elements() -> tuple[str, ...]:
    """The ``<vType>`` elements a generated file carries: the bundled ones, then kinds' own."""
    own = [k.vtype_xml for k in SCENARIO_KINDS.values() if k.vtype_xml]
    return (*BUNDLED_VTYPES, *dict.fromkeys(own))


_BUNDLED = frozenset(SCENARIO_KINDS)
