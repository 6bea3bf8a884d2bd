"""Policy classifier: label rules on hand-made drives, net shapes, a tiny overfit, the DeFIX agent
deciding from observations built without any world."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
import torch

from defix_sumo.agents.base import SensorObservation
from defix_sumo.agents.policy_classifier import PolicyClassifierNet
from defix_sumo.sensors.raster_config import CHANNELS, RasterConfig
from defix_sumo.stage2.classifier_data import label_states
from defix_sumo.stage2.train_classifier import class_weights, confusion, per_class_metrics

STUCK = {"stuck_vehicle": 1, "static_obstacle": 2}


def _drive(speeds, actors, roles, rewards):  # type: ignore[no-untyped-def]
    return {
        "speed": np.asarray(speeds, float),
        "hazard_actor": np.asarray(actors, dtype=str),
        "hazard_role": np.asarray(roles, dtype=str),
        "reward": np.asarray(rewards, float),
    }


def test_window_labels_start_at_the_first_stop_behind_the_actor() -> None:
    # approaching the stuck car (moving, hazard on), stopping behind it, waiting, then a box
    drive = _drive(
        speeds=[5, 3, 0, 0, 0, 2, 0, 0],
        actors=["", "s", "s", "s", "s", "", "b", "b"],
        roles=["", *["stuck_vehicle"] * 4, "", *["static_obstacle"] * 2],
        rewards=[7, 4, 2, 2, 2, 5, 2, -98],
    )
    assert label_states(drive, STUCK, "window").tolist() == [0, 0, 1, 1, 1, 0, 2, 2]
    # the hazard variant opens the window while the ego still approaches
    assert label_states(drive, STUCK, "hazard").tolist() == [0, 1, 1, 1, 1, 0, 2, 2]
    with pytest.raises(ValueError, match="label rule 'nope'"):
        label_states(drive, STUCK, "nope")


def test_the_papers_rule_on_our_reward_fires_only_at_the_60_s_term() -> None:
    """Behind a stuck car R = δ ≥ 0 until the standstill term: the paper's rule says IL there."""
    drive = _drive(
        speeds=[0, 0, 0, 0],
        actors=["s"] * 4,
        roles=["stuck_vehicle"] * 4,
        rewards=[2.1, 2.1, 2.1, -97.9],  # δ, δ, δ, δ - 100 (stopped 60 s)
    )
    assert label_states(drive, STUCK, "paper").tolist() == [0, 0, 0, 1]
    assert label_states(drive, STUCK, "window").tolist() == [1, 1, 1, 1]
    with pytest.raises(ValueError, match="label rule"):
        label_states(drive, STUCK, "nope")


def test_weights_and_metrics() -> None:
    labels = np.array([0] * 90 + [1] * 10)
    w = class_weights(labels, 3)
    assert w.tolist() == pytest.approx([100 / (2 * 90), 100 / (2 * 10), 0.0])
    m = confusion(np.array([0, 0, 1, 1]), np.array([0, 1, 1, 1]), 2)
    assert m.tolist() == [[1, 1], [0, 2]]
    metrics = per_class_metrics(m, ["il", "p"])
    assert metrics["il"]["recall"] == 0.5 and metrics["p"]["precision"] == pytest.approx(2 / 3)
    assert metrics["macro_recall"] == pytest.approx(0.75)


def _net(n: int = 3) -> PolicyClassifierNet:
    torch.manual_seed(0)
    c, h, w = RasterConfig().shape
    names = ["il", *(f"p{i}" for i in range(1, n))]
    return PolicyClassifierNet(names, in_channels=c, image_size=[h, w], speed_chunk=10)


def test_shapes_and_a_tiny_overfit() -> None:
    net = _net(3)
    c, h, w = RasterConfig().shape
    g = torch.Generator().manual_seed(0)
    raster = (torch.rand(12, c, h, w, generator=g) > 0.9).to(torch.uint8) * 255
    target = torch.randn(12, 2, generator=g)
    speed = torch.rand(12, 120, generator=g) * 5
    labels = torch.arange(12) % 3
    assert net(raster, target, speed).shape == (12, 3)
    opt = torch.optim.Adam(net.parameters(), lr=3e-3)
    for _ in range(60):
        loss = torch.nn.functional.cross_entropy(net(raster, target, speed), labels)
        opt.zero_grad()
        loss.backward()
        opt.step()
    net.eval()
    assert (net.vote(raster, target, speed) == labels).float().mean() >= 0.9
    with pytest.raises(ValueError, match="class_names"):
        PolicyClassifierNet(["p1", "il"], in_channels=c, image_size=[h, w])


