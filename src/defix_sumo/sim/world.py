"""The one module that talks to libsumo: start a simulation, place the ego, read the world.

The ego is *not* driven by SUMO. Our controllers integrate its motion with a kinematic model and
``World.step`` places it with ``moveToXY(keepRoute=2)`` every step, so a lateral waypoint shift
moves it continuously, into the opposite lane if need be; SUMO maps it onto whatever lane it
covers, so other traffic sees it and reacts. The mapping may replace the ego's SUMO route when it
lands on another edge; nothing here depends on that route (route progress, stop lines and red
lights come from our own :class:`~defix_sumo.sim.network.RouteGeometry`), and the route is
repaired when the ego is back on one of its edges.

SUMO's lane model has no wrong-way cars: a vehicle on a lane faces the lane's direction, its
position is its front bumper and its body lies behind it. An ego whose front is over an
opposite-direction lane is therefore placed *as SUMO can understand it* (``place_ego``): a car
facing the lane, its tail at the ego's front and its front one ego length up the lane, speed 0
— a standing car over the ego's footprint. Placed by its own front bumper and speed, SUMO's
drivers saw its body 4.6 m further up their lane and took a car coming at them at 7 m/s for a
leader driving away at 7 m/s; once it stood, they stopped ~7 m short of it (2.2 m now).

libsumo runs one simulation per process: use processes for parallel work.
"""

from __future__ import annotations

import logging
import math
import os
import tempfile
from collections.abc import Callable
from dataclasses import dataclass, field
from pathlib import Path
from typing import ClassVar

import libsumo
import numpy as np
from libsumo import constants as tc

from defix_sumo.config import POSITIVE, Bound
from defix_sumo.sim.network import NetworkMap, RouteGeometry
from defix_sumo.sim.scenario_model import Scenario
from defix_sumo.sim.state import (
    ActorState,
    EgoState,
    PrivilegedState,
    TrafficLightState,
    sumo_angle_to_yaw,
    yaw_to_sumo_angle,
)

logger = logging.getLogger(__name__)

EGO_ID = "ego"
STEP_LENGTH_S = 0.05
"""Simulation step [s] (20 Hz, as in the paper)."""

_VEH_VARS = [
    tc.VAR_POSITION,
    tc.VAR_ANGLE,
    tc.VAR_SPEED,
    tc.VAR_LENGTH,
    tc.VAR_WIDTH,
    tc.VAR_LANE_ID,
]
_PERSON_VARS = [tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED]
_PERSON_SIZE_M = 0.5
"""Footprint of a walker [m] (libsumo's person context results carry no length/width)."""
_EGO_VARS = [tc.VAR_LANE_ID, tc.VAR_ROAD_ID, tc.VAR_LANEPOSITION_LAT]
_SUMO_EGO_VARS = [*_EGO_VARS, tc.VAR_POSITION, tc.VAR_ANGLE, tc.VAR_SPEED]
"""The ego's pose too, when SUMO drives it (:meth:`World.hand_ego_to_sumo`)."""


class SimulationError(RuntimeError):
    """SUMO failed while running a route (recorded as a failed route, the evaluation goes on)."""


