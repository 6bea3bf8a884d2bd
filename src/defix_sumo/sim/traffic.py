"""Background traffic: vehicles and pedestrians at a configurable density, reproducible per seed.

Trips are drawn with a numpy generator seeded from the episode seed, routed by SUMO, and topped up
as they arrive so the density stays constant over a route. Nothing near the ego's start is used
as a depart edge, so the ego is never inserted into a queue.

**Flowing from the first frame.** Every vehicle is inserted at the speed SUMO deems safe on its
lane (``departSpeed="max"``: the lane's limit unless a leader or a junction ahead asks for less),
and the town then drives :attr:`TrafficConfig.warmup_s` on its own before the ego is inserted
(:meth:`BackgroundTraffic.warm_up`), so queues at red lights and platoons behind them have formed
as SUMO's drivers form them. Inserted at rest all at once, the town started as one standing queue
and drove off together while the ego's first frames (a mini-scenario's whole story) were taken:
1.1 m/s mean background speed near the ego in its first second against 5.9 m/s a minute on.
On a whole route the warm-up costs a few per cent (docs/benchmarks.md). A training run resets a
mini-scenario a thousand times, where it is half of what a frame costs: there the warmed town is
saved once per mini and seed and restored (``runtime/warm_start.py``, :meth:`snapshot`).
"""

from __future__ import annotations

import copy
import logging
import math
from dataclasses import dataclass
from typing import Any, ClassVar

import libsumo
import numpy as np

from defix_sumo.config import AT_LEAST_0, POSITIVE, Bound
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.state import sumo_angle_to_yaw

STEP_LENGTH_S = 0.05
"""The episodes' simulation step [s] (``WorldConfig.step_length_s``'s default)."""
LANE_HALF_WIDTH_M = 1.8
"""Half a lane: a vehicle centred this close to the ego's lane line is in its lane [m]."""

logger = logging.getLogger(__name__)


