"""Training minis of a car in the road with a queue behind it: the same failure, a longer wait.

Where traffic is dense, cars queue behind a stuck car before the ego arrives, and the ego
meets the failure from the back of the queue: the car ahead of it is an ordinary car standing
in traffic, the stuck one two or five cars on. Three of the seven stuck-car minis mined from
the IL agent's `long` drives start so, and no policy trained on the mined `train-fit` minis
passes them (0-1 of 30 starts each), although most of their starts are passable in
hindsight; only 4 of the 22 training minis have any queue. Measured in docs/results.md ("Stuck
vehicles at other sites and behind queues"), these minis did not teach the pass either.

A queue mini keeps the mined mini's site, actor, surroundings, success line and start offsets,
stands 1 to :data:`MAX_QUEUE_CARS` ordinary cars behind the actor in its lane (re-inserted
like the logged surroundings, :mod:`defix_sumo.sim.surroundings_file`, at rest, SUMO's default
car and gap), moves the failure spot back by the queue's length so the ego starts behind it,
and lengthens the limit by the drive that adds (:func:`defix_sumo.stage2.mine.episode_limit`).
Each records what it was derived from (``defix.mini.variation_of``) and the queue drawn
(``defix.mini.variation``), and is read back by the scenario reader before it counts. Like
the other variations (:mod:`defix_sumo.stage2.mini_variations`) they are for training only.
"""

from __future__ import annotations

import random
import xml.etree.ElementTree as ET
from pathlib import Path

from sumolib import geomhelper

from defix_sumo.sim.mini_scenario import MINI_PREFIX
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
from defix_sumo.sim.scenario_xml import ScenarioError
from defix_sumo.sim.surroundings import VehicleSnapshot
from defix_sumo.sim.surroundings_file import (
    LANE_PARAM,
    POSE_PARAM,
    SURROUNDING_ROLE,
    vehicle_element,
)
from defix_sumo.stage2.mine import episode_limit
from defix_sumo.stage2.mini_variations import (
    actor_of,
    derived_set,
    ego_of,
    param_elements,
    set_param,
    write_derived,
)

QUEUE_KINDS = ("stuck_vehicle", "static_obstacle")
"""Kinds whose actor stands in the ego's lane, so traffic queues behind it."""
MAX_QUEUE_CARS = 3
"""At most this many cars queue behind the actor (the mined `long` minis have 2 to 5)."""
QUEUE_CAR_TYPE = "DEFAULT_VEHTYPE"
QUEUE_CAR_LENGTH_M = 5.0
"""SUMO's default passenger car [m]."""
QUEUE_GAP_M = 2.5
"""SUMO's default ``minGap``: the gap a queued car leaves to the one ahead [m]."""
SAME_LANE_M = 1.6
"""A car's centre this near the ego's route line stands in the ego's lane [m] (half a lane)."""
DEFAULT_ACTOR_LENGTH_M = 5.0
"""An actor whose ``<vType>`` gives no length [m] (SUMO's default)."""


def _value(elem: ET.Element, key: str) -> str | None:
    found = param_elements(elem).get(key)
    return None if found is None else found.get("value")


def _actor_length_m(root: ET.Element, actor: ET.Element) -> float:
    for vtype in root.iter("vType"):
        if vtype.get("id") == actor.get("type"):
            return float(vtype.get("length", DEFAULT_ACTOR_LENGTH_M))
    return DEFAULT_ACTOR_LENGTH_M


def _clear_start(
    root: ET.Element, ego: ET.Element, network: NetworkMap, span_m: tuple[float, float]
) -> None:
    """Drop the logged cars in the ego's lane over ``span_m`` of its route: where it now starts.

    The ego moved back by the queue's length, onto cars that stood behind it in the log.
    """
    route = ego.find("route")
    edges = tuple((route.get("edges", "") if route is not None else "").split())
    lane = ego.get("departLane", "0")
    geometry = network.route_geometry(edges, int(lane) if lane.isdigit() else None)
    line = [(float(x), float(y)) for x, y in geometry.xy]
    for vehicle in list(root.findall("vehicle")):
        pose = _value(vehicle, POSE_PARAM)
        if _value(vehicle, "defix.role") != SURROUNDING_ROLE or pose is None:
            continue
        x, y, _ = (float(v) for v in pose.split())
        s_m, off_m = geomhelper.polygonOffsetAndDistanceToPoint((x, y), line)
        if off_m <= SAME_LANE_M and span_m[0] - QUEUE_CAR_LENGTH_M <= s_m <= span_m[1]:
            root.remove(vehicle)


