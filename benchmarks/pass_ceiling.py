"""Which mined starts can be solved at all, by a plan chosen in hindsight? A ceiling per kind.

A policy decides from what it sees; this script decides in hindsight: for each start (the
episode ``evaluate`` drives for a mini-scenario file and a seed: the same start, SUMO seed and
traffic) it replays the start with
a family of simple plans, each with a wait of k = 0, 1, 2, … ``--max-wait`` decisions (4 Hz, the
RL policy's decision period), and stops at the first plan that succeeds. SUMO is deterministic
for a seed, so the background traffic is the same in every replay until the ego's actions make
it differ. The plans follow the mini's scenario kind:

- a car or obstacle in the lane (``stuck_vehicle``, ``static_obstacle``): "brake for k
  decisions, then lane left until the actor (and any car queued ahead of it in the ego's lane)
  is 7 m behind, then keep lane", then the same after first closing up to 5 m of bumper gap (a
  shorter stretch against the traffic), each also with an early cut-in (back to the lane once
  the ego's centre is past the actor's); back in the lane, each brakes for a red light ahead;
- an actor that crosses the ego's path (``red_light_runner``, ``jaywalker``,
  ``oncoming_left_turn``, a background car): "brake for k decisions, then keep lane", then the
  same after first keeping the lane for 1 s and for 2 s (the wait taken closer to the conflict).

A start no plan passes is one that these families cannot pass within the mini's step limit: the
traffic leaves no gap long enough and early enough, or the pass itself hits something. A learned
policy can do other things (pull out and wait half-way, brake twice), so this is a ceiling of
plans of these shapes, not of every policy; it says how much of a success target the minis'
traffic leaves on the table.

    python benchmarks/pass_ceiling.py SCEN_DIR [--seeds 20] [--max-wait 24] [--workers 2]

Prints solvable starts per mini-scenario and in all; writes benchmarks/results/pass_ceiling.json
(per start: the smallest solving k and its family, or the terminations of k = 0 and of the
longest wait).
"""

from __future__ import annotations

import argparse
import collections
import json
import math
import multiprocessing
import sys
import time
from pathlib import Path

CLEAR_BEHIND_M = (7.0, 0.0)
"""The pass ends when the stuck car's centre is this far behind the ego's centre [m]: the
overtaker's margin, or at once (steering back takes the ego ~5 m, so it cuts in just ahead
of the car, as the learned policies were seen to do when an oncoming car closed in)."""
QUEUE_CORRIDOR_M = (-6.0, -1.5)
"""Lateral band of the ego's own lane seen from the shifted ego, in the ego frame [m]."""
QUEUE_AHEAD_M = 12.0
"""A slow car in that band up to this far ahead keeps the pass going [m]."""
QUEUE_SPEED_MPS = 1.0
"""Below this speed a car in the ego's lane counts as queued [m/s]."""


def _ego_frame(ego, x: float, y: float) -> tuple[float, float]:  # noqa: ANN001
    from defix_sumo.control.planner import point_to_ego_frame

    return point_to_ego_frame(x, y, ego.x, ego.y, ego.yaw)


def _queue_ahead(ego, stuck_id: str) -> bool:  # noqa: ANN001
    """A standing car in the ego's own lane just ahead (a queue in front of the stuck car)."""
    import libsumo

    for vid in libsumo.vehicle.getIDList():
        if vid in (stuck_id, "ego") or libsumo.vehicle.getSpeed(vid) > QUEUE_SPEED_MPS:
            continue
        lon, lat = _ego_frame(ego, *libsumo.vehicle.getPosition(vid))
        if 0.0 < lon < QUEUE_AHEAD_M and QUEUE_CORRIDOR_M[0] < lat < QUEUE_CORRIDOR_M[1]:
            return True
    return False


LIGHT_DECEL_MPS2 = 4.0
"""The deceleration a plan counts on when it brakes for a light [m/s²]."""
LIGHT_MARGIN_M = 3.0
"""...and the gap to the stop line it keeps [m]."""


def _stop_for_light(state) -> bool:  # noqa: ANN001
    """A red or yellow light ahead, its stop line within the distance braking now needs.

    A mini may hold the light just past its success line (``mine.through_stop_line``). Braking
    only that late leaves the ego the stretch before it to get back into its lane: braked at
    once after a pass, it stood half in the opposite lane, which is not a success. Braking
    distance plus one decision period's travel (0.25 s at 4 Hz, as the plans decide) plus the
    margin.
    """
    light = state.next_tls
    if light is None or not light.is_red_or_yellow:
        return False
    v = state.ego.speed
    return light.distance_m <= v * v / (2.0 * LIGHT_DECEL_MPS2) + 0.25 * v + LIGHT_MARGIN_M


