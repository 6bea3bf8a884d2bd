"""The ego's surroundings at one moment: captured from SUMO, logged, re-inserted in a mini-scenario.

A mini-scenario that drew fresh traffic trained its policy on a situation other than the one
mined: the oncoming car that made the IL agent wait, the walker on the kerb, the signal that was
about to turn were gone. Episodes that write a log therefore record, every
:data:`SNAPSHOT_EVERY_N_STEPS`, every vehicle and walker within :data:`SNAPSHOT_RADIUS_M` of the
ego as SUMO holds it (lane, position on the lane, speed, the rest of its route) and the state of
every signal (program, phase, time to its next switch); ``mine`` picks the snapshot at the moment
a mini starts and writes it into the mini's route XML, and the mini re-inserts it (:func:`rebuild`).

Why a snapshot and not a saved SUMO state: SUMO's state file holds the whole town, ties the mini
to one SUMO version's state format, and rebuilding it would need the drive replayed to that
moment with the same agent. A snapshot is a dozen readable ``<vehicle>``/``<person>`` elements a
person can edit, exact to a simulation step for every vehicle. What it cannot re-create exactly
is said where it happens: a walker inside a junction (on a crossing or walking area) is not
re-inserted (SUMO inserts walkers on sidewalks only), and a vehicle SUMO refuses to insert where
it stood is dropped; both with a warning naming the actor.
"""

from __future__ import annotations

import logging
import math
from dataclasses import asdict, dataclass, field
from typing import TYPE_CHECKING, Any

import libsumo

from defix_sumo.sim.state import sumo_angle_to_yaw

if TYPE_CHECKING:
    from defix_sumo.sim.network import NetworkMap

logger = logging.getLogger(__name__)

SNAPSHOT_RADIUS_M = 80.0
"""Actors within this distance of the ego are recorded [m] (the raster sees 50 m)."""
SNAPSHOT_EVERY_N_STEPS = 10
"""A snapshot every 0.5 s at 20 Hz [steps]: the moment a mini starts is found to within 3.5 m
at cruise speed."""
ROUTE_EDGES_KEPT = 12
"""At most this many edges of a vehicle's remaining route are kept (its next few junctions;
the mini lasts 12-20 s)."""
SNAPSHOT_PREFIX = "snap."
"""Re-inserted actors' ids carry this prefix (the mini's own background uses the plain ids)."""


@dataclass(frozen=True, slots=True)
class VehicleSnapshot:
    """One vehicle as SUMO held it."""

    id: str
    type: str
    lane: str
    """SUMO lane id (``:…`` inside a junction)."""
    lane_pos_m: float
    """Front bumper's position along the lane [m]."""
    speed_mps: float
    route: tuple[str, ...]
    """The rest of its route, from the edge it was on (or the one before a junction)."""
    x: float
    """Centre of its footprint [m] (for the first-frame check and people)."""
    y: float
    yaw: float
    """Heading [rad], CCW from +x."""

    @property
    def edge(self) -> str:
        """The lane's edge."""
        return self.lane.rpartition("_")[0]

    @property
    def lane_index(self) -> int:
        """The lane's index on its edge."""
        return int(self.lane.rpartition("_")[2])


@dataclass(frozen=True, slots=True)
class WalkerSnapshot:
    """One walker as SUMO held it."""

    id: str
    type: str
    edge: str
    pos_m: float
    """Position along the edge [m]."""
    speed_mps: float
    walk: tuple[str, ...]
    """The rest of its walk, from the edge it was on."""
    arrival_pos_m: float
    x: float
    y: float
    yaw: float


@dataclass(frozen=True, slots=True)
class SignalSnapshot:
    """One traffic light's program and phase."""

    id: str
    program: str
    phase: int
    remaining_s: float
    """Time until its next switch [s]."""
    state: str
    """The red/yellow/green string (to check the rebuild; the phase sets it)."""


