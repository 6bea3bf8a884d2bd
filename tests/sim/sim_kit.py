"""Helpers for the real-SUMO world tests: scenario XML builders, test agents, a recording runner.

Kept in a plain module (imported by the test files; ``conftest.py`` puts this folder on
``sys.path``) so the builders can be called with arguments, which fixtures cannot.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from defix_sumo.agents.base import Decision, PrivilegedInputs
from defix_sumo.runtime.episode import (
    EgoStart,
    Episode,
    EpisodeConfig,
    RouteResult,
    StepRecord,
    run_route,
)
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import Scenario, load_scenario
from defix_sumo.sim.state import ActorState, EgoState
from defix_sumo.sim.traffic import TrafficConfig
from defix_sumo.sim.world import WorldConfig

REPO_ROOT = Path(__file__).resolve().parents[2]
TOWN_NET = REPO_ROOT / "networks" / "town05.net.xml"

VTYPES = """\
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0"/>
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0"/>
    <vType id="runner_car" vClass="passenger" length="4.6" width="1.9" sigma="0" \
jmDriveAfterRedTime="1000" jmDriveRedSpeed="13.89"/>
    <vType id="jaywalker_ped" vClass="pedestrian" jmIgnoreFoeProb="1" jmIgnoreFoeSpeed="50"/>
"""
"""The vTypes of the generated route sets (zero driver imperfection: reproducible)."""

# Town geometry used by the tests (see networks/town05/): row r1 is a single-lane two-way
# street, row r2 a two-lane-per-direction arterial; lane 0 is the sidewalk, driving lanes from 1.
ARTERIAL = "c0r2_c1r2"
"""Arterial edge x 7 → 168.5 at y = 344.75 (lane 1) / 348.25 (lane 2), 161.5 m long."""
STREET = "c1r1_c2r1"
"""Street edge x 191.5 → 342.5 at y = 168.25; its opposite lane c2r1_c1r1_1 lies at y = 171.75."""
STREET_OPPOSITE = "c2r1_c1r1"
JAYWALK_EDGE = "c4r3_mid_r3_d"
"""Street edge x 711.5 → 788 at y = 518.25, ending at an unsignalled mid-block crossing."""


def ego_xml(
    edges: str,
    depart_pos: float = 5.0,
    depart_lane: int = 1,
    vtype: str = "ego_car",
    ego_id: str = "ego",
) -> str:
    return (
        f'    <vehicle id="{ego_id}" type="{vtype}" depart="0" departPos="{depart_pos}" '
        f'departLane="{depart_lane}">\n'
        f'        <route edges="{edges}"/>\n'
        '        <param key="defix.role" value="ego"/>\n'
        "    </vehicle>\n"
    )


def stuck_xml(
    actor_id: str, edge: str, pos: float, lane: int = 1, kind: str = "stuck_vehicle"
) -> str:
    return (
        f'    <vehicle id="{actor_id}" type="adversary_car" depart="0" departPos="{pos}" '
        f'departLane="{lane}">\n'
        f'        <route edges="{edge}"/>\n'
        f'        <param key="defix.kind" value="{kind}"/>\n'
        "    </vehicle>\n"
    )


def runner_xml(
    actor_id: str = "runner",
    edges: str = "c4r2_c4r3 c4r3_c4r4",
    junction: str = "c4r3",
    speed: str = "12",
    depart_pos: float = 91.5,
    extra_params: str = "",
) -> str:
    speed_param = f'        <param key="defix.speed_mps" value="{speed}"/>\n' if speed else ""
    junction_param = (
        f'        <param key="defix.junction" value="{junction}"/>\n' if junction else ""
    )
    return (
        f'    <vehicle id="{actor_id}" type="runner_car" depart="0" departPos="{depart_pos}" '
        'departLane="1">\n'
        f'        <route edges="{edges}"/>\n'
        '        <param key="defix.kind" value="red_light_runner"/>\n'
        f"{junction_param}{speed_param}{extra_params}"
        "    </vehicle>\n"
    )


def jaywalker_xml(
    actor_id: str = "jaywalker",
    walk: str = "c4r3_mid_r3_d mid_r3_d_c4r3",
    depart_pos: float = 74.5,
    arrival_pos: float = 2.0,
    cross_edge: str = JAYWALK_EDGE,
    cross_pos: float = 76.5,
    trigger_m: float | None = None,
) -> str:
    trigger = (
        f'        <param key="defix.trigger_m" value="{trigger_m}"/>\n'
        if trigger_m is not None
        else ""
    )
    return (
        f'    <person id="{actor_id}" type="jaywalker_ped" depart="0" departPos="{depart_pos}">\n'
        f'        <walk edges="{walk}" arrivalPos="{arrival_pos}"/>\n'
        '        <param key="defix.kind" value="jaywalker"/>\n'
        f'        <param key="defix.cross_edge" value="{cross_edge}"/>\n'
        f'        <param key="defix.cross_pos_m" value="{cross_pos}"/>\n'
        f"{trigger}"
        "    </person>\n"
    )


def scenario_text(*elements: str, vtypes: str = VTYPES) -> str:
    """A route file holding the standard vTypes and ``elements`` (ego, actors, traffic)."""
    body = "".join(elements)
    return f'<?xml version="1.0" encoding="UTF-8"?>\n<routes>\n{vtypes}{body}</routes>\n'


def write_scenario(directory: Path, name: str, *elements: str) -> Path:
    """Write ``DIR/NAME.rou.xml`` (route id = NAME) and return its path."""
    directory.mkdir(parents=True, exist_ok=True)
    path = directory / f"{name}.rou.xml"
    path.write_text(scenario_text(*elements))
    return path


def quiet_config(
    max_steps: int | None = None, vehicles: int = 0, pedestrians: int = 0
) -> EpisodeConfig:
    """An episode without background traffic (unless asked) and without camera frames."""
    return EpisodeConfig(
        world=WorldConfig(),
        traffic=TrafficConfig(vehicles=vehicles, pedestrians=pedestrians),
        camera_every_n=0,
        max_steps=max_steps,
    )


# ---------------------------------------------------------------------- geometry
def ego_frame(ego: EgoState, x: float, y: float) -> tuple[float, float]:
    """(forward, left) of a world point from the ego centre [m]."""
    c, s = math.cos(ego.yaw), math.sin(ego.yaw)
    dx, dy = x - ego.x, y - ego.y
    return dx * c + dy * s, -dx * s + dy * c


def bumper_gap(ego: EgoState, other: ActorState) -> float:
    """Free distance from the ego's front bumper to the rear of an actor ahead of it [m]."""
    fwd, _ = ego_frame(ego, other.x, other.y)
    return fwd - 0.5 * ego.length - 0.5 * other.length


