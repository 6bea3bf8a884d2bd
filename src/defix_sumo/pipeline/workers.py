"""Run independent route × seed jobs on N processes (or a Ray cluster), in a stable order.

libsumo runs one simulation per process, so parallelism is processes. Every stage that drives
routes (evaluate, collect, DAgger, RL data collection) submits picklable jobs here; results come
back in submission order, so ``--workers 4`` writes the same summary as ``--workers 1``.
"""

from __future__ import annotations

import logging
import multiprocessing as mp
import os
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from typing import Any, TypeVar

logger = logging.getLogger(__name__)

J = TypeVar("J")
R = TypeVar("R")


def limit_threads(threads: int = 1) -> None:
    """Keep each worker to ``threads`` BLAS/torch threads so N workers don't oversubscribe."""
    for var in ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS"):
        os.environ[var] = str(threads)
    try:
        import torch

        torch.set_num_threads(threads)
        torch.set_num_interop_threads(threads)
    except (ImportError, RuntimeError):
        pass


def _init_worker(threads: int) -> None:
    limit_threads(threads)
    logging.basicConfig(level=logging.WARNING)


def run_jobs(
    fn: Callable[[J], R],
    jobs: Sequence[J],
    *,
    workers: int = 1,
    backend: str = "process",
    ray_address: str | None = None,
    on_result: Callable[[int, R], None] | None = None,
) -> list[R]:
    """Apply ``fn`` to every job; return results in job order.

    Args:
        fn: a module-level (picklable) function.
        jobs: picklable job descriptions.
        workers: processes (``1`` runs in this process, no pool).
        backend: ``"process"`` (local processes) or ``"ray"`` (Ray tasks, see docs/scaling.md).
        ray_address: Ray cluster address (``None`` starts or joins a local instance).
        on_result: called as each job finishes (progress bars, incremental writes).
    """
    if backend == "ray":
        from defix_sumo.pipeline.ray_backend import run_jobs_ray

        return run_jobs_ray(fn, jobs, address=ray_address, on_result=on_result)
    if backend != "process":
        raise ValueError(f"backend must be 'process' or 'ray', got {backend!r}")
    results: list[Any] = [None] * len(jobs)
    if workers <= 1 or len(jobs) <= 1:
        for i, job in enumerate(jobs):
            results[i] = fn(job)
            if on_result is not None:
                on_result(i, results[i])
        return results
    ctx = mp.get_context("spawn")
    with ProcessPoolExecutor(
        max_workers=min(workers, len(jobs)), mp_context=ctx, initializer=_init_worker, initargs=(1,)
    ) as pool:
        for i, result in _as_completed_indexed(pool, fn, jobs):
            results[i] = result
            if on_result is not None:
                on_result(i, result)
    return results


def _as_completed_indexed(
    pool: ProcessPoolExecutor, fn: Callable[[J], R], jobs: Sequence[J]
) -> Iterator[tuple[int, R]]:
    futures: dict[Future[R], int] = {pool.submit(fn, job): i for i, job in enumerate(jobs)}
    pending = set(futures)
    while pending:
        done, pending = wait(pending, return_when=FIRST_COMPLETED)
        for fut in sorted(done, key=lambda f: futures[f]):
            yield futures[fut], fut.result()
