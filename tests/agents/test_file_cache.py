"""Values built once per process and file version (agents/file_cache.py)."""

from __future__ import annotations

import os
from pathlib import Path

from defix_sumo.agents.file_cache import FileVersionCache


def test_a_value_is_built_once_per_file_version_and_key(tmp_path: Path) -> None:
    path = tmp_path / "a.pt"
    path.write_bytes(b"one")
    builds: list[str] = []
    cache: FileVersionCache[str] = FileVersionCache(2)

    def build(tag: str) -> str:
        builds.append(tag)
        return tag

    assert cache.get(path, lambda: build("first")) == "first"
    assert cache.get(str(path), lambda: build("again")) == "first"  # same file, same version
    assert cache.get(path, lambda: build("other key"), "cpu") == "other key"
    path.write_bytes(b"rewritten")  # a new size: a new version
    os.utime(path, ns=(1, 1))
    assert cache.get(path, lambda: build("new version")) == "new version"
    assert cache.get(path, lambda: build("new cpu"), "cpu") == "new cpu"
    assert builds == ["first", "other key", "new version", "new cpu"]
    assert len(cache._items) == 2  # the oldest entries went
