"""The DeFIX agent: the IL agent, the policy library and the classifier that switches between them.

Every ``SwitchConfig.vote_every`` steps (5: the RL policies' decision period) the policy
classifier votes (IL or one library policy) from the sensor observation;
:class:`~defix_sumo.agents.switching.PolicySwitch` turns the votes into the acting policy with a
documented hysteresis, and that policy decides. Sensors only: the agent is ``privileged =
False`` and every part of it reads a :class:`~defix_sumo.agents.base.SensorObservation`.

One image network a step: with a classifier head on the IL net's frozen features
(:class:`~defix_sumo.agents.policy_classifier.FeatureClassifierNet`) the IL forward returns
the brake logit and the 704 features, the head votes from the features in numpy, and an RL
policy whose frozen features are that IL net (every policy the loop trains) decides from them
too. A classifier with a CNN of its own (``PolicyClassifierNet``) costs a second forward.

Handing back: an RL policy keeps control for the switch's hold, and after it only while the
classifier votes for it *or* the policy is still changing lanes — the classifier never saw
states in the middle of an overtake (its data are the IL agent's drives), so handing control to
IL there would steer back into the car being passed. "Changing lanes" is the RL policy's own
last action being *lane left* or *lane right*, for at most ``MAX_MANOEUVRE_STEPS`` steps in a
row. Braking is not a manoeuvre: a policy that brakes behind a stuck car hands back as soon as
the classifier votes for IL (a policy that kept the wheel whenever its last action was anything
but *keep lane* could brake behind its car for the rest of the route). And no policy keeps the
wheel forever: one that has held the ego at a standstill
for ``SwitchConfig.standstill_limit_steps`` hands back to IL, and votes for it count as IL votes
until the ego moves again (faster than ``MOVING_AGAIN_MPS``).
"""

from __future__ import annotations

import os
from pathlib import Path

import torch

from defix_sumo.agents.base import Decision, SensorObservation
from defix_sumo.agents.policy_classifier import operating_point_of, vote_of
from defix_sumo.agents.switching import IL_CLASS, PolicySwitch, SwitchConfig
from defix_sumo.metrics.leaderboard import BLOCKED_SPEED_MPS

LANE_CHANGES = (1, 3)
"""The RL action indices of *lane left* and *lane right* (``agents.base.ACTION_NAMES``)."""
MOVING_AGAIN_MPS = 1.0
"""Speed at which a policy handed back at a standstill may take the wheel again [m/s]."""
MAX_MANOEUVRE_STEPS = 200
"""Longest run of steps a lane-changing policy keeps the wheel against IL votes [steps]
(10 s at 20 Hz; a pass of a stuck car takes 5–8 s of lane left)."""


