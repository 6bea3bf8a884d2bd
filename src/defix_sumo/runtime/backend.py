"""The interface every job backend implements, and the one-thread-per-job rule they share.

Every stage that drives routes (evaluate, collect, DAgger, RL data collection) cuts its work into
picklable route × seed jobs and runs them through a :class:`Backend`. The stages only rely on
what this module promises, so a backend can be swapped (``--backend process|ray``) without the
outputs changing: results in job order, a callback per finished job, the first error raised in
the caller, and every job computing with one torch / BLAS thread.

This module imports nothing of the package, so the implementations
(:mod:`~defix_sumo.runtime.process_backend`, :mod:`~defix_sumo.runtime.ray_backend`) depend on
it alone and :mod:`~defix_sumo.runtime.workers`, which holds the registry, depends on them: no
import cycle. See docs/scaling.md.
"""

from __future__ import annotations

import os
import sys
from abc import ABC, abstractmethod
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import ClassVar, TypeVar

J = TypeVar("J")
R = TypeVar("R")

THREAD_ENV_VARS = ("OMP_NUM_THREADS", "MKL_NUM_THREADS", "OPENBLAS_NUM_THREADS")
"""Environment variables that size the BLAS / OpenMP thread pools torch and numpy start."""


class Backend(ABC):
    """Runs picklable jobs through a module-level function and returns the results in job order.

    The contract the stages rely on (and that every implementation keeps):

    * ``run`` returns one result per job, in the order of ``jobs``, whatever order they finish
      in, so ``--workers 4`` or a cluster writes the same summary as ``--workers 1``;
    * ``on_result`` is called as each job finishes (progress bars, incremental writes such as
      evaluate's per-route files, which make an interrupted run resumable);
    * a job that raises stops the run: jobs not yet started are cancelled and the job's
      exception (or an instance of its class) is raised by ``run``;
    * each job runs with one torch / BLAS thread (:func:`limit_threads`, :func:`job_threads`),
      because torch's float results depend on the thread count.

    Instances are cheap, one per :func:`~defix_sumo.runtime.workers.run_jobs` call; what is
    costly to start (a process pool, a Ray instance) is kept by the implementation's module
    between calls and stopped by :meth:`shutdown`.

    Args:
        workers: how many jobs may run at once (``1``: the implementation may run them in the
            calling process).
        address: where to run them, for backends that reach other machines (``None``: here);
            backends that run only locally ignore it.
    """

    name: ClassVar[str]
    """The registry key and ``--backend`` value of the implementation."""

    def __init__(self, workers: int = 1, address: str | None = None) -> None:
        self.workers = workers
        self.address = address

    @abstractmethod
    def run(
        self,
        fn: Callable[[J], R],
        jobs: Sequence[J],
        *,
        on_result: Callable[[int, R], None] | None = None,
        cost: Callable[[J], float] | None = None,
    ) -> list[R]:
        """Apply ``fn`` to every job; return the results in job order.

        Args:
            fn: a module-level (picklable by reference) function.
            jobs: picklable job descriptions.
            on_result: called as each job finishes, in the order jobs finish, as
                ``on_result(i, result)`` with the job's index in ``jobs``.
            cost: an estimate of each job's run time; a backend that decides which job starts
                next may start the costliest first (a long job started last leaves the other
                workers idle while it runs). Never changes the order of the results.

        Returns:
            ``[fn(job) for job in jobs]``, computed wherever the backend runs them.
        """

    @classmethod
    @abstractmethod
    def shutdown(cls) -> None:
        """Stop what the implementation keeps between runs (a pool, a Ray instance).

        A no-op when nothing was started; the next :meth:`run` starts it again where needed.
        """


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
