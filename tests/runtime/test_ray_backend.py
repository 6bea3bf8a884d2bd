"""``--backend ray`` runs the same route × seed jobs as Ray tasks and writes the same summary.

Needs the optional extra (``pip install -e '.[test,ray]'``, which CI installs); skipped where Ray
is not installed. Uses a local Ray instance with two CPUs.
"""

from __future__ import annotations

import importlib.util
import json
import os
import sys
from collections.abc import Iterator
from pathlib import Path

import pytest

pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("ray") is None, reason="Ray not installed (pip install '.[ray]')"
)

EPISODE_YAML = "max_steps: 300\ntraffic:\n  vehicles: 10\n  pedestrians: 5\n"


def square_in_cwd(job: int) -> dict:
    return {"value": job * job, "cwd": os.getcwd(), "omp": os.environ.get("OMP_NUM_THREADS")}


def explode(job: int) -> int:
    if job == 1:
        raise KeyError("no such route")
    return job


@pytest.fixture(scope="module", autouse=True)
def local_ray() -> Iterator[None]:
    import ray.cloudpickle

    from defix_sumo.runtime.ray_backend import shutdown_ray

    # the helpers above live in a test module Ray workers cannot import: ship them by value
    ray.cloudpickle.register_pickle_by_value(sys.modules[__name__])
    yield
    ray.cloudpickle.unregister_pickle_by_value(sys.modules[__name__])
    shutdown_ray()


def test_ray_results_in_job_order_with_the_callers_cwd(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    from defix_sumo.runtime.workers import run_jobs

    monkeypatch.chdir(tmp_path)
    seen: list[int] = []
    out = run_jobs(
        square_in_cwd,
        list(range(5)),
        workers=2,
        backend="ray",
        on_result=lambda i, r: seen.append(i),
    )
    assert [r["value"] for r in out] == [0, 1, 4, 9, 16]
    assert sorted(seen) == list(range(5))
    assert {r["cwd"] for r in out} == {str(tmp_path)}  # relative --out paths resolve alike
    assert {r["omp"] for r in out} == {"1"}
    import ray

    assert ray.cluster_resources().get("CPU") == 2  # the local instance got --workers CPUs


def test_ray_task_error_reaches_the_caller() -> None:
    from defix_sumo.runtime.workers import run_jobs

    with pytest.raises(KeyError, match="no such route"):
        run_jobs(explode, [0, 1, 2], workers=2, backend="ray")


def _evaluate(out: Path, config: Path, *extra: str) -> dict:
    from defix_sumo.cli import main

    args = ["evaluate", "--routes", "short", "--limit", "2", "--config", str(config)]
    assert main([*args, "--out", str(out), "--workers", "2", *extra]) == 0
    return json.loads((out / "summary.json").read_text())


def without_wall(summary: dict) -> dict:
    doc = json.loads(json.dumps(summary))
    for entry in doc["routes"]:
        entry.pop("wall_s")
    return doc


def test_ray_backend_gives_the_process_backend_summary(tmp_path: Path) -> None:
    config = tmp_path / "episode.yaml"
    config.write_text(EPISODE_YAML)
    proc = _evaluate(tmp_path / "process", config)
    ray_ = _evaluate(tmp_path / "ray", config, "--backend", "ray")
    assert len(ray_["routes"]) == 2
    assert without_wall(ray_) == without_wall(proc)
    for entry in ray_["routes"]:
        # the Ray workers wrote the per-route results and logs into the same output directory
        assert (tmp_path / "ray" / "routes" / f"{entry['route_id']}_s0.json").is_file()
        assert (tmp_path / "ray" / entry["log"]).stat().st_size > 0


def test_the_loop_drives_routes_and_classifier_data_on_ray(tmp_path: Path) -> None:
    """``loop --backend ray``: its evaluations and classifier drives run as Ray tasks and give
    what the process backend gives."""
    import numpy as np

    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.cli.loop import cmd_loop
    from defix_sumo.resources import project_root, resolve_network
    from defix_sumo.runtime.episode import EpisodeConfig
    from defix_sumo.stage2.classifier_data import collect_classifier_data
    from defix_sumo.stage2.loop import LoopConfig
    from defix_sumo.stage2.loop import _evaluate as loop_evaluate

    mini = project_root() / "routes" / "mini"
    summaries = {}
    for backend in ("process", "ray"):
        cfg = LoopConfig(workers=2, backend=backend, episode=EpisodeConfig(camera_every_n=0))
        summaries[backend] = loop_evaluate(
            cfg, AgentSpec("autopilot"), str(mini), [0], 2, tmp_path / backend, record=False
        )
    assert without_wall(summaries["ray"]) == without_wall(summaries["process"])
    stuck = [mini / "stuck_arterial.rou.xml"]
    drives = {}
    for backend in ("process", "ray"):
        (npz,) = collect_classifier_data(
            stuck,
            [0],
            AgentSpec("autopilot"),
            tmp_path / f"data_{backend}",
            net_file=resolve_network(None),
            workers=2,
            backend=backend,
        )
        with np.load(npz) as z:
            drives[backend] = (z["speed"].copy(), z["hazard_role"].copy())
    assert np.array_equal(drives["ray"][0], drives["process"][0])
    assert drives["ray"][1].tolist() == drives["process"][1].tolist()
    with pytest.raises(SystemExit):  # argparse refuses a backend it does not know
        cmd_loop(["--config", "tiny.yaml", "--run", str(tmp_path / "r"), "--backend", "nope"])
