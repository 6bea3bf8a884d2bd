"""The backend interface: the registry, the module layering, and Ray staying optional.

Runs without Ray installed; the Ray backend's behaviour is in test_ray_backend.py.
"""

from __future__ import annotations

import argparse
import subprocess
import sys

import pytest

from defix_sumo.runtime.backend import Backend
from defix_sumo.runtime.process_backend import ProcessBackend
from defix_sumo.runtime.ray_backend import RayBackend
from defix_sumo.runtime.workers import BACKENDS, get_backend, run_jobs


def double(job: int) -> int:
    return 2 * job


def run_python(code: str) -> None:
    proc = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr


def test_registry_names_both_backends_and_the_cli_offers_exactly_those() -> None:
    from defix_sumo.cli.common import _add_run_args

    assert BACKENDS == {"process": ProcessBackend, "ray": RayBackend}
    assert all(issubclass(cls, Backend) and cls.name == name for name, cls in BACKENDS.items())
    parser = argparse.ArgumentParser()
    _add_run_args(parser)
    (action,) = [a for a in parser._actions if a.dest == "backend"]
    assert tuple(action.choices or ()) == tuple(BACKENDS)
    assert action.default == "process"


def test_get_backend_sets_up_the_named_class_and_rejects_unknown_names() -> None:
    backend = get_backend("ray", workers=3, address="auto")
    assert isinstance(backend, RayBackend) and (backend.workers, backend.address) == (3, "auto")
    assert isinstance(get_backend("process"), ProcessBackend)
    with pytest.raises(ValueError, match="backend must be 'process' or 'ray', got 'dask'"):
        get_backend("dask")


def test_a_backend_instance_runs_jobs_in_order_with_a_callback() -> None:
    seen: list[tuple[int, int]] = []
    out = ProcessBackend(workers=1).run(
        double, [3, 1, 2], on_result=lambda i, r: seen.append((i, r))
    )
    assert out == [6, 2, 4]
    assert seen == [(0, 6), (1, 2), (2, 4)]


def test_each_backend_module_depends_only_on_the_interface_module() -> None:
    # a fresh interpreter per implementation: nothing else of the package may come with it
    for module in ("process_backend", "ray_backend"):
        run_python(
            "import sys\n"
            f"import defix_sumo.runtime.{module}\n"
            "loaded = sorted(m for m in sys.modules if m.startswith('defix_sumo.'))\n"
            f"assert loaded == ['defix_sumo.runtime', 'defix_sumo.runtime.backend', "
            f"'defix_sumo.runtime.{module}'], loaded\n"
            "assert 'ray' not in sys.modules\n"
        )


def test_the_package_and_the_process_backend_never_import_ray() -> None:
    run_python(
        "import sys\n"
        "import defix_sumo.cli, defix_sumo.cli.learning\n"
        "import defix_sumo.runtime.evaluate, defix_sumo.stage1.collect\n"
        "import defix_sumo.stage1.dagger, defix_sumo.stage1.run\n"
        "from defix_sumo.runtime.workers import run_jobs\n"
        "assert run_jobs(abs, [-1, -2], workers=1, backend='process') == [1, 2]\n"
        "assert 'ray' not in sys.modules, 'ray was imported'\n"
    )


def test_asking_for_ray_without_ray_installed_says_which_extra_to_install(
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    monkeypatch.setitem(sys.modules, "ray", None)  # `import ray` now fails as if absent
    with pytest.raises(RuntimeError, match=r"pip install 'defix_sumo\[ray\]'"):
        run_jobs(double, [1, 2], workers=2, backend="ray")
