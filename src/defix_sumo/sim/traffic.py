"""Background traffic: vehicles and pedestrians at a configurable density, reproducible per seed.

Trips are drawn with a numpy generator seeded from the episode seed, routed by SUMO, and topped up
as they arrive so the density stays constant over a route. Nothing near the ego's start is used
as a depart edge, so the ego is never inserted into a queue.
"""

from __future__ import annotations

import logging
from dataclasses import dataclass

import libsumo
import numpy as np

from defix_sumo.sim.network import NetworkMap

logger = logging.getLogger(__name__)


@dataclass(slots=True)
class TrafficConfig:
    """Background traffic density."""

    vehicles: int = 60
    """Background vehicles kept alive [count]."""
    pedestrians: int = 30
    """Background pedestrians kept alive [count]."""
    vehicle_speed_factor: float = 1.0
    """Multiplier on the lane speed limit SUMO drivers aim for."""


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
            libsumo.vehicle.add(
                vid, rid, depart="now", departPos=f"{pos:.1f}", departLane="best", departSpeed="0"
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
