"""A loop run started from a shipped agent (``loop --from``): how the shipped folder is laid out
as the run's first iterations, and what is refused. The run itself, going on from a shipped
tiny-loop agent as the unbroken run does, is in ``test_loop.py``."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from defix_sumo.config import ConfigError
from defix_sumo.errors import RunDirError
from defix_sumo.resources import project_root
from defix_sumo.stage2.loop_start import (
    START_RECORD,
    config_differences,
    shipped_card,
    start_from_shipped,
)

SHIPPED = project_root() / "models" / "defix"


@pytest.fixture
def shipped(tmp_path: Path) -> Path:
    """``models/defix`` with its iteration-2 policy taken out: as if iteration 2 was rejected."""
    folder = tmp_path / "shipped"
    shutil.copytree(SHIPPED, folder)
    manifest = json.loads((folder / "manifest.json").read_text())
    manifest["policies"] = [p for p in manifest["policies"] if not p["name"].endswith("iter2")]
    (folder / "manifest.json").write_text(json.dumps(manifest))
    return folder


def test_a_shipped_agent_becomes_the_runs_finished_iterations(
    shipped: Path, tmp_path: Path
) -> None:
    run = tmp_path / "run"
    card = shipped_card(shipped)
    record = start_from_shipped(shipped, run, card["loop"]["config"], "models/il/best.pt")
    assert record["state"] == "done" and record["iterations"] == 4
    assert record["config_differences"] == {}
    manifest = json.loads((run / "lib" / "manifest.json").read_text())
    assert manifest["il_checkpoint"] == "models/il/best.pt"
    names = [p["name"] for p in manifest["policies"]]
    assert names == ["stuck_vehicle_iter0", "static_obstacle_iter1", "jaywalker_iter3"]
    # each policy's minis resolve from the run's library, as the classifier's drives read them
    from defix_sumo.stage2.classifier_data import library_minis

    minis = library_minis(run / "lib")
    assert len(minis) == sum(len(p["scenarios"]) for p in manifest["policies"])
    assert all(m.is_file() and (run / "lib") in m.parents for m in minis)
    scores = [json.loads((run / f"iter_{k}" / "scores.json").read_text()) for k in range(4)]
    assert [s["accepted"] for s in scores] == [True, True, False, True]
    assert scores[2]["tried"] == "red_light_runner" and scores[2]["fixed"] is None
    pick = json.loads((run / "iter_1" / "pick.json").read_text())
    assert pick["kind"] == "static_obstacle" and pick["occurrences"] == 8
    verdict = json.loads((run / "iter_0" / "accept.json").read_text())
    assert verdict["accepted"] and verdict["why"].startswith("kept: validation DS 48.42")
    # the last iteration's classifier is the shipped one, byte for byte
    clf = run / "iter_3" / "classifier" / "best.pt"
    assert clf.read_bytes() == (shipped / "classifier" / "best.pt").read_bytes()
    assert not (run / "iter_2" / "classifier").exists()
    # started again from the same folder: nothing is copied twice
    stamp = (run / "iter_0" / "scores.json").stat().st_mtime_ns
    assert start_from_shipped(shipped, run, {}, "models/il/best.pt")["from"] == record["from"]
    assert (run / "iter_0" / "scores.json").stat().st_mtime_ns == stamp


def test_an_interrupted_start_is_laid_out_again(shipped: Path, tmp_path: Path) -> None:
    run = tmp_path / "run"
    (run / "iter_0").mkdir(parents=True)
    (run / "iter_0" / "half.json").write_text("{")
    (run / START_RECORD).write_text(json.dumps({"from": "x", "state": "copying"}))
    start_from_shipped(shipped, run, {}, "models/il/best.pt")
    assert not (run / "iter_0" / "half.json").exists()
    assert (run / "iter_3" / "scores.json").is_file()


def test_what_a_start_refuses(shipped: Path, tmp_path: Path) -> None:
    with pytest.raises(RunDirError, match=r"model\.json: not the card of a shipped DeFIX agent"):
        start_from_shipped(tmp_path, tmp_path / "a", {}, "models/il/best.pt")
    own = tmp_path / "own"
    (own / "iter_0").mkdir(parents=True)
    with pytest.raises(ConfigError, match="already holds a loop run of its own"):
        start_from_shipped(shipped, own, {}, "models/il/best.pt")
    with pytest.raises(ConfigError, match="its policies read models/il/best.pt.*il_d2"):
        start_from_shipped(shipped, tmp_path / "b", {}, "models/il_d2/best.pt")
    start_from_shipped(shipped, tmp_path / "c", {}, "models/il/best.pt")
    other = tmp_path / "other"
    shutil.copytree(shipped, other)
    with pytest.raises(ConfigError, match="started from .*shipped, not .*other"):
        start_from_shipped(other, tmp_path / "c", {}, "models/il/best.pt")


def test_only_keys_that_change_what_is_computed_count_as_config_differences() -> None:
    shipped = {"iterations": 6, "workers": 2, "eval_seeds": [0, 1, 2], "rl": {}}
    now = {"iterations": 8, "workers": 1, "eval_seeds": [0, 1, 2], "rl": {"frames": 9}}
    assert config_differences(shipped, now) == {"rl": {"shipped": {}, "now": {"frames": 9}}}
    assert config_differences(shipped, shipped) == {}


def test_rejected_iterations_after_the_shipped_one_are_laid_out_as_tried(tmp_path: Path) -> None:
    """A card that goes on past its agent's iteration with rejected picks (``ship``) starts a
    run whose next iteration tries none of them again, from the shipped agent's classifier."""
    folder = tmp_path / "shipped"
    shutil.copytree(project_root() / "models" / "defix_next", folder)
    card = json.loads((folder / "model.json").read_text())
    picks = card["loop"]["picks"]
    k_agent = card["loop"]["iteration"]
    k_last = max(int(name.split("_")[1]) for name in picks)
    assert k_last > k_agent, "models/defix_next's card holds the iterations rejected after it"
    run = tmp_path / "run"
    record = start_from_shipped(folder, run, card["loop"]["config"], "models/il/best.pt")
    assert record["shipped_iteration"] == k_agent and record["iterations"] == k_last + 1
    clf = run / f"iter_{k_agent}" / "classifier" / "best.pt"
    assert clf.read_bytes() == (folder / "classifier" / "best.pt").read_bytes()
    for k in range(k_agent + 1, k_last + 1):
        scores = json.loads((run / f"iter_{k}" / "scores.json").read_text())
        assert not scores["accepted"] and scores["tried"] == picks[f"iter_{k}"]["kind"]
        assert not (run / f"iter_{k}" / "classifier").exists()
    # under another config those verdicts do not bind: the kinds are tried again
    changed = {**card["loop"]["config"], "rl": {"frames": 9}}
    again = start_from_shipped(folder, tmp_path / "run3", changed, "models/il/best.pt")
    assert (
        again["iterations"] == k_agent + 1 and not (tmp_path / "run3" / f"iter_{k_last}").exists()
    )
    assert again["retried"] == [picks[f"iter_{k}"]["kind"] for k in range(k_agent + 1, k_last + 1)]
    card["loop"]["iteration"] = k_last + 1
    (folder / "model.json").write_text(json.dumps(card))
    with pytest.raises(RunDirError, match=r"loop\.iteration .* is not one of its picks"):
        start_from_shipped(folder, tmp_path / "run2", {}, "models/il/best.pt")