def project(polyline: np.ndarray, x: float, y: float) -> tuple[float, float]:
    """(arc length, distance) of a point's projection onto a polyline [m]."""
    a, b = polyline[:-1], polyline[1:]
    v = b - a
    seg_len = np.hypot(v[:, 0], v[:, 1])
    t = np.clip(
        ((x - a[:, 0]) * v[:, 0] + (y - a[:, 1]) * v[:, 1]) / np.maximum(seg_len**2, 1e-12), 0, 1
    )
    px, py = a[:, 0] + t * v[:, 0], a[:, 1] + t * v[:, 1]
    d = np.hypot(x - px, y - py)
    k = int(np.argmin(d))
    s0 = float(np.concatenate([[0.0], np.cumsum(seg_len)])[k])
    return s0 + float(t[k] * seg_len[k]), float(d[k])


def actor(record: StepRecord, actor_id: str) -> ActorState | None:
    return next((a for a in record.state.actors if a.actor_id == actor_id), None)


# ---------------------------------------------------------------------- agents
class ShiftPastStuck:
    """Shifts the waypoints one lane left around a stuck vehicle, then returns.

    ``lane_shift = +1`` from ``start_gap_m`` before the stuck vehicle's rear until the ego's rear
    is ``clear_m`` past its front; ``0`` otherwise. Never brakes.
    """

    name = "shift_past_stuck"
    privileged = True

    def __init__(self, start_gap_m: float = 30.0, clear_m: float = 3.0) -> None:
        self.start_gap_m = start_gap_m
        self.clear_m = clear_m
        self.shifted_steps = 0

    def reset(self) -> None:
        self.shifted_steps = 0

    def decide(self, inputs: PrivilegedInputs) -> Decision:
        state = inputs.state
        ego = state.ego
        for a in state.actors:
            if a.role != "stuck_vehicle":
                continue
            fwd, _ = ego_frame(ego, a.x, a.y)
            half = 0.5 * (a.length + ego.length)
            if fwd - half < self.start_gap_m and fwd > -(half + self.clear_m):
                self.shifted_steps += 1
                return Decision(brake=False, lane_shift=+1, policy=self.name)
        return Decision(brake=False, lane_shift=0, policy=self.name)