def queue_mini(
    source: Path, out: Path, rng: random.Random, index: int, network: NetworkMap
) -> Path | None:
    """Write one queue mini of the mined mini ``source`` to ``out``; returns its path.

    ``None`` when no car fits between the actor and the start of its edge, or in front of the
    ego's earliest start.

    Raises:
        ScenarioError: ``source`` is not a mined mini of a kind in :data:`QUEUE_KINDS`.
    """
    root = ET.parse(source).getroot()
    ego = ego_of(root)
    actor_id = None if ego is None else _value(ego, MINI_PREFIX + "actor")
    actor = None if actor_id is None else actor_of(root, actor_id)
    if ego is None or actor is None:
        raise ScenarioError(source, f"{MINI_PREFIX}actor", "the failure actor of a mined mini")
    kind = _value(actor, "defix.kind")
    if kind not in QUEUE_KINDS:
        raise ScenarioError(
            source, f"<vehicle id={actor_id!r}>", f"an actor of {' or '.join(QUEUE_KINDS)}"
        )
    route = actor.find("route")
    edges = (route.get("edges", "") if route is not None else "").split()
    lane_id = f"{edges[0]}_{actor.get('departLane', '0')}"
    actor_front_m = float(actor.get("departPos", "0"))
    spot_m = float(_value(ego, MINI_PREFIX + "spot_progress_m") or "nan")
    pass_m = float(_value(ego, MINI_PREFIX + "pass_progress_m") or "nan")
    start_min_m = float(_value(ego, MINI_PREFIX + "start_min_m") or "3")
    start_max_m = float(_value(ego, MINI_PREFIX + "start_max_m") or "10")
    slot_m = QUEUE_CAR_LENGTH_M + QUEUE_GAP_M
    wanted = rng.randint(1, MAX_QUEUE_CARS)
    fronts: list[float] = []
    front_m = actor_front_m - _actor_length_m(root, actor) - QUEUE_GAP_M
    while (
        len(fronts) < wanted
        and front_m >= QUEUE_CAR_LENGTH_M
        and spot_m - (len(fronts) + 1) * slot_m >= start_min_m
    ):
        fronts.append(front_m)
        front_m -= slot_m
    if not fronts:
        return None
    # a logged car standing where the queue goes would overlap it
    for vehicle in list(root.findall("vehicle")):
        if _value(vehicle, "defix.role") != SURROUNDING_ROLE:
            continue
        if _value(vehicle, LANE_PARAM) == lane_id:
            if front_m < float(vehicle.get("departPos", "0")) <= actor_front_m:
                root.remove(vehicle)
    queue_m = len(fronts) * slot_m
    new_spot_m = spot_m - queue_m
    start_span_m = (new_spot_m - start_max_m - slot_m, new_spot_m - start_min_m + slot_m)
    _clear_start(root, ego, network, start_span_m)
    line = network.lane_line(lane_id)
    for i, car_front_m in enumerate(fronts):
        x, y, yaw = line.point_at(car_front_m - QUEUE_CAR_LENGTH_M / 2)
        car = VehicleSnapshot(
            id=f"queue_{i}",
            type=QUEUE_CAR_TYPE,
            lane=lane_id,
            lane_pos_m=car_front_m,
            speed_mps=0.0,
            route=tuple(edges),
            x=x,
            y=y,
            yaw=yaw,
        )
        root.append(vehicle_element(car))
    set_param(ego, MINI_PREFIX + "spot_progress_m", f"{new_spot_m:.2f}")
    for axis in ("spot_x", "spot_y"):  # the spot moved: no longer the logged point
        set_param(ego, MINI_PREFIX + axis, "nan")
    limit = int(_value(ego, MINI_PREFIX + "max_steps") or "0")
    needed = episode_limit(start_max_m, pass_m - new_spot_m, SCENARIO_KINDS[kind].yield_s)
    set_param(ego, MINI_PREFIX + "max_steps", str(max(limit, needed)))
    drawn = f"queue={len(fronts)} ({queue_m:.1f} m) on {lane_id}"
    return write_derived(root, source, out, f"q{index}", drawn)


def queue_minis(
    sources: list[Path], out: Path, per_mini: int, seed: int, network: NetworkMap
) -> list[Path]:
    """``per_mini`` queue minis of every mini in ``sources``, written to ``out`` and read back.

    The sources are copied beside them (``out`` is a training set of its own); one seeded
    ``random.Random`` draws every queue, so the same call writes the same files.
    """

    def with_queues(source: Path, rng: random.Random) -> list[Path]:
        written = (queue_mini(source, out, rng, k, network) for k in range(per_mini))
        return [p for p in written if p is not None]

    return derived_set(sources, out, seed, network, with_queues)
