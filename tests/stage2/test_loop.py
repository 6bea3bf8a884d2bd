"""The DeFIX loop on configs/tiny.yaml: killed with -9 after its first step, the same command
finishes the run without redoing what was finished; then ``report`` renders Table II; and the
pick rule on hand-made failure groups."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from defix_sumo.cli import main
from defix_sumo.stage2.loop import pick_failure


def test_pick_rule_takes_the_most_frequent_uncovered_fixable_kind() -> None:
    groups = [
        {"scenario_kind": "background", "count": 9},
        {"scenario_kind": "stuck_vehicle", "count": 2},
        {"scenario_kind": "stuck_vehicle", "count": 2},
        {"scenario_kind": "static_obstacle", "count": 3},
    ]
    fixable = ["stuck_vehicle", "static_obstacle"]
    assert pick_failure(groups, set(), fixable)["kind"] == "stuck_vehicle"
    assert pick_failure(groups, {"stuck_vehicle"}, fixable)["kind"] == "static_obstacle"
    assert pick_failure(groups, set(fixable), fixable)["kind"] is None


def test_pick_rule_skips_kinds_the_labels_cannot_name_and_breaks_ties_by_config_order() -> None:
    groups = [
        {"scenario_kind": "jaywalker", "count": 5},
        {"scenario_kind": "static_obstacle", "count": 4},
        {"scenario_kind": "red_light_runner", "count": 4},
    ]
    fixable = ["stuck_vehicle", "red_light_runner", "static_obstacle", "jaywalker"]
    first = pick_failure(groups, set(), fixable)
    assert first["kind"] == "jaywalker"
    assert first["left"] == {"static_obstacle": 4, "red_light_runner": 4}
    assert "most failure occurrences (5)" in first["why"]
    tie = pick_failure(groups[1:], set(), fixable)
    assert tie["kind"] == "red_light_runner" and "a tie" in tie["why"]
    labelled = {"stuck_vehicle", "static_obstacle"}
    pick = pick_failure(groups, set(), fixable, labelled)
    assert pick["kind"] == "static_obstacle"
    assert pick["unlabelled"] == {"jaywalker": 5, "red_light_runner": 4}
    none = pick_failure(groups, {"static_obstacle"}, fixable, labelled)
    assert none["kind"] is None
    assert "unlabelled: jaywalker, red_light_runner" in none["why"]


@pytest.mark.parametrize(
    ("key", "value"),
    [
        ("classifier_held_out", "short"),
        ("train_routes", "long"),
        ("classifier_routes", "short"),
        ("accept_routes", "long"),
    ],
)
def test_a_loop_config_that_selects_on_a_reported_set_is_refused(
    key: str, value: str, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    import yaml

    from defix_sumo.config import ConfigError
    from defix_sumo.stage2.loop import LoopConfig

    with pytest.raises(ConfigError, match=f"{key} = '{value}'"):
        LoopConfig(**{key: value}).validate()
    config = tmp_path / "bad.yaml"
    config.write_text(yaml.safe_dump({"iterations": 1, key: value}))
    assert main(["loop", "--config", str(config), "--run", str(tmp_path / "run")]) == 2
    err = capsys.readouterr().err
    assert str(config) in err and key in err
    assert not (tmp_path / "run").exists()  # refused before any work
    LoopConfig().validate()  # the defaults select on train-fit and val


def test_a_loop_config_names_its_network_and_a_missing_one_is_refused() -> None:
    from defix_sumo.config import ConfigError
    from defix_sumo.resources import project_root, resolve_network
    from defix_sumo.stage2.loop import LoopConfig, _network

    town = LoopConfig(net_file="networks/town05.net.xml")
    town.validate()  # relative to the project root
    assert _network(town) == project_root() / "networks" / "town05.net.xml"
    assert _network(LoopConfig()) == resolve_network(None)
    with pytest.raises(ConfigError, match="net_file = 'nowhere.net.xml'"):
        LoopConfig(net_file="nowhere.net.xml").validate()


def test_tiny_loop_killed_then_resumed_then_reported(tmp_path: Path) -> None:
    run = tmp_path / "run"
    cmd = [sys.executable, "-m", "defix_sumo", "loop", "--config", "tiny.yaml", "--run", str(run)]
    proc = subprocess.Popen(
        cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True
    )
    first = run / "iter_0" / "eval_train" / "summary.json"
    deadline = time.monotonic() + 400
    try:
        while time.monotonic() < deadline and proc.poll() is None and not first.exists():
            time.sleep(0.2)
    finally:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    assert first.exists(), "the loop did not finish its first step"
    assert not (run / "iter_0" / "scores.json").exists(), "killed too late to test resuming"
    driven = sorted((run / "iter_0" / "eval_train" / "routes").glob("*.json"))
    stamps = [p.stat().st_mtime_ns for p in driven]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-3000:]
    # the routes driven before the kill were not driven again
    assert driven and [p.stat().st_mtime_ns for p in driven] == stamps
    scores = json.loads((run / "iter_0" / "scores.json").read_text())
    # kept or rejected on the validation routes, paired against the IL agent's drives of them
    verdict = json.loads((run / "iter_0" / "accept.json").read_text())
    assert verdict["pairs"] == 1 and (run / "eval_val_il" / "summary.json").is_file()
    assert verdict["accepted"] == (verdict["mean_delta_ds"] >= verdict["threshold"])
    assert scores["accepted"] is verdict["accepted"] is True  # tiny.yaml: accept_min_gain -100
    assert scores["fixed"] == "stuck_vehicle" and "short" in scores["sets"]
    manifest = json.loads((run / "lib" / "manifest.json").read_text())
    assert [p["name"] for p in manifest["policies"]] == ["stuck_vehicle_iter0"]
    assert "| DeFIX, iteration 0 (+ stuck_vehicle) |" in done.stdout

    assert main(["report", str(run)]) == 0
    report = (run / "report.md").read_text()
    assert "| Autopilot (privileged) |" in report and "| RL agent alone |" in report
    assert (run / "infractions.png").stat().st_size > 0
    # where the time went: every step of the iteration, the resumed one's seconds included
    timings = json.loads((run / "iter_0" / "timings.json").read_text())
    steps = ("evaluate_train", "mine", "train_rl", "classifier_data", "train_classifier")
    assert set(steps) | {"evaluate_short"} <= set(timings), timings
    assert all(v >= 0 for v in timings.values()) and timings["train_rl"] > 0
    assert scores["timings_s"] == timings
    assert "## Wall time per step [min]" in report and "| train_rl |" in report
    assert json.loads((run / "timings.json").read_text())  # the baselines' evaluations

    # ship: the iteration's agent as a self-contained folder naming no path of this machine
    shipped = tmp_path / "shipped"
    assert main(["ship", str(run), "--iteration", "0", "--out", str(shipped)]) == 0
    card = json.loads((shipped / "model.json").read_text())
    from defix_sumo.agents.policy_library import PolicyLibrary

    # the run's library and the shipped one name the IL net their policies read
    assert PolicyLibrary(run / "lib").il_checkpoint == "models/il/best.pt"
    assert PolicyLibrary(shipped).il_checkpoint == "models/il/best.pt"
    assert card["evaluation"]["short"]["mean"] == scores["sets"]["short"]["mean"]
    assert set(card["sha256"]) == {"classifier/best.pt", "stuck_vehicle_iter0/best.pt"}
    for path in shipped.rglob("*"):
        if path.suffix in {".xml", ".json", ".md", ".yaml"}:
            assert str(tmp_path) not in path.read_text(), path
    minis = sorted((shipped / "minis" / "stuck_vehicle").glob("*.rou.xml"))
    assert minis and "## Scores" in (shipped / "README.md").read_text()
    from defix_sumo.agents.defix_agent import defix_from_library

    agent = defix_from_library(str(shipped))
    assert [p.policy_name for p in agent.policies] == ["stuck_vehicle_iter0"]
    # the shipped folder, evaluated by a user, reproduces the loop's own evaluation of it
    again = tmp_path / "again"
    cli = ["evaluate", "--agent", "defix", "--library", str(shipped), "--routes", "short"]
    assert main([*cli, "--limit", "1", "--seeds", "0", "--no-log", "--out", str(again)]) == 0
    (mine,) = json.loads((run / "iter_0" / "eval_short" / "summary.json").read_text())["routes"]
    (theirs,) = json.loads((again / "summary.json").read_text())["routes"]
    for key in ("route_id", "steps", "rc", "is", "ds", "infractions", "driven_by_policy"):
        assert theirs[key] == mine[key], key
    # ... and its card keeps that run, outcome by outcome, for a user to drive again
    from defix_sumo.stage2.ship import REPRODUCED_KEYS

    (kept,) = card["reproduce"]["runs"]
    assert kept["route_file"] == f"routes/short/{mine['route_id']}.rou.xml"
    assert {k: kept[k] for k in REPRODUCED_KEYS} == {k: mine[k] for k in REPRODUCED_KEYS}
    assert kept["route_file"] in (shipped / "README.md").read_text()

    # a run that goes on from the shipped agent makes the iteration the unbroken run makes next
    went_on = tmp_path / "went_on"
    loop = ["loop", "--config", "tiny.yaml", "--iterations", "2"]
    assert main([*loop, "--run", str(went_on), "--from", str(shipped)]) == 0
    assert main([*loop, "--run", str(run)]) == 0
    start = json.loads((went_on / "start.json").read_text())
    assert start["reproduced"]["short"]["same"] is True and start["config_differences"] == {}
    (again_0,) = json.loads((went_on / "iter_0" / "eval_short" / "summary.json").read_text())[
        "routes"
    ]
    assert {k: again_0[k] for k in REPRODUCED_KEYS} == {k: mine[k] for k in REPRODUCED_KEYS}
    # the shipped agent on the training routes: the drives iteration 1 mines, step for step
    theirs_1, mine_1 = (
        json.loads((r / "iter_1" / "eval_train" / "summary.json").read_text())["routes"]
        for r in (went_on, run)
    )
    assert [{k: t[k] for k in REPRODUCED_KEYS} for t in theirs_1] == [
        {k: m[k] for k in REPRODUCED_KEYS} for m in mine_1
    ]
    picks = [json.loads((r / "iter_1" / "pick.json").read_text()) for r in (went_on, run)]
    assert picks[0] == picks[1] and picks[0]["covered"] == ["stuck_vehicle"]
    assert "Started from the shipped agent" in (went_on / "report.md").read_text()


def test_a_run_resumed_with_another_il_checkpoint_is_refused(tmp_path: Path) -> None:
    """The library records the loop's IL net; a resume naming another one is refused, since
    the library's policies read the recorded net's features."""
    from defix_sumo.agents.policy_library import PolicyLibrary
    from defix_sumo.config import ConfigError
    from defix_sumo.resources import project_root
    from defix_sumo.stage2.loop import _record_il

    library = PolicyLibrary(tmp_path / "lib")
    _record_il(library, str(project_root() / "models" / "il" / "best.pt"))
    assert library.il_checkpoint == "models/il/best.pt"
    _record_il(library, str(project_root() / "models" / "il" / "best.pt"))  # the same: fine
    with pytest.raises(ConfigError, match="il_checkpoint is models/il/best.pt.*il_d2"):
        _record_il(library, str(project_root() / "models" / "il_d2" / "best.pt"))


def test_shipping_an_unfinished_iteration_is_a_clear_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    (tmp_path / "run" / "iter_0").mkdir(parents=True)
    assert main(["ship", str(tmp_path / "run"), "--iteration", "0", "--out", "x"]) == 2
    err = capsys.readouterr().err
    assert "scores.json" in err and "not found" in err


def test_a_policy_that_makes_validation_worse_is_rejected_and_the_loop_moves_on(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """The loop's control flow with its heavy steps faked (drives, mining, training): the
    stuck-vehicle policy lowers the validation DS and is dropped, the static-obstacle policy
    after it is kept, and a rerun changes nothing."""
    from types import SimpleNamespace

    from defix_sumo.io_utils import atomic_write_json
    from defix_sumo.stage2 import loop, mine, train_classifier, train_rl
    from defix_sumo.stage2.loop import LoopConfig, run_loop
    from defix_sumo.stage2.report import render_report

    run = tmp_path / "run"
    val_ds = {"stuck_vehicle": 10.0, "static_obstacle": 60.0}  # the IL agent: 50
    drives: list[str] = []
    shared: list[tuple[str, str]] = []

    def fake_evaluate(cfg, agent, routes, seeds, limit, out, record, samples_dir=None):  # noqa: ANN001
        drives.append(str(out.relative_to(run)))
        if samples_dir is not None:
            shared.append((str(out.relative_to(run)), str(samples_dir.relative_to(run))))
        ds = 50.0
        if out.name == "eval_val" and out.parent.name.startswith("iter_"):
            ds = val_ds[json.loads((out.parent / "pick.json").read_text())["kind"]]
        summary = {
            "routes": [{"route_id": f"{routes}_{i}", "seed": 0, "ds": ds + i} for i in range(3)],
            "mean": {"rc": ds, "is": 1.0, "ds": ds},
            "std": {"rc": 0.0, "is": 0.0, "ds": 0.0},
            "per_seed_mean": {"0": {"rc": ds, "is": 1.0, "ds": ds}},
            "seeds": [0],
            "infraction_counts": {"by_type": {}},
        }
        for r in summary["routes"]:
            r.update(length_m=100.0, rc=ds)
        atomic_write_json(out / "summary.json", summary)
        return summary

    def group(kind: str, n: int) -> SimpleNamespace:
        doc = {"scenario_kind": kind, "count": n}
        return SimpleNamespace(
            type="agent_blocked", mini_scenario=f"{kind}.rou.xml", **doc, to_json=lambda: doc
        )

    mined_from: list[str] = []

    def fake_mine(runs, out, scenario_kinds=None, source_root=None):  # noqa: ANN001
        mined_from.extend(str(Path(r).relative_to(run)) for r in runs)
        groups = [group("stuck_vehicle", 3), group("static_obstacle", 2)]
        keep = [g for g in groups if scenario_kinds is None or g.scenario_kind in scenario_kinds]
        return SimpleNamespace(groups=keep)

    def fake_train_classifier(train, held_out, names, out, cfg, meta=None, il_checkpoint=None):  # noqa: ANN001
        atomic_write_json(out / "metrics.json", {"class_names": names})

    monkeypatch.setattr(loop, "_evaluate", fake_evaluate)
    monkeypatch.setattr(loop, "_classifier_data", lambda *a, **k: {"train": 0, "held_out": 0})
    monkeypatch.setattr(mine, "mine", fake_mine)
    monkeypatch.setattr(
        train_rl, "train_rl", lambda *a, **k: {"best_eval_success_rate": 1.0, "frames": 1}
    )
    monkeypatch.setattr(train_classifier, "train_classifier", fake_train_classifier)
    cfg = LoopConfig(iterations=3, eval_sets=["short"], baselines=["il"], workers=1)

    out = run_loop(cfg, run)
    first, second = out["iterations"]
    assert first["accepted"] is False and first["tried"] == "stuck_vehicle"
    assert second["accepted"] is True and second["fixed"] == "static_obstacle"
    assert out["stopped"].startswith("iteration 2: no failure")
    pick_1 = json.loads((run / "iter_1" / "pick.json").read_text())
    assert pick_1["tried"] == ["stuck_vehicle"] and pick_1["covered"] == []  # rejected: no policy
    assert pick_1["kind"] == "static_obstacle" and pick_1["left"] == {}
    verdict = json.loads((run / "iter_0" / "accept.json").read_text())
    assert verdict["mean_delta_ds"] == pytest.approx(-40.0) and "rejected" in verdict["why"]
    names = [p["name"] for p in json.loads((run / "lib" / "manifest.json").read_text())["policies"]]
    assert names == ["static_obstacle_iter1"]
    # both verdicts compare against the IL agent's validation drives (nothing was kept before);
    # each iteration drives them before its classifier, keeping their states as its held-out
    # data, and its verdict reads them again (a real evaluation resumes them: no second drive)
    assert drives.count("eval_val_il") == 4 and "iter_0/eval_short" not in drives
    # iteration 1 starts from the IL agent again (the rejection left nothing to switch to) and
    # mines iteration 0's drives of it instead of driving the training routes again
    assert shared == [
        ("iter_0/eval_train", "classifier_data/train"),
        ("eval_val_il", "classifier_data/held_out"),
        ("eval_val_il", "classifier_data/held_out"),
    ]
    assert "iter_1/eval_train" not in drives and "iter_2/eval_train" in drives
    assert mined_from[:3] == ["iter_0/eval_train"] * 3  # iter_0's two mines, iter_1's first
    report = render_report(run)
    assert "DeFIX, iteration 1 (+ static_obstacle)" in report and "iteration 0 (" not in report
    assert "`stuck_vehicle_iter0` rejected" in report and "`static_obstacle_iter1` kept" in report
    # the kept agent paired against IL on the same route × seed runs (the fakes drive alike)
    assert (
        "| short | IL | 3 | 50.00 | 50.00 | +0.00 ± 0.00 | 51.00 | 51.00 | +0.00 ± 0.00 | 0 / 0 |"
        in report
    )
    # ... and each kept iteration against the agent it replaced (the first: IL)
    assert "| short | iter_1 | IL | 3 | 51.00 | 51.00 | +0.00 ± 0.00 | yes |" in report

    drives.clear()
    mined_from.clear()
    again = run_loop(cfg, run)  # resumed: every iteration is finished, only the pick of iter 2
    assert [i["accepted"] for i in again["iterations"]] == [False, True]
    assert all(not d.startswith(("iter_0", "iter_1")) for d in drives), drives
    assert set(mined_from) == {"iter_2/eval_train"}  # the kept policy's agent, driven in iter 2


def test_failures_per_run_count_each_scenario_kind_and_the_own_red_lights() -> None:
    from defix_sumo.stage2.report import failures_per_run

    def event(kind: str, scenario_kind: str | None = None) -> dict[str, object]:
        return {"type": kind, "details": {"scenario_kind": scenario_kind} if scenario_kind else {}}

    summary = {
        "routes": [
            {"infractions": [event("agent_blocked", "stuck_vehicle"), event("red_light")]},
            {"infractions": [event("collision_vehicle", "red_light_runner"), event("red_light")]},
            {"infractions": [event("collision_vehicle")]},  # a background car: no column
            {"infractions": []},
        ]
    }
    per_run = failures_per_run(summary)
    assert per_run["stuck_vehicle"] == per_run["red_light_runner"] == 0.25
    assert per_run["own red light"] == 0.5 and per_run["jaywalker"] == 0.0


@pytest.mark.slow
def test_the_tiny_loop_run_twice_gives_the_same_policy_classifier_and_table(
    tmp_path: Path,
) -> None:
    """Same config and seed, same host → the same RL weights, classifier and Table II."""
    import torch

    tables = []
    for name in ("a", "b"):
        run = tmp_path / name
        assert main(["loop", "--config", "tiny.yaml", "--run", str(run)]) == 0
        tables.append((run / "report.md").read_text().split("\n", 1)[1])  # title names the run
    a, b = tmp_path / "a", tmp_path / "b"
    for rel in ("lib/stuck_vehicle_iter0/best.pt", "iter_0/classifier/best.pt"):
        sa = torch.load(a / rel, weights_only=True)["state_dict"]
        sb = torch.load(b / rel, weights_only=True)["state_dict"]
        assert sa.keys() == sb.keys()
        assert all(torch.equal(sa[k], sb[k]) for k in sa), f"{rel} differs between the runs"

    def scores(table: str) -> list[str]:  # Table II's rows and the verdicts, not the wall times
        return [ln for ln in table.splitlines() if "±" in ln or ln.startswith("- iter_")]

    assert scores(tables[0]) == scores(tables[1]) and len(scores(tables[0])) >= 3


@pytest.mark.slow
def test_the_tiny_loop_runs_on_a_generated_network_with_its_own_route_sets(
    tmp_path: Path,
) -> None:
    """Any network: a netgenerate grid, `make-routes` on it, and the tiny loop on that network
    with every route key a directory of the user's own — mined, fixed, judged, reported."""
    import shutil

    import yaml

    from defix_sumo.authoring.town import build_grid_network

    if shutil.which("netgenerate") is None:
        pytest.skip("netgenerate not available")
    net = build_grid_network(tmp_path / "grid.net.xml", 5, 150.0)
    routes = tmp_path / "my_routes"
    assert main(["make-routes", "--net", str(net), "--out", str(routes)]) == 0
    (routes / "val").mkdir()
    shutil.move(routes / "train" / "train_47.rou.xml", routes / "val" / "train_47.rou.xml")
    tiny = yaml.safe_load(
        (Path(__file__).parents[2] / "src/defix_sumo/configs/tiny.yaml").read_text()
    )
    tiny.update(
        net_file=str(net),
        train_routes=str(routes / "train"),
        classifier_routes=str(routes / "train"),
        classifier_held_out=str(routes / "val"),
        accept_routes=str(routes / "val"),
        eval_sets=[str(routes / "short")],
    )
    config = tmp_path / "grid.yaml"
    config.write_text(yaml.safe_dump(tiny))
    run = tmp_path / "run"
    assert main(["loop", "--config", str(config), "--run", str(run)]) == 0
    scores = json.loads((run / "iter_0" / "scores.json").read_text())
    assert scores["fixed"] and scores["accepted"] and "short" in scores["sets"]
    drive = json.loads(next((run / "iter_0" / "eval_train" / "routes").glob("*.json")).read_text())
    logged = json.loads((run / "iter_0" / "eval_short" / "summary.json").read_text())
    assert drive["route_id"] == "train_00" and logged["route_set"] == "short"
    # every row filed inside the run, none in the user's route directories
    for agent in ("autopilot", "rl"):
        assert (run / "baselines" / agent / "short" / "summary.json").is_file()
    assert not list(routes.rglob("summary.json"))
    report = (run / "report.md").read_text()
    assert "| Autopilot (privileged) |" in report and "| DeFIX, iteration 0" in report