# ---------------------------------------------------------------------- running
@dataclass
class Run:
    """What a recorded episode produced."""

    result: RouteResult
    records: list[StepRecord] = field(default_factory=list)
    probes: list[Any] = field(default_factory=list)
    """Whatever ``probe(record)`` returned at each step (libsumo reads by the test)."""

    def infraction_types(self) -> list[str]:
        return [i["type"] for i in self.result.infractions]


def run_scenario(
    network: NetworkMap,
    path: Path,
    agent: Any,
    *,
    seed: int = 0,
    config: EpisodeConfig | None = None,
    probe: Callable[[StepRecord], Any] | None = None,
    keep_records: bool = True,
) -> Run:
    """Validate and drive a scenario file, recording every step (and a probe of it)."""
    scenario = load_scenario(path, network)
    run = Run(result=None)  # type: ignore[arg-type]

    def observer(record: StepRecord) -> None:
        if keep_records:
            run.records.append(record)
        if probe is not None:
            run.probes.append(probe(record))

    run.result = run_route(
        network, scenario, agent, seed, config or quiet_config(), observers=(observer,)
    )
    return run


def start_mini(network: NetworkMap, scenario: Scenario, seed: int) -> Episode:
    """The episode ``evaluate`` drives for a mini-scenario and seed, reset."""
    spec = mini_spec(scenario)
    assert spec is not None
    episode = Episode(
        network,
        scenario,
        seed,
        EpisodeConfig(camera_every_n=0),
        needs_raster=False,
        start=EgoStart.for_mini(spec, seed),
        mini=spec,
    )
    episode.reset()
    return episode


# A mini whose logged car comes up behind the ego's depart position at 7.7 m/s: SUMO's
# follower gap refuses a standing ego there (short_24's stuck-vehicle failure, trimmed).
QUEUED_BEHIND_EGO_PARAMS = {
    "defix.role": "ego",
    "defix.route_id": "mini_queued_behind",
    "defix.mini.failure": "agent_blocked",
    "defix.mini.spot_progress_m": "38.49",
    "defix.mini.pass_progress_m": "65",
    "defix.mini.scenario_kind": "stuck_vehicle",
    "defix.mini.actor": "stuck_vehicle_0",
    "defix.mini.start_min_m": "3.39",
    "defix.mini.start_max_m": "10.39",
    "defix.mini.start_speed_mps": "0",
    "defix.mini.max_steps": "250",
    "defix.mini.spot_x": "484.01",
    "defix.mini.spot_y": "171.75",
}
QUEUED_BEHIND_MINI = """<?xml version="1.0" encoding="UTF-8"?>
<routes>
    <vType id="ego_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vType id="adversary_car" vClass="passenger" length="4.6" width="1.9" sigma="0" />
    <vehicle id="ego" type="ego_car" depart="0" departPos="10.0" departLane="1">
        <route edges="c3r1_c2r1 c2r1_c2r2" />
        EGO_PARAMS
    </vehicle>
    <vehicle id="stuck_vehicle_0" type="adversary_car" depart="0" departPos="50.0" departLane="1">
        <route edges="c3r1_c2r1" />
        <param key="defix.kind" value="stuck_vehicle" />
    </vehicle>
    <param key="defix.surroundings.time_s" value="5.550" />
    <param key="defix.surroundings.ego_x" value="491.713" />
    <param key="defix.surroundings.ego_y" value="171.750" />
    <param key="defix.surroundings.ego_progress_m" value="30.787" />
    <vehicle id="bg_v21" type="DEFAULT_VEHTYPE" depart="0" departLane="1" departPos="16.010"
             departSpeed="7.720">
        <route edges="c3r1_c2r1 c2r1_c1r1 c1r1_c1r2" />
        <param key="defix.role" value="surrounding" />
        <param key="defix.lane" value="c3r1_c2r1_1" />
        <param key="defix.pose" value="508.990 171.750 -3.1416" />
    </vehicle>
</routes>
""".replace(
    "EGO_PARAMS",
    "\n        ".join(
        f'<param key="{k}" value="{v}" />' for k, v in QUEUED_BEHIND_EGO_PARAMS.items()
    ),
)
