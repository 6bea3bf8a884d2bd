"""Warm towns saved once and restored at every reset: a training reset for less than a fresh one.

A ``train-rl`` run resets its mini-scenarios about a thousand times. A fresh reset starts SUMO,
inserts the background traffic and lets the town drive its 20 s warm-up (``sim/traffic.py``),
about half of a collector's frame (docs/benchmarks.md, "Where a run's CPU goes"). What the
warm-up produces depends on the scenario, the episode's options and the seed, not on where the
ego starts or what it does next. So :class:`WarmStarts` saves it once per key with SUMO's
``saveState`` — its random streams and walkers included (``--save-state.rng``,
``--save-state.transportables``, ``sim/world.sumo_command``) — beside the Python state that
goes with it (the background manager's RNG, counters and ids, the director's actors), and every
reset with that key starts SUMO from the saved state (``World.restart_from_state``).

Every episode of a key — the first too, which is itself restarted from the state it saved — is
the same episode for the same start and actions, step for step, whatever ran before in the
process (``tests/runtime/test_warm_start.py``). It is not the episode a plain fresh reset of
that seed gives (what SUMO draws after a restore differs from what it draws in the simulation
that warmed up, :data:`SUMO_ARGS`), so a trainer that uses it changes how it draws its episodes:
a fixed pool of seeds per environment (``envs/driving.EnvConfig.warm_pool``).

SUMO 1.28 restores some cars wrongly and then crashes: the saved warm-up holds none of them
(``BackgroundTraffic.replace_unrestorable``). The cache lives in one process (libsumo runs one
simulation per process), in a temporary directory of its own, keyed by a digest of everything
that decides the warm-up; nothing outlives the process, so no state file can go stale across
code or config changes.
"""

from __future__ import annotations

import copy
import hashlib
import re
import tempfile
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import libsumo

from defix_sumo.sim.director import ScenarioDirector
from defix_sumo.sim.scenario_file import Scenario
from defix_sumo.sim.traffic import BackgroundTraffic
from defix_sumo.sim.world import World

SUMO_ARGS = ("--route-steps", "0")
"""What a warm episode adds to SUMO's command line: the scenario's route file read whole at the
start. SUMO reads it ahead one departure at a time, so a mini's re-inserted vehicles, which all
depart at the ego's start, are partly still in the file when the warm-up is saved, and a
restored state would lack them. (Reading it whole changes the draw of their speed factors: the
plain fresh episode keeps SUMO's default.)"""

MAX_WARM_TOWNS = 512
"""Warm towns one process keeps [count] (the oldest file goes first). A state file of the town
with its 60 vehicles and 30 walkers is ~60 kB; 19 minis × a pool of 8 seeds is 152."""


@dataclass(slots=True)
class WarmTown:
    """One saved warm-up: SUMO's state file and the Python state beside it."""

    state_file: Path
    traffic: dict[str, Any]
    """:meth:`BackgroundTraffic.snapshot`."""
    actors: list[Any]
    """Deep copies of the director's actors (their released/done flags)."""
    roles: dict[str, str]
    static_ids: set[str]
    director_warnings: list[str]