def test_route_sets_given_as_paths_are_filed_under_their_names_inside_the_run() -> None:
    from defix_sumo.config import ConfigError
    from defix_sumo.stage2.loop import LoopConfig, set_label

    assert set_label("short") == "short"
    assert set_label("/data/my_routes/short") == "short" == set_label("my_routes/short/")
    assert set_label("my_routes/one_case.rou.xml") == "one_case"
    with pytest.raises(ConfigError, match="two sets would be filed under one name"):
        LoopConfig(eval_sets=["a/short", "b/short"]).validate()


def test_every_kind_the_loop_fixes_is_one_the_labels_can_name() -> None:
    """Red-light runners and jaywalkers too: the loop is not stopped by a kind without labels."""
    from defix_sumo.sim.scenario_kinds import SCENARIO_KINDS
    from defix_sumo.stage2.classifier_data import LABELLED_KINDS
    from defix_sumo.stage2.loop import FIXABLE_KINDS

    assert set(FIXABLE_KINDS) <= LABELLED_KINDS
    assert set(FIXABLE_KINDS) == set(SCENARIO_KINDS)  # every kind with an actor
    first = ("stuck_vehicle", "static_obstacle", "red_light_runner", "jaywalker")
    assert FIXABLE_KINDS[:4] == first  # the tie-break order


