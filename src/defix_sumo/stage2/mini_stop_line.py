"""Give minis mined before it the red light just past their success line.

A policy that passes its stuck car or box and then drives over the red light 11 m on has traded
one failure for another (docs/results.md, "Static obstacles behind queues": `short`'s `f006`).
Its episode ended at the success line, before that light, so training never paid the red light's
penalty and evaluation counted the pass. ``mine`` now writes that light into a mini
(:func:`defix_sumo.stage2.mine.through_stop_line`); this rewrites a mini file the same way
(``benchmarks/stop_line_minis.py``).
"""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

from defix_sumo.sim.mini_scenario import MINI_PREFIX, MiniSpec, mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.scenario_xml import ScenarioError
from defix_sumo.stage2.mine import spec_through_stop_line
from defix_sumo.stage2.mini_variations import ego_of, param_elements, set_param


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
