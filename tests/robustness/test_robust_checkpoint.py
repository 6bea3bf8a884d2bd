"""Corrupt or mismatched checkpoints give ``CheckpointError`` naming the file, never a traceback.

Skipped until ``defix_sumo.agents.checkpoint`` exists (another stage writes it).
"""

from __future__ import annotations

import os
import pickle
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

ckpt_mod = pytest.importorskip("defix_sumo.agents.checkpoint")
torch = pytest.importorskip("torch")
il_net = pytest.importorskip("defix_sumo.agents.il_net")

from defix_sumo import cli  # noqa: E402
from defix_sumo.resources import project_root  # noqa: E402
from defix_sumo.sensors.raster_config import CHANNELS  # noqa: E402

CheckpointError = ckpt_mod.CheckpointError
KIND = il_net.KIND
KWARGS = {"in_channels": len(CHANNELS), "image_size": 128, "widths": [4, 4], "speed_len": 120}


@pytest.fixture(scope="module")
def good(tmp_path_factory: pytest.TempPathFactory) -> Path:
    model = il_net.BrakeNet(**KWARGS)
    path = tmp_path_factory.mktemp("ckpt") / "good.pt"
    return ckpt_mod.save_checkpoint(path, model, KIND, KWARGS, raster_channels=CHANNELS)


@pytest.fixture(scope="module")
def payload(good: Path) -> dict:
    return torch.load(good, weights_only=True)


def _load(path: Path) -> object:
    model, _ = ckpt_mod.load_model(path, KIND)
    return model


def test_good_checkpoint_loads(good: Path) -> None:
    assert isinstance(_load(good), il_net.BrakeNet)


class _Evil:
    def __reduce__(self):  # noqa: ANN204
        return (os.system, ("echo pwned > /dev/null",))