def test_a_second_loop_run_drives_no_unchanged_baseline_again(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Baseline rows whose inputs did not change come from the evaluation cache, and say so."""
    from defix_sumo.runtime import evaluate
    from defix_sumo.runtime.episode import EpisodeConfig
    from defix_sumo.stage2 import loop
    from defix_sumo.stage2.report import _route_runs

    cfg = loop.LoopConfig(
        baselines=["autopilot", "cruise"],
        eval_sets=["short"],
        eval_seeds=[0],
        eval_limit=1,
        workers=1,
        episode=EpisodeConfig(max_steps=120, camera_every_n=0),
        eval_cache=str(tmp_path / "cache"),
    )
    il = str(Path(__file__).parents[2] / "models" / "il" / "best.pt")
    said: list[str] = []
    loop._baselines(cfg, tmp_path / "first", il, tmp_path / "first" / "lib", said.append)
    assert not [s for s in said if "reused" in s]

    def no_driving(job: object) -> None:
        raise AssertionError("a baseline was driven again")

    monkeypatch.setattr(evaluate, "run_eval_job", no_driving)
    said.clear()
    loop._baselines(cfg, tmp_path / "second", il, tmp_path / "second" / "lib", said.append)
    assert [s for s in said if "reused" in s] == [
        "baseline autopilot on short: 1 of 1 runs reused from the evaluation cache",
        "baseline cruise on short: 1 of 1 runs reused from the evaluation cache",
    ]
    for name in ("autopilot", "cruise"):
        first, second = (
            json.loads((tmp_path / run / "baselines" / name / "short" / "summary.json").read_text())
            for run in ("first", "second")
        )
        assert first["routes"] == second["routes"]
    assert _route_runs(tmp_path / "second") == [
        "Route runs: 0 driven, 2 reused from the evaluation cache, 0 resumed from this run folder.",
        "",
    ]


@pytest.mark.parametrize(
    ("val_ds", "val_long_ds", "kept"),
    [(60.0, 55.0, True), (60.0, 30.0, False), (30.0, 60.0, False), (60.0, None, True)],
)
def test_a_policy_is_kept_only_if_it_loses_on_neither_validation_shape(
    tmp_path: Path,
    monkeypatch: pytest.MonkeyPatch,
    val_ds: float,
    val_long_ds: float | None,
    kept: bool,
) -> None:
    """``accept_long_routes`` adds ``long``-shaped validation routes to the judge: a policy that
    gains on ``val`` but costs DS on ``val-long`` is rejected (and the other way round)."""
    from types import SimpleNamespace

    from defix_sumo.agents.registry import AgentSpec
    from defix_sumo.io_utils import atomic_write_json
    from defix_sumo.runtime.step_timer import StepTimer
    from defix_sumo.stage2 import loop

    driven: list[tuple[str, str, tuple[int, ...]]] = []

    def fake_evaluate(cfg, agent, routes, seeds, limit, out, record, samples_dir=None):  # noqa: ANN001
        driven.append((str(out.relative_to(tmp_path)), routes, tuple(seeds)))
        new = out.parent.name == "iter_0"
        ds = {"val": val_ds, "val-long": val_long_ds}[routes] if new else 50.0
        summary = {"routes": [{"route_id": f"r{i}", "seed": 0, "ds": ds + i} for i in range(4)]}
        atomic_write_json(out / "summary.json", summary)
        return summary

    monkeypatch.setattr(loop, "_evaluate", fake_evaluate)
    cfg = loop.LoopConfig(
        accept_long_routes="val-long" if val_long_ds is not None else None,
        accept_long_seeds=[0, 1, 2],
    )
    ctx = SimpleNamespace(cfg=cfg, say=lambda msg: None)
    it = tmp_path / "iter_0"
    state = SimpleNamespace(agent=AgentSpec("il", "x"), reference=tmp_path / "eval_val_il")
    step = SimpleNamespace(k=0, it=it, timer=StepTimer(it / "timings.json", lambda m: None))
    decision = loop._judge(ctx, state, step, "jaywalker", "jaywalker_iter0", AgentSpec("defix"))
    assert decision["accepted"] is kept
    assert json.loads((it / "accept.json").read_text())["accepted"] is kept
    if val_long_ds is None:
        assert [d[1] for d in driven] == ["val", "val"] and "sets" not in decision
        return
    assert driven == [
        ("eval_val_il", "val", (0,)),
        ("iter_0/eval_val", "val", (0,)),
        ("eval_val_il_long", "val-long", (0, 1, 2)),
        ("iter_0/eval_val_long", "val-long", (0, 1, 2)),
    ]
    assert set(decision["sets"]) == {"val", "val-long"}
    assert decision["why"].startswith("val: ") and "; val-long: " in decision["why"]
    if not kept:
        worse = "val-long" if val_long_ds < 50.0 else "val"
        assert decision["mean_delta_ds"] == decision["sets"][worse]["mean_delta_ds"]


def test_val_long_is_refused_nowhere_but_long_is_refused_as_a_long_judge() -> None:
    from defix_sumo.config import ConfigError
    from defix_sumo.stage2.loop import LoopConfig

    LoopConfig(accept_long_routes="val-long").validate()
    with pytest.raises(ConfigError, match="accept_long_routes = 'long'"):
        LoopConfig(accept_long_routes="long").validate()


def test_one_kind_can_train_with_its_own_rl_overrides() -> None:
    from defix_sumo.config import ConfigError
    from defix_sumo.stage2.loop import LoopConfig, rl_config_for

    cfg = LoopConfig(
        rl={"frames": 512},
        rl_by_kind={"red_light_runner": {"grid_channels": ["vehicles", "light_red"]}},
    )
    runner, walker = rl_config_for(cfg, "red_light_runner"), rl_config_for(cfg, "jaywalker")
    assert runner.grid_channels == ["vehicles", "light_red"] and runner.frames == 512
    assert walker.grid_channels == ["vehicles"] and walker.frames == 512
    with pytest.raises(ConfigError, match="rl_by_kind: unknown scenario kind"):
        LoopConfig(rl_by_kind={"runner": {}}).validate()
    with pytest.raises(ConfigError, match=r"fixable_kinds: unknown scenario kind\(s\) \['stuck'\]"):
        LoopConfig(fixable_kinds=["stuck_vehicle", "stuck"]).validate()


def test_a_kinds_site_minis_are_written_beside_its_mined_ones(tmp_path: Path) -> None:
    from defix_sumo.config import ConfigError
    from defix_sumo.resources import project_root
    from defix_sumo.runtime.step_timer import StepTimer
    from defix_sumo.stage2.loop import LoopConfig, _site_minis, _Step

    mined = sorted((project_root() / "models" / "defix" / "minis" / "jaywalker").glob("*.rou.xml"))
    cfg = LoopConfig(site_minis={"jaywalker": 2})
    cfg.validate()
    step = _Step(0, tmp_path / "iteration_0", StepTimer(tmp_path / "timings.json"), 0.0)
    sites = _site_minis(cfg, mined, step, "jaywalker")
    assert len(sites) == 2 * len(mined) and not {p.name for p in sites} & {m.name for m in mined}
    assert all(p.parent == tmp_path / "iteration_0" / "site_minis" and p.is_file() for p in sites)
    again = _site_minis(cfg, mined, step, "jaywalker")  # a resumed iteration: the same files
    assert [p.read_text() for p in again] == [p.read_text() for p in sites]
    with pytest.raises(ConfigError, match="site_minis: unknown scenario kind"):
        LoopConfig(site_minis={"walker": 2}).validate()
    with pytest.raises(ConfigError, match="site_minis.jaywalker: a whole number"):
        LoopConfig(site_minis={"jaywalker": -1}).validate()


@pytest.mark.parametrize("name", ["tiny", "demo", "quick", "full"])
def test_every_shipped_loop_config_loads_and_validates(name: str) -> None:
    from defix_sumo.resources import configs_dir
    from defix_sumo.stage2.loop import LoopConfig

    cfg = LoopConfig.load(configs_dir() / f"{name}.yaml")
    assert cfg.iterations >= 1 and cfg.fixable_kinds


@pytest.mark.parametrize("name", ["quick", "full"])
def test_the_loops_that_go_on_over_kinds_judge_each_policy_on_at_least_16_starts(name: str) -> None:
    """A verdict on 4 starts is one route's noise: a 4-start judge kept one at −11.94 ± 27.01."""
    from defix_sumo.resources import configs_dir, resolve_routes
    from defix_sumo.stage2.loop import LoopConfig, _validation_sets

    cfg = LoopConfig.load(configs_dir() / f"{name}.yaml")
    for shape in _validation_sets(cfg):
        routes = resolve_routes(shape.routes)[1][: shape.limit]
        assert len(routes) * len(shape.seeds) >= 16, shape


def test_the_report_pairs_each_kept_iteration_with_the_agent_it_replaced(tmp_path: Path) -> None:
    """IL → iteration 0 (kept, +10) → iteration 1 (rejected) → iteration 2 (kept, −6 ± 0.58):
    iteration 2 is paired with iteration 0, and it is not level."""
    from defix_sumo.io_utils import atomic_write_json
    from defix_sumo.stage2.report import render_report

    def summary(ds: list[float]) -> dict:
        routes = [
            {"route_id": f"r{i}", "seed": 0, "ds": d, "rc": d, "length_m": 100.0}
            for i, d in enumerate(ds)
        ]
        mean = sum(ds) / len(ds)
        return {
            "routes": routes,
            "mean": {"rc": mean, "is": 1.0, "ds": mean},
            "std": {"rc": 0.0, "is": 0.0, "ds": 0.0},
            "seeds": [0],
            "per_seed_mean": {"0": {"rc": mean, "is": 1.0, "ds": mean}},
        }

    atomic_write_json(
        tmp_path / "baselines" / "il" / "short" / "summary.json", summary([40.0, 50.0, 60.0])
    )
    for k, accepted, ds in (
        (0, True, [50.0, 60.0, 70.0]),
        (1, False, None),
        (2, True, [45.0, 53.0, 64.0]),
    ):
        kind = ["stuck_vehicle", "static_obstacle", "jaywalker"][k]
        atomic_write_json(
            tmp_path / f"iter_{k}" / "scores.json",
            {"iteration": k, "fixed": kind, "accepted": accepted},
        )
        if ds:
            atomic_write_json(tmp_path / f"iter_{k}" / "eval_short" / "summary.json", summary(ds))
    report = render_report(tmp_path)
    assert "| short | iter_0 | IL | 3 | 50.00 | 60.00 | +10.00 ± 0.00 | yes |" in report
    assert "| short | iter_2 | iter_0 | 3 | 60.00 | 54.00 | -6.00 ± 0.58 | **no** |" in report


def test_a_shipped_card_holds_the_iterations_rejected_after_its_agent(tmp_path: Path) -> None:
    """``ship --iteration K`` keeps the rejected iterations after K, up to the next kept one or
    the first not finished: each tried a kind on K's agent."""
    from defix_sumo.stage2.ship import _rejected_after

    run = tmp_path / "run"
    for k, accepted in enumerate([True, True, False, False, True, False]):
        (run / f"iter_{k}").mkdir(parents=True)
        (run / f"iter_{k}" / "pick.json").write_text(json.dumps({"kind": f"kind{k}"}))
        (run / f"iter_{k}" / "scores.json").write_text(json.dumps({"accepted": accepted}))
    (run / "iter_6").mkdir()
    (run / "iter_6" / "pick.json").write_text(json.dumps({"kind": "kind6"}))
    assert _rejected_after(run, 1) == [2, 3]
    assert _rejected_after(run, 0) == []
    assert _rejected_after(run, 4) == [5]  # iteration 6 has not finished
