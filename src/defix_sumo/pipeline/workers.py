"""Run independent route × seed jobs on N processes (or a Ray cluster), in a stable order.

libsumo runs one simulation per process, so parallelism is processes. Every stage that drives
routes (evaluate, collect, DAgger, RL data collection) submits picklable jobs here; results come
back in submission order, so ``--workers 4`` writes the same summary as ``--workers 1``.

The worker pool is kept for the life of the calling process and reused by later calls with the
same ``workers`` (collection with a sample budget calls :func:`run_jobs` once per chunk, DAgger
once per round): a fresh ``spawn`` worker costs a Python start, the package imports and parsing
the town (~2-3 s), and a reused one keeps its parsed network and rasterizer. Idle workers hold
their memory until :func:`shutdown_workers` or the end of the process. See docs/scaling.md.
"""

from __future__ import annotations

import atexit
import logging
import multiprocessing as mp
import os
import sys
from collections.abc import Callable, Iterator, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from contextlib import contextmanager
from typing import Any, TypeVar

logger = logging.getLogger(__name__)

J = TypeVar("J")
R = TypeVar("R")

THREAD_ENV_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")
"""Environment variables that size the BLAS / OpenMP thread pools torch and numpy start."""

_pool: ProcessPoolExecutor | None = None
_pool_workers = 0


def limit_threads(threads: int = 1) -> None:
    """Keep each worker to ``threads`` BLAS/torch threads so N workers don't oversubscribe.

    Sets the thread environment variables (read by torch and numpy when they are first imported,
    so an autopilot worker never pays for importing torch), and, where torch is already imported,
    its intra-op and inter-op pool sizes.
    """
    for var in THREAD_ENV_VARS:
        os.environ[var] = str(threads)
    torch = sys.modules.get("torch")
    if torch is None:
        return
    try:
        torch.set_num_threads(threads)
    except RuntimeError:  # pragma: no cover - torch refuses after some parallel work
        pass
    try:
        torch.set_num_interop_threads(threads)
    except RuntimeError:  # only allowed once, before any inter-op work
        pass


@contextmanager
def job_threads(threads: int = 1) -> Iterator[None]:
    """Run the body with ``threads`` torch/BLAS threads, then restore this process's settings.

    ``--workers 1`` runs its jobs in the calling process under this, so a job computes with the
    same thread count wherever it runs: torch's float results depend on the intra-op thread count
    (an IL brake logit differs in the last bit between 1 and 2 threads), and a second thread per
    simulation only contends with the other processes on a busy machine.
    """
    saved_env = {var: os.environ.get(var) for var in THREAD_ENV_VARS}
    torch = sys.modules.get("torch")
    saved_torch = torch.get_num_threads() if torch is not None else None
    for var in THREAD_ENV_VARS:
        os.environ[var] = str(threads)
    if torch is not None:
        torch.set_num_threads(threads)
    try:
        yield
    finally:
        for var, value in saved_env.items():
            if value is None:
                os.environ.pop(var, None)
            else:
                os.environ[var] = value
        torch = sys.modules.get("torch")
        if torch is not None:
            if saved_torch is None:  # imported by a job: give it the size it would have had
                omp = saved_env["OMP_NUM_THREADS"]
                saved_torch = int(omp) if omp and omp.isdigit() else _cpu_count()
            torch.set_num_threads(max(1, saved_torch))


def _cpu_count() -> int:
    if hasattr(os, "sched_getaffinity"):
        return len(os.sched_getaffinity(0))
    return os.cpu_count() or 1  # pragma: no cover - non-Linux


def _init_worker(threads: int) -> None:
    limit_threads(threads)
    logging.basicConfig(level=logging.WARNING)


def _get_pool(workers: int) -> ProcessPoolExecutor:
    """Return the process-wide pool of ``workers`` spawn processes (started lazily, reused)."""
    global _pool, _pool_workers
    if _pool is not None and _pool_workers == workers and not getattr(_pool, "_broken", False):
        return _pool
    shutdown_workers()
    _pool = ProcessPoolExecutor(
        max_workers=workers,
        mp_context=mp.get_context("spawn"),
        initializer=_init_worker,
        initargs=(1,),
    )
    _pool_workers = workers
    return _pool


def shutdown_workers(kill: bool = False) -> None:
    """Stop the worker pool (it restarts on the next parallel :func:`run_jobs`).

    Args:
        kill: terminate the workers instead of letting their running jobs finish.
    """
    global _pool, _pool_workers
    pool, _pool, _pool_workers = _pool, None, 0
    if pool is None:
        return
    if kill:
        for proc in list((getattr(pool, "_processes", None) or {}).values()):
            proc.terminate()
    pool.shutdown(wait=not kill, cancel_futures=True)


atexit.register(shutdown_workers)


def run_jobs(
    fn: Callable[[J], R],
    jobs: Sequence[J],
    *,
    workers: int = 1,
    backend: str = "process",
    ray_address: str | None = None,
    on_result: Callable[[int, R], None] | None = None,
    cost: Callable[[J], float] | None = None,
) -> list[R]:
    """Apply ``fn`` to every job; return results in job order.

    Args:
        fn: a module-level (picklable) function.
        jobs: picklable job descriptions.
        workers: processes (``1`` runs in this process, no pool, under :func:`job_threads`);
            with ``backend="ray"`` and no address, the CPUs of the local Ray instance (on a
            cluster the cluster decides).
        backend: ``"process"`` (local processes) or ``"ray"`` (Ray tasks, see docs/scaling.md).
        ray_address: Ray cluster address (``None`` starts or joins a local instance).
        on_result: called as each job finishes (progress bars, incremental writes), in the order
            jobs finish; ``on_result(i, result)`` gets the job's index.
        cost: an estimate of each job's run time (any unit); with several workers the costliest
            jobs start first, so a long job does not start last and leave the other workers
            idle while it runs (longest-processing-time-first). Results stay in job order.

    A job that raises stops the run: jobs not yet started are cancelled and the exception is
    raised here (Ctrl-C also stops the running ones).
    """
    if backend == "ray":
        from defix_sumo.pipeline.ray_backend import run_jobs_ray

        return run_jobs_ray(
            fn,
            jobs,
            address=ray_address,
            on_result=on_result,
            num_cpus=max(1, workers) if ray_address is None else None,
        )
    if backend != "process":
        raise ValueError(f"backend must be 'process' or 'ray', got {backend!r}")
    results: list[Any] = [None] * len(jobs)
    if workers <= 1 or len(jobs) <= 1:
        with job_threads(1):
            for i, job in enumerate(jobs):
                results[i] = fn(job)
                if on_result is not None:
                    on_result(i, results[i])
        return results
    pool = _get_pool(workers)
    order = list(range(len(jobs)))
    if cost is not None:
        costs = [float(cost(job)) for job in jobs]
        order.sort(key=lambda i: -costs[i])  # stable: equal costs keep job order
    futures: dict[Future[R], int] = {pool.submit(fn, jobs[i]): i for i in order}
    pending = set(futures)
    try:
        while pending:
            done, pending = wait(pending, return_when=FIRST_COMPLETED)
            for fut in sorted(done, key=futures.__getitem__):
                i = futures[fut]
                results[i] = fut.result()
                if on_result is not None:
                    on_result(i, results[i])
    except BaseException as exc:
        for fut in pending:
            fut.cancel()
        if isinstance(exc, (KeyboardInterrupt, BrokenProcessPool)):
            shutdown_workers(kill=True)
        raise
    return results
