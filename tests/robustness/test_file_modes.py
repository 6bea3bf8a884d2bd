"""Results are files a colleague can read: the mode a plain ``open`` gives, not mkstemp's 0600."""

from __future__ import annotations

import os
import stat
from pathlib import Path

from defix_sumo.io_utils import FILE_MODE, atomic_write_json


def _mode(path: Path) -> int:
    return stat.S_IMODE(path.stat().st_mode)


def test_atomic_writes_get_the_mode_open_gives(tmp_path: Path) -> None:
    plain = tmp_path / "plain.json"
    plain.write_text("{}\n")
    written = tmp_path / "summary.json"
    atomic_write_json(written, {"ds": 1.0})
    assert _mode(written) == _mode(plain) == FILE_MODE
    atomic_write_json(written, {"ds": 2.0})  # a rewrite keeps it
    assert _mode(written) == FILE_MODE
    assert not [p for p in os.listdir(tmp_path) if p.endswith(".tmp")]