@dataclass(frozen=True, slots=True)
class Surroundings:
    """What a mini re-inserts: the actors around the ego and the signals, at ``time_s``."""

    time_s: float
    ego_x: float
    ego_y: float
    ego_progress_m: float
    vehicles: tuple[VehicleSnapshot, ...] = ()
    walkers: tuple[WalkerSnapshot, ...] = ()
    signals: tuple[SignalSnapshot, ...] = ()
    skipped: tuple[str, ...] = field(default=())
    """Actors that were near but cannot be re-inserted, and why (human-readable)."""

    def to_json(self) -> dict[str, Any]:
        """The ``/surroundings`` message (defix.Surroundings)."""
        out = asdict(self)
        out["vehicles"] = [{**v, "route": list(v["route"])} for v in out["vehicles"]]
        out["walkers"] = [{**w, "walk": list(w["walk"])} for w in out["walkers"]]
        out["skipped"] = list(self.skipped)
        return out

    @classmethod
    def from_json(cls, msg: dict[str, Any]) -> Surroundings:
        """Inverse of :meth:`to_json`; raises ``KeyError``/``TypeError``/``ValueError`` if bad."""
        return cls(
            time_s=float(msg["time_s"]),
            ego_x=float(msg["ego_x"]),
            ego_y=float(msg["ego_y"]),
            ego_progress_m=float(msg["ego_progress_m"]),
            vehicles=tuple(
                VehicleSnapshot(**{**v, "route": tuple(v["route"])}) for v in msg["vehicles"]
            ),
            walkers=tuple(
                WalkerSnapshot(**{**w, "walk": tuple(w["walk"])}) for w in msg["walkers"]
            ),
            signals=tuple(SignalSnapshot(**s) for s in msg["signals"]),
            skipped=tuple(msg.get("skipped", ())),
        )


def capture(
    time_s: float,
    ego_xy: tuple[float, float],
    ego_progress_m: float,
    background: set[str] | frozenset[str],
    radius_m: float = SNAPSHOT_RADIUS_M,
) -> Surroundings:
    """Read the background actors within ``radius_m`` of the ego and every signal from SUMO.

    ``background``: the ids that may be recorded (not the ego, not the scenario's actors: a mini
    re-creates those with its own director).
    """
    ex, ey = ego_xy
    r2 = radius_m * radius_m
    vehicles: list[VehicleSnapshot] = []
    walkers: list[WalkerSnapshot] = []
    skipped: list[str] = []
    for vid in libsumo.vehicle.getIDList():
        if vid not in background:
            continue
        fx, fy = libsumo.vehicle.getPosition(vid)
        if (fx - ex) ** 2 + (fy - ey) ** 2 > r2:
            continue
        yaw = sumo_angle_to_yaw(libsumo.vehicle.getAngle(vid))
        half = 0.5 * libsumo.vehicle.getLength(vid)
        route = libsumo.vehicle.getRoute(vid)
        index = max(0, libsumo.vehicle.getRouteIndex(vid))
        lane = libsumo.vehicle.getLaneID(vid)
        road = lane.rpartition("_")[0]
        if not road.startswith(":") and (index >= len(route) or route[index] != road):
            # SUMO's route index runs one edge ahead at an edge's very end (a U-turn's, too)
            back = [i for i in range(max(0, index - 1), len(route)) if route[i] == road]
            if not back:
                skipped.append(f"vehicle {vid}: lane {lane} is not on its route")
                continue
            index = back[0]
        vehicles.append(
            VehicleSnapshot(
                id=vid,
                type=libsumo.vehicle.getTypeID(vid),
                lane=lane,
                lane_pos_m=round(libsumo.vehicle.getLanePosition(vid), 3),
                speed_mps=round(libsumo.vehicle.getSpeed(vid), 3),
                route=tuple(route[index : index + ROUTE_EDGES_KEPT]),
                x=round(fx - half * math.cos(yaw), 3),
                y=round(fy - half * math.sin(yaw), 3),
                yaw=round(yaw, 4),
            )
        )
    for pid in libsumo.person.getIDList():
        if pid not in background:
            continue
        px, py = libsumo.person.getPosition(pid)
        if (px - ex) ** 2 + (py - ey) ** 2 > r2:
            continue
        edge = libsumo.person.getRoadID(pid)
        if edge.startswith(":"):
            skipped.append(
                f"walker {pid}: inside junction area {edge} (walkers enter on sidewalks)"
            )
            continue
        walk = libsumo.person.getEdges(pid, 0)
        if edge not in walk:
            skipped.append(f"walker {pid}: not on a walk (edge {edge})")
            continue
        walkers.append(
            WalkerSnapshot(
                id=pid,
                type=libsumo.person.getTypeID(pid),
                edge=edge,
                pos_m=round(libsumo.person.getLanePosition(pid), 3),
                speed_mps=round(libsumo.person.getSpeed(pid), 3),
                walk=tuple(walk[walk.index(edge) :][:ROUTE_EDGES_KEPT]),
                arrival_pos_m=round(libsumo.person.getStage(pid, 0).arrivalPos, 3),
                x=round(px, 3),
                y=round(py, 3),
                yaw=round(sumo_angle_to_yaw(libsumo.person.getAngle(pid)), 4),
            )
        )
    now = libsumo.simulation.getTime()
    signals = tuple(
        SignalSnapshot(
            id=tls,
            program=libsumo.trafficlight.getProgram(tls),
            phase=libsumo.trafficlight.getPhase(tls),
            remaining_s=round(libsumo.trafficlight.getNextSwitch(tls) - now, 3),
            state=libsumo.trafficlight.getRedYellowGreenState(tls),
        )
        for tls in libsumo.trafficlight.getIDList()
    )
    return Surroundings(
        time_s=round(time_s, 3),
        ego_x=round(ex, 3),
        ego_y=round(ey, 3),
        ego_progress_m=round(ego_progress_m, 3),
        vehicles=tuple(vehicles),
        walkers=tuple(walkers),
        signals=signals,
        skipped=tuple(skipped),
    )