@dataclass(slots=True)
class WorldConfig:
    """How a simulation is started."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "step_length_s": POSITIVE,
        "context_radius_m": POSITIVE,
        "signal_radius_m": POSITIVE,
        "ego_match_radius_m": POSITIVE,
        "driver_action_step_s": POSITIVE,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    step_length_s: float = STEP_LENGTH_S
    """Simulation step [s]."""
    context_radius_m: float = 50.0
    """Radius of the privileged-state context around the ego [m] (the raster sees ≤ 50 m)."""
    signal_radius_m: float = 70.0
    """Signalised lanes within this distance of the ego are reported for sensors [m]."""
    ego_match_radius_m: float = 6.0
    """Search radius when SUMO maps the placed ego onto a lane (``moveToXY``'s matchThreshold)
    [m]. SUMO's default, 100 m, scans every lane of a 100 m disc each step; SUMO only maps the
    ego onto a lane it actually covers (off the road it stays off-road at either radius: same
    lanes on every offset tried, 0 to 25 m), so 6 m changes nothing but the cost: 17 µs
    instead of 63 µs a call (median, benchmarks/bench_world.py era measurements in
    docs/benchmarks.md)."""
    driver_action_step_s: float = 0.2
    """How often SUMO's background drivers revise their decisions [s]. 0.2 s is a short human
    reaction time; deciding every 0.05 s step instead costs more simulation time for no
    difference an agent can see."""
    wrong_way_as_standing: bool = True
    """Show SUMO an ego over an opposite-direction lane as a car standing on that lane over its
    real footprint (module docstring); False places it by its front bumper and speed as on any
    lane (SUMO then misreads it, as before 2026-12-16)."""
    extra_sumo_args: list[str] = field(default_factory=list)


_TIMED_ATTRIBUTES = ("depart", "begin", "end")
"""Attributes of route-file elements that are SUMO times (vehicles, persons, trips, flows)."""


def sumo_command(net_path: Path, route_file: Path, seed: int, config: WorldConfig) -> list[str]:
    """The command line an episode starts SUMO with (``libsumo.start``; ``[1:]`` for a ``load``).

    One place for the options, so that what a benchmark starts is what an episode starts.
    """
    return [
        "sumo",
        "-n",
        str(net_path),
        "-r",
        str(route_file),
        "--step-length",
        str(config.step_length_s),
        "--seed",
        str(seed),
        "--no-step-log",
        "true",
        "--no-warnings",
        "true",
        "--time-to-teleport",
        "-1",
        # the ego's contacts are found by our own box test (sim/infractions.py); SUMO's own
        # check would only cost time, or teleport actors the ego was moved onto
        "--collision.action",
        "none",
        "--default.action-step-length",
        str(config.driver_action_step_s),
        "--pedestrian.model",
        "striping",
        "--default.carfollowmodel",
        "Krauss",
        "--log",
        os.devnull,
        # what a saved warm-up needs to restore the very simulation (runtime/warm_start.py);
        # they change nothing until a state is saved
        "--save-state.rng",
        "true",
        "--save-state.transportables",
        "true",
        "--save-state.precision",  # SUMO's default, 2 decimals, rounds a departing car's speed
        "8",
        *config.extra_sumo_args,
    ]


def shift_departures(element_xml: str, offset_s: float) -> str:
    """``element_xml`` with each numeric depart/begin/end time ``offset_s`` later.

    The scenario's own plain traffic is written for a clock that starts with the ego; SUMO's
    starts ``offset_s`` earlier (the warm-up). Non-numeric times (``triggered``, ``now``) and
    elements without times (``<route>``) are left as they are.
    """
    if offset_s == 0.0:
        return element_xml
    import xml.etree.ElementTree as ET

    root = ET.fromstring(element_xml)
    changed = False
    for key in _TIMED_ATTRIBUTES:
        raw = root.get(key)
        if raw is None:
            continue
        try:
            value = float(raw)
        except ValueError:
            continue
        root.set(key, f"{value + offset_s:.3f}")
        changed = True
    return "    " + ET.tostring(root, encoding="unicode") if changed else element_xml


class World:
    """One SUMO simulation of one scenario.

    libsumo holds one simulation per process: starting a second ``World`` replaces the first
    one's simulation. The replaced world notices (it is no longer :attr:`active`): stepping it
    raises :class:`SimulationError` and closing it leaves the new simulation alone.

    Args:
        network: the loaded network.
        scenario: the validated scenario file.
        seed: fixes SUMO's ``--seed``; background traffic and adversaries derive from it too.
        config: start-up options.
    """

    _active: World | None = None
    """The world whose simulation libsumo holds now (one per process)."""

    def __init__(
        self,
        network: NetworkMap,
        scenario: Scenario,
        seed: int,
        config: WorldConfig | None = None,
    ) -> None:
        self.network = network
        self.scenario = scenario
        self.seed = int(seed)
        self.config = config or WorldConfig()
        self.route: RouteGeometry = network.route_geometry(
            scenario.ego.edges, scenario.ego.depart_lane
        )
        self.ego_length_m = scenario.ego.length_m
        self.ego_width_m = scenario.ego.width_m
        self.roles: dict[str, str] = {}
        """Actor id → scenario kind, for actors spawned by the scenario director."""
        self.static_ids: set[str] = set()
        self._step = 0
        self._running = False
        self._tmpdir: tempfile.TemporaryDirectory[str] | None = None
        self._replaced = False
        self._ego_lane = ""
        self._ego_road = ""
        self._ego_lat = 0.0
        self._repaired_on = ""
        self._sumo_drives_ego = False
        self._ego_pose = (0.0, 0.0, 0.0, 0.0)
        self._route_edge_set = frozenset(scenario.ego.edges)
        self._tls_ids: tuple[str, ...] = ()
        self._tls_lanes: dict[str, list[tuple[int, str]]] = {}
        self._sig_lane_ids: tuple[str, ...] = ()
        self._sig_lane_ends = np.zeros((0, 2))
        self._ego_time_s = 0.0

    # ------------------------------------------------------------------ lifecycle
    def _write_route_file(self, extra_xml: tuple[str, ...] = ()) -> Path:
        assert self._tmpdir is not None
        path = Path(self._tmpdir.name) / "scenario_traffic.rou.xml"
        traffic = [shift_departures(x, self._ego_time_s) for x in self.scenario.traffic_xml]
        body = "\n".join((*self.scenario.vtype_xml, *traffic, *extra_xml))
        path.write_text(f'<?xml version="1.0" encoding="UTF-8"?>\n<routes>\n{body}\n</routes>\n')
        return path

    def start(
        self,
        before_ego: Callable[[], None] | None = None,
        make_room: Callable[[], None] | None = None,
        ego_time_s: float = 0.0,
        extra_xml: tuple[str, ...] = (),
        state_file: Path | None = None,
        moved_to_start: bool = False,
    ) -> PrivilegedState:
        """Start SUMO, insert the ego at its depart position and return the first state.

        ``before_ego`` runs once SUMO is up and before the ego exists: where the episode puts
        the scenario's standing actors and lets the background traffic warm up. ``make_room``
        runs if SUMO did not insert the ego on the first step (a car approaching its depart
        lane could not have stopped for it): it clears the way, and SUMO tries once more.
        ``ego_time_s`` is SUMO's time once ``before_ego`` is done (the warm-up's length): the
        scenario file's own traffic departs that much later than its file says, and
        :attr:`time_s` counts from it, so the file's times and every log stay relative to the
        ego's start. ``extra_xml``: more route-file elements, in SUMO's own time (a mini's
        re-inserted vehicles). ``state_file``: SUMO starts from this saved state
        (``--load-state``: its vehicles, walkers, signals, RNGs and time; the route file then
        holds nothing, the state brings it all) and ``before_ego`` finds the town warmed up
        (``runtime/warm_start.py``). ``moved_to_start``: the caller moves the ego to its start
        straight after (a mini), so where SUMO still refuses the depart position after
        ``make_room`` it takes any free place on the ego's first lane instead (SUMO's
        ``departPos="free"``). That happens when the failure's own logged traffic, which
        ``make_room`` must keep, comes up behind the depart position too fast for SUMO's
        follower gap to a standing car.
        """
        if self._running:
            self.close()
        current = World._active
        if current is not None and current is not self and current._running:
            logger.warning(
                "a second simulation in this process replaces the one of %s (libsumo runs one "
                "simulation per process: use processes for parallel work)",
                current.scenario.path,
            )
            current._running = False
            current._replaced = True
        World._active = self
        self._replaced = False
        self._tmpdir = tempfile.TemporaryDirectory(prefix="defix_sumo_")
        self._ego_time_s = float(ego_time_s)
        if state_file is None:
            route_file = self._write_route_file(extra_xml)
            self._launch(sumo_command(self.network.path, route_file, self.seed, self.config))
        else:
            self.restart_from_state(state_file)
        self._step = 0
        self._repaired_on = ""
        self._sumo_drives_ego = False
        if before_ego is not None:
            before_ego()
        now = float(libsumo.simulation.getTime())
        if abs(now - self._ego_time_s) > 1e-6:
            raise SimulationError(
                f"{self.scenario.path}: the warm-up ended at SUMO time {now:.2f} s, not at the "
                f"{self._ego_time_s:.2f} s the scenario's traffic was shifted by"
            )
        ego = self.scenario.ego
        libsumo.route.add("__ego_route", list(ego.edges))
        vtype = ego.vtype if ego.vtype in self.scenario.vtypes else "DEFAULT_VEHTYPE"
        lane = str(ego.depart_lane) if ego.depart_lane is not None else "best"
        self._add_ego(str(ego.depart_pos_m), vtype, lane)
        if EGO_ID not in libsumo.vehicle.getIDList() and make_room is not None:
            make_room()
            libsumo.simulationStep()
        if EGO_ID not in libsumo.vehicle.getIDList() and moved_to_start:
            libsumo.vehicle.remove(EGO_ID)
            self._add_ego("free", vtype, lane)
        if EGO_ID not in libsumo.vehicle.getIDList():
            raise SimulationError(
                f"{self.scenario.path}: the ego could not be inserted at its depart position"
            )
        libsumo.vehicle.setSpeedMode(EGO_ID, 0)
        libsumo.vehicle.setLaneChangeMode(EGO_ID, 0)
        fx, fy = libsumo.vehicle.getPosition(EGO_ID)
        yaw = sumo_angle_to_yaw(libsumo.vehicle.getAngle(EGO_ID))
        cx = fx - 0.5 * self.ego_length_m * math.cos(yaw)
        cy = fy - 0.5 * self.ego_length_m * math.sin(yaw)
        self._ego_pose = (cx, cy, yaw, 0.0)
        r = self.config.context_radius_m
        libsumo.vehicle.subscribeContext(EGO_ID, tc.CMD_GET_VEHICLE_VARIABLE, r, _VEH_VARS)
        libsumo.vehicle.subscribeContext(EGO_ID, tc.CMD_GET_PERSON_VARIABLE, r, _PERSON_VARS)
        libsumo.vehicle.subscribe(EGO_ID, _EGO_VARS)
        self._setup_signals()
        self._read_ego_subscription()
        return self.state()

    def _add_ego(self, depart_pos: str, vtype: str, lane: str) -> None:
        """Ask SUMO to insert the ego now at ``depart_pos`` and step once (it may refuse)."""
        libsumo.vehicle.add(
            EGO_ID, "__ego_route", typeID=vtype, depart="now", departPos=depart_pos, departLane=lane
        )
        if vtype == "DEFAULT_VEHTYPE":
            libsumo.vehicle.setLength(EGO_ID, self.ego_length_m)
            libsumo.vehicle.setWidth(EGO_ID, self.ego_width_m)
        libsumo.simulationStep()

    def _launch(self, cmd: list[str]) -> None:
        try:
            libsumo.start(cmd)
        except libsumo.TraCIException as exc:  # pragma: no cover - depends on SUMO install
            raise SimulationError(f"SUMO failed to start for {self.scenario.path}: {exc}") from exc
        self._running = True

    def restart_from_state(self, state_file: Path) -> None:
        """(Re)start SUMO from a saved state (``--load-state``), before the ego exists.

        The state brings its vehicle types, vehicles, walkers, signals, random streams and
        time, so the route file holds nothing (``runtime/warm_start.py``). A fresh start
        rather than libsumo's ``simulation.loadState`` into a simulation that ran on past the
        state's time: there, cars that departed after the load stood frozen on their lanes
        (SUMO 1.28).
        """
        assert self._tmpdir is not None
        if self._running:
            libsumo.close()
            self._running = False
        route_file = Path(self._tmpdir.name) / "empty.rou.xml"
        route_file.write_text("<routes/>\n")
        cmd = sumo_command(self.network.path, route_file, self.seed, self.config)
        self._launch([*cmd, "--load-state", str(state_file)])

    def _setup_signals(self) -> None:
        self._tls_ids = tuple(libsumo.trafficlight.getIDList())
        self._tls_lanes = {}
        for tls in self._tls_ids:
            libsumo.trafficlight.subscribe(tls, [tc.TL_RED_YELLOW_GREEN_STATE])
            for index, links in enumerate(libsumo.trafficlight.getControlledLinks(tls)):
                for link in links:
                    in_lane = link[0]
                    self._tls_lanes.setdefault(in_lane, []).append((index, tls))
        self._sig_lane_ids = tuple(sorted(self._tls_lanes))
        ends = [self.network.lane_shape(lane)[-1] for lane in self._sig_lane_ids]
        self._sig_lane_ends = np.asarray(ends, dtype=np.float64).reshape(-1, 2)

    def close(self) -> None:
        """End the simulation (idempotent; a replaced simulation is not this world's to end)."""
        if self._running:
            try:
                libsumo.close()
            finally:
                self._running = False
                if World._active is self:
                    World._active = None
        if self._tmpdir is not None:
            self._tmpdir.cleanup()
            self._tmpdir = None

    def __enter__(self) -> World:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ stepping
    @property
    def time_s(self) -> float:
        """Episode time [s]: SUMO's clock less the warm-up, 0 when the ego is inserted."""
        return float(libsumo.simulation.getTime()) - self._ego_time_s

    @property
    def step_index(self) -> int:
        """Number of steps taken since start."""
        return self._step

    @property
    def ego_pose(self) -> tuple[float, float, float, float]:
        """The ego's centre x, y [m], yaw [rad] and speed [m/s] as last placed."""
        return self._ego_pose

    def hand_ego_to_sumo(self, max_speed_mps: float) -> None:
        """Let SUMO's own models drive the ego from now on, as an ordinary vehicle on its route.

        SUMO's car-following (Krauss), lane changing (LC2013) and junction model with their
        default safety checks; the speed is capped at ``max_speed_mps`` so the peer drives at the
        other agents' cruise speed. :meth:`place_ego` must no longer be called; the pose is read
        back from SUMO after every step.
        """
        libsumo.vehicle.setSpeedMode(EGO_ID, 31)  # SUMO's default: all safety checks on
        libsumo.vehicle.setLaneChangeMode(EGO_ID, 1621)  # SUMO's default lane-change mode
        libsumo.vehicle.setSpeed(EGO_ID, -1)  # hand the speed back to the car-following model
        libsumo.vehicle.setMaxSpeed(EGO_ID, max_speed_mps)
        # A SUMO vehicle leaves the simulation as its front reaches the end of its route, a few
        # metres before route completion counts the goal reached: it drives on one more edge
        # (the episode ends at the goal), or stops at the end of a dead end.
        edges = list(self.scenario.ego.edges)
        after = self.network.successors(edges[-1])
        if after:
            # setRoute needs the vehicle's current edge first (a mid-route start is elsewhere)
            here = edges.index(self._ego_road) if self._ego_road in edges else 0
            libsumo.vehicle.setRoute(EGO_ID, [*edges[here:], after[0]])
        else:
            libsumo.vehicle.setStop(
                EGO_ID, edges[-1], self.network.edge_length(edges[-1]) - 0.5, duration=1e6
            )
        libsumo.vehicle.subscribe(EGO_ID, _SUMO_EGO_VARS)
        self._sumo_drives_ego = True

    def place_ego(self, x: float, y: float, yaw: float, speed: float) -> None:
        """Put the ego's centre at (x, y), heading ``yaw``, ``speed``, from the next step on."""
        self._check_current()
        fx = x + 0.5 * self.ego_length_m * math.cos(yaw)
        fy = y + 0.5 * self.ego_length_m * math.sin(yaw)
        self._ego_pose = (x, y, yaw, speed)
        if self.config.wrong_way_as_standing and self._place_against_lane(fx, fy, yaw):
            return
        # the current lane as a hint spares SUMO a search of the network around the ego
        lane = self._ego_lane
        edge, index = "", -1
        if lane and not lane.startswith(":"):
            edge, _, lane_index = lane.rpartition("_")
            index = int(lane_index)
        angle = yaw_to_sumo_angle(yaw)
        libsumo.vehicle.moveToXY(
            EGO_ID,
            edge,
            index,
            fx,
            fy,
            angle,
            keepRoute=2,
            matchThreshold=self.config.ego_match_radius_m,
        )
        libsumo.vehicle.setSpeed(EGO_ID, max(0.0, speed))

    def _place_against_lane(self, fx: float, fy: float, yaw: float) -> bool:
        """Place the ego as a standing car over a lane that runs against it; False if it isn't.

        The lane is the one SUMO mapped the ego onto last step; the ego is against it when its
        front ``(fx, fy)`` is over that lane and its heading ``yaw`` more than 90° off the
        lane's. Once the front leaves that lane (more than half its width from the centre line,
        or past its start), the plain placement lets SUMO map it onto the lane it is over now.
        """
        lane = self._ego_lane
        if not lane or lane.startswith(":"):
            return False  # junction lanes cross each other: no single direction to oppose
        line = self.network.lane_line(lane)
        s_front, off_m, lane_yaw = line.project(fx, fy)
        if math.cos(lane_yaw - yaw) >= 0.0 or off_m > 0.5 * line.width_m:
            return False
        # SUMO's front of a car facing the lane is the ego's rear: one ego length up the lane
        px, py, pyaw = line.point_at(s_front + self.ego_length_m)
        edge, _, index = lane.rpartition("_")
        libsumo.vehicle.moveToXY(
            EGO_ID,
            edge,
            int(index),
            px,
            py,
            yaw_to_sumo_angle(pyaw),
            keepRoute=2,
            matchThreshold=self.config.ego_match_radius_m,
        )
        libsumo.vehicle.setSpeed(EGO_ID, 0.0)
        return True

    def _check_current(self) -> None:
        if self._replaced:
            raise SimulationError(
                f"the simulation of {self.scenario.path} was replaced by another one started in "
                "this process (libsumo runs one simulation per process)"
            )

    def step(self) -> None:
        """Advance SUMO by one step."""
        self._check_current()
        try:
            libsumo.simulationStep()
        except libsumo.TraCIException as exc:
            raise SimulationError(f"SUMO step failed at t={self.time_s:.2f}s: {exc}") from exc
        self._step += 1
        self._read_ego_subscription()
        self._repair_route()

    def _read_ego_subscription(self) -> None:
        sub = libsumo.vehicle.getSubscriptionResults(EGO_ID)
        if not sub:
            raise SimulationError(f"the ego left the simulation at t={self.time_s:.2f}s")
        self._ego_lane = sub.get(tc.VAR_LANE_ID, "")
        self._ego_road = sub.get(tc.VAR_ROAD_ID, "")
        lat = sub.get(tc.VAR_LANEPOSITION_LAT, 0.0)
        self._ego_lat = float(lat) if abs(lat) < 1e6 else 0.0
        if self._sumo_drives_ego and tc.VAR_POSITION in sub:
            fx, fy = sub[tc.VAR_POSITION]
            yaw = sumo_angle_to_yaw(sub[tc.VAR_ANGLE])
            half = 0.5 * self.ego_length_m
            self._ego_pose = (
                fx - half * math.cos(yaw),
                fy - half * math.sin(yaw),
                yaw,
                float(sub[tc.VAR_SPEED]),
            )

    def _repair_route(self) -> None:
        road = self._ego_road
        if road == self._repaired_on:
            return  # checked on this road already: the route only changes when the road does
        self._repaired_on = road
        if road in self._route_edge_set:
            current = libsumo.vehicle.getRoute(EGO_ID)
            if road not in current:
                edges = self.scenario.ego.edges
                libsumo.vehicle.setRoute(EGO_ID, list(edges[edges.index(road) :]))

    # ------------------------------------------------------------------ reading
    def _actors(self) -> tuple[ActorState, ...]:
        results = libsumo.vehicle.getContextSubscriptionResults(EGO_ID)
        actors: list[ActorState] = []
        for actor_id, var in results.items():
            if actor_id == EGO_ID:
                continue
            if tc.VAR_POSITION not in var:
                continue  # inserted this step, not yet on the network
            fx, fy = var[tc.VAR_POSITION]
            yaw = sumo_angle_to_yaw(var[tc.VAR_ANGLE])
            length = var.get(tc.VAR_LENGTH, _PERSON_SIZE_M)
            is_vehicle = tc.VAR_LANE_ID in var
            if is_vehicle:
                x = fx - 0.5 * length * math.cos(yaw)
                y = fy - 0.5 * length * math.sin(yaw)
                kind = "static" if actor_id in self.static_ids else "vehicle"
            else:
                x, y, kind = fx, fy, "pedestrian"
            actors.append(
                ActorState(
                    actor_id=actor_id,
                    kind=kind,
                    x=x,
                    y=y,
                    yaw=yaw,
                    speed=var[tc.VAR_SPEED],
                    length=length,
                    width=var.get(tc.VAR_WIDTH, _PERSON_SIZE_M),
                    role=self.roles.get(actor_id, "background"),
                    lane_id=var.get(tc.VAR_LANE_ID, ""),
                )
            )
        actors.sort(key=lambda a: a.actor_id)
        return tuple(actors)

    def signal_state(self, tls_id: str, link_index: int) -> str:
        """Current signal character of one link."""
        state = self._tls_state(tls_id)
        return state[link_index] if link_index < len(state) else "o"

    def sensor_signal_states(self) -> dict[str, str]:
        """Per-lane signal states around the ego now (what ``state(with_signals=True)`` holds)."""
        x, y, _, _ = self._ego_pose
        return self._signal_states(x, y)

    def _signal_states(self, ex: float, ey: float) -> dict[str, str]:
        out: dict[str, str] = {}
        if not self._sig_lane_ids:
            return out
        d2 = (self._sig_lane_ends[:, 0] - ex) ** 2 + (self._sig_lane_ends[:, 1] - ey) ** 2
        near = np.nonzero(d2 <= self.config.signal_radius_m**2)[0]
        states: dict[str, str] = {}
        for k in near:
            lane_id = self._sig_lane_ids[k]
            chars = []
            for index, tls in self._tls_lanes[lane_id]:
                if tls not in states:
                    states[tls] = self._tls_state(tls)
                chars.append(states[tls][index])
            # a lane with several links shows the most permissive of them (one signal head)
            out[lane_id] = "G" if "G" in chars else ("g" if "g" in chars else chars[0])
        return out

    def _tls_state(self, tls_id: str) -> str:
        state = libsumo.trafficlight.getSubscriptionResults(tls_id).get(
            tc.TL_RED_YELLOW_GREEN_STATE
        )
        return state if state is not None else libsumo.trafficlight.getRedYellowGreenState(tls_id)

    def next_tls(self, progress_m: float) -> TrafficLightState | None:
        """The first stop line of the route ahead of the ego's front bumper."""
        front = progress_m + 0.5 * self.ego_length_m
        for stop in self.route.stop_lines:
            if stop.s_m >= front - 1.0:
                return TrafficLightState(
                    tls_id=stop.tls_id,
                    link_index=stop.link_index,
                    distance_m=stop.s_m - front,
                    state=self.signal_state(stop.tls_id, stop.link_index),
                )
        return None

    def state(
        self,
        progress_m: float = 0.0,
        distance_to_route_m: float = 0.0,
        controls: tuple[float, float, float] = (0.0, 0.0, 0.0),
        with_signals: bool = True,
    ) -> PrivilegedState:
        """The privileged state now. Route quantities come from the caller's route tracker.

        ``with_signals=False`` skips the per-lane signal states that only sensors draw (the
        ego's own next light is always reported).
        """
        x, y, yaw, speed = self._ego_pose
        lane = self._ego_lane
        on_route = self._on_route_lane(lane)
        ego = EgoState(
            x=x,
            y=y,
            yaw=yaw,
            speed=speed,
            length=self.ego_length_m,
            width=self.ego_width_m,
            lane_id=lane,
            edge_id=self._ego_road,
            lateral_offset_m=self._ego_lat,
            steer=controls[0],
            throttle=controls[1],
            brake=controls[2],
        )
        return PrivilegedState(
            time_s=self.time_s,
            step=self._step,
            ego=ego,
            actors=self._actors(),
            next_tls=self.next_tls(progress_m),
            signal_states=self._signal_states(x, y) if with_signals else {},
            route_progress_m=progress_m,
            route_length_m=self.route.length_m,
            distance_to_route_m=distance_to_route_m,
            on_route_lanes=on_route,
        )

    def _on_route_lane(self, lane: str) -> bool:
        if not lane:
            return False
        if lane.startswith(":"):
            return True  # inside a junction: the direction is checked on the lanes around it
        edge = lane.rsplit("_", 1)[0]
        return edge in self._route_edge_set

    # ------------------------------------------------------------------ helpers for the director
    def ego_front_xy(self) -> np.ndarray:
        """The ego's front bumper [m]."""
        x, y, yaw, _ = self._ego_pose
        return np.array(
            [
                x + 0.5 * self.ego_length_m * math.cos(yaw),
                y + 0.5 * self.ego_length_m * math.sin(yaw),
            ]
        )
