"""The DeFIX agent shipped in models/defix: intact, documented, and it drives with its policies."""

from __future__ import annotations

import hashlib
import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from defix_sumo.resources import project_root

MODEL_DIR = project_root() / "models" / "defix"
SHIPPED_DIRS = sorted(
    p for p in (project_root() / "models").glob("defix*") if (p / "model.json").is_file()
)
"""Every shipped DeFIX agent: ``models/defix`` and, while a full loop goes on over sessions,
the iteration it goes on from (docs/defix.md, "Going on from a shipped agent")."""


@pytest.mark.parametrize("model_dir", SHIPPED_DIRS, ids=lambda p: p.name)
def test_the_shipped_defix_agent_is_documented_and_intact(model_dir: Path) -> None:
    card = json.loads((model_dir / "model.json").read_text())
    for key in ("command", "commit", "machine", "classifier", "policies", "evaluation", "sha256"):
        assert card.get(key), key
    for rel, digest in card["sha256"].items():
        data = (model_dir / rel).read_bytes()
        assert hashlib.sha256(data).hexdigest() == digest, (
            f"{rel} is not the file model.json describes"
        )
        assert len(data) < 8 * 2**20  # a few MB each
    assert (model_dir / "README.md").is_file()


def test_the_shipped_library_lists_its_policies_and_their_minis() -> None:
    from defix_sumo.agents.policy_library import PolicyLibrary
    from defix_sumo.stage2.classifier_data import library_minis

    card = json.loads((MODEL_DIR / "model.json").read_text())
    entries = {e.name: e for e in PolicyLibrary(MODEL_DIR).entries()}
    assert len(entries) >= 2  # the loop kept more than one kind
    kinds = {name: p["scenario_kind"] for name, p in card["policies"].items()}
    assert {name: e.scenario_kind for name, e in entries.items()} == kinds
    minis = library_minis(MODEL_DIR)  # every training mini ships beside the policies
    assert len(minis) == sum(len(e.scenarios) for e in entries.values())


def _policy_names() -> list[str]:
    from defix_sumo.agents.policy_library import PolicyLibrary

    return PolicyLibrary(MODEL_DIR).names()


@pytest.mark.parametrize("name", _policy_names())
def test_the_shipped_defix_agent_hands_a_policy_its_own_failure(name: str) -> None:
    """On the first of a policy's own training minis (shipped beside it) the classifier votes
    for that policy and it drives, from sensors alone; the route's tally of who drove counts
    every step once."""
    from defix_sumo.agents.policy_library import PolicyLibrary
    from defix_sumo.agents.registry import AgentSpec, build_agent
    from defix_sumo.resources import resolve_network
    from defix_sumo.runtime.episode import EgoStart, EpisodeConfig, StepRecord, run_route
    from defix_sumo.runtime.evaluate import network_for
    from defix_sumo.sim.mini_scenario import mini_spec
    from defix_sumo.sim.scenario_file import load_scenario

    agent = build_agent(AgentSpec("defix", None, (("library", str(MODEL_DIR)),)))
    assert not agent.privileged
    network = network_for(str(resolve_network(None)))
    entry = PolicyLibrary(MODEL_DIR).get(name)
    scenario = load_scenario(MODEL_DIR / sorted(entry.scenarios)[0], network)
    spec = mini_spec(scenario)
    assert spec is not None
    acting: list[str] = []

    def watch(rec: StepRecord) -> None:
        acting.append(str(rec.decision.policy))

    result = run_route(
        network,
        scenario,
        agent,
        0,
        EpisodeConfig(camera_every_n=0),
        observers=(watch,),
        start=EgoStart.for_mini(spec, 0),
        mini=spec,
    )
    assert result.steps > 0
    assert f"rl:{name}" in acting, set(acting)
    tally = result.driven_by_policy
    assert {n: int(v["steps"]) for n, v in tally.items()} == {
        n: acting.count(n) for n in set(acting)
    }
    assert all(v["m"] >= 0 for v in tally.values())
    assert all(i["policy"] in tally for i in result.infractions)


