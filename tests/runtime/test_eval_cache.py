"""Route runs stored under the digest of their inputs and reused (runtime/eval_cache.py)."""

from __future__ import annotations

import json
import shutil
from dataclasses import replace
from pathlib import Path
from typing import Any

import pytest

from defix_sumo.agents.registry import AgentSpec
from defix_sumo.resources import project_root, resolve_network
from defix_sumo.runtime import eval_cache, evaluate
from defix_sumo.runtime.episode import EpisodeConfig
from defix_sumo.runtime.evaluate import EvalRequest, plan_jobs, reuse_stored

ROOT = project_root()
ROUTE = ROOT / "routes" / "short" / "short_00.rou.xml"
EPISODE = EpisodeConfig(max_steps=150)


def _request(tmp_path: Path, out: str, **changes: Any) -> EvalRequest:
    req = EvalRequest(
        agent=AgentSpec("cruise"),
        net_file=resolve_network(None),
        route_set="short",
        route_files=[ROUTE],
        out_dir=tmp_path / out,
        seeds=(0,),
        episode=EPISODE,
        record=True,
        cache_dir=tmp_path / "cache",
    )
    return replace(req, **changes)


@pytest.fixture
def stored(tmp_path: Path) -> dict[str, Any]:
    """One real run, driven and stored in ``tmp_path/cache``; its summary."""
    summary = evaluate.evaluate(_request(tmp_path, "first"))
    assert summary["runs"] == {"resumed": 0, "reused": 0, "driven": 1}
    return summary


def _no_driving(job: Any) -> dict[str, Any]:
    raise AssertionError(f"{job.route_file} seed {job.seed} was driven again")


def test_a_run_that_failed_is_driven_again_on_resume(
    tmp_path: Path, stored: dict[str, Any]
) -> None:
    """A resumed folder keeps its finished runs but drives a simulation error again."""
    route = tmp_path / "first" / "routes" / "short_00_s0.json"
    entry = json.loads(route.read_text())
    route.write_text(json.dumps({**entry, "failed": "SUMO error: x", "steps": 0}))
    again = evaluate.evaluate(_request(tmp_path, "first", cache_dir=None))
    assert again["runs"]["driven"] == 1
    assert json.loads(route.read_text())["steps"] == entry["steps"] > 0
    assert not json.loads(route.read_text())["failed"]


def test_a_second_evaluation_elsewhere_drives_nothing_and_writes_the_same(
    tmp_path: Path, stored: dict[str, Any], monkeypatch: pytest.MonkeyPatch
) -> None:
    monkeypatch.setattr(evaluate, "run_eval_job", _no_driving)
    again = evaluate.evaluate(_request(tmp_path, "second"))
    assert again["runs"] == {"resumed": 0, "reused": 1, "driven": 0}
    assert {k: v for k, v in again.items() if k != "runs"} == {
        k: v for k, v in stored.items() if k != "runs"
    }
    log = Path("logs") / "short_00_s0.mcap"
    assert (tmp_path / "second" / log).read_bytes() == (tmp_path / "first" / log).read_bytes()
    route = Path("routes") / "short_00_s0.json"
    assert json.loads((tmp_path / "second" / route).read_text()) == stored["routes"][0]


def _changed_route(tmp_path: Path) -> Path:
    path = tmp_path / "edited" / ROUTE.name
    path.parent.mkdir()
    path.write_text(ROUTE.read_text() + "<!-- one more byte -->\n")
    return path


def _changed_network(tmp_path: Path) -> Path:
    path = tmp_path / "net" / "town.net.xml"
    path.parent.mkdir()
    path.write_text(resolve_network(None).read_text() + "<!-- edited -->\n")
    return path


def _checkpoint(tmp_path: Path, data: bytes) -> str:
    path = tmp_path / "agent.bin"
    path.write_bytes(data)
    return str(path)


