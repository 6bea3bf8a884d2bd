"""Run independent route × seed jobs on N processes (or a Ray cluster), in a stable order.

Every stage that drives routes (evaluate, collect, DAgger, RL data collection) submits picklable
jobs through :func:`run_jobs`; results come back in submission order, so ``--workers 4`` writes
the same summary as ``--workers 1``. :func:`run_jobs` picks the implementation of the
:class:`~defix_sumo.runtime.backend.Backend` interface named by ``--backend`` from
:data:`BACKENDS`:

* ``process`` (:mod:`~defix_sumo.runtime.process_backend`): local spawn processes, a pool kept
  for the life of the process, the costliest jobs first;
* ``ray`` (:mod:`~defix_sumo.runtime.ray_backend`): Ray tasks on a local instance or a
  cluster; Ray is imported only when such a run starts.

This module is the only one that knows every backend; the backends know only the interface
module. The thread helpers are re-exported here for the callers that imported them from here.
See docs/scaling.md.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import TypeVar

from defix_sumo.runtime.backend import THREAD_ENV_VARS, Backend, job_threads, limit_threads
from defix_sumo.runtime.process_backend import ProcessBackend, shutdown_workers
from defix_sumo.runtime.ray_backend import RayBackend

__all__ = [
    "BACKENDS",
    "THREAD_ENV_VARS",
    "get_backend",
    "job_threads",
    "limit_threads",
    "run_jobs",
    "shutdown_workers",
]

J = TypeVar("J")
R = TypeVar("R")

BACKENDS: dict[str, type[Backend]] = {cls.name: cls for cls in (ProcessBackend, RayBackend)}
"""Backend classes by ``--backend`` name; the CLI offers exactly these names."""


def get_backend(name: str, *, workers: int = 1, address: str | None = None) -> Backend:
    """The backend registered as ``name``, set up for ``workers`` and ``address``.

    Args:
        name: a key of :data:`BACKENDS`.
        workers: jobs at once (see :func:`run_jobs`).
        address: the Ray cluster address for ``ray``; ignored by ``process``.

    Raises:
        ValueError: ``name`` is not registered.
    """
    try:
        cls = BACKENDS[name]
    except KeyError:
        names = " or ".join(repr(n) for n in BACKENDS)
        raise ValueError(f"backend must be {names}, got {name!r}") from None
    return cls(workers=workers, address=address)


def run_jobs(
    fn: Callable[[J], R],
    jobs: Sequence[J],
    *,
    workers: int = 1,
    backend: str = "process",
    address: str | None = None,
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
        address: Ray cluster address (``None`` starts or joins a local instance); the process
            backend ignores it.
        on_result: called as each job finishes (progress bars, incremental writes), in the order
            jobs finish; ``on_result(i, result)`` gets the job's index.
        cost: an estimate of each job's run time (any unit); with several processes the
            costliest jobs start first, so a long job does not start last and leave the other
            workers idle while it runs (longest-processing-time-first). Results stay in job
            order. The Ray backend submits every job at once and does not use it.

    A job that raises stops the run: jobs not yet started are cancelled and the exception is
    raised here (Ctrl-C also stops the running ones).

    Raises:
        ValueError: ``backend`` is not one of :data:`BACKENDS`.
        RuntimeError: ``backend="ray"`` without Ray installed.
    """
    runner = get_backend(backend, workers=workers, address=address)
    return runner.run(fn, jobs, on_result=on_result, cost=cost)