def test_the_defix_agent_decides_from_observations_built_without_a_world(tmp_path: Path) -> None:
    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.defix_agent import DefixAgent
    from defix_sumo.agents.dqn import KIND as DQN_KIND
    from defix_sumo.agents.dqn import policy_from_il
    from defix_sumo.agents.policy_classifier import KIND
    from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary
    from defix_sumo.resources import project_root

    il = project_root() / "models" / "il_d2" / "best.pt"
    lib = PolicyLibrary(tmp_path / "lib")
    policy = policy_from_il(il, [16], False)
    save_checkpoint(tmp_path / "lib" / "p1" / "best.pt", policy, DQN_KIND, policy.init_kwargs)
    lib.add(PolicyEntry("p1", "agent_blocked", "stuck_vehicle", [], 1.0, "p1/best.pt"))
    net = _net(2)
    with torch.no_grad():  # a classifier that always votes for the policy
        net.head[-1].weight.zero_()
        net.head[-1].bias.copy_(torch.tensor([0.0, 5.0]))
    clf = save_checkpoint(
        tmp_path / "clf.pt", net, KIND, net.init_kwargs, raster_channels=list(CHANNELS)
    )
    from defix_sumo.agents.switching import SwitchConfig

    agent = DefixAgent(il, clf, tmp_path / "lib", SwitchConfig(vote_every=1))
    assert agent.privileged is False and agent.class_names == ["il", "p1"]
    obs = SensorObservation(
        raster=np.zeros(RasterConfig().shape, np.uint8),
        target_ego=np.array([6.0, 0.0], np.float32),
        speed_history=np.zeros(120, np.float32),
    )
    policies = [agent.decide(obs).policy for _ in range(5)]
    # three votes for the policy hand it control (the default hysteresis)
    assert policies[:2] == ["il", "il"] and policies[2:] == ["rl:p1"] * 3
    # the same net at an operating point its 5-logit lead does not pass: IL keeps the wheel
    save_checkpoint(
        tmp_path / "clf_margin.pt",
        net,
        KIND,
        net.init_kwargs,
        raster_channels=list(CHANNELS),
        extra={"il_margin": 5.5},
    )
    cautious = DefixAgent(
        il, tmp_path / "clf_margin.pt", tmp_path / "lib", SwitchConfig(vote_every=1)
    )
    assert cautious.il_margin == 5.5
    assert {cautious.decide(obs).policy for _ in range(5)} == {"il"}
    # a margin per class: the checkpoint's ``class_margins`` decide, not ``il_margin``
    save_checkpoint(
        tmp_path / "clf_class.pt",
        net,
        KIND,
        net.init_kwargs,
        raster_channels=list(CHANNELS),
        extra={"il_margin": 5.5, "class_margins": [0.0, 0.5]},
    )
    per_class = DefixAgent(
        il, tmp_path / "clf_class.pt", tmp_path / "lib", SwitchConfig(vote_every=1)
    )
    assert per_class.il_margin == [0.0, 0.5]
    assert [per_class.decide(obs).policy for _ in range(5)][2:] == ["rl:p1"] * 3