CHANGES = {
    "agent kind": lambda t: {"agent": AgentSpec("autopilot")},
    "agent option": lambda t: {"agent": AgentSpec("cruise", None, (("policy", "x"),))},
    "episode config": lambda t: {"episode": replace(EPISODE, max_steps=151)},
    "route file bytes": lambda t: {"route_files": [_changed_route(t)]},
    "network bytes": lambda t: {"net_file": _changed_network(t)},
    "seed": lambda t: {"seeds": (1,)},
    "keeps no log": lambda t: {"record": False},
    "keeps classifier states": lambda t: {"samples_dir": t / "samples"},
}


@pytest.mark.parametrize("change", sorted(CHANGES))
def test_a_change_to_any_input_drives_again(
    tmp_path: Path, stored: dict[str, Any], change: str
) -> None:
    req = _request(tmp_path, "changed", **CHANGES[change](tmp_path))
    todo, _ = plan_jobs(req)
    drive, reused = reuse_stored(req, todo)
    assert (len(drive), len(reused)) == (1, 0), change
    unchanged = _request(tmp_path, "unchanged")
    drive, reused = reuse_stored(unchanged, plan_jobs(unchanged)[0])
    assert (len(drive), len(reused)) == (0, 1)


@pytest.mark.parametrize("part", ["defix_sumo", "world", "sumo", "torch", "onnxruntime"])
def test_other_code_drives_again(
    tmp_path: Path, stored: dict[str, Any], part: str, monkeypatch: pytest.MonkeyPatch
) -> None:
    other = {**eval_cache.code_version(), part: "something else"}
    monkeypatch.setattr(eval_cache, "code_version", lambda: other)
    req = _request(tmp_path, "other_code")
    drive, reused = reuse_stored(req, plan_jobs(req)[0])
    assert (len(drive), len(reused)) == (1, 0)


def test_a_checkpoint_is_keyed_by_its_bytes_not_its_name(tmp_path: Path) -> None:
    first = eval_cache.agent_key(AgentSpec("il", _checkpoint(tmp_path, b"weights")))
    moved = tmp_path / "moved.bin"
    shutil.move(tmp_path / "agent.bin", moved)
    assert eval_cache.agent_key(AgentSpec("il", str(moved))) == first
    edited = eval_cache.agent_key(AgentSpec("il", _checkpoint(tmp_path, b"weightz")))
    assert edited != first
    folder = tmp_path / "lib"
    folder.mkdir()
    (folder / "settings.yaml").write_text("a: 1\n")  # a folder that is no library: by bytes
    lib = eval_cache.agent_key(AgentSpec("defix", None, (("library", str(folder)),)))
    (folder / "policy.pt").write_bytes(b"new policy")
    assert eval_cache.agent_key(AgentSpec("defix", None, (("library", str(folder)),))) != lib


def test_the_world_version_follows_the_drive_sources() -> None:
    """Every module a drive imports is hashed; the CLI and training stages are not."""
    version = eval_cache.code_version()
    assert len(str(version["world"])) == 64
    import defix_sumo.runtime.episode as episode_module
    import defix_sumo.sim.world as world_module

    for module in (episode_module, world_module):
        rel = Path(str(module.__file__)).relative_to(Path(eval_cache.__file__).parents[1])
        assert rel.parts[0] in eval_cache.DRIVE_PACKAGES


def test_a_damaged_entry_is_driven_again_not_raised(
    tmp_path: Path,
    stored: dict[str, Any],
    caplog: pytest.LogCaptureFixture,
    monkeypatch: pytest.MonkeyPatch,
) -> None:
    for result in (tmp_path / "cache").rglob("result.json"):
        result.write_text('{"key": ')
    again = evaluate.evaluate(_request(tmp_path, "after_damage"))
    assert again["runs"] == {"resumed": 0, "reused": 0, "driven": 1}
    assert "unreadable cache entry" in caplog.text

    def drive(entry: dict[str, Any]) -> dict[str, Any]:
        return {k: v for k, v in entry.items() if k != "wall_s"}

    assert drive(again["routes"][0]) == drive(stored["routes"][0])
    monkeypatch.setattr(evaluate, "run_eval_job", _no_driving)  # and it was stored again
    assert evaluate.evaluate(_request(tmp_path, "third"))["runs"]["reused"] == 1