@pytest.mark.parametrize("vote_every", [1, 5])
def test_a_braking_policy_hands_back_and_a_passing_one_only_for_so_long(vote_every: int) -> None:
    """Past the switch's hold, IL votes take the wheel back from a policy whose last action was
    a brake; a policy changing lanes keeps it, but not for more than MAX_MANOEUVRE_STEPS. With
    a vote every ``vote_every`` steps the counts are of votes: the k-th vote is at step
    ``(k - 1) · vote_every + 1``."""
    from defix_sumo.agents.base import Decision
    from defix_sumo.agents.defix_agent import MAX_MANOEUVRE_STEPS
    from defix_sumo.agents.registry import AgentSpec, build_agent

    options = (("library", str(MODEL_DIR)), ("vote_every", vote_every))
    agent = build_agent(AgentSpec("defix", None, options))
    agent.vote = lambda obs: 0  # the classifier votes IL from now on
    agent.il.decide = lambda obs: Decision(brake=False, lane_shift=0, policy="il")
    policy = agent.policies[0]

    def steps_until_il(last_action: int) -> int:
        agent.reset()
        agent.switch.update(1)
        agent.switch.update(1)
        agent.active = agent.switch.update(1)  # the policy took over ...
        agent.switch._held = agent.switch.config.hold_steps  # ... and its hold is over
        policy.decide = lambda obs: Decision(brake=last_action == 0, lane_shift=0, policy="rl")
        policy._action = last_action
        for n in range(1, 1000):
            if agent.decide(_observation(speed_mps=5.0)).policy == "il":
                return n
        return -1

    def at_vote(k: int) -> int:
        return (k - 1) * vote_every + 1

    votes_to_return = agent.switch.config.votes_to_return
    assert agent.switch.config.vote_every == vote_every
    assert steps_until_il(0) == at_vote(votes_to_return)  # braking: no manoeuvre to finish
    assert steps_until_il(2) == at_vote(votes_to_return)  # settled in its lane
    # lane left: held for at most MAX_MANOEUVRE_STEPS steps, then the IL votes count
    held_votes = MAX_MANOEUVRE_STEPS // vote_every
    assert steps_until_il(1) == at_vote(held_votes + votes_to_return)


def _observation(speed_mps: float, raster: bool = True) -> Any:
    """A sensor observation whose speed history says the ego drives at ``speed_mps``."""
    from defix_sumo.agents.base import SensorObservation
    from defix_sumo.runtime.episode import SPEED_HISTORY_LEN

    return SensorObservation(
        np.zeros((1, 8, 8), np.uint8) if raster else None,
        np.zeros(2, np.float32),
        np.full(SPEED_HISTORY_LEN, speed_mps, np.float32),
    )


class _BrakingPolicy:
    """An RL policy that brakes, choosing every 5th step and holding in between (reading the
    raster only when it chooses, as ``RLAgent`` does)."""

    period = 5
    last_action = 0  # brake

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self._steps = 0

    @property
    def deciding(self) -> bool:
        return self._steps % self.period == 0

    def decide(self, obs: Any) -> Any:
        from defix_sumo.agents.base import Decision

        assert obs.raster is not None or not self.deciding
        self._steps += 1
        return Decision(brake=True, lane_shift=0, policy="rl")


@pytest.mark.parametrize("vote_every", [1, 5])
def test_a_policy_that_holds_the_ego_still_hands_back_until_it_moves(vote_every: int) -> None:
    """The standstill limit: a policy the classifier keeps voting for, with the ego standing
    still, hands back to IL after ``standstill_limit_steps`` (on the next vote); votes for it
    count as IL votes until the ego moves faster than MOVING_AGAIN_MPS, then it may take the
    wheel again. Rasters come only where ``wants_raster`` asks, as in an episode: IL never
    decides without one."""
    from defix_sumo.agents.base import Decision
    from defix_sumo.agents.defix_agent import MOVING_AGAIN_MPS
    from defix_sumo.agents.registry import AgentSpec, build_agent

    limit = 42  # not a multiple of vote_every: the count runs out between two votes
    library = ("library", str(MODEL_DIR))

    def built(limit_steps: int) -> Any:
        options = (library, ("vote_every", vote_every), ("standstill_limit_steps", limit_steps))
        agent = build_agent(AgentSpec("defix", None, options))
        agent.vote = lambda obs: 1  # the classifier always votes for the first policy

        def il_decides(obs: Any) -> Decision:
            assert obs.raster is not None, "IL asked to decide without a raster"
            return Decision(brake=True, lane_shift=0, policy="il")

        agent.il.decide = il_decides
        agent.policies[0] = _BrakingPolicy()
        agent.reset()
        return agent

    def drive(agent: Any, speed_mps: float, steps: int) -> list[str]:
        return [
            agent.decide(_observation(speed_mps, agent.wants_raster())).policy for _ in range(steps)
        ]

    agent = built(limit)
    switch_steps = (agent.switch.config.votes_to_switch - 1) * vote_every
    still = drive(agent, 0.0, switch_steps + limit + 200)
    took = still.index("rl")
    assert took == switch_steps
    back = still.index("il", took)
    # `limit` steps standing still, then IL on the next vote
    assert limit <= back - took < limit + vote_every and back % vote_every == 0
    assert set(still[back:]) == {"il"}  # not given the wheel again standing
    assert set(drive(agent, MOVING_AGAIN_MPS, 50)) == {"il"}  # creeping is not moving again
    moving = drive(agent, MOVING_AGAIN_MPS + 1.0, 50)
    assert "rl" in moving  # the bar lifts: the classifier's votes count again
    forever = drive(built(0), 0.0, switch_steps + limit + 200)
    assert set(forever[switch_steps:]) == {"rl"}  # 0: no limit