class WaitThenPass:
    """Privileged plan: [close up to ``approach_gap_m``], brake ``wait`` decisions, pass, keep.

    Decides every ``decision_period`` simulation steps and holds the action in between, as the
    RL policy does (``configs/rl.yaml``: 5 steps, 4 Hz). With ``approach_gap_m`` it first keeps
    its lane until that bumper gap to the stuck car is left (a shorter stretch in the
    opposite lane); the wait counts from there.
    """

    name = "wait_then_pass"
    privileged = True

    def __init__(
        self,
        actor: str,
        wait: int,
        approach_gap_m: float | None = None,
        clear_behind_m: float = CLEAR_BEHIND_M[0],
        decision_period: int = 5,
    ) -> None:
        self.actor, self.wait, self.period = actor, wait, decision_period
        self.approach_gap_m, self.clear_behind_m = approach_gap_m, clear_behind_m
        self.reset()

    def reset(self) -> None:
        self._step, self._waited, self._passing, self._action = 0, 0, False, 0
        self._approaching = self.approach_gap_m is not None

    def decide(self, inputs):  # noqa: ANN001, ANN201
        from defix_sumo.envs.driving import action_decision

        if self._step % self.period == 0:
            state = inputs.state
            stuck = next((a for a in state.actors if a.actor_id == self.actor), None)
            ahead = _ego_frame(state.ego, stuck.x, stuck.y)[0] if stuck else -math.inf
            if self._approaching and stuck is not None:
                gap = ahead - 0.5 * (state.ego.length + stuck.length)
                self._approaching = gap > (self.approach_gap_m or 0.0)
            if self._approaching:
                self._action = 2
            elif self._waited < self.wait:
                self._waited += 1
                self._action = 0
            elif self._passing or stuck is not None:
                self._passing = True
                behind = ahead > -self.clear_behind_m or _queue_ahead(state.ego, self.actor)
                self._action = 1 if behind else 2
            else:
                self._action = 2
            if self._action == 2 and not self._approaching and _stop_for_light(state):
                self._action = 0
        self._step += 1
        return action_decision(self._action, self.name)


class WaitThenGo:
    """Privileged plan for a crossing actor: keep lane ``lead`` decisions, brake ``wait``, keep.

    Decides every ``decision_period`` simulation steps as the RL policy does; "keep lane" is
    the RL action that drives the route at the speed limit and never brakes by itself, so the
    plan's braking is all the hindsight there is.
    """

    name = "wait_then_go"
    privileged = True

    def __init__(self, actor: str, wait: int, lead: int = 0, decision_period: int = 5) -> None:
        self.actor, self.wait, self.lead, self.period = actor, wait, lead, decision_period
        self.reset()

    def reset(self) -> None:
        self._step, self._decisions, self._action = 0, 0, 2

    def decide(self, inputs):  # noqa: ANN001, ANN201
        from defix_sumo.envs.driving import action_decision

        if self._step % self.period == 0:
            k = self._decisions
            self._action = 0 if self.lead <= k < self.lead + self.wait else 2
            self._decisions += 1
        self._step += 1
        return action_decision(self._action, self.name)


APPROACH_GAP_M = 5.0
"""The second family of plans closes up to this bumper gap before it waits [m] (the mined
starts are 8-15 m of gap behind the car; a full-lock lane change needs ~4 m to clear it)."""

FAMILIES: tuple[tuple[str, float | None, float], ...] = (
    ("wait", None, CLEAR_BEHIND_M[0]),
    ("approach", APPROACH_GAP_M, CLEAR_BEHIND_M[0]),
    ("wait_cut_in", None, CLEAR_BEHIND_M[1]),
    ("approach_cut_in", APPROACH_GAP_M, CLEAR_BEHIND_M[1]),
)
"""Pass-plan families in the order tried: (name, approach gap [m] or None, clear-behind [m])."""

CROSSING_LEADS: tuple[tuple[str, int], ...] = (("wait", 0), ("lead_1s", 4), ("lead_2s", 8))
"""Wait-plan families for crossing actors, in the order tried: (name, decisions kept first)."""

BLOCKING_KINDS = ("stuck_vehicle", "static_obstacle")
"""Scenario kinds whose actor stands in the ego's lane: solved by a pass, not by a wait."""