def test_train_classifier_then_evaluate_defix_from_the_cli(tmp_path: Path) -> None:
    import json

    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.dqn import KIND as DQN_KIND
    from defix_sumo.agents.dqn import policy_from_il
    from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary
    from defix_sumo.cli import main
    from defix_sumo.resources import project_root

    root = project_root()
    lib_dir = tmp_path / "lib"
    policy = policy_from_il(root / "models" / "il_d2" / "best.pt", [16], False)
    save_checkpoint(lib_dir / "stuck" / "best.pt", policy, DQN_KIND, policy.init_kwargs)
    mini_file = root / "routes" / "mini" / "stuck_arterial.rou.xml"
    PolicyLibrary(lib_dir).add(
        PolicyEntry(
            "stuck", "agent_blocked", "stuck_vehicle", [str(mini_file)], 1.0, "stuck/best.pt"
        )
    )
    cfg = tmp_path / "clf.yaml"
    cfg.write_text("epochs: 1\n")
    mini = str(root / "routes" / "mini")
    quiet = ["--seeds", "0"]
    assert (
        main(
            [
                "train-classifier",
                "--library",
                str(lib_dir),
                "--data",
                str(tmp_path / "data"),
                "--routes",
                "val",
                "--limit",
                "1",
                "--mini-seeds",
                "0",
                "--held-out-routes",
                mini,
                "--config",
                str(cfg),
                *quiet,
            ]
        )
        == 0
    )
    metrics = json.loads((lib_dir / "classifier" / "metrics.json").read_text())
    assert metrics["class_names"] == ["il", "stuck"]
    # a route drive gives IL states, the IL agent standing behind the stuck car of the library
    # policy's training mini the policy's: both classes are in the data
    assert all(n > 0 for n in metrics["train_counts"])
    assert len(list((tmp_path / "data" / "minis").glob("*.npz"))) == 1
    # the policy drove its own training mini too, and those states behind the stuck car are its
    (drive,) = (tmp_path / "data" / "policies" / "stuck").glob("*.npz")
    with np.load(drive) as z:
        assert "stuck_vehicle" in set(z["hazard_role"].tolist())
    assert (lib_dir / "classifier" / "confusion.png").stat().st_size > 0
    # the folder read back without driving gives the states the classifier trained on
    from defix_sumo.stage2.classifier_data import load_data_dir

    again = load_data_dir(tmp_path / "data", {"stuck_vehicle": 1})
    assert np.bincount(again["train"]["label"], minlength=2).tolist() == metrics["train_counts"]
    assert len(again["held_out"]["label"]) == sum(metrics["held_out_counts"])
    out = tmp_path / "eval"
    assert (
        main(
            [
                "evaluate",
                "--agent",
                "defix",
                "--library",
                str(lib_dir),
                "--routes",
                mini,
                "--out",
                str(out),
                *quiet,
            ]
        )
        == 0
    )
    (route,) = json.loads((out / "summary.json").read_text())["routes"]
    assert route["steps"] > 0


def test_library_minis_lists_each_training_mini_once_and_names_a_missing_one(
    tmp_path: Path,
) -> None:
    from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary
    from defix_sumo.stage2.classifier_data import library_minis

    a, b = tmp_path / "a.rou.xml", tmp_path / "b.rou.xml"
    a.write_text("<routes/>")
    b.write_text("<routes/>")
    lib = PolicyLibrary(tmp_path / "lib")
    lib.add(PolicyEntry("p0", "agent_blocked", "stuck_vehicle", [str(a), str(b)], 1.0, "p0.pt"))
    lib.add(PolicyEntry("p1", "collision_static", "static_obstacle", [str(b)], 1.0, "p1.pt"))
    assert library_minis(tmp_path / "lib") == [a, b]
    b.unlink()
    with pytest.raises(FileNotFoundError, match=r"manifest\.json.*'p0'.*b\.rou\.xml"):
        library_minis(tmp_path / "lib")


def _one_policy_library(tmp_path: Path, il: Path) -> Path:
    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.dqn import KIND as DQN_KIND
    from defix_sumo.agents.dqn import policy_from_il
    from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary

    torch.manual_seed(0)
    policy = policy_from_il(il, [16], False, vehicle_grid=8)
    save_checkpoint(tmp_path / "lib" / "p1" / "best.pt", policy, DQN_KIND, policy.init_kwargs)
    PolicyLibrary(tmp_path / "lib").add(
        PolicyEntry("p1", "agent_blocked", "stuck_vehicle", [], 1.0, "p1/best.pt")
    )
    return tmp_path / "lib"


