"""CLI verbs of the learning stages (collect, train-il, dagger); registered by ``cli.main``."""

from __future__ import annotations

from collections.abc import Callable

VERBS: dict[str, Callable[[list[str]], int]] = {}
