"""``--workers N`` gives the same results as ``--workers 1``: run_jobs order, evaluate, collect.

Real SUMO on 2-3 short routes with ``max_steps`` capped and light traffic, so the module runs in
well under a minute on two cores.
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np
import pytest

from defix_sumo.runtime.workers import run_jobs, shutdown_workers

EPISODE_YAML = "max_steps: 300\ntraffic:\n  vehicles: 10\n  pedestrians: 5\n"


# --- helpers run inside spawn workers (module level: picklable by reference) -----------------


def slow_echo(job: tuple[int, float]) -> dict:
    i, delay = job
    time.sleep(delay)
    return {"i": i, "pid": os.getpid()}


def started_at(job: tuple[int, float]) -> dict:
    i, delay = job
    start = time.monotonic()
    time.sleep(delay)
    return {"i": i, "start": start}


def thread_settings(_job: int) -> dict:
    import torch

    return {
        "omp": os.environ.get("OMP_NUM_THREADS"),
        "torch_threads": torch.get_num_threads(),
        "pid": os.getpid(),
    }


def fail_on_two(job: int) -> int:
    if job == 2:
        raise ValueError("job 2 is bad")
    return job


# --- run_jobs -------------------------------------------------------------------------------


def test_results_come_back_in_job_order_and_on_result_sees_every_job() -> None:
    # later jobs finish first: the result list must still be in submission order
    jobs = [(0, 0.6), (1, 0.3), (2, 0.0), (3, 0.0)]
    seen: list[int] = []
    out = run_jobs(slow_echo, jobs, workers=2, on_result=lambda i, r: seen.append(i))
    assert [r["i"] for r in out] == [0, 1, 2, 3]
    assert sorted(seen) == [0, 1, 2, 3]
    assert len({r["pid"] for r in out} - {os.getpid()}) == 2  # ran in two worker processes
    # the pool is reused by the next call with the same worker count
    again = run_jobs(slow_echo, [(0, 0.0), (1, 0.0)], workers=2)
    assert {r["pid"] for r in again} <= {r["pid"] for r in out}


def test_workers_run_with_one_torch_thread() -> None:
    out = run_jobs(thread_settings, [0, 1], workers=2)
    for r in out:
        assert r["pid"] != os.getpid()
        assert r["omp"] == "1"
        assert r["torch_threads"] == 1


def test_in_process_jobs_also_run_with_one_torch_thread_and_settings_are_restored() -> None:
    # --workers 1 must compute like a worker (torch results depend on the thread count)
    import torch

    before = torch.get_num_threads()
    torch.set_num_threads(2)
    omp = os.environ.get("OMP_NUM_THREADS")
    try:
        (r,) = run_jobs(thread_settings, [0], workers=1)
        assert r["pid"] == os.getpid() and r["omp"] == "1" and r["torch_threads"] == 1
        assert torch.get_num_threads() == 2
        assert os.environ.get("OMP_NUM_THREADS") == omp
    finally:
        torch.set_num_threads(before)


def test_a_failing_job_raises_in_the_caller() -> None:
    with pytest.raises(ValueError, match="job 2 is bad"):
        run_jobs(fail_on_two, [0, 1, 2, 3, 4, 5], workers=2)
    # the pool survives an ordinary job error
    assert run_jobs(fail_on_two, [0, 1], workers=2) == [0, 1]


def test_single_worker_runs_in_process_and_bad_backend_is_rejected() -> None:
    assert [r["pid"] for r in run_jobs(slow_echo, [(0, 0.0), (1, 0.0)])] == [os.getpid()] * 2
    assert run_jobs(slow_echo, [], workers=2) == []
    with pytest.raises(ValueError, match="backend"):
        run_jobs(slow_echo, [(0, 0.0)], backend="dask")


def test_shutdown_workers_restarts_the_pool() -> None:
    first = {r["pid"] for r in run_jobs(slow_echo, [(0, 0.0), (1, 0.0)], workers=2)}
    shutdown_workers()
    second = {r["pid"] for r in run_jobs(slow_echo, [(0, 0.0), (1, 0.0)], workers=2)}
    assert not first & second


# --- evaluate -------------------------------------------------------------------------------


def _evaluate(out: Path, config: Path, workers: int, *extra: str) -> dict:
    from defix_sumo.cli import main

    rc = main(
        [
            "evaluate",
            "--routes",
            "short",
            "--limit",
            "3",
            "--config",
            str(config),
            "--out",
            str(out),
            "--workers",
            str(workers),
            *extra,
        ]
    )
    assert rc == 0
    return json.loads((out / "summary.json").read_text())


def without_wall(summary: dict) -> dict:
    """The summary with the one field that may differ between runs (wall time) removed."""
    doc = json.loads(json.dumps(summary))
    for entry in doc["routes"]:
        entry.pop("wall_s")
    return doc


@pytest.fixture(scope="module")
def episode_yaml(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("cfg") / "episode.yaml"
    path.write_text(EPISODE_YAML)
    return path


def test_evaluate_two_workers_equals_one(tmp_path: Path, episode_yaml: Path) -> None:
    one = _evaluate(tmp_path / "w1", episode_yaml, 1)
    two = _evaluate(tmp_path / "w2", episode_yaml, 2)
    assert [e["route_id"] for e in one["routes"]] == ["short_00", "short_01", "short_02"]
    assert all(e["steps"] == 300 for e in one["routes"])  # the config was applied
    assert without_wall(two) == without_wall(one)
    for entry in one["routes"]:
        name = f"{entry['route_id']}_s{entry['seed']}"
        a = json.loads((tmp_path / "w1" / "routes" / f"{name}.json").read_text())
        b = json.loads((tmp_path / "w2" / "routes" / f"{name}.json").read_text())
        a.pop("wall_s"), b.pop("wall_s")
        assert a == b
        # the MCAP logs hold the same messages; only the result's wall time may differ
        assert log_messages(tmp_path / "w2" / entry["log"]) == log_messages(
            tmp_path / "w1" / entry["log"]
        )


def log_messages(path: Path) -> list[tuple[str, float, str]]:
    from defix_sumo.record import iter_messages

    out = []
    for msg in iter_messages(path):
        data = dict(msg.data) if isinstance(msg.data, dict) else msg.data
        if msg.topic == "/result":
            data.pop("wall_s", None)
        out.append((msg.topic, msg.time_s, repr(data)))
    assert out, path
    return out


# --- collect --------------------------------------------------------------------------------


def _collect(root: Path, workers: int, max_samples: int | None) -> dict:
    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.resources import resolve_network, resolve_routes
    from defix_sumo.runtime.episode import EpisodeConfig
    from defix_sumo.sim.traffic import TrafficConfig
    from defix_sumo.stage1.collect import COLLECT_DEGRADATION, CollectRequest, collect

    _name, files = resolve_routes("short")
    req = CollectRequest(
        agent=AgentSpec("autopilot"),
        net_file=resolve_network(None),
        route_files=files[:2],
        data_root=root,
        workers=workers,
        episode=EpisodeConfig(
            max_steps=200,
            traffic=TrafficConfig(vehicles=10, pedestrians=5),
            degradation=COLLECT_DEGRADATION,
        ),
        max_samples=max_samples,
    )
    return collect(req)


def dataset_arrays(root: Path) -> dict[str, np.ndarray]:
    from defix_sumo.data.dataset_store import DatasetStore

    store = DatasetStore(root)
    return {f.name: store.read("d0", f.name) for f in store.fields}


@pytest.mark.parametrize("budget", [None, 25], ids=["all-samples", "budget-25"])
def test_collect_two_workers_equals_one(tmp_path: Path, budget: int | None) -> None:
    from defix_sumo.data.dataset_store import DatasetStore

    one = _collect(tmp_path / "w1", 1, budget)
    two = _collect(tmp_path / "w2", 2, budget)
    assert one["part_count"] == two["part_count"] > 0
    if budget is not None:
        assert one["part_count"] == budget
    a, b = dataset_arrays(tmp_path / "w1"), dataset_arrays(tmp_path / "w2")
    assert sorted(a) == sorted(b)
    assert set(np.unique(a["route_idx"]).tolist()) == {0, 1}  # both routes contributed
    for name in a:
        assert a[name].dtype == b[name].dtype and a[name].shape == b[name].shape, name
        assert a[name].tobytes() == b[name].tobytes(), f"field {name} differs"
    pa, pb = DatasetStore(tmp_path / "w1").part("d0"), DatasetStore(tmp_path / "w2").part("d0")
    assert pa.completed_keys == pb.completed_keys
    assert [without_wall({"routes": one["results"]})] == [without_wall({"routes": two["results"]})]


def test_costliest_jobs_start_first_and_results_keep_job_order() -> None:
    jobs = [(0, 0.2), (1, 0.2), (2, 0.2), (3, 0.8)]
    out = run_jobs(started_at, jobs, workers=2, cost=lambda job: job[1])
    assert [r["i"] for r in out] == [0, 1, 2, 3]
    first_two = sorted(out, key=lambda r: r["start"])[:2]
    # the long job is among the first two started (FIFO would start it last, at ~0.2 s)
    assert 3 in {r["i"] for r in first_two}