@pytest.mark.parametrize("kind", ["rl", "defix"])
def test_a_raster_drawn_only_when_read_changes_no_decision(kind: str) -> None:
    """``wants_raster``: an RL policy holding its action, or the DeFIX agent between votes while
    a policy drives, reads no raster, and the episode skips drawing it. The drive is the same
    as with a raster every step, with fewer drawn."""
    from defix_sumo.agents.registry import AgentSpec, build_agent
    from defix_sumo.resources import resolve_network
    from defix_sumo.runtime import episode as episode_mod
    from defix_sumo.runtime.episode import EgoStart, EpisodeConfig, run_route
    from defix_sumo.runtime.evaluate import network_for
    from defix_sumo.sim.mini_scenario import mini_spec
    from defix_sumo.sim.scenario_file import load_scenario

    options = [("library", str(MODEL_DIR))]
    if kind == "rl":
        options.append(("policy", _policy_names()[0]))
    network = network_for(str(resolve_network(None)))
    scenario = load_scenario(project_root() / "routes" / "mini" / "stuck_arterial.rou.xml", network)
    spec = mini_spec(scenario)
    drawn = {"n": 0}
    draw = episode_mod._draw_raster

    def counted(*args: object) -> object:
        drawn["n"] += 1
        return draw(*args)  # type: ignore[arg-type]

    class EveryStep:
        """The same agent without ``wants_raster``: the raster drawn every step."""

        def __init__(self, agent: object) -> None:
            self._agent = agent

        def __getattr__(self, name: str) -> object:
            if name == "wants_raster":
                raise AttributeError(name)
            return getattr(self._agent, name)

    results, counts = [], []
    for wrap in (False, True):
        agent = build_agent(AgentSpec(kind, None, tuple(options)))
        drawn["n"] = 0
        episode_mod._draw_raster = counted
        try:
            result = run_route(
                network,
                scenario,
                EveryStep(agent) if wrap else agent,
                0,
                EpisodeConfig(camera_every_n=0),
                start=EgoStart.for_mini(spec, 0),
                mini=spec,
            )
        finally:
            episode_mod._draw_raster = draw
        entry = result.to_json()
        entry.pop("wall_s")
        results.append(entry)
        counts.append(drawn["n"])
    assert results[0] == results[1]
    assert counts[0] < counts[1], counts
    assert counts[1] >= results[1]["steps"]


@pytest.mark.parametrize("model_dir", SHIPPED_DIRS, ids=lambda p: p.name)
def test_the_shipped_defix_agent_drives_its_card_runs_as_the_loop_did(
    model_dir: Path, tmp_path: Path
) -> None:
    """``evaluate --agent defix --library models/defix`` on the runs the card keeps from the
    loop's own evaluation gives what the loop recorded: on the CPU model that recorded them,
    step for step and infraction for infraction. Torch and ONNX Runtime choose kernels by CPU
    type, so elsewhere a decision may flip in the last bits of a probability; there the outcome
    must still be the loop's (how the route ended, RC and DS within a few points)."""
    from defix_sumo.cli import main
    from defix_sumo.provenance import cpu_model
    from defix_sumo.stage2.ship import REPRODUCE_RUNS, REPRODUCED_KEYS

    card = json.loads((model_dir / "model.json").read_text())
    kept = card["reproduce"]["runs"]
    assert len(kept) == REPRODUCE_RUNS
    assert any(set(r["driven_by_policy"]) - {"il"} for r in kept), "no run where a policy drove"
    exact = card["reproduce"]["cpu"] == cpu_model()
    for n, run in enumerate(kept):
        out = tmp_path / str(n)
        argv = ["evaluate", "--agent", "defix", "--library", str(model_dir), "--no-log"]
        route = str(project_root() / run["route_file"])
        assert main([*argv, "--routes", route, "--seeds", str(run["seed"]), "--out", str(out)]) == 0
        (again,) = json.loads((out / "summary.json").read_text())["routes"]
        assert again["route_id"] == run["route_id"]
        if exact:
            assert {k: again[k] for k in REPRODUCED_KEYS} == {k: run[k] for k in REPRODUCED_KEYS}
        else:
            assert again["termination"] == run["termination"], run["route_id"]
            assert abs(again["rc"] - run["rc"]) <= 5.0 and abs(again["ds"] - run["ds"]) <= 5.0
