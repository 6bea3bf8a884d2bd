"""train-rl end to end with a tiny budget (TorchRL collector → buffer → DQNLoss), the library it
fills, evaluate with the trained policy, and kill -9 then resume."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
import torch
import yaml

from defix_sumo.agents.checkpoint import save_checkpoint
from defix_sumo.agents.il_net import KIND as IL_KIND
from defix_sumo.agents.il_net import BrakeNet
from defix_sumo.agents.policy_library import PolicyLibrary
from defix_sumo.cli import main
from defix_sumo.resources import project_root
from defix_sumo.sensors.raster_config import CHANNELS, RasterConfig

MINI = project_root() / "routes" / "mini" / "stuck_arterial.rou.xml"


@pytest.fixture(scope="module")
def il_ckpt(tmp_path_factory: pytest.TempPathFactory) -> Path:
    torch.manual_seed(0)
    net = BrakeNet(in_channels=len(CHANNELS), image_size=RasterConfig().shape[1:])
    path = tmp_path_factory.mktemp("il") / "il.pt"
    return save_checkpoint(path, net, IL_KIND, net.init_kwargs, raster_channels=list(CHANNELS))


def _config(tmp: Path, **overrides: object) -> Path:
    cfg = {
        "frames": 96,
        "frames_per_batch": 32,
        "init_random_frames": 32,
        "updates_per_batch": 2,
        "batch_size": 16,
        "eval_every_frames": 96,
        "eval_episodes": 1,
        "eps_anneal_frames": 64,
        "n_steps": 3,
        "traffic_vehicles": 0,
        "traffic_pedestrians": 0,
        **overrides,
    }
    path = tmp / "rl.yaml"
    path.write_text(yaml.safe_dump(cfg))
    return path


def test_train_rl_smoke_fills_the_library_and_the_policy_drives(
    il_ckpt: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    lib = tmp_path / "lib"
    argv = [
        "train-rl",
        "--scenarios",
        str(MINI),
        "--out",
        str(lib / "stuck"),
        "--config",
        str(_config(tmp_path)),
        "--il-checkpoint",
        str(il_ckpt),
    ]
    assert main(argv) == 0
    out = lib / "stuck"
    for name in ("best.pt", "last.pt", "metrics.json", "history.json", "learning_curve.png"):
        assert (out / name).is_file(), name
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["frames"] >= 96 and metrics["failure_kind"] == "agent_blocked"
    assert (out / "logs" / "dqn" / "scalars").is_dir()  # TorchRL's CSV logger
    entry = PolicyLibrary(lib).get("stuck")
    assert entry.scenario_kind == "stuck_vehicle" and entry.checkpoint == "stuck/best.pt"
    # rerun = resume: nothing left to do, same result
    assert main(argv) == 0
    assert json.loads((out / "metrics.json").read_text())["frames"] == metrics["frames"]
    # the policy drives a mini-scenario through evaluate
    ev = tmp_path / "eval"
    assert (
        main(
            [
                "evaluate",
                "--agent",
                "rl",
                "--library",
                str(lib),
                "--policy",
                "stuck",
                "--routes",
                str(MINI),
                "--out",
                str(ev),
                "--vehicles",
                "0",
                "--pedestrians",
                "0",
            ]
        )
        == 0
    )
    route = json.loads(next((ev / "routes").glob("*.json")).read_text())
    assert route["success"] in (True, False) and route["steps"] > 0
    capsys.readouterr()


def test_the_prioritized_buffer_samples_large_td_errors_more_often() -> None:
    from dataclasses import replace

    from tensordict import TensorDict

    from defix_sumo.stage2.rl_config import TrainRLConfig
    from defix_sumo.stage2.rl_model import make_replay_buffer

    cfg = replace(TrainRLConfig(), buffer_size=64, batch_size=32, prioritized_replay=True)
    buffer = make_replay_buffer(cfg)
    buffer.extend(TensorDict({"x": torch.arange(64.0)}, batch_size=[64]))
    sample = buffer.sample()
    # new transitions share the top priority: uniform draws, equal weights for DQNLoss
    assert torch.equal(sample["priority_weight"], torch.ones(32))
    assert torch.equal(sample["x"], sample["index"].float())
    # one transition with a large TD error, the others small
    big = sample["x"][0]
    sample.set("td_error", torch.where(sample["x"] == big, 100.0, 1e-4))
    buffer.update(sample)
    draws = [buffer.sample() for _ in range(20)]
    hits = sum(int((d["x"] == big).sum()) for d in draws)
    # p ∝ |δ|^0.6: 10^0.6 ≈ 4 against 1 for each of the ~37 never-sampled transitions
    # (still at the top priority) and ~0.07 for the small ones: ~9 % of 640 draws, uniform 1.6 %
    assert hits > 35
    # the often-drawn transition is down-weighted, a rare one is not
    d = draws[0]
    assert float(d["priority_weight"][d["x"] == big].max()) < float(d["priority_weight"].max())
    # the uniform buffer hands out no weights
    uniform = make_replay_buffer(replace(cfg, prioritized_replay=False))
    uniform.extend(TensorDict({"x": torch.arange(64.0)}, batch_size=[64]))
    assert "priority_weight" not in uniform.sample().keys()


def test_train_rl_runs_with_the_prioritized_buffer(il_ckpt: Path, tmp_path: Path) -> None:
    lib = tmp_path / "lib"
    cfg = _config(tmp_path, prioritized_replay=True)
    argv = ["train-rl", "--scenarios", str(MINI), "--out", str(lib / "per")]
    assert main([*argv, "--config", str(cfg), "--il-checkpoint", str(il_ckpt)]) == 0
    saved = yaml.safe_load((lib / "per" / "config.yaml").read_text())
    assert saved["prioritized_replay"] is True
    assert json.loads((lib / "per" / "metrics.json").read_text())["frames"] >= 96


def test_kill_9_mid_training_then_the_same_command_resumes(il_ckpt: Path, tmp_path: Path) -> None:
    import os
    import signal
    import subprocess
    import sys
    import time

    from defix_sumo.agents.checkpoint import load_checkpoint
    from defix_sumo.agents.dqn import KIND

    out = tmp_path / "lib" / "stuck"
    cmd = [
        sys.executable,
        "-m",
        "defix_sumo",
        "train-rl",
        "--scenarios",
        str(MINI),
        "--out",
        str(out),
        "--il-checkpoint",
        str(il_ckpt),
        "--config",
        str(_config(tmp_path, frames=320, eval_every_frames=320, checkpoint_every_s=0.0)),
    ]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    deadline = time.monotonic() + 240
    frames_at_kill = 0
    try:
        while time.monotonic() < deadline and proc.poll() is None:
            if (out / "last.pt").is_file():
                try:
                    frames_at_kill = int(load_checkpoint(out / "last.pt", KIND).extra["frames"])
                except Exception:  # noqa: BLE001 - being written: try again
                    frames_at_kill = 0
                if frames_at_kill >= 64:
                    break
            time.sleep(0.2)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)  # the trainer and its collector process
        proc.wait()
    assert 64 <= frames_at_kill < 320, "the run was not caught mid-way"
    assert not (out / "metrics.json").exists()
    assert subprocess.run(cmd, capture_output=True, timeout=300).returncode == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert metrics["frames"] >= 320
    history = json.loads((out / "history.json").read_text())
    frames = [h["frames"] for h in history]
    assert frames == sorted(frames) and frames[0] < frames_at_kill  # kept from before the kill


@pytest.mark.slow
def test_a_short_training_run_learns_to_pass_the_stuck_car(tmp_path: Path) -> None:
    """On the trivial mini-scenario (open lane beside a stuck car), 15k decisions of DQN on the
    shipped IL features pass the car greedily, where uniformly random actions never do.

    Measured here, greedy success on the 10 evaluation seeds at 5k / 7.5k / 10k / 12.6k / 15k
    frames: training seed 0 0.3 / 0.4 / 1.0 / 1.0 / 1.0, seed 1 0.0 / 0.4 / 0.6 / 1.0 / 1.0,
    seed 2 0.7 / 0.3 / 1.0 / 1.0 / 1.0; a CI host reached only 0.4 by 10k with seed 0 (the
    collector processes' float paths differ between CPUs), hence 15k frames (~2 min on 2
    workers) for a margin. A learning run: behind ``--runslow``, and ``.ci/run`` runs it after
    the default suite."""
    import numpy as np

    from defix_sumo.envs.driving import EnvConfig, MiniScenarioEnv
    from defix_sumo.runtime.episode import EpisodeConfig
    from defix_sumo.sim.traffic import TrafficConfig

    seeds = range(10000, 10010)  # the training run's evaluation seeds
    quiet = EnvConfig(
        episode=EpisodeConfig(camera_every_n=0, traffic=TrafficConfig(vehicles=0, pedestrians=0))
    )
    env = MiniScenarioEnv(MINI, config=quiet)
    rng = np.random.default_rng(0)
    random_successes = 0
    for seed in seeds:
        env.reset(seed=seed)
        while True:
            *_, term, trunc, info = env.step(int(rng.integers(4)))
            if term or trunc:
                break
        random_successes += info["is_success"]
    env.close()

    cfg = _config(
        tmp_path,
        frames=15104,
        frames_per_batch=64,
        init_random_frames=1000,
        updates_per_batch=16,
        batch_size=64,
        eval_every_frames=5024,
        eval_episodes=len(seeds),
        eps_anneal_frames=6000,
        n_steps=5,
    )
    out = tmp_path / "lib" / "stuck"
    argv = ["train-rl", "--scenarios", str(MINI), "--out", str(out), "--config", str(cfg)]
    assert main([*argv, "--workers", "2"]) == 0
    metrics = json.loads((out / "metrics.json").read_text())
    assert random_successes == 0
    assert metrics["best_eval_success_rate"] >= 0.5, metrics


def _train_and_load(run_dir: Path, cfg: Path, il_ckpt: Path) -> tuple[list[dict], Any]:
    """``train-rl`` on :data:`MINI` into ``run_dir``: its history (timings dropped) and best.pt."""
    from defix_sumo.agents.checkpoint import load_checkpoint
    from defix_sumo.agents.dqn import KIND

    out = run_dir / "lib" / "stuck"
    argv = ["train-rl", "--scenarios", str(MINI), "--out", str(out), "--config", str(cfg)]
    assert main([*argv, "--il-checkpoint", str(il_ckpt)]) == 0
    history = [
        {k: v for k, v in row.items() if not k.startswith("time/")}
        for row in json.loads((out / "history.json").read_text())
    ]
    return history, load_checkpoint(out / "best.pt", KIND)


def test_background_evaluations_select_what_in_process_ones_would(
    il_ckpt: Path, tmp_path: Path
) -> None:
    """The checkpoint evaluations run beside the collector, on weight snapshots, their seeds
    split over two processes: same training rows, same evaluation results, same best
    checkpoint as when the trainer runs them itself
    (and a second run of the same seed is the same run: train-rl is deterministic). None
    before ``eval_from_frames``."""

    runs = []
    for name, background in (("bg", True), ("fg", False), ("bg_again", True)):
        (tmp_path / name).mkdir()
        cfg = _config(
            tmp_path / name,
            frames=96,
            eval_every_frames=32,
            eval_from_frames=64,
            eval_episodes=2,  # split over the two background workers
            eval_workers=2,
            eval_in_background=background,
        )
        runs.append(_train_and_load(tmp_path / name, cfg, il_ckpt))
    (h_bg, best_bg), *others = runs
    assert [h["frames"] for h in h_bg if "eval/return" in h] == [64, 96]
    for history, best in others:
        assert history == h_bg
        assert best.metrics["frames"] == best_bg.metrics["frames"]
        for key, value in best.state_dict.items():
            assert torch.equal(best_bg.state_dict[key], value), key


def test_an_evaluation_cut_off_by_a_kill_is_kept_and_gives_the_same_result_on_resume(
    il_ckpt: Path,
) -> None:
    """A background evaluation still running when the trainer stops is handed back by
    ``pending()`` (what ``last.pt`` keeps); evaluated again, it scores what it would have."""
    from dataclasses import replace

    from defix_sumo.agents.dqn import policy_from_il
    from defix_sumo.stage2.background_eval import CheckpointEvaluator
    from defix_sumo.stage2.greedy_eval import evaluate_greedy
    from defix_sumo.stage2.rl_config import TrainRLConfig

    cfg = replace(TrainRLConfig(), eval_episodes=1, traffic_vehicles=0, traffic_pedestrians=0)
    policy = policy_from_il(il_ckpt, cfg.hidden, False, 0, 0)
    cut = CheckpointEvaluator([MINI], cfg, background=True)
    cut.submit(96, policy, {"frames": 96})
    cut.close()  # the trainer was killed
    (kept,) = cut.pending()
    assert kept.frames == 96 and not cut.finished()
    again = CheckpointEvaluator([MINI], cfg, background=False)
    again.resubmit(kept, policy.init_kwargs)
    ((_, metrics),) = again.finished()
    assert metrics == evaluate_greedy(policy, [MINI], cfg, [cfg.eval_seed])


class _CountingCollector:
    """A stand-in for TorchRL's sync collector: each batch records the weights version the
    workers held when it was asked for (``update_policy_weights_`` hands them the current one)."""

    def __init__(self, policy: dict[str, int], batches: int) -> None:
        self.policy = policy
        self.batches = batches
        self.workers_version = -1

    def update_policy_weights_(self) -> None:
        self.workers_version = self.policy["version"]

    def __iter__(self):  # type: ignore[no-untyped-def]
        for _ in range(self.batches):
            yield self.workers_version  # asked for now: collected with these weights


@pytest.mark.parametrize("pipelined", [True, False])
def test_pipelined_batches_are_collected_exactly_one_update_round_behind(pipelined: bool) -> None:
    """Batch k+1 is collected by the weights after batch k−1's updates when pipelined (the
    workers collect while the trainer updates), after batch k's when not — never by weights
    that depend on how fast the trainer was."""
    from defix_sumo.stage2.rl_loop import Batches

    policy = {"version": 0}
    collector = _CountingCollector(policy, batches=5)
    collector.update_policy_weights_()
    batches = Batches(collector, pipelined=pipelined)
    seen = []
    while (batch := batches.take()) is not None:
        seen.append(batch)
        batches.ask_next()
        policy["version"] += 1  # this batch's updates
        batches.trained()
    batches.close()
    assert seen == ([0, 0, 1, 2, 3] if pipelined else [0, 1, 2, 3, 4])


def test_a_run_with_warm_resets_is_the_same_run_again(il_ckpt: Path, tmp_path: Path) -> None:
    """``warm_pool``: the collectors restore saved warm-ups (``runtime/warm_start.py``), and a
    seed still fixes the run: same history, same best weights."""

    runs = []
    for name in ("warm", "warm_again"):
        (tmp_path / name).mkdir()
        cfg = _config(tmp_path / name, warm_pool=2, traffic_vehicles=12, traffic_pedestrians=4)
        runs.append(_train_and_load(tmp_path / name, cfg, il_ckpt))
    (first, best), (again, best_again) = runs
    assert again == first and len(first) > 1
    for key, value in best.state_dict.items():
        assert torch.equal(best_again.state_dict[key], value), key