def _plans(spec, max_wait: int):  # noqa: ANN001, ANN202
    """(family, wait, plan) in the order tried for a mini's scenario kind."""
    if spec.scenario_kind in BLOCKING_KINDS:
        for family, gap, clear in FAMILIES:
            for wait in range(max_wait + 1):
                yield family, wait, WaitThenPass(spec.actor, wait, gap, clear)
    else:
        for family, lead in CROSSING_LEADS:
            for wait in range(max_wait + 1):
                yield family, wait, WaitThenGo(spec.actor, wait, lead)


def _start(task: tuple[str, int, int]) -> dict:
    """Search the waits of one start (the episode ``evaluate`` drives for this file and seed)."""
    from defix_sumo.resources import resolve_network
    from defix_sumo.runtime.episode import EgoStart, EpisodeConfig, run_route
    from defix_sumo.runtime.evaluate import network_for
    from defix_sumo.sim.mini_scenario import mini_spec
    from defix_sumo.sim.scenario_file import load_scenario

    path, seed, max_wait = task
    network = network_for(str(resolve_network(None)))
    scenario = load_scenario(Path(path), network)
    spec = mini_spec(scenario)
    assert spec is not None, f"{path}: not a mini-scenario"
    first = end = ""
    replays = 0
    found = {"scenario": Path(path).name, "kind": spec.scenario_kind, "seed": seed}
    for family, wait, plan in _plans(spec, max_wait):
        result = run_route(
            network,
            scenario,
            plan,
            seed,
            EpisodeConfig(),
            start=EgoStart.for_mini(spec, seed),
            mini=spec,
        )
        replays += 1
        end = result.termination
        first = first or end
        if result.success:
            return {**found, "wait": wait, "family": family, "k0": first, "replays": replays}
    return {**found, "wait": None, "k0": first, "last": end, "replays": replays}


def run(scen_dir: Path, seeds: int, max_wait: int, workers: int) -> dict:
    """Search every start of ``scen_dir`` (``seeds`` resets a mini-scenario)."""
    files = sorted(str(p) for p in scen_dir.glob("*.rou.xml"))
    tasks = [(f, s, max_wait) for f in files for s in range(seeds)]
    started = time.monotonic()
    with multiprocessing.get_context("spawn").Pool(workers) as pool:
        results = []
        for n, r in enumerate(pool.imap(_start, tasks), 1):
            results.append(r)
            print(
                f"\r{n}/{len(tasks)} starts, {sum(x['wait'] is not None for x in results)} "
                f"passable, {time.monotonic() - started:.0f} s",
                end="",
                file=sys.stderr,
                flush=True,
            )
    print(file=sys.stderr)
    per: dict[str, list[int | None]] = collections.defaultdict(list)
    for r in results:
        per[r["scenario"]].append(r["wait"])
    passable = sum(r["wait"] is not None for r in results)
    return {
        "scenarios": str(scen_dir),
        "seeds": seeds,
        "max_wait_decisions": max_wait,
        "starts": len(results),
        "passable": passable,
        "passable_share": passable / max(len(results), 1),
        "passed_without_waiting": sum(r["wait"] == 0 for r in results),
        "wall_s": round(time.monotonic() - started, 1),
        "unpassable_k0_terminations": dict(
            collections.Counter(r["k0"] for r in results if r["wait"] is None)
        ),
        "per_scenario": dict(per),
        "starts_detail": results,
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenarios", type=Path)
    parser.add_argument("--seeds", type=int, default=20)
    parser.add_argument("--max-wait", type=int, default=24, help="decisions (4 Hz): 24 = 6 s")
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    result = run(args.scenarios, args.seeds, args.max_wait, args.workers)
    for name, waits in result["per_scenario"].items():
        ok = sum(w is not None for w in waits)
        print(f"{name[:64]:64s} {ok:2d}/{len(waits)}  waits {waits}")
    out = args.out or Path(__file__).resolve().parent / "results" / "pass_ceiling.json"
    out.parent.mkdir(exist_ok=True)
    out.write_text(json.dumps(result, indent=2) + "\n")
    print(
        f"passable {result['passable']}/{result['starts']} = {100 * result['passable_share']:.1f} %"
        f" (without waiting {result['passed_without_waiting']}); unpassable starts' k=0 ends "
        f"{result['unpassable_k0_terminations']}; {result['wall_s']} s (wrote {out})"
    )


if __name__ == "__main__":
    main()
