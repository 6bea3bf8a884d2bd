"""Ray backend for :func:`defix_sumo.pipeline.workers.run_jobs`: the same jobs as Ray tasks.

Each task runs in its own Ray worker process (one libsumo simulation per process). Point it at a
cluster with ``--backend ray --address ray://HEAD:10001`` (or ``auto`` on a cluster node); the
bundled networks and routes must be reachable at the same paths on every node (a shared file
system or the same checkout), see docs/scaling.md.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from typing import Any


def run_jobs_ray(
    fn: Callable[[Any], Any],
    jobs: Sequence[Any],
    *,
    address: str | None = None,
    on_result: Callable[[int, Any], None] | None = None,
) -> list[Any]:
    """Run ``fn`` over ``jobs`` as Ray tasks; results in job order."""
    try:
        import ray
    except ImportError as exc:  # pragma: no cover - optional extra
        raise RuntimeError(
            "the Ray backend needs the optional extra: pip install 'defix_sumo[ray]'"
        ) from exc
    started_here = False
    if not ray.is_initialized():
        ray.init(address=address, include_dashboard=False, log_to_driver=False)
        started_here = True
    try:
        remote = ray.remote(num_cpus=1)(_call)
        refs = [remote.remote(fn, job) for job in jobs]
        index = {ref: i for i, ref in enumerate(refs)}
        results: list[Any] = [None] * len(jobs)
        pending = list(refs)
        while pending:
            done, pending = ray.wait(pending, num_returns=1)
            for ref in done:
                i = index[ref]
                results[i] = ray.get(ref)
                if on_result is not None:
                    on_result(i, results[i])
        return results
    finally:
        if started_here and address is None:
            ray.shutdown()


def _call(fn: Callable[[Any], Any], job: Any) -> Any:
    from defix_sumo.pipeline.workers import limit_threads

    limit_threads(1)
    return fn(job)