def test_auto_follows_the_environment(monkeypatch: pytest.MonkeyPatch, tmp_path: Path) -> None:
    monkeypatch.setenv(eval_cache.CACHE_ENV, "off")
    assert eval_cache.resolve_cache_dir("auto") is None
    monkeypatch.setenv(eval_cache.CACHE_ENV, str(tmp_path))
    assert eval_cache.resolve_cache_dir("auto") == tmp_path
    monkeypatch.delenv(eval_cache.CACHE_ENV)
    monkeypatch.setenv("XDG_CACHE_HOME", str(tmp_path / "xdg"))
    assert eval_cache.resolve_cache_dir("auto") == tmp_path / "xdg" / "defix_sumo" / "evaluations"
    assert eval_cache.resolve_cache_dir("off") is None
    assert eval_cache.resolve_cache_dir("some/dir") == Path("some/dir")


def test_checkpoints_and_libraries_are_keyed_by_what_drives_not_their_records(
    tmp_path: Path,
) -> None:
    """Two trainings that give the same weights record other wall times and scenario paths:
    their runs are the same runs. One changed weight is another agent."""
    import torch

    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.il_net import KIND as IL_KIND
    from defix_sumo.agents.il_net import BrakeNet
    from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary

    torch.manual_seed(0)
    net = BrakeNet(in_channels=10, image_size=32)

    def save(path: Path, wall_s: float) -> Path:
        path.parent.mkdir(parents=True, exist_ok=True)
        return save_checkpoint(path, net, IL_KIND, net.init_kwargs, metrics={"wall_s": wall_s})

    a, b = save(tmp_path / "a.pt", 1.0), save(tmp_path / "b.pt", 2.0)
    assert a.read_bytes() != b.read_bytes()
    key = eval_cache.agent_key
    assert key(AgentSpec("il", str(a))) == key(AgentSpec("il", str(b)))

    def library(root: Path, wall_s: float) -> AgentSpec:
        save(root / "p" / "best.pt", wall_s)
        summary = {"wall_s": wall_s, "frames": 10}
        entry = PolicyEntry.from_training("p", "agent_blocked", "stuck_vehicle", [root], summary)
        PolicyLibrary(root).add(entry)
        return AgentSpec("rl", None, (("library", str(root)), ("policy", "p")))

    first, second = library(tmp_path / "run1", 1.0), library(tmp_path / "run2", 2.0)
    assert key(first) == key(second)
    # the IL net the library records, by another path (a shipped copy of a run's library)
    defix = AgentSpec("defix", None, (("library", str(tmp_path / "run1")),))
    PolicyLibrary(tmp_path / "run1").set_il_checkpoint("models/il/best.pt")
    before = key(defix)
    PolicyLibrary(tmp_path / "run1").set_il_checkpoint(str(ROOT / "models" / "il" / "best.pt"))
    assert key(defix) == before
    with torch.no_grad():
        next(net.parameters()).add_(1e-3)
    assert key(library(tmp_path / "run2", 3.0)) != key(first)
    assert key(AgentSpec("il", str(save(tmp_path / "c.pt", 1.0)))) != key(AgentSpec("il", str(a)))


def test_an_rl_agent_from_a_library_is_keyed_by_its_one_policy(tmp_path: Path) -> None:
    """The ``rl`` baseline drives the library's first policy alone: a policy added to the
    library after it (or taken out) leaves its runs the same runs; its own weights do not."""
    import torch

    from defix_sumo.agents.checkpoint import save_checkpoint
    from defix_sumo.agents.il_net import KIND as IL_KIND
    from defix_sumo.agents.il_net import BrakeNet
    from defix_sumo.agents.policy_library import PolicyEntry, PolicyLibrary

    torch.manual_seed(0)
    net = BrakeNet(in_channels=10, image_size=32)
    root = tmp_path / "lib"
    library = PolicyLibrary(root)

    def add(name: str, kind: str) -> None:
        save_checkpoint(root / name / "best.pt", net, IL_KIND, net.init_kwargs)
        entry = PolicyEntry.from_training(name, "agent_blocked", kind, [root], {"frames": 10})
        library.add(entry)

    add("first", "stuck_vehicle")
    spec = AgentSpec("rl", None, (("library", str(root)), ("policy", "first")))
    alone = eval_cache.agent_key(spec)
    add("second", "static_obstacle")
    assert eval_cache.agent_key(spec) == alone
    with torch.no_grad():
        next(net.parameters()).add_(1e-3)
    save_checkpoint(root / "first" / "best.pt", net, IL_KIND, net.init_kwargs)
    assert eval_cache.agent_key(spec) != alone


