"""Greedy checkpoint evaluations of a DQN run, in worker processes while collection goes on.

Why: a ``train-rl`` run evaluates its greedy policy on ``eval_episodes`` held-out seeds every
``eval_every_frames``; done in the trainer's own process, the collector process sits idle
meanwhile (a sync collector waits for the next request), and the six evaluations of a 30k-frame
run were ~40 % of its wall time on 2 cores. Here each evaluation runs on a snapshot of the
weights in spawned worker processes (libsumo runs one simulation per process; its seeds split
over ``eval_workers`` of them), while the collectors keep collecting. The results come back in
submission order; the trainer keeps the best snapshot as ``best.pt``. Training is unchanged (an
evaluation never touches the buffer or the exploration), so a run's trajectories and its
selected checkpoint are the same as with in-process evaluations.
"""

from __future__ import annotations

import concurrent.futures
import multiprocessing
from collections import deque
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import torch

from defix_sumo.agents.dqn import DQNPolicyNet
from defix_sumo.stage2.greedy_eval import greedy_episodes, summarise_episodes
from defix_sumo.stage2.rl_env import inference_forward

Episodes = dict[str, list[float]]
"""One evaluation's episodes: ``success``, ``return``, ``length`` lists in seed order."""


@dataclass(slots=True)
class PendingEval:
    """One submitted evaluation: the weights it scores and the training row it belongs to."""

    frames: int
    row: dict[str, Any]
    state_dict: dict[str, torch.Tensor]


def _evaluate_snapshot(
    init_kwargs: dict[str, Any],
    state_dict: dict[str, torch.Tensor],
    scenarios: list[str],
    cfg: Any,
    seeds: list[int],
) -> Episodes:
    torch.set_num_threads(cfg.torch_threads)
    with torch.random.fork_rng(devices=[]):  # building the net draws initial weights
        policy = DQNPolicyNet(**init_kwargs)
    policy.load_state_dict(state_dict)
    policy.eval()
    policy.features.use_compiled(_features_forward(policy))
    return greedy_episodes(policy, [Path(s) for s in scenarios], cfg, seeds)


_FORWARDS: dict[str, Any] = {}
"""The frozen IL net's compiled forward by its weights' fingerprint: every snapshot of a run
shares one frozen net, and exporting it costs a few seconds."""


def _features_forward(policy: DQNPolicyNet) -> Any:
    from defix_sumo.agents.checkpoint import weights_fingerprint

    net = policy.features.net
    key = weights_fingerprint(net)
    if key not in _FORWARDS:
        _FORWARDS.clear()  # one run's net at a time
        _FORWARDS[key] = inference_forward(net)
    return _FORWARDS[key]


class CheckpointEvaluator:
    """Queue of greedy evaluations of weight snapshots, run in order.

    Args:
        scenarios: the mini-scenarios evaluated (the training ones, on held-out seeds).
        cfg: the run's ``TrainRLConfig`` (episodes, seeds, env options, ``eval_workers``).
        background: run in spawned worker processes; ``False`` evaluates at submission, in
            this process (the same results, for debugging and one-core hosts).

    In the background each evaluation's seeds are split over ``cfg.eval_workers`` processes
    and its episodes joined in seed order: the same figures as one process gives (an episode
    is fixed by its seed), and the run's last evaluation, which the trainer waits for with
    the collectors done, takes half the time on 2 cores.
    """

    def __init__(self, scenarios: Sequence[Path], cfg: Any, *, background: bool) -> None:
        self.scenarios = [str(s) for s in scenarios]
        self.cfg = cfg
        self.seeds = list(range(cfg.eval_seed, cfg.eval_seed + cfg.eval_episodes))
        self._queue: deque[tuple[PendingEval, list[concurrent.futures.Future[Episodes]]]] = deque()
        self._pool: concurrent.futures.ProcessPoolExecutor | None = None
        self._closed = False
        self._chunks = [self.seeds]
        if background:
            parts = max(1, min(int(cfg.eval_workers), len(self.seeds)))
            self._chunks = [c for c in (self.seeds[i::parts] for i in range(parts)) if c]
            self._pool = concurrent.futures.ProcessPoolExecutor(
                max_workers=len(self._chunks), mp_context=multiprocessing.get_context("spawn")
            )

    def submit(self, frames: int, policy: DQNPolicyNet, row: dict[str, Any]) -> None:
        """Evaluate a snapshot of ``policy`` as it is now; ``row`` gets the ``eval/*`` keys."""
        snapshot = {k: v.detach().clone() for k, v in policy.state_dict().items()}
        self.resubmit(PendingEval(frames, row, snapshot), policy.init_kwargs)

    def resubmit(self, pending: PendingEval, init_kwargs: dict[str, Any]) -> None:
        """Queue an evaluation kept from an interrupted run (``pending()`` of that run)."""
        args = (init_kwargs, pending.state_dict, self.scenarios, self.cfg)
        futures: list[concurrent.futures.Future[Episodes]] = []
        for chunk in self._chunks:
            if self._pool is None:
                future: concurrent.futures.Future[Episodes] = concurrent.futures.Future()
                future.set_result(_evaluate_snapshot(*args, chunk))
            else:
                future = self._pool.submit(_evaluate_snapshot, *args, chunk)
            futures.append(future)
        self._queue.append((pending, futures))

    def finished(self, *, wait: bool = False) -> list[tuple[PendingEval, dict[str, float]]]:
        """The evaluations done so far, oldest first (all of them with ``wait``).

        After :meth:`close` none: the ones left were abandoned with their worker (a terminated
        worker fails its future with ``BrokenProcessPool`` a moment later) and stay in
        :meth:`pending` for the resume to evaluate again.
        """
        if self._closed:
            return []
        out = []
        while self._queue and (wait or all(f.done() for f in self._queue[0][1])):
            pending, futures = self._queue.popleft()
            out.append((pending, summarise_episodes(self._in_seed_order(futures))))
        return out

    def _in_seed_order(self, futures: list[concurrent.futures.Future[Episodes]]) -> Episodes:
        by_seed: dict[int, dict[str, float]] = {}
        for chunk, future in zip(self._chunks, futures, strict=True):
            episodes = future.result()
            for i, seed in enumerate(chunk):
                by_seed[seed] = {k: v[i] for k, v in episodes.items()}
        keys = ("success", "return", "length")
        return {k: [by_seed[seed][k] for seed in self.seeds] for k in keys}

    def pending(self) -> list[PendingEval]:
        """Submitted evaluations without a result yet (kept in ``last.pt`` for a resume)."""
        return [p for p, _ in self._queue]

    def close(self) -> None:
        """Stop the workers; an evaluation still running is abandoned (``pending()`` has it)."""
        if self._pool is None:
            return
        self._closed = True
        # shutdown() would let a running evaluation finish first (minutes); an interrupted run
        # keeps its snapshot in last.pt and evaluates it again on resume, so end it now
        workers = list(getattr(self._pool, "_processes", {}).values())
        self._pool.shutdown(wait=False, cancel_futures=True)
        for proc in workers:
            if proc.is_alive():
                proc.terminate()
        self._pool = None