class DefixAgent:
    """IL + library RL policies + the policy classifier.

    Args:
        il_checkpoint: the IL brake net (``models/il_d2/best.pt``).
        classifier_checkpoint: a ``policy_classifier_head`` checkpoint (trained on this IL
            checkpoint's features; another IL is refused) or a ``policy_classifier`` one; its
            class names (``il``, then policy names) pick the library policies.
        library: the policy library directory.
        switch: hysteresis thresholds.
    """

    name = "defix"
    needs_raster = True
    privileged = False

    def __init__(
        self,
        il_checkpoint: str | os.PathLike[str],
        classifier_checkpoint: str | os.PathLike[str],
        library: str | os.PathLike[str],
        switch: SwitchConfig | None = None,
    ) -> None:
        from defix_sumo.agents.checkpoint import (
            build_model,
            load_checkpoint,
            weights_fingerprint,
        )
        from defix_sumo.agents.dqn import RLAgent
        from defix_sumo.agents.il_agent import ILAgent
        from defix_sumo.agents.il_runtime import cached_forward
        from defix_sumo.agents.policy_classifier import (
            HEAD_KIND,
            KIND,
            FeatureClassifierNet,
            PolicyClassifierNet,
        )
        from defix_sumo.agents.policy_library import PolicyLibrary
        from defix_sumo.errors import CheckpointError
        from defix_sumo.sensors.raster_config import CHANNELS, RasterConfig

        ckpt = load_checkpoint(classifier_checkpoint)
        if ckpt.kind not in (KIND, HEAD_KIND):
            raise CheckpointError(
                f"{classifier_checkpoint}: checkpoint kind is {ckpt.kind!r}, expected "
                f"{HEAD_KIND!r} or {KIND!r}"
            )
        self.shared_features = ckpt.kind == HEAD_KIND
        """One IL forward a step serves the IL decision, the vote and the policies' state."""
        self.il_margin = operating_point_of(ckpt.extra)
        """How far a policy's logit must beat IL's to win a vote, one for all or one per class
        (the classifier's operating point, :func:`~defix_sumo.agents.policy_classifier.vote_of`;
        0: the plain argmax)."""
        self.il = ILAgent(
            il_checkpoint,
            raster_channels=CHANNELS,
            raster_shape=RasterConfig().shape,
        )
        lib = PolicyLibrary(Path(library))
        il_fingerprint = ""
        if self.shared_features:  # only this form reads the IL net's features: check them
            il_fingerprint = weights_fingerprint(self.il.checkpoint.state_dict)
            model = build_model(ckpt)
            assert isinstance(model, FeatureClassifierNet)
            if model.il_fingerprint != il_fingerprint:
                raise CheckpointError(
                    f"{classifier_checkpoint}: this classifier reads the features of another IL "
                    f"net than {il_checkpoint} (weights fingerprint {model.il_fingerprint[:12]} "
                    f"vs {il_fingerprint[:12]}); give the IL checkpoint it was trained with"
                )
            self._head = model.eval().numpy_logits()
        else:
            model = build_model(ckpt, expected_raster_channels=CHANNELS)
            assert isinstance(model, PolicyClassifierNet)
            # the IL agent's runtime (ONNX Runtime when it works) for the classifier too,
            # compiled once per process and file version (~0.35 s of every route's agent)
            net = model.eval()
            self._vote_forward = cached_forward(
                classifier_checkpoint, net.for_inference, RasterConfig().shape, torch.device("cpu")
            )
        self.class_names = list(model.class_names)
        self.policies = [
            RLAgent(lib.checkpoint(n), name=n, kind=lib.get(n).scenario_kind)
            for n in self.class_names[1:]
        ]
        self.policy_kinds = {p.name: str(p.kind) for p in self.policies}
        """``Decision.policy`` label → the scenario kind each policy was trained for: where a
        policy drives without one near is measured (``misplaced_by_policy``)."""
        self._policy_shares = [
            self.shared_features and p.reads_features_of(il_fingerprint) for p in self.policies
        ]
        self.switch = PolicySwitch(len(self.class_names), switch)
        self.vote_every = self.switch.config.vote_every
        self.reset()

    def reset(self) -> None:
        """A new route: IL in control."""
        self.il.reset()
        for p in self.policies:
            p.reset()
        self.switch.reset()
        self.last_vote = IL_CLASS
        self.active = IL_CLASS
        self._manoeuvre_steps = 0
        self._step = 0
        self._standstill_steps = 0
        self._barred = IL_CLASS
        """The policy handed back at a standstill (IL_CLASS: none)."""

    def vote(self, obs: SensorObservation) -> int:
        """The classifier's class for this observation."""
        if self.shared_features:
            return vote_of(self._head(self.il.logits_and_features(obs)[1]), self.il_margin)
        # the IL agent's checked, contiguous batch-1 inputs: both nets read the same sensor
        return vote_of(self._vote_forward.logits(*self.il._arrays([obs])), self.il_margin)

    def decide(self, inputs: SensorObservation) -> Decision:
        """Vote (every ``vote_every`` steps), switch, and let the acting policy decide."""
        voting = self._step % self.vote_every == 0
        self._step += 1
        self._watch_standstill(float(inputs.speed_history[-1]), voting)
        logit = features = None
        if self.shared_features and (
            voting
            or self.active == IL_CLASS
            or (self._policy_shares[self.active - 1] and self.policies[self.active - 1].deciding)
        ):
            logit, features = self.il.logits_and_features(inputs)
        if voting:
            if features is not None:
                vote = vote_of(self._head(features), self.il_margin)
            else:
                vote = self.vote(inputs)
            self._switch(vote)
        if self.active == IL_CLASS:
            return self.il.decide(inputs) if logit is None else self.il.decide_from_logit(logit)
        policy = self.policies[self.active - 1]
        if features is None or not self._policy_shares[self.active - 1]:
            return policy.decide(inputs)
        return policy.decide(inputs, il_features=features)

    def wants_raster(self) -> bool:
        """Whether the next :meth:`decide` reads the raster.

        It does for a vote, while IL drives, and when the acting policy chooses its next action;
        ``runtime.episode.run_route`` draws the raster for those steps only.
        """
        if self._step % self.vote_every == 0 or self.active == IL_CLASS:
            return True
        return self.policies[self.active - 1].deciding

    def _watch_standstill(self, speed_mps: float, voting: bool) -> None:
        """The standstill limit (module docs): count, hand back, lift the bar once moving.

        The hand-back waits for a voting step (at most ``vote_every`` − 1 steps late): only
        those are sure to have a raster (``wants_raster``), which the IL agent needs.
        """
        limit = self.switch.config.standstill_limit_steps
        if self._barred != IL_CLASS and speed_mps > MOVING_AGAIN_MPS:
            self._barred = IL_CLASS
        still = self.active != IL_CLASS and speed_mps < BLOCKED_SPEED_MPS
        self._standstill_steps = self._standstill_steps + 1 if still else 0
        if voting and limit and self._standstill_steps >= limit:
            self._barred, self._standstill_steps = self.active, 0
            self.switch.hand_back()
            self.active = IL_CLASS

    def _switch(self, vote: int) -> None:
        """Count a vote: the switch's hysteresis, and a lane change in progress kept."""
        if vote == self._barred:
            vote = IL_CLASS  # handed back at a standstill: not again until the ego moves
        changing = (
            self.active != IL_CLASS and self.policies[self.active - 1].last_action in LANE_CHANGES
        )
        self._manoeuvre_steps = self._manoeuvre_steps + self.vote_every if changing else 0
        if changing and vote == IL_CLASS and self._manoeuvre_steps <= MAX_MANOEUVRE_STEPS:
            vote = self.active  # mid-manoeuvre: the policy keeps the wheel
        active = self.switch.update(vote)
        if active != self.active and active != IL_CLASS:
            self.policies[active - 1].reset()  # decides afresh on its first step
        self.active, self.last_vote = active, vote