def test_a_classifiers_operating_point_is_part_of_its_key_and_resume_state_is_not(
    tmp_path: Path,
) -> None:
    """The margin a policy must beat IL by changes every vote; an optimizer state does not."""
    import torch

    from defix_sumo.agents.checkpoint import checkpoint_fingerprint, save_checkpoint
    from defix_sumo.agents.il_net import KIND as IL_KIND
    from defix_sumo.agents.il_net import BrakeNet

    torch.manual_seed(0)
    net = BrakeNet(in_channels=10, image_size=32)

    def save(name: str, extra: dict | None) -> str:
        save_checkpoint(tmp_path / name, net, IL_KIND, net.init_kwargs, extra=extra)
        return checkpoint_fingerprint(tmp_path / name)

    plain = save("plain.pt", None)
    assert save("resume.pt", {"optimizer": [1, 2, 3]}) == plain
    assert save("margin.pt", {"il_margin": 3.4}) != plain
    assert save("margin2.pt", {"il_margin": 3.4, "optimizer": [1]}) == save(
        "m.pt", {"il_margin": 3.4}
    )
    assert save("class.pt", {"class_margins": [0.0, 3.4]}) not in (plain, save("m.pt", None))
    assert save("class.pt", {"class_margins": [0.0, 3.4]}) != save(
        "class2.pt", {"class_margins": [0.0, 3.5]}
    )


DEFIX = AgentSpec("defix", "models/il/best.pt", (("library", str(ROOT / "models" / "defix")),))


def test_a_defix_run_that_il_drove_throughout_is_the_il_agents_run(tmp_path: Path) -> None:
    """The IL row of Table II reuses the DeFIX runs in which IL decided every step
    (``evaluate.il_stand_in``), and what it reuses is what driving IL gives, to the digit."""
    il = AgentSpec("il", "models/il/best.pt")
    defix = evaluate.evaluate(_request(tmp_path, "defix", agent=DEFIX, record=False))
    assert set(defix["routes"][0]["driven_by_policy"]) == {"il"}  # the switch never handed over
    reused = evaluate.evaluate(_request(tmp_path, "il", agent=il, record=False))
    assert reused["runs"] == {"resumed": 0, "reused": 1, "driven": 0}
    driven = evaluate.evaluate(
        _request(tmp_path, "il_driven", agent=il, record=False, cache_dir=None)
    )
    assert driven["runs"]["driven"] == 1

    def without_wall_time(entry: dict[str, Any]) -> dict[str, Any]:
        return {k: v for k, v in entry.items() if k != "wall_s"}

    assert without_wall_time(reused["routes"][0]) == without_wall_time(driven["routes"][0])


def test_only_a_defix_run_without_a_policy_or_kept_files_stands_in_for_il() -> None:
    inputs = evaluate.RunInputs({}, {}, "r", "n", "short", 0, ())
    il_alone = {"driven_by_policy": {"il": {"m": 10.0, "steps": 100}}}
    handed_over = {
        "driven_by_policy": {"il": {"m": 9.0, "steps": 90}, "rl:x": {"m": 1.0, "steps": 10}}
    }
    stand_in = evaluate.il_stand_in(DEFIX, inputs, il_alone)
    assert stand_in is not None
    assert stand_in.agent == eval_cache.agent_key(AgentSpec("il", "models/il/best.pt"))
    assert replace(stand_in, agent={}) == inputs
    assert evaluate.il_stand_in(DEFIX, inputs, handed_over) is None
    assert evaluate.il_stand_in(DEFIX, replace(inputs, keeps=("log",)), il_alone) is None
    assert evaluate.il_stand_in(AgentSpec("il", "models/il/best.pt"), inputs, il_alone) is None
