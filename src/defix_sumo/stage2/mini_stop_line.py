"""The red light just past a mini's success line: part of what fixing the failure means.

A policy that passes its stuck car or box and then drives over the red light 11 m on has traded
one failure for another (docs/results.md, "Static obstacles behind queues": `short`'s `f006`).
Its episode ended at the success line, before that light, so training never paid the red light's
penalty and evaluation counted the pass. Where a route's next stop line lies within
:data:`STOP_LINE_REACH_M` of the success line, the mini records it
(``defix.mini.stop_line_progress_m``), forbids red lights, and gives the drive there time: the
episode then succeeds once the ego's front is over that line or the ego stands before it at red
or yellow (:func:`defix_sumo.sim.mini_scenario.mini_outcome`).
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import replace
from pathlib import Path

from defix_sumo.sim.mini_scenario import MINI_PREFIX, MiniSpec, mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
from defix_sumo.sim.scenario_model import EgoSpec
from defix_sumo.sim.scenario_xml import ScenarioError
from defix_sumo.stage2.mine import episode_limit
from defix_sumo.stage2.mini_variations import ego_of, param_elements, set_param

STOP_LINE_REACH_M = 30.0
"""A stop line at most this far past the success line belongs to the mini [m]: about 4 s at the
7 m/s the ego drives off at, while its actor is still in the raster and the classifier still
hands the policy the wheel (`short`'s `f006`: 11 m, `f023` and `f044`: 26 m; the static-obstacle
training minis' next lights lie 41-86 m on)."""


def through_stop_line(
    spec: MiniSpec, stop_lines_m: Iterable[float], yield_s: float = 0.0
) -> MiniSpec:
    """``spec`` with the first stop line within reach past its success line, if there is one.

    ``stop_lines_m``: the route's stop lines (arc lengths [m], as the world's route geometry
    gives them). The episode limit grows to cover the drive to that line
    (:func:`defix_sumo.stage2.mine.episode_limit`, ``yield_s`` as there). A spec whose route has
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
    geometry = network.route_geometry(ego.edges, ego.depart_lane)
    kind = SCENARIO_KINDS.get(spec.scenario_kind)
    return through_stop_line(
        spec, (s.s_m for s in geometry.stop_lines), kind.yield_s if kind else 0.0
    )


def add_stop_line(path: Path, network: NetworkMap) -> MiniSpec:
    """Rewrite the mini file ``path`` with :func:`through_stop_line`; returns its new spec.

    Only the ego's ``defix.mini.stop_line_progress_m``, ``forbid`` and ``max_steps`` params
    change; a mini whose spec stays the same keeps its bytes.
    """
    scenario = load_scenario(path, network)
    spec = mini_spec(scenario)
    if spec is None:
        raise ScenarioError(path, '<vehicle id="ego">', f"{MINI_PREFIX}* params (a mini-scenario)")
    new = spec_through_stop_line(spec, scenario.ego, network)
    line_key = MINI_PREFIX + "stop_line_progress_m"
    old_params, new_params = spec.to_params(), new.to_params()
    if old_params == new_params:
        return spec
    parser = ET.XMLParser(target=ET.TreeBuilder(insert_comments=True))  # keep the file's notes
    root = ET.parse(path, parser).getroot()
    ego = ego_of(root)
    assert ego is not None  # load_scenario found it
    if line_key not in new_params and (old := param_elements(ego).get(line_key)) is not None:
        ego.remove(old)
    for key in ("forbid", "max_steps", "stop_line_progress_m"):
        if MINI_PREFIX + key in new_params:
            set_param(ego, MINI_PREFIX + key, new_params[MINI_PREFIX + key])
    ET.indent(root)
    ET.ElementTree(root).write(path, encoding="unicode", xml_declaration=False)
    return new