@dataclass(slots=True)
class Rebuild:
    """A rebuild in progress: inserted at once, finished after SUMO's next step."""

    surroundings: Surroundings
    settle_steps: int
    """Simulation steps between :func:`rebuild` and the mini's first frame (signals are set
    that much later in their phase)."""
    warnings: list[str] = field(default_factory=list)
    _junction: list[VehicleSnapshot] = field(default_factory=list)
    _lane_modes: dict[str, int] = field(default_factory=dict)

    def finish(self) -> list[str]:
        """After one step: put junction vehicles on their internal lane, drop refused ones."""
        present = set(libsumo.vehicle.getIDList())
        for v in self.surroundings.vehicles:
            vid = SNAPSHOT_PREFIX + v.id
            if vid in present:
                continue
            try:
                libsumo.vehicle.remove(vid)  # still waiting to be inserted: not as it was
            except libsumo.TraCIException:
                pass
            self.warnings.append(f"vehicle {v.id}: SUMO refused to insert it on {v.lane}")
        for v in self.surroundings.vehicles:
            vid = SNAPSHOT_PREFIX + v.id
            if vid in present:
                # a car just inserted may change lanes at once where one that drove in would
                # not yet: hold its lane over the first frame (release() hands it back)
                self._lane_modes[vid] = libsumo.vehicle.getLaneChangeMode(vid)
                libsumo.vehicle.setLaneChangeMode(vid, 0)
        for v in self._junction:
            vid = SNAPSHOT_PREFIX + v.id
            if vid not in present:
                continue
            try:
                libsumo.vehicle.moveTo(vid, v.lane, v.lane_pos_m)
                libsumo.vehicle.setPreviousSpeed(vid, v.speed_mps, 0.0)
            except libsumo.TraCIException as exc:
                self.warnings.append(f"vehicle {v.id}: could not be put on {v.lane} ({exc})")
        return self.warnings

    def release(self) -> None:
        """After the first frame: the re-inserted vehicles change lanes as SUMO's drivers do."""
        present = set(libsumo.vehicle.getIDList())
        for vid, mode in self._lane_modes.items():
            if vid in present:
                libsumo.vehicle.setLaneChangeMode(vid, mode)
        self._lane_modes.clear()


def vehicles_route_xml(
    surroundings: Surroundings, depart_s: float, network: NetworkMap
) -> tuple[str, ...]:
    """Route-file elements that insert the snapshot's vehicles at SUMO time ``depart_s``.

    Each departs on its lane at its position and speed with SUMO's insertion checks off
    (``insertionChecks="none"``): it stood there in the log, so a leader's gap or a signal
    ahead must not delay it to a later step and another place. A vehicle inside a junction,
    where no route file can depart one, departs at rest at the start of the edge before the
    junction and is moved onto its junction lane at its speed by :meth:`Rebuild.finish`.
    """
    from xml.sax.saxutils import quoteattr

    out: list[str] = []
    for v in surroundings.vehicles:
        vid = SNAPSHOT_PREFIX + v.id
        route, pos = v.route, f"{v.lane_pos_m:.3f}"
        lane = str(v.lane_index) if not v.lane.startswith(":") else "best"
        plan = junction_plan(v, network)
        if plan is not None and plan[0] == "exit":
            route, lane, pos = v.route[1:], str(plan[1]), "0"
        elif plan is not None:
            lane, pos = str(plan[1]), "last"
        speed = f"{max(0.0, v.speed_mps):.3f}"
        out.append(
            f'    <vehicle id={quoteattr(vid)} type={quoteattr(v.type)} depart="{depart_s:.3f}" '
            f'departLane="{lane}" departPos="{pos}" departSpeed="{speed}" '
            f'insertionChecks="none">\n'
            f"        <route edges={quoteattr(' '.join(route))}/>\n"
            "    </vehicle>"
        )
    return tuple(out)


