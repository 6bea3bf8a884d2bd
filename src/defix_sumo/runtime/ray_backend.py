"""The ``ray`` backend: the same jobs as Ray tasks, on this machine or a Ray cluster.

Each task runs in its own Ray worker process (one libsumo simulation per process). Point it at a
cluster with ``--backend ray --address ray://HEAD:10001`` (or ``auto`` on a cluster node); the
package must be installed on every node, and the bundled networks and routes, the checkpoint and
the output directory must be reachable at the same paths on every node (a shared file system or
the same checkout), see docs/scaling.md.

Without an address a local Ray instance with ``num_cpus`` CPUs is started on first use and kept
for the rest of the process (starting one takes seconds; collection with a sample budget calls
the backend once per chunk); :func:`shutdown_ray` stops it.

Ray is an optional extra: this module imports it only when a run starts, so importing the
package (whose registry in :mod:`~defix_sumo.runtime.workers` names this class) never does.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable, Sequence
from typing import Any, TypeVar

from defix_sumo.runtime.backend import Backend, limit_threads

logger = logging.getLogger(__name__)

J = TypeVar("J")
R = TypeVar("R")

_started: dict[str, Any] = {}
"""How this module initialised Ray: ``{"address": ..., "num_cpus": ...}``; empty when Ray was
not started here (not at all, or by the caller, whose instance is then used as it is)."""


def _import_ray() -> Any:
    try:
        import ray
    except ImportError as exc:
        raise RuntimeError(
            "the Ray backend needs the optional extra: pip install 'defix_sumo[ray]'"
        ) from exc
    return ray


def _ensure_ray(ray: Any, address: str | None, num_cpus: int | None) -> None:
    """Start or join Ray as asked, reusing the instance of an earlier call when it fits."""
    wanted = {"address": address, "num_cpus": num_cpus if address is None else None}
    if ray.is_initialized():
        if not _started or _started == wanted:
            return  # ours and as asked, or the caller's own ray.init(): use it
        ray.shutdown()
        _started.clear()
    kwargs: dict[str, Any] = {"include_dashboard": False, "log_to_driver": False}
    if address is None and not os.environ.get("RAY_ADDRESS"):
        kwargs["num_cpus"] = num_cpus  # a new local instance; a cluster brings its own CPUs
    ray.init(address=address, **kwargs)
    _started.clear()
    _started.update(wanted)


def shutdown_ray() -> None:
    """Stop (or disconnect from) the Ray instance this module started; no-op otherwise."""
    if not _started:
        return
    ray = _import_ray()
    if ray.is_initialized():
        ray.shutdown()
    _started.clear()


class RayBackend(Backend):
    """Runs jobs as Ray tasks of one CPU each, on a local instance or the cluster at ``address``.

    Without an address a local instance gets ``workers`` CPUs, so at most ``workers`` tasks run
    at once; with one, the cluster's CPUs decide and ``workers`` is ignored. All jobs are
    submitted at once and Ray picks the order, so ``cost`` is not used. A task error cancels
    the tasks still pending and reaches the caller as a ``RayTaskError`` that is also an
    instance of the job's exception class.
    """

    name = "ray"

    def run(
        self,
        fn: Callable[[J], R],
        jobs: Sequence[J],
        *,
        on_result: Callable[[int, R], None] | None = None,
        cost: Callable[[J], float] | None = None,
    ) -> list[R]:
        """Run ``fn`` over ``jobs`` as Ray tasks; results in job order.

        ``fn`` must be a module-level function of a module the Ray workers can import (tasks
        import it by name). Ray is imported here, not at module import, so the package and the
        process backend work without the optional extra. See
        :meth:`Backend.run <defix_sumo.runtime.backend.Backend.run>`.

        Raises:
            RuntimeError: Ray is not installed.
        """
        ray = _import_ray()
        if not jobs:
            return []
        num_cpus = max(1, self.workers) if self.address is None else None
        _ensure_ray(ray, self.address, num_cpus)
        remote = ray.remote(num_cpus=1)(_call)
        cwd = os.getcwd()  # relative paths in jobs (--out runs/x) mean the same on every worker
        refs = [remote.remote(fn, job, cwd) for job in jobs]
        index = {ref: i for i, ref in enumerate(refs)}
        results: list[Any] = [None] * len(jobs)
        pending = list(refs)
        try:
            while pending:
                done, pending = ray.wait(pending, num_returns=1)
                for ref in done:
                    i = index[ref]
                    results[i] = ray.get(ref)
                    if on_result is not None:
                        on_result(i, results[i])
        except BaseException:
            for ref in pending:
                try:
                    ray.cancel(ref, force=True)
                except Exception:  # pragma: no cover - already finished or its worker is gone
                    logger.debug("could not cancel a Ray task", exc_info=True)
            raise
        return results

    @classmethod
    def shutdown(cls) -> None:
        """Stop the Ray instance this module started (see :func:`shutdown_ray`)."""
        shutdown_ray()


def _call(fn: Callable[[Any], Any], job: Any, cwd: str | None = None) -> Any:
    """One task: one BLAS/torch thread, the driver's working directory, then the job."""
    limit_threads(1)
    if cwd and os.path.isdir(cwd):
        os.chdir(cwd)
    return fn(job)
