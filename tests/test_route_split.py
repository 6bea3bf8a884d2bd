"""The fixed validation split of ``train``: choices are made on ``val``, never on reported sets."""

from __future__ import annotations

from defix_sumo.resources import VALIDATION_EVERY_N, resolve_routes


def test_val_and_train_fit_split_train_once_and_for_all() -> None:
    _, train = resolve_routes("train")
    name, val = resolve_routes("val")
    fit_name, fit = resolve_routes("train-fit")
    assert (name, fit_name) == ("val", "train-fit")
    assert set(val).isdisjoint(fit) and sorted(set(val) | set(fit)) == sorted(train)
    assert len(val) == len(train) // VALIDATION_EVERY_N == 8
    assert [p.name for p in val][:2] == ["train_05.rou.xml", "train_11.rou.xml"]
    assert resolve_routes("val") == (name, val)  # the same routes every time