def _head_classifier(tmp_path: Path, il: Path, bias: list[float]) -> Path:
    from defix_sumo.agents.checkpoint import load_checkpoint, save_checkpoint, weights_fingerprint
    from defix_sumo.agents.policy_classifier import HEAD_KIND, FeatureClassifierNet

    torch.manual_seed(0)
    head = FeatureClassifierNet(["il", "p1"], weights_fingerprint(load_checkpoint(il).state_dict))
    with torch.no_grad():  # constant votes: the last layer's bias alone
        head.head[-1].weight.zero_()
        head.head[-1].bias.copy_(torch.tensor(bias))
    return save_checkpoint(tmp_path / "head.pt", head, HEAD_KIND, head.init_kwargs)


def _obs(seed: int = 0) -> SensorObservation:
    rng = np.random.default_rng(seed)
    return SensorObservation(
        raster=(rng.random(RasterConfig().shape) < 0.05).astype(np.uint8) * 255,
        target_ego=np.array([6.0, 0.5], np.float32),
        speed_history=rng.uniform(0, 8, 120).astype(np.float32),
    )


def test_a_feature_head_classifier_drives_on_one_il_forward_a_step(tmp_path: Path) -> None:
    """IL decision, vote and the RL policy's state from one forward; the same decisions as the
    policy's own forward; another IL net is refused by name."""
    from defix_sumo.agents.defix_agent import DefixAgent
    from defix_sumo.agents.dqn import RLAgent
    from defix_sumo.agents.il_agent import ILAgent
    from defix_sumo.errors import CheckpointError
    from defix_sumo.resources import project_root

    il = project_root() / "models" / "il_d2" / "best.pt"
    lib = _one_policy_library(tmp_path, il)
    from defix_sumo.agents.switching import SwitchConfig

    clf = _head_classifier(tmp_path, il, [0.0, 5.0])
    agent = DefixAgent(il, clf, lib, SwitchConfig(vote_every=1))
    assert agent.shared_features and agent._policy_shares == [True]
    calls = {"n": 0}
    forward = agent.il._forward

    class Counting:
        def __getattr__(self, name: str) -> object:
            return getattr(forward, name)

        def logits_and_features(self, *a: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
            calls["n"] += 1
            return forward.logits_and_features(*a)

    agent.il._forward = Counting()  # type: ignore[assignment]
    alone = RLAgent(lib / "p1" / "best.pt", name="p1")
    steps = [_obs(i) for i in range(12)]
    got = [agent.decide(o) for o in steps]
    assert calls["n"] == len(steps)  # one forward a step, nothing else ran a CNN
    assert [d.policy for d in got[:2]] == ["il", "il"] and {d.policy for d in got[2:]} == {"rl:p1"}
    # the policy's decisions from the shared features are its own forward's
    alone.reset()
    for o, d in zip(steps[2:], got[2:], strict=True):
        assert alone.decide(o) == d
    np.testing.assert_allclose(
        alone.q_values_from_features(steps[0], ILAgent(il).logits_and_features(steps[0])[1]),
        alone.q_values(steps[0]),
        atol=1e-4,
    )
    other = tmp_path / "other_il.pt"
    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.il_net import KIND, BrakeNet

    torch.manual_seed(3)
    net = BrakeNet(len(CHANNELS), RasterConfig().shape[1:], speed_chunk=10)
    save_checkpoint(other, net, KIND, net.init_kwargs, raster_channels=list(CHANNELS))
    with pytest.raises(CheckpointError, match=r"head\.pt.*another IL net.*other_il\.pt"):
        DefixAgent(other, tmp_path / "head.pt", lib)


def test_the_classifier_votes_every_n_steps_and_counts_votes_not_steps(tmp_path: Path) -> None:
    from defix_sumo.agents.defix_agent import DefixAgent
    from defix_sumo.agents.switching import SwitchConfig
    from defix_sumo.resources import project_root

    il = project_root() / "models" / "il_d2" / "best.pt"
    lib = _one_policy_library(tmp_path, il)
    clf = _head_classifier(tmp_path, il, [0.0, 5.0])
    agent = DefixAgent(il, clf, lib, SwitchConfig(vote_every=5))
    votes = {"n": 0}
    vote = agent._switch

    def counted(v: int) -> None:
        votes["n"] += 1
        vote(v)

    agent._switch = counted  # type: ignore[method-assign]
    policies = [agent.decide(_obs(i)).policy for i in range(20)]
    assert votes["n"] == 4  # steps 0, 5, 10, 15
    # three votes for the policy (steps 0, 5, 10) hand it control at the third
    assert policies[:10] == ["il"] * 10 and policies[10:] == ["rl:p1"] * 10
    with pytest.raises(ValueError, match="vote_every"):
        SwitchConfig(vote_every=0)


def test_train_classifier_on_il_features_learns_and_names_its_il_net(tmp_path: Path) -> None:
    import dataclasses

    from defix_sumo.agents.checkpoint import load_checkpoint, weights_fingerprint
    from defix_sumo.resources import project_root
    from defix_sumo.stage2.train_classifier import TrainClassifierConfig, train_classifier

    il = project_root() / "models" / "il_d2" / "best.pt"
    rng = np.random.default_rng(0)
    n = 96
    c, h, w = RasterConfig().shape
    raster = np.zeros((n, c, h, w), np.uint8)
    label = (np.arange(n) % 2).astype(np.int64)
    raster[label == 1, CHANNELS.index("vehicles"), 40:64, 56:72] = 255  # a car ahead: class 1
    data = {
        "raster": raster,
        "target": np.tile(np.array([[6.0, 0.0]], np.float32), (n, 1)),
        "speed_hist": rng.uniform(0, 5, (n, 120)).astype(np.float32),
        "label": label,
    }
    cfg = dataclasses.replace(TrainClassifierConfig(), trunk="il_features", epochs=30, lr=3e-3)
    summary = train_classifier(data, data, ["il", "p1"], tmp_path / "clf", cfg, il_checkpoint=il)
    assert summary["best"]["macro_recall"] >= 0.9
    ckpt = load_checkpoint(tmp_path / "clf" / "best.pt", "policy_classifier_head")
    assert ckpt.model_kwargs["il_fingerprint"] == weights_fingerprint(
        load_checkpoint(il).state_dict
    )
    with pytest.raises(ValueError, match="needs the IL checkpoint"):
        train_classifier(data, data, ["il", "p1"], tmp_path / "x", cfg)
    with pytest.raises(ValueError, match="trunk must be one of"):
        TrainClassifierConfig(trunk="both")


def test_an_evaluation_that_keeps_states_gives_the_classifier_datas_own_drive(
    tmp_path: Path,
) -> None:
    """The loop's shared drive: an IL evaluation of a route with ``samples_dir`` leaves the very
    states the classifier data's own drive of it would (and the collection then skips it)."""
    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.resources import project_root, resolve_network
    from defix_sumo.runtime.episode import EpisodeConfig
    from defix_sumo.runtime.evaluate import EvalRequest, evaluate
    from defix_sumo.stage2.classifier_data import collect_classifier_data

    root = project_root()
    route = root / "routes" / "mini" / "stuck_arterial.rou.xml"
    agent = AgentSpec("il", str(root / "models" / "il_d2" / "best.pt"))
    net = resolve_network(None)
    episode = EpisodeConfig(camera_every_n=0)
    (own,) = collect_classifier_data(
        [route], [0], agent, tmp_path / "own", net_file=net, episode=episode
    )
    evaluate(
        EvalRequest(
            agent=agent,
            net_file=net,
            route_set="mini",
            route_files=[route],
            out_dir=tmp_path / "eval",
            episode=episode,
            record=False,
            samples_dir=tmp_path / "shared",
        )
    )
    shared = tmp_path / "shared" / own.name
    with np.load(own) as a, np.load(shared) as b:
        assert sorted(a.files) == sorted(b.files) and len(a["reward"]) >= 5
        for key in a.files:
            np.testing.assert_array_equal(a[key], b[key], err_msg=key)
    before = shared.stat().st_mtime_ns
    assert collect_classifier_data(
        [route], [0], agent, tmp_path / "shared", net_file=net, episode=episode
    ) == [shared]
    assert shared.stat().st_mtime_ns == before  # found, not driven again


def test_the_vote_at_margin_zero_is_the_argmax_and_a_margin_keeps_close_calls_with_il() -> None:
    from defix_sumo.agents.policy_classifier import vote_of

    rng = np.random.default_rng(0)
    logits = rng.normal(size=(500, 4)).astype(np.float32)
    logits[::7, 2] = logits[::7, 0]  # ties between IL and a policy go to IL, as argmax's do
    assert [vote_of(row) for row in logits] == list(logits.argmax(axis=1))
    assert vote_of(np.array([[0.0, 0.4, 0.1]]), il_margin=0.5) == 0  # a batch of one
    assert vote_of(np.array([0.0, 0.6, 0.1]), il_margin=0.5) == 1


def test_a_margin_per_class_holds_back_only_its_own_class() -> None:
    from defix_sumo.agents.policy_classifier import votes_of

    rng = np.random.default_rng(1)
    logits = rng.normal(size=(400, 4))
    one = votes_of(logits, 0.7)
    assert np.array_equal(votes_of(logits, [0.0, 0.7, 0.7, 0.7]), one)  # equal: one margin
    per_class = votes_of(logits, [0.0, 0.0, 5.0, 0.0])  # class 2 held back, 1 and 3 free
    assert not (per_class == 2).any()
    lead = logits[:, 1:] - logits[:, :1]
    free = (lead[:, 0] > 0) & (lead[:, 0] > lead[:, 2])  # class 1 beats IL and class 3
    assert np.all(per_class[free] == 1)
    assert np.all(per_class[(lead[:, [0, 2]] <= 0).all(axis=1)] == 0)
    # the lead above its own margin decides between two policies that both pass theirs
    assert list(votes_of(np.array([[0.0, 3.0, 2.0]]), [0.0, 2.0, 0.0])) == [2]
    with pytest.raises(ValueError, match="2 class margins for 4 classes"):
        votes_of(logits, [0.0, 1.0])


def test_class_margins_meet_both_targets_where_one_margin_must_silence_a_class() -> None:
    from defix_sumo.agents.policy_classifier import votes_of
    from defix_sumo.stage2.train_classifier import (
        choose_class_margins,
        choose_il_margin,
        confusion,
    )

    rng = np.random.default_rng(0)
    # 400 IL states: class 1 leads IL by up to 1, class 2 by up to 4 (its states look alike)
    il = np.column_stack([np.zeros(400), rng.uniform(-3, 1, 400), rng.uniform(-3, 4, 400)])
    own1 = np.column_stack([np.zeros(40), rng.uniform(1.5, 3, 40), np.full(40, -3.0)])
    own2 = np.column_stack([np.zeros(40), np.full(40, -3.0), rng.uniform(0, 4.5, 40)])
    logits = np.concatenate([il, own1, own2])
    labels = np.repeat([0, 1, 2], [400, 40, 40])
    one = choose_il_margin(logits, labels, 0.98)
    margins = choose_class_margins(logits, labels, 0.98, 0.5)
    assert margins[0] == 0.0 and margins[1] < one  # class 1 needs no margin that high

    def judged(m):  # type: ignore[no-untyped-def]
        matrix = confusion(labels, votes_of(logits, m), 3)
        return matrix[0, 0] / 400, np.diag(matrix) / np.maximum(matrix.sum(axis=0), 1), matrix

    il_recall, precision, matrix = judged(margins)
    assert il_recall >= 0.98 and (precision[1:] >= 0.5).all()
    assert matrix[1, 1] / 40 > judged([0.0, one, one])[2][1, 1] / 40  # more of class 1 kept
    # a class no margin makes precise enough is silenced, not left to take IL's states
    hopeless = np.concatenate(
        [il, np.column_stack([np.zeros(4), np.full(4, -3.0), rng.uniform(-3, 4, 4)])]
    )
    hopeless_labels = np.repeat([0, 2], [400, 4])
    m = choose_class_margins(hopeless, hopeless_labels, 0.98, 0.5)
    assert not (votes_of(hopeless, m) == 2).any()


def test_balanced_sampling_draws_every_class_about_equally_often() -> None:
    from defix_sumo.stage2.train_classifier import TrainClassifierConfig, epoch_order

    labels = np.repeat([0, 1, 2], [900, 90, 10])
    order = epoch_order(labels, 3, "balanced", np.random.default_rng(0))
    assert len(order) == 1000
    drawn = np.bincount(labels[order], minlength=3) / 1000
    assert np.allclose(drawn, 1 / 3, atol=0.05)
    shuffled = epoch_order(labels, 3, "shuffle", np.random.default_rng(0))
    assert sorted(shuffled) == list(range(1000))
    with pytest.raises(ValueError, match="sampling must be one of"):
        TrainClassifierConfig(sampling="oversample")
    with pytest.raises(ValueError, match="needs il_recall_target"):
        TrainClassifierConfig(policy_precision_target=0.5)


def test_the_il_margin_is_the_smallest_that_keeps_the_target_share_of_il_states() -> None:
    from defix_sumo.stage2.train_classifier import choose_il_margin

    # IL states whose best policy leads IL by -1, 0.2, 0.5, 0.9 (four), a policy state by 3
    logits = np.array([[1, 0, 0], [0, 0.2, 0], [0, 0, 0.5], [0, 0.9, 0], [0, 3, 0]], np.float32)
    labels = np.array([0, 0, 0, 0, 1])
    assert choose_il_margin(logits, labels, 0.5) == pytest.approx(0.2)  # 2 of 4 at lead ≤ 0.2
    assert choose_il_margin(logits, labels, 0.75) == pytest.approx(0.5)
    assert choose_il_margin(logits, labels, 1.0) == pytest.approx(0.9)
    assert choose_il_margin(logits, labels, 0.25) == 0.0  # never below the plain argmax
    with pytest.raises(ValueError, match="il_recall_target must be in"):
        from defix_sumo.stage2.train_classifier import TrainClassifierConfig

        TrainClassifierConfig(il_recall_target=1.5)


def test_a_classifier_trained_for_an_il_recall_stores_its_margin_and_the_agent_uses_it(
    tmp_path: Path,
) -> None:
    import dataclasses

    from defix_sumo.agents.checkpoint import load_checkpoint
    from defix_sumo.stage2.train_classifier import (
        TrainClassifierConfig,
        choose_il_margin,
        train_classifier,
    )

    rng = np.random.default_rng(0)
    n = 64
    c, h, w = RasterConfig().shape
    label = (np.arange(n) % 4 == 0).astype(np.int64)  # a rare policy class
    raster = rng.integers(0, 2, (n, c, h, w)).astype(np.uint8) * 255  # noise: no clean split
    data = {
        "raster": raster,
        "target": np.tile(np.array([[6.0, 0.0]], np.float32), (n, 1)),
        "speed_hist": rng.uniform(0, 5, (n, 120)).astype(np.float32),
        "label": label,
    }
    cfg = dataclasses.replace(
        TrainClassifierConfig(), epochs=2, widths=[4, 8], il_recall_target=1.0, torch_threads=1
    )
    summary = train_classifier(data, data, ["il", "p1"], tmp_path / "clf", cfg)
    point = summary["operating_point"]
    assert point["il"]["recall"] == 1.0 and point["il_margin"] >= 0.0
    ckpt = load_checkpoint(tmp_path / "clf" / "best.pt", "policy_classifier")
    assert ckpt.extra["il_margin"] == point["il_margin"]
    assert point["il_margin"] == choose_il_margin(
        _logits_of_checkpoint(ckpt, data), data["label"], 1.0
    )
    # with a precision target too: a margin per class, stored and reported
    per_class = dataclasses.replace(cfg, policy_precision_target=0.5)
    summary = train_classifier(data, data, ["il", "p1"], tmp_path / "clf2", per_class)
    point = summary["operating_point"]
    ckpt = load_checkpoint(tmp_path / "clf2" / "best.pt", "policy_classifier")
    assert "il_margin" not in ckpt.extra and ckpt.extra["class_margins"] == point["class_margins"]
    assert len(point["class_margins"]) == 2 and point["il"]["recall"] == 1.0


def _logits_of_checkpoint(ckpt, data):  # type: ignore[no-untyped-def]
    from defix_sumo.agents.checkpoint import build_model
    from defix_sumo.stage2.train_classifier import logits_of

    return logits_of(build_model(ckpt), data)