JUNCTION_EXIT_M = 1.0
"""A vehicle this close to the end of its junction lane departs at the start of the lane after
it [m] (moved onto the junction lane's very end, SUMO stops it there: it never asked the
junction for the link)."""


def junction_plan(v: VehicleSnapshot, network: NetworkMap) -> tuple[str, int] | None:
    """How a vehicle inside a junction is re-inserted (``None``: it is on a normal lane).

    ``("exit", i)``: depart on lane ``i`` of the edge after the junction (it was within
    :data:`JUNCTION_EXIT_M` of leaving); ``("move", i)``: depart at the end of lane ``i`` of the
    edge before it and be moved onto the junction lane by :meth:`Rebuild.finish`.
    """
    if not v.lane.startswith(":"):
        return None
    lane = network.sumolib_net.getLane(v.lane)
    if len(v.route) > 1 and lane.getLength() - v.lane_pos_m <= JUNCTION_EXIT_M:
        after = next(
            (
                c.getToLane()
                for c in lane.getOutgoing()
                if c.getToLane().getEdge().getID() == v.route[1]
            ),
            None,
        )
        if after is not None:
            return ("exit", int(after.getIndex()))
    into = network.lane_into(v.lane, v.route[0])
    return ("move", into if into is not None else 0)


def rebuild(surroundings: Surroundings, network: NetworkMap, settle_steps: int = 1) -> Rebuild:
    """Set the snapshot's signals and insert its walkers; call :meth:`Rebuild.finish` next step.

    Its vehicles come from the route file (:func:`vehicles_route_xml`), inserted on the same
    step as the walkers and the ego. Each signal is set to its program and phase with the time it
    had left plus the ``settle_steps`` that pass before SUMO's insertion step; walkers are
    put on their sidewalk at their position, walking at their speed.
    """
    job = Rebuild(surroundings, settle_steps)
    dt = libsumo.simulation.getDeltaT()
    for s in surroundings.signals:
        try:
            libsumo.trafficlight.setProgram(s.id, s.program)
            libsumo.trafficlight.setPhase(s.id, s.phase)
            libsumo.trafficlight.setPhaseDuration(s.id, s.remaining_s + settle_steps * dt)
        except libsumo.TraCIException as exc:
            job.warnings.append(f"signal {s.id}: not set to phase {s.phase} ({exc})")
    job._junction = [
        v for v in surroundings.vehicles if (junction_plan(v, network) or ("",))[0] == "move"
    ]
    for w in surroundings.walkers:
        pid = SNAPSHOT_PREFIX + w.id
        try:
            libsumo.person.add(pid, w.edge, w.pos_m, typeID=w.type)
            libsumo.person.appendWalkingStage(pid, list(w.walk), w.arrival_pos_m)
            if w.speed_mps > 0.3:
                libsumo.person.setSpeed(pid, w.speed_mps)
        except libsumo.TraCIException as exc:
            job.warnings.append(f"walker {w.id}: not inserted ({exc})")
    return job


def actor_pose(actor_id: str) -> tuple[float, float, float] | None:
    """Centre x, y [m] and speed [m/s] of a vehicle or walker in the running simulation.

    ``None`` when SUMO has no such actor. (How checks compare a rebuilt mini with its log.)
    """
    if actor_id in libsumo.vehicle.getIDList():
        fx, fy = libsumo.vehicle.getPosition(actor_id)
        yaw = sumo_angle_to_yaw(libsumo.vehicle.getAngle(actor_id))
        half = 0.5 * libsumo.vehicle.getLength(actor_id)
        speed = libsumo.vehicle.getSpeed(actor_id)
        return fx - half * math.cos(yaw), fy - half * math.sin(yaw), speed
    if actor_id in libsumo.person.getIDList():
        x, y = libsumo.person.getPosition(actor_id)
        return x, y, libsumo.person.getSpeed(actor_id)
    return None
