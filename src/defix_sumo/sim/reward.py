"""The paper's reward, Eq. (reward_function), as named terms.

    R = δ + (1 − ξ)·[(1 − φ)·V + 50·φ·β − φ·V] + ξ·V − 100·τ − 1500·ζ
        (− w·ρ − 1500·λ − 1000·κ, ours)

* δ — distance from the ego to the latest passed route waypoint [m] (progress within a segment),
  measured *along the route*: the paper's Euclidean distance grows when the ego drives beside
  the route, so it pays an RL agent for staying one lane off after an overtake (docs/stage2.md,
  "Design of the reward and the episode end"); on the route both are the same;
* V — ego speed [m/s]; β — brake command (0/1);
* φ — a hazard the rule-based expert reacts to: red/yellow light, a vehicle or walker in its field
  of influence (:func:`defix_sumo.agents.autopilot` hazard rules);
* ξ — the paper's ``ĉ(s_i) = 2`` case. The paper does not define it further; we read it as "the
  hazard is a stuck vehicle or static obstacle", the one situation in which driving on (around
  it) is the right thing, so speed is rewarded despite φ — unless a red or yellow light the
  expert stops for is a hazard too: then ξ = 0 and the light's terms apply (without that, a
  policy behind a stuck car at a junction was paid for driving on over a red light). With
  ``RewardWeights.xi_covers_stuck_queue`` ξ also holds behind ordinary cars standing in a queue
  whose head is such an actor (the expert's ``is_stuck_queue_hazard``): without it, pulling out
  from behind a queue is charged −φ·V where the same pull-out behind the stuck car is paid +V
  (docs/results.md, "Stuck vehicles at other sites and behind queues");
* τ — standing still (< 0.1 m/s) for 60 consecutive seconds; ζ — any collision this step;
* leaving the road (ours): −1500 on the step the ego's centre leaves every vehicle lane and
  junction (a sidewalk, a verge), ``OFF_ROAD_PENALTY``;
* ρ — our addition: how far the ego's centre is off the route beyond ``OFF_ROUTE_FREE_M`` [m],
  weighted ``OFF_ROUTE_PENALTY_PER_M``: without it nothing in R asks an overtaking agent to come
  back to its route (which a mini-scenario's success needs), and the paper's lane changes make
  leaving it a single action. Small beside V (−1.25 a step while one lane over, V ≈ 5–7);
* κ — ours: the ego's front crossed a stop line at red this step (the leaderboard's red-light
  infraction), −``RED_LIGHT_PENALTY``. The paper's reward pays braking at a red light (φ·β) but
  never charges running one, so a policy that overtook a stuck car just before a junction lost
  nothing for driving on over the red.

The terms are returned separately (HighwayEnv's ``_rewards`` habit) so logs and labels can say why
a reward was negative.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import ClassVar

from defix_sumo.config import AT_LEAST_0, Bound

REWARD_TERMS = (
    "progress",
    "speed_free",
    "brake_hazard",
    "speed_hazard",
    "speed_stuck",
    "blocked",
    "collision",
    "off_route",
    "off_road",
    "red_light",
)
"""Names of the reward terms, in a fixed order (datasets store them as a vector)."""

OFF_ROAD_PENALTY = 1500.0
"""Reward lost on the step the ego's centre leaves the road (ours; as a collision: in CARLA the
kerb, poles and walls beside the road make leaving it one). Without it a DQN passed stuck cars
on one-lane streets over the sidewalk, where nothing else stood in its way."""
RED_LIGHT_PENALTY = 1000.0
"""Reward lost on the step the ego runs a red light (ours). Scaled to the leaderboard: a red
light multiplies the infraction score by 0.70, a vehicle collision (−1500 here) by 0.60, and
1500 · ln 0.70 / ln 0.60 ≈ 1050."""
OFF_ROUTE_FREE_M = 1.0
"""Distance from the route the reward tolerates [m] (a mini-scenario's ``back_on_route_m``)."""
OFF_ROUTE_PENALTY_PER_M = 0.5
"""Weight of the off-route term [reward per m per step]."""


@dataclass(frozen=True, slots=True)
class RewardWeights:
    """The reward's weights (``EpisodeConfig.reward``), as HighwayEnv keeps them in its config.

    The paper's are ``brake_hazard`` (50·φ·β), ``blocked`` (100·τ) and ``collision`` (1500·ζ);
    the others weigh our terms (module docstring). Each is a magnitude: a penalty's sign is the
    formula's.
    """

    BOUNDS: ClassVar[dict[str, Bound]] = {
        name: AT_LEAST_0
        for name in (
            "brake_hazard",
            "blocked",
            "collision",
            "off_road",
            "red_light",
            "off_route_per_m",
            "off_route_free_m",
            "brake_hazard_min_speed_mps",
        )
    }
    """The range each numeric field must lie in (checked on load, :mod:`defix_sumo.config`)."""

    brake_hazard: float = 50.0
    """Reward for braking while a hazard the expert reacts to is ahead [per step] (paper)."""
    brake_hazard_min_speed_mps: float = 0.0
    """Pay ``brake_hazard`` only while the ego moves at least this fast [m/s] (0: the paper's,
    always). The paper's term pays a stopped ego +50 a step for as long as the expert's rule
    fires: behind a jaywalker still near the lane, seven times what driving on at 7 m/s pays.
    Above 0 it pays reacting, not waiting. Measured as a lever on the jaywalker policies, it did
    not raise their held-out success (docs/results.md, "What the policy sees")."""
    blocked: float = 100.0
    """Penalty once the ego stood still 60 s [per step] (paper)."""
    collision: float = 1500.0
    """Penalty on a step with a collision (paper)."""
    off_road: float = OFF_ROAD_PENALTY
    """Penalty on the step the ego's centre leaves the road (ours)."""
    red_light: float = RED_LIGHT_PENALTY
    """Penalty on the step the ego runs a red light (ours)."""
    off_route_per_m: float = OFF_ROUTE_PENALTY_PER_M
    """Penalty per metre off the route beyond ``off_route_free_m`` [per m per step] (ours)."""
    off_route_free_m: float = OFF_ROUTE_FREE_M
    """Distance from the route the reward tolerates [m]."""
    xi_covers_stuck_queue: bool = False
    """ξ = 1 also while the hazard ahead is a standing car queued behind a stuck vehicle or
    obstacle (ours; ``False``: the paper's reading, ξ for the stuck actor alone)."""


def reward_terms(
    *,
    progress_m: float,
    speed_mps: float,
    brake: bool,
    hazard: bool,
    stuck_hazard: bool,
    stopped_60s: bool,
    collided: bool,
    off_route_m: float = 0.0,
    left_road: bool = False,
    red_light_hazard: bool = False,
    ran_red_light: bool = False,
    stuck_queue_hazard: bool = False,
    weights: RewardWeights | None = None,
) -> dict[str, float]:
    """Every term of the reward for one step; the reward is their sum.

    ``red_light_hazard``: the expert's red-light rule fires (it also counts in ``hazard``);
    ``ran_red_light``: the leaderboard's red-light infraction happened this step;
    ``stuck_queue_hazard``: the hazard is a car queued behind a stuck one (in ξ when
    ``weights.xi_covers_stuck_queue``); ``weights``: the terms' weights (``None`` =
    :class:`RewardWeights`'s defaults).
    """
    w = weights if weights is not None else _DEFAULT_WEIGHTS
    stuck = stuck_hazard or (w.xi_covers_stuck_queue and stuck_queue_hazard)
    xi = 1.0 if stuck and not red_light_hazard else 0.0
    phi = 1.0 if hazard else 0.0
    beta = 1.0 if brake else 0.0
    v = float(speed_mps)
    return {
        "progress": float(progress_m),
        "speed_free": (1.0 - xi) * (1.0 - phi) * v,
        "brake_hazard": (1.0 - xi)
        * w.brake_hazard
        * phi
        * beta
        * (1.0 if v >= w.brake_hazard_min_speed_mps else 0.0),
        "speed_hazard": -(1.0 - xi) * phi * v,
        "speed_stuck": xi * v,
        "blocked": -w.blocked if stopped_60s else 0.0,
        "collision": -w.collision if collided else 0.0,
        "off_route": -w.off_route_per_m * max(0.0, float(off_route_m) - w.off_route_free_m),
        "off_road": -w.off_road if left_road else 0.0,
        "red_light": -w.red_light if ran_red_light else 0.0,
    }


_DEFAULT_WEIGHTS = RewardWeights()


def total_reward(terms: dict[str, float]) -> float:
    """Sum of the terms."""
    return float(sum(terms.values()))
