"""The scenario kinds really happen in SUMO, and the monitor scores them."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
import sim_kit as kit

from defix_sumo.agents.autopilot import hazard_flags
from defix_sumo.agents.baselines import CruiseAgent
from defix_sumo.config import from_dict
from defix_sumo.metrics.leaderboard import BLOCKED_SPEED_MPS, BLOCKED_TIME_S
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.runtime.state_sampler import LABEL_HAZARD_RULES, scenario_hazard
from defix_sumo.sim.infractions import COLLISION_TYPE_BY_KIND
from defix_sumo.sim.network import NetworkMap
from defix_sumo.sim.reward import RED_LIGHT_PENALTY, REWARD_TERMS, RewardWeights, reward_terms

COLLISIONS = set(COLLISION_TYPE_BY_KIND.values())


# ---------------------------------------------------------------------- stuck vehicle
def test_autopilot_is_blocked_behind_stuck_vehicle(stuck_run: kit.Run) -> None:
    result = stuck_run.result
    assert result.termination == "agent_blocked"
    assert result.failed == ""
    assert stuck_run.infraction_types() == ["agent_blocked"]  # no collision, no red light
    blocked = result.infractions[0]
    assert blocked["other"] == "stuck"
    assert blocked["details"]["scenario_kind"] == "stuck_vehicle"
    assert 0.0 < result.rc < 50.0  # it got up to the car and no further

    last = stuck_run.records[-1]
    stuck = kit.actor(last, "stuck")
    assert stuck is not None and stuck.role == "stuck_vehicle"
    assert stuck.speed == 0.0
    assert last.state.ego.speed < BLOCKED_SPEED_MPS
    gap = kit.bumper_gap(last.state.ego, stuck)
    assert 3.0 <= gap <= 10.0, f"stopped {gap:.2f} m behind the stuck car"
    _, lateral = kit.ego_frame(last.state.ego, stuck.x, stuck.y)
    assert abs(lateral) < 0.5  # same lane

    # it stood still for the blocked time, and no step saw a contact
    still_since = next(
        r.state.time_s
        for r in reversed(stuck_run.records)
        if r.state.ego.speed >= BLOCKED_SPEED_MPS
    )
    assert blocked["time_s"] - still_since >= BLOCKED_TIME_S - 0.1
    assert not any(r.reward_terms["collision"] for r in stuck_run.records)
    gaps = [
        kit.bumper_gap(r.state.ego, a)
        for r in stuck_run.records[::20]
        if (a := kit.actor(r, "stuck"))
    ]
    assert gaps and min(gaps) > 0.0


def test_stuck_vehicle_reward_terms(stuck_run: kit.Run) -> None:
    """Behind a stuck car the reward's ξ case applies: no brake bonus; −100 after 60 s still."""
    standing = [
        r for r in stuck_run.records if r.state.ego.speed < BLOCKED_SPEED_MPS and r.state.time_s > 5
    ]
    assert standing
    first_t = standing[0].state.time_s
    for r in standing[:: max(1, len(standing) // 50)]:
        assert r.decision.brake
        assert r.hazard["is_stuck_vehicle_hazard"]
        assert r.reward_terms["brake_hazard"] == 0.0
        assert r.reward_terms["speed_hazard"] == 0.0
        still_s = r.state.time_s - first_t
        if still_s > 60.5:
            assert r.reward_terms["blocked"] == -100.0, still_s
        elif still_s < 59.5:
            assert r.reward_terms["blocked"] == 0.0, still_s
    assert any(r.reward_terms["blocked"] == -100.0 for r in standing)


# ---------------------------------------------------------------------- red-light runner
def test_red_light_runner_enters_its_junction_on_red(runner_run: kit.Run, town: NetworkMap) -> None:
    probes = runner_run.probes
    seen = [i for i, p in enumerate(probes) if p is not None]
    assert seen, "the runner was never released"
    entry = next((i for i in seen if probes[i]["lane"].startswith(":c4r3")), None)
    assert entry is not None, "the runner never entered junction c4r3"
    before = probes[entry - 1]
    assert before is not None and not before["lane"].startswith(":")
    tls, link = before["next_tls"]
    assert (tls, link) == town.tls_link("c4r2_c4r3", "c4r3_c4r4")
    inside = [p for p in probes[entry:] if p is not None and p["lane"].startswith(":c4r3")]
    # red when it entered and still red while it is in there (the scenario does not cheat)
    assert probes[entry]["states"][tls][link] in "rR"
    assert inside[0]["states"][tls][link] in "rR"
    assert probes[entry]["speed"] > 5.0  # it drives in, it does not creep
    # the ego had green: it is not charged with a red light
    ego_stop = next(s for s in town.route_geometry(("mid_r3_d_c4r3", "c4r3_c3r3"), 1).stop_lines)
    assert ego_stop.tls_id == tls
    assert probes[entry]["states"][tls][ego_stop.link_index] in "gG"
    assert "red_light" not in runner_run.infraction_types()


def test_red_light_runner_hits_an_ego_that_does_not_yield(runner_run: kit.Run) -> None:
    """The autopilot ignores crossing traffic (as the authors' expert did): the runner hits it."""
    hits = [i for i in runner_run.result.infractions if i["type"] == "collision_vehicle"]
    assert [h["other"] for h in hits] == ["runner"]
    assert hits[0]["details"]["scenario_kind"] == "red_light_runner"


# ---------------------------------------------------------------------- jaywalker
def _route_polyline(town: NetworkMap) -> object:
    return town.route_geometry((kit.JAYWALK_EDGE, "mid_r3_d_c5r3"), 1).xy


def test_jaywalker_steps_into_the_ego_lane_ahead_of_the_ego(
    jaywalk_run: kit.Run, town: NetworkMap
) -> None:
    route_xy = _route_polyline(town)
    records = jaywalk_run.records
    first_seen = next(i for i, r in enumerate(records) if kit.actor(r, "jaywalker") is not None)
    release = records[first_seen].state
    # released by the trigger: 25 m (its default) or the ego's distance in lead_time_s (4 s at
    # ~7 m/s ≈ 28 m), whichever is larger, before the crossing — not at t = 0
    ego_s, _ = kit.project(route_xy, release.ego.x, release.ego.y)
    assert release.time_s > 3.0
    remaining = (
        town.route_geometry((kit.JAYWALK_EDGE, "mid_r3_d_c5r3"), 1).edge_start_s[kit.JAYWALK_EDGE]
        + 76.5
    )
    remaining -= ego_s + 0.5 * release.ego.length
    assert 20.0 <= remaining <= 32.0

    in_lane_ahead = []
    for r in records[first_seen:]:
        ped = kit.actor(r, "jaywalker")
        if ped is None:
            continue
        ped_s, ped_d = kit.project(route_xy, ped.x, ped.y)
        ego_s, _ = kit.project(route_xy, r.state.ego.x, r.state.ego.y)
        if ped_d < 1.75 and ped_s > ego_s + 0.5 * r.state.ego.length:
            in_lane_ahead.append((r.state.time_s, ped_s - ego_s))
    assert in_lane_ahead, "the jaywalker never stood in the ego's lane ahead of it"
    assert len(in_lane_ahead) >= 20  # walks across (~1 s or more in the lane), not a glitch
    # the autopilot stopped for it, without contact
    assert "collision_pedestrian" not in jaywalk_run.infraction_types()
    assert any(r.hazard["pedestrian"] and r.decision.brake for r in records)


def test_braking_for_a_pedestrian_earns_the_brake_bonus(jaywalk_run: kit.Run) -> None:
    braking = [r for r in jaywalk_run.records if r.hazard["pedestrian"] and r.decision.brake]
    assert braking
    for r in braking:
        assert not r.hazard["is_stuck_vehicle_hazard"]
        assert r.reward_terms["brake_hazard"] == 50.0
        assert math.isclose(r.reward_terms["speed_hazard"], -r.state.ego.speed, abs_tol=1e-9)
        assert r.reward_terms["collision"] == 0.0
    free = [r for r in jaywalk_run.records if not r.hazard["brake"]]
    assert free and all(r.reward_terms["brake_hazard"] == 0.0 for r in free)


def test_forced_pedestrian_contact_is_a_pedestrian_collision(pedestrian_hit_run: kit.Run) -> None:
    hits = [i for i in pedestrian_hit_run.result.infractions if i["type"] in COLLISIONS]
    assert [h["type"] for h in hits] == ["collision_pedestrian"]
    assert hits[0]["other"] == "jaywalker"
    assert hits[0]["details"]["scenario_kind"] == "jaywalker"
    assert pedestrian_hit_run.result.is_ == 0.5  # one pedestrian collision, nothing else
    # the overlap is real: the walker's footprint sits on the ego's at that time
    at_hit = next(
        r for r in pedestrian_hit_run.records if r.state.time_s >= hits[0]["time_s"] - 1e-6
    )
    ped = kit.actor(at_hit, "jaywalker")
    assert ped is not None
    fwd, lat = kit.ego_frame(at_hit.state.ego, ped.x, ped.y)
    assert abs(fwd) < 0.5 * at_hit.state.ego.length + 0.5
    assert abs(lat) < 0.5 * at_hit.state.ego.width + 0.5


def test_collision_step_carries_the_collision_penalty(pedestrian_hit_run: kit.Run) -> None:
    records = pedestrian_hit_run.records
    touching = [i for i, r in enumerate(records) if r.reward_terms["collision"] != 0.0]
    assert touching
    assert all(records[i].reward_terms["collision"] == -1500.0 for i in touching)
    assert all(records[i].reward <= -1500.0 + 100.0 for i in touching)  # dominated by it
    first = touching[0]
    assert [e.type for e in records[first].events] == ["collision_pedestrian"]
    before = records[:first]
    assert before and all(r.reward_terms["collision"] == 0.0 for r in before)


# ---------------------------------------------------------------------- red light (the ego's)


def test_running_a_red_light_carries_the_red_light_penalty(
    town: NetworkMap, tmp_path: Path
) -> None:
    """A car that never brakes crosses the arterial's signal at red: that step pays −1000."""
    path = kit.write_scenario(
        tmp_path, "red", kit.ego_xml(f"{kit.ARTERIAL} c1r2_c2r2", depart_pos=120.0)
    )
    run = kit.run_scenario(town, path, CruiseAgent(), config=kit.quiet_config(max_steps=300))
    assert run.infraction_types() == ["red_light"]
    charged = [i for i, r in enumerate(run.records) if r.reward_terms["red_light"] != 0.0]
    ran = [i for i, r in enumerate(run.records) if any(e.type == "red_light" for e in r.events)]
    assert charged == ran and len(ran) == 1
    assert run.records[ran[0]].reward_terms["red_light"] == -RED_LIGHT_PENALTY


def test_a_stuck_car_at_a_red_light_does_not_pay_speed() -> None:
    """ξ yields to a red light: behind a stuck car at a red signal, speed costs as at any red."""
    common = dict(progress_m=0.0, speed_mps=5.0, brake=False, stopped_60s=False, collided=False)
    stuck = reward_terms(hazard=True, stuck_hazard=True, **common)
    at_red = reward_terms(hazard=True, stuck_hazard=True, red_light_hazard=True, **common)
    assert stuck["speed_stuck"] == 5.0 and stuck["speed_hazard"] == 0.0
    assert at_red["speed_stuck"] == 0.0 and at_red["speed_hazard"] == -5.0
    assert tuple(at_red) == REWARD_TERMS


def test_the_reward_weights_come_from_the_episode_config() -> None:
    """Weights live in ``EpisodeConfig.reward``; the defaults are the formula's numbers."""
    cfg = from_dict(EpisodeConfig, {"reward": {"collision": 10.0, "brake_hazard": 2.0}})
    common = dict(progress_m=0.0, speed_mps=0.0, stopped_60s=False, collided=True, hazard=True)
    hit = reward_terms(brake=True, stuck_hazard=False, weights=cfg.reward, **common)
    assert hit["collision"] == -10.0 and hit["brake_hazard"] == 2.0
    plain = reward_terms(brake=True, stuck_hazard=False, **common)
    assert plain["collision"] == -1500.0 and plain["brake_hazard"] == 50.0
    assert reward_terms(weights=RewardWeights(), brake=True, stuck_hazard=False, **common) == plain


def test_braking_can_be_paid_while_moving_only() -> None:
    """``brake_hazard_min_speed_mps`` pays reacting to a hazard, not standing behind it."""
    from defix_sumo.config import ConfigError
    from defix_sumo.stage2.rl_config import TrainRLConfig, env_config

    moving_only = RewardWeights(brake_hazard_min_speed_mps=0.5)
    common = dict(progress_m=0.0, stopped_60s=False, collided=False, hazard=True, brake=True)
    for speed, paid in ((0.0, 0.0), (0.4, 0.0), (0.5, 50.0), (6.0, 50.0)):
        terms = reward_terms(speed_mps=speed, stuck_hazard=False, weights=moving_only, **common)
        assert terms["brake_hazard"] == paid, speed
        assert reward_terms(speed_mps=speed, stuck_hazard=False, **common)["brake_hazard"] == 50.0
    cfg = TrainRLConfig(reward={"brake_hazard_min_speed_mps": 0.5})
    assert env_config(cfg, training=True).episode.reward == moving_only
    with pytest.raises(ConfigError, match="unknown weight"):
        TrainRLConfig(reward={"brake": 1.0})


def test_xi_can_cover_a_queue_behind_a_stuck_car() -> None:
    """With ``xi_covers_stuck_queue`` driving on behind such a queue is paid as behind the car."""
    from defix_sumo.stage2.rl_config import TrainRLConfig, env_config

    common = dict(progress_m=0.0, speed_mps=5.0, stopped_60s=False, collided=False, hazard=True)
    common.update(brake=False, stuck_hazard=False, stuck_queue_hazard=True)
    paper = reward_terms(**common)
    assert paper["speed_hazard"] == -5.0 and paper["speed_stuck"] == 0.0
    covered = RewardWeights(xi_covers_stuck_queue=True)
    terms = reward_terms(weights=covered, **common)
    assert terms["speed_hazard"] == 0.0 and terms["speed_stuck"] == 5.0
    at_red = reward_terms(weights=covered, **common | {"red_light_hazard": True})
    assert at_red["speed_stuck"] == 0.0 and at_red["speed_hazard"] == -5.0
    cfg = TrainRLConfig(reward={"xi_covers_stuck_queue": True})
    assert env_config(cfg, training=True).episode.reward == covered


# ---------------------------------------------------------------------- labels of every kind


def _faced(run: kit.Run) -> list[tuple[str, str]]:
    """The scenario actor the ego faces at each step, as the classifier's labels read it."""
    rules = LABEL_HAZARD_RULES
    return [scenario_hazard(r.state, hazard_flags(r.state, rules)) for r in run.records]


def test_the_labels_name_the_actor_of_every_kind_the_ego_faces(
    stuck_run: kit.Run, runner_run: kit.Run, jaywalk_run: kit.Run
) -> None:
    """A stuck car ahead, a runner crossing the ego's path, a jaywalker on it: each run's faced
    actor is its scenario actor (and only it), from before the collision or the stop."""
    expected = [
        (stuck_run, ("stuck_vehicle", "stuck")),
        (runner_run, ("red_light_runner", "runner")),
        (jaywalk_run, ("jaywalker", "jaywalker")),
    ]
    for run, actor in expected:
        faced = _faced(run)
        named = [i for i, f in enumerate(faced) if f != ("", "")]
        assert named and {faced[i] for i in named} == {actor}, actor
        assert faced[0] == ("", ""), actor  # not from the start: when it is in the ego's way
    # the runner is faced while it crosses ahead, before it hits the ego
    hit_s = next(
        i["time_s"] for i in runner_run.result.infractions if i["type"] == "collision_vehicle"
    )
    faced = _faced(runner_run)
    runner_faced = [r.state.time_s for r, f in zip(runner_run.records, faced, strict=True) if f[0]]
    assert min(runner_faced) < hit_s - 0.5
