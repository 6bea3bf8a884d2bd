"""Values built from a file once per process and file version (path, mtime, size).

Why: ``evaluate`` builds fresh agents for every route it drives, and an agent's nets (the IL
net folded for inference, its compiled forward, the library's policies) are built from
checkpoint files that do not change during a run. Building them once per worker process saves
~0.1-3 s a route. A file rewritten in place (new mtime or size) names a new entry; the oldest
entry goes when the cache is full.
"""

from __future__ import annotations

import os
from collections.abc import Callable, Hashable
from pathlib import Path
from typing import Generic, TypeVar

T = TypeVar("T")


class FileVersionCache(Generic[T]):
    """``get(path, build, *extra)``: ``build()`` once per file version and ``extra`` key."""

    def __init__(self, size: int) -> None:
        self.size = int(size)
        self._items: dict[tuple[Hashable, ...], T] = {}

    def get(self, path: str | os.PathLike[str], build: Callable[[], T], *extra: Hashable) -> T:
        """The value for this version of ``path`` (and ``extra``), built now if it is new."""
        stat = os.stat(path)
        key = (str(Path(path).resolve()), stat.st_mtime_ns, stat.st_size, *extra)
        if key not in self._items:
            value = build()
            if len(self._items) >= self.size:
                self._items.pop(next(iter(self._items)))
            self._items[key] = value
        return self._items[key]
