"""How exactly do mined minis rebuild their failure's first frame?

For every mini-scenario in the given directories (``mine``'s output), starts it (seed 0) and
compares its first frame, one simulation step after the snapshot it was built from, with the
log's own frame of that step (``/actors``: every actor in the logged ego's 50 m context) and the
snapshot's speeds: for each background actor there, rebuilt or not, position error, speed
error; and each signal's state. Reports the share of actors rebuilt within 1 m and 1 m/s, the
worst errors, and what was skipped at mine time and why.

Usage: python benchmarks/bench_mini_rebuild.py MINED_DIR [MINED_DIR ...]
Writes benchmarks/results/mini_rebuild.json.
"""

from __future__ import annotations

import argparse
import json
import math
from collections import Counter
from pathlib import Path

import libsumo

from defix_sumo.record.reader import read_log
from defix_sumo.resources import project_root
from defix_sumo.runtime.episode import EgoStart, Episode, EpisodeConfig
from defix_sumo.sim.mini_scenario import mini_spec
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.scenario_file import load_scenario
from defix_sumo.sim.surroundings import SNAPSHOT_PREFIX, actor_pose

ROOT = project_root()
NEAR_M = 50.0
STEP_S = 0.05


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mined", type=Path, nargs="+")
    parser.add_argument("--out", type=Path, default=ROOT / "benchmarks" / "results")
    args = parser.parse_args()
    net = NetworkMap(ROOT / "networks" / "town05.net.xml")
    minis = 0
    compared = exact = 0
    worst_pos = worst_speed = 0.0
    missing: Counter[str] = Counter()
    signals = signals_same = 0
    skipped: Counter[str] = Counter()
    for directory in args.mined:
        report = json.loads((directory / "failures.json").read_text())
        for line in report["skipped"]:
            why = line.split("(", 1)[-1].split(" ", 3)[:3] if "(" in line else [line[:40]]
            skipped[" ".join(why)] += 1
        for path in sorted(directory.glob("*.rou.xml")):
            scenario = load_scenario(path, net)
            spec, around = mini_spec(scenario), scenario.surroundings
            if spec is None or around is None:
                continue
            minis += 1
            log = read_log(Path(spec.source_log), topics=("/surroundings", "/actors"))
            logged = next(
                (m for _, m in log.topic("/surroundings") if m["time_s"] == around.time_s), None
            )
            scene = next(
                (m for t, m in log.topic("/actors") if abs(t - around.time_s - STEP_S) < 1e-6),
                None,
            )
            if logged is None or scene is None:
                continue
            speeds = {a["id"]: a["speed_mps"] for a in (*logged["vehicles"], *logged["walkers"])}
            episode = Episode(
                net,
                scenario,
                0,
                EpisodeConfig(camera_every_n=0),
                needs_raster=False,
                start=EgoStart.for_mini(spec, 0),
                mini=spec,
            )
            episode.reset()
            for entity in scene["entities"]:
                if not entity["id"].startswith("bg_"):
                    continue
                pos = entity["cubes"][0]["pose"]["position"]
                if math.hypot(pos["x"] - around.ego_x, pos["y"] - around.ego_y) > NEAR_M:
                    continue
                compared += 1
                kind = entity["metadata"][0]["value"]
                rebuilt = actor_pose(SNAPSHOT_PREFIX + entity["id"])
                if entity["id"] not in speeds or rebuilt is None:
                    missing[kind] += 1
                    continue
                gap = math.hypot(rebuilt[0] - pos["x"], rebuilt[1] - pos["y"])
                dv = abs(rebuilt[2] - speeds[entity["id"]])
                worst_pos, worst_speed = max(worst_pos, gap), max(worst_speed, dv)
                exact += gap <= 1.0 and dv <= 1.0
            for s in around.signals:
                signals += 1
                signals_same += libsumo.trafficlight.getRedYellowGreenState(s.id) == s.state
            episode.close()
    result = {
        "minis": minis,
        "actors_within_50m": compared,
        "rebuilt_within_1m_1mps": exact,
        "not_rebuilt": dict(missing),
        "worst_position_error_m": round(worst_pos, 3),
        "worst_speed_error_mps": round(worst_speed, 3),
        "signals": signals,
        "signals_same_state": signals_same,
        "skipped_at_mine_time": dict(skipped),
    }
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "mini_rebuild.json").write_text(json.dumps(result, indent=2) + "\n")
    print(json.dumps(result, indent=2))


if __name__ == "__main__":
    main()
