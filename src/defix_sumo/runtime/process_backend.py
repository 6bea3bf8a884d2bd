"""The ``process`` backend: jobs on N local ``spawn`` processes, the costliest started first.

libsumo runs one simulation per process, so parallelism is processes. ``workers=1`` (or a single
job) runs in the calling process, under :func:`~defix_sumo.runtime.backend.job_threads`, so a
job computes with one thread wherever it runs.

The worker pool is kept for the life of the calling process and reused by later runs with the
same ``workers`` (collection with a sample budget runs once per chunk, DAgger once per round): a
fresh ``spawn`` worker costs a Python start, the package imports and parsing the town (~2-3 s),
and a reused one keeps its parsed network and rasterizer. Idle workers hold their memory until
:func:`shutdown_workers` or the end of the process. See docs/scaling.md.
"""

from __future__ import annotations

import atexit
import logging
import multiprocessing as mp
from collections.abc import Callable, Sequence
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from typing import Any, TypeVar

from defix_sumo.runtime.backend import Backend, job_threads, limit_threads

logger = logging.getLogger(__name__)

J = TypeVar("J")
R = TypeVar("R")

_pool: ProcessPoolExecutor | None = None
_pool_workers = 0


class ProcessBackend(Backend):
    """Runs jobs on a process-wide pool of ``workers`` spawn processes (``address`` is ignored).

    Jobs are submitted costliest first when ``cost`` is given (longest-processing-time-first),
    so a long route does not start last and keep the run going after the other workers are
    done; results still come back in job order. A job error cancels the jobs not yet started
    and keeps the pool; Ctrl-C or a dead worker (``BrokenProcessPool``) also terminates the
    running workers, and the next run starts a fresh pool.
    """

    name = "process"

    def run(
        self,
        fn: Callable[[J], R],
        jobs: Sequence[J],
        *,
        on_result: Callable[[int, R], None] | None = None,
        cost: Callable[[J], float] | None = None,
    ) -> list[R]:
        """Apply ``fn`` to every job on the pool (or in this process); results in job order.

        See :meth:`Backend.run <defix_sumo.runtime.backend.Backend.run>`.
        """
        results: list[Any] = [None] * len(jobs)
        if self.workers <= 1 or len(jobs) <= 1:
            with job_threads(1):
                for i, job in enumerate(jobs):
                    results[i] = fn(job)
                    if on_result is not None:
                        on_result(i, results[i])
            return results
        pool = _get_pool(self.workers)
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

    @classmethod
    def shutdown(cls) -> None:
        """Stop the worker pool, letting running jobs finish (see :func:`shutdown_workers`)."""
        shutdown_workers()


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
    """Stop the worker pool (it restarts on the next parallel run).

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
