"""Training variations of mined mini-scenarios: the same failure, other timings and starts.

A mined mini is one site, one timing and one traffic draw; a policy trained on two of them
learns those two. A variation keeps the mini's site, route and surroundings and draws anew:

* each timing param of its failure actor (the kind's ``ParamSpec.timing`` params: trigger
  distance, speed, lead time, deceleration), scaled by a factor in :data:`TIMING_SCALE`;
* the ego's start window, shifted by up to :data:`START_SHIFT_M` (never closer than
  :data:`MIN_START_M` to the spot).

Traffic seeds are drawn anew at every training reset already. Each variation records what it
was derived from (``defix.mini.variation_of``, the source file and failure group) and the values
drawn (``defix.mini.variation``), and is checked by the scenario reader before it is written.
Variations are for training only: held-out evaluation stays on mined minis.
"""

from __future__ import annotations

import random
import xml.etree.ElementTree as ET
from collections.abc import Callable
from pathlib import Path

from defix_sumo.sim.mini_scenario import MINI_PREFIX
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
from defix_sumo.sim.scenario_xml import ScenarioError

TIMING_SCALE = (0.75, 1.3)
"""Range of the factor a timing param is scaled by (uniform)."""
START_SHIFT_M = 8.0
"""The start window moves by up to this much either way [m]."""
MIN_START_M = 5.0
"""...but starts no closer to the failure spot than this [m]."""


def param_elements(elem: ET.Element) -> dict[str, ET.Element]:
    """An element's ``<param>`` children by key."""
    return {str(p.get("key")): p for p in elem.findall("param")}


def set_param(elem: ET.Element, key: str, value: str) -> None:
    """Set (or add) the ``<param>`` ``key`` of ``elem``."""
    found = param_elements(elem).get(key)
    if found is None:
        found = ET.SubElement(elem, "param", {"key": key})
    found.set("value", value)


def ego_of(root: ET.Element) -> ET.Element | None:
    """The ``<vehicle>`` of a scenario tree whose ``defix.role`` is ``ego`` (``None``: none)."""
    for v in root.iter("vehicle"):
        role = param_elements(v).get("defix.role")
        if role is not None and role.get("value") == "ego":
            return v
    return None


def actor_of(root: ET.Element, actor_id: str) -> ET.Element | None:
    """The scenario actor (``<vehicle>`` or ``<person>``) with this id (``None``: none)."""
    return next(
        (a for a in [*root.iter("vehicle"), *root.iter("person")] if a.get("id") == actor_id),
        None,
    )


def vary_mini(source: Path, out: Path, rng: random.Random, index: int) -> Path:
    """Write one variation of the mini ``source`` to ``out``; returns its path.

    Raises:
        ScenarioError: ``source`` is not a mini-scenario with a failure actor.
    """
    root = ET.parse(source).getroot()
    ego = ego_of(root)
    if ego is None:
        raise ScenarioError(source, "<vehicle> ego", "an ego vehicle (a mini-scenario)")
    ego_params = param_elements(ego)
    actor_id = ego_params.get(MINI_PREFIX + "actor")
    if actor_id is None:
        raise ScenarioError(source, f"{MINI_PREFIX}actor", "the failure actor of a mined mini")
    actor = actor_of(root, str(actor_id.get("value")))
    if actor is None:
        raise ScenarioError(
            source, f"{MINI_PREFIX}actor {actor_id.get('value')!r}", "an actor of this file"
        )
    kind = SCENARIO_KINDS[str(param_elements(actor)["defix.kind"].get("value"))]
    drawn: list[str] = []
    for name, spec in kind.numeric.items():
        if not spec.timing:
            continue
        key = f"defix.{name}"
        current = param_elements(actor).get(key)
        base = float(current.get("value", "0")) if current is not None else spec.default
        if base is None:
            continue
        value = max(spec.minimum, base * rng.uniform(*TIMING_SCALE))
        set_param(actor, key, f"{value:.3g}")
        drawn.append(f"{name}={value:.3g}")
    lo = float(ego_params[MINI_PREFIX + "start_min_m"].get("value", "3"))
    hi = float(ego_params[MINI_PREFIX + "start_max_m"].get("value", "10"))
    shift = rng.uniform(-START_SHIFT_M, START_SHIFT_M)
    lo, hi = max(MIN_START_M, lo + shift), max(MIN_START_M, hi + shift)
    set_param(ego, MINI_PREFIX + "start_min_m", f"{lo:.1f}")
    set_param(ego, MINI_PREFIX + "start_max_m", f"{hi:.1f}")
    drawn.append(f"start={lo:.1f}-{hi:.1f}m")
    return write_derived(root, source, out, f"v{index}", " ".join(drawn))


def write_derived(root: ET.Element, source: Path, out: Path, tag: str, drawn: str) -> Path:
    """Write a mini derived from ``source`` as ``out/SOURCE_TAG.rou.xml``, saying so in its ego.

    The ego records its source and failure group (``defix.mini.variation_of``) and what was
    drawn (``defix.mini.variation``); its route id gets ``_TAG``, so each derived mini is a
    route of its own in a summary.
    """
    ego = ego_of(root)
    if ego is None:
        raise ScenarioError(source, "<vehicle> ego", "an ego vehicle (a mini-scenario)")
    ego_params = param_elements(ego)
    group = ego_params.get(MINI_PREFIX + "group")
    origin = f"{source.name} ({group.get('value')})" if group is not None else source.name
    set_param(ego, MINI_PREFIX + "variation_of", origin)
    set_param(ego, MINI_PREFIX + "variation", drawn)
    route_id = ego_params.get("defix.route_id")
    if route_id is not None:
        route_id.set("value", f"{route_id.get('value')}_{tag}")
    path = out / f"{source.stem.removesuffix('.rou')}_{tag}.rou.xml"
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="unicode", xml_declaration=False)
    return path


def vary_minis(
    sources: list[Path], out: Path, per_mini: int, seed: int, network: NetworkMap
) -> list[Path]:
    """``per_mini`` variations of every mini in ``sources``, written to ``out`` and read back.

    The sources themselves are copied beside them, so ``out`` is a training set of its own.
    One seeded ``random.Random`` draws them all: the same call writes the same files.
    """
    return derived_set(
        sources,
        out,
        seed,
        network,
        lambda source, rng: [vary_mini(source, out, rng, k) for k in range(per_mini)],
    )


def derived_set(
    sources: list[Path],
    out: Path,
    seed: int,
    network: NetworkMap,
    derive: Callable[[Path, random.Random], list[Path]],
) -> list[Path]:
    """A training set in ``out``: each source copied, then the minis ``derive`` writes from it.

    ``derive(source, rng)`` writes into ``out`` and returns the paths; each is read back
    against ``network`` (a derived mini that does not read is a bug: it raises here). One
    ``random.Random(seed)`` is passed to every call, sources in sorted order.
    """
    out.mkdir(parents=True, exist_ok=True)
    rng = random.Random(seed)
    written: list[Path] = []
    for source in sorted(sources):
        copy = out / source.name
        copy.write_text(source.read_text())
        written.append(copy)
        for path in derive(source, rng):
            load_scenario(path, network)
            written.append(path)
    return written