def _bytes_cases(good: Path) -> dict[str, bytes]:
    data = good.read_bytes()
    return {
        "empty file": b"",
        "random bytes": os.urandom(4096),
        "JSON text": b'{"kind": "il_brake_net"}',
        "first half": data[: len(data) // 2],
        "last 30 bytes cut": data[:-30],
        "pickle with code (weights_only)": pickle.dumps(_Evil()),
    }


@pytest.mark.parametrize(
    "case",
    [
        "empty file",
        "random bytes",
        "JSON text",
        "first half",
        "last 30 bytes cut",
        "pickle with code (weights_only)",
    ],
)
@pytest.mark.filterwarnings("ignore:Detected pickle protocol")
def test_corrupt_files(case: str, good: Path, tmp_path: Path) -> None:
    path = tmp_path / "bad.pt"
    path.write_bytes(_bytes_cases(good)[case])
    with pytest.raises(CheckpointError, match=str(path)):
        _load(path)


def test_missing_file(tmp_path: Path) -> None:
    with pytest.raises(CheckpointError, match="not found"):
        _load(tmp_path / "nope.pt")


def _variant(payload: dict, name: str) -> dict | object:
    sd = payload["state_dict"]
    return {
        "plain tensor": torch.zeros(3),
        "no format tag": {"kind": KIND, "state_dict": sd},
        "newer format": {**payload, "format_version": 99},
        "other kind": {**payload, "kind": "rl_policy"},
        "unknown kind": {**payload, "kind": "nope"},
        "wrong tensor shapes": {**payload, "state_dict": {k: torch.zeros(1) for k in sd}},
        "missing weights": {**payload, "state_dict": dict(list(sd.items())[:3])},
        "extra weights": {**payload, "state_dict": {**sd, "bogus.weight": torch.zeros(2)}},
        "unknown constructor arg": {**payload, "model_kwargs": {**KWARGS, "bogus": 1}},
        "weights of another width": {**payload, "model_kwargs": {**KWARGS, "widths": [8, 8]}},
        # regressions: these used to escape as KeyError/ValueError/TypeError/RuntimeError
        "format_version not a number": {**payload, "format_version": "abc"},
        "no state_dict": {k: v for k, v in payload.items() if k != "state_dict"},
        "state_dict not a dict": {**payload, "state_dict": [1, 2]},
        "model_kwargs not a dict": {**payload, "model_kwargs": "abc"},
        "negative channels": {**payload, "model_kwargs": {**KWARGS, "in_channels": -3}},
    }[name]


GOOD_ERRORS = [
    "plain tensor",
    "no format tag",
    "newer format",
    "other kind",
    "unknown kind",
    "wrong tensor shapes",
    "missing weights",
    "extra weights",
    "unknown constructor arg",
    "weights of another width",
]
BUGS = [
    "format_version not a number",
    "no state_dict",
    "state_dict not a dict",
    "model_kwargs not a dict",
    "negative channels",
]


@pytest.mark.parametrize(
    "name",
    GOOD_ERRORS + BUGS,
)
def test_malformed_payloads(name: str, payload: dict, tmp_path: Path) -> None:
    path = tmp_path / "m.pt"
    torch.save(_variant(payload, name), path)
    with pytest.raises(CheckpointError, match=str(path)):
        _load(path)


def test_expected_kwargs_and_channels_mismatch(good: Path) -> None:
    ck = ckpt_mod.load_checkpoint(good, KIND)
    with pytest.raises(CheckpointError, match="model mismatch"):
        ckpt_mod.build_model(ck, expected_kwargs={"in_channels": 9})
    with pytest.raises(CheckpointError, match="raster channels"):
        ckpt_mod.build_model(ck, expected_raster_channels=CHANNELS[:9])


@settings(
    max_examples=15,
    deadline=None,
    database=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture],
)
@given(keep=st.floats(0.0, 1.0), at=st.floats(0.0, 1.0), junk=st.binary(min_size=1, max_size=32))
def test_fuzz_damaged_checkpoint(
    keep: float, at: float, junk: bytes, good: Path, tmp_path: Path
) -> None:
    data = bytearray(good.read_bytes())
    data = data[: max(1, int(keep * len(data)))]
    i = int(at * (len(data) - 1))
    data[i : i + len(junk)] = junk
    path = tmp_path / "f.pt"
    path.write_bytes(bytes(data))
    try:
        _load(path)  # harmless damage (e.g. inside a tensor's bytes) may still load
    except CheckpointError:
        pass


def _evaluate(ckpt: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> tuple[int, str]:
    """Run ``evaluate --agent il --checkpoint CKPT`` in-process (torch is already loaded)."""
    cfg = tmp_path / "c.yaml"
    cfg.write_text("max_steps: 5\n")
    root = project_root()
    rc = cli.main(
        [
            "evaluate",
            "--agent",
            "il",
            "--checkpoint",
            str(ckpt),
            "--routes",
            str(root / "routes/short/short_00.rou.xml"),
            "--out",
            str(tmp_path / "ev"),
            "--config",
            str(cfg),
            "--vehicles",
            "0",
            "--pedestrians",
            "0",
        ]
    )
    return rc, capsys.readouterr().err


def test_evaluate_with_a_corrupt_checkpoint_is_a_user_error(
    good: Path, tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "half.pt"
    bad.write_bytes(good.read_bytes()[:1000])
    rc, err = _evaluate(bad, tmp_path, capsys)
    assert rc == 2, err[-2000:]
    assert f"error: {bad}" in err


def test_evaluate_with_a_mismatched_checkpoint_is_a_user_error(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    # regression: a 9-channel checkpoint used to load, then the first decide() raised
    # ValueError mid-route and evaluate died with a traceback
    kw = {**KWARGS, "in_channels": 9}
    path = ckpt_mod.save_checkpoint(
        tmp_path / "c9.pt", il_net.BrakeNet(**kw), KIND, kw, raster_channels=CHANNELS[:9]
    )
    rc, err = _evaluate(path, tmp_path, capsys)
    assert rc == 2 and "c9.pt" in err
