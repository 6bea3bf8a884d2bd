"""How many stuck-car minis can a pass that knows the whole traffic solve? A privileged ceiling.

The RL policy sees 43 m ahead in one raster frame. This scripted pass knows every SUMO vehicle
on the network (libsumo, any range, its speed and heading) and uses the policy's own actions and
controllers in ``defix_sumo/MiniScenario-v0``: it brakes behind the stuck car until no oncoming
vehicle in the left corridor (0.8–6.5 m to the left, −25 to 150 m ahead) could reach 10 m past
the car within ``--pass-s`` seconds at its current speed and no same-direction car is beside or
behind in that corridor, then holds "lane left" until the car is 7 m behind and "keep lane"
after. What it still fails on is what the minis demand beyond seeing: traffic that turns in
from a side street during the pass, and oncoming cars that stop nose to nose with the ego in
their lane (the ego has no reverse action).

    python benchmarks/gap_oracle.py SCEN_DIR [--seeds 5] [--pass-s 6]

Prints success per mini-scenario and in all; writes benchmarks/results/gap_oracle.json.
"""

from __future__ import annotations

import argparse
import collections
import json
import math
from pathlib import Path

CORRIDOR_LEFT_M = (0.8, 6.5)
"""Lateral band of the lane to the left, in the ego frame [m] (left positive)."""
CORRIDOR_AHEAD_M = (-25.0, 150.0)
"""Longitudinal band watched, in the ego frame [m]."""
CLEAR_BEHIND_M = 7.0
"""The pass ends when the stuck car's centre is this far behind the ego's [m]."""
PASS_ZONE_M = 10.0
"""An oncoming car must not reach this far past the stuck car during the pass [m]."""


def _ego_frame(ego, x: float, y: float) -> tuple[float, float]:  # noqa: ANN001
    from defix_sumo.control.planner import point_to_ego_frame

    return point_to_ego_frame(x, y, ego.x, ego.y, ego.yaw)


def _left_lane_safe(ego, stuck_ahead_m: float, stuck_id: str, pass_s: float) -> bool:  # noqa: ANN001
    import libsumo

    for vid in libsumo.vehicle.getIDList():
        if vid in (stuck_id, "ego"):
            continue
        x, y = libsumo.vehicle.getPosition(vid)
        lon, lat = _ego_frame(ego, x, y)
        if not (CORRIDOR_LEFT_M[0] < lat < CORRIDOR_LEFT_M[1]):
            continue
        if not (CORRIDOR_AHEAD_M[0] < lon < CORRIDOR_AHEAD_M[1]):
            continue
        speed = libsumo.vehicle.getSpeed(vid)
        heading = math.radians(90.0 - libsumo.vehicle.getAngle(vid))  # SUMO: 0 = north, clockwise
        if math.cos(heading - ego.yaw) < 0.0:  # oncoming
            if lon - speed * pass_s < stuck_ahead_m + PASS_ZONE_M:
                return False
        elif lon < stuck_ahead_m + 8.0:  # same direction, beside or behind in that lane
            return False
    return True


def run(scen_dir: Path, seeds: int, pass_s: float) -> dict:
    """Drive every mini-scenario of ``scen_dir`` with the privileged pass, ``seeds`` resets each."""
    import gymnasium as gym

    import defix_sumo.envs  # noqa: F401  (registers the environments)

    files = sorted(scen_dir.glob("*.rou.xml"))
    env = gym.make("defix_sumo/MiniScenario-v0", scenarios=files)
    base = env.unwrapped
    per: dict[str, collections.Counter] = {}
    total: collections.Counter = collections.Counter()
    for i, path in enumerate(files):
        spec = base.specs[i]
        counts: collections.Counter = collections.Counter()
        for seed in range(seeds):
            env.reset(seed=seed, options={"scenario": i})
            passing, done, info = False, False, {}
            while not done:
                state = base._episode.privileged_inputs.state
                stuck = next((a for a in state.actors if a.actor_id == spec.actor), None)
                ahead = _ego_frame(state.ego, stuck.x, stuck.y)[0] if stuck else -math.inf
                if passing:
                    action = 1 if ahead > -CLEAR_BEHIND_M else 2
                elif stuck is None or ahead > 25.0:
                    action = 2
                elif _left_lane_safe(state.ego, ahead, spec.actor, pass_s):
                    passing, action = True, 1
                else:
                    action = 0
                _, _, terminated, truncated, info = env.step(action)
                done = terminated or truncated
            counts[info["termination"]] += 1
        per[path.name] = dict(counts)
        total.update(counts)
        print(f"{path.name[:60]:60s} {dict(counts)}", flush=True)
    env.close()
    n = sum(total.values())
    return {
        "scenarios": str(scen_dir),
        "seeds": seeds,
        "pass_s": pass_s,
        "episodes": n,
        "success_rate": total["success"] / max(n, 1),
        "terminations": dict(total),
        "per_scenario": per,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", type=Path)
    parser.add_argument("--seeds", type=int, default=5)
    parser.add_argument("--pass-s", type=float, default=6.0)
    args = parser.parse_args()
    result = run(args.scenarios, args.seeds, args.pass_s)
    out = Path(__file__).resolve().parent / "results" / "gap_oracle.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(
        f"success {result['terminations'].get('success', 0)}/{result['episodes']} = "
        f"{100 * result['success_rate']:.1f} %  {result['terminations']}  (wrote {out})"
    )


if __name__ == "__main__":
    main()
