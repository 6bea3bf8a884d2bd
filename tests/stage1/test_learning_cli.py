"""Smoke runs of the Stage 1 verbs with tiny budgets (real SUMO, real training)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from defix_sumo.cli import main
from defix_sumo.data.dataset_store import DatasetStore

ROOT = Path(__file__).resolve().parents[2]
SHORT = ROOT / "routes" / "short" / "short_04.rou.xml"  # 331 m, the autopilot completes it


@pytest.fixture()
def tiny(tmp_path: Path) -> dict[str, Path]:
    episode = tmp_path / "episode.yaml"
    episode.write_text("max_steps: 250\ntraffic: {vehicles: 5, pedestrians: 2}\n")
    train = tmp_path / "il.yaml"
    train.write_text("epochs: 1\nmax_batches_per_epoch: 2\nbatch_size: 8\nval_fraction: 0.0\n")
    return {"episode": episode, "train": train, "root": tmp_path}


def test_collect_train_dagger_chain(
    tiny: dict[str, Path], capsys: pytest.CaptureFixture[str]
) -> None:
    root = tiny["root"]
    data = root / "data"
    args = ["--routes", str(SHORT), "--config", str(tiny["episode"])]
    assert main(["collect", "--out", str(data), "--samples", "20", *args]) == 0
    store = DatasetStore(data)
    assert store.counts == {"d0": 20}
    assert store.read("d0", "raster").shape == (20, 10, 128, 128)
    steps = store.read("d0", "step")
    # a sample every 10 steps, and every 2nd step of the drive-off from the route start
    assert np.all(np.diff(steps[steps % 10 == 0]) == 10)
    assert list(steps[:4]) == [0, 2, 4, 6] and "3 of them drive-offs" in capsys.readouterr().out

    ckpt = root / "il"
    assert (
        main(["train-il", "--data", str(data), "--out", str(ckpt), "--config", str(tiny["train"])])
        == 0
    )
    assert (ckpt / "best.pt").is_file() and json.loads((ckpt / "metrics.json").read_text())

    out = root / "dagger"
    rc = main(
        ["dagger", "--checkpoint", str(ckpt / "best.pt"), "--data", str(data), "--out", str(out),
         "--rounds", "1", "--samples", "10", "--train-config", str(tiny["train"]), *args]
    )  # fmt: skip
    assert rc == 0
    assert DatasetStore(data).counts["d0"] == 20  # D0 untouched, D1 appended
    assert (out / "round1" / "best.pt").is_file()
    summary = json.loads((out / "dagger.json").read_text())
    assert summary["rounds"][0]["part"] == "d1"

    # the trained agent drives in evaluate
    ev = root / "ev"
    rc = main(["evaluate", "--agent", "il", "--checkpoint", str(out / "round1" / "best.pt"),
               "--out", str(ev), *args])  # fmt: skip
    assert rc == 0
    assert json.loads((ev / "summary.json").read_text())["routes"][0]["steps"] > 0
    assert "il on short_04" in capsys.readouterr().out
