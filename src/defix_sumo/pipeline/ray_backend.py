"""Ray backend for :func:`defix_sumo.pipeline.workers.run_jobs`: the same jobs as Ray tasks.

Each task runs in its own Ray worker process (one libsumo simulation per process). Point it at a
cluster with ``--backend ray --address ray://HEAD:10001`` (or ``auto`` on a cluster node); the
package must be installed on every node, and the bundled networks and routes, the checkpoint and
the output directory must be reachable at the same paths on every node (a shared file system or
the same checkout), see docs/scaling.md.

Without an address a local Ray instance with ``num_cpus`` CPUs is started on first use and kept
for the rest of the process (starting one takes seconds; collection with a sample budget calls
the backend once per chunk); :func:`shutdown_ray` stops it.
"""

from __future__ import annotations

import logging
import os
from collections.abc import Callable, Sequence
from typing import Any

logger = logging.getLogger(__name__)

_started: dict[str, Any] = {}
"""How this module initialised Ray: ``{"address": ..., "num_cpus": ...}``; empty when Ray was
not started here (not at all, or by the caller, whose instance is then used as it is)."""


def _import_ray() -> Any:
    try:
        import ray
    except ImportError as exc:  # pragma: no cover - optional extra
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


def run_jobs_ray(
    fn: Callable[[Any], Any],
    jobs: Sequence[Any],
    *,
    address: str | None = None,
    on_result: Callable[[int, Any], None] | None = None,
    num_cpus: int | None = None,
) -> list[Any]:
    """Run ``fn`` over ``jobs`` as Ray tasks; results in job order.

    Args:
        fn: a module-level function of an importable module (tasks import it by name).
        jobs: picklable job descriptions.
        address: Ray address (``None``: ``$RAY_ADDRESS`` or a new local instance).
        on_result: called as each task finishes, with the job's index.
        num_cpus: CPUs of a new local instance (``None``: all of this machine's); ignored when
            joining a running cluster.
    """
    ray = _import_ray()
    if not jobs:
        return []
    _ensure_ray(ray, address, num_cpus)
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


def _call(fn: Callable[[Any], Any], job: Any, cwd: str | None = None) -> Any:
    from defix_sumo.pipeline.workers import limit_threads

    limit_threads(1)
    if cwd and os.path.isdir(cwd):
        os.chdir(cwd)
    return fn(job)