class WarmStarts:
    """The warm towns of one process (one per key), in a temporary directory of their own."""

    def __init__(self, max_towns: int = MAX_WARM_TOWNS) -> None:
        self.max_towns = int(max_towns)
        self._dir: tempfile.TemporaryDirectory[str] | None = None
        self._towns: OrderedDict[str, WarmTown] = OrderedDict()
        self.saved = 0
        """Warm-ups run and saved [count]."""
        self.restored = 0
        """Resets that restored a saved warm-up [count]."""
        self._start_counts: dict[str, int] = {}

    @staticmethod
    def key(scenario: Scenario, seed: int, options: Any, network_path: Path) -> str:
        """The digest of everything that decides a warm-up.

        The scenario file's bytes (its actors, traffic and surroundings), the network, the seed
        and the episode's world and traffic options (``options``: their ``repr``).
        """
        h = hashlib.sha256()
        h.update(Path(scenario.path).read_bytes())
        h.update(str(Path(network_path).resolve()).encode())
        h.update(f"|{int(seed)}|{options!r}".encode())
        return h.hexdigest()

    def get(self, key: str) -> WarmTown | None:
        """The saved town of ``key``, or ``None``."""
        town = self._towns.get(key)
        if town is not None:
            self._towns.move_to_end(key)
        return town

    def _path(self, name: str) -> Path:
        if self._dir is None:
            self._dir = tempfile.TemporaryDirectory(prefix="defix_sumo_warm_")
        return Path(self._dir.name) / name

    def mark_start(self) -> None:
        """Note SUMO's random-stream counters at a fresh start (before any warm-up draw).

        SUMO saves a random stream as the number of draws since it was seeded and restores it
        by seeding and drawing that many; but its counters run on over every simulation of the
        process, so a state saved in a process's second simulation would be restored with the
        first one's draws added. :meth:`save` writes the draws since this mark instead.
        """
        path = self._path("start.xml")
        libsumo.simulation.saveState(str(path))
        self._start_counts = _rng_counts(path.read_text())

    def save(
        self, key: str, world: World, director: ScenarioDirector, traffic: BackgroundTraffic
    ) -> WarmTown:
        """Save the running simulation's warm-up under ``key``.

        SUMO is one step short of the warm-up's end, and :meth:`mark_start` was called at its
        start. Cars a state cannot bring back are first replaced elsewhere
        (:meth:`~defix_sumo.sim.traffic.BackgroundTraffic.replace_unrestorable`).
        """
        traffic.replace_unrestorable()
        path = self._path(f"{key[:24]}.xml")
        libsumo.simulation.saveState(str(path))
        path.write_text(_rebase_rng_counts(path.read_text(), self._start_counts))
        town = WarmTown(
            state_file=path,
            traffic=traffic.snapshot(),
            actors=copy.deepcopy(director.actors),
            roles=dict(world.roles),
            static_ids=set(world.static_ids),
            director_warnings=list(director.warnings),
        )
        self._towns[key] = town
        self.saved += 1

        while len(self._towns) > self.max_towns:
            _, old = self._towns.popitem(last=False)
            old.state_file.unlink(missing_ok=True)
        return town

    def restore(
        self, town: WarmTown, world: World, director: ScenarioDirector, traffic: BackgroundTraffic
    ) -> None:
        """Put the Python state back where ``town`` was saved (SUMO started from its state)."""
        traffic.restore(town.traffic)
        director.actors = copy.deepcopy(town.actors)
        director.warnings = list(town.director_warnings)
        director.reassert()
        world.roles.clear()
        world.roles.update(town.roles)
        world.static_ids.clear()
        world.static_ids.update(town.static_ids)
        self.restored += 1

    def close(self) -> None:
        """Remove every saved file (idempotent)."""
        self._towns.clear()
        if self._dir is not None:
            self._dir.cleanup()
            self._dir = None


_RNG_ATTR = re.compile(r"(<rngState\b[^>]*>)")
_COUNT_ATTR = re.compile(r'(\S+)="(\d+)"')
_LANE_RNG = re.compile(r'<rngLane index="(\d+)" state="(\d+)"')


def _rng_counts(state_xml: str) -> dict[str, int]:
    """A state file's random-stream counters: ``rngState`` attributes, ``lane.K`` per lane."""
    counts: dict[str, int] = {}
    head = _RNG_ATTR.search(state_xml)
    if head is not None:
        counts.update((k, int(v)) for k, v in _COUNT_ATTR.findall(head.group(1)))
    counts.update((f"lane.{i}", int(v)) for i, v in _LANE_RNG.findall(state_xml))
    return counts


def _rebase_rng_counts(state_xml: str, start: dict[str, int]) -> str:
    """``state_xml`` with each random-stream counter less its value at the start (``start``)."""

    def head(match: re.Match[str]) -> str:
        return _COUNT_ATTR.sub(
            lambda m: f'{m.group(1)}="{int(m.group(2)) - start.get(m.group(1), 0)}"',
            match.group(1),
        )

    def lane(match: re.Match[str]) -> str:
        index, count = match.group(1), int(match.group(2))
        return f'<rngLane index="{index}" state="{count - start.get(f"lane.{index}", 0)}"'

    return _LANE_RNG.sub(lane, _RNG_ATTR.sub(head, state_xml, count=1))