DEFAULT_IL = "models/il_d2/best.pt"
"""The IL agent of a library whose manifest names none (the first shipped libraries')."""


def defix_from_library(
    library: str | os.PathLike[str],
    il_checkpoint: str | os.PathLike[str] | None = None,
    classifier_checkpoint: str | os.PathLike[str] | None = None,
    switch: SwitchConfig | None = None,
) -> DefixAgent:
    """The DeFIX agent of a library: its ``classifier/best.pt`` and the IL model it names.

    The IL agent is ``il_checkpoint`` if given, else the one the library's manifest records (its
    policies' frozen features are that net's), else ``DEFAULT_IL`` (libraries that record none).
    """
    lib = Path(library)
    il = il_checkpoint or library_il_checkpoint(lib)
    clf = classifier_checkpoint or lib / "classifier" / "best.pt"
    return DefixAgent(il, clf, lib, switch)


def library_il_checkpoint(library: str | os.PathLike[str]) -> Path:
    """The IL checkpoint a library's policies read.

    The one its manifest records, else ``DEFAULT_IL``, found in this project or beside the
    library in a fetched ``models/``.
    """
    from defix_sumo.agents.policy_library import PolicyLibrary
    from defix_sumo.resources import project_root

    lib = Path(library)
    recorded = Path(PolicyLibrary(lib).il_checkpoint or DEFAULT_IL)
    # a recorded path is the project's (models/il/best.pt): in this project, or beside the
    # library in a fetched models/ folder (DIR/models/defix beside DIR/models/il)
    candidates = [project_root() / recorded, lib.resolve().parent.parent / recorded]
    return next((c for c in candidates if c.is_file()), candidates[0])