@dataclass(slots=True)
class TrafficConfig:
    """Background traffic density."""

    BOUNDS: ClassVar[dict[str, Bound]] = {
        "vehicles": AT_LEAST_0,
        "pedestrians": AT_LEAST_0,
        "vehicle_speed_factor": POSITIVE,
        "warmup_s": AT_LEAST_0,
        "clear_behind_m": AT_LEAST_0,
        "clear_ahead_m": AT_LEAST_0,
        "clear_radius_m": AT_LEAST_0,
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    vehicles: int = 60
    """Background vehicles kept alive [count]."""
    pedestrians: int = 30
    """Background pedestrians kept alive [count]."""
    vehicle_speed_factor: float = 1.0
    """Multiplier on the lane speed limit SUMO drivers aim for."""
    warmup_s: float = 20.0
    """The town drives this long before the ego is inserted [s] (0 = the ego starts with the
    traffic as inserted). Long enough for the queues at the town's signals to form (their
    cycles are 30-90 s; vehicles are inserted moving, so most are where they would be sooner)."""
    clear_behind_m: float = 40.0
    """Background vehicles in the ego's lane up to this far behind its start are removed after
    the warm-up [m]: a car arriving at 14 m/s needs ~25 m to stop behind a standing ego."""
    clear_ahead_m: float = 10.0
    """... and up to this far ahead of its centre [m] (SUMO cannot insert the ego on a car)."""
    clear_radius_m: float = 0.0
    """... and every background vehicle this close to its start, whatever its heading [m]
    (0 = none). Off by default: clearing 20 m around the start took the queues standing there
    with it (first-second speed near the ego 1.17 × the 30-90 s mean instead of 1.05); a car
    turning onto the ego's lane that SUMO will not insert the ego in front of is moved away
    only then (``Episode``'s 60 m room, a second insertion try)."""


class BackgroundTraffic:
    """Keeps ``config.vehicles`` vehicles and ``config.pedestrians`` walkers on the network."""

    def __init__(
        self,
        network: NetworkMap,
        config: TrafficConfig,
        seed: int,
        avoid_edges: tuple[str, ...] = (),
    ) -> None:
        self.network = network
        self.config = config
        self.rng = np.random.default_rng([int(seed), 7919])
        avoid = set(avoid_edges)
        self._edges = [e for e in network.driving_edges if e not in avoid]
        self._walk_edges = list(network.walking_edges)
        self._veh_count = 0
        self._ped_count = 0
        self._alive_veh: set[str] = set()
        self._alive_ped: set[str] = set()
        self._calls = 0
        self._away: tuple[float, float, float] | None = None
        """(x, y, r²) of a disc new actors must not start in (while one is cleared)."""

    def _new_vehicle(self) -> None:
        for _ in range(10):
            a, b = self.rng.choice(len(self._edges), size=2, replace=False)
            route = libsumo.simulation.findRoute(self._edges[a], self._edges[b])
            if len(route.edges) < 2:
                continue
            vid = f"bg_v{self._veh_count}"
            self._veh_count += 1
            rid = f"__r_{vid}"
            libsumo.route.add(rid, list(route.edges))
            length = self.network.edge_length(self._edges[a])
            pos = float(self.rng.uniform(0.0, max(length - 5.0, 0.0)))
            if not self._outside(self._edges[a], pos):
                continue
            libsumo.vehicle.add(
                vid, rid, depart="now", departPos=f"{pos:.1f}", departLane="best", departSpeed="max"
            )
            if self.config.vehicle_speed_factor != 1.0:
                libsumo.vehicle.setSpeedFactor(vid, self.config.vehicle_speed_factor)
            self._alive_veh.add(vid)
            return

    def _new_pedestrian(self) -> None:
        if len(self._walk_edges) < 2:
            return
        for _ in range(10):
            a, b = self.rng.choice(len(self._walk_edges), size=2, replace=False)
            start, end = self._walk_edges[a], self._walk_edges[b]
            stages = libsumo.simulation.findIntermodalRoute(start, end)
            if not stages or not stages[0].edges:
                continue
            pid = f"bg_p{self._ped_count}"
            self._ped_count += 1
            pos = float(self.rng.uniform(0.0, self.network.edge_length(start)))
            if not self._outside(start, pos):
                continue
            libsumo.person.add(pid, start, pos)
            for stage in stages:
                libsumo.person.appendStage(pid, stage)
            self._alive_ped.add(pid)
            return

    def populate(self) -> None:
        """Insert the initial population."""
        for _ in range(self.config.vehicles):
            self._new_vehicle()
        for _ in range(self.config.pedestrians):
            self._new_pedestrian()

    def warmup_end_s(self, step_length_s: float = STEP_LENGTH_S) -> float:
        """SUMO's time when :meth:`warm_up` is done [s] (whole steps of ``step_length_s``)."""
        return round(self.config.warmup_s / step_length_s) * step_length_s

    def warm_up(self, steps: int | None = None) -> None:
        """Let the town drive :attr:`TrafficConfig.warmup_s` before the ego is inserted.

        ``steps``: only this many of the warm-up's steps (a saved warm-up stops one short,
        ``runtime/warm_start.py``).
        """
        if steps is None:
            steps = self.warmup_steps()
        for _ in range(steps):
            libsumo.simulationStep()
            self.top_up()

    def snapshot(self) -> dict[str, Any]:
        """What this manager knows beyond SUMO's own state: its RNG, counters and live ids.

        Saved beside a SUMO state file (``runtime/warm_start.py``) and handed back to
        :meth:`restore` after ``loadState``, so that the restored town tops itself up with the
        very trips the fresh one would have drawn.
        """
        return {
            "rng": copy.deepcopy(self.rng.bit_generator.state),
            "veh_count": self._veh_count,
            "ped_count": self._ped_count,
            "alive_veh": set(self._alive_veh),
            "alive_ped": set(self._alive_ped),
            "calls": self._calls,
        }

    def restore(self, snapshot: dict[str, Any]) -> None:
        """Take the state :meth:`snapshot` returned (the SUMO state it goes with is loaded)."""
        self.rng.bit_generator.state = copy.deepcopy(snapshot["rng"])
        self._veh_count = int(snapshot["veh_count"])
        self._ped_count = int(snapshot["ped_count"])
        self._alive_veh = set(snapshot["alive_veh"])
        self._alive_ped = set(snapshot["alive_ped"])
        self._calls = int(snapshot["calls"])

    def warmup_steps(self) -> int:
        """The warm-up's length [steps of SUMO's running step length]."""
        return round(self.config.warmup_s / libsumo.simulation.getDeltaT())

    def clear_start(self, x: float, y: float, yaw: float, keep: set[str]) -> list[str]:
        """Remove background vehicles from the lane around an ego about to start at (x, y).

        Removes every vehicle (not in ``keep``: the scenario's actors) whose centre lies within
        a lane's half width of the line through (x, y) along ``yaw`` and from
        :attr:`TrafficConfig.clear_behind_m` behind to :attr:`TrafficConfig.clear_ahead_m`
        ahead, heading the same way, or within :attr:`TrafficConfig.clear_radius_m` of it;
        each is replaced elsewhere. Returns the removed ids.
        """
        cos_y, sin_y = math.cos(yaw), math.sin(yaw)
        removed: list[str] = []
        for vid in libsumo.vehicle.getIDList():
            if vid in keep:
                continue
            fx, fy = libsumo.vehicle.getPosition(vid)
            heading = sumo_angle_to_yaw(libsumo.vehicle.getAngle(vid))
            half = 0.5 * libsumo.vehicle.getLength(vid)
            cx, cy = fx - half * math.cos(heading), fy - half * math.sin(heading)
            along = (cx - x) * cos_y + (cy - y) * sin_y
            across = -(cx - x) * sin_y + (cy - y) * cos_y
            in_lane = (
                -self.config.clear_behind_m <= along <= self.config.clear_ahead_m
                and abs(across) <= LANE_HALF_WIDTH_M
                and math.cos(heading - yaw) > 0.0
            )
            if in_lane or math.hypot(along, across) <= self.config.clear_radius_m:
                removed.append(vid)
        self._remove_and_replace(removed, [], x, y, self.config.clear_behind_m)
        return removed

    def replace_unrestorable(self) -> list[str]:
        """Replace elsewhere every background car that a saved SUMO state cannot bring back.

        Each kind was found by a crash of SUMO 1.28 in the steps after restoring one
        (``runtime/warm_start.py``, bisected to the one car of the state): a car inside a
        junction (on an internal lane), a car whose back is still on the lane before its own
        (lane position < its length), and a car on a lane of an edge not on its route (a SUMO
        driver overtaking over the opposite lane). A warm-up is saved without them: of the
        town's 60 cars, those few are put elsewhere at its last step.
        """
        gone = []
        for vid in sorted(self._alive_veh):
            road = libsumo.vehicle.getRoadID(vid)
            if not road:
                continue  # not inserted yet
            in_junction = road.startswith(":")
            straddles = libsumo.vehicle.getLanePosition(vid) < libsumo.vehicle.getLength(vid)
            against = not in_junction and road not in libsumo.vehicle.getRoute(vid)
            if in_junction or straddles or against:
                gone.append(vid)
        if gone:
            self._remove_and_replace(gone, [], 0.0, 0.0, 0.0)
        return gone

    def ids(self) -> set[str]:
        """The background vehicles and walkers alive now."""
        return self._alive_veh | self._alive_ped

    def clear_disc(self, x: float, y: float, radius_m: float, keep: set[str]) -> None:
        """Remove the background within ``radius_m`` of (x, y); replace each outside the disc.

        Where a mini-scenario re-inserts the actors that surrounded its failure, the warmed-up
        traffic around the spot makes room for them (``keep``: the scenario's own actors).
        """
        r2 = radius_m * radius_m
        gone_veh = [
            v
            for v in libsumo.vehicle.getIDList()
            if v in self._alive_veh
            and v not in keep
            and _dist2(libsumo.vehicle.getPosition(v), x, y) <= r2
        ]
        gone_ped = [
            p
            for p in libsumo.person.getIDList()
            if p in self._alive_ped
            and p not in keep
            and _dist2(libsumo.person.getPosition(p), x, y) <= r2
        ]
        self._remove_and_replace(gone_veh, gone_ped, x, y, radius_m)

    def _remove_and_replace(
        self, vehicles: list[str], walkers: list[str], x: float, y: float, radius_m: float
    ) -> None:
        """Remove these actors from SUMO; each background one gets a new one outside the disc."""
        for vid in vehicles:
            libsumo.vehicle.remove(vid)
        for pid in walkers:
            libsumo.person.remove(pid)
        self._away = (x, y, radius_m * radius_m)
        try:
            for vid in vehicles:
                if vid in self._alive_veh:
                    self._alive_veh.discard(vid)
                    self._new_vehicle()
            for pid in walkers:
                if pid in self._alive_ped:
                    self._alive_ped.discard(pid)
                    self._new_pedestrian()
        finally:
            self._away = None

    def _outside(self, edge: str, pos: float) -> bool:
        """Whether a new actor at ``pos`` on ``edge`` lies outside the disc being cleared."""
        if self._away is None:
            return True
        x, y, r2 = self._away
        px, py = libsumo.simulation.convert2D(edge, pos)
        return _dist2((px, py), x, y) > r2

    def top_up(self) -> None:
        """Replace actors that arrived (call once per step; cheap when nothing arrived)."""
        arrived = libsumo.simulation.getArrivedIDList()
        if arrived:
            for vid in arrived:
                if vid in self._alive_veh:
                    self._alive_veh.discard(vid)
                    self._new_vehicle()
        self._calls += 1
        if self._alive_ped and self._calls % 20 == 0:
            # persons do not show in getArrivedIDList; look for finished walks once a second
            alive = set(libsumo.person.getIDList())
            gone = sorted(p for p in self._alive_ped if p not in alive)
            for pid in gone:
                self._alive_ped.discard(pid)
                self._new_pedestrian()


def _dist2(xy: tuple[float, float], x: float, y: float) -> float:
    return (xy[0] - x) ** 2 + (xy[1] - y) ** 2
